"""python/lanecast/__init__.pyi against the module under test (stubs_check.py): the same public
names, parameters, defaults and docstrings. The installed package's stubs are checked by
test_pip_install.py (mypy's stubtest, and mypy finding them through py.typed)."""
import pathlib

import lanecast

from stubs_check import mismatches

STUB = pathlib.Path(__file__).resolve().parents[2] / "python" / "lanecast" / "__init__.pyi"


def test_stub_matches_module():
    assert mismatches(lanecast, STUB) == []
