"""Hand-drawn paths: a file format, validation against a world, and generators
that imitate human sketches and other sub-optimal teachers (experiment E3).

Sketch file format (plain UTF-8 text, read without evaluating anything)::

    # sketches of hotel_h by visitor 3          <- comment ('#' or '%')
    world: hotel_h                              <- optional; must match the world
    r5 r4 r2 r1                                 <- one path per line, start first
    r3, r2, r1                                  <- separators: blanks, ',' or '->'
    r5 -> r4 -> r6 -> r1

Every path line names places of the world; consecutive places must be joined
by a door and the last place must carry the world's goal label.  Errors are
:class:`~relnav.errors.InputError` naming ``file:line``.  Place names are the
world's atoms written plainly (no quotes, no blanks, commas or ``->`` inside).

Generators (pure, seeded):

* :func:`human_sketch` -- a detour through a waypoint, calibrated so that
  lengths are on average about 1.8 x optimal (the ratio the paper reports
  for hand-drawn paths);
* :func:`epsilon_greedy_path` -- each step follows the optimal policy with
  probability ``1 - eps`` and moves to a uniformly drawn neighbour otherwise.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, NamedTuple, Sequence

import numpy as np

from ..errors import InputError
from ..seeding import SeedLike, make_rngs
from ..navigation.percept import adjacency, bfs_distances
from ..prolog_text import atom
from ..world import World

_SEP = re.compile(r"\s*(?:->|,|\s)\s*")
_HEADER = re.compile(r"world\s*:\s*(\S+)\s*\Z")
_NAME = re.compile(r"[^\s,]+")


@dataclass(frozen=True)
class Sketch:
    """One hand-drawn path: the places, start first, and where it was read."""

    places: tuple[str, ...]
    source: str | None = None
    line: int | None = None


class SketchFile(NamedTuple):
    """A parsed sketch file: the world its header names (or None), the header's line, the paths."""

    world: str | None
    line: int | None
    sketches: list[Sketch]


def parse_sketches(text: str, *, source: str | None = None,
                   world: World | None = None) -> tuple[str | None, list[Sketch]]:
    """Parse sketch-file text; returns ``(world name or None, sketches)``.

    With ``world`` every sketch is validated (:func:`validate_sketch`) and a
    ``world:`` header naming another world is an error.
    """
    name, _, out = parse_sketch_file(text, source=source, world=world)
    return name, out


def parse_sketch_file(text: str, *, source: str | None = None,
                      world: World | None = None) -> SketchFile:
    """:func:`parse_sketches`, with the line of the ``world:`` header."""
    name: str | None = None
    header: int | None = None
    out: list[Sketch] = []
    for n, raw in enumerate(text.splitlines(), 1):
        line = raw.strip()
        if not line or line[0] in "#%":
            continue
        m = _HEADER.match(line)
        if m:
            if name is not None or out:
                raise InputError("'world:' must come once, before the paths", path=source, line=n)
            name, header = m.group(1), n
            if world is not None and name != world.name:
                raise InputError(f"sketch file is for world {name!r}, not {world.name!r}", path=source, line=n)
            continue
        places = [p for p in _SEP.split(line) if p]
        for p in places:
            if not _NAME.fullmatch(p) or p == "->":
                raise InputError(f"bad place name {p!r}", path=source, line=n, term=raw)
        sk = Sketch(tuple(places), source, n)
        if world is not None:
            validate_sketch(world, sk.places, source=source, line=n)
        out.append(sk)
    return SketchFile(name, header, out)


def read_sketches(path: str | Path, world: World | None = None) -> list[Sketch]:
    """Read and (with ``world``) validate a sketch file."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read sketch file: {exc}", path=str(p)) from None
    return parse_sketches(text, source=str(p), world=world)[1]


def validate_sketch(world: World, places: Sequence[str], *, source: str | None = None,
                    line: int | None = None) -> None:
    """Raise :class:`InputError` unless ``places`` is a door-connected path ending at a goal."""
    if not places:
        raise InputError("empty path", path=source, line=line)
    for p in places:
        if p not in world.labels:
            raise InputError(f"{p!r} is not a place of world {world.name!r}", path=source, line=line)
    adj = adjacency(world) if len(places) > 1 else {}
    for a, b in zip(places, places[1:]):
        if b not in adj[a]:
            raise InputError(f"no door between {a!r} and {b!r}", path=source, line=line)
    if world.labels[places[-1]] != world.goal_label:
        raise InputError(f"path ends at {places[-1]!r} ({world.labels[places[-1]]}), "
                         f"not at a {world.goal_label} place", path=source, line=line)


def write_sketches(paths: Iterable[Sequence[str]], world_name: str | None = None) -> str:
    """Sketch-file text for ``paths`` (inverse of :func:`parse_sketches`)."""
    lines = ["# relnav sketch file: one path per line, start first"]
    if world_name is not None:
        lines.append(f"world: {world_name}")
    for ps in paths:
        for p in ps:
            if not _NAME.fullmatch(p) or "->" in p:
                raise InputError(f"place {atom(p)} cannot be written in a sketch file")
        lines.append(" ".join(ps))
    return "\n".join(lines) + "\n"


# -- generators ----------------------------------------------------------------

def _bfs_tree(adj, source: str, rng: np.random.Generator) -> dict[str, str | None]:
    """BFS parents from ``source`` with neighbours shuffled (random shortest paths)."""
    parent: dict[str, str | None] = {source: None}
    layer = [source]
    while layer:
        nxt = []
        for u in layer:
            nb = list(adj[u])
            rng.shuffle(nb)
            for v in nb:
                if v not in parent:
                    parent[v] = u
                    nxt.append(v)
        layer = nxt
    return parent


def _path_to(parent, t: str) -> list[str]:
    out = [t]
    while parent[out[-1]] is not None:
        out.append(parent[out[-1]])
    return out[::-1]


def human_sketch(world: World, start: str, *, seed: SeedLike, mean_ratio: float = 1.8) -> list[str]:
    """A path from ``start`` to a goal the way people sketch one: not the shortest.

    Model: draw a target length ratio ``r = 1 + G`` with ``G`` gamma
    distributed (shape 2) with mean ``mean_ratio - 1``; pick a waypoint ``w``
    (preferring corridors and halls, as people do) whose detour
    ``d(start, w) + d(w, goal)`` is closest to ``r * d(start, goal)``; the
    sketch is a shortest path to ``w`` followed by a shortest path from ``w``
    to the nearest goal (random among equal shortest paths).  When the start
    is a goal the sketch is ``[start]``.  Raises :class:`InputError` when no
    goal is reachable.
    """
    if start not in world.labels:
        raise InputError(f"start {start!r} is not a place of world {world.name!r}")
    if mean_ratio < 1:
        raise InputError(f"mean_ratio must be >= 1, got {mean_ratio}")
    (rng,) = make_rngs(seed, 1)
    adj = adjacency(world)
    dg = bfs_distances(adj, world.goals())
    if start not in dg:
        raise InputError(f"no goal is reachable from {start!r} in world {world.name!r}")
    d0 = dg[start]
    if d0 == 0:
        return [start]
    tree_s = _bfs_tree(adj, start, rng)
    ds = bfs_distances(adj, [start])
    r = 1.0 + rng.gamma(2.0, (mean_ratio - 1.0) / 2.0) if mean_ratio > 1 else 1.0
    want = r * d0
    cand = sorted(p for p in tree_s if p in dg)
    pref = {"hPass": 0.0, "vPass": 0.0, "main": 0.0, "ro": 0.5, "eExit": 0.5}
    score = np.array([abs(ds[p] + dg[p] - want) + pref[world.labels[p]] for p in cand])
    best = np.flatnonzero(score <= score.min() + 1e-9)
    w = cand[int(best[int(rng.integers(len(best)))])]
    first = _path_to(tree_s, w)
    # shortest path from w to its nearest goal, random among equals
    tree_w = _bfs_tree(adj, w, rng)
    goals = [g for g in world.goals() if g in tree_w]
    gd = min(len(_path_to(tree_w, g)) for g in goals)
    g = [g for g in goals if len(_path_to(tree_w, g)) == gd]
    second = _path_to(tree_w, g[int(rng.integers(len(g)))])
    return first + second[1:]


def epsilon_greedy_path(world: World, start: str, *, eps: float, seed: SeedLike,
                        max_steps: int | None = None) -> list[str]:
    """A sub-optimal teacher: optimal moves with probability ``1 - eps``, random ones otherwise.

    An optimal move goes to a uniformly drawn neighbour one door closer to
    the nearest goal.  After ``max_steps`` moves (default ``10 * places``)
    without reaching a goal the path is completed optimally, so it always
    ends at a goal.  Raises :class:`InputError` when no goal is reachable.
    """
    if start not in world.labels:
        raise InputError(f"start {start!r} is not a place of world {world.name!r}")
    if not 0.0 <= float(eps) <= 1.0:
        raise InputError(f"eps must be in [0, 1], got {eps!r}")
    (rng,) = make_rngs(seed, 1)
    adj = adjacency(world)
    dg = bfs_distances(adj, world.goals())
    if start not in dg:
        raise InputError(f"no goal is reachable from {start!r} in world {world.name!r}")
    limit = 10 * len(world.labels) if max_steps is None else int(max_steps)
    path = [start]
    cur = start
    while dg[cur] > 0:
        if len(path) - 1 < limit and rng.random() < eps:
            nb = adj[cur]
        else:
            nb = [n for n in adj[cur] if dg.get(n, -1) == dg[cur] - 1]
        cur = nb[int(rng.integers(len(nb)))]
        path.append(cur)
    return path
