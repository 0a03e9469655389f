"""examples/dask/cast_rays.py on a LocalCluster of 2 worker processes (loopback only) gives the
single-process cast bit for bit, and each worker holds one copy of the scene, shipped by pickling
(docs/design.md §16)."""
import importlib.util
import pathlib
import re
import subprocess
import sys

import dask.array as da
import lanecast
import numpy as np
import pytest
from conftest import SCENES, same_bits

SCRIPT = pathlib.Path(__file__).resolve().parents[2] / "examples" / "dask" / "cast_rays.py"


def load_script():
    spec = importlib.util.spec_from_file_location("cast_rays", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("precision, scene", [("float", "chapter3-opener"),
                                              ("double", str(SCENES / "fig3-20-two-spheres-plane.json"))])
def test_local_cluster_equals_one_process(tmp_path, precision, scene):
    total, chunk, seed = 250_000, 40_000, 1700   # 7 chunks, the last one short
    out = tmp_path / "hits"
    done = subprocess.run([sys.executable, str(SCRIPT), "--scene", scene, "--rays", str(total), "--chunk", str(chunk),
                           "--seed", str(seed), "--precision", precision, "--local-workers", "2", "--out", str(out)],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert "on 2 workers" in done.stdout and "scene copies per worker [1, 1]" in done.stdout, done.stdout
    hits = da.from_npy_stack(str(out)).compute()

    script = load_script()
    rays = np.vstack([script.block_rays(seed, start, min(chunk, total - start), 100.0, 100.0)
                      for start in range(0, total, chunk)])
    ids, t = lanecast.load_scene(scene).intersect(rays[:, :3], rays[:, 3:], precision=precision)
    assert hits.shape == (total,) and hits["t"].dtype == t.dtype
    assert (ids >= 0).sum() > total // 10, f"seed {seed}: too few hits to compare"
    assert np.array_equal(hits["id"], ids), f"seed {seed}: rays {np.flatnonzero(hits['id'] != ids)[:5]}"
    assert same_bits(hits["t"], t), f"seed {seed}"
    misses = int(re.search(r"misses (\d+)", done.stdout).group(1))
    assert misses == int((ids < 0).sum())
