"""Shared helpers of the Python tests (docs/design.md §16): the built `lanecast` tool, the scene
files, seeded ray sets and the tool's `cast` output read back."""
import os
import pathlib
import subprocess

import numpy as np
import pytest

SCENES = pathlib.Path(os.environ.get("LANECAST_SCENES_DIR",
                                     pathlib.Path(__file__).resolve().parents[2] / "examples" / "scenes"))


def tool_path():
    exe = os.environ.get("LANECAST_EXE")
    if not exe:
        pytest.fail("LANECAST_EXE is not set (CTest sets it to the built lanecast tool)")
    return exe


def run_tool(*args):
    """Runs the tool; fails the test with its stderr unless it exits 0."""
    done = subprocess.run([tool_path(), *map(str, args)], capture_output=True, text=True)
    assert done.returncode == 0, f"lanecast {' '.join(map(str, args))}: {done.stderr}"
    return done.stdout


def random_rays(seed, count, window=100.0, zw=100.0):
    """(origins, directions) as float64: origins over the view window near z = zw, directions
    mostly down -z with a spread, so rays hit, graze and miss. The first rows are special:
    a NaN origin, an inf direction, a zero direction and a NaN direction."""
    rng = np.random.default_rng(seed)
    origins = np.column_stack([rng.uniform(-window, window, count), rng.uniform(-window, window, count),
                               rng.uniform(zw - 50, zw + 50, count)])
    directions = np.column_stack([rng.normal(0, 0.3, count), rng.normal(0, 0.3, count),
                                  -rng.uniform(0.2, 2.0, count)])
    specials = [(np.nan, 0, 0), (np.inf, 0, 0), (0, 0, 0), (0, np.nan, 0)]
    for row, value in enumerate(specials[:count]):
        (origins if row == 0 else directions)[row] = value
    return origins, directions


def tool_cast(tmp_path, scene_file, origins, directions, precision, quadratic="stable"):
    """`lanecast cast` on the same rays (written with repr, which round-trips float64 exactly):
    (ids int32, t float64) as the tool printed them (%.17g, exact for float and double)."""
    rays = tmp_path / "rays.csv"
    hits = tmp_path / "hits.csv"
    with rays.open("w") as f:
        for o, d in zip(origins.tolist(), directions.tolist()):
            f.write(",".join(repr(v) for v in o + d) + "\n")
    run_tool("cast", "--scene", scene_file, "--rays", rays, "-o", hits, "--precision", precision,
             "--quadratic", quadratic)
    table = np.loadtxt(hits, delimiter=",", dtype=np.float64, ndmin=2).reshape(-1, 2)
    return table[:, 0].astype(np.int32), table[:, 1]


def same_bits(a, b):
    """Exact equality of two float arrays, NaN and signed zero included."""
    a = np.ascontiguousarray(a, dtype=np.float64)
    b = np.ascontiguousarray(b, dtype=np.float64)
    return a.shape == b.shape and np.array_equal(a.view(np.uint64), b.view(np.uint64))
