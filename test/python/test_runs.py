# Progress and cancellation, maps from several threads, and geometry images.
import threading
import time

import numpy as np
import pytest

import cylindrical_parameterization as cp
from conftest import read_off, straight_tube


def test_progress_is_called_with_growing_fractions(bent_off):
    vertices, faces = read_off(bent_off)
    seen = []
    r = cp.parameterize(vertices, faces, threads=1, progress=lambda x: seen.append(x))  # None: go on
    assert len(seen) > 2 and seen == sorted(seen) and 0 <= seen[0] and seen[-1] <= 1
    # the callback changes nothing: the same map as without one
    assert np.array_equal(r.corner_uv, cp.parameterize(vertices, faces, threads=1).corner_uv)


@pytest.mark.parametrize("stop_after", [0, 1])
def test_cancelling_raises_and_leaves_nothing_half_done(bent_off, stop_after):
    vertices, faces = read_off(bent_off)
    before = vertices.copy(), faces.copy()
    calls = []

    def progress(fraction):
        calls.append(fraction)
        return len(calls) <= stop_after

    with pytest.raises(cp.CancelledError, match="^Cancelled by the progress callback"):
        cp.parameterize(vertices, faces, threads=1, progress=progress)
    assert len(calls) == stop_after + 1  # not called again once it said stop
    assert np.array_equal(vertices, before[0]) and np.array_equal(faces, before[1])
    assert not isinstance(cp.CancelledError("x"), ValueError)
    # nothing left behind: the next run is a fresh one
    r = cp.parameterize(vertices, faces, threads=1)
    assert np.array_equal(r.corner_uv, cp.parameterize(vertices, faces, threads=1).corner_uv)


def test_an_exception_in_the_callback_cancels_and_propagates(bent_off):
    vertices, faces = read_off(bent_off)
    with pytest.raises(ZeroDivisionError):
        cp.parameterize(vertices, faces, progress=lambda x: 1 / 0)


def test_two_threads_map_what_one_maps(bent_off, knot_off):
    tubes = [read_off(bent_off), read_off(knot_off)]
    alone = [cp.parameterize(v, f, threads=1) for v, f in tubes]
    results = [None, None]

    def work(k):
        results[k] = cp.parameterize(*tubes[k], threads=1)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(alone, results):
        assert np.array_equal(a.corner_uv, b.corner_uv) and a.height == b.height


def test_geometry_image_samples_positions_and_attributes():
    vertices, faces = straight_tube(around=24, along=12)
    r = cp.parameterize(vertices, faces, threads=1)
    images = cp.geometry_image(vertices, faces, r, 33, 17,
                               attributes={"z": vertices[:, 2], "xyz": vertices, "id": np.arange(len(vertices))})
    assert set(images) == {"positions", "normals", "z", "xyz", "id"}
    p = images["positions"]
    assert p.shape == (17, 33, 3) and p.dtype == np.float32 and images["z"].shape == (17, 33, 1)
    # a coordinate sampled as an attribute is the geometry image's channel, to the last bit
    assert np.array_equal(images["xyz"], p) and np.array_equal(images["z"][..., 0], p[..., 2])
    assert np.array_equal(p[:, 0], p[:, -1])  # the last column repeats the first
    assert np.allclose(p[0, :, 2], 0, atol=1e-6) and np.allclose(p[-1, :, 2], 4, atol=1e-5)  # the two boundaries
    assert np.allclose(np.hypot(p[..., 0], p[..., 1]), 1, atol=0.02)  # on the tube (inscribed polygon)
    n = images["normals"]
    assert np.allclose(np.linalg.norm(n, axis=-1), 1, atol=1e-5)
    assert (np.sum(n[..., :2] * p[..., :2], axis=-1) > 0.9).all()  # outward


def test_geometry_image_refuses_bad_attributes_and_edited_maps():
    vertices, faces = straight_tube()
    r = cp.parameterize(vertices, faces, method="harmonic")
    with pytest.raises(ValueError, match=r"attributes\['t'\] must have shape \(144, 1\)"):
        cp.geometry_image(vertices, faces, r, 8, 8, attributes={"t": np.zeros(5)})
    with pytest.raises(ValueError, match="cannot be called 'normals'"):
        cp.geometry_image(vertices, faces, r, 8, 8, attributes={"normals": vertices})
    r.uv[3, 1] = -5.0
    with pytest.raises(ValueError, match="^the map is not valid: "):
        cp.geometry_image(vertices, faces, r, 8, 8)


def test_the_gil_is_released_while_a_map_is_computed(tmp_path_factory):
    # Not timed against a bound of the machine: while another thread maps, this thread
    # keeps running Python; with the GIL held it would stall for the whole map.
    from conftest import generate
    vertices, faces = read_off(generate(tmp_path_factory, "knot", 30000))
    done = []
    worker = threading.Thread(target=lambda: done.append(cp.parameterize(vertices, faces, threads=1)))
    start = time.perf_counter()
    ticks = [start]
    worker.start()
    while worker.is_alive():
        ticks.append(time.perf_counter())
    seconds = time.perf_counter() - start
    assert done and seconds > 0.1
    assert np.max(np.diff(ticks)) < 0.5 * seconds  # the longest stall: a scheduling slice, not the map
