"""pyproject.toml lists every folder that setuptools would see as a package (data folders
too), so that installing relnav prints no "package would be ignored" warnings, and every
shipped data file is covered by a package-data pattern."""
from __future__ import annotations

import fnmatch
from pathlib import Path

import pytest

tomllib = pytest.importorskip("tomllib")

REPO = Path(__file__).resolve().parent.parent
CONF = tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))["tool"]["setuptools"]


def _folder(package: str) -> Path:
    best = max((k for k in CONF["package-dir"] if package == k or package.startswith(k + ".")), key=len)
    rest = package[len(best):].lstrip(".")
    return REPO / CONF["package-dir"][best] / Path(*rest.split(".")) if rest else REPO / CONF["package-dir"][best]


def _subfolders(package: str):
    for d in sorted(_folder(package).iterdir()):
        if d.is_dir() and d.name.isidentifier() and d.name != "__pycache__" and any(
                f.is_file() for f in d.iterdir()):
            yield f"{package}.{d.name}", d


def test_every_folder_inside_a_package_is_listed():
    listed = set(CONF["packages"])
    missing = [name for pkg in listed for name, _ in _subfolders(pkg) if name not in listed]
    assert not missing, f"add to [tool.setuptools] packages: {missing}"


def test_every_data_file_of_a_data_folder_is_package_data():
    data = CONF["package-data"]
    for pkg in CONF["packages"]:
        folder = _folder(pkg)
        if (folder / "__init__.py").exists():
            continue
        files = [f.name for f in folder.iterdir() if f.is_file()]
        pats = data.get(pkg, [])
        uncovered = [f for f in files if not any(fnmatch.fnmatch(f, p) for p in pats)]
        assert not uncovered, f"{pkg}: not package data: {uncovered}"
