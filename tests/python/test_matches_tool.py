"""Scene.intersect gives exactly what `lanecast cast` prints for the same scene and rays
(docs/design.md §11, §16): same ids, same t bits, in float and double, both quadratics."""
import lanecast
import numpy as np
import pytest
from conftest import SCENES, random_rays, same_bits, tool_cast

SCENE_FILES = ["chapter3-opener.json", "fig3-20-two-spheres-plane.json"]


@pytest.mark.parametrize("scene_name", SCENE_FILES)
@pytest.mark.parametrize("precision", ["float", "double"])
@pytest.mark.parametrize("quadratic", ["stable", "textbook"])
def test_intersect_equals_tool_cast(tmp_path, scene_name, precision, quadratic):
    seed = 1200 + SCENE_FILES.index(scene_name)
    origins, directions = random_rays(seed, 3000)
    scene = lanecast.load_scene(str(SCENES / scene_name), quadratic=quadratic)
    ids, t = scene.intersect(origins, directions, precision=precision)
    tool_ids, tool_t = tool_cast(tmp_path, SCENES / scene_name, origins, directions, precision, quadratic)
    assert ids.dtype == np.int32 and t.dtype == (np.float32 if precision == "float" else np.float64)
    assert (ids >= 0).sum() > 500, f"seed {seed}: too few hits to compare anything"
    bad = np.flatnonzero((ids != tool_ids) | (t.astype(np.float64) != tool_t))
    assert bad.size == 0, f"seed {seed}: first differing ray {bad[:5]}: {ids[bad[:5]]} {t[bad[:5]]} " \
                          f"vs tool {tool_ids[bad[:5]]} {tool_t[bad[:5]]}"
    assert same_bits(t, tool_t)


def test_scene_from_arrays_equals_scene_file(tmp_path):
    """Figure 3.20(a) given as arrays answers like its scene file (ids: spheres, then planes)."""
    spheres = np.array([[0, -25, 0, 80.0], [0, 30, 0, 60]])
    planes = np.array([[0, 0, 0, 0, 1, 1.0]])
    scene = lanecast.Scene(spheres, planes, colors=[[1, 0, 0], [1, 1, 0], [0, 0.3, 0]])
    origins, directions = random_rays(1300, 2000)
    for precision in ("float", "double"):
        ids, t = scene.intersect(origins, directions, precision=precision)
        tool_ids, tool_t = tool_cast(tmp_path, SCENES / "fig3-20-two-spheres-plane.json", origins, directions,
                                     precision)
        assert set(np.unique(ids)) == {-1, 0, 1, 2}
        assert np.array_equal(ids, tool_ids) and same_bits(t, tool_t), f"seed 1300, {precision}"
