"""Consistency checks of a world's rectangle geometry.

A world's ``rect/5`` facts give each place an axis-aligned extent
``(x0, y0, x1, y1)`` in metres.  Floors are stacked: places on different
floors may overlap in the plane.  The rules checked here:

* every door joins two places whose rectangles *touch*: they share a piece
  of boundary of positive length (a corner point is not a door);
* (optional) two places that share a floor do not overlap in their
  interiors.
"""
from __future__ import annotations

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
