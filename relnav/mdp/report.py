"""What ``relnav solve`` reports about a solution, and its JSON text.

:func:`solution_data` is the report (values, optimal actions, unreachable
places); :func:`dumps_indented` writes it exactly as
``json.dumps(obj, indent=2, ensure_ascii=False)`` would, with each string and
number encoded by the json module's C functions and the layout joined in bulk
(the indenting encoder of :mod:`json` runs in Python, several seconds for a
10^5-place solution).
"""
from __future__ import annotations

import json
import math
from typing import Any

from .solve import Solution

try:  # the C implementation when the interpreter has it (CPython does)
    from _json import encode_basestring as _encode_str
except ImportError:  # pragma: no cover
    from json.encoder import py_encode_basestring as _encode_str


def solution_data(world_name: str, sol: Solution) -> dict[str, Any]:
    """The report of ``relnav solve``: per place its value and optimal actions."""
    mdp = sol.mdp
    return {"world": world_name, "gamma": sol.gamma, "states": mdp.states,
            "iterations": sol.vi.iterations, "converged": sol.vi.converged,
            "value": sol.place_values(), "optimal": sol.place_optimal(),
            "unreachable": [mdp.place[s] or mdp.states[s] for s in sol.unreachable]}


def dumps_indented(obj: Any) -> str:
    """``json.dumps(obj, indent=2, ensure_ascii=False)`` for dicts with str keys, lists and scalars."""
    parts: list[str] = []
    _dump(obj, "", parts)
    return "".join(parts)


def _scalar(x: Any) -> str:
    if isinstance(x, str):
        return _encode_str(x)
    if x is None:
        return "null"
    if x is True:
        return "true"
    if x is False:
        return "false"
    if isinstance(x, int):
        return int.__repr__(x)
    if isinstance(x, float):
        if math.isfinite(x):
            return float.__repr__(x)
        return "NaN" if x != x else ("Infinity" if x > 0 else "-Infinity")
    raise TypeError(f"Object of type {type(x).__name__} is not JSON serializable")


def _is_container(x: Any) -> bool:
    return isinstance(x, (dict, list, tuple))


def _dump(obj: Any, indent: str, out: list[str]) -> None:
    inner = indent + "  "
    if isinstance(obj, dict):
        if not obj:
            out.append("{}")
            return
        sep = ",\n" + inner
        if not any(_is_container(v) for v in obj.values()):
            out.append("{\n" + inner)
            out.append(sep.join([_key(k) + ": " + _scalar(v) for k, v in obj.items()]))
            out.append("\n" + indent + "}")
            return
        out.append("{\n" + inner)
        first = True
        for k, v in obj.items():
            if not first:
                out.append(sep)
            first = False
            out.append(_key(k) + ": ")
            if _is_container(v):
                _dump(v, inner, out)
            else:
                out.append(_scalar(v))
        out.append("\n" + indent + "}")
    elif isinstance(obj, (list, tuple)):
        if not obj:
            out.append("[]")
            return
        sep = ",\n" + inner
        if not any(_is_container(v) for v in obj):
            out.append("[\n" + inner + sep.join([_scalar(v) for v in obj]) + "\n" + indent + "]")
            return
        out.append("[\n" + inner)
        first = True
        for v in obj:
            if not first:
                out.append(sep)
            first = False
            if _is_container(v):
                _dump(v, inner, out)
            else:
                out.append(_scalar(v))
        out.append("\n" + indent + "]")
    else:
        out.append(_scalar(obj))


def _key(k: Any) -> str:
    if isinstance(k, str):
        return _encode_str(k)
    # json converts other keys to strings the way it writes them as values
    return _encode_str(json.dumps(k)) if not isinstance(k, bool) else ('"true"' if k else '"false"')
