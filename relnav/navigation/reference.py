"""Step-by-step implementations of the baselines, kept as the reference for the fast ones.

:mod:`relnav.navigation.baselines` computes the optimal paths of a world with one breadth-first
search from its goals, runs LRTA* on integer arrays and replays a random walk's draws from the
raw bit stream.  The functions here are the straightforward versions they replaced (one
networkx Dijkstra per start, a networkx known map updated at every place entered, one
``Generator.integers`` call per step), and the paper executor's preparation of a run as it was
(the adjacency lists and the goal list rebuilt for every run).  Both must give identical results
for the same seed:
the tests check it on many seeds and ``bench/bench_executor.py`` times one against the other.
"""
from __future__ import annotations

import networkx as nx
import numpy as np

from ..world import World
from .executor import Decision, NavResult, _navigate_core, _Run, check_run_args, make_rngs
from .percept import adjacency, nearest_targets


def optimal_path(world: World, start: str | None = None) -> NavResult:
    """Shortest path from ``start`` to the nearest goal: one networkx Dijkstra per call."""
    start, _ = check_run_args(world, start, 0)
    g = world.graph()
    goals = set(world.goals())
    try:
        dist, paths = nx.multi_source_dijkstra(g, goals, target=start)
    except nx.NetworkXNoPath:
        return NavResult(steps=0, path=[start], reached=False, method="optimal")
    path = list(reversed(paths))
    return NavResult(steps=len(path) - 1, path=path, reached=True, method="optimal")


def lrta_star(world: World, start: str | None = None, *, seed=None, max_steps: int | None = None,
              on_enter=None) -> NavResult:
    """Uninformed LRTA* (greedy mapping) with a networkx known map, step by step."""
    start, max_steps = check_run_args(world, start, max_steps)
    (rng,) = make_rngs(seed, 1)
    adj = adjacency(world)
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


def random_walk(world: World, start: str | None = None, *, seed=None,
                max_steps: int | None = None) -> NavResult:
    """A uniformly drawn neighbour per step, one ``Generator.integers`` call each."""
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


def navigate(world: World, policy, start: str | None = None, *, seed=None, max_steps: int | None = None,
             noise: float = 0.0, strategy: int = 1, on_enter=None) -> NavResult:
    """:func:`relnav.navigation.navigate` with the adjacency lists and the goal list built anew for
    the run (the same core)."""
    from .noise import LabelSensor, validate_noise

    goals = set(world.goals())  # as the old check_run_args did (its _Run listed them once more)
    start, max_steps = check_run_args(world, start, max_steps)
    assert goals
    eps, strategy = validate_noise(noise, strategy)
    choice_rng, noise_rng = make_rngs(seed, 2)
    sensor = LabelSensor(world.labels, eps, noise_rng) if eps > 0 else None
    res = _navigate_core(world, adjacency(world), policy.alternatives, start, choice_rng, sensor, max_steps,
                         strategy, on_enter)
    res.method = getattr(policy, "method_name", None) or type(policy).__name__
    return res
