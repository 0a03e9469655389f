"""Scenes pickle (docs/design.md §16): the unpickled scene, rebuilt from the state's arrays, gives
the same answers bit for bit and keeps its view and camera; paths may be pathlib.Path; a scene
file's pinhole camera is the default of render, as it is for the tool."""
import json
import pathlib
import pickle

import numpy as np
import pytest

import lanecast
from conftest import SCENES, random_rays, run_tool, same_bits
from png_decode import read_png_rgb

PINHOLE_FILE = {
    "name": "mixed",
    "epsilon": 0.001,
    "background": [0.1, 0.2, 0.3],
    "view_plane": {"hres": 90, "vres": 70, "pixel_size": 1.5, "gamma": 1.8, "zw": 150},
    "camera": {"type": "pinhole", "eye": [40, 60, 400], "look_at": [0, 0, 0], "distance": 300, "zoom": 1.25},
    "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 40, "color": [1, 0, 0]},
                {"type": "plane", "point": [0, -40, 0], "normal": [0.1, 1.3, 0.2], "color": [0, 1, 0]},
                {"type": "sphere", "center": [50, 10, -30], "radius": 25.5, "color": [0, 0, 1]}],
}


@pytest.fixture
def pinhole_file(tmp_path):
    path = tmp_path / "mixed.json"
    path.write_text(json.dumps(PINHOLE_FILE))
    return path


def scenes(pinhole_file):
    """A file scene with objects of both kinds interleaved, and array scenes whose plane normals
    are not unit (normalizing one again would change its last bits)."""
    rng = np.random.default_rng(5)
    spheres = np.column_stack([rng.uniform(-80, 80, (300, 3)), rng.uniform(1, 9, 300)])
    planes = np.array([[0, -70, 0, 0.3, 1.7, 0.11], [0, 0, -200, 0.013, 0.07, 1.3]])
    colors = rng.uniform(0, 2, (302, 3))
    return [lanecast.load_scene(pinhole_file),
            lanecast.Scene(spheres, planes, colors, epsilon=1e-3, quadratic="textbook"),
            lanecast.Scene(spheres, planes, precisions="float")]


def test_unpickled_scenes_give_the_same_answers(pinhole_file):
    o, d = random_rays(9, 4000)
    for scene in scenes(pinhole_file):
        copy = pickle.loads(pickle.dumps(scene))
        assert repr(copy) == repr(scene) and copy.epsilon == scene.epsilon and copy.describe() == scene.describe()
        for precision in ["float"] + (["double"] if "precisions=float " not in scene.describe() else []):
            a, b = scene.intersect(o, d, precision=precision), copy.intersect(o, d, precision=precision)
            assert np.array_equal(a[0], b[0]) and same_bits(a[1], b[1]), (scene, precision)
            assert np.array_equal(scene.occluded(o, d, precision=precision), copy.occluded(o, d, precision=precision))
            ra = lanecast.render(scene, outputs=("rgb", "ids", "t"), precision=precision)
            rb = lanecast.render(copy, outputs=("rgb", "ids", "t"), precision=precision)
            assert all(same_bits(ra[k], rb[k]) for k in ra), (scene, precision)
        assert same_bits(lanecast.camera_rays(scene), lanecast.camera_rays(copy))


def test_a_scene_file_pinhole_camera_is_renders_default(tmp_path, pinhole_file):
    png = tmp_path / "out.png"
    run_tool("render", "--scene", pinhole_file, "-o", png)
    scene = lanecast.load_scene(pinhole_file)
    image = lanecast.render(scene)
    assert np.array_equal(image, read_png_rgb(png)) and image.shape == (70, 90, 3)
    assert not np.array_equal(image, lanecast.render(scene, camera="orthographic"))
    as_dict = {k: v for k, v in PINHOLE_FILE["camera"].items() if k != "type"}
    assert np.array_equal(image, lanecast.render(scene, camera=as_dict))


def test_paths_may_be_str_bytes_or_pathlike(pinhole_file):
    names = {repr(lanecast.load_scene(p)) for p in (pinhole_file, str(pinhole_file), bytes(pinhole_file))}
    assert names == {"<lanecast.Scene 'mixed': 2 spheres, 1 planes>"}
    assert lanecast.load_scene(path=pathlib.Path(SCENES) / "fig3-18-red-sphere.json").name == "fig3-18-red-sphere"
    with pytest.raises(ValueError, match="path: expected a str or os.PathLike, got int"):
        lanecast.load_scene(3)
