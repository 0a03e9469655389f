#!/usr/bin/python3
"""Casts a large ray set against a lanecast scene on a Dask distributed cluster
(docs/design.md §16).

The rays are a dask array of shape (R, 6) (ox, oy, oz, dx, dy, dz), generated chunk by chunk on
the workers from (seed, first row of the chunk), so no ray crosses the network and any chunking
of the same rays gives the same rays. The scene is loaded here and scattered to every worker
once (lanecast.Scene pickles by its objects and settings, and the copy gives the same answers
bit for bit): workers need no shared file system, and every task of a worker uses its one copy.
The hits are reduced to a count per object; with --out, the (R,) hits
(`id` int32, `t` float32 or float64) are also written as a numpy stack (one .npy file per
chunk, dask.array.from_npy_stack reads it back; on a real cluster --out must be a directory
every worker can write).

  /usr/bin/python3 cast_rays.py --scene chapter3-opener --rays 10000000 --local-workers 2
  /usr/bin/python3 cast_rays.py --scene scene.json --rays 1000000000 --scheduler tcp://10.0.0.5:8786
"""
import argparse
import pathlib
import sys
import time

import dask.array as da
import numpy as np
from distributed import Client, LocalCluster, get_worker

import lanecast


def worker_stats():
    """This worker's tally, kept on the Worker object: the Scene objects its tasks were given
    (by id: one when the scattered scene is shared) and the seconds spent inside ray tasks."""
    worker = get_worker()
    if not hasattr(worker, "lanecast_stats"):
        worker.lanecast_stats = {"scenes": set(), "task_seconds": 0.0}
    return worker.lanecast_stats


def block_rays(seed, start, count, window, zw):
    """Rows [start, start + count) of the ray set: origins over the view window near z = zw,
    directions down -z with a spread (numpy's PCG64 seeded by (seed, start): the same rays for
    the same rows whatever the cluster)."""
    rng = np.random.default_rng([seed, start])
    rays = np.empty((count, 6))
    rays[:, 0:2] = rng.uniform(-window, window, (count, 2))
    rays[:, 2] = zw
    rays[:, 3:5] = rng.normal(0.0, 0.2, (count, 2))
    rays[:, 5] = -1.0
    return rays


def hit_dtype(precision):
    return np.dtype([("id", "<i4"), ("t", "<f4" if precision == "float" else "<f8")])


def cast_block(scene, rays, precision):
    """The hits of an (n, 6) block as a structured (n,) array. rays[:, :3] and rays[:, 3:] are
    read in place (row stride 6) by a double query; a float query rounds them to float first.
    One thread: Dask runs as many tasks at once as the workers have threads."""
    ids, t = scene.intersect(rays[:, :3], rays[:, 3:], precision=precision, threads=1)
    hits = np.empty(len(rays), dtype=hit_dtype(precision))
    hits["id"], hits["t"] = ids, t
    return hits


def _worker_rays(block_info=None, seed=0, window=100.0, zw=100.0):
    start, stop = block_info[None]["array-location"][0]
    begin = time.perf_counter()
    rays = block_rays(seed, start, stop - start, window, zw)
    worker_stats()["task_seconds"] += time.perf_counter() - begin
    return rays


def _worker_cast(rays, scene, precision="float"):
    stats = worker_stats()
    begin = time.perf_counter()
    hits = cast_block(scene, rays, precision)
    stats["task_seconds"] += time.perf_counter() - begin
    stats["scenes"].add(id(scene))
    return hits


def ray_array(total, chunk, seed, window, zw):
    """The (total, 6) rays as a dask array of `chunk`-row blocks, generated on the workers."""
    sizes = [chunk] * (total // chunk) + ([total % chunk] if total % chunk else [])
    return da.map_blocks(_worker_rays, chunks=(tuple(sizes), (6,)), dtype=np.float64, meta=np.empty((0, 6)),
                         seed=seed, window=window, zw=zw)


def _stats(dask_worker, key):
    """(Scene objects on this worker: its scattered copy and those its tasks saw, seconds in tasks)."""
    stats = getattr(dask_worker, "lanecast_stats", {"scenes": set(), "task_seconds": 0.0})
    scenes = stats["scenes"] | ({id(dask_worker.data[key])} if key in dask_worker.data else set())
    return len(scenes), stats["task_seconds"]


def run(client, args):
    """Loads the scene, scatters it to every worker, casts, reduces (and writes); returns a dict
    of results."""
    scene = lanecast.load_scene(pathlib.Path(args.scene) if args.scene.endswith(".json") else args.scene,
                                quadratic=args.quadratic)
    shipped = client.scatter(scene, broadcast=True)  # pickled once, one copy per worker
    rays = ray_array(args.rays, args.chunk, args.seed, args.window, args.zw)
    hits = rays.map_blocks(_worker_cast, shipped, drop_axis=1, dtype=hit_dtype(args.precision),
                           meta=np.empty((0,), hit_dtype(args.precision)), precision=args.precision)
    begin = time.perf_counter()
    if args.out:
        hits = hits.persist()
        da.to_npy_stack(args.out, hits, axis=0)
    counts = da.bincount(hits["id"] + 1, minlength=len(scene) + 1).compute()
    wall = time.perf_counter() - begin
    stats = client.run(_stats, key=shipped.key)
    copies = sorted(c for c, _ in stats.values())
    task_seconds = sum(s for _, s in stats.values())
    workers = len(stats)
    chunks = rays.numblocks[0]
    return dict(counts=counts, wall=wall, workers=workers, copies=copies, chunks=chunks,
                task_seconds=task_seconds, overhead_per_chunk=(wall * workers - task_seconds) / chunks)


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--scene", default="chapter3-opener", help="scene file (.json) or built-in scene name")
    p.add_argument("--rays", type=int, default=10_000_000, help="number of rays")
    p.add_argument("--chunk", type=int, default=1_000_000, help="rays per chunk (task)")
    p.add_argument("--seed", type=int, default=12)
    p.add_argument("--precision", choices=["float", "double"], default="float")
    p.add_argument("--quadratic", choices=["stable", "textbook"], default="stable")
    p.add_argument("--window", type=float, default=100.0, help="origins in [-window, window]^2")
    p.add_argument("--zw", type=float, default=100.0, help="origins at z = zw")
    p.add_argument("--out", help="directory for the hits (a numpy stack, one .npy per chunk)")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--scheduler", help="address of a running scheduler, e.g. tcp://10.0.0.5:8786")
    where.add_argument("--local-workers", type=int, default=2, help="else: a LocalCluster of this many processes")
    args = p.parse_args(argv)
    if args.rays < 0 or args.chunk <= 0:
        p.error("--rays must be >= 0 and --chunk > 0")
    return args


def main(argv):
    args = parse_args(argv)
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=args.local_workers, threads_per_worker=1, processes=True,
                               host="127.0.0.1", dashboard_address=None)
        client = Client(cluster)
    with client:
        r = run(client, args)
    print(f"{args.rays} rays in {r['chunks']} chunks on {r['workers']} workers: {r['wall']:.3f} s, "
          f"{args.rays / r['wall'] / 1e6:.2f} Mrays/s; misses {r['counts'][0]}, hits per object "
          f"{r['counts'][1:].tolist()}; scene copies per worker {r['copies']}; time in tasks "
          f"{r['task_seconds']:.3f} s; overhead per chunk {r['overhead_per_chunk'] * 1e3:.2f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
