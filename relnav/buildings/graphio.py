"""Worlds from and to generic graph files: networkx node-link JSON and GraphML.

Node attributes:

* ``label`` (required): one of :data:`relnav.world.LABELS`;
* ``floor`` (optional): an int, a list of ints, or a string ``"0,1"``;
* ``x`` and ``y``, or ``pos`` (``[x, y]`` or ``"x,y"``) (optional): coordinates;
* ``rect`` (optional): ``[x0, y0, x1, y1]`` or ``"x0,y0,x1,y1"``.

Graph attributes ``name``, ``start`` and ``goal_label`` are used when present.
In GraphML a key's ``<default>`` is the value of every node without ``<data>`` for
that key, as the GraphML specification defines it (``<key attr.name="label"
for="node"><default>ro</default></key>``: every node is a room unless it says
otherwise; also for a key ``for="all"``, or without ``for``).  A yEd file's visible node
text (``y:NodeLabel``) and box (``y:Geometry``) are data of yEd's own ``nodegraphics``
key: the text is the label only where ``label`` is undefined, the box the position only
of a node without ``x``, ``y`` and ``pos``; group nodes are containers, not places
(:mod:`relnav.buildings.graphml`).  A node with one of ``x``/``y`` and neither the other
nor ``pos`` is an error.
Node ids become place names (``str``).  Directed graphs are read as
undirected (a warning lists edges with no reverse); self-loops and
multi-edges are dropped with a warning.  Both ``"links"`` and ``"edges"``
keys are accepted in node-link JSON.
"""
from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path
from typing import Any, Iterable, Mapping

import networkx as nx

from ..errors import InputError
from ..files import atomic_open, read_text, write_atomic
from ..world import LABELS, World
from .diagnostics import NO_GOAL_HINT, WarningCollector


#: Values a label mapping may give besides the labels (see relnav.buildings.indoorgml).
MAPPING_SPECIAL = ("door", "ignore")


def read_json(path: str | Path, what: str) -> Any:
    """The JSON value of the file ``path``; :class:`InputError` naming the file (and the
    line where the fault has one) when it cannot be read, is not UTF-8, is not JSON, or
    nests too deeply for the parser."""
    p = Path(path)
    text = read_text(p, what)
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputError(f"{what} is not JSON: {exc.msg}", path=str(p), line=exc.lineno) from None
    except RecursionError:
        raise InputError(f"{what} nests arrays or objects too deeply", path=str(p)) from None


def read_label_mapping(path: str | Path) -> dict[str, str]:
    """A label mapping file: a JSON object from texts to relnav labels, ``"door"`` or
    ``"ignore"``; errors name the file."""
    data = read_json(path, "the label mapping")
    if not isinstance(data, dict):
        raise InputError("the label mapping must be a JSON object of texts to labels", path=str(path))
    allowed = tuple(LABELS) + MAPPING_SPECIAL
    for k, v in data.items():
        if not isinstance(v, str) or v not in allowed:
            raise InputError(f"label mapping {k!r} -> {v!r}: the value must be one of "
                             f"{', '.join(allowed)}", path=str(path))
    return data


def _finite(v: Any, what: str, node: str, source) -> float:
    try:
        x = float(v)
    except (TypeError, ValueError, OverflowError):
        raise InputError(f"node {node!r}: {what} must be a number, not {_short(v)}", path=source) from None
    if not math.isfinite(x):
        raise InputError(f"node {node!r}: {what} must be a finite number, not {_short(v)}", path=source)
    return x


def _short(v: Any) -> str:
    text = repr(v)
    return text if len(text) <= 60 else text[:60] + "..."


def _nums(v: Any, n: int | None, what: str, node: str, source) -> tuple[float, ...]:
    if isinstance(v, str):
        parts = [p for p in v.replace(";", ",").replace(" ", ",").split(",") if p]
    elif isinstance(v, (list, tuple)):
        parts = list(v)
    else:
        parts = [v]
    out = tuple(_finite(p, what, node, source) for p in parts)
    if n is not None and len(out) != n:
        raise InputError(f"node {node!r}: {what} needs {n} numbers, got {_short(v)}", path=source)
    return out


def goal_ids(goal: str | Iterable[str] | None) -> list[str]:
    """``"a,b"`` or ``["a", "b"]`` as a list of ids (``[]`` for None)."""
    if goal is None:
        return []
    items = goal.split(",") if isinstance(goal, str) else [str(g) for g in goal]
    return [g.strip() for g in items if g.strip()]


def mark_goals(labels: Mapping[str, str], goal: str | Iterable[str] | None, goal_label: str, *,
               aliases: Mapping[str, str] | None = None, source: str | None = None) -> dict[str, str]:
    """``labels`` with every place named by ``goal`` relabelled ``goal_label``.

    ``goal`` names places (or keys of ``aliases``, e.g. an IndoorGML cell id for its
    state); an id that names neither is an :class:`InputError`.
    """
    out = dict(labels)
    for g in goal_ids(goal):
        p = g if g in out else (aliases or {}).get(g)
        if p is None or p not in out:
            known = ", ".join(sorted(out)[:8]) + (" ..." if len(out) > 8 else "")
            raise InputError(f"goal {g!r} is not a place of the import (places: {known})", path=source)
        out[p] = goal_label
    return out


def with_goals(world: World, goal: str | Iterable[str] | None) -> World:
    """``world`` with the places named by ``goal`` relabelled with its goal label."""
    if not goal_ids(goal):
        return world
    return replace(world, labels=mark_goals(world.labels, goal, world.goal_label, source=world.source))


def stacked_groups(pairs: Iterable[tuple[str, str]], key=None) -> list[list[str]]:
    """The connected groups of the ``pairs`` (union-find), each sorted by ``key``
    (default: the name); groups of one are left out."""
    parent: dict[str, str] = {}

    def find(x):
        while parent.setdefault(x, x) != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x
    for a, b in pairs:
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[max(ra, rb)] = min(ra, rb)
    groups: dict[str, list[str]] = {}
    for x in list(parent):
        groups.setdefault(find(x), []).append(x)
    return sorted((sorted(v, key=key) for v in groups.values() if len(v) > 1), key=lambda v: v[0])


def merge_places(g: nx.Graph, groups: Iterable[list[str]]) -> dict[str, str]:
    """Contract each group of nodes of ``g`` into its first node, in place: the first keeps
    its attributes, its ``floor`` becomes the union of the group's floors, the others'
    edges are moved to it.  Returns ``{merged node: kept node}``.

    The importers use it for a vertical passage mapped once per storey (a stair cell per
    level, joined from level to level): one place on all its floors, as a world describes a
    staircase, and as ``relnav drive`` needs (a door joins two places on a common floor).
    """
    alias: dict[str, str] = {}
    for group in groups:
        keep, rest = group[0], group[1:]
        floors = set(g.nodes[keep].get("floor") or ())
        for other in rest:
            floors |= set(g.nodes[other].get("floor") or ())
            for n in list(g.neighbors(other)):
                if n != keep and n not in rest:
                    g.add_edge(keep, n)
            g.remove_node(other)
            alias[other] = keep
        if floors:
            g.nodes[keep]["floor"] = sorted(floors)
    return alias


def _node_attributes(p: str, attrs: Mapping[str, Any], source, labels, floors, coords, rects) -> None:
    """Check the attributes of node ``p`` and put its label, floors, coordinates and box in
    the tables."""
    lab = attrs.get("label")
    if lab is None:
        raise InputError(f"node {p!r} has no label (give every node a 'label' attribute, one of "
                         f"{', '.join(LABELS)}; in GraphML a label key's <default> holds for nodes "
                         f"without their own <data>)", path=source)
    if not isinstance(lab, str) or lab not in LABELS:
        raise InputError(f"node {p!r} has label {_short(lab)}, not one of {', '.join(LABELS)} "
                         f"(graph files carry relnav's labels; texts are not mapped)", path=source)
    labels[p] = lab
    if attrs.get("floor") is not None:
        fl = _nums(attrs["floor"], None, "floor", p, source)
        if not fl or any(f != int(f) for f in fl):
            raise InputError(f"node {p!r}: floors must be integers, got {attrs['floor']!r}", path=source)
        floors[p] = tuple(sorted({int(f) for f in fl}))
    has = [a for a in ("x", "y") if attrs.get(a) is not None]
    if len(has) == 1 and attrs.get("pos") is None:
        raise InputError(f"node {p!r} has {has[0]} but no {'y' if has[0] == 'x' else 'x'} "
                         f"(give both x and y, or pos)", path=source)
    if len(has) == 2:
        coords[p] = (_finite(attrs["x"], "x", p, source), _finite(attrs["y"], "y", p, source))
    elif attrs.get("pos") is not None:
        coords[p] = _nums(attrs["pos"], 2, "pos", p, source)  # type: ignore[assignment]
    if attrs.get("rect") is not None:
        rects[p] = _nums(attrs["rect"], 4, "rect", p, source)  # type: ignore[assignment]


def world_from_nx(g: nx.Graph, *, name: str | None = None, source: str | None = None,
                  goal: str | Iterable[str] | None = None, lines: Mapping[Any, int] | None = None,
                  graph_line: int | None = None) -> World:
    """A World from a networkx graph with node attribute ``label`` (see the module docstring).

    ``goal`` names places (node ids as text) that are relabelled with the goal label;
    ``lines`` gives the line of a node in ``source``, ``graph_line`` that of the graph, for
    the errors about them.
    """
    goal_places = goal
    warn = WarningCollector(source)
    labels: dict[str, str] = {}
    floors: dict[str, tuple[int, ...]] = {}
    coords: dict[str, tuple[float, float]] = {}
    rects: dict[str, tuple[float, float, float, float]] = {}
    ids = {}
    for node, attrs in g.nodes(data=True):
        p = str(node)
        if p in labels:
            raise InputError(f"two nodes are both named {p!r} as text", path=source)
        ids[node] = p
        try:
            _node_attributes(p, attrs, source, labels, floors, coords, rects)
        except InputError as exc:
            if exc.line is None and lines and node in lines:
                raise InputError(exc.message, path=exc.path, line=lines[node]) from None
            raise
    edges = set()
    seen_dir = set()
    for a, b in g.edges():
        pa, pb = ids[a], ids[b]
        if pa == pb:
            warn.add("self-loop dropped", pa)
            continue
        key = (pa, pb) if pa <= pb else (pb, pa)
        if key in edges and not g.is_directed():
            warn.add("multi-edge merged", f"{pa}-{pb}")
        edges.add(key)
        seen_dir.add((pa, pb))
    if g.is_directed():
        for a, b in sorted(seen_dir):
            if (b, a) not in seen_dir:
                warn.add("one-way edges used both ways", f"{a}->{b}")
    ga = g.graph
    start = ga.get("start")
    goal = ga.get("goal_label", "main")
    if not isinstance(goal, str) or goal not in LABELS:
        raise InputError(f"graph attribute goal_label={_short(goal)} is not one of {', '.join(LABELS)}",
                         path=source, line=graph_line)
    if start is not None and (not isinstance(start, (str, int)) or isinstance(start, bool)
                              or str(start) not in labels):
        raise InputError(f"graph attribute start={_short(start)} is not a node of the graph", path=source, line=graph_line)
    gname = name or ga.get("name")
    if gname is not None and not isinstance(gname, (str, int)):
        raise InputError(f"graph attribute name={_short(gname)} must be a text", path=source, line=graph_line)
    labels = mark_goals(labels, goal_places, goal, source=source)
    w = World(name=str(gname or "graph"), labels=labels, edges=tuple(sorted(edges)),
              floors=floors, coords=coords, rects=rects, start=None if start is None else str(start),
              goal_label=goal, source=source)
    if not w.goals():
        warn.add(f"no place labelled {goal} (the goal)", NO_GOAL_HINT)
    warn.emit(stacklevel=4)
    return w


def world_from_node_link(data: dict, *, name: str | None = None, source: str | None = None,
                         goal: str | Iterable[str] | None = None) -> World:
    """A World from a node-link dict (as ``json.load`` returns it)."""
    if not isinstance(data, dict) or not isinstance(data.get("nodes"), list):
        raise InputError("node-link JSON needs an object with a 'nodes' list", path=source)
    links = data.get("links", data.get("edges", []))
    if not isinstance(links, list):
        raise InputError("node-link JSON: 'links'/'edges' must be a list", path=source)
    g = nx.DiGraph() if data.get("directed") else nx.MultiGraph() if data.get("multigraph") else nx.Graph()
    gattrs = data.get("graph") or {}
    if not isinstance(gattrs, dict):
        raise InputError("node-link JSON: 'graph' must be an object of graph attributes", path=source)
    g.graph.update(gattrs)
    for i, nd in enumerate(data["nodes"]):
        if not isinstance(nd, dict) or "id" not in nd:
            raise InputError(f"node #{i} has no 'id'", path=source)
        if not _is_id(nd["id"]):
            raise InputError(f"node #{i}: the id must be a string or an integer, not {_short(nd['id'])}",
                             path=source)
        g.add_node(nd["id"], **{k: v for k, v in nd.items() if k != "id"})
    for i, ln in enumerate(links):
        if not isinstance(ln, dict) or "source" not in ln or "target" not in ln:
            raise InputError(f"link #{i} needs 'source' and 'target'", path=source)
        for end in (ln["source"], ln["target"]):
            if not _is_id(end) or end not in g:
                raise InputError(f"link #{i} names unknown node {_short(end)}", path=source)
        g.add_edge(ln["source"], ln["target"])
    return world_from_nx(g, name=name, source=source, goal=goal)


def _is_id(v: Any) -> bool:
    return isinstance(v, str) or (isinstance(v, int) and not isinstance(v, bool))


def import_node_link(path: str | Path, *, name: str | None = None,
                     goal: str | Iterable[str] | None = None) -> World:
    """Read a networkx node-link JSON file as a World."""
    p = Path(path)
    data = read_json(p, "the graph file")
    return world_from_node_link(data, name=name or None, source=str(p), goal=goal)


def import_graphml(path: str | Path, *, name: str | None = None,
                   goal: str | Iterable[str] | None = None) -> World:
    """Read a GraphML file (node attribute ``label``) as a World; yEd's files too
    (:func:`relnav.buildings.graphml.read_graphml`: a node's ``<data>``, else the key's
    ``<default>``, else the text yEd draws on it); errors about a node name its line."""
    from .graphml import read_graphml_lines

    p = Path(path)
    g, lines, graph_line = read_graphml_lines(p)
    return world_from_nx(g, name=name, source=str(p), goal=goal, lines=lines, graph_line=graph_line)


def world_to_nx(world: World) -> nx.Graph:
    """The world as a networkx graph with GraphML-friendly attributes (strings for lists)."""
    g = nx.Graph(name=world.name, goal_label=world.goal_label)
    if world.start is not None:
        g.graph["start"] = world.start
    for p in world.places:
        attrs: dict[str, Any] = {"label": world.labels[p]}
        if p in world.floors:
            attrs["floor"] = ",".join(str(f) for f in world.floors[p])
        if p in world.coords:
            attrs["x"], attrs["y"] = (float(c) for c in world.coords[p])
        if p in world.rects:
            attrs["rect"] = ",".join(repr(float(c)) for c in world.rects[p])
        g.add_node(p, **attrs)
    g.add_edges_from(world.edges)
    return g


def to_node_link(world: World) -> dict:
    """The world as a node-link dict (``links`` key)."""
    g = world_to_nx(world)
    return {"directed": False, "multigraph": False, "graph": dict(g.graph),
            "nodes": [{"id": n, **a} for n, a in g.nodes(data=True)],
            "links": [{"source": a, "target": b} for a, b in g.edges()]}


def write_node_link(world: World, path: str | Path) -> None:
    """Write the world as node-link JSON (atomically)."""
    write_atomic(path, json.dumps(to_node_link(world), indent=1))


def write_graphml(world: World, path: str | Path) -> None:
    """Write the world as GraphML (atomically)."""
    with atomic_open(path, "wb") as fh:
        nx.write_graphml(world_to_nx(world), fh)
