# Every input defect raises its own TubeError (a ValueError) with the message the tool
# prints for the same mesh written as OFF; check_tube() names the same defect without
# raising; the repairable defect is repaired as the tool repairs it.
import numpy as np
import pytest

import cylindrical_parameterization as cp
from conftest import read_obj, run_tool, straight_tube, write_off


def disk():
    angle = 2 * np.pi * np.arange(16) / 16
    v = np.vstack([[0, 0, 0], np.stack([np.cos(angle), np.sin(angle), 0 * angle], axis=1)])
    return v, np.array([[0, 1 + i, 1 + (i + 1) % 16] for i in range(16)])


def three_holes():
    v, f = straight_tube()
    return v, np.delete(f, 4 * 32 + 5, axis=0)


def two_components():
    v, f = straight_tube()
    return np.vstack([v, v + [5, 0, 0]]), np.vstack([f, f + len(v)])


def non_manifold_edge():
    v, f = straight_tube()  # a fin on the interior edge of faces 70 and 71
    a, b = f[70][1], f[70][2]
    return np.vstack([v, [2, 2, 2]]), np.vstack([f, [a, b, len(v)]])


def non_manifold_vertex():
    v, f = straight_tube()  # a triangle touching the tube at one interior vertex
    return np.vstack([v, [3, 3, 3], [3, 4, 3]]), np.vstack([f, [f[70][0], len(v), len(v) + 1]])


def flipped_face():
    v, f = straight_tube()
    f = f.copy()
    f[70] = f[70][::-1]
    return v, f


def degenerate_face():
    v, f = straight_tube()
    v = v.copy()
    a, b, c = f[70]
    v[c] = v[a]  # two corners at one point: zero area, exactly
    return v, f


def nan_point():
    v, f = straight_tube()
    v = v.copy()
    v[40, 1] = np.nan
    return v, f


def duplicate_face():
    v, f = straight_tube()
    return v, np.vstack([f, f[70:71]])


def repeated_vertex():
    v, f = straight_tube()
    return v, np.vstack([f, [[3, 3, 4]]])


def isolated_vertex():
    v, f = straight_tube()
    return np.vstack([v, [9, 9, 9]]), f


def torus_with_two_holes():
    """A torus (genus 1) with two faces removed: two boundaries, Euler characteristic -2."""
    n, m = 16, 8
    i, j = np.meshgrid(np.arange(n), np.arange(m))
    a, b = 2 * np.pi * i / n, 2 * np.pi * j / m
    v = np.stack([(3 + np.cos(b)) * np.cos(a), (3 + np.cos(b)) * np.sin(a), np.sin(b)], axis=-1).reshape(-1, 3)
    k = lambda x, y: (x % n) + n * (y % m)
    f = []
    for y in range(m):
        for x in range(n):
            f += [[k(x, y), k(x + 1, y), k(x, y + 1)], [k(x + 1, y), k(x + 1, y + 1), k(x, y + 1)]]
    return v, np.delete(np.array(f), [0, 2 * (n // 2 + n * (m // 2))], axis=0)


# Not in the table, because arrays of triangles cannot hold them: Not_triangle_mesh (the
# faces array is (m, 3)) and Boundary_too_short (a boundary of two vertices needs two
# edges between the same pair, which indexed triangles make one interior edge).


def boundary_ear():
    """The straight tube with an ear on its start boundary: repairable."""
    v, f = straight_tube()
    angle = 2 * np.pi * 0.5 / 16
    return np.vstack([v, [np.cos(angle), np.sin(angle), -0.2]]), np.vstack([f, [1, 0, len(v)]])


DEFECTS = [
    ("one_hole", disk, cp.WrongBoundaryCountError, "Wrong_boundary_count"),
    ("three_holes", three_holes, cp.WrongBoundaryCountError, "Wrong_boundary_count"),
    ("two_components", two_components, cp.MultipleComponentsError, "Multiple_components"),
    ("non_manifold_edge", non_manifold_edge, cp.NonManifoldEdgeError, "Non_manifold_edge"),
    ("non_manifold_vertex", non_manifold_vertex, cp.NonManifoldVertexError, "Non_manifold_vertex"),
    ("inconsistent_orientation", flipped_face, cp.InconsistentOrientationError, "Inconsistent_orientation"),
    ("degenerate_face", degenerate_face, cp.DegenerateFaceError, "Degenerate_face"),
    ("duplicate_face", duplicate_face, cp.DuplicateFaceError, "Duplicate_face"),
    ("repeated_vertex", repeated_vertex, cp.InvalidFaceError, "Invalid_face"),
    ("isolated_vertex", isolated_vertex, cp.IsolatedVertexError, "Isolated_vertex"),
    ("genus_one", torus_with_two_holes, cp.NotGenusZeroError, "Not_genus_zero"),
]


@pytest.mark.parametrize("name,make,error,defect", DEFECTS, ids=[d[0] for d in DEFECTS])
def test_defect_raises_its_exception_with_the_tools_message(tmp_path, name, make, error, defect):
    vertices, faces = make()
    with pytest.raises(error) as raised:
        cp.parameterize(vertices, faces, method="harmonic")
    assert type(raised.value) is error and isinstance(raised.value, (cp.TubeError, ValueError))
    assert raised.value.defect == defect
    write_off(tmp_path / "broken.off", vertices, faces)
    done, _, _ = run_tool(tmp_path, tmp_path / "broken.off")
    assert done.returncode == 1
    assert done.stderr == "cylindrical_parameterization: %s\n" % raised.value
    check = cp.check_tube(vertices, faces)
    assert not check.ok and check.defect == defect and str(raised.value).endswith(": " + check.message)


def test_nan_raises_non_finite_point():
    vertices, faces = nan_point()
    with pytest.raises(cp.NonFinitePointError) as raised:
        cp.parameterize(vertices, faces)
    # (the tool's OFF reader stops at "nan" before the soup check: its message names the file)
    assert str(raised.value) == ("Input mesh has degenerate faces or non-finite coordinates: 1 vertices have NaN "
                                 "or infinite coordinates (or beyond 1e150, too large to square)")
    assert isinstance(raised.value, ValueError) and raised.value.defect == "Non_finite_point"


def test_no_faces_raises_empty_mesh():
    vertices, _ = straight_tube()
    with pytest.raises(cp.EmptyMeshError, match="^Input mesh is empty: "):
        cp.parameterize(vertices, np.zeros((0, 3), dtype=np.int32))


def test_edge_joining_one_boundary_is_repaired_as_the_tool_repairs_it(tmp_path):
    vertices, faces = boundary_ear()
    check = cp.check_tube(vertices, faces)
    assert not check.ok and check.defect == "Edge_joins_one_boundary" and check.repairable
    with pytest.raises(cp.EdgeJoinsOneBoundaryError):
        cp.parameterize(vertices, faces, repair=False)
    r = cp.parameterize(vertices, faces, threads=1)
    assert r.report["repaired_edges"] == 1 and len(r.vertices) == len(vertices) + 1
    write_off(tmp_path / "ear.off", vertices, faces)
    done, obj, stats = run_tool(tmp_path, tmp_path / "ear.off", "--threads", "1")
    assert done.returncode == 0 and stats["repaired_edges"] == 1
    v, vt, fv, ft = read_obj(obj)
    assert np.array_equal(v, r.vertices) and np.array_equal(fv, r.faces)  # the same repaired mesh
    assert np.array_equal(vt[ft], r.corner_uv)
    assert r.report["symmetric_stretch"] == stats["measures"]["symmetric_stretch"]
    assert cp.check_map(r.vertices, r.faces, r).ok


def test_valid_tube_passes_the_check():
    check = cp.check_tube(*straight_tube())
    assert check.ok and check.defect == "None" and check.boundaries == 2 and bool(check)
