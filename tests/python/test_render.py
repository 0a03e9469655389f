"""lanecast.render equals the PNG `lanecast render` writes, pixel for pixel (docs/design.md §10)."""
import json

import lanecast
import numpy as np
import pytest
from conftest import SCENES, run_tool
from png_decode import read_png_rgb


@pytest.mark.parametrize("scene_name, options, tool_options", [
    ("chapter3-opener", {}, []),
    ("fig3-20-two-spheres-plane", dict(precision="double", tracer="depth"), ["--precision", "double", "--tracer", "depth"]),
    ("fig3-21-two-spheres-plane-300", dict(hres=97, vres=61, pixel_size=2.5, tone="clamp"),
     ["--hres", "97", "--vres", "61", "--pixel-size", "2.5", "--tone", "clamp"]),
    ("fig3-18-red-sphere", dict(tracer="normal", threads=1), ["--tracer", "normal", "--threads", "1"]),
])
def test_render_equals_the_tools_png(tmp_path, scene_name, options, tool_options):
    png = tmp_path / "out.png"
    run_tool("render", "--scene", SCENES / f"{scene_name}.json", "-o", png, *tool_options)
    expected = read_png_rgb(png)
    image = lanecast.render(lanecast.load_scene(str(SCENES / f"{scene_name}.json")), **options)
    assert image.dtype == np.uint8 and image.shape == expected.shape
    diff = np.argwhere(np.any(image != expected, axis=2))
    assert diff.size == 0, f"{len(diff)} pixels differ, first (row, col) {diff[:3].tolist()}"
    assert len(np.unique(image.reshape(-1, 3), axis=0)) > 1, "a blank image compares equal to anything blank"


@pytest.mark.parametrize("tone", ["max-to-one", "clamp"])
def test_out_of_gamut_colours_and_gamma_render_like_the_tool(tmp_path, tone):
    """A colour above 1 looks different under the two tone maps; gamma 2.2 bends the rest."""
    scene_file = tmp_path / "bright.json"
    scene_file.write_text(json.dumps({
        "view_plane": {"hres": 64, "vres": 48, "pixel_size": 2.0, "gamma": 2.2, "zw": 100.0},
        "objects": [{"type": "sphere", "center": [-20, 0, 0], "radius": 30.0, "color": [2.0, 0.5, 0.0]},
                    {"type": "plane", "point": [0, -10, 0], "normal": [0, 1, 0.5], "color": [0.2, 0.4, 0.6]}]}))
    png = tmp_path / "bright.png"
    run_tool("render", "--scene", scene_file, "-o", png, "--tone", tone)
    image = lanecast.render(lanecast.load_scene(str(scene_file)), tone=tone)
    assert np.array_equal(image, read_png_rgb(png)), tone
    assert (image == [255, 0, 0]).all(axis=2).any() == (tone == "clamp")


def test_render_of_a_scene_from_arrays_uses_the_default_view_plane():
    image = lanecast.render(lanecast.Scene([[0, 0, 0, 50.0]], colors=[[1, 0, 0]]))
    assert image.shape == (200, 200, 3)
    assert image[100, 100].tolist() == [255, 0, 0] and image[0, 0].tolist() == [0, 0, 0]


@pytest.mark.parametrize("kwargs, message", [
    (dict(hres=0), "hres"), (dict(pixel_size=float("nan")), "pixel"), (dict(gamma=-1.0), "gamma"),
    (dict(tracer="shiny"), "tracer: expected one of"), (dict(tone="none"), "tone: expected one of"),
])
def test_bad_view_planes_raise_value_error(kwargs, message):
    with pytest.raises(ValueError, match=message):
        lanecast.render(lanecast.load_scene("fig3-18-red-sphere"), **kwargs)


def test_pinhole_camera_sees_the_sphere_from_the_side():
    """Figure 3.18's sphere (radius 85 at the origin) seen by a pinhole camera from +x: red at the
    centre, background in the corners; from -x it covers about as many pixels (symmetry, up to
    rounding on the rim)."""
    scene = lanecast.load_scene("fig3-18-red-sphere")
    right = lanecast.render(scene, camera=dict(eye=(500, 0, 0), look_at=(0, 0, 0), distance=400))
    left = lanecast.render(scene, camera=dict(eye=(-500, 0, 0)), hres=200, vres=200)
    assert right[100, 100].tolist() == [255, 0, 0] and right[0, 0].tolist() == [0, 0, 0]
    covered_right, covered_left = (right[:, :, 0] > 0).sum(), (left[:, :, 0] > 0).sum()
    assert covered_right > 1000 and abs(int(covered_right) - int(covered_left)) <= covered_right // 100
    assert not np.array_equal(right, lanecast.render(scene)), "the camera was ignored"


@pytest.mark.parametrize("camera, message", [
    (dict(eye=(0, 0, 0)), "camera: eye equals look_at"), (dict(zoom=-1.0), "zoom"),
    (dict(fov=30), "camera: unknown key 'fov'"), (dict(up=(0, 1)), "camera: up: expected 3 numbers"),
])
def test_bad_cameras_raise_value_error(camera, message):
    with pytest.raises(ValueError, match=message):
        lanecast.render(lanecast.load_scene("fig3-18-red-sphere"), camera=camera)
