#!/usr/bin/python3
"""ns/ray of Scene.intersect through Python against the C++ stream API on the same rays, one
thread (docs/design.md §16; README "Python"). Usage:

  PYTHONPATH=build/release/python /usr/bin/python3 python/bench/compare.py \
      build/release/python/lanecast_stream_timing [--rays 1000000] [--scene chapter3-opener]

Rounds alternate the two sides (so a busy machine slows both alike); each side reports its best
of --repeats casts per round, and the median over rounds is printed."""
import argparse
import statistics
import subprocess
import tempfile
import time

import numpy as np

import lanecast


def python_best(scene, origins, directions, precision, repeats):
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        ids, _ = scene.intersect(origins, directions, precision=precision)
        best = min(best, time.perf_counter() - start)
    return best * 1e9 / len(origins), int(ids.astype(np.int64).sum())


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("timing_exe")
    p.add_argument("--rays", type=int, default=1_000_000)
    p.add_argument("--scene", default="chapter3-opener")
    p.add_argument("--rounds", type=int, default=5)
    p.add_argument("--repeats", type=int, default=5)
    args = p.parse_args()
    rng = np.random.default_rng(16)
    scene = lanecast.load_scene(args.scene)
    for precision, dtype in (("float", np.float32), ("double", np.float64)):
        rays = np.empty((args.rays, 6), dtype=dtype)
        rays[:, 0:2] = rng.uniform(-100, 100, (args.rays, 2))
        rays[:, 2] = 100
        rays[:, 3:5] = rng.normal(0, 0.2, (args.rays, 2))
        rays[:, 5] = -1
        contiguous = np.ascontiguousarray(rays[:, :3]), np.ascontiguousarray(rays[:, 3:])
        cpp, py_rows, py_contiguous = [], [], []
        with tempfile.NamedTemporaryFile(suffix=".bin") as f:
            rays.tofile(f.name)
            for _ in range(args.rounds):
                out = subprocess.run([args.timing_exe, args.scene, f.name, precision, str(args.repeats)],
                                     check=True, capture_output=True, text=True).stdout.split()
                cpp.append(float(out[0]))
                ns, checksum = python_best(scene, rays[:, :3], rays[:, 3:], precision, args.repeats)
                assert checksum == int(out[1]), "Python and C++ cast different hits"
                py_rows.append(ns)
                py_contiguous.append(python_best(scene, *contiguous, precision, args.repeats)[0])
        c, r, k = (statistics.median(v) for v in (cpp, py_rows, py_contiguous))
        print(f"{args.scene}, {args.rays} rays, {precision}: C++ stream {c:.2f} ns/ray; Python rays[:, :3]/[:, 3:] "
              f"{r:.2f} ns/ray ({c / r * 100:.1f} % of C++ rays/s); Python two (R, 3) arrays {k:.2f} ns/ray "
              f"({c / k * 100:.1f} %)")


if __name__ == "__main__":
    main()
