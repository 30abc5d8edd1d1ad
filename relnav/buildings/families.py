"""Families of real building types, each generated with an exact number of places.

:func:`generate_family` builds a building of one family of :data:`FAMILIES`:

``hotel``
    the comb hotel of :func:`~relnav.buildings.generator.generate_building`
    (a spine corridor, wings east of it, rooms off the wings, stairs and
    elevators by the spine, the entrance hall at the spine's south end);
``office_ring``
    a corridor loop around a core; offices outside the loop, service rooms
    (and, with several floors, the stairs and the elevator) inside the core;
    the entrance hall outside the loop's south side;
``foyer``
    a corridor with wings, the entrance hall south of it *behind* one or two
    lobby rooms (sometimes a vestibule too): the hall is reached only
    through rooms, never from a corridor;
``atrium``
    a central hall (a grid of 12 m hall cells, ``hPass``) with rooms all
    around it, the entrance hall off its south side, the stairs on its west
    side;
``entrances``
    a long corridor with two or three entrance halls (ends, the south side
    of the middle, the top of a north branch): several goal places;
``l_corridor`` / ``t_corridor``
    an L- or a T-shaped corridor with short dead-end wings; the entrance hall
    at the end of one arm (or, for the T, the stem);
``stair_core``
    several floors, each a corridor running west and east of a central
    landing; stairs and elevator in the middle of the floor, the entrance
    hall at one end of the ground floor;
``campus``
    two to four buildings (straight corridors, one or two floors each) joined
    by an outdoor walkway; one building holds the entrance hall.

Geometry, the same for every family: each place has a ``rect/5``
(axis-aligned, metres), places joined by a door touch along a wall of
positive length, places sharing a floor do not overlap, floors are stacked
(the same plan coordinates); corridors are 2 m wide and cut into 6 m
segments, rooms are 6 m x 5 m, a room may lie behind another one (a door
between them).  ``floor/2`` is given for every place (stairs: one flight
per pair of consecutive floors; an elevator serves every floor).  The goal
label is ``main``.

Exact size: a family lays out its fixed places (corridors, halls, stairs,
entrances, exits) for a size parameter, then puts exactly the remaining
number of rooms into free slots along the corridors (drawn at random; a
room behind a room when the slots run out); the size parameter is searched
until both fit.  Every random choice comes from ``seed``.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..errors import InputError
from ..seeding import SeedLike, make_rngs
from ..world import World
from .generator import _pick_start, auto_floors, generate_building
from .geometry import overlap, touch

Rect = tuple[float, float, float, float]

SEG = 6.0        # corridor segment length
CW = 2.0         # corridor width
RD = 5.0         # room depth
P_BEHIND = 0.1   # share of rooms put behind another room even when front slots are left
P_SUITE = 0.06   # probability of a door between two neighbouring rooms
_CELL = 6.0      # cell of the overlap index


@dataclass(frozen=True)
class _Slot:
    """A place a room may take: its name, rectangle, floor, the place its door leads to,
    and the direction (``"n"``, ``"s"``, ``"e"``, ``"w"``) in which a room behind it would lie."""

    name: str
    rect: Rect
    floor: int
    attach: str
    out: str
    depth: int = 1

    def behind(self) -> "_Slot":
        x0, y0, x1, y1 = self.rect
        w, h = x1 - x0, y1 - y0
        r = {"n": (x0, y1, x1, y1 + h), "s": (x0, y0 - h, x1, y0),
             "e": (x1, y0, x1 + w, y1), "w": (x0 - w, y0, x0, y1)}[self.out]
        return _Slot(self.name + "b", r, self.floor, self.name, self.out, self.depth + 1)


class _TooSmall(Exception):
    """The fixed places of this size parameter exceed the budget."""


class _Plan:
    """A building under construction: places, doors, room slots and an overlap index per floor."""

    def __init__(self) -> None:
        self.labels: dict[str, str] = {}
        self.floors: dict[str, tuple[int, ...]] = {}
        self.rects: dict[str, Rect] = {}
        self.edges: list[tuple[str, str]] = []
        self.slots: list[_Slot] = []
        self._grid: dict[tuple[int, int, int], list[str]] = {}

    def _cells(self, r: Rect, fl: tuple[int, ...]):
        x0, y0, x1, y1 = r
        for f in fl:
            for i in range(math.floor(x0 / _CELL), math.floor((x1 - 1e-9) / _CELL) + 1):
                for j in range(math.floor(y0 / _CELL), math.floor((y1 - 1e-9) / _CELL) + 1):
                    yield (f, i, j)

    def free(self, r: Rect, fl: tuple[int, ...]) -> bool:
        """Whether ``r`` overlaps no place on the floors ``fl``."""
        for c in self._cells(r, fl):
            for q in self._grid.get(c, ()):
                if overlap(r, self.rects[q]):
                    return False
        return True

    def add(self, p: str, label: str, fl: tuple[int, ...], r: Rect) -> str:
        if p in self.labels:
            raise AssertionError(f"place {p} laid out twice")
        if not self.free(r, fl):
            raise AssertionError(f"place {p} {r} overlaps another place")
        r = tuple(float(v) for v in r)
        self.labels[p], self.floors[p], self.rects[p] = label, tuple(fl), r
        for c in self._cells(r, fl):
            self._grid.setdefault(c, []).append(p)
        return p

    def door(self, a: str, b: str) -> None:
        if not touch(self.rects[a], self.rects[b]):
            raise AssertionError(f"door {a}-{b}: {self.rects[a]} and {self.rects[b]} do not touch")
        self.edges.append((a, b))

    def neighbours_on(self, r: Rect, f: int) -> list[str]:
        """Places of floor ``f`` whose rectangles touch ``r``, sorted."""
        out = set()
        x0, y0, x1, y1 = r
        for c in self._cells((x0 - 1, y0 - 1, x1 + 1, y1 + 1), (f,)):
            for q in self._grid.get(c, ()):
                if touch(r, self.rects[q]):
                    out.add(q)
        return sorted(out)

    # -- building blocks ---------------------------------------------------------------------
    def corridor(self, prefix: str, f: int, x: float, y: float, d: str, nseg: int,
                 sides: str = "both", label: str = "hPass") -> list[str]:
        """A straight corridor of ``nseg`` 6 m segments ``prefix0..``, consecutive ones joined.

        ``(x, y)`` is the start corner: for ``d="e"`` the south-west corner, ``"w"`` the
        south-east, ``"n"`` the south-west, ``"s"`` the north-west.  Room slots on both
        sides (``sides="left"``/``"right"`` relative to the direction, or ``"none"``).
        Raises ``AssertionError`` when a segment would overlap a place laid out before.
        """
        names = []
        for i in range(nseg):
            if d == "e":
                r = (x + SEG * i, y, x + SEG * (i + 1), y + CW)
            elif d == "w":
                r = (x - SEG * (i + 1), y, x - SEG * i, y + CW)
            elif d == "n":
                r = (x, y + SEG * i, x + CW, y + SEG * (i + 1))
            else:
                r = (x, y - SEG * (i + 1), x + CW, y - SEG * i)
            p = self.add(f"{prefix}{i}", label, (f,), r)
            if names:
                self.door(names[-1], p)
            names.append(p)
            x0, y0, x1, y1 = r
            if d in "ew":
                cand = {"n": (x0, y1, x1, y1 + RD), "s": (x0, y0 - RD, x1, y0)}
                left = "n" if d == "e" else "s"
            else:
                cand = {"w": (x0 - RD, y0, x0, y1), "e": (x1, y0, x1 + RD, y1)}
                left = "w" if d == "n" else "e"
            for side, sr in cand.items():
                if sides == "none" or (sides == "left" and side != left) or (sides == "right" and side == left):
                    continue
                self.slots.append(_Slot(f"{p}_{side}", sr, f, p, side))
        return names

    def fits(self, x: float, y: float, d: str, nseg: int, f: int) -> bool:
        """Whether a corridor of these arguments would overlap nothing laid out so far."""
        if d == "e":
            r = (x, y, x + SEG * nseg, y + CW)
        elif d == "w":
            r = (x - SEG * nseg, y, x, y + CW)
        elif d == "n":
            r = (x, y, x + CW, y + SEG * nseg)
        else:
            r = (x, y - SEG * nseg, x + CW, y)
        return self.free(r, (f,))

    def stairs(self, name: str, anchors: list[str], ra: Rect, rb: Rect) -> None:
        """One flight per pair of consecutive floors (rects alternate so flights sharing a floor
        do not overlap), joined to ``anchors[f]`` on floor ``f``."""
        for f in range(len(anchors) - 1):
            p = self.add(f"{name}_{f}", "vPass", (f, f + 1), ra if f % 2 == 0 else rb)
            self.door(p, anchors[f])
            self.door(p, anchors[f + 1])

    def elevator(self, name: str, anchors: list[str], r: Rect) -> None:
        p = self.add(name, "vPass", tuple(range(len(anchors))), r)
        for a in anchors:
            self.door(p, a)

    # -- rooms -------------------------------------------------------------------------------
    def fill(self, rooms: int, rng: np.random.Generator) -> bool:
        """Put exactly ``rooms`` rooms into free slots; ``False`` when they do not fit."""
        order = [self.slots[i] for i in rng.permutation(len(self.slots))]
        n_behind = int(rng.binomial(rooms, P_BEHIND)) if rooms else 0
        placed: list[_Slot] = []

        def front(limit: int) -> None:
            nonlocal order
            rest = []
            for s in order:
                if len(placed) < limit and self.free(s.rect, (s.floor,)):
                    self._room(s)
                    placed.append(s)
                else:
                    rest.append(s)
            order = rest

        def behind(limit: int) -> None:
            cand = [s for s in placed if s.depth == 1]
            while len(placed) < limit and cand:
                s = cand.pop(int(rng.integers(len(cand)))).behind()
                if self.free(s.rect, (s.floor,)):
                    self._room(s)
                    placed.append(s)

        front(rooms - n_behind)
        behind(rooms)
        front(rooms)
        behind(rooms)
        if len(placed) < rooms:
            return False
        self._suites(placed, rng)
        return True

    def _room(self, s: _Slot) -> None:
        self.add(s.name, "ro", (s.floor,), s.rect)
        self.door(s.name, s.attach)

    def _suites(self, placed: list[_Slot], rng: np.random.Generator) -> None:
        rooms = {s.name for s in placed}
        joined = {tuple(sorted(e)) for e in self.edges}
        pairs = set()
        for s in sorted(placed, key=lambda s: s.name):
            for q in self.neighbours_on(s.rect, s.floor):
                if q in rooms and q != s.name and tuple(sorted((s.name, q))) not in joined:
                    a, b = sorted((s.name, q))
                    x = min(self.rects[a][2], self.rects[b][2]) - max(self.rects[a][0], self.rects[b][0])
                    y = min(self.rects[a][3], self.rects[b][3]) - max(self.rects[a][1], self.rects[b][1])
                    if max(x, y) >= 4.0:
                        pairs.add((a, b))
        for a, b in sorted(pairs):
            if rng.random() < P_SUITE:
                self.door(a, b)

    def world(self, name: str) -> World:
        return World(name=name, labels=dict(self.labels), edges=tuple(self.edges),
                     floors=dict(self.floors), rects=dict(self.rects))


# -- the families' skeletons ------------------------------------------------------------------
# Each takes (plan, size, floors, rng): lays out the fixed places for size parameter ``size``
# (an int >= 1, larger = bigger) and registers room slots.  ``rng`` draws the layout choices.


def _office_ring(pl: _Plan, s: int, F: int, rng) -> None:
    a = s + 2
    b = max(1, (s + 1) // 2)
    top = CW + SEG * b
    m = int(rng.integers(a))                               # entrance hall position
    k = a // 2                                             # core: stairs, elevator
    ex = int(rng.integers(a))
    south, north = [], []
    for f in range(F):
        S = pl.corridor(f"f{f}_s", f, 0, 0, "e", a)
        N = pl.corridor(f"f{f}_n", f, 0, top, "e", a)
        W = pl.corridor(f"f{f}_w", f, 0, CW, "n", b)
        E = pl.corridor(f"f{f}_e", f, SEG * a - CW, CW, "n", b)
        pl.door(W[0], S[0])
        pl.door(E[0], S[-1])
        pl.door(W[-1], N[0])
        pl.door(E[-1], N[-1])
        south.append(S[k])
        north.append(N[k])
        if a >= 3:
            x = pl.add(f"f{f}_x", "eExit", (f,), (SEG * ex + 2, top + CW, SEG * ex + 4, top + CW + 2))
            pl.door(x, N[ex])
    if F > 1:
        pl.stairs("st", south, (SEG * k, CW, SEG * k + 3, CW + 4), (SEG * k + 3, CW, SEG * k + 6, CW + 4))
        if b >= 2:
            pl.elevator("el", north, (SEG * k + 1, top - 4, SEG * k + 5, top))
    pl.add("entrance", "main", (0,), (SEG * m, -8, SEG * m + SEG, 0))
    pl.door("entrance", f"f0_s{m}")


def _spine_with_wings(pl: _Plan, f: int, L: int, wings: list[tuple[int, int]]) -> list[str]:
    spine = pl.corridor(f"f{f}_c", f, 0, 0, "e", L)
    for k, n in wings:
        w = pl.corridor(f"f{f}_w{k}_", f, SEG * k + 2, CW, "n", n)
        pl.door(spine[k], w[0])
    return spine


def _foyer(pl: _Plan, s: int, F: int, rng) -> None:
    L = s + 2
    wings = [(k, int(rng.integers(1, 4))) for k in range(1, L - 1, 3)]
    m = int(rng.integers(L - 1))
    two = bool(rng.random() < 0.5)
    vestibule = bool(rng.random() < 0.3)
    ends = []
    for f in range(F):
        spine = _spine_with_wings(pl, f, L, wings)
        ends.append(spine[-1])
    lobbies = [pl.add("lobby", "ro", (0,), (SEG * m, -RD, SEG * m + SEG, 0))]
    pl.door("lobby", f"f0_c{m}")
    if two:
        lobbies.append(pl.add("lobby2", "ro", (0,), (SEG * (m + 1), -RD, SEG * (m + 2), 0)))
        pl.door("lobby2", f"f0_c{m + 1}")
    x1 = SEG * (m + 2) if two else SEG * (m + 1)
    y = -RD
    if vestibule:
        pl.add("vestibule", "ro", (0,), (SEG * m, -2 * RD, SEG * m + SEG, -RD))
        pl.door("vestibule", "lobby")
        y = -2 * RD
        lobbies = ["vestibule"]
    pl.add("entrance", "main", (0,), (SEG * m - 2, y - 8, x1 + 2, y))
    for lb in lobbies:
        pl.door("entrance", lb)
    if F > 1:
        x = SEG * L
        pl.stairs("st", ends, (x, -3, x + 4, 1), (x, 1, x + 4, 5))


def _atrium(pl: _Plan, s: int, F: int, rng) -> None:
    a = 1 + s // 2
    b = 1 + (s + 1) // 2
    H = 12.0
    m = int(rng.integers(a))
    ex = int(rng.integers(b))
    west = []
    for f in range(F):
        cell = {}
        for i in range(a):
            for j in range(b):
                p = pl.add(f"f{f}_h{i}_{j}", "hPass", (f,), (H * i, H * j, H * (i + 1), H * (j + 1)))
                cell[i, j] = p
                if i:
                    pl.door(cell[i - 1, j], p)
                if j:
                    pl.door(cell[i, j - 1], p)
        west.append(cell[0, 0])
        if a * b >= 3:
            x = pl.add(f"f{f}_x", "eExit", (f,), (H * a, H * ex + 5, H * a + 2, H * ex + 7))
            pl.door(x, cell[a - 1, ex])
        if f == 0:
            pl.add("entrance", "main", (0,), (H * m + 2, -8, H * m + 10, 0))
            pl.door("entrance", cell[m, 0])
        for (i, j), p in cell.items():
            for t in (0, 1):
                lo = t * SEG
                if j == 0:
                    pl.slots.append(_Slot(f"{p}_s{t}", (H * i + lo, -RD, H * i + lo + SEG, 0), f, p, "s"))
                if j == b - 1:
                    pl.slots.append(_Slot(f"{p}_n{t}", (H * i + lo, H * b, H * i + lo + SEG, H * b + RD), f, p, "n"))
                if i == 0:
                    pl.slots.append(_Slot(f"{p}_w{t}", (-RD, H * j + lo, 0, H * j + lo + SEG), f, p, "w"))
                if i == a - 1:
                    pl.slots.append(_Slot(f"{p}_e{t}", (H * a, H * j + lo, H * a + RD, H * j + lo + SEG), f, p, "e"))
    if F > 1:
        pl.stairs("st", west, (-4, 1, 0, 5.5), (-4, 6.5, 0, 11))


def _entrances(pl: _Plan, s: int, F: int, rng) -> None:
    L = 2 * s + 2
    c = L // 2
    nb = int(rng.integers(2, 4))                        # north branch length
    kinds = ["west", "east", "south", "north"]
    pick = sorted(int(i) for i in rng.choice(4, size=int(rng.integers(2, 4)), replace=False))
    chosen = [kinds[i] for i in pick]
    st = c - 2 if c >= 2 else 0
    spines = []
    for f in range(F):
        spine = pl.corridor(f"f{f}_c", f, 0, 0, "e", L)
        br = pl.corridor(f"f{f}_b", f, SEG * c + 2, CW, "n", nb)
        pl.door(spine[c], br[0])
        spines.append(spine[st])
    for i, k in enumerate(chosen):
        p = f"entrance_{k}"
        if k == "west":
            pl.add(p, "main", (0,), (-8, -3, 0, 5))
            pl.door(p, "f0_c0")
        elif k == "east":
            pl.add(p, "main", (0,), (SEG * L, -3, SEG * L + 8, 5))
            pl.door(p, f"f0_c{L - 1}")
        elif k == "south":
            pl.add(p, "main", (0,), (SEG * c, -8, SEG * c + SEG, 0))
            pl.door(p, f"f0_c{c}")
        else:
            y = CW + SEG * nb
            pl.add(p, "main", (0,), (SEG * c - 2, y, SEG * c + 6, y + 6))
            pl.door(p, f"f0_b{nb - 1}")
    if F > 1:
        pl.stairs("st", spines, (SEG * st, -4, SEG * st + 3, 0), (SEG * st + 3, -4, SEG * st + 6, 0))


def _dead_wings(pl: _Plan, f: int, prefix: str, spine: list[str], ks: list[int],
                lengths: dict[int, int]) -> None:
    """Dead-end wings running south off the segments ``ks`` of ``spine`` (an east-running
    corridor), where they overlap nothing laid out before."""
    for k in ks:
        x0, y0, _, _ = pl.rects[spine[k]]
        if pl.fits(x0 + 2, y0, "s", lengths[k], f):
            w = pl.corridor(f"{prefix}{k}_", f, x0 + 2, y0, "s", lengths[k])
            pl.door(spine[k], w[0])


def _l_corridor(pl: _Plan, s: int, F: int, rng) -> None:
    La, Lb = s + 2, s + 1
    ks = list(range(1, La - 1, 2))
    lengths = {k: int(rng.integers(1, 3)) for k in ks}
    at_a = bool(rng.random() < 0.5)
    anchors = []
    for f in range(F):
        A = pl.corridor(f"f{f}_a", f, 0, 0, "e", La)
        B = pl.corridor(f"f{f}_b", f, SEG * La - CW, CW, "n", Lb)
        pl.door(A[-1], B[0])
        _dead_wings(pl, f, f"f{f}_w", A, ks, lengths)
        anchors.append(A[-1])
        xe = (SEG * La - CW, CW + SEG * Lb, SEG * La, CW + SEG * Lb + 2) if at_a else (-2, 0, 0, 2)
        x = pl.add(f"f{f}_x", "eExit", (f,), xe)
        pl.door(x, B[-1] if at_a else A[0])
    if at_a:
        pl.add("entrance", "main", (0,), (-8, -3, 0, 5))
        pl.door("entrance", "f0_a0")
    else:
        y = CW + SEG * Lb
        pl.add("entrance", "main", (0,), (SEG * La - 6, y, SEG * La + 2, y + 6))
        pl.door("entrance", f"f0_b{Lb - 1}")
    if F > 1:
        x = SEG * La
        pl.stairs("st", anchors, (x, -2, x + 4, 1), (x, 1, x + 4, 4))


def _t_corridor(pl: _Plan, s: int, F: int, rng) -> None:
    L = 2 * s + 1
    c = L // 2
    Ls = s
    ks = [k for k in range(0, L) if abs(k - c) >= 2 and k % 2 == 0]
    lengths = {k: int(rng.integers(1, 3)) for k in ks}
    where = ("stem", "west", "east")[int(rng.integers(3))]
    anchors = []
    for f in range(F):
        bar = pl.corridor(f"f{f}_a", f, 0, 0, "e", L)
        stem = pl.corridor(f"f{f}_t", f, SEG * c + 2, CW, "n", Ls)
        pl.door(bar[c], stem[0])
        _dead_wings(pl, f, f"f{f}_w", bar, [k for k in ks if k != c], lengths)
        anchors.append(bar[c])
    if where == "stem":
        y = CW + SEG * Ls
        pl.add("entrance", "main", (0,), (SEG * c, y, SEG * c + SEG, y + 6))
        pl.door("entrance", f"f0_t{Ls - 1}")
    elif where == "west":
        pl.add("entrance", "main", (0,), (-8, -3, 0, 5))
        pl.door("entrance", "f0_a0")
    else:
        pl.add("entrance", "main", (0,), (SEG * L, -3, SEG * L + 8, 5))
        pl.door("entrance", f"f0_a{L - 1}")
    if F > 1:
        pl.stairs("st", anchors, (SEG * c, -4, SEG * c + 3, 0), (SEG * c + 3, -4, SEG * c + 6, 0))


def _stair_core(pl: _Plan, s: int, F: int, rng) -> None:
    Lw = max(1, s // 2 + int(rng.integers(0, 2)))
    Le = max(1, s + 1 - Lw)
    west_end = bool(rng.random() < 0.5)
    landing = []
    for f in range(F):
        lp = pl.add(f"f{f}_l", "hPass", (f,), (0, 0, SEG, CW))
        E = pl.corridor(f"f{f}_e", f, SEG, 0, "e", Le)
        W = pl.corridor(f"f{f}_w", f, 0, 0, "w", Lw)
        pl.door(lp, E[0])
        pl.door(lp, W[0])
        landing.append(lp)
    if west_end:
        x = -SEG * Lw
        pl.add("entrance", "main", (0,), (x - 8, -3, x, 5))
        pl.door("entrance", f"f0_w{Lw - 1}")
    else:
        x = SEG * (Le + 1)
        pl.add("entrance", "main", (0,), (x, -3, x + 8, 5))
        pl.door("entrance", f"f0_e{Le - 1}")
    if F > 1:
        pl.stairs("st", landing, (0, CW, 3, CW + 4), (3, CW, 6, CW + 4))
        pl.elevator("el", landing, (1, -4, 5, 0))


def _campus(pl: _Plan, s: int, F: int, rng) -> None:
    B = 2 + min(2, s // 3)
    T = s + B + 1
    K = 1 + rng.multinomial(T - B, np.full(B, 1.0 / B))
    fl = [int(rng.integers(1, F + 1)) for _ in range(B)]
    if F > 1 and max(fl) < F:
        fl[int(rng.integers(B))] = F
    gaps = [int(rng.integers(1, 3)) for _ in range(B - 1)]
    home = int(rng.integers(B))
    X = 0.0
    prev_walk = None
    for i in range(B):
        Fi = fl[i]
        Ki = int(K[i])
        tops = []
        for f in range(Fi):
            c = pl.corridor(f"b{i}f{f}_c", f, X, 0, "n", Ki)
            tops.append(c[-1])
        walk = pl.add(f"walk{i}", "hPass", (0,), (X - 10, -CW, X + 12, 0))
        pl.door(walk, f"b{i}f0_c0")
        if prev_walk is not None:
            pl.door(prev_walk, walk)
        if i < B - 1:
            lk = pl.add(f"link{i}", "hPass", (0,), (X + 12, -CW, X + 12 + SEG * gaps[i], 0))
            pl.door(walk, lk)
            prev_walk = lk
        if Fi > 1:
            y = SEG * Ki
            pl.stairs(f"b{i}st", tops, (X - 2, y, X + 1, y + 4), (X + 1, y, X + 4, y + 4))
        if i == home:
            k = int(rng.integers(Ki))
            pl.add("entrance", "main", (0,), (X + CW, SEG * k, X + 10, SEG * k + SEG))
            pl.door("entrance", f"b{i}f0_c{k}")
        X += 22 + (SEG * gaps[i] if i < B - 1 else 0)


@dataclass(frozen=True)
class Family:
    """A building family: its skeleton, its default floors, the share of fixed places aimed at."""

    name: str
    doc: str
    skeleton: Callable | None
    default_floors: Callable[[int], int]
    share: float = 0.4
    typical_places: int = 20


FAMILIES: dict[str, Family] = {f.name: f for f in (
    Family("hotel", "comb hotel: spine corridor, wings with rooms, stairs by the spine", None, auto_floors),
    Family("office_ring", "office ring: a corridor loop around a core", _office_ring, auto_floors),
    Family("foyer", "foyer: the entrance hall behind a lobby room, reached through rooms", _foyer,
           auto_floors),
    Family("atrium", "atrium: rooms around a central hall", _atrium, auto_floors, share=0.25),
    Family("entrances", "several entrances: a long corridor with two or three entrance halls", _entrances,
           auto_floors, share=0.45),
    Family("l_corridor", "L-shaped corridor with dead-end wings", _l_corridor, auto_floors, share=0.45),
    Family("t_corridor", "T-shaped corridor with dead-end wings", _t_corridor, auto_floors, share=0.45),
    Family("stair_core", "stair core in the middle of every floor, the entrance at one end", _stair_core,
           lambda n: max(2, auto_floors(n))),
    Family("campus", "campus: several buildings joined by a walkway", _campus,
           lambda n: 1 if n < 30 else 2, share=0.45),
)}


def family_names() -> list[str]:
    """The family names, in registry order."""
    return list(FAMILIES)


def generate_family(name: str, *, places: int | None = None, floors: int | None = None,
                    seed: SeedLike = None, world_name: str | None = None, start: str | None = "auto",
                    corridors: str | None = None) -> World:
    """A building of family ``name`` (see :data:`FAMILIES`) with exactly ``places`` places.

    ``places`` defaults to 20; ``floors`` to the family's default for the size
    (``stair_core``: at least 2; ``campus``: the most floors of one of its
    buildings); ``seed`` makes the result reproducible; ``start`` is ``"auto"``
    (a room far from the entrance, drawn with the same seed), ``None`` or a
    place name; ``corridors`` applies to ``hotel`` only (see
    :func:`~relnav.buildings.generator.generate_building`).  Raises
    :class:`InputError` for an unknown family, bad numbers, or too few places
    for the floors.
    """
    fam = FAMILIES.get(name)
    if fam is None:
        raise InputError(f"unknown building family {name!r} (known: {', '.join(FAMILIES)})")
    n = fam.typical_places if places is None else places
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 4:
        raise InputError(f"places must be an int >= 4, got {n!r}")
    n = int(n)
    wname = world_name or f"{name}_{n}"
    if fam.skeleton is None:
        return generate_building(n, floors=floors, seed=seed, name=wname, start=start,
                                 corridors=corridors or "segments")
    if corridors is not None:
        raise InputError(f"corridors= applies to the hotel family only, not {name!r}")
    if floors is None:
        floors = fam.default_floors(n)
        while floors > 1 and not _fits(fam, n, floors):
            floors -= 1
    if isinstance(floors, bool) or not isinstance(floors, (int, np.integer)) or floors < 1:
        raise InputError(f"floors must be a positive int, got {floors!r}")
    (rng,) = make_rngs(seed, 1)
    w = _search(fam, n, int(floors), rng, wname)
    if start == "auto":
        start = _pick_start(w, rng)
    elif start is not None and start not in w.labels:
        raise InputError(f"start {start!r} is not a place of the generated building")
    if start is not None:
        w = dataclasses.replace(w, start=start)
    return w


def _fits(fam: Family, n: int, F: int) -> bool:
    try:
        _search(fam, n, F, np.random.default_rng(0), "probe")
    except InputError:
        return False
    return True


def _skeleton(fam: Family, size: int, F: int, base: int) -> tuple[_Plan, np.random.Generator]:
    """The fixed places for size parameter ``size``; the layout draws depend on ``(base, size)`` only."""
    rng = np.random.default_rng([base, size])
    pl = _Plan()
    fam.skeleton(pl, size, F, rng)
    return pl, rng


def _search(fam: Family, n: int, F: int, rng: np.random.Generator, name: str) -> World:
    """Find a size parameter whose fixed places are about ``fam.share`` of ``n`` and whose slots
    take the remaining rooms; lay the rooms out."""
    base = int(rng.integers(2 ** 63))
    fixed = {}

    def count(size: int) -> int:
        if size not in fixed:
            fixed[size] = len(_skeleton(fam, size, F, base)[0].labels)
        return fixed[size]

    if count(1) > n:
        raise InputError(f"{n} places are too few for a {fam.name} building with {F} floor(s) "
                         f"(need at least {count(1) + 1})")
    target = fam.share * n
    hi = 1
    while count(hi) < target and count(hi * 2) <= n:
        hi *= 2
    lo = max(1, hi // 2)
    while lo < hi:                            # smallest size with at least `target` fixed places
        mid = (lo + hi) // 2
        if count(mid) >= target or count(mid) > n:
            hi = mid
        else:
            lo = mid + 1
    size = lo
    if size > 1 and (count(size) > n or abs(count(size - 1) - target) < abs(count(size) - target)):
        size -= 1
    for _ in range(200):
        if count(size) > n:
            break
        pl, r = _skeleton(fam, size, F, base)
        if pl.fill(n - len(pl.labels), r):
            return pl.world(name)
        size += 1
    raise InputError(f"{n} places do not fit a {fam.name} building with {F} floor(s)")


#: The default training set of ``relnav learn``: per family, ``(places, floors)`` of its buildings.
DEFAULT_TRAINING = {name: ((18, 1), (24, 2)) for name in FAMILIES}


def default_training_worlds(seed: int = 0) -> list[World]:
    """The default training mix: two buildings of every family (18 and 24 places, one and two
    floors; ``campus``: up to two floors per building), named ``<family>_<i>``, seeded by ``seed``."""
    out = []
    for k, name in enumerate(FAMILIES):
        for i, (n, fl) in enumerate(DEFAULT_TRAINING[name]):
            s = np.random.SeedSequence([int(seed) & 0xFFFFFFFF, 11, k, i])
            out.append(generate_family(name, places=n, floors=fl, seed=s, world_name=f"{name}_{i}"))
    return out
