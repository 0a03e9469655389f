"""Thread counts and threads that cannot be started (docs/design.md §17): one range,
0..lanecast.MAX_THREADS, for render and the queries as for the library and the tool; a render
whose threads cannot be started raises MemoryError, and the interpreter goes on."""
import os
import subprocess
import sys
import textwrap

import pytest

import lanecast


def test_one_documented_maximum():
    assert lanecast.MAX_THREADS == 1024


def test_one_default_all_cores():
    """threads=0 (all cores) is the default of every call that casts rays."""
    for call in (lanecast.render, lanecast.Scene.intersect, lanecast.Scene.occluded, lanecast.Scene.cast_rays):
        signature = call.__doc__.split("\n")[0]
        assert "threads: int = 0" in signature, signature


# In a child under RLIMIT_AS (1 GB: a few hundred threads' stacks), so that a count let through
# by mistake fails to start its threads there instead of loading the machine.
OUT_OF_RANGE = textwrap.dedent("""
    import sys
    import numpy as np
    import lanecast
    threads = int(sys.argv[1])
    scene = lanecast.load_scene("fig3-18-red-sphere")
    o, d = np.array([[0.0, 0.0, 200.0]]), np.array([[0.0, 0.0, -1.0]])
    for call in (lambda: lanecast.render(scene, threads=threads), lambda: scene.intersect(o, d, threads=threads),
                 lambda: scene.occluded(o, d, threads=threads),
                 lambda: scene.cast_rays(np.hstack([o, d]), threads=threads)):
        try:
            call()
            print("no exception")
        except ValueError as e:
            print("ValueError:", e)
    print("then", lanecast.render(scene, threads=1)[100, 100].tolist())
""")


def run_python(script, *args, prefix=(), timeout=None):
    """Runs `script` with this very module; numpy's BLAS starts no threads at import."""
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.abspath(lanecast.__file__)), OPENBLAS_NUM_THREADS="1")
    return subprocess.run([*prefix, sys.executable, "-c", script, *map(str, args)], capture_output=True, text=True,
                          env=env, timeout=timeout)


@pytest.mark.parametrize("threads", [10**5, lanecast.MAX_THREADS + 1, -1])
def test_a_thread_count_out_of_range_raises_and_the_interpreter_goes_on(threads):
    done = run_python(OUT_OF_RANGE, threads, prefix=["prlimit", "--as=1000000000"])
    assert done.returncode == 0, done.stderr
    message = f"ValueError: threads: must be from 0 (all cores) to 1024, got {threads}"
    assert done.stdout.splitlines() == [message] * 4 + ["then [255, 0, 0]"], done.stdout + done.stderr


# Run as "nobody" under RLIMIT_NPROC = 1 (root is exempt from the limit): the first line says
# whether the limit binds here; then a render on 2 threads must raise, one on all cores fall back.
UNDER_NPROC = textwrap.dedent("""
    try:
        import lanecast
    except ImportError:  # a build tree that nobody may not enter (a clone in a 0700 mktemp -d)
        print("unreachable")
        raise SystemExit(0)
    import threading
    try:
        threading.Thread(target=lambda: None).start()
        print("not enforced")
        raise SystemExit(0)
    except RuntimeError:
        print("enforced")
    scene = lanecast.load_scene("fig3-18-red-sphere")
    try:
        lanecast.render(scene, threads=2)
        print("no exception")
    except MemoryError as e:
        print("MemoryError:", e)
    print("fallback", lanecast.render(scene, threads=0)[100, 100].tolist())
""")


def test_a_render_whose_threads_cannot_start_raises_and_the_interpreter_goes_on():
    prefix = ["prlimit", "--nproc=1"]
    if os.geteuid() == 0:
        prefix = ["setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"] + prefix
    done = run_python(UNDER_NPROC, prefix=prefix)
    lines = done.stdout.splitlines()
    if lines[:1] == ["unreachable"]:
        pytest.skip("nobody cannot import the module from this build tree (a parent directory is closed to others)")
    if lines[:1] == ["not enforced"]:
        pytest.skip("RLIMIT_NPROC does not refuse threads for this user here")
    assert done.returncode == 0, done.stderr
    assert lines == ["enforced",
                     "MemoryError: render: cannot start 2 threads (1 could be started): Resource temporarily unavailable",
                     "fallback [255, 0, 0]"], done.stdout + done.stderr
