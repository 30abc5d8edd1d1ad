"""Policy-guided search of an unknown building (paper §IV-A).

Exact formulation implemented by :func:`navigate`:

* The map is unknown.  Standing at a place the robot perceives that place's
  label and, for each door, the label of the place behind it
  (:class:`~relnav.navigation.percept.LocalView`).  It remembers every view
  (:class:`~relnav.navigation.percept.KnownMap`); a door is known once the
  robot has stood at one of its ends.
* The run ends with ``reached = True`` as soon as the robot is in a place
  with the world's goal label (the true label: the task's success test).
* Each decision at place ``x``: the policy proposes ``A = alternatives(view)``
  (duplicates removed, order kept).  If ``A`` is non-empty one element ``c``
  is drawn uniformly (seeded numpy ``Generator``); every other unvisited
  element of ``A`` not yet on AltS is pushed on AltS.  If ``c`` is unvisited
  the robot moves there (reason ``"policy"``).
* *Loop* (``c`` already visited) or *dead end* (``A`` empty): visited entries
  are dropped from AltS; if AltS is then empty, every unvisited place adjacent
  to a visited one (the known frontier) is put on AltS (reason
  ``"frontier"``, else ``"backtrack"``).  The robot computes the shortest
  *known* path to every AltS entry, pops the nearest one and travels there.
  Ties: the most recently pushed entries win; among entries pushed together
  (e.g. one frontier refill) the choice is uniform (seeded).  If AltS is
  still empty nothing is left to explore and the run ends with
  ``reached = False`` (the goal is unreachable from the start).
* A step is a place entered: travelling a known path counts every place
  passed, and every place entered is perceived (so the known map grows and
  the goal is noticed on the way).  When ``steps`` reaches ``max_steps``
  the run stops with ``reached = False`` unless the robot stands on a goal.
* ``on_enter(here, there)``, when given, is called just before the robot
  enters the neighbour ``there`` of ``here`` -- every single place entered,
  in order (policy moves, travel along known paths, Strategy 0 returns).  A
  simulated robot (:mod:`relnav.sim.robot`) drives there in it; an exception
  it raises ends the run and propagates.
* Label noise and the inconsistency strategies are those of
  :mod:`relnav.navigation.noise`; Strategy 0 returns to the place the robot
  came from after noticing an inconsistency on arriving at a policy choice
  or a travel target (reason ``"inconsistent-back"``), Strategy 1 stays.

:func:`navigate` validates its arguments and calls the pure core
:func:`_navigate_core`; nothing here does I/O.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Mapping, Sequence

import numpy as np

from ..errors import InputError, ModelError
from ..seeding import SeedLike, make_rngs  # noqa: F401  (re-exported)
from ..world import World
from .noise import LabelSensor, validate_noise
from .percept import KnownMap, LocalView, nearest_targets, shared_adjacency, shared_goals


@dataclass(frozen=True)
class Decision:
    """One decision of a run.

    ``place``/``view``: where the robot stood and what it saw (``view`` is
    ``None`` for an ``"inconsistent-back"`` move); ``alternatives``:
    what the policy (or, for baselines, the search) proposed; ``choice``: the
    place the robot headed for (``None`` when nothing was left); ``reason``:
    ``"policy"``, ``"backtrack"``, ``"frontier"``, ``"inconsistent-back"``,
    ``"exhausted"`` or a baseline's name; ``cause``: ``"loop"`` or
    ``"dead-end"`` for backtracking decisions; ``route``: the places entered
    because of this decision.
    """

    place: str
    view: LocalView | None
    alternatives: tuple[str, ...]
    choice: str | None
    reason: str
    cause: str | None = None
    route: tuple[str, ...] = ()


@dataclass
class NavResult:
    """The outcome of a navigation run.

    ``path`` lists every place entered, start first, so ``steps == len(path) - 1``;
    ``reached`` tells whether the run ended in a goal place; ``method`` names
    the algorithm; ``trace`` the decisions, in order (a list, or a read-only
    :class:`LazyTrace` that builds them when first read).  ``inconsistencies``
    counts noticed label inconsistencies, ``observations``/``flips`` the noisy
    label draws and how many were wrong.
    """

    steps: int
    path: list[str]
    reached: bool
    trace: Sequence[Decision] = field(default_factory=list)
    method: str = "policy"
    inconsistencies: int = 0
    observations: int = 0
    flips: int = 0


class LazyTrace(Sequence):
    """A read-only sequence of :class:`Decision` built by ``build()`` when first read (a run that
    nobody inspects -- ``compare`` only counts steps -- never pays for its decision objects).
    Compares equal to any sequence of the same decisions."""

    __slots__ = ("_build", "_items")

    def __init__(self, build: Callable[[], list[Decision]]):
        self._build, self._items = build, None

    def _list(self) -> list[Decision]:
        if self._items is None:
            self._items, self._build = self._build(), None
        return self._items

    def __getitem__(self, i):
        return self._list()[i]

    def __len__(self) -> int:
        return len(self._list())

    def __iter__(self):
        return iter(self._list())

    def __eq__(self, other) -> bool:
        if isinstance(other, Sequence) and not isinstance(other, (str, bytes)):
            return self._list() == list(other)
        return NotImplemented

    def __repr__(self) -> str:
        return repr(self._list())

    def __reduce__(self):
        return (list, (self._list(),))


def default_max_steps(world: World) -> int:
    """The default step limit: ten times the number of places (at least 10)."""
    return max(10, 10 * len(world.labels))


def check_run_args(world: World, start: str | None, max_steps: int | None) -> tuple[str, int]:
    """Shared validation of the public run functions; returns ``(start, max_steps)``."""
    if not isinstance(world, World):
        raise InputError(f"world must be a relnav World, got {type(world).__name__}")
    if start is None:
        start = world.start
        if start is None:
            raise InputError(f"world {world.name!r} declares no start/1; give a start place "
                             f"(--start PLACE; start= in Python)", path=world.source)
    if start not in world.labels:
        raise InputError(f"start {start!r} is not a place of world {world.name!r}", path=world.source)
    if not shared_goals(world):
        raise InputError(f"world {world.name!r} has no place labelled {world.goal_label!r} (the goal); "
                         f"re-import it with --goal ID[,ID...] naming the goal places, or with "
                         f"--labels MAP.json mapping a label text to {world.goal_label!r}",
                         path=world.source)
    if max_steps is None:
        max_steps = default_max_steps(world)
    if isinstance(max_steps, bool) or not isinstance(max_steps, (int, np.integer)) or max_steps < 0:
        raise InputError(f"max_steps must be a non-negative int, got {max_steps!r}")
    return start, int(max_steps)


def prepare_run(world: World, policy, start: str | None, seed: SeedLike, max_steps: int | None,
                noise: float, strategy: int, on_enter) -> tuple:
    """The validated arguments of a policy-guided run, shared by the executors:
    ``(start, max_steps, strategy, choice_rng, sensor)``; the choice and noise generators are
    the two children of ``seed``, in that order, and ``sensor`` is ``None`` without noise."""
    start, max_steps = check_run_args(world, start, max_steps)
    if not callable(getattr(policy, "alternatives", None)):
        raise InputError(f"policy must have an alternatives(view) method, got {type(policy).__name__}")
    eps, strategy = validate_noise(noise, strategy)
    choice_rng, noise_rng = make_rngs(seed, 2)
    sensor = LabelSensor(world.labels, eps, noise_rng) if eps > 0 else None
    if on_enter is not None and not callable(on_enter):
        raise InputError(f"on_enter must be callable, got {type(on_enter).__name__}")
    return start, max_steps, strategy, choice_rng, sensor


def navigate(world: World, policy, start: str | None = None, *, seed: SeedLike = None,
             max_steps: int | None = None, noise: float = 0.0, strategy: int = 1,
             on_enter: Callable[[str, str], None] | None = None) -> NavResult:
    """Run ``policy`` from ``start`` in the unknown ``world`` (see the module docstring).

    ``policy`` implements :class:`~relnav.navigation.policy_api.Policy`;
    ``start`` defaults to the world's ``start/1``; ``max_steps`` to
    :func:`default_max_steps`; ``noise`` is the label flip probability and
    ``strategy`` (0 or 1) the reaction to a noticed inconsistency; ``on_enter``
    is called with ``(here, there)`` before every place entered.  Raises
    :class:`InputError` on bad arguments and :class:`ModelError` when the
    policy proposes a place that is not behind a door of the robot's place.
    """
    start, max_steps, strategy, choice_rng, sensor = prepare_run(
        world, policy, start, seed, max_steps, noise, strategy, on_enter)
    res = _navigate_core(world, shared_adjacency(world), policy.alternatives, start, choice_rng,
                         sensor, max_steps, strategy, on_enter)
    res.method = getattr(policy, "method_name", None) or type(policy).__name__
    return res


class _Run:
    """Mutable state of one run: position, path, known map, beliefs."""

    def __init__(self, world: World, adj: Mapping[str, list[str]], start: str,
                 sensor: LabelSensor | None, max_steps: int,
                 on_enter: Callable[[str, str], None] | None = None):
        self.world, self.adj, self.sensor, self.max_steps = world, adj, sensor, max_steps
        self.on_enter = on_enter
        self.goals = shared_goals(world)
        self.km = KnownMap()
        self.path = [start]
        self.cur = start
        self.inconsistencies = 0
        self.view, _ = self.perceive(start)

    @property
    def steps(self) -> int:
        return len(self.path) - 1

    def can_move(self) -> bool:
        return self.steps < self.max_steps and self.cur not in self.goals

    def perceive(self, p: str) -> tuple[LocalView, bool]:
        km, truth = self.km, self.world.labels
        first = p not in km.visited
        if self.sensor is None:
            own = truth[p]
            doors = {n: truth[n] for n in self.adj[p]}
        else:
            own = self.sensor.observe(p) if first else km.labels[p]
            doors = {n: (km.labels[n] if n in km.visited else self.sensor.observe(n)) for n in self.adj[p]}
        inconsistent = first and p in km.labels and km.labels[p] != own
        floors: dict[str, tuple[int, ...]] = {}
        if self.world.floors:
            for q in (p, *doors):
                if q in self.world.floors:
                    floors[q] = tuple(self.world.floors[q])
        view = LocalView(place=p, label=own, doors=doors, floors=floors)
        km.observe(view)
        if inconsistent:
            self.inconsistencies += 1
        return view, inconsistent

    def move(self, p: str) -> bool:
        """Enter neighbour ``p``; returns whether an inconsistency was noticed."""
        if self.on_enter is not None:
            self.on_enter(self.cur, p)
        self.path.append(p)
        self.cur = p
        self.view, inconsistent = self.perceive(p)
        return inconsistent

    def travel(self, route: list[str]) -> tuple[list[str], bool]:
        """Follow ``route`` (starting at the current place) until its end, a goal or the limit."""
        entered: list[str] = []
        inconsistent = False
        for p in route[1:]:
            if not self.can_move():
                break
            inconsistent = self.move(p)
            entered.append(p)
        return entered, inconsistent


def _navigate_core(world: World, adj: Mapping[str, list[str]],
                   alternatives: Callable[[LocalView], list[str]], start: str,
                   rng: np.random.Generator, sensor: LabelSensor | None,
                   max_steps: int, strategy: int,
                   on_enter: Callable[[str, str], None] | None = None) -> NavResult:
    run = _Run(world, adj, start, sensor, max_steps, on_enter)
    km = run.km
    trace: list[Decision] = []
    alts: list[str] = []          # AltS, in push order
    batch: dict[str, int] = {}    # AltS entry -> push batch number
    nbatch = 0

    def push(entries: list[str]) -> None:
        nonlocal nbatch
        nbatch += 1
        for e in entries:
            if e not in batch:
                alts.append(e)
                batch[e] = nbatch

    def strategy0(prev: str, inconsistent: bool) -> None:
        if inconsistent and strategy == 0 and run.can_move():
            here = run.cur
            run.move(prev)
            trace.append(Decision(here, None, (), prev, "inconsistent-back", route=(prev,)))

    while run.can_move():
        view = run.view
        here = run.cur
        raw = alternatives(view)
        props: list[str] = []
        for a in raw:
            if a not in view.doors:
                raise ModelError(f"policy proposed {a!r} at {here!r}, which is not behind a door "
                                 f"(doors: {sorted(view.doors)})")
            if a not in props:
                props.append(a)
        if props:
            choice = props[int(rng.integers(len(props)))] if len(props) > 1 else props[0]
            push([o for o in props if o != choice and o not in km.visited])
            if choice not in km.visited:
                inconsistent = run.move(choice)
                trace.append(Decision(here, view, tuple(props), choice, "policy", route=(choice,)))
                strategy0(here, inconsistent)
                continue
            cause = "loop"
        else:
            cause = "dead-end"
        # backtrack to the nearest AltS entry
        if alts:
            alts[:] = [a for a in alts if a not in km.visited]
            for a in list(batch):
                if a in km.visited:
                    del batch[a]
        reason = "backtrack"
        if not alts:
            push(km.frontier())
            reason = "frontier"
        if not alts:
            trace.append(Decision(here, view, tuple(props), None, "exhausted", cause))
            break
        closest, paths = nearest_targets(km.graph.adj, here, set(alts))
        if not closest:  # cannot happen: AltS entries are seen places, the known map is connected
            trace.append(Decision(here, view, tuple(props), None, "exhausted", cause))
            break
        top = max(batch[c] for c in closest)
        cand = [i for i, c in enumerate(closest) if batch[c] == top]
        k = cand[int(rng.integers(len(cand)))] if len(cand) > 1 else cand[0]
        target, route = closest[k], paths[k]
        alts.remove(target)
        del batch[target]
        prev = route[-2] if len(route) > 1 else here
        entered, inconsistent = run.travel(route)
        trace.append(Decision(here, view, tuple(props), target, reason, cause, tuple(entered)))
        if entered and entered[-1] == target:
            strategy0(prev, inconsistent)
    return NavResult(steps=run.steps, path=run.path, reached=run.cur in run.goals, trace=trace,
                     method="policy", inconsistencies=run.inconsistencies,
                     observations=sensor.observations if sensor else 0,
                     flips=sensor.flips if sensor else 0)
