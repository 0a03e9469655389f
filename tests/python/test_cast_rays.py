"""Scene.cast_rays (docs/design.md §16): rays as one (R, 6) or (R, 8) array give intersect's
answers bit for bit, in chunks that cover every ray, with hit points and normals that equal an
independent numpy computation within the bounds stated below."""
import numpy as np
import pytest

import lanecast
from conftest import SCENES, random_rays, same_bits, tool_cast

DTYPE = {"float": np.float32, "double": np.float64}


def tilted_scene():
    """Spheres of several sizes and two planes whose normals are not unit (ids 0..3, 4..5)."""
    spheres = np.array([[0, 0, 0, 40], [60, 20, -30, 25], [-50, -40, 10, 12.5], [10, 70, -80, 30]], float)
    planes = np.array([[0, -60, 0, 0.2, 3.0, 0.4], [0, 0, -150, 0.1, -0.3, 2.0]], float)
    return lanecast.Scene(spheres, planes)


@pytest.mark.parametrize("precision", ["float", "double"])
@pytest.mark.parametrize("width", [6, 8])
def test_cast_rays_equals_intersect_bit_for_bit(precision, width):
    scene = tilted_scene()
    o, d = random_rays(7, 5000)
    rays = np.column_stack([o, d] + ([np.full(5000, 0.5), np.linspace(50, 400, 5000)] if width == 8 else []))
    result = scene.cast_rays(rays, precision=precision)
    bounds = dict(tmin=rays[:, 6], tmax=rays[:, 7]) if width == 8 else {}
    ids, t = scene.intersect(rays[:, :3], rays[:, 3:6], precision=precision, **bounds)
    assert result.t.dtype == DTYPE[precision] and result.ids.dtype == np.int32
    assert np.array_equal(result.ids, ids) and same_bits(result.t, t)
    assert result.points is None and result.normals is None
    assert 0 < np.count_nonzero(ids >= 0) < len(ids)


@pytest.mark.parametrize("threads", [1, 2])
def test_chunks_cover_every_ray(tmp_path, threads):
    """More rays than three chunks (16384 rays each), against the tool, which has no chunks."""
    o, d = random_rays(11, 3 * 16384 + 5)
    result = lanecast.load_scene(SCENES / "chapter3-opener.json").cast_rays(np.column_stack([o, d]), threads=threads)
    ids, t = tool_cast(tmp_path, SCENES / "chapter3-opener.json", o, d, "float")
    assert np.array_equal(result.ids, ids) and same_bits(result.t, t)


@pytest.mark.parametrize("precision", ["float", "double"])
def test_points_and_normals_equal_numpys(precision):
    """points: o + t*d in float64 rounded to the query's dtype, within one ulp of it (the same
    operations: equal unless the compiler fuses them). normals, of unit length: (p - c)/|p - c|
    for spheres, n/|n| for planes, within 8 ulps of 1 of the dtype. Misses are NaN."""
    scene = tilted_scene()
    dtype = DTYPE[precision]
    o, d = random_rays(3, 20000)
    rays = np.column_stack([o, d]).astype(dtype)
    r = scene.cast_rays(rays, points=True, normals=True, precision=precision)
    hit = r.ids >= 0
    assert np.all(np.isnan(r.points[~hit])) and np.all(np.isnan(r.normals[~hit]))
    o64, d64, t64 = rays[hit, :3].astype(float), rays[hit, 3:].astype(float), r.t[hit].astype(float)[:, None]
    p64 = o64 + t64 * d64
    assert np.all(np.abs(r.points[hit] - p64.astype(dtype)) <= np.spacing(np.abs(p64).astype(dtype)))
    centres = np.array([[0, 0, 0], [60, 20, -30], [-50, -40, 10], [10, 70, -80]], float)
    plane_normals = np.array([[0.2, 3.0, 0.4], [0.1, -0.3, 2.0]])
    ids = r.ids[hit]
    expected = np.empty_like(p64)
    sphere = ids < 4
    expected[sphere] = p64[sphere] - centres[ids[sphere]]
    expected[~sphere] = plane_normals[ids[~sphere] - 4]
    expected /= np.linalg.norm(expected, axis=1)[:, None]
    bound = 8 * np.finfo(dtype).eps
    assert np.max(np.abs(r.normals[hit] - expected)) <= bound
    assert np.max(np.abs(np.linalg.norm(r.normals[hit].astype(float), axis=1) - 1)) <= bound
    assert np.count_nonzero(sphere) > 100 and np.count_nonzero(~sphere) > 100


@pytest.mark.parametrize("rays, message", [
    (np.zeros((4, 7)), r"rays: expected an array of shape \(R, 6\) .* got shape \(4, 7\)"),
    (np.zeros(6), r"rays: expected an array of shape \(R, 6\) .* got shape \(6,\)"),
    (np.zeros((2, 6), complex), "rays: expected a real-valued array"),
])
def test_bad_ray_arrays_raise_value_error_naming_rays(rays, message):
    with pytest.raises(ValueError, match=message):
        tilted_scene().cast_rays(rays)


def test_the_result_is_read_only():
    r = tilted_scene().cast_rays(np.array([[0, 0, 100, 0, 0, -1.0]]))
    assert r.ids.tolist() == [0] and r.t.tolist() == [60.0]
    with pytest.raises(AttributeError):
        r.t = None
    assert repr(r) == "<lanecast.CastResult: 1 rays>"
