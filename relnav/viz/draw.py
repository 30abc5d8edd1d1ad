"""Pictures of buildings and of the paths robots take through them.

:func:`draw_world` returns a matplotlib ``Figure`` (built with the Agg canvas:
no window, no global backend change; matplotlib is imported on first use):

* one panel per floor, side by side (floor 0 on the left); a place on
  several floors (stairs, elevators) is drawn on each of them;
* each place as its ``rect/5`` rectangle, filled by its label's colour
  (:data:`LABEL_COLOURS`); a world without rectangles is drawn from its
  ``pos/3`` coordinates, else from a seeded spring layout of the door graph,
  as small squares;
* doors as short dark marks in the middle of the wall two places share (or,
  without rectangles, as lines between the places);
* the goal places with a bold outline and a star;
* every path of ``paths`` (``{name: [place, ...]}``) as a polyline through
  the place centres, one colour per path (:data:`PATH_COLOURS`, in order),
  shifted a little per path so that paths along the same corridor stay
  apart, its start marked by a circle, and at each place the step numbers
  at which the path entered it (``0`` is the start).  A move between two
  places is drawn on every floor both are on.

:func:`save_figure` writes ``.png`` or ``.svg`` (by the file's suffix)
atomically; :func:`plot_world` draws and saves in one call.
"""
from __future__ import annotations

import io
from pathlib import Path
from typing import Mapping, Sequence

from ..errors import InputError
from ..world import LABELS, World

#: Fill colour of each place label.
LABEL_COLOURS = {"ro": "#dbe9f6", "hPass": "#f5e6b8", "vPass": "#d9c8ee", "eExit": "#f4c4c4",
                 "main": "#a8dba0"}
#: Names shown in the legend.
LABEL_NAMES = {"ro": "room (ro)", "hPass": "corridor/hall (hPass)", "vPass": "stairs/elevator (vPass)",
               "eExit": "emergency exit (eExit)", "main": "entrance hall (main, goal)"}
#: Colours of the paths, in the order the paths are given.
PATH_COLOURS = ("#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf")
FORMATS = (".png", ".svg")


def _floors_of(world: World, p: str) -> tuple[int, ...]:
    return tuple(world.floors.get(p) or (0,))


def _layout(world: World) -> tuple[dict[str, tuple[float, float]], dict[str, tuple[float, float, float, float]]]:
    """Centre of every place and its rectangle (a small square when the world has none)."""
    if world.rects and all(p in world.rects for p in world.labels):
        rects = dict(world.rects)
        cen = {p: ((r[0] + r[2]) / 2, (r[1] + r[3]) / 2) for p, r in rects.items()}
        return cen, rects
    if world.coords and all(p in world.coords for p in world.labels):
        cen = dict(world.coords)
    else:
        import networkx as nx

        pos = nx.spring_layout(world.graph(), seed=0)
        cen = {p: (float(x) * 20.0, float(y) * 20.0) for p, (x, y) in pos.items()}
    xs = sorted(c[0] for c in cen.values())
    gaps = [b - a for a, b in zip(xs, xs[1:]) if b - a > 1e-9]
    h = max(0.6, min(3.0, (min(gaps) if gaps else 4.0) * 0.35))
    return cen, {p: (x - h, y - h, x + h, y + h) for p, (x, y) in cen.items()}


def _door_mark(a, b) -> tuple[tuple[float, float], tuple[float, float]] | None:
    """A short segment in the middle of the wall rectangles ``a`` and ``b`` share."""
    ox0, ox1 = max(a[0], b[0]), min(a[2], b[2])
    oy0, oy1 = max(a[1], b[1]), min(a[3], b[3])
    if ox1 - ox0 > 1e-6 and abs(oy1 - oy0) <= 1e-6:          # horizontal wall
        xm, half = (ox0 + ox1) / 2, min(0.6, (ox1 - ox0) / 3)
        return (xm - half, oy0), (xm + half, oy0)
    if oy1 - oy0 > 1e-6 and abs(ox1 - ox0) <= 1e-6:          # vertical wall
        ym, half = (oy0 + oy1) / 2, min(0.6, (oy1 - oy0) / 3)
        return (ox0, ym - half), (ox0, ym + half)
    return None


def _steps_text(steps: list[int]) -> str:
    return ",".join(map(str, steps[:4])) + (",…" if len(steps) > 4 else "")


def draw_world(world: World, paths: Mapping[str, Sequence[str]] | None = None, *,
               title: str | None = None, names: bool | None = None, panel_size: float = 5.0):
    """A figure of ``world`` with ``paths`` (see the module docstring).

    ``names`` prints place names (default: when the world has at most 40
    places); ``panel_size`` is a floor panel's larger side in inches.
    Raises :class:`InputError` when a path names a place not in the world.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.collections import LineCollection, PatchCollection
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch, Rectangle

    if not isinstance(world, World):
        raise InputError(f"world must be a relnav World, got {type(world).__name__}")
    paths = dict(paths or {})
    for m, ps in paths.items():
        for p in ps:
            if p not in world.labels:
                raise InputError(f"path {m!r} names {p!r}, not a place of world {world.name!r}")
    if names is None:
        names = len(world.labels) <= 40
    cen, rects = _layout(world)
    floors = sorted({f for p in world.labels for f in _floors_of(world, p)})
    x0 = min(r[0] for r in rects.values()) - 2
    y0 = min(r[1] for r in rects.values()) - 2
    x1 = max(r[2] for r in rects.values()) + 2
    y1 = max(r[3] for r in rects.values()) + 2
    w, h = x1 - x0, y1 - y0
    scale = panel_size / max(w, h)
    fig = Figure(figsize=(max(2.5, w * scale) * len(floors) + 0.4, max(2.5, h * scale) + 1.6))
    FigureCanvasAgg(fig)
    axes = fig.subplots(1, len(floors), squeeze=False)[0]
    on = {f: [p for p in world.places if f in _floors_of(world, p)] for f in floors}
    goals = set(world.goals())
    geometric = bool(world.rects) and all(p in world.rects for p in world.labels)
    fs = max(3.0, min(7.0, 180.0 / max(1, len(world.labels)) ** 0.5 * scale * 2))
    for ax, f in zip(axes, floors):
        here = set(on[f])
        boxes = [Rectangle((rects[p][0], rects[p][1]), rects[p][2] - rects[p][0], rects[p][3] - rects[p][1])
                 for p in on[f]]
        ax.add_collection(PatchCollection(
            boxes, facecolors=[LABEL_COLOURS[world.labels[p]] for p in on[f]],
            edgecolors=["#222222" if p in goals else "#777777" for p in on[f]],
            linewidths=[1.8 if p in goals else 0.5 for p in on[f]], zorder=1))
        if names:
            for p in on[f]:
                r = rects[p]
                ax.text(cen[p][0], r[3] - 0.15 * (r[3] - r[1]), p, ha="center", va="top",
                        fontsize=fs * 0.8, color="#444444", zorder=2, clip_on=True)
        doors = []
        for a, b in world.edges:
            if a in here and b in here:
                seg = _door_mark(rects[a], rects[b]) if geometric else (cen[a], cen[b])
                if seg is not None:
                    doors.append(seg)
        if geometric:
            ax.add_collection(LineCollection(doors, colors="#333333", linewidths=2.2, capstyle="butt", zorder=3))
        else:
            ax.add_collection(LineCollection(doors, colors="#999999", linewidths=0.8, zorder=0))
        for g in goals & here:
            ax.plot(*cen[g], marker="*", markersize=12, color="#1a7a1a", zorder=6)
        n_paths = max(1, len(paths))
        for k, (m, ps) in enumerate(paths.items()):
            colour = PATH_COLOURS[k % len(PATH_COLOURS)]
            d = (k - (n_paths - 1) / 2) * 0.45
            for a, b in zip(ps, ps[1:]):
                if a in here and b in here:
                    ax.plot([cen[a][0] + d, cen[b][0] + d], [cen[a][1] + d, cen[b][1] + d], color=colour,
                            linewidth=1.6, alpha=0.85, zorder=4)
            if ps and ps[0] in here:
                ax.plot(cen[ps[0]][0] + d, cen[ps[0]][1] + d, marker="o", markersize=7,
                        markerfacecolor="white", markeredgecolor=colour, markeredgewidth=2, zorder=5)
            steps: dict[str, list[int]] = {}
            for i, p in enumerate(ps):
                steps.setdefault(p, []).append(i)
            for p, st in steps.items():
                if p in here:
                    ax.text(cen[p][0] + d + 0.3, cen[p][1] + d - 0.3, _steps_text(st),
                            color=colour, fontsize=fs, fontweight="bold", ha="left", va="top", zorder=7,
                            clip_on=True)
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title(f"floor {f}", fontsize=9)
    used = [lab for lab in LABELS if lab in set(world.labels.values())]
    handles = [Patch(facecolor=LABEL_COLOURS[lab], edgecolor="#777777", label=LABEL_NAMES[lab]) for lab in used]
    for k, (m, ps) in enumerate(paths.items()):
        handles.append(Line2D([], [], color=PATH_COLOURS[k % len(PATH_COLOURS)], linewidth=2,
                              label=f"{m}: {max(0, len(ps) - 1)} steps"))
    fig.legend(handles=handles, loc="lower center", ncol=min(3, len(handles)), fontsize=7, frameon=False)
    fig.suptitle(title or world.name, fontsize=10)
    fig.subplots_adjust(left=0.02, right=0.98, top=0.88, bottom=0.2, wspace=0.05)
    return fig


def save_figure(fig, path: str | Path, *, dpi: int = 110) -> Path:
    """Write ``fig`` as PNG or SVG (by the suffix of ``path``) atomically."""
    from ..files import write_atomic

    path = Path(path)
    fmt = path.suffix.lower()
    if fmt not in FORMATS:
        raise InputError(f"picture file must end in {' or '.join(FORMATS)}", path=str(path))
    if not path.parent.is_dir():
        raise InputError("output directory does not exist", path=str(path.parent))
    import matplotlib

    buf = io.BytesIO()
    kw = {"metadata": {"Date": None}} if fmt == ".svg" else {"metadata": {"Software": None}}
    with matplotlib.rc_context({"svg.hashsalt": "relnav"}):     # same figure, same bytes
        fig.savefig(buf, format=fmt[1:], dpi=dpi, bbox_inches="tight", **kw)
    return write_atomic(path, buf.getvalue())


def plot_world(world: World, out: str | Path, paths: Mapping[str, Sequence[str]] | None = None,
               **kwargs) -> Path:
    """:func:`draw_world` then :func:`save_figure`; returns the written path."""
    return save_figure(draw_world(world, paths, **kwargs), out)
