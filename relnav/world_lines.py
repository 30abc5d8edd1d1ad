"""Reading a world file whose every line is one plain fact, without Prolog.

Most world files (every file relnav writes, most imported ones) hold one fact a
line, in the plainest Prolog form::

    % a comment line
    ro(r5).
    con(r4, r5).
    rect(r4, 10.0, 2.0, 14.0, 5.0).

:func:`read_plain_world` sorts the lines, so that the lines of each fact name
are one slice, splits each slice into argument columns with one regular
expression, and runs every world check of :func:`relnav.loading.read_world`
on the columns (the vocabulary of :data:`relnav.world.WORLD_FACTS`, the
kind of each argument, one label per place, every named place declared, no
door from a place to itself, at most one ``pos/3`` and one ``rect/5`` per place,
the single facts stated once, at least one place).  It answers ``None``, and
the caller reads the file with the Prolog reader instead, as soon as a line is
not in the plain form *or* any check fails: errors, and their messages naming
file, line and term, always come from that one reader.

The plain form, chosen so that its meaning under SWI-Prolog's ``read_term/3``
is the obvious one (``tests/test_world_lines.py`` checks the two readers agree):

* a line is blank, a ``%`` comment, or ``name(Arg, ...).`` starting the line,
  with spaces or tabs allowed around the arguments and after the full stop,
  nothing else (no second clause on the line, no trailing comment);
* an atom is unquoted (``[a-z][A-Za-z0-9_]*``; operators such as ``is`` or
  ``dynamic`` read as plain atoms there) or quoted without escapes, quotes,
  backslashes or control characters inside;
* an integer has at most 15 digits (``-`` allowed); a float has a fraction
  and/or an exponent (``1.5``, ``-2.0e-3``, ``1e5``), at most 20 digits before
  and after the point and 3 in the exponent.  Integers become floats where a
  number is expected; such floats are decoded exactly as Prolog decodes them
  (correct rounding).
"""
from __future__ import annotations

import gc
import math
import re
from bisect import bisect_left
from operator import eq
from pathlib import Path

from .world import FLOOR_BOUND, LABELS, WORLD_FACTS, WORLD_SINGLE_FACTS, World

_ATOM = r"([a-z][A-Za-z0-9_]*|'(?:[ -&(-\[\]-~]|[^\x00-\x9f\u2028\u2029])*')"
_INT = r"(-?[0-9]{1,15})"
_NUM = (r"(-?(?:[0-9]{1,20}\.[0-9]{1,20}(?:[eE][+-]?[0-9]{1,3})?|[0-9]{1,20}[eE][+-]?[0-9]{1,3}"
        r"|[0-9]{1,15}))")
_ARG = {"place": _ATOM, "name": _ATOM, "label": _ATOM, "floor": _INT,
        "number": _NUM, "probability": _NUM}
_SP = r"[ \t]*"


def _patterns() -> dict[str, tuple[re.Pattern, tuple[str, ...]]]:
    """Per fact name: the pattern of its lines (one group per argument) and its kinds."""
    out = {}
    for name, kinds in WORLD_FACTS.items():
        if not all(k in _ARG for k in kinds):   # pragma: no cover - a new kind needs a pattern
            raise AssertionError(f"no plain pattern for the arguments of {name}")
        args = (_SP + "," + _SP).join(_ARG[k] for k in kinds)
        out[name] = (re.compile(r"^" + re.escape(name) + r"\(" + _SP + args + _SP
                                + r"\)\.[ \t\r]*$", re.M), kinds)
    return out


_FACTS = _patterns()
_BLANK = re.compile(r"^[ \t\r]*(?:%[^\n\x00]*)?$", re.M)


def _unquote(col: list[str]) -> list[str]:
    return [a[1:-1] if a[:1] == "'" else a for a in col]


def _in_range(x: float) -> bool:
    return -1.0e308 <= x <= 1.0e308              # the Prolog reader's bound (NaN fails it)


def _floats(col: list[str]) -> list[float] | None:
    xs = list(map(float, col))
    if not all(map(_in_range, xs)):
        return None
    if 0.0 in xs:                                # Prolog reads the integer -0 as 0, so 0.0
        xs = [0.0 if x == 0.0 and not any(c in t for c in ".eE") else x for x, t in zip(xs, col)]
    return xs


def _columns(lines: list[str], quoted: bool) -> dict[str, list[list[str]]] | None:
    """Per fact name its argument columns; ``None`` unless every line is plain.

    ``lines`` is sorted, so the lines of each fact name are one slice (they
    all start with ``name(``) and every other line must be blank or a comment.
    """
    cols: dict[str, list[list[str]]] = {}
    ranges = []
    for name, (pattern, kinds) in _FACTS.items():
        lo = bisect_left(lines, name + "(")
        hi = bisect_left(lines, name + ")", lo)     # ")" follows "(": the slice of "name(..."
        if lo == hi:
            cols[name] = [[] for _ in kinds]
            continue
        # split gives, per line, the text before it ("" or the newline) and its groups
        parts = pattern.split("\n".join(lines[lo:hi]))
        k = len(kinds) + 1
        if len(parts) != (hi - lo) * k + 1 or parts[0] or parts[-1] or \
                parts[k:-1:k].count("\n") != hi - lo - 1:
            return None
        ranges.append((lo, hi))
        cs = [parts[i::k] for i in range(1, k)]
        if quoted:
            cs = [_unquote(c) if kind in ("place", "name", "label") else c for c, kind in zip(cs, kinds)]
        cols[name] = cs
    ranges.sort()
    rest, at = [], 0
    for lo, hi in ranges:
        rest += lines[at:lo]
        at = hi
    rest += lines[at:]
    if rest and len(_BLANK.findall("\n".join(rest))) != len(rest):
        return None
    return cols


def read_plain_world(path: Path) -> World | None:
    """The world of a plain world file (see the module docstring), or ``None``."""
    # the cyclic collector would walk the growing heap again and again while the
    # columns are built (a third of the time); nothing here makes a cycle
    enabled = gc.isenabled()
    gc.disable()
    try:
        return _read_plain_world(path)
    finally:
        if enabled:
            gc.enable()


def _read_plain_world(path: Path) -> World | None:
    try:
        text = path.read_bytes().decode("utf-8-sig")
    except (OSError, UnicodeDecodeError):
        return None
    lines = text.split("\n")
    lines.sort()
    cols = _columns(lines, "'" in text)
    if cols is None:
        return None
    places, lab = [], []
    for label in LABELS:
        (ps,) = cols[label]
        places += ps
        lab += [label] * len(ps)
    if not places:
        return None
    labels = dict(zip(places, lab))
    if len(labels) != len(places) and not all(map(eq, map(labels.__getitem__, places), lab)):
        return None                       # a place with two labels
    door_a, door_b = cols["con"]
    floor_p, floor_f = cols["floor"]
    pos_p, *pos_xy = cols["pos"]
    rect_p, *rect_xy = cols["rect"]
    single = {}
    for name in WORLD_SINGLE_FACTS:
        (vals,) = cols[name]
        if len(vals) > 1:
            return None
        single[name] = vals[0] if vals else None
    start, goal, prob_text = single["start"], single["goal_label"], single["success_probability"]
    named = set(door_a).union(door_b, floor_p, pos_p, rect_p, [start] if start is not None else ())
    if not named <= labels.keys() or any(map(eq, door_a, door_b)):
        return None
    if goal is not None and goal not in LABELS:
        return None
    floors_i = list(map(int, floor_f))
    if floors_i and max(map(abs, floors_i)) > FLOOR_BOUND:
        return None
    if len(set(pos_p)) != len(pos_p) or len(set(rect_p)) != len(rect_p):
        return None
    pos_v = [_floats(c) for c in pos_xy]
    rect_v = [_floats(c) for c in rect_xy]
    if any(v is None for v in pos_v + rect_v):
        return None
    prob = None
    if prob_text is not None:
        prob = float(prob_text)
        if not (math.isfinite(prob) and 0.0 < prob <= 1.0):
            return None
    order = sorted(labels)
    floors: dict[str, list[int]] = {}
    for p, f in zip(floor_p, floors_i):
        floors.setdefault(p, []).append(f)
    rect_of = dict(zip(rect_p, zip(*rect_v))) if rect_p else {}
    pos_of = dict(zip(pos_p, zip(*pos_v))) if pos_p else {}
    # a place's coordinates: its pos/3, else the centre of its rect/5
    centre = {}
    if rect_p:
        x0, y0, x1, y1 = rect_v
        centre = dict(zip(rect_p, zip([(a + b) / 2 for a, b in zip(x0, x1)],
                                      [(a + b) / 2 for a, b in zip(y0, y1)])))
    centre.update(pos_of)
    coords = {p: centre[p] for p in order if p in centre}
    edges = sorted({(a, b) if a < b else (b, a) for a, b in zip(door_a, door_b)})
    return World(name=single["world"] or path.stem,
                 labels=dict(zip(order, map(labels.__getitem__, order))),
                 edges=tuple(edges),
                 floors={p: (fs[0],) if len(fs) == 1 else tuple(sorted(set(fs)))
                         for p in order if (fs := floors.get(p)) is not None},
                 coords=coords, rects={p: rect_of[p] for p in order if p in rect_of},
                 start=start, goal_label=goal or "main",
                 success_probability=prob, source=str(path))
