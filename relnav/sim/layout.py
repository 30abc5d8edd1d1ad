"""The 2-D layout of a building for the simulated robot (:mod:`relnav.sim.robot`).

It comes from the world's geometry, which must give a ``rect/5`` for every place:

* every place becomes a room whose footprint is its rectangle shrunk by :data:`INSET`
  on every side (pyrobosim rooms may not touch; the strip between two touching
  rectangles is the wall);
* every door ``con(a, b)`` becomes a door passage of width up to :data:`DOOR_WIDTH`
  across the middle of the boundary segment that the two rectangles share -- the
  world file's rectangles must touch there (:func:`relnav.buildings.geometry.touch`),
  else the world is rejected;
* the simulation is 2-D, so floors are laid out side by side along x (floor ``k``-th
  lowest shifted by ``k`` building widths plus :data:`FLOOR_GAP`).  A vertical passage
  on several floors becomes one room per floor (``stairs@1``, ``stairs@2``).
"""
from __future__ import annotations

from dataclasses import dataclass

from ..errors import InputError, ModelError
from ..world import World

INSET = 0.25          #: metres each rectangle is shrunk by (half the wall strip)
DOOR_WIDTH = 1.0      #: metres, the widest door passage
DOOR_DEPTH = 1.0      #: metres a door passage reaches into each room (at most)
ROBOT_RADIUS = 0.2    #: metres
FLOOR_GAP = 8.0       #: metres between floors laid out side by side


@dataclass(frozen=True)
class Door:
    """A door between places ``a`` and ``b`` on ``floor``: its centre and the unit normal
    pointing from ``a`` into ``b``; ``width`` is the passage width."""

    a: str
    b: str
    floor: int
    centre: tuple[float, float]
    normal: tuple[float, float]
    width: float
    depth_a: float
    depth_b: float


@dataclass
class Layout:
    """Where every place copy is in the 2-D simulation.

    ``rooms`` maps a room name to ``(place, floor, (x0, y0, x1, y1))`` (shifted
    rectangle, before the inset); ``copies[place]`` maps each floor of the place
    to its room name; ``doors[(a, b)]`` lists the doors between ``a`` and ``b``
    (one per common floor, ``a < b``).
    """

    rooms: dict[str, tuple[str, int, tuple[float, float, float, float]]]
    copies: dict[str, dict[int, str]]
    doors: dict[tuple[str, str], list[Door]]
    floor_order: list[int]

    def centre(self, room: str) -> tuple[float, float]:
        x0, y0, x1, y1 = self.rooms[room][2]
        return ((x0 + x1) / 2, (y0 + y1) / 2)

    def door(self, a: str, b: str, floor: int) -> Door:
        key = (a, b) if a <= b else (b, a)
        for d in self.doors[key]:
            if d.floor == floor:
                return d
        raise ModelError(f"no door between {a!r} and {b!r} on floor {floor}")


def _floors_of(world: World, p: str) -> tuple[int, ...]:
    return tuple(world.floors.get(p, ())) or (0,)


def layout(world: World) -> Layout:
    """The 2-D layout of ``world`` (see the module docstring); raises :class:`InputError`
    when a place has no rectangle or a door joins rectangles that do not touch."""
    missing = [p for p in world.places if p not in world.rects]
    if missing:
        raise InputError(f"the simulated robot needs rect/5 geometry for every place; world "
                         f"{world.name!r} has none for {', '.join(missing[:8])}"
                         + (" ..." if len(missing) > 8 else ""), path=world.source)
    rects = world.rects
    xmin = min(r[0] for r in rects.values())
    xmax = max(r[2] for r in rects.values())
    shift_w = (xmax - xmin) + FLOOR_GAP
    order = sorted({f for p in world.places for f in _floors_of(world, p)})
    rank = {f: i for i, f in enumerate(order)}
    rooms: dict[str, tuple[str, int, tuple[float, float, float, float]]] = {}
    copies: dict[str, dict[int, str]] = {}
    for p in world.places:
        fl = _floors_of(world, p)
        x0, y0, x1, y1 = rects[p]
        copies[p] = {}
        for f in fl:
            name = p if len(fl) == 1 else f"{p}@{f}"
            dx = rank[f] * shift_w
            rooms[name] = (p, f, (x0 + dx, y0, x1 + dx, y1))
            copies[p][f] = name
    doors: dict[tuple[str, str], list[Door]] = {}
    for a, b in world.edges:
        common = sorted(set(_floors_of(world, a)) & set(_floors_of(world, b)))
        if not common:
            raise InputError(f"con({a}, {b}): the two places share no floor "
                             f"({_floors_of(world, a)} / {_floors_of(world, b)})", path=world.source)
        for f in common:
            doors.setdefault((a, b), []).append(
                _door(world, a, b, f, rooms[copies[a][f]][2], rooms[copies[b][f]][2]))
    return Layout(rooms, copies, doors, order)


def _door(world: World, a: str, b: str, floor: int, ra, rb) -> Door:
    ax0, ay0, ax1, ay1 = ra
    bx0, by0, bx1, by1 = rb
    tol = 1e-6
    ox0, ox1 = max(ax0, bx0), min(ax1, bx1)
    oy0, oy1 = max(ay0, by0), min(ay1, by1)
    if ox1 - ox0 > tol and abs(oy1 - oy0) <= tol:       # a horizontal shared wall at y = oy0
        length = ox1 - ox0
        centre = ((ox0 + ox1) / 2, oy0)
        normal = (0.0, 1.0) if abs(ay1 - oy0) <= tol else (0.0, -1.0)
        depth_a, depth_b = (ay1 - ay0) / 2, (by1 - by0) / 2
    elif oy1 - oy0 > tol and abs(ox1 - ox0) <= tol:     # a vertical shared wall at x = ox0
        length = oy1 - oy0
        centre = (ox0, (oy0 + oy1) / 2)
        normal = (1.0, 0.0) if abs(ax1 - ox0) <= tol else (-1.0, 0.0)
        depth_a, depth_b = (ax1 - ax0) / 2, (bx1 - bx0) / 2
    else:
        raise InputError(f"con({a}, {b}): rectangles {world.rects[a]} and {world.rects[b]} do not "
                         f"share a wall segment, so the door has no place in the simulation",
                         path=world.source)
    width = min(DOOR_WIDTH, length - 2 * (INSET + 0.1))
    if width < 2 * ROBOT_RADIUS + 0.3:
        raise InputError(f"con({a}, {b}): the shared wall is {length:.2f} m long, too short for a "
                         f"door the robot fits through", path=world.source)
    depth_a, depth_b = min(DOOR_DEPTH, depth_a), min(DOOR_DEPTH, depth_b)
    return Door(a, b, floor, centre, normal, width, depth_a, depth_b)
