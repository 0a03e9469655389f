"""The build behind pyproject.toml (docs/design.md §16): CMake builds the target lanecast_python
alone, Release, in a fresh directory under build/, and the module lands in the package directory
as lanecast/__init__<EXT_SUFFIX>. Python loads an extension named __init__ as the package itself,
so `import lanecast` gives the very module the build folder holds (types keep __module__
"lanecast", pickles are the same) next to its stubs __init__.pyi and the PEP 561 marker py.typed.

Environment: CMAKE_BUILD_PARALLEL_LEVEL as for any CMake build; LANECAST_CMAKE_ARGS, extra
configure arguments split on spaces (e.g. -DLANECAST_ISAS=host); CCACHE_* reach the compiler."""
import os
import pathlib
import re
import shutil
import subprocess
import sys
import sysconfig
import tempfile

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent
# setuptools' own build directory, new for each run and removed at its exit: a file dropped from
# the package cannot linger from an earlier build into the wheel, and concurrent installs do not
# share one.
(ROOT / "build").mkdir(exist_ok=True)
SETUPTOOLS_BUILD = tempfile.TemporaryDirectory(prefix="setuptools-", dir=ROOT / "build")


def project_version():
    """The project's one version, CMakeLists.txt's project(lanecast VERSION x.y.z)."""
    found = re.search(r"^project\(lanecast VERSION ([0-9.]+)", (ROOT / "CMakeLists.txt").read_text(), re.M)
    if not found:
        sys.exit("setup.py: no project(lanecast VERSION ...) in CMakeLists.txt")
    return found.group(1)


class CMakeBuild(build_ext):
    """Builds each extension with CMake instead of setuptools' compiler. The CMake directory is
    new for every build (no stale cache from another interpreter) and lies under build/ so that
    ccache with CCACHE_BASEDIR at the clone sees the same relative paths each time."""

    def build_extension(self, ext):
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        with tempfile.TemporaryDirectory(prefix="pip-", dir=ROOT / "build") as work:
            generator = ["-G", "Ninja"] if shutil.which("ninja") else []
            options = ["-DCMAKE_BUILD_TYPE=Release", f"-DPython_EXECUTABLE={sys.executable}",
                       "-DLANECAST_BUILD_PYTHON=ON", "-DLANECAST_BUILD_TESTS=OFF",
                       "-DLANECAST_BUILD_BENCH=OFF", "-DLANECAST_BUILD_EXAMPLES=OFF"]
            extra = os.environ.get("LANECAST_CMAKE_ARGS", "").split()
            subprocess.run(["cmake", "-S", str(ROOT), "-B", work, *generator, *options, *extra], check=True)
            subprocess.run(["cmake", "--build", work, "--target", "lanecast_python"], check=True)
            built = pathlib.Path(work, "python", "lanecast" + sysconfig.get_config_var("EXT_SUFFIX"))
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(built, target)


setup(
    version=project_version(),
    packages=["lanecast"],
    package_dir={"lanecast": "python/lanecast"},
    package_data={"lanecast": ["__init__.pyi", "py.typed"]},
    ext_modules=[Extension("lanecast.__init__", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": SETUPTOOLS_BUILD.name}, "egg_info": {"egg_base": SETUPTOOLS_BUILD.name}},
    zip_safe=False,
)
