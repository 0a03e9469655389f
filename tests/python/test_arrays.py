"""Inputs of Scene.intersect / Scene.occluded (docs/design.md §16): dtypes, shapes, layouts,
empty and NaN rows, and the errors for everything else."""
import tracemalloc

import lanecast
import numpy as np
import pytest
from conftest import random_rays, same_bits


@pytest.fixture(scope="module")
def scene():
    return lanecast.load_scene("chapter3-opener")


@pytest.fixture(scope="module")
def rays():
    return random_rays(1400, 1000)


def test_float64_rays_in_a_float_query_are_rounded_like_float32_input(scene, rays):
    o, d = rays
    ids, t = scene.intersect(o, d, precision="float")
    ids32, t32 = scene.intersect(o.astype(np.float32), d.astype(np.float32), precision="float")
    assert np.array_equal(ids, ids32) and same_bits(t, t32)


def test_float32_rays_in_a_double_query_are_widened_exactly(scene, rays):
    o, d = (a.astype(np.float32) for a in rays)
    ids, t = scene.intersect(o, d, precision="double")
    ids64, t64 = scene.intersect(o.astype(np.float64), d.astype(np.float64), precision="double")
    assert t.dtype == np.float64 and np.array_equal(ids, ids64) and same_bits(t, t64)


def test_integer_rays_are_converted(scene):
    ids, t = scene.intersect(np.array([[0, 0, 100]]), np.array([[0, 0, -1]]))
    assert ids.tolist() == [0] and t.dtype == np.float32 and 0 < t[0] < 100


@pytest.mark.parametrize("precision", ["float", "double"])
def test_non_contiguous_layouts_give_the_same_answers(scene, rays, precision):
    o, d = rays
    expected = scene.intersect(o, d, precision=precision)
    dtype = np.float32 if precision == "float" else np.float64
    table = np.hstack([o, d]).astype(dtype)                      # (R, 6): views with row stride 6
    fortran = np.asfortranarray(o), np.asfortranarray(d)        # column-major
    wide = np.zeros((len(o), 9), dtype=dtype)                   # row stride 9 vs 6: different strides
    wide[:, 3:6], wide[:, 6:9] = o, d
    doubled = np.repeat(o, 2, axis=0)[::2], np.repeat(d, 2, axis=0)[::2]
    for name, (oo, dd) in {"rows of (R,6)": (table[:, :3], table[:, 3:]), "fortran": fortran,
                           "mixed strides": (table[:, :3], wide[:, 6:9]), "every other row": doubled}.items():
        ids, t = scene.intersect(oo, dd, precision=precision)
        assert np.array_equal(ids, expected[0]) and same_bits(t, expected[1]), name
    ids, t = scene.intersect(o[::-1], d[::-1], precision=precision)
    ref = scene.intersect(np.ascontiguousarray(o[::-1]), np.ascontiguousarray(d[::-1]), precision=precision)
    assert np.array_equal(ids, ref[0]) and same_bits(t, ref[1]), "negative strides"


def test_contiguous_rays_of_the_query_dtype_are_not_copied(scene):
    """Only the outputs are allocated (8 bytes per ray for float); float64 rays in a float query
    need a float32 copy of both arrays (24 bytes per ray more). numpy reports its allocations to
    tracemalloc."""
    count = 200_000
    o, d = (a.astype(np.float32) for a in random_rays(1401, count))
    table = np.hstack([o, d])
    tracemalloc.start()
    try:
        for oo, dd in ((o, d), (table[:, :3], table[:, 3:])):
            tracemalloc.reset_peak()
            base = tracemalloc.get_traced_memory()[0]
            result = scene.intersect(oo, dd)
            peak = tracemalloc.get_traced_memory()[1] - base
            assert peak < count * 8 + 65536, f"{peak} bytes allocated for {count} rays"
            del result
        tracemalloc.reset_peak()
        base = tracemalloc.get_traced_memory()[0]
        result = scene.intersect(o.astype(np.float64), d.astype(np.float64))
        assert tracemalloc.get_traced_memory()[1] - base >= count * 24
    finally:
        tracemalloc.stop()


@pytest.mark.parametrize("precision", ["float", "double"])
def test_empty_ray_sets(scene, precision):
    ids, t = scene.intersect(np.empty((0, 3)), np.empty((0, 3)), precision=precision)
    assert ids.shape == (0,) and t.shape == (0,) and ids.dtype == np.int32
    assert scene.occluded(np.empty((0, 3)), np.empty((0, 3))).shape == (0,)


def test_nan_rows_miss_and_leave_the_others_alone(scene, rays):
    o, d = rays[0].copy(), rays[1].copy()
    ids, t = scene.intersect(o, d)
    o[10:20] = np.nan
    d[30] = [0, 0, 0]
    d[31] = [np.inf, 0, -1]
    ids2, t2 = scene.intersect(o, d)
    changed = np.r_[10:20, 30, 31]
    assert np.all(ids2[changed] == -1) and np.all(np.isinf(t2[changed]))
    keep = np.setdiff1d(np.arange(len(o)), changed)
    assert np.array_equal(ids[keep], ids2[keep]) and same_bits(t[keep], t2[keep])
    assert not scene.occluded(o, d)[changed].any()


@pytest.mark.parametrize("argument, origins, directions, message", [
    ("origins", np.zeros((4, 2)), np.zeros((4, 3)), r"origins: expected an array of shape \(R, 3\), got shape \(4, 2\)"),
    ("directions", np.zeros((4, 3)), np.zeros(3), r"directions: expected an array of shape \(R, 3\), got shape \(3,\)"),
    ("directions", np.zeros((4, 3)), np.zeros((5, 3)), r"directions: expected 4 rows like origins, got 5"),
    ("origins", np.zeros((4, 3), dtype=np.complex128), np.zeros((4, 3)), r"origins: .*got dtype complex128"),
    ("origins", np.zeros((4, 3), dtype=bool), np.zeros((4, 3)), r"origins: .*got dtype bool"),
    ("directions", np.zeros((4, 3)), np.array([["a", "b", "c"]] * 4), r"directions: .*got dtype <U1"),
    ("origins", np.zeros((4, 3), dtype=object), np.zeros((4, 3)), r"origins: .*got dtype object"),
])
def test_bad_ray_arrays_raise_value_error_naming_the_argument(scene, argument, origins, directions, message):
    for call in (scene.intersect, scene.occluded):
        with pytest.raises(ValueError, match=message):
            call(origins, directions)


def test_bad_keywords_raise_value_error(scene):
    o, d = np.zeros((2, 3)), np.tile([0, 0, -1.0], (2, 1))
    with pytest.raises(ValueError, match=r"precision: expected one of 'float', 'double', got 'half'"):
        scene.intersect(o, d, precision="half")
    with pytest.raises(ValueError, match=r"tmax: expected a scalar or an array of shape \(2,\) like origins"):
        scene.intersect(o, d, tmax=np.ones(3))
    with pytest.raises(ValueError, match=r"threads: "):
        scene.intersect(o, d, threads=-1)
