"""The package façades: every exported name resolves, lazily, and their doctests pass."""
import doctest
import importlib
import subprocess
import sys

import types

import pytest

FACADES = ("relnav.navigation", "relnav.buildings", "relnav.mdp", "relnav.rl")


@pytest.mark.parametrize("name", FACADES)
def test_every_exported_name_resolves(name):
    pkg = importlib.import_module(name)
    assert pkg.__all__ == sorted(pkg.__all__)
    for attr in pkg.__all__:
        assert not isinstance(getattr(pkg, attr), types.ModuleType), attr
        assert attr in dir(pkg)
    with pytest.raises(AttributeError, match="no attribute"):
        getattr(pkg, "no_such_name")


@pytest.mark.parametrize("name", FACADES)
def test_importing_a_facade_imports_no_submodule(name):
    code = f"import sys, {name}; print(sorted(m for m in sys.modules if m.startswith('{name}.')))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_top_level_facade_is_lazy():
    import relnav

    assert set(relnav.__all__) == {"RelnavError", "compare", "learn_policy", "load_world", "navigate"}
    code = "import sys, relnav; print(sorted(m for m in sys.modules if m.startswith('relnav.')))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "['relnav.errors', 'relnav.facade']"


@pytest.mark.parametrize("name", ("relnav.mdp", "relnav.api"))
def test_doctests(name):
    res = doctest.testmod(importlib.import_module(name))
    assert res.attempted > 0 and res.failed == 0
