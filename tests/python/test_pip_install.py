"""`pip install` as a newcomer runs it (README "Python", docs/design.md §16): a fresh venv with
Debian's packages (--system-site-packages), `pip install --no-build-isolation` of this clone with
no index (offline: setuptools, numpy and pybind11 must come from Debian), then, from a directory
outside the clone and without the build folder on PYTHONPATH: the package imports from the venv,
its metadata version is the module's, a tiny scene renders, and the installed stubs pass mypy's
stubtest and are found by mypy through py.typed. Compiles the module (ccache makes a rerun fast)."""
import os
import pathlib
import subprocess
import sys
import textwrap

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
ALLOWLIST = pathlib.Path(__file__).with_name("stubtest_allowlist.txt")


def run(args, cwd, env):
    done = subprocess.run([str(a) for a in args], cwd=cwd, env=env, capture_output=True, text=True)
    assert done.returncode == 0, f"{' '.join(map(str, args))}:\n{done.stdout}\n{done.stderr}"
    return done.stdout


@pytest.fixture(scope="module")
def venv(tmp_path_factory):
    """(python of the venv with lanecast installed, a directory outside the clone, environment)."""
    base = tmp_path_factory.mktemp("pip")
    # No PYTHONPATH (CTest points it at the build folder) and no pip settings from the host
    # (a find-links or index would hide a package the offline install lacks).
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH" and not k.startswith("PIP_")}
    env.update(PIP_CONFIG_FILE=os.devnull, PIP_DISABLE_PIP_VERSION_CHECK="1")
    run([sys.executable, "-m", "venv", "--system-site-packages", base / "venv"], base, env)
    python = base / "venv" / "bin" / "python"
    run([python, "-m", "pip", "install", "--no-build-isolation", "--no-index", "--no-cache-dir", ROOT], base, env)
    work = base / "outside"
    work.mkdir()
    return python, work, env


def test_imports_from_the_venv_with_the_project_version(venv):
    python, work, env = venv
    script = textwrap.dedent("""
        import importlib.metadata, importlib.resources, sys
        import numpy as np, lanecast
        assert lanecast.__file__.startswith(sys.prefix), lanecast.__file__
        assert importlib.metadata.version("lanecast") == lanecast.version, lanecast.version
        assert (importlib.resources.files("lanecast") / "py.typed").is_file()
        scene = lanecast.Scene(np.array([[0.0, 0.0, 0.0, 2.0]]))
        image = lanecast.render(scene, hres=4, vres=4, pixel_size=1.0)
        assert image.shape == (4, 4, 3) and image.dtype == np.uint8 and image[1:3, 1:3].all()
        print(lanecast.version)
        """)
    version = run([python, "-c", script], work, env).strip()
    cmake = (ROOT / "CMakeLists.txt").read_text()
    assert f"project(lanecast VERSION {version} " in cmake


def test_installed_stubs_pass_stubtest(venv):
    python, work, env = venv
    run([python, "-m", "mypy.stubtest", "lanecast", "--allowlist", ALLOWLIST], work, env)


def test_mypy_reads_the_installed_stubs(venv):
    python, work, env = venv
    use = work / "use.py"
    use.write_text(textwrap.dedent("""
        import pathlib
        from typing import assert_type
        import numpy as np, numpy.typing as npt, lanecast
        scene = lanecast.load_scene(pathlib.Path("scene.json"))
        ids, t = scene.intersect(np.zeros((1, 3)), np.ones((1, 3)), precision="double")
        assert_type(t, npt.NDArray[np.float64])
        assert_type(lanecast.render(scene), npt.NDArray[np.uint8])
        assert_type(scene.cast_rays(np.zeros((1, 6)), points=True).points, npt.NDArray[np.float32 | np.float64] | None)
        """))
    run([python, "-m", "mypy", "--strict", "--no-incremental", use], work, env)
