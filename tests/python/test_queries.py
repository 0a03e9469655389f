"""Intervals, occlusion and threads (docs/design.md §14, §16)."""
import lanecast
import numpy as np
import pytest
from conftest import random_rays, same_bits


@pytest.fixture(scope="module")
def scene():
    return lanecast.load_scene("fig3-20-two-spheres-plane")


@pytest.mark.parametrize("precision", ["float", "double"])
def test_occluded_is_nearest_hit_before_tmax(scene, precision):
    o, d = random_rays(1500, 4000)
    ids, t = scene.intersect(o, d, precision=precision)
    rng = np.random.default_rng(1501)
    tmax = rng.uniform(0, 300, len(o))
    occ = scene.occluded(o, d, tmax=tmax, precision=precision)
    assert occ.dtype == np.bool_
    expected = (ids >= 0) & (t.astype(np.float64) < tmax.astype(t.dtype))
    assert np.array_equal(occ, expected), f"seed 1501, rays {np.flatnonzero(occ != expected)[:5]}"
    assert np.array_equal(scene.occluded(o, d, precision=precision), ids >= 0)
    # tmax on intersect: the nearest hit when it lies before tmax, else a miss.
    ids_b, t_b = scene.intersect(o, d, tmax=tmax, precision=precision)
    assert np.array_equal(ids_b, np.where(expected, ids, -1))
    assert same_bits(t_b, np.where(expected, t, np.inf).astype(t.dtype))


@pytest.mark.parametrize("precision", ["float", "double"])
def test_tmin_skips_the_entry_root(precision):
    scene = lanecast.Scene([[0, 0, 0, 1.0]])
    o = np.array([[0, 0, 5.0]] * 4)
    d = np.array([[0, 0, -1.0]] * 4)
    tmin = np.array([0, 4.5, 6.5, np.nan])
    ids, t = scene.intersect(o, d, tmin=tmin, precision=precision)
    assert ids.tolist() == [0, 0, -1, -1] and t[:2].tolist() == [4.0, 6.0]
    ids, t = scene.intersect(o, d, tmin=4.5, tmax=5.5, precision=precision)   # scalars
    assert ids.tolist() == [-1] * 4
    ids, t = scene.intersect(o, d, tmin=4.5, tmax=np.full(4, 6.5), precision=precision)  # mixed
    assert ids.tolist() == [0] * 4 and t.tolist() == [6.0] * 4


@pytest.mark.parametrize("precision", ["float", "double"])
@pytest.mark.parametrize("threads", [0, 2, 3, 7])
def test_threads_give_the_same_bits(threads, precision):
    scene = lanecast.load_scene("random-1000")
    o, d = random_rays(1600, 100_003)
    ids, t = scene.intersect(o, d, precision=precision)
    ids_n, t_n = scene.intersect(o, d, precision=precision, threads=threads)
    assert np.array_equal(ids, ids_n) and same_bits(t, t_n), f"seed 1600, threads {threads}"
    assert np.array_equal(scene.occluded(o, d, precision=precision, threads=threads), ids >= 0)


def test_other_python_threads_run_while_rays_are_cast():
    """The GIL is released during the cast: a Python thread keeps recording timestamps through
    most of the call. Holding the GIL would leave at most one switch interval (5 ms) of them."""
    import threading
    import time
    scene = lanecast.load_scene("random-1000")
    o, d = (a.astype(np.float32) for a in random_rays(1800, 1_000_000))
    stamps, done = [], threading.Event()

    def tick():
        while not done.is_set():
            stamps.append(time.perf_counter())

    ticker = threading.Thread(target=tick)
    ticker.start()
    try:
        begin = time.perf_counter()
        scene.intersect(o, d)
        end = time.perf_counter()
    finally:
        done.set()
        ticker.join()
    inside = [s for s in stamps if begin < s < end]
    assert end - begin > 0.05, "the cast is too short to tell"
    assert inside and inside[-1] - inside[0] > 0.5 * (end - begin), \
        f"{len(inside)} timestamps during a {end - begin:.3f} s cast"
