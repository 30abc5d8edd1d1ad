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

import networkx as nx
import numpy as np

from ..seeding import SeedLike, make_rngs
from ..world import World
from .executor import Decision, NavResult, _Run, check_run_args
from .percept import adjacency, bfs_distances, nearest_targets


def optimal_path(world: World, start: str | None = None) -> NavResult:
    """Shortest path with the full map from ``start`` to the nearest goal place.

    ``reached`` is false (and ``path == [start]``) when no goal is reachable.
    """
    start, _ = check_run_args(world, start, 0)
    return _optimal_core(world, start)


def _optimal_core(world: World, start: str) -> NavResult:
    g = world.graph()
    goals = set(world.goals())
    try:
        dist, paths = nx.multi_source_dijkstra(g, goals, target=start)
    except nx.NetworkXNoPath:
        return NavResult(steps=0, path=[start], reached=False, method="optimal")
    path = list(reversed(paths))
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
    return _lrta_core(world, adjacency(world), start, rng, max_steps, on_enter)


def _lrta_core(world: World, adj, start: str, rng: np.random.Generator, max_steps: int,
               on_enter=None) -> NavResult:
    run = _Run(world, adj, start, None, max_steps, on_enter)
    km = run.km
    frontier = set(km.frontier())
    trace: list[Decision] = []
    while run.can_move():
        here = run.cur
        if not frontier:
            trace.append(Decision(here, run.view, (), None, "exhausted"))
            break
        closest, paths = nearest_targets(km.graph.adj, here, frontier)
        k = int(rng.integers(len(closest))) if len(closest) > 1 else 0
        route = paths[k]
        before = len(run.path)
        view = run.view
        run.travel(route)
        entered = run.path[before:]
        for p in entered:
            frontier.discard(p)
            for n in adj[p]:
                if n not in km.visited:
                    frontier.add(n)
        trace.append(Decision(here, view, tuple(closest), closest[k], "lrta", route=tuple(entered)))
    return NavResult(steps=run.steps, path=run.path, reached=run.cur in run.goals, trace=trace,
                     method="lrta*")


def random_walk(world: World, start: str | None = None, *, seed: SeedLike = None,
                max_steps: int | None = None) -> NavResult:
    """Move to a uniformly drawn neighbour until a goal place or the step limit."""
    start, max_steps = check_run_args(world, start, max_steps)
    (rng,) = make_rngs(seed, 1)
    adj = adjacency(world)
    goals = set(world.goals())
    path = [start]
    cur = start
    while cur not in goals and len(path) - 1 < max_steps and adj[cur]:
        nb = adj[cur]
        cur = nb[int(rng.integers(len(nb)))]
        path.append(cur)
    return NavResult(steps=len(path) - 1, path=path, reached=cur in goals, method="random")
