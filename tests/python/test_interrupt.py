"""Ctrl-C during a long call (docs/design.md §16): intersect, occluded, cast_rays and render work
in chunks and run Python's signal handlers between them, so a SIGINT raises KeyboardInterrupt
within the documented bound (1 s here, generous: a chunk takes a few tens of milliseconds) and
the interpreter goes on. Each call runs in a child under RLIMIT_AS, with SIGINT sent by a thread
of the child; the uninterrupted call would take several seconds (thousands of planes per ray)."""
import pytest

from test_threads import run_python

BOUND_SECONDS = 1.0

CHILD = """
import os, signal, sys, threading, time
import numpy as np
import lanecast
kind, threads = sys.argv[1], int(sys.argv[2])
rng = np.random.default_rng(1)
n = 2000
planes = np.column_stack([np.zeros((n, 2)), -1000 - rng.uniform(0, 10, n), rng.normal(0, 0.1, (n, 2)), np.ones(n)])
# 1000 small spheres put the scene over the BVH crossover: its pinhole renders from an eye inside
# the tree's box (here: at a sphere's centre) take the culled pass, when a half pixel subtends more
# than 2^-16 (distance 10^4; docs/design.md §10, "Views at scale").
m = 1000 if kind == "render-culled" else 1
spheres = np.column_stack([rng.uniform(-200, 200, (m, 2)), np.zeros(m), np.full(m, 0.5)])
inside = spheres[0, :3]
scene = lanecast.Scene(spheres, planes, quadratic="textbook" if "textbook" in kind else "stable")
# A tile row (16 image rows) of 500 pixels is 16 * 10^6 plane tests, a few tens of milliseconds.
view = dict(hres=500, vres=12000, threads=threads)
rays = np.zeros((6_000_000, 6), np.float32)
rays[:, :2] = rng.uniform(-100, 100, (len(rays), 2))
rays[:, 5] = 1  # away from every plane: each ray tests them all
calls = {
    "intersect": lambda: scene.intersect(rays[:, :3], rays[:, 3:], threads=threads),
    "occluded": lambda: scene.occluded(rays[:, :3], rays[:, 3:], threads=threads),
    "cast_rays": lambda: scene.cast_rays(rays, points=True, normals=True, threads=threads),
    "render": lambda: lanecast.render(scene, **view),
    "render-outputs": lambda: lanecast.render(scene, outputs=("ids", "t"), **view),
    "render-pinhole": lambda: lanecast.render(scene, camera=dict(eye=(0, 0, 10), distance=1000), **view),
    "render-textbook": lambda: lanecast.render(scene, **view),
    "render-pinhole-textbook": lambda: lanecast.render(scene, camera=dict(eye=(0, 0, 10), distance=1000), **view),
    "render-culled": lambda: lanecast.render(scene, camera=dict(eye=inside, look_at=inside - (0, 0, 1), distance=1e4),
                                             **view),
}
sent = []
def interrupt():
    time.sleep(0.3)
    sent.append(time.perf_counter())
    os.kill(os.getpid(), signal.SIGINT)
threading.Thread(target=interrupt, daemon=True).start()
start = time.perf_counter()
try:
    calls[kind]()
    print("finished after", time.perf_counter() - start)
except KeyboardInterrupt:
    print("interrupted after", time.perf_counter() - sent[0])
print("then", scene.intersect(np.array([[0.0, 0.0, 50.0]]), np.array([[0.0, 0.0, -1.0]]))[0].shape)
"""


@pytest.mark.parametrize("kind, threads", [
    ("intersect", 1), ("intersect", 2), ("occluded", 1), ("cast_rays", 2), ("render", 1), ("render", 2),
    ("render-outputs", 2), ("render-pinhole", 2), ("render-textbook", 2), ("render-pinhole-textbook", 2),
    ("render-culled", 2)])
def test_sigint_raises_keyboard_interrupt_within_the_bound(kind, threads):
    done = run_python(CHILD, kind, threads, prefix=["prlimit", "--as=4000000000"])
    assert done.returncode == 0, done.stderr
    lines = done.stdout.split("\n")
    assert lines[0].startswith("interrupted after "), done.stdout
    assert float(lines[0].split()[-1]) <= BOUND_SECONDS, done.stdout
    assert lines[1] == "then (1,)", done.stdout


FORKED = """
import os
import lanecast
scene = lanecast.load_scene("fig3-18-red-sphere")
before = lanecast.render(scene)
pid = os.fork()
if pid == 0:
    os._exit(0 if (lanecast.render(scene) == before).all() else 1)
child = os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1])
print("child", child, "parent", bool((lanecast.render(scene) == before).all()))
"""


def test_a_forked_child_renders():
    """The render helper thread of the parent does not exist in a child of fork(): the child
    starts its own (else its first render would wait forever; the timeout catches that)."""
    done = run_python(FORKED, timeout=60)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "child 0 parent True", done.stdout
