"""Package façades that import on first use (PEP 562).

A package lists its public names by submodule; ``from relnav.navigation import
navigate`` then imports :mod:`relnav.navigation.executor` at that moment, and
importing the package alone (as its command-line module does) imports nothing else.
So ``relnav --help`` never loads numpy, networkx or Prolog.

Usage, in a package's ``__init__.py``::

    __getattr__, __dir__, __all__ = lazy_facade(__name__, {"executor": ("navigate",)})
"""
from __future__ import annotations

import importlib
import sys
from typing import Callable, Iterable, Mapping


def lazy_facade(package: str, exports: Mapping[str, Iterable[str]]
                ) -> tuple[Callable[[str], object], Callable[[], list[str]], list[str]]:
    """``(__getattr__, __dir__, __all__)`` for ``package`` exporting ``exports[sub]`` from
    its submodule ``sub``; each name is imported once, on first access."""
    home = {name: sub for sub, names in exports.items() for name in names}

    def __getattr__(name: str) -> object:
        sub = home.get(name)
        if sub is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(f"{package}.{sub}"), name)
        setattr(sys.modules[package], name, value)
        return value

    def __dir__() -> list[str]:
        return sorted(set(vars(sys.modules[package])) | set(home))

    return __getattr__, __dir__, sorted(home)
