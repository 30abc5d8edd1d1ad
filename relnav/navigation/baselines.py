"""Baselines of the paper's §IV-C: optimal path, uninformed LRTA*, random walk.

* :func:`optimal_path` -- the full map is known: a shortest path (door count)
  from the start to the nearest goal place (networkx BFS; ties broken by
  networkx' deterministic order).
* :func:`lrta_star` -- uninformed LRTA* with maximal lookahead in Koenig's
  exploration setting (Koenig, Tovey & Smirnov, "Performance bounds for
  planning in unknown terrain", AIJ 2003; Koenig 2001 "Minimax real-time
  heuristic search"): the map is unknown, all heuristic values are zero
  ("uninformed"), and the lookahead covers the whole known map.  With these
  settings LRTA* coincides with *greedy mapping*: the robot always moves
  along a shortest known path to the closest unvisited place it knows of
  (a frontier place: seen through a door, never entered).  Ties between
  equally close frontier places are broken uniformly by a seeded numpy
  ``Generator``.  Labels are not used except to notice the goal when the
  robot enters it (uninformed: a goal seen behind a door is not preferred).
  Every place entered counts as a step and is perceived on the way.
* :func:`random_walk` -- each step moves to a uniformly drawn neighbour.

All return :class:`~relnav.navigation.executor.NavResult`; ``reached`` is
false when the step limit is hit or (LRTA*) every reachable place has been
visited without finding the goal.
"""
from __future__ import annotations

import numpy as np

from ..seeding import SeedLike, make_rngs
from ..world import World
from .executor import Decision, LazyTrace, NavResult, check_run_args
from .percept import adjacency, bfs_distances, indexed, shared_view, world_cache


def optimal_path(world: World, start: str | None = None) -> NavResult:
    """Shortest path with the full map from ``start`` to the nearest goal place.

    ``reached`` is false (and ``path == [start]``) when no goal is reachable.  One
    breadth-first search from the goals serves every start of a world (the tree is
    kept while the world lives); it visits the goals and the neighbours in the order
    networkx' ``multi_source_dijkstra`` on :meth:`World.graph` does, so the path is
    the one that function returns.
    """
    start, _ = check_run_args(world, start, 0)
    return _optimal_core(world, start)


def _goal_tree(world: World) -> dict[str, str | None]:
    """Parent of every place on a shortest path towards the goals (goals: ``None``)."""
    c = world_cache(world)
    tree = c.get("goal_tree")
    if tree is None:
        g = world.graph()
        adj = g.adj
        tree = {}
        queue = []
        for s in set(world.goals()):  # the source order of networkx' multi-source search
            tree[s] = None
            queue.append(s)
        i = 0
        while i < len(queue):
            v = queue[i]
            i += 1
            for u in adj[v]:
                if u not in tree:
                    tree[u] = v
                    queue.append(u)
        c["goal_tree"] = tree
    return tree


def _optimal_core(world: World, start: str) -> NavResult:
    tree = _goal_tree(world)
    if start not in tree:
        return NavResult(steps=0, path=[start], reached=False, method="optimal")
    path = [start]
    while tree[path[-1]] is not None:
        path.append(tree[path[-1]])  # type: ignore[arg-type]
    return NavResult(steps=len(path) - 1, path=path, reached=True, method="optimal")


def optimal_steps(world: World) -> dict[str, int]:
    """Door-count distance to the nearest goal of every place that can reach one."""
    return bfs_distances(adjacency(world), world.goals())


def lrta_star(world: World, start: str | None = None, *, seed: SeedLike = None,
              max_steps: int | None = None, on_enter=None) -> NavResult:
    """Uninformed LRTA* with maximal lookahead (greedy mapping); see the module docstring.

    ``on_enter(here, there)`` is called before every place entered (as in
    :func:`~relnav.navigation.executor.navigate`)."""
    start, max_steps = check_run_args(world, start, max_steps)
    (rng,) = make_rngs(seed, 1)
    return _lrta_core(world, start, rng, max_steps, on_enter)


def _lrta_core(world: World, start: str, rng: np.random.Generator, max_steps: int,
               on_enter=None) -> NavResult:
    # Integer ids in name order, so "neighbours in sorted order" is the order of nbr[u].
    # Every place expanded by the search is a visited one (a frontier place reached by
    # the search is a target, and the search stops at the first layer holding one), and
    # the doors of a visited place are all known: the known map needs no graph of its own.
    ix = indexed(world)
    names, nbr, goal = ix.names, ix.nbr, ix.goal
    n = len(names)
    visited = bytearray(n)
    frontier = bytearray(n)
    n_front = 0
    cur = ix.index[start]
    path = [cur]

    def enter(p: int) -> None:
        nonlocal n_front
        visited[p] = 1
        if frontier[p]:
            frontier[p] = 0
            n_front -= 1
        for q in nbr[p]:
            if not visited[q] and not frontier[q]:
                frontier[q] = 1
                n_front += 1

    draws = _Draws(rng, 256)
    below = draws.below
    log: list[tuple] = []         # (here, closest, target, first, last): path[first:last] entered
    append = log.append
    enter(cur)
    steps = 0
    while steps < max_steps and not goal[cur]:
        here = cur
        if not n_front:
            append((here, None, None, 0, 0))
            break
        nb = nbr[here]
        closest = [q for q in nb if frontier[q]]
        if closest:
            target = closest[below(len(closest))] if len(closest) > 1 else closest[0]
            route = (target,)
        else:
            parent = {here: -1}
            layer = [here]
            while layer and not closest:
                nxt = []
                for u in layer:
                    for v in nbr[u]:
                        if v in parent:
                            continue
                        parent[v] = u
                        nxt.append(v)
                        if frontier[v]:
                            closest.append(v)
                layer = nxt
            target = closest[below(len(closest))] if len(closest) > 1 else closest[0]
            back = [target]
            while parent[back[-1]] != here:
                back.append(parent[back[-1]])
            route = back[::-1]
        first = len(path)
        for p in route:
            if steps >= max_steps or goal[cur]:
                break
            if on_enter is not None:
                on_enter(names[cur], names[p])
            path.append(p)
            steps += 1
            cur = p
            if not visited[p]:  # enter p: the places behind its doors become frontier
                enter(p)
        append((here, closest, target, first, len(path)))

    def build() -> list[Decision]:
        out = []
        for here, closest, target, first, last in log:
            view = shared_view(world, here, ix)
            if closest is None:
                out.append(Decision(names[here], view, (), None, "exhausted"))
            else:
                out.append(Decision(names[here], view, tuple([names[c] for c in closest]), names[target], "lrta",
                                    route=tuple([names[q] for q in path[first:last]])))
        return out

    return NavResult(steps=steps, path=[names[p] for p in path], reached=bool(goal[cur]),
                     trace=LazyTrace(build), method="lrta*")


def random_walk(world: World, start: str | None = None, *, seed: SeedLike = None,
                max_steps: int | None = None) -> NavResult:
    """Move to a uniformly drawn neighbour until a goal place or the step limit.

    The draw of a step with ``k`` neighbours is ``Generator.integers(k)`` of the run's
    Generator (none when ``k == 1``), computed from the bit generator's raw 64-bit
    output in bulk exactly as numpy does it (two 32-bit halves per word, low half
    first; Lemire's multiply-and-reject), so the walk is the one of one
    ``integers`` call per step, without the cost of a call per step.
    """
    start, max_steps = check_run_args(world, start, max_steps)
    (rng,) = make_rngs(seed, 1)
    ix = indexed(world)
    nbr, goal = ix.nbr, ix.goal
    cur = ix.index[start]
    path = [cur]
    bits = rng.bit_generator
    halves: list[int] = []
    i = 0
    steps = 0
    while not goal[cur] and steps < max_steps:
        nb = nbr[cur]
        k = len(nb)
        if k == 0:
            break
        if k == 1:
            cur = nb[0]
        else:
            if i >= len(halves):
                halves, i = _halves(bits, min(4096, max_steps - steps + 1)), 0
            m = halves[i] * k
            i += 1
            if (m & 0xFFFFFFFF) < k:  # Lemire's rejection (probability below k / 2**32)
                threshold = (0x100000000 - k) % k
                while (m & 0xFFFFFFFF) < threshold:
                    if i >= len(halves):
                        halves, i = _halves(bits, 64), 0
                    m = halves[i] * k
                    i += 1
            cur = nb[m >> 32]
        path.append(cur)
        steps += 1
    names = ix.names
    return NavResult(steps=steps, path=[names[p] for p in path], reached=bool(goal[cur]), method="random")


class _Draws:
    """``Generator.integers(k)`` of one Generator, draw after draw, from its raw bits in bulk
    (see :func:`random_walk`); the Generator itself must not be used meanwhile."""

    __slots__ = ("bits", "halves", "i", "chunk")

    def __init__(self, rng: np.random.Generator, chunk: int):
        self.bits, self.halves, self.i, self.chunk = rng.bit_generator, [], 0, chunk

    def _next(self) -> int:
        if self.i >= len(self.halves):
            self.halves, self.i = _halves(self.bits, self.chunk), 0
        self.i += 1
        return self.halves[self.i - 1]

    def below(self, k: int) -> int:
        if k == 1:
            return 0
        m = self._next() * k
        if (m & 0xFFFFFFFF) < k:
            threshold = (0x100000000 - k) % k
            while (m & 0xFFFFFFFF) < threshold:
                m = self._next() * k
        return m >> 32


def _halves(bits, n: int) -> list[int]:
    """The next ``2 n`` 32-bit outputs of ``bits`` (low half of each raw word first)."""
    raw = bits.random_raw(n)
    out = np.empty(2 * n, dtype=np.uint64)
    out[0::2] = raw & np.uint64(0xFFFFFFFF)
    out[1::2] = raw >> np.uint64(32)
    return out.tolist()
