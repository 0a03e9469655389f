"""lanecast.camera_rays and render(outputs=...) (docs/design.md §10, §13, §16): the rays of a
view equal the renderer's own, bit for bit, for both cameras, and render's id and t buffers are
what those rays hit."""
import numpy as np
import pytest

import lanecast
from conftest import SCENES, same_bits


def cast_view(scene, precision="float", **view):
    """(render's ids and t, cast_rays' answers on camera_rays of the same view)."""
    out = lanecast.render(scene, outputs=("ids", "t"), precision=precision, **view)
    rays = lanecast.camera_rays(scene, precision=precision, **view)
    assert rays.shape == out["ids"].shape + (6,)
    return out, scene.cast_rays(rays.reshape(-1, 6), precision=precision)


@pytest.mark.parametrize("precision", ["float", "double"])
@pytest.mark.parametrize("camera", ["pinhole", dict(eye=(30, 40, 300), look_at=(0, 10, 0), up=(0.2, 1, 0), zoom=2.5)])
def test_pinhole_rays_are_the_renderers(precision, camera):
    """The pinhole renderer's t equals the general packet path's on the same rays (§13)."""
    scene = lanecast.load_scene(SCENES / "chapter3-opener.json")
    out, r = cast_view(scene, precision, camera=camera, hres=123, vres=77)
    assert np.array_equal(out["ids"].ravel(), r.ids) and same_bits(out["t"].ravel(), r.t)
    assert 0 < np.count_nonzero(r.ids >= 0) < r.ids.size or np.all(r.ids >= 0)


@pytest.mark.parametrize("precision", ["float", "double"])
@pytest.mark.parametrize("quadratic", ["stable", "textbook"])
def test_orthographic_rays_are_the_renderers(precision, quadratic):
    """Planes tilted in x and y: their t depends on every bit of the origin, and the
    orthographic renderer's plane test is the stream API's. Spheres: the tile kernel solves in
    other terms (fz = zw - cz, §10), so the same ids and t within 4 ulps."""
    planes = np.array([[0, 0, -50, 0.3, 0.7, 1.0], [0, 0, -20, -0.5, 0.2, 1.0]])
    view = dict(hres=201, vres=99, pixel_size=0.37, zw=12.5)
    out, r = cast_view(lanecast.Scene(np.zeros((0, 4)), planes, quadratic=quadratic), precision, **view)
    assert np.array_equal(out["ids"].ravel(), r.ids) and same_bits(out["t"].ravel(), r.t)
    spheres = lanecast.load_scene(SCENES / "chapter3-opener.json", quadratic=quadratic)
    out, r = cast_view(spheres, precision, camera="orthographic")
    t = out["t"].ravel()
    assert np.array_equal(out["ids"].ravel(), r.ids)
    hit = r.ids >= 0
    assert np.all(np.abs(t[hit] - r.t[hit]) <= 4 * np.spacing(r.t[hit])) and np.all(np.isinf(t[~hit]))


def test_orthographic_origins_follow_the_documented_formula():
    """x = float(s) * float(c - hres/2 + 0.5), y alike with rows bottom up, z = zw, d = -z."""
    rays = lanecast.camera_rays(hres=5, vres=4, pixel_size=0.3, zw=7.0)
    s = np.float32(0.3)
    x = s * (np.arange(5) - 2.5 + 0.5).astype(np.float32)
    y = s * (np.arange(4)[::-1] - 2.0 + 0.5).astype(np.float32)
    assert rays.dtype == np.float32 and rays.shape == (4, 5, 6)
    assert same_bits(rays[..., 0], np.broadcast_to(x, (4, 5)))
    assert same_bits(rays[..., 1], np.broadcast_to(y[:, None], (4, 5)))
    assert np.all(rays[..., 2] == 7) and np.all(rays[..., 3:] == [0, 0, -1])


# chapter3-opener's sphere 12 is hidden behind others.
@pytest.mark.parametrize("name, ids", [("fig3-20-two-spheres-plane", {0, 1, 2}),
                                       ("chapter3-opener", set(range(-1, 35)) - {12})])
def test_render_outputs_are_the_frames_buffers(name, ids):
    scene = lanecast.load_scene(SCENES / f"{name}.json")
    out = lanecast.render(scene, outputs=("rgb", "ids", "t"), precision="double")
    assert list(out) == ["rgb", "ids", "t"]
    assert np.array_equal(out["rgb"], lanecast.render(scene, precision="double"))
    assert out["ids"].dtype == np.int32 and out["t"].dtype == np.float64
    assert set(np.unique(out["ids"]).tolist()) == ids
    assert np.all(np.isinf(out["t"][out["ids"] < 0])) and np.all(np.isfinite(out["t"][out["ids"] >= 0]))
    assert lanecast.render(scene, outputs=["t"])["t"].dtype == np.float32


@pytest.mark.parametrize("outputs, message", [
    ("rgb", "outputs: expected a sequence of names"), ((), "outputs: expected a sequence of names"),
    (("rgb", "depth"), "outputs: unknown name 'depth'"), (("t", "t"), "outputs: 't' given twice"),
])
def test_bad_outputs_raise_value_error(outputs, message):
    with pytest.raises(ValueError, match=message):
        lanecast.render(lanecast.load_scene("fig3-18-red-sphere"), outputs=outputs)


@pytest.mark.parametrize("kwargs, message", [
    (dict(hres=0), "hres, vres: must be > 0"), (dict(pixel_size=float("nan")), "pixel_size: must be finite"),
    (dict(camera=dict(eye=(0, 0, 0))), "camera: eye equals look_at"), (dict(camera="fisheye"), "camera: expected None"),
])
def test_bad_views_raise_value_error(kwargs, message):
    with pytest.raises(ValueError, match=message):
        lanecast.camera_rays(**kwargs)
