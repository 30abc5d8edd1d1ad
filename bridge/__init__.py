"""relnav.bridge: the only package that imports pyswip (see :mod:`relnav.bridge.engine`)."""
from .engine import Engine, ReadTerm, get_engine, PROLOG_DIR

__all__ = ["Engine", "ReadTerm", "get_engine", "PROLOG_DIR"]
