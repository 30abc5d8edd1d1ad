"""Episode drivers: connect a learner or a fixed policy to a Gymnasium-style world.

A *world* has ``reset(*, seed=None, options=None) -> (obs, info)`` and
``step(action) -> (obs, reward, terminated, truncated, info)``.  While a ballistic
action runs, ``info["action_done"]`` is False and the driver keeps stepping
without consulting the policy or the learner (a ballistic action is one tick for
the learner).  ``features(world) -> x`` gives the learner's input and
``goal(x) -> bool`` says whether ``x`` is in the goal region.  A feature function
with the attribute ``uses_info = True`` is called as ``features(world, info)`` with
the ``info`` of the world's last ``reset``/``step`` (so it can reuse the percepts
the world already computed); see :func:`observe`.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from relnav.rl.prototypes import PrototypeLearner, Update

Features = Callable[[object], np.ndarray]
Goal = Callable[[np.ndarray], bool]
Teacher = Callable[[object, np.ndarray], "str | int | None"]


def observe(features: Features, world, info: dict | None = None) -> np.ndarray:
    """``features(world)``, or ``features(world, info)`` for an info-aware feature function."""
    if info is not None and getattr(features, "uses_info", False):
        return features(world, info)
    return features(world)


@dataclass
class EpisodeResult:
    """Outcome of one episode: success, world steps, decisions and learner updates.

    ``stuck`` is True when a policy run was cut short at a fixed point (see
    :func:`run_policy_episode`).
    """

    success: bool
    steps: int
    decisions: int = 0
    updates: list[Update] = field(default_factory=list)
    stuck: bool = False


def run_learning_episode(world, learner: PrototypeLearner, *, features: Features, goal: Goal,
                         seed: int | None = None, options: dict | None = None,
                         teacher: Teacher | None = None, max_steps: int = 1000) -> EpisodeResult:
    """One learning run of migrating prototypes (§VIII-D) until the goal or ``max_steps``.

    ``teacher(world, x)`` names the prototype the teacher selects at ``x`` (or
    None to let the learner choose); it is consulted at every decision and,
    during a teacher segment, every tick.
    """
    _, info = world.reset(seed=seed, options=options)
    x = observe(features, world, info)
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
        x = observe(features, world, info)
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
                       max_steps: int = 1000, stop_when_stuck: bool = False) -> EpisodeResult:
    """Run a fixed policy ``x -> action`` (re-evaluated every tick) until the goal or ``max_steps``.

    With ``stop_when_stuck`` the run ends as a failure (``stuck=True``) as soon as two
    successive decision points (ticks with ``action_done``) have the same
    observation and the same ``x``.  That is exact for worlds whose state at a
    decision point is their observation plus state that only a running ballistic
    action changes (Botworld: the pose; ``grabbing`` changes only with ``x1``): the
    policy is a function of ``x``, so the same action follows from the same state
    and the run would repeat itself up to ``max_steps``.
    """
    _, info = world.reset(seed=seed, options=options)
    x = observe(features, world, info)
    res = EpisodeResult(bool(goal(x)), 0)
    last = None
    while not res.success and res.steps < max_steps:
        obs, _, _, truncated, info = world.step(policy(x))
        res.steps += 1
        if not info.get("action_done", True):
            continue
        x = observe(features, world, info)
        res.success = bool(goal(x))
        if stop_when_stuck and not res.success:
            key = (np.asarray(obs).tobytes(), x.tobytes())
            if key == last:
                res.stuck = True
                break
            last = key
        if truncated:
            break
    return res


def success_rate(world, policy: Callable[[np.ndarray], str], seeds, *, features: Features,
                 goal: Goal, max_steps: int = 1000, stop_when_stuck: bool = True,
                 memo: bool = True) -> tuple[float, float]:
    """``(success fraction, mean steps of the successful runs)`` over seeded random starts.

    ``stop_when_stuck`` as in :func:`run_policy_episode` (it changes no outcome,
    only the time spent on failures).  With ``memo`` the policy's action is
    memoised per input vector -- valid because ``policy`` is a fixed function of
    ``x`` during the evaluation.
    """
    seeds = list(seeds)
    if memo:
        policy = memoised(policy)
    ok, steps = 0, []
    for s in seeds:
        r = run_policy_episode(world, policy, features=features, goal=goal, seed=int(s),
                               max_steps=max_steps, stop_when_stuck=stop_when_stuck)
        if r.success:
            ok += 1
            steps.append(r.steps)
    return ok / max(len(seeds), 1), (float(np.mean(steps)) if steps else float("nan"))


def memoised(policy: Callable[[np.ndarray], str], limit: int = 65536) -> Callable:
    """``policy`` with its result cached per input vector (by its bytes, up to ``limit``)."""
    cache: dict = {}

    def cached(x):
        key = np.asarray(x, dtype=float).tobytes()
        a = cache.get(key)
        if a is None:
            a = policy(x)
            if len(cache) < limit:
                cache[key] = a
        return a
    return cached
