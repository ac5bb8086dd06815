# The module's map of a generated tube is the command-line tool's map of the same file
# with the same options: corner (u, v) bit for bit against the OBJ's vt, the measures of
# the report bit for bit against --stats-json, u per vertex within 2^-50 (the OBJ holds
# u only lifted, and lifting then wrapping back may round the last bit), and the checker
# accepts it. One solver thread on both sides, so neither depends on the machine's load.
import numpy as np
import pytest

import cylindrical_parameterization as cp
from conftest import read_obj, read_off, run_tool

CASES = [
    ("optimal", {}, []),
    ("auto", {"height": "auto"}, ["--height", "auto"]),
    ("fixed", {"height": 2.5, "refresh_factor": 2.0}, ["--height", "2.5", "--refresh-factor", "2"]),
    ("harmonic", {"method": "harmonic"}, ["--method", "harmonic"]),
    ("harmonic_cotangent", {"method": "harmonic", "weights": "cotangent", "height": "auto"},
     ["--method", "harmonic", "--weights", "cotangent", "--height", "auto"]),
    ("oriented", {"start_boundary": (10.0, 0.0, 0.0), "angle_origin": (0.0, 5.0, 1.0)},
     ["--start-boundary", "10,0,0", "--angle-origin", "0,5,1"]),
]


def assert_same_as_obj(result, faces, obj):
    v, vt, fv, ft = obj
    assert np.array_equal(v, np.asarray(result.vertices))
    faces = np.asarray(faces)
    assert len(fv) == len(faces)
    # the OBJ's face f is row f, maybe from another corner: match the corners by vertex
    for j in range(3):
        i = np.argmax(fv == faces[:, j:j + 1], axis=1)
        assert (fv[np.arange(len(fv)), i] == faces[:, j]).all()
        texture = vt[ft[np.arange(len(ft)), i]]
        assert np.array_equal(result.corner_uv[:, j, :], texture)  # to the last bit
        uv = result.uv[faces[:, j]]
        assert np.array_equal(uv[:, 1], texture[:, 1])
        wrapped = texture[:, 0] - np.floor(texture[:, 0])
        assert np.max(np.abs(np.where(wrapped >= 1, 0, wrapped) - uv[:, 0])) <= 2.0 ** -50


def assert_same_report(report, stats):
    assert report["height"] == stats["height"]
    for name, value in stats["measures"].items():
        assert report[name] == value, name
    assert report["vertices"] == stats["vertices"] and report["faces"] == stats["faces"]
    assert report["height_mode"] == stats["height_mode"]
    assert report["repaired_edges"] == stats["repaired_edges"]


@pytest.mark.parametrize("name,kwargs,options", CASES, ids=[c[0] for c in CASES])
def test_module_map_equals_tool_map(tmp_path, bent_off, name, kwargs, options):
    vertices, faces = read_off(bent_off)
    result = cp.parameterize(vertices, faces, threads=1, **kwargs)
    done, obj, stats = run_tool(tmp_path, bent_off, "--threads", "1", *options)
    assert done.returncode == 0, done.stderr
    assert_same_as_obj(result, faces, read_obj(obj))
    assert_same_report(result.report, stats)
    assert result.height == stats["height"]
    assert result.uv.shape == (len(vertices), 2) and result.corner_uv.shape == (len(faces), 3, 2)
    assert result.turns.shape == (len(faces), 3)
    check = cp.check_map(vertices, faces, result)
    assert check.ok, check.message
    assert check.non_positive_faces == 0
    assert abs(check.total_area - result.height) <= 1e-9 * result.height


def test_turns_lift_each_face(knot_off):
    vertices, faces = read_off(knot_off)
    r = cp.parameterize(vertices, faces, threads=1)
    # corner j+1 is corner j moved along the helix of halfedge j
    for j in range(3):
        a, b = faces[:, j], faces[:, (j + 1) % 3]
        step = r.uv[b, 0] - r.uv[a, 0] + r.turns[:, j]
        assert np.allclose(r.corner_uv[:, (j + 1) % 3, 0] - r.corner_uv[:, j, 0], step, atol=1e-12, rtol=0)
    assert (r.uv[:, 0] >= 0).all() and (r.uv[:, 0] < 1).all()
    assert r.report["flipped_faces"] == 0 and set(r.report["seconds"]) >= {"input"}
    # a face across the seam has corners on both sides of u = 1
    assert (r.corner_uv[:, :, 0].max(axis=1) > 1).any()


def test_checker_rejects_an_edited_map(bent_off):
    vertices, faces = read_off(bent_off)
    r = cp.parameterize(vertices, faces, method="harmonic", threads=1)
    r.turns[0, 0] += 1  # the arrays are the caller's to edit; the checker reads them
    check = cp.check_map(vertices, faces, r)
    assert not check.ok and check.message != "valid map"
