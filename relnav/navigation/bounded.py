"""The bounded executor: advice-guided search that is never much worse than searching blind.

:func:`navigate_bounded` has the signature and result type of
:func:`~relnav.navigation.executor.navigate` (the paper's §IV-A executor) and the
same world model: the map is unknown, the robot perceives its place's label and
the labels behind its doors, remembers every view, a step is a place entered,
the run ends on the first goal place (true label) or at ``max_steps``, and label
noise and the two inconsistency strategies are those of
:mod:`relnav.navigation.noise`.

Exact formulation.  The robot keeps the *frontier* (places seen through a door,
never entered), *AltS* (frontier places the advice proposed, each with the number
of the decision that last proposed it), the *rejected* places (frontier places
the advice saw behind a door and did not propose, at a decision where it
proposed something else, and has not proposed since) and a *credit*
for the advice, a number in ``[0, CREDIT]`` that starts at ``CREDIT``; the
advice is *trusted* while ``credit > 0``.  Each decision at place ``x``:

1. Advice.  The policy proposes ``A = alternatives(view)`` (duplicates removed,
   order kept; a proposal that is not behind a door raises :class:`ModelError`).
   The *fresh* proposals are the unvisited ones.  Every fresh proposal goes on
   AltS with the current decision number (and leaves the rejected set); if ``A``
   is not empty, every other unvisited neighbour not on AltS becomes rejected.
2. Credit.  If the robot stands on a place the advice proposed (it was on AltS
   when the robot headed for it) the advice is scored: *failure* (credit
   ``- FAILURE``) when ``A`` has no fresh place -- the advice led into a loop
   (``cause = "loop"``: it proposes only visited places) or a dead end
   (``"dead-end"``: it proposes nothing) -- and *success* (credit ``+ SUCCESS``,
   at most ``CREDIT``) otherwise.  Every label inconsistency noticed on entering
   a place, whatever led there, costs ``INCONSISTENCY``.  The credit never goes
   below 0.
3. Candidates.  While the labels are trusted (see 4a) and some frontier place
   is believed to be the goal, the candidates are those places: a hall seen
   behind a door is entered next, even if it was seen a few doors back.
   Otherwise, while the advice is trusted, the candidates are the frontier
   places that are not rejected; if there are none, and whenever the advice is
   not trusted, the candidates are the whole frontier.  ``C`` are the candidates at the smallest known distance ``d`` from
   ``x`` (door count over known doors), in breadth-first discovery order
   (neighbours in sorted order).  **The robot only heads for a member of ``C``**:
   it never walks past an unvisited candidate that is closer than its target --
   in particular not past a visible goal, nor, in the paper executor's way, past
   newly proposed places to reach an old AltS entry, nor (once the advice is
   discounted) past any unvisited place.  It may walk past places the trusted
   advice rejected: that is how it follows advice that skips the rooms along a
   corridor.
4. Choice among ``C``, first rule that applies (ties inside a rule uniform,
   seeded numpy ``Generator``):

   a. ``"goal-seen"`` (trusted labels): members whose believed label is the goal
      label (a hall seen behind a door is entered whether the advice proposed it
      or not).  The labels have their own credit in ``[LABEL_FLOOR,
      LABEL_CREDIT]``, starting at ``LABEL_START = 0``: every noticed
      inconsistency costs 1, every place entered for the first time without one
      earns ``LABEL_SUCCESS``; the labels are trusted while it is positive --
      so not at the first decision, before any entry has confirmed a label.
      (Under heavy noise a believed goal is worse than none: with every label
      wrong it is never the goal, and preferring it delays the true one; at
      the first decision nothing tells the two cases apart.)
   b. ``"policy"`` (trusted advice): fresh proposals (only when ``d == 1``);
   c. ``"backtrack"`` (trusted advice): the AltS entries proposed last;
   d. ``"frontier"``: all of ``C``.

   The robot travels a shortest known path to the chosen place (every place
   passed is entered and perceived; the known map grows on the way).
5. Inconsistency strategies.  Strategy 1 stays and goes on.  Strategy 0 decides
   again at the previous place ``q`` with the corrected belief, without walking:
   if the advice was trusted before the inconsistency and the policy, evaluated on what the robot now believes it would see at ``q``,
   proposes an unvisited place other than the current one, the robot goes back to
   ``q`` (one step, reason ``"inconsistent-back"``) and decides from there;
   otherwise it stays.  (The paper's Strategy 0 always goes back, which costs a
   step per inconsistency whatever the advice says.)
6. If the frontier is empty, nothing is left to explore: ``reached = False``
   (reason ``"exhausted"``).

Consequences.  Without advice (empty proposals: nothing is rejected, nothing is
ever scored) and once the advice is discounted the run is uninformed LRTA* with
maximal lookahead (greedy mapping, :mod:`relnav.navigation.baselines`; the same
seed gives the same choices) except that, once the labels are confirmed, a goal
seen behind a door is entered next, by the shortest known way -- so without
noise it needs more steps than LRTA* on the same run only where LRTA*, by
luck, reaches a goal through a loop not yet seen; at noise 1 (every label
wrong) it makes LRTA*'s first decision and scores as LRTA* (E4).  Advice that keeps leading into loops, dead ends or
inconsistencies loses its credit after ``CREDIT / FAILURE`` net loops and dead
ends or one inconsistency (``SUCCESS`` per success earns some back).  Advice that keeps proposing new
places keeps it and is followed much as the paper's executor follows it (a
uniform choice among its proposals, on a loop the nearest AltS entry, the most
recent first), except that the choice is made among the unvisited proposals
only, a visible goal is always entered, and when no AltS entry is left the
robot explores the nearest unvisited places.  ``on_enter`` is called as in
:func:`~relnav.navigation.executor.navigate`.

At noise 1 (every label observation wrong: labels and advice carry no information) the
difference from LRTA* on the same run comes from three places: the first decision; the labels,
trusted after one entry without an inconsistency (at noise 1 some entries are consistent by
chance), which let rule 4a head for a believed hall that is never the hall; and advice that
earns its credit back later.  The first decision cannot be helped: it is made before any place
has been entered, where noise 0 and noise 1 look the same, so an executor that follows advice
at all follows it there, and only ignoring the advice at the first decision (which costs at
noise 0) removes it.  It is the floor of every executor that follows advice before any
evidence: against LRTA* at noise 1 it is met or missed by the draw, not by a rule.  The
figures (``bench/bench_noise_floor.py``) are in ``docs/navigation.md``, "At noise 1".

:func:`navigate_bounded` validates its arguments and calls the pure core
:func:`_bounded_core`; nothing here does I/O.
"""
from __future__ import annotations

from typing import Callable, Mapping

import numpy as np

from ..errors import ModelError
from ..world import World
from .executor import Decision, NavResult, SeedLike, _Run, navigate, prepare_run
from .noise import LabelSensor
from .percept import LocalView, nearest_targets, shared_adjacency

#: Initial and maximal credit of the advice.
CREDIT = 2.0
#: Credit the advice loses per loop or dead end it led into.
FAILURE = 1.0
#: Credit the advice loses per noticed label inconsistency (the advice reads labels).
INCONSISTENCY = 2.0
#: Credit the advice regains per success (it proposed an unvisited place again).
SUCCESS = 0.5
#: The labels' credit (it gates the goal-seen rule): starts at LABEL_START, at most
#: LABEL_CREDIT, at least LABEL_FLOOR; a noticed inconsistency costs 1, a place entered
#: for the first time without one earns LABEL_SUCCESS.  Starting at 0, the labels are
#: trusted only once a place has been entered without an inconsistency: at the first
#: decision nothing tells right labels from wrong ones.
LABEL_START = 0.0
LABEL_CREDIT = 1.0
LABEL_FLOOR = -2.0
LABEL_SUCCESS = 0.25


def navigate_bounded(world: World, policy, start: str | None = None, *, seed: SeedLike = None,
                     max_steps: int | None = None, noise: float = 0.0, strategy: int = 1,
                     on_enter: Callable[[str, str], None] | None = None) -> NavResult:
    """Run ``policy`` from ``start`` in the unknown ``world`` with the bounded executor.

    Arguments, defaults, errors and result are those of
    :func:`~relnav.navigation.executor.navigate`; the procedure is the module
    docstring's.
    """
    start, max_steps, strategy, choice_rng, sensor = prepare_run(
        world, policy, start, seed, max_steps, noise, strategy, on_enter)
    res = _bounded_core(world, shared_adjacency(world), policy.alternatives, start, choice_rng, sensor,
                        max_steps, strategy, on_enter)
    res.method = getattr(policy, "method_name", None) or type(policy).__name__
    return res


def _pick(rng: np.random.Generator, items: list[str]) -> str:
    return items[int(rng.integers(len(items)))] if len(items) > 1 else items[0]


def _bounded_core(world: World, adj: Mapping[str, list[str]],
                  alternatives: Callable[[LocalView], list[str]], start: str,
                  rng: np.random.Generator, sensor: LabelSensor | None, max_steps: int,
                  strategy: int, on_enter: Callable[[str, str], None] | None = None) -> NavResult:
    credit0, failure, success = CREDIT, FAILURE, SUCCESS
    run = _Run(world, adj, start, sensor, max_steps, on_enter)
    km = run.km
    goal = world.goal_label
    frontier = set(km.frontier())
    alts: dict[str, int] = {}     # AltS: proposed, unvisited place -> number of the decision
    rejected: set[str] = set()    # unvisited places the advice saw and did not propose
    credit = credit0              # the advice's credit
    labels_ok = LABEL_START       # the labels' credit
    trace: list[Decision] = []
    seen_incons = run.inconsistencies
    scored = False                # the robot stands on a place the advice proposed
    n = 0

    def advise(view: LocalView) -> list[str]:
        props: list[str] = []
        for a in alternatives(view):
            if a not in view.doors:
                raise ModelError(f"policy proposed {a!r} at {view.place!r}, which is not behind a door "
                                 f"(doors: {sorted(view.doors)})")
            if a not in props:
                props.append(a)
        return props

    def entered(places: list[str], first: int) -> None:
        """Book-keeping after entering ``places`` (``first`` of them for the first time)."""
        nonlocal credit, labels_ok, seen_incons
        for p in places:
            frontier.discard(p)
            alts.pop(p, None)
            rejected.discard(p)
            for q in adj[p]:
                if q not in km.visited:
                    frontier.add(q)
        bad = run.inconsistencies - seen_incons
        seen_incons = run.inconsistencies
        credit = max(credit - INCONSISTENCY * bad, 0.0)
        labels_ok = min(LABEL_CREDIT, max(labels_ok + LABEL_SUCCESS * (first - bad) - bad, LABEL_FLOOR))

    def view_of(p: str) -> LocalView:
        """What the robot now believes it would see at the visited place ``p``."""
        doors = {q: km.labels[q] for q in km.graph.adj[p]}
        floors = {q: tuple(world.floors[q]) for q in (p, *doors) if q in world.floors} if world.floors else {}
        return LocalView(place=p, label=km.labels[p], doors=doors, floors=floors)

    while run.can_move():
        n += 1
        view, here = run.view, run.cur
        props = advise(view)
        fresh = [p for p in props if p not in km.visited]
        for p in view.doors:
            if p in km.visited:
                continue
            if p in fresh:
                alts[p] = n
                rejected.discard(p)
            elif props and p not in alts:
                rejected.add(p)
        if scored:
            credit = min(credit0, credit + success) if fresh else max(credit - failure, 0.0)
        trusted = credit > 0
        cause = None if fresh else ("loop" if props else "dead-end")
        if not frontier:
            trace.append(Decision(here, view, tuple(props), None, "exhausted", cause))
            break
        goals = {c for c in frontier if km.labels.get(c) == goal} if labels_ok > 0 else set()
        cands = goals or ((frontier - rejected) if trusted else frontier) or frontier
        closest, paths = nearest_targets(km.graph.adj, here, cands)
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
        before, known = len(run.path), len(km.visited)
        run.travel(route)
        went = run.path[before:]
        noticed, trusted_before = run.inconsistencies > seen_incons, credit > 0
        entered(went, len(km.visited) - known)
        trace.append(Decision(here, view, tuple(props), target, reason, cause, tuple(went)))
        arrived = bool(went) and went[-1] == target
        scored = endorsed and arrived
        if strategy == 0 and noticed and arrived and trusted_before and run.can_move():
            # decide again at prev with the corrected belief; go back only for another new place
            again = advise(view_of(prev))
            if any(p != target and p not in km.visited for p in again):
                run.move(prev)
                trace.append(Decision(target, None, (), prev, "inconsistent-back", route=(prev,)))
                scored = False
    return NavResult(steps=run.steps, path=run.path, reached=run.cur in run.goals, trace=trace,
                     method="policy", inconsistencies=run.inconsistencies,
                     observations=sensor.observations if sensor else 0,
                     flips=sensor.flips if sensor else 0)


#: Executor name -> run function ``(world, policy, start=None, *, seed, max_steps, noise,
#: strategy, on_enter) -> NavResult``: ``"paper"`` is §IV-A (:func:`navigate`), ``"bounded"``
#: this module's :func:`navigate_bounded`.
EXECUTORS = {"paper": navigate, "bounded": navigate_bounded}
