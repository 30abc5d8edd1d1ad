"""Imports follow the layers written down in ``relnav/__init__.py``.

Every module of the installed package (``relnav``, ``relnav.bridge``,
``relnav.experiments``) is parsed with :mod:`ast`; every import -- at module
level or inside a function -- of another relnav module must go to a layer above
the importer's (or stay inside the importer's subpackage), never to a command-line
module (except from ``relnav.cli``, which wires them together).
"""
from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

import relnav

ROOT = Path(relnav.__file__).resolve().parent.parent
#: Top (imported by all) to bottom; units on one line are peers and may not import each other.
LAYERS = (
    ("relnav.errors",),
    ("relnav.facade", "relnav.files", "relnav.prolog_text", "relnav.stats", "relnav.progress",
     "relnav.prolog", "relnav.cliargs"),
    ("relnav.world", "relnav.seeding", "relnav"),
    ("relnav.bridge", "relnav.world_lines"),
    ("relnav.loading",),
    ("relnav.catalog", "relnav.mdp", "relnav.tilde", "relnav.tr"),
    ("relnav.navigation",),
    ("relnav.buildings", "relnav.rl"),
    ("relnav.policies",),
    ("relnav.sim", "relnav.viz"),
    ("relnav.envs", "relnav.api", "relnav.experiments"),
)
CLI_ROOT = "relnav.cli"
HEAVY = ("numpy", "scipy", "matplotlib", "networkx", "pyswip")


def _modules() -> dict[str, Path]:
    out = {}
    for folder, pkg in ((ROOT / "relnav", "relnav"), (ROOT / "bridge", "relnav.bridge"),
                        (ROOT / "experiments", "relnav.experiments"), (ROOT / "prolog", "relnav.prolog")):
        for f in folder.rglob("*.py"):
            if "tests" in f.relative_to(folder).parts:
                continue
            parts = list(f.relative_to(folder).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts = parts[:-1]
            out[".".join([pkg, *parts])] = f
    return out


MODULES = _modules()


def is_cli(mod: str) -> bool:
    return mod.rsplit(".", 1)[-1] == "cli" or mod == "relnav.demo"


def unit_of(mod: str) -> str:
    units = [u for layer in LAYERS for u in layer]
    best = max((u for u in units if mod == u or (u != "relnav" and mod.startswith(u + "."))),
               key=len, default=None)
    if best is None:
        raise AssertionError(f"{mod} is in no layer of relnav/__init__.py: add it")
    return best


def layer_of(mod: str) -> int:
    u = unit_of(mod)
    return next(i for i, layer in enumerate(LAYERS) if u in layer)


def imports_of(mod: str) -> list[tuple[int, str]]:
    """(line, imported relnav module) for every import in ``mod``, at any depth."""
    path = MODULES[mod]
    tree = ast.parse(path.read_text(encoding="utf-8"))
    package = mod if path.name == "__init__.py" else mod.rsplit(".", 1)[0]
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[:len(base) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module
            subs = [f"{target}.{a.name}" for a in node.names if f"{target}.{a.name}" in MODULES]
            out += [(node.lineno, s) for s in subs] or [(node.lineno, target)]
    return [(line, t) for line, t in out if t == "relnav" or t.startswith("relnav.")]


def violations(mod: str) -> list[str]:
    bad = []
    for line, target in imports_of(mod):
        where = f"{MODULES[mod].name}:{line}: {mod} imports {target}"
        if target not in MODULES and not any(target.startswith(m + ".") for m in MODULES):
            continue  # an attribute path such as relnav.tilde.export.X resolved to its module below
        if is_cli(target):
            if mod != CLI_ROOT:
                bad.append(f"{where} (a command-line module; only {CLI_ROOT} imports those)")
            continue
        if is_cli(mod):
            continue  # command lines may import any library module
        if unit_of(mod) == unit_of(target) and unit_of(mod) != "relnav":
            continue  # inside one subpackage
        if layer_of(target) >= layer_of(mod):
            bad.append(f"{where} (layer {layer_of(target) + 1} from layer {layer_of(mod) + 1})")
    return bad


def test_every_module_is_in_a_layer():
    for mod in MODULES:
        if not is_cli(mod):
            layer_of(mod)


def test_layers_are_written_down_in_the_package_docstring():
    doc = relnav.__doc__
    pos = [doc.index(f"``{u}``") for layer in LAYERS for u in layer if u != "relnav"]
    assert pos == sorted(pos), "relnav/__init__.py lists the layers in another order"


@pytest.mark.parametrize("mod", sorted(MODULES))
def test_imports_follow_the_layers(mod):
    assert violations(mod) == []


def test_the_checker_sees_function_level_and_relative_imports(tmp_path, monkeypatch):
    assert "relnav.navigation.runs" in [t for _, t in imports_of("relnav.sim.robot")]
    bad = tmp_path / "bad.py"
    bad.write_text("from ..errors import InputError\n\n"
                   "def f():\n    from relnav.experiments import common\n    from relnav.tr import cli\n")
    monkeypatch.setitem(MODULES, "relnav.mdp.bad", bad)
    found = violations("relnav.mdp.bad")
    assert len(found) == 2 and "relnav.experiments.common" in found[0] and "relnav.tr.cli" in found[1]


def test_only_the_bridge_imports_pyswip():
    users = []
    for mod, path in MODULES.items():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            names = ([a.name for a in node.names] if isinstance(node, ast.Import)
                     else [node.module or ""] if isinstance(node, ast.ImportFrom) and not node.level
                     else [])
            if any(n == "pyswip" or n.startswith("pyswip.") for n in names):
                users.append(mod)
    assert users and all(unit_of(m) == "relnav.bridge" for m in users), users


def test_building_the_parser_imports_nothing_heavy():
    code = ("import sys, relnav.cli as c; c.build_parser(); "
            f"print(','.join(m for m in {HEAVY!r} if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""


def test_literal_choices_of_the_command_lines_are_the_library_s():
    from relnav.buildings import cli as buildings_cli
    from relnav.buildings.generator import CORRIDORS

    assert buildings_cli.CORRIDORS == CORRIDORS
