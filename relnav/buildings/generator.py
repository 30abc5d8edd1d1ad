"""Random but plausible buildings, from a handful of areas up to 10^5 places.

:func:`generate_building` lays out every floor the same way (a comb):

* a *spine* corridor running north along ``x in [0, 3]``, cut into ``S``
  segments of 12 m (``hPass``, names ``f<F>_s<k>``), consecutive segments
  joined;
* at every spine segment ``k`` a *wing* corridor running east at
  ``y in [12k+5, 12k+7]``, cut into 6 m segments (``hPass``,
  ``f<F>_w<k>_<j>``); wing lengths vary at random;
* *rooms* (``ro``, ``f<F>_r<k>_<j><s|n>``) of 6 m x 5 m south and north of the
  wing segments, each with a door to its segment; the room slots are filled
  at random, and now and then two neighbouring rooms are joined (a suite);
* *emergency exits* (``eExit``, ``f<F>_x<k>``) at the east end of some wings;
* with several floors: staircases west of spine segments ``0, 8, 16, ...``,
  one ``vPass`` flight per pair of consecutive floors (``st<k>_<F>``, on
  floors ``F`` and ``F+1``, joined to the spine segment on both), and
  elevators west of segments ``4, 12, ...`` (or segment ``S-1`` for short
  spines), one ``vPass`` place serving every floor (``el<k>``);
* one entrance hall ``entrance`` (``main``) south of the ground floor's first
  spine segment.

That is the default, ``corridors="segments"``; ``"junctions"`` keeps each
wing whole (one place ``f<F>_w<k>``, rooms and exit on it) and
``"corridors"`` also makes a floor's spine one place (``f<F>_s``): the
coarser the cut, the more a place's label and its neighbours' labels tell
about the way out.

Floors are stacked (same plan coordinates); ``floor/2`` is given for every
place, ``rect/5`` for every place; places joined by a door touch along a
boundary segment, and places sharing a floor do not overlap.  The number of
places is exactly ``n_places``.  All randomness comes from ``seed``.
"""
from __future__ import annotations

import dataclasses
import math

import numpy as np

from ..errors import InputError
from ..seeding import SeedLike, make_rngs
from ..world import World

SPINE_LEN = 12.0
SEG_LEN = 6.0
SUITE_P = 0.08
#: How corridors become places: ``"segments"`` cuts the spine at every wing and the wings into
#: 6 m segments (a metric topological map); ``"junctions"`` cuts the spine at every wing and
#: keeps each wing whole; ``"corridors"`` makes every straight corridor one place (a floor's
#: spine, each wing), the paper's areas.  The plan (floors, spine length, staircases, elevators,
#: number of exits) is the same in all three; rooms take the places a coarser cut leaves.
CORRIDORS = ("segments", "junctions", "corridors")


def auto_floors(n_places: int) -> int:
    """Default number of floors for a building of ``n_places`` places."""
    return max(1, min(n_places // 12, round(math.sqrt(n_places) / 6)))


def generate_building(n_places: int, *, floors: int | None = None, seed: SeedLike,
                      name: str | None = None, start: str | None = "auto",
                      corridors: str = "segments") -> World:
    """A random building of exactly ``n_places`` places (see the module docstring).

    ``floors`` defaults to :func:`auto_floors`; ``seed`` (int, SeedSequence or
    Generator) makes the result reproducible; ``start`` is ``"auto"`` (a room
    far from the entrance, drawn with the same seed), ``None`` (no start/1)
    or a place name; ``corridors`` how corridors become places (see
    :data:`CORRIDORS`).  Raises :class:`InputError` when ``n_places`` is too
    small for the number of floors.
    """
    if isinstance(n_places, bool) or not isinstance(n_places, (int, np.integer)) or n_places < 4:
        raise InputError(f"n_places must be an int >= 4, got {n_places!r}")
    n = int(n_places)
    if floors is None:
        floors = auto_floors(n)
    if isinstance(floors, bool) or not isinstance(floors, (int, np.integer)) or floors < 1:
        raise InputError(f"floors must be a positive int, got {floors!r}")
    (rng,) = make_rngs(seed, 1)
    if corridors not in CORRIDORS:
        raise InputError(f"corridors must be one of {CORRIDORS}, got {corridors!r}")
    w = _generate(n, int(floors), rng, name or f"building_{n}", corridors)
    if start == "auto":
        start = _pick_start(w, rng)
    elif start is not None and start not in w.labels:
        raise InputError(f"start {start!r} is not a place of the generated building")
    if start is not None:
        w = dataclasses.replace(w, start=start)
    return w


def _plan(n: int, F: int) -> tuple[int, list[int], list[int], int]:
    """Spine length S, stair and elevator positions, exits per floor for the budget."""
    p = n / F
    S = max(1, round(math.sqrt(p / 8)))
    while True:
        stairs = list(range(0, S, 8)) if F > 1 else []
        elev = (list(range(4, S, 8)) or ([S - 1] if S >= 2 else [])) if F > 1 else []
        shafts = len(stairs) * (F - 1) + len(elev)
        exits = 0 if n < 8 else min(S, 1 + S // 4)
        fixed = F * S + shafts + 1 + exits * F
        if n - fixed >= F * S:
            return S, stairs, elev, exits
        if exits and n - fixed + F * exits >= F * S:
            return S, stairs, elev, 0
        if S == 1:
            need = 2 * F + len(stairs) * (F - 1) + 1
            raise InputError(f"{n} places are too few for {F} floors (need at least {need})")
        S -= 1


def _generate(n: int, F: int, rng: np.random.Generator, name: str, corridors: str) -> World:
    S, stairs, elev, exits = _plan(n, F)
    labels: dict[str, str] = {}
    floors: dict[str, tuple[int, ...]] = {}
    rects: dict[str, tuple[float, float, float, float]] = {}
    edges: list[tuple[str, str]] = []

    def add(p: str, lab: str, fl: tuple[int, ...], r: tuple[float, float, float, float]) -> None:
        labels[p] = lab
        floors[p] = fl
        rects[p] = r

    def spine_place(f: int, k: int) -> str:
        return f"f{f}_s" if corridors == "corridors" else f"f{f}_s{k}"

    # corridor skeleton
    for f in range(F):
        if corridors == "corridors":
            add(spine_place(f, 0), "hPass", (f,), (0.0, 0.0, 3.0, SPINE_LEN * S))
            continue
        for k in range(S):
            p = spine_place(f, k)
            add(p, "hPass", (f,), (0.0, SPINE_LEN * k, 3.0, SPINE_LEN * (k + 1)))
            if k:
                edges.append((spine_place(f, k - 1), p))
    add("entrance", "main", (0,), (-6.0, -8.0, 9.0, 0.0))
    edges.append(("entrance", spine_place(0, 0)))
    for k in stairs:
        y0 = SPINE_LEN * k + 2
        for f in range(F - 1):
            p = f"st{k}_{f}"
            r = (-4.0, y0, 0.0, y0 + 3) if f % 2 == 0 else (-4.0, y0 + 3, 0.0, y0 + 6)
            add(p, "vPass", (f, f + 1), r)
            edges.append((p, spine_place(f, k)))
            edges.append((p, spine_place(f + 1, k)))
    for k in elev:
        y0 = SPINE_LEN * k + 3
        p = f"el{k}"
        add(p, "vPass", tuple(range(F)), (-4.0, y0, 0.0, y0 + 4))
        for f in range(F):
            edges.append((p, spine_place(f, k)))
    rest = n - len(labels) - exits * F
    nwings = F * S
    if corridors == "segments":
        W = min(rest, max(nwings, math.ceil(rest / 2.7)))    # wing segments = places
        rooms = rest - W
    else:
        rooms = rest - nwings                                 # one place per wing
        W = max(nwings, math.ceil(rooms / 1.7))               # 6 m slots, 2 rooms each
    # wing lengths (in 6 m slots): at least 1 each, the rest spread unevenly
    weights = rng.gamma(2.0, 1.0, size=nwings)
    lengths = 1 + rng.multinomial(W - nwings, weights / weights.sum())

    def wing_place(f: int, k: int, j: int) -> str:
        return f"f{f}_w{k}_{j}" if corridors == "segments" else f"f{f}_w{k}"

    for idx, L in enumerate(lengths):
        f, k = divmod(idx, S)
        y = SPINE_LEN * k
        if corridors == "segments":
            prev = spine_place(f, k)
            for j in range(int(L)):
                p = wing_place(f, k, j)
                add(p, "hPass", (f,), (3.0 + SEG_LEN * j, y + 5, 3.0 + SEG_LEN * (j + 1), y + 7))
                edges.append((prev, p))
                prev = p
        else:
            p = wing_place(f, k, 0)
            add(p, "hPass", (f,), (3.0, y + 5, 3.0 + SEG_LEN * int(L), y + 7))
            edges.append((spine_place(f, k), p))
    # exits at the east end of some wings on every floor
    for f in range(F):
        if not exits:
            break
        ks = rng.choice(S, size=exits, replace=False)
        for k in sorted(int(x) for x in ks):
            L = int(lengths[f * S + k])
            x1 = 3.0 + SEG_LEN * L
            y = SPINE_LEN * k
            p = f"f{f}_x{k}"
            add(p, "eExit", (f,), (x1, y + 5, x1 + 2, y + 7))
            edges.append((wing_place(f, k, L - 1), p))
    # rooms in random slots; slot = (wing index, segment j, side)
    offsets = np.concatenate([[0], np.cumsum(lengths)])
    chosen = np.sort(rng.choice(2 * W, size=rooms, replace=False)) if rooms else np.zeros(0, dtype=int)
    suite = rng.random(rooms) < SUITE_P
    taken: set[tuple[int, int, int]] = set()
    for slot, join in zip(chosen.tolist(), suite.tolist()):
        seg, side = divmod(slot, 2)
        widx = int(np.searchsorted(offsets, seg, side="right") - 1)
        j = seg - int(offsets[widx])
        f, k = divmod(widx, S)
        y = SPINE_LEN * k
        x0 = 3.0 + SEG_LEN * j
        sname = "sn"[side]
        p = f"f{f}_r{k}_{j}{sname}"
        r = (x0, y, x0 + SEG_LEN, y + 5) if side == 0 else (x0, y + 7, x0 + SEG_LEN, y + SPINE_LEN)
        add(p, "ro", (f,), r)
        edges.append((wing_place(f, k, j), p))
        if join and (widx, j - 1, side) in taken:
            edges.append((f"f{f}_r{k}_{j-1}{sname}", p))
        taken.add((widx, j, side))
    assert len(labels) == n, (len(labels), n)
    return World(name=name, labels=labels, edges=tuple(edges), floors=floors, rects=rects)


def _pick_start(w: World, rng: np.random.Generator) -> str:
    """A room (else any place) drawn among the farther half from the entrance."""
    from ..navigation.percept import adjacency, bfs_distances

    dist = bfs_distances(adjacency(w), w.goals())
    cand = sorted((p for p in w.labels if w.labels[p] == "ro"), key=lambda p: (dist.get(p, 0), p))
    if not cand:
        cand = sorted((p for p in w.labels if w.labels[p] != "main"), key=lambda p: (dist.get(p, 0), p))
    if not cand:
        return w.goals()[0]
    far = cand[len(cand) // 2:]
    return far[int(rng.integers(len(far)))]
