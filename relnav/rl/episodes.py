"""Episode drivers: connect a learner or a fixed policy to a Gymnasium-style world.

A *world* has ``reset(*, seed=None, options=None) -> (obs, info)`` and
``step(action) -> (obs, reward, terminated, truncated, info)``.  While a ballistic
action runs, ``info["action_done"]`` is False and the driver keeps stepping
without consulting the policy or the learner (a ballistic action is one tick for
the learner).  ``features(world) -> x`` gives the learner's input and
``goal(x) -> bool`` says whether ``x`` is in the goal region.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from relnav.rl.prototypes import PrototypeLearner, Update

Features = Callable[[object], np.ndarray]
Goal = Callable[[np.ndarray], bool]
Teacher = Callable[[object, np.ndarray], "str | int | None"]


@dataclass
class EpisodeResult:
    """Outcome of one episode: success, world steps, decisions and learner updates."""

    success: bool
    steps: int
    decisions: int = 0
    updates: list[Update] = field(default_factory=list)


def run_learning_episode(world, learner: PrototypeLearner, *, features: Features, goal: Goal,
                         seed: int | None = None, options: dict | None = None,
                         teacher: Teacher | None = None, max_steps: int = 1000) -> EpisodeResult:
    """One learning run of migrating prototypes (§VIII-D) until the goal or ``max_steps``.

    ``teacher(world, x)`` names the prototype the teacher selects at ``x`` (or
    None to let the learner choose); it is consulted at every decision and,
    during a teacher segment, every tick.
    """
    world.reset(seed=seed, options=options)
    x = features(world)
    if goal(x):
        return EpisodeResult(True, 0)
    ask = (lambda x: teacher(world, x)) if teacher is not None else (lambda x: None)
    action = learner.begin(x, ask(x))
    res = EpisodeResult(False, 0, 1)
    while res.steps < max_steps:
        _, _, _, truncated, info = world.step(action)
        res.steps += 1
        if not info.get("action_done", True):
            continue
        x = features(world)
        in_goal = bool(goal(x))
        upd = learner.tick(x, in_goal, ask(x))
        if upd is not None:
            res.updates.append(upd)
        if in_goal:
            res.success = True
            return res
        if truncated:
            break
        if upd is not None:
            action = learner.begin(x, ask(x))
            res.decisions += 1
    learner.abort()
    return res


def run_policy_episode(world, policy: Callable[[np.ndarray], str], *, features: Features,
                       goal: Goal, seed: int | None = None, options: dict | None = None,
                       max_steps: int = 1000) -> EpisodeResult:
    """Run a fixed policy ``x -> action`` (re-evaluated every tick) until the goal or ``max_steps``."""
    world.reset(seed=seed, options=options)
    x = features(world)
    res = EpisodeResult(bool(goal(x)), 0)
    while not res.success and res.steps < max_steps:
        _, _, _, truncated, info = world.step(policy(x))
        res.steps += 1
        if not info.get("action_done", True):
            continue
        x = features(world)
        res.success = bool(goal(x))
        if truncated:
            break
    return res


def success_rate(world, policy: Callable[[np.ndarray], str], seeds, *, features: Features,
                 goal: Goal, max_steps: int = 1000) -> tuple[float, float]:
    """``(success fraction, mean steps of the successful runs)`` over seeded random starts."""
    seeds = list(seeds)
    ok, steps = 0, []
    for s in seeds:
        r = run_policy_episode(world, policy, features=features, goal=goal, seed=int(s),
                               max_steps=max_steps)
        if r.success:
            ok += 1
            steps.append(r.steps)
    return ok / max(len(seeds), 1), (float(np.mean(steps)) if steps else float("nan"))
