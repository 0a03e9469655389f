"""lanecast.Scene from arrays, load_scene, describe, version and the kernel's error messages
(docs/design.md §3, §16)."""
import re

import lanecast
import numpy as np
import pytest
from conftest import SCENES, run_tool


def test_ids_are_spheres_then_planes():
    spheres = [[0, 0, -10, 1], [0, 0, -20, 1]]
    planes = [[0, 0, -30, 0, 0, 1]]
    scene = lanecast.Scene(spheres, planes)
    assert (len(scene), scene.sphere_count, scene.plane_count) == (3, 2, 1)
    o = np.array([[0, 0, 0], [5, 0, 0], [0, 0, -15]], dtype=np.float64)
    d = np.tile([0, 0, -1.0], (3, 1))
    ids, t = scene.intersect(o, d, precision="double")
    assert ids.tolist() == [0, 2, 1]
    assert t.tolist() == [9.0, 30.0, 4.0]


def test_epsilon_and_quadratic_are_the_scenes():
    scene = lanecast.Scene([[0, 0, 0, 1]], epsilon=0.5, quadratic="textbook")
    assert scene.epsilon == 0.5 and "quadratic=textbook" in scene.describe()
    # From the surface pointing in: the entry root t = 0 is not > epsilon, the exit t = 2 is.
    ids, t = scene.intersect([[0, 0, 1.0]], [[0, 0, -1.0]], precision="double")
    assert ids.tolist() == [0] and t.tolist() == [2.0]


def test_describe_names_the_variant():
    text = lanecast.load_scene("chapter3-opener").describe()
    assert re.search(r"isa=\S+ quadratic=stable objects=35 spheres=35 planes=0", text), text


def test_version_is_the_projects():
    assert re.fullmatch(r"\d+\.\d+\.\d+", lanecast.version)
    assert lanecast.__version__ == lanecast.version


@pytest.mark.parametrize("kwargs, message", [
    (dict(spheres=[[0, 0, 0, -1]]), re.escape("object 0 (sphere): radius: must be finite and > 0")),
    (dict(spheres=[[0, 0, 0, 1]], planes=[[0, 0, 0, 0, 0, 0]]),
     re.escape("object 1 (plane): normal: must be non-zero and finite")),
    (dict(spheres=[[0, 0, 0, 1]], colors=[[-1, 0, 0]]), re.escape("object 0 (sphere): color: ")),
    (dict(spheres=[[0, 0, 0]]), r"spheres: expected an array of shape \(R, 4\), got shape \(1, 3\)"),
    (dict(spheres=np.zeros((0, 4)), planes=np.zeros((2, 5))), r"planes: expected an array of shape \(R, 6\)"),
    (dict(spheres=[[0, 0, 0, 1]], colors=np.ones((2, 3))), r"colors: expected one row per object, shape \(1, 3\), got shape \(2, 3\)"),
    (dict(spheres=[[0, 0, 0, 1j]]), r"spheres: .*got dtype complex128"),
    (dict(spheres=[[0, 0, 0, 1]], quadratic="exact"), r"quadratic: expected one of 'stable', 'textbook', got 'exact'"),
    (dict(spheres=[[0, 0, 0, 1]], precisions="half"), r"precisions: expected one of 'both', 'float', 'double'"),
])
def test_bad_scenes_raise_value_error_with_the_kernels_message(kwargs, message):
    with pytest.raises(ValueError, match=message):
        lanecast.Scene(**kwargs)


def test_a_float_query_on_a_double_only_scene_raises():
    scene = lanecast.Scene([[0, 0, 0, 1]], precisions="double")
    o, d = np.zeros((1, 3)), np.array([[0, 0, -1.0]])
    assert scene.intersect(o, d, precision="double")[0].tolist() == [0]
    with pytest.raises(ValueError, match="precision='float': the scene was not built for this precision"):
        scene.intersect(o, d, precision="float")
    with pytest.raises(ValueError, match="precision='float': "):
        scene.occluded(o, d)


def test_load_scene_errors_are_the_loaders(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"objects": [{"type": "sphere", "center": [0, 0, 0], "radius": "one", "color": [1, 1, 1]}]}')
    with pytest.raises(ValueError, match=r"bad.json: objects\[0\]: radius: expected a number"):
        lanecast.load_scene(str(bad))
    with pytest.raises(ValueError, match="missing.json"):
        lanecast.load_scene(str(tmp_path / "missing.json"))
    with pytest.raises(ValueError, match="no-such-scene"):
        lanecast.load_scene("no-such-scene")


def test_load_scene_refuses_nul_bytes(tmp_path):
    good = tmp_path / "good.json"
    good.write_text('{"objects": []}')
    assert len(lanecast.load_scene(str(good))) == 0
    # The C library would open good.json for this path.
    with pytest.raises(ValueError, match="good.json: a path cannot hold a NUL byte"):
        lanecast.load_scene(str(good) + "\0.bak")
    nul = tmp_path / "nul.json"
    nul.write_bytes(b'{"objects": []}\0garbage')
    with pytest.raises(ValueError, match="nul.json: NUL byte at offset 15"):
        lanecast.load_scene(str(nul))


def test_load_scene_reads_sphere_arrays(tmp_path):
    spheres = np.array([[0, 0, -5, 1], [3, 0, -5, 0.5]])
    np.save(tmp_path / "p.npy", spheres)
    np.save(tmp_path / "c.npy", np.array([[1, 0, 0], [0, 0, 1]], dtype=np.float32))
    path = tmp_path / "s.json"
    path.write_text('{"objects": [{"type": "sphere_array", "npy": "p.npy", "colors_npy": "c.npy"}]}')
    scene = lanecast.load_scene(str(path), precisions="double")
    assert len(scene) == 2
    ids, t = scene.intersect(np.array([[3.0, 0, 0]]), np.array([[0, 0, -1.0]]), precision="double")
    assert ids.tolist() == [1] and t.tolist() == [4.5]


def test_load_scene_reads_files_and_built_in_names():
    from_file = lanecast.load_scene(str(SCENES / "chapter3-opener.json"))
    assert from_file.name == "chapter3-opener" and len(from_file) == 35
    assert "chapter3-opener" in run_tool("scenes")
    assert len(lanecast.load_scene("random-1000")) == 1000
