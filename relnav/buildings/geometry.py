"""Consistency checks of a world's rectangle geometry.

A world's ``rect/5`` facts give each place an axis-aligned extent
``(x0, y0, x1, y1)`` in metres.  Floors are stacked: places on different
floors may overlap in the plane.  The rules checked here:

* every door joins two places whose rectangles *touch*: they share a piece
  of boundary of positive length (a corner point is not a door);
* (optional) two places that share a floor do not overlap in their
  interiors.

A world gives one rectangle per place, so an importer tiles an outline that is
not a rectangle (an L-shaped corridor, a hall around a room) with
:func:`rect_partition` and makes each tile a place.
"""
from __future__ import annotations

import math

from ..world import World

Rect = tuple[float, float, float, float]


def touch(a: Rect, b: Rect, tol: float = 1e-6) -> bool:
    """Whether rectangles ``a`` and ``b`` share a boundary segment of positive length
    (interiors disjoint up to ``tol``)."""
    ax0, ay0, ax1, ay1 = a
    bx0, by0, bx1, by1 = b
    ox = min(ax1, bx1) - max(ax0, bx0)   # overlap along x
    oy = min(ay1, by1) - max(ay0, by0)
    if ox > tol and abs(oy) <= tol:
        return True
    if oy > tol and abs(ox) <= tol:
        return True
    return False


def overlap(a: Rect, b: Rect, tol: float = 1e-6) -> bool:
    """Whether the interiors of ``a`` and ``b`` intersect (by more than ``tol``)."""
    return (min(a[2], b[2]) - max(a[0], b[0]) > tol) and (min(a[3], b[3]) - max(a[1], b[1]) > tol)


def geometry_problems(world: World, *, overlaps: bool = False, tol: float = 1e-6) -> list[str]:
    """Human-readable problems of ``world``'s rectangles (empty list = consistent).

    Doors between places without rectangles are not checked.  ``overlaps``
    also checks same-floor interior overlaps (sweep over x, fine for 10^5 places).
    """
    out: list[str] = []
    r = world.rects
    for a, b in world.edges:
        if a in r and b in r and not touch(r[a], r[b], tol):
            out.append(f"con({a}, {b}): rectangles {r[a]} and {r[b]} do not touch")
    if overlaps:
        items = sorted(r.items(), key=lambda kv: kv[1][0])
        active: list[tuple[str, Rect]] = []
        for p, rp in items:
            active = [(q, rq) for q, rq in active if rq[2] > rp[0] + tol]
            fp = set(world.floors.get(p, (0,)))
            for q, rq in active:
                if overlap(rp, rq, tol) and fp & set(world.floors.get(q, (0,))):
                    out.append(f"{q} and {p} overlap on a common floor: {rq} / {rp}")
            active.append((p, rp))
    return out


# -- splitting an outline into rectangles ------------------------------------------------------

Point = tuple[float, float]
MAX_CELLS = 4000      #: a polygon cut into more cells than this is not partitioned (rect_partition -> [])
SNAP_MIN, SNAP_MAX = 0.05, 0.5   #: metres: importers snap edges closer than their tolerance, clamped to these
AXIS_SHARE = 0.9      #: an outline with this share of its boundary along x or y is rectilinear
MIN_PART = 1.0        #: metres: a thinner piece of a split outline (a niche) is left out


def axis_share(rings: list[list[Point]], tol: float) -> float:
    """The share of the rings' boundary length on edges that run along x or y
    (within ``tol`` metres over the edge); 1.0 for a rectilinear polygon."""
    total = axis = 0.0
    for ring in rings:
        for (x0, y0), (x1, y1) in zip(ring, ring[1:]):
            dx, dy = abs(x1 - x0), abs(y1 - y0)
            length = (dx * dx + dy * dy) ** 0.5
            total += length
            if min(dx, dy) <= tol:
                axis += length
    return axis / total if total > 0 else 0.0


def inside_ring(p: Point, ring: list[Point]) -> bool:
    """Whether ``p`` is inside the closed ``ring`` (even-odd rule; a ring repeats its first point)."""
    x, y = p
    c = False
    for (x0, y0), (x1, y1) in zip(ring, ring[1:]):
        if (y0 > y) != (y1 > y) and x < x0 + (y - y0) * (x1 - x0) / (y1 - y0):
            c = not c
    return c


def rect_partition(outer: list[list[Point]], inner: list[list[Point]] = (), *,
                   min_side: float = 0.0) -> list[Rect]:
    """Axis-aligned rectangles that tile the polygon with rings ``outer`` minus the holes
    ``inner`` (rings closed: last point = first), largest first.

    The plane is cut into cells by the x and y coordinates of the vertices (so an exactly
    rectilinear polygon is tiled exactly; snap the coordinates first); a cell whose centre
    lies inside belongs to the polygon.  The cells are covered greedily, each time by the
    largest rectangle of uncovered cells.  Rectangles thinner than ``min_side`` are left
    out when the others still form one connected piece (a niche or a wall recess is no
    place of its own).  The rectangles touch along edges of positive length
    (:func:`touch`) wherever the polygon's interior continues from one to the other.
    """
    xs = sorted({x for ring in outer for x, _ in ring} | {x for ring in inner for x, _ in ring})
    ys = sorted({y for ring in outer for _, y in ring} | {y for ring in inner for _, y in ring})
    nx_, ny_ = len(xs) - 1, len(ys) - 1
    if nx_ < 1 or ny_ < 1 or nx_ * ny_ > MAX_CELLS:
        return []
    cell = [[False] * nx_ for _ in range(ny_)]
    for j in range(ny_):
        cy = (ys[j] + ys[j + 1]) / 2
        for i in range(nx_):
            c = ((xs[i] + xs[i + 1]) / 2, cy)
            cell[j][i] = (sum(inside_ring(c, r) for r in outer) % 2 == 1
                          and not any(inside_ring(c, r) for r in inner))
    rects: list[Rect] = []
    while True:
        best = _largest(cell, xs, ys)
        if best is None:
            break
        i0, j0, i1, j1 = best
        for j in range(j0, j1):
            for i in range(i0, i1):
                cell[j][i] = False
        rects.append((xs[i0], ys[j0], xs[i1], ys[j1]))
    if min_side > 0 and len(rects) > 1:
        keep = [r for r in rects if min(r[2] - r[0], r[3] - r[1]) >= min_side]
        if keep and len(keep) < len(rects) and rects_connected(keep):
            rects = keep
    return rects


def _largest(cell: list[list[bool]], xs: list[float], ys: list[float]) -> tuple[int, int, int, int] | None:
    """The largest-area rectangle of True cells, as cell index bounds ``(i0, j0, i1, j1)``
    (histogram method, one stack pass per row)."""
    ny_, nx_ = len(cell), len(cell[0])
    height = [0] * nx_
    best, best_area = None, 0.0
    for j in range(ny_):
        for i in range(nx_):
            height[i] = height[i] + 1 if cell[j][i] else 0
        for i0 in range(nx_):
            if not height[i0]:
                continue
            h = height[i0]
            for i1 in range(i0, nx_):
                h = min(h, height[i1])
                if not h:
                    break
                area = (xs[i1 + 1] - xs[i0]) * (ys[j + 1] - ys[j + 1 - h])
                if area > best_area + 1e-12:
                    best_area, best = area, (i0, j + 1 - h, i1 + 1, j + 1)
    return best


def rects_connected(rects: list[Rect]) -> bool:
    """Whether the rectangles form one piece, joined by touching edges (:func:`touch`)."""
    seen, todo = {0}, [0]
    while todo:
        a = todo.pop()
        for b in range(len(rects)):
            if b not in seen and touch(rects[a], rects[b]):
                seen.add(b)
                todo.append(b)
    return len(seen) == len(rects)


def shared_length(a: Rect, b: Rect, tol: float = 1e-6) -> float:
    """The length of the boundary segment rectangles ``a`` and ``b`` share (0 if they do not touch)."""
    if not touch(a, b, tol):
        return 0.0
    ox = min(a[2], b[2]) - max(a[0], b[0])
    oy = min(a[3], b[3]) - max(a[1], b[1])
    return max(ox, oy)


def snap_map(values, snap: float) -> dict[float, float]:
    """Each value to the smallest value of its cluster (sorted values closer than ``snap``
    to the cluster's first one), rounded to mm: edges of rectangles on both sides of a
    wall thinner than ``snap`` meet."""
    out: dict[float, float] = {}
    anchor = None
    for v in sorted(set(values)):
        if anchor is None or v - anchor > snap:
            anchor = v
        out[v] = round(anchor, 3)
    return out


def joining_pieces(parts_a: list[Rect], parts_b: list[Rect], door=None, *, near: float = 1.0,
                   tol: float = 1e-9) -> tuple[int, int]:
    """The indices ``(i, j)`` of the pieces of two places that a link between them joins.

    An importer tiles an outline that is not a rectangle into pieces, largest first
    (:func:`rect_partition`); a door or an opening between two such places joins one
    piece of each:

    * ``door=None`` (an opening, or a link whose position is unknown): the pieces that
      share the longest wall (lengths within ``tol`` count as equal); ``(0, 0)`` when no
      piece of one touches a piece of the other;
    * ``door=(x, y)``: the touching pieces whose distances from the door add up to at most
      ``near`` metres, the nearest such pair; when no touching pair is that near, the
      nearest pair of pieces.

    Ties go to the smallest ``i + j``, then the smallest ``i``: the larger pieces, the
    bodies of the two places rather than their side tiles.
    """
    if door is None:
        lengths = [(shared_length(ra, rb), i, j)
                   for i, ra in enumerate(parts_a) for j, rb in enumerate(parts_b)]
        top = max((length for length, _, _ in lengths), default=0.0)
        if top <= 0.0:
            return (0, 0)
        _, i, j = min((i + j, i, j) for length, i, j in lengths if length >= top - tol)
        return (i, j)
    best = None
    for i, ra in enumerate(parts_a):
        for j, rb in enumerate(parts_b):
            d = rect_distance(door, ra) + rect_distance(door, rb)
            k = (not (touch(ra, rb) and d <= near), d, i + j, i, j)
            if best is None or k < best:
                best = k
    return (best[3], best[4]) if best is not None else (0, 0)


def rect_distance(pt, r: Rect) -> float:
    """The distance from point ``pt`` to rectangle ``r`` (0 inside it)."""
    dx = max(r[0] - pt[0], 0.0, pt[0] - r[2])
    dy = max(r[1] - pt[1], 0.0, pt[1] - r[3])
    return math.hypot(dx, dy)
