"""The bounded executor: advice-guided search that is never much worse than searching blind.

:func:`navigate_bounded` has the signature and result type of
:func:`~relnav.navigation.executor.navigate` (the paper's §IV-A executor) and the
same world model: the map is unknown, the robot perceives its place's label and
the labels behind its doors, remembers every view, a step is a place entered,
the run ends on the first goal place (true label) or at ``max_steps``, and label
noise and the two inconsistency strategies are those of
:mod:`relnav.navigation.noise`.

Exact formulation.  The robot keeps the *frontier* (places seen through a door,
never entered), *AltS* (frontier places the advice proposed but the robot did not
take, each with the number of the decision that pushed it) and a *credit* for
the advice, a number in ``[0, CREDIT]`` that starts at ``CREDIT``; the advice is
*trusted* while ``credit > 0``.  Each decision at place ``x``:

1. The policy proposes ``A = alternatives(view)`` (duplicates removed, order
   kept; a proposal that is not behind a door raises :class:`ModelError`).  The
   *fresh* proposals are the unvisited ones; every fresh proposal is put on (or
   moved to the top of) AltS.
2. Credit.  If the robot entered ``x`` on the advice's word (a ``"policy"`` move
   or a travel to an AltS entry) the advice is scored: *failure* (credit
   ``- FAILURE``) when ``A`` has no fresh place (it leads into a loop or a dead
   end), *success* (credit ``+ SUCCESS``, at most ``CREDIT``) otherwise.  Every
   label inconsistency noticed on entering a place is a failure too, whatever
   led there.
3. Candidates.  ``d`` is the known distance (door count over known doors) from
   ``x`` to the closest frontier place and ``C`` the frontier places at
   distance ``d``, in breadth-first discovery order (neighbours in sorted
   order).  **The robot only ever heads for a member of ``C``**: it never walks
   past an unvisited place that is closer than its target.  This is uninformed
   LRTA* with maximal lookahead (greedy mapping, see
   :mod:`relnav.navigation.baselines`); the advice only decides *which* closest
   place comes first.
4. Choice among ``C``, first rule that applies:

   a. ``"goal-seen"``: members whose believed label is the goal label (a hall
      seen behind a door is entered whether the advice proposed it or not);
   b. ``"policy"`` (trusted advice): fresh proposals in ``C`` (only when
      ``d == 1``);
   c. ``"backtrack"`` (trusted advice): AltS entries in ``C``, the most recently
      pushed ones;
   d. ``"frontier"``: all of ``C`` (uninformed).

   Ties inside a rule are broken uniformly (seeded numpy ``Generator``).  The
   robot travels a shortest known path to the chosen place (every place passed
   is entered and perceived; all of them are visited places, because the target
   is a closest unvisited one).  The trace's ``cause`` is ``"loop"`` when the
   advice proposed only visited places and ``"dead-end"`` when it proposed
   nothing.
5. Inconsistency strategies.  Strategy 1 stays and goes on.  Strategy 0 goes
   back to the previous place (one step, reason ``"inconsistent-back"``) and
   decides again from there -- only while the advice is trusted: the return is
   made to re-decide with corrected beliefs, which is worthless once the advice
   is discounted (uninformed search does not read labels).
6. If the frontier is empty, nothing is left to explore: ``reached = False``
   (reason ``"exhausted"``).

Consequences.  With no advice or with advice that is always discounted, the
run is uninformed LRTA* with the goal-seen rule (which can only shorten it).
Advice that keeps leading into loops, dead ends or inconsistencies loses its
credit after ``CREDIT / FAILURE`` net failures and the robot degrades to
uninformed LRTA*; advice that keeps proposing new places keeps its credit.
Because every move heads for a closest unvisited place, no advice can make the
robot explore a region farther away before a nearer one; advice changes only
the order among equally close places.  ``on_enter`` is called as in
:func:`~relnav.navigation.executor.navigate`.

:func:`navigate_bounded` validates its arguments and calls the pure core
:func:`_bounded_core`; nothing here does I/O.
"""
from __future__ import annotations

from typing import Callable, Mapping

import numpy as np

from ..errors import InputError, ModelError
from ..world import World
from .executor import Decision, NavResult, SeedLike, _Run, check_run_args, make_rngs
from .noise import LabelSensor, validate_noise
from .percept import LocalView, adjacency, nearest_targets

#: Initial and maximal credit of the advice.
CREDIT = 2.0
#: Credit lost per failure (loop, dead end, noticed inconsistency).
FAILURE = 1.0
#: Credit regained per success (the advice proposed an unvisited place again).
SUCCESS = 0.5


def navigate_bounded(world: World, policy, start: str | None = None, *, seed: SeedLike = None,
                     max_steps: int | None = None, noise: float = 0.0, strategy: int = 1,
                     on_enter: Callable[[str, str], None] | None = None) -> NavResult:
    """Run ``policy`` from ``start`` in the unknown ``world`` with the bounded executor.

    Arguments, defaults, errors and result are those of
    :func:`~relnav.navigation.executor.navigate`; the procedure is the module
    docstring's.
    """
    start, max_steps = check_run_args(world, start, max_steps)
    if not callable(getattr(policy, "alternatives", None)):
        raise InputError(f"policy must have an alternatives(view) method, got {type(policy).__name__}")
    eps, strategy = validate_noise(noise, strategy)
    choice_rng, noise_rng = make_rngs(seed, 2)
    sensor = LabelSensor(world.labels, eps, noise_rng) if eps > 0 else None
    if on_enter is not None and not callable(on_enter):
        raise InputError(f"on_enter must be callable, got {type(on_enter).__name__}")
    res = _bounded_core(world, adjacency(world), policy.alternatives, start, choice_rng, sensor,
                        max_steps, strategy, on_enter)
    res.method = getattr(policy, "method_name", None) or type(policy).__name__
    return res


def _pick(rng: np.random.Generator, items: list[str]) -> str:
    return items[int(rng.integers(len(items)))] if len(items) > 1 else items[0]


def _bounded_core(world: World, adj: Mapping[str, list[str]],
                  alternatives: Callable[[LocalView], list[str]], start: str,
                  rng: np.random.Generator, sensor: LabelSensor | None, max_steps: int,
                  strategy: int, on_enter: Callable[[str, str], None] | None = None,
                  credit0: float = CREDIT, failure: float = FAILURE,
                  success: float = SUCCESS) -> NavResult:
    run = _Run(world, adj, start, sensor, max_steps, on_enter)
    km = run.km
    goal = world.goal_label
    frontier = set(km.frontier())
    alts: dict[str, int] = {}     # AltS: proposed, unvisited place -> number of the decision
    rejected: set[str] = set()    # unvisited places the advice saw and did not propose
    credit = credit0
    trace: list[Decision] = []
    seen_incons = run.inconsistencies
    scored = False                # the robot stands on a place the advice proposed
    n = 0

    def entered(places: list[str]) -> None:
        for p in places:
            frontier.discard(p)
            alts.pop(p, None)
            rejected.discard(p)
            for q in adj[p]:
                if q not in km.visited:
                    frontier.add(q)

    while run.can_move():
        n += 1
        view, here = run.view, run.cur
        props: list[str] = []
        for a in alternatives(view):
            if a not in view.doors:
                raise ModelError(f"policy proposed {a!r} at {here!r}, which is not behind a door "
                                 f"(doors: {sorted(view.doors)})")
            if a not in props:
                props.append(a)
        fresh = [p for p in props if p not in km.visited]
        for p in view.doors:
            if p in km.visited:
                continue
            if p in fresh:
                alts[p] = n
                rejected.discard(p)
            elif p not in alts:
                rejected.add(p)
        if scored:
            credit = min(credit0, credit + success) if fresh else credit - failure
        if run.inconsistencies > seen_incons:
            credit -= failure * (run.inconsistencies - seen_incons)
            seen_incons = run.inconsistencies
        credit = max(credit, 0.0)
        trusted = credit > 0
        cause = None if fresh else ("loop" if props else "dead-end")
        if not frontier:
            trace.append(Decision(here, view, tuple(props), None, "exhausted", cause))
            break
        goals = {c for c in frontier if km.labels.get(c) == goal}
        cands = (frontier - rejected) | goals if trusted else frontier
        closest, paths = nearest_targets(km.graph.adj, here, cands or frontier)
        if not closest:  # cannot happen: frontier places are seen, the known map is connected
            trace.append(Decision(here, view, tuple(props), None, "exhausted", cause))
            break
        idx = {c: i for i, c in enumerate(closest)}
        pool = [c for c in closest if c in goals]
        reason = "goal-seen"
        if not pool and trusted:
            pool, reason = [c for c in fresh if c in idx], "policy"
            if not pool:
                top = max((alts[c] for c in closest if c in alts), default=None)
                if top is not None:
                    pool, reason = [c for c in closest if alts.get(c) == top], "backtrack"
        if not pool:
            pool, reason = closest, "frontier"
        target = _pick(rng, pool)
        endorsed = target in alts
        route = paths[idx[target]]
        prev = route[-2] if len(route) > 1 else here
        before = len(run.path)
        run.travel(route)
        went = run.path[before:]
        entered(went)
        trace.append(Decision(here, view, tuple(props), target, reason, cause, tuple(went)))
        arrived = bool(went) and went[-1] == target
        scored = endorsed and arrived
        if (strategy == 0 and trusted and arrived and run.inconsistencies > seen_incons
                and run.can_move()):
            credit = max(credit - failure * (run.inconsistencies - seen_incons), 0.0)
            seen_incons = run.inconsistencies
            if credit > 0:
                here2 = run.cur
                run.move(prev)
                trace.append(Decision(here2, None, (), prev, "inconsistent-back", route=(prev,)))
                scored = False
    return NavResult(steps=run.steps, path=run.path, reached=run.cur in run.goals, trace=trace,
                     method="policy", inconsistencies=run.inconsistencies,
                     observations=sensor.observations if sensor else 0,
                     flips=sensor.flips if sensor else 0)
