"""What the robot perceives at a place, and what it has learnt of the map so far.

The robot of the paper (§IV-A) identifies the type of its current place and
the type of the place behind each door.  A :class:`LocalView` is exactly that
percept; it is the only input a navigation policy gets.  A :class:`KnownMap`
accumulates the views: the places visited, the believed label of every place
seen, and the doors seen (a door is known once the robot has stood at one of
its two ends).  Paths through the known map only use known doors.

Nothing here reads files or draws random numbers; label noise lives in
:mod:`relnav.navigation.noise`.
"""
from __future__ import annotations

import weakref
from collections import deque
from dataclasses import dataclass, field
from typing import Any, Iterable, Mapping

import networkx as nx

from ..errors import InputError
from ..world import World


@dataclass(frozen=True)
class LocalView:
    """The percept at one place.

    ``place`` is the robot's place, ``label`` its perceived label; ``doors``
    maps every neighbour (one door away) to its perceived label; ``floors``
    holds the declared floors of the place and of its neighbours (empty when
    the world declares none).  Under label noise the labels are beliefs, not
    necessarily the truth.
    """

    place: str
    label: str
    doors: Mapping[str, str]
    floors: Mapping[str, tuple[int, ...]] = field(default_factory=dict)

    def neighbours(self) -> list[str]:
        """The neighbours, sorted."""
        return sorted(self.doors)

    def facts(self) -> list[tuple[str, tuple]]:
        """The view as the local interpretation, ``(functor, args)`` pairs as the safe loader returns:
        ``in(place)``, one label fact per place seen, ``con(place, n)`` for every door
        (one direction), ``floor(p, f)`` for the declared floors.  Sorted, no duplicates."""
        out = {("in", (self.place,)), (self.label, (self.place,))}
        for n, lab in self.doors.items():
            out.add(("con", (self.place, n)))
            out.add((lab, (n,)))
        for p, fl in self.floors.items():
            for f in fl:
                out.add(("floor", (p, int(f))))
        return sorted(out, key=lambda fa: (fa[0], tuple(map(str, fa[1]))))

    def lowest_floor(self, place: str) -> int | None:
        """Lowest declared floor of ``place`` (the robot's place or a neighbour), else ``None``."""
        fl = self.floors.get(place)
        return min(fl) if fl else None


def adjacency(world: World) -> dict[str, list[str]]:
    """Sorted neighbour lists of every place (O(places + doors); use instead of
    :meth:`World.neighbours` in loops)."""
    adj: dict[str, list[str]] = {p: [] for p in world.labels}
    for a, b in world.edges:
        adj[a].append(b)
        adj[b].append(a)
    for p in adj:
        adj[p].sort()
    return adj


_CACHE: dict[int, tuple[weakref.ref, dict[str, Any]]] = {}


def world_cache(world: World) -> dict[str, Any]:
    """A dictionary that lives as long as ``world`` does, for data derived from it (worlds are
    immutable).  Keyed by identity: a world built again from the same file gets a new one."""
    key = id(world)
    hit = _CACHE.get(key)
    if hit is not None and hit[0]() is world:
        return hit[1]
    data: dict[str, Any] = {}
    _CACHE[key] = (weakref.ref(world, lambda _r, key=key: _CACHE.pop(key, None)), data)
    return data


def shared_adjacency(world: World) -> dict[str, list[str]]:
    """:func:`adjacency` computed once per world; the caller must not modify it."""
    c = world_cache(world)
    if "adjacency" not in c:
        c["adjacency"] = adjacency(world)
    return c["adjacency"]


def shared_goals(world: World) -> frozenset[str]:
    """The goal places of ``world``, computed once per world."""
    c = world_cache(world)
    if "goals" not in c:
        c["goals"] = frozenset(world.goals())
    return c["goals"]


def shared_view(world: World, place: int, ix: "Indexed") -> LocalView:
    """The noise-free view of place id ``place``, built once per world and place (shared: do not
    modify it)."""
    c = world_cache(world)
    views = c.get("views")
    if views is None:
        views = c["views"] = [None] * len(ix.names)
    v = views[place]
    if v is None:
        names, labels = ix.names, world.labels
        p = names[place]
        v = views[place] = _view(world, p, labels[p], {names[q]: labels[names[q]] for q in ix.nbr[place]})
    return v


@dataclass(frozen=True)
class Indexed:
    """A world as integer arrays: ``names[i]`` is place ``i`` (sorted by name, so sorted ids are
    sorted names), ``index`` the inverse, ``nbr[i]`` the sorted neighbour ids of ``i``, ``goal[i]``
    whether ``i`` carries the goal label."""

    names: list[str]
    index: dict[str, int]
    nbr: list[tuple[int, ...]]
    goal: bytearray


def indexed(world: World) -> Indexed:
    """:class:`Indexed` of ``world``, computed once per world."""
    c = world_cache(world)
    if "indexed" not in c:
        adj = shared_adjacency(world)
        names = sorted(adj)
        index = {p: i for i, p in enumerate(names)}
        goal = bytearray(len(names))
        for p in world.goals():
            goal[index[p]] = 1
        c["indexed"] = Indexed(names, index, [tuple(index[q] for q in adj[p]) for p in names], goal)
    return c["indexed"]


def true_view(world: World, place: str, adj: Mapping[str, list[str]] | None = None) -> LocalView:
    """The noise-free :class:`LocalView` of ``place`` in ``world``."""
    if place not in world.labels:
        raise InputError(f"{place!r} is not a place of world {world.name!r}", path=world.source)
    nbrs = adj[place] if adj is not None else world.neighbours(place)
    return _view(world, place, world.labels[place], {n: world.labels[n] for n in nbrs})


def _view(world: World, place: str, label: str, doors: dict[str, str]) -> LocalView:
    floors: dict[str, tuple[int, ...]] = {}
    if world.floors:
        for p in (place, *doors):
            if p in world.floors:
                floors[p] = tuple(world.floors[p])
    return LocalView(place=place, label=label, doors=doors, floors=floors)


class KnownMap:
    """The part of the building the robot knows.

    ``visited`` are the places the robot has entered; ``labels`` the believed
    label of every place seen (entered or seen through a door); ``graph`` the
    known doors (undirected networkx graph over the seen places).  A place is
    *frontier* when it is seen but not visited.
    """

    def __init__(self) -> None:
        self.graph = nx.Graph()
        self.visited: set[str] = set()
        self.labels: dict[str, str] = {}

    # -- updates -------------------------------------------------------------
    def observe(self, view: LocalView) -> None:
        """Record standing at ``view.place`` and seeing its doors; beliefs take the view's labels."""
        self.visited.add(view.place)
        self.labels[view.place] = view.label
        self.graph.add_node(view.place)
        for n, lab in view.doors.items():
            self.graph.add_edge(view.place, n)
            self.labels[n] = lab

    # -- queries -------------------------------------------------------------
    def known(self, place: str) -> bool:
        """Whether ``place`` has been seen."""
        return place in self.graph

    def frontier(self) -> list[str]:
        """Seen but unvisited places (every one is adjacent to a visited place), sorted."""
        return sorted(p for p in self.graph if p not in self.visited)

    def shortest_path(self, source: str, target: str) -> list[str]:
        """A shortest known path ``[source, ..., target]`` (networkx BFS).

        Raises :class:`InputError` when either place is unknown or no known path exists.
        """
        try:
            return nx.shortest_path(self.graph, source, target)
        except (nx.NodeNotFound, nx.NetworkXNoPath) as exc:
            raise InputError(f"no known path from {source!r} to {target!r}") from exc

    def nearest(self, source: str, targets: Iterable[str]) -> tuple[list[str], list[str]]:
        """The targets at minimal known distance from ``source`` and a path to each.

        Returns ``(closest, paths)``: ``closest`` lists the reachable targets at
        the minimal distance in BFS discovery order (neighbours explored in
        sorted order), ``paths[i]`` a shortest path to ``closest[i]``.  Both are
        empty when no target is reachable.  The search stops at the first
        distance layer containing a target.
        """
        return nearest_targets(self.graph.adj, source, set(targets))


def nearest_targets(adj: Mapping[str, Iterable[str]], source: str,
                    targets: set[str]) -> tuple[list[str], list[str]]:
    """Layered BFS from ``source`` to the closest members of ``targets`` (pure core of
    :meth:`KnownMap.nearest`).  ``source`` itself counts when it is a target."""
    if source in targets:
        return [source], [[source]]
    parent: dict[str, str | None] = {source: None}
    layer = [source]
    while layer:
        found: list[str] = []
        nxt: list[str] = []
        for u in layer:
            for v in sorted(adj[u]):
                if v in parent:
                    continue
                parent[v] = u
                nxt.append(v)
                if v in targets:
                    found.append(v)
        if found:
            return found, [_unwind(parent, t) for t in found]
        layer = nxt
    return [], []


def _unwind(parent: Mapping[str, str | None], t: str) -> list[str]:
    out = [t]
    while parent[out[-1]] is not None:
        out.append(parent[out[-1]])  # type: ignore[arg-type]
    out.reverse()
    return out


def bfs_distances(adj: Mapping[str, Iterable[str]], sources: Iterable[str]) -> dict[str, int]:
    """Door-count distance of every place reachable from any of ``sources``."""
    dist = {s: 0 for s in sources}
    q = deque(dist)
    while q:
        u = q.popleft()
        for v in adj[u]:
            if v not in dist:
                dist[v] = dist[u] + 1
                q.append(v)
    return dist
