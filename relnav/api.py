"""The Python façade: load a building, learn a policy, navigate, compare.

These four functions are what ``relnav`` exposes at the top (``relnav.load_world`` and
so on, imported on first use); each is a thin wrapper over the library module named in
its docstring, with the command line's defaults.

>>> import relnav
>>> world = relnav.load_world("hotel_h")
>>> sorted(world.labels.items())[:3]
[('r1', 'main'), ('r2', 'vPass'), ('r3', 'eExit')]
>>> policy = relnav.learn_policy(["e2_train_1", "e2_train_2"])
>>> from relnav.navigation import true_view
>>> policy.alternatives(true_view(world, "r5"))
['r4']
>>> run = relnav.navigate(world, policy, "r5", seed=0)
>>> run.reached, run.path
(True, ['r5', 'r4', 'r6', 'r1'])
>>> table = relnav.compare(world, policy, runs=5, seed=0)
>>> table["optimal"]["mean"], table["policy"]["reached"], table["policy"]["runs"]
(1.8, 25, 25)
"""
from __future__ import annotations

from pathlib import Path
from typing import Any, Iterable

__all__ = ["load_world", "learn_policy", "navigate", "compare"]


def load_world(spec: Any):
    """A :class:`~relnav.world.World` from a built-in name (``relnav worlds`` lists them) or a
    world file, read by the safe reader (:func:`relnav.loading.read_world`); a ``World`` is
    returned as it is."""
    from .loading import read_world
    from .world import World

    return spec if isinstance(spec, World) else read_world(spec)


def learn_policy(worlds: Iterable[Any] | None = None, *, traces: Iterable | None = None,
                 seed: int = 0, **params):
    """A relational decision-tree policy learned from the optimal traces of ``worlds`` (names,
    files or ``World`` objects; default: the documented mix of building families,
    :func:`relnav.buildings.families.default_training_worlds`) or from ``traces``
    (:func:`relnav.navigation.treepolicy.learn_policy`; ``params`` go to the learner).

    From worlds the traces are walked one world at a time and never kept
    (:func:`relnav.policies.learning.learn_from_sources`: memory bounded by the largest
    building); the policy is the same as from their traces."""
    if traces is not None or params.get("dedupe") is False:
        from .navigation.treepolicy import learn_policy as _learn

        return _learn(worlds=() if worlds is None else list(worlds), traces=traces, seed=seed,
                      **params)
    from .policies.learning import learn_from_sources

    params.pop("dedupe", None)
    if worlds is None:
        from .buildings.families import default_training_worlds

        worlds = default_training_worlds(seed=seed)
    return learn_from_sources(list(worlds), seed=seed, **params)


def _policy(policy: Any):
    if policy is None:
        from .policies import default_policy_path

        policy = default_policy_path()
    if isinstance(policy, (str, Path)):
        from .navigation.runs import load_policy_file

        return load_policy_file(policy)
    return policy


def navigate(world: Any, policy: Any = None, start: str | None = None, *, method: str = "policy",
             executor: str = "bounded", seed: int = 0, max_steps: int | None = None,
             noise: float = 0.0, strategy: int = 1):
    """One run in the unknown ``world`` from ``start`` (default: the world's ``start/1``):
    ``method`` ``policy`` (guided by ``policy``: an object with ``alternatives(view)``, a policy
    file, ``builtin:label-preference``, or ``None`` for the shipped default policy, run by
    ``executor`` ``bounded`` or ``paper``), ``lrta``, ``optimal`` or ``random``
    (:func:`relnav.navigation.runs.run_method`).  Returns a
    :class:`~relnav.navigation.executor.NavResult` (``steps``, ``path``, ``reached``, ``trace``)."""
    from .navigation.executor import check_run_args
    from .navigation.runs import run_method

    w = load_world(world)
    start, _ = check_run_args(w, start, max_steps)
    pol = _policy(policy) if method == "policy" else None
    return run_method(w, method, start, policy=pol, seed=seed, max_steps=max_steps, noise=noise,
                      strategy=strategy, executor=executor)


def compare(world: Any, policy: Any = None, *, starts: str | list[str] = "all", runs: int = 10,
            seed: int = 0, executor: str = "bounded", max_steps: int | None = None) -> dict:
    """Optimal path, policy, uninformed LRTA* and a random walk from every start (``all``,
    ``rooms``, or a list of places), ``runs`` seeded runs each: the ``relnav compare --json``
    object (:func:`relnav.navigation.runs.compare`)."""
    from .navigation.runs import compare as _compare, select_starts

    w = load_world(world)
    chosen = select_starts(w, starts if isinstance(starts, str) else ",".join(starts))
    return _compare(w, _policy(policy), chosen, runs=runs, seed=seed, max_steps=max_steps,
                    executor=executor)
