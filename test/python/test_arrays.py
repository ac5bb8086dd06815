# Bad arrays and options raise ValueError (never a crash, never a TubeError: they are
# not meshes); every integer dtype and memory order of faces gives the same map.
import numpy as np
import pytest

import cylindrical_parameterization as cp
from conftest import straight_tube

V, F = straight_tube()


@pytest.mark.parametrize("vertices,faces,match", [
    (V[:, :2], F, r"vertices must have shape \(n, 3\), not \(144, 2\)"),
    (V.ravel(), F, r"vertices must have shape \(n, 3\), not \(432,\)"),
    (V, F[:, :2], r"faces must have shape \(n, 3\)"),
    (V.tolist(), F, "vertices must be a NumPy array, not list"),
    (V, F.astype(np.float64), "faces must be an integer array, not float64"),
    (V, F.astype(bool), "faces must be an integer array, not bool"),
    (V.astype(object), F, "vertices must be a float array, not object"),
    (V.astype(np.complex128), F, "vertices must be a float array"),
    (V, np.vstack([F, [[0, 1, len(V)]]]), r"faces\[256, 2\] = 144 is not a vertex index \(there are 144 vertices\)"),
    (V, np.vstack([F, [[0, -1, 2]]]), r"faces\[256, 1\] = -1 is not a vertex index"),
    (V, np.vstack([F, [[0, 1, 2**63]]]).astype(np.uint64), "out of range"),
], ids=["2_columns", "flat", "2_corners", "list", "float_faces", "bool_faces", "object", "complex", "index_n",
        "negative", "huge"])
def test_bad_arrays_raise_value_error(vertices, faces, match):
    for call in (cp.parameterize, cp.check_tube):
        with pytest.raises(ValueError, match=match) as raised:
            call(vertices, faces)
        assert not isinstance(raised.value, cp.TubeError)


@pytest.mark.parametrize("kwargs,match", [
    ({"height": -1.0}, "height takes a positive number"),
    ({"height": float("nan")}, "height takes a positive number"),
    ({"height": "tall"}, "height takes a positive number, 'auto' or 'optimal', not 'tall'"),
    ({"height": True}, "height takes a positive number"),
    ({"method": "lscm"}, "unknown method 'lscm'"),
    ({"weights": "uniform"}, "unknown weights"),
    ({"refresh_factor": 1.0}, "refresh_factor takes a number greater than 1"),
    ({"start_boundary": (1.0, 2.0)}, "start_boundary takes a point"),
    ({"angle_origin": (0, float("inf"), 0)}, "angle_origin takes a point"),
    ({"threads": 0}, "threads takes a whole number"),
    ({"progress": 3}, "progress must be a callable"),
])
def test_bad_options_raise_value_error(kwargs, match):
    with pytest.raises(ValueError, match=match):
        cp.parameterize(V, F, **kwargs)


def test_every_integer_dtype_and_order_gives_the_same_map():
    reference = cp.parameterize(V, F, method="harmonic")
    for faces in (F.astype(np.int32), F.astype(np.uint16), F.astype(np.int8 if len(V) < 128 else np.int16),
                  np.asfortranarray(F), F.astype(">i8"), np.ascontiguousarray(F[::-1])[::-1]):
        r = cp.parameterize(V, faces, method="harmonic")
        assert np.array_equal(r.corner_uv, reference.corner_uv) and np.array_equal(r.turns, reference.turns)
    r = cp.parameterize(np.asfortranarray(V), F, method="harmonic")
    assert np.array_equal(r.uv, reference.uv)
    # float32 vertices are converted (a copy), exactly
    r = cp.parameterize(V.astype(np.float32), F, method="harmonic")
    assert np.array_equal(r.uv, cp.parameterize(V.astype(np.float32).astype(np.float64), F, method="harmonic").uv)


def test_inputs_are_not_copied_into_the_result_nor_changed():
    vertices, faces = V.copy(), F.copy()
    r = cp.parameterize(vertices, faces, method="harmonic")
    assert r.vertices is vertices and r.faces is faces  # no repair: the caller's own arrays
    assert np.array_equal(vertices, V) and np.array_equal(faces, F)
    assert r.uv.flags["C_CONTIGUOUS"] and r.uv.dtype == np.float64 and r.turns.dtype == np.int32


def test_a_map_of_another_mesh_is_refused():
    r = cp.parameterize(V, F, method="harmonic")
    v2, f2 = straight_tube(around=12)
    with pytest.raises(ValueError, match="the map has 144 vertices and 256 faces, the mesh 108 and 192"):
        cp.check_map(v2, f2, r)
    with pytest.raises(ValueError, match="nu and nv"):
        cp.geometry_image(V, F, r, 1, 10)
