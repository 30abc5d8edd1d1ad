"""Runs of a navigation method in a building: the method registry, seeded repeated runs,
the comparison of every method from many starts, and the JSON form of a run.

:data:`RUNNERS` maps a method name to its runner (as pyperplan's ``SEARCHES``):
``policy`` is a policy-guided executor -- ``executor="bounded"`` (the default,
:func:`~relnav.navigation.bounded.navigate_bounded`) or ``"paper"`` (the §IV-A
procedure, :func:`~relnav.navigation.executor.navigate`; see :data:`EXECUTORS`) --,
``lrta`` uninformed LRTA*, ``optimal`` the shortest path with the full map and
``random`` a random walk.  Every runner takes ``(world, start, *, policy, seed,
max_steps, noise, strategy, on_enter, executor)`` and returns a
:class:`~relnav.navigation.executor.NavResult`; ``on_enter(here, there)`` is called
before every place entered (the optimal path and the random walk are computed
first and then followed).

Seeds: run ``k`` of method ``m`` from start ``p`` draws from the seed
:func:`run_seed` derives from ``(seed, k, m, crc32(p))``, so a start's results do not
depend on the other starts.  Optimal paths are deterministic and computed once per
start.
"""
from __future__ import annotations

import zlib
from pathlib import Path
from typing import Any, Callable

import numpy as np

from .. import progress
from ..errors import InputError
from ..stats import mean_sd, welch_tp
from .baselines import lrta_star, lrta_star_runs, optimal_path, optimal_steps, random_walk, random_walk_runs
from .bounded import EXECUTORS
from .executor import default_max_steps

METHODS = ("optimal", "policy", "lrta", "random")
#: The executor of method ``policy`` when none is named: the bounded one (users' default).
DEFAULT_EXECUTOR = "bounded"
BUILTIN_POLICIES = ("builtin:label-preference", "builtin:all-neighbours")
#: Methods whose runs do not depend on the seed (run once per start by :func:`compare`).
DETERMINISTIC = frozenset({"optimal"})


# -- policies ---------------------------------------------------------------------------------
def load_policy_file(spec: str | Path):
    """A policy from a file written by the learner, or a ``builtin:`` example policy."""
    spec = str(spec)
    if spec.startswith("builtin:"):
        from .policy_api import AllNeighboursPolicy, LabelPreferencePolicy

        if spec == "builtin:label-preference":
            return LabelPreferencePolicy()
        if spec == "builtin:all-neighbours":
            return AllNeighboursPolicy()
        raise InputError(f"unknown built-in policy {spec!r} (known: {', '.join(BUILTIN_POLICIES)})")
    p = Path(spec)
    if not p.exists():
        raise InputError("policy file does not exist", path=str(p))
    from .treepolicy import TreePolicy

    return TreePolicy.from_file(p)


# -- the method registry -------------------------------------------------------------------------
def _follow(res, on_enter):
    if on_enter is not None:
        for a, b in zip(res.path, res.path[1:]):
            on_enter(a, b)
    return res


def _run_policy(world, start, *, policy, seed, max_steps, noise, strategy, on_enter, executor):
    return EXECUTORS[executor](world, policy, start, seed=seed, max_steps=max_steps, noise=noise,
                               strategy=strategy, on_enter=on_enter)


def _run_lrta(world, start, *, policy, seed, max_steps, noise, strategy, on_enter, executor):
    return lrta_star(world, start, seed=seed, max_steps=max_steps, on_enter=on_enter)


def _run_optimal(world, start, *, policy, seed, max_steps, noise, strategy, on_enter, executor):
    return _follow(optimal_path(world, start), on_enter)


def _run_random(world, start, *, policy, seed, max_steps, noise, strategy, on_enter, executor):
    return _follow(random_walk(world, start, seed=seed, max_steps=max_steps), on_enter)


RUNNERS: dict[str, Callable] = {"optimal": _run_optimal, "policy": _run_policy,
                                "lrta": _run_lrta, "random": _run_random}
#: Methods :func:`compare` runs all at once: ``f(world, starts, seeds, max_steps=) -> (steps,
#: reached)``, the same numbers as one :data:`RUNNERS` call per run.
BATCH_RUNNERS: dict[str, Callable] = {"lrta": lrta_star_runs, "random": random_walk_runs}


def check_method(method: str, policy=None, methods=METHODS, executor: str = DEFAULT_EXECUTOR) -> None:
    """Raise :class:`InputError` unless ``method`` is one of ``methods`` and has what it needs."""
    if method not in methods or method not in RUNNERS:
        raise InputError(f"unknown method {method!r} (use {', '.join(methods)})")
    if executor not in EXECUTORS:
        raise InputError(f"unknown executor {executor!r} (use {', '.join(EXECUTORS)})")
    if method == "policy" and policy is None:
        raise InputError("method 'policy' needs a policy (--policy)")


def run_method(world, method: str, start: str, *, policy=None, seed: int = 0,
               max_steps: int | None = None, noise: float = 0.0, strategy: int = 1,
               on_enter: Callable[[str, str], None] | None = None,
               executor: str = DEFAULT_EXECUTOR):
    """One run of ``method`` (a key of :data:`RUNNERS`) from ``start`` -> NavResult;
    ``executor`` (a key of :data:`EXECUTORS`) runs method ``policy``."""
    check_method(method, policy, executor=executor)
    return RUNNERS[method](world, start, policy=policy, seed=seed, max_steps=max_steps,
                           noise=noise, strategy=strategy, on_enter=on_enter, executor=executor)


def run_seed(seed: int, k: int, method: str, start: str) -> int:
    """The seed of run ``k`` of ``method`` from ``start`` (see the module docstring)."""
    ss = np.random.SeedSequence([int(seed) & 0xFFFFFFFF, int(k), METHODS.index(method),
                                 zlib.crc32(start.encode("utf-8"))])
    return int(ss.generate_state(1, dtype=np.uint64)[0] >> 1)


# -- JSON ----------------------------------------------------------------------------------------
def decision_json(d) -> dict:
    """One decision of a run's trace as a JSON object."""
    out: dict[str, Any] = {"place": d.place, "alternatives": list(d.alternatives), "choice": d.choice,
                           "reason": d.reason, "route": list(d.route)}
    if d.cause is not None:
        out["cause"] = d.cause
    if d.view is not None:
        out["label"] = d.view.label
        out["doors"] = dict(sorted(d.view.doors.items()))
    return out


def result_json(res, *, world, method: str, start: str, seed: int) -> dict:
    """The ``relnav navigate --json`` object of a run."""
    opt = optimal_steps(world).get(start)
    return {"world": world.name, "method": method, "start": start, "seed": seed,
            "steps": res.steps, "path": list(res.path), "reached": bool(res.reached),
            "optimal_steps": opt, "inconsistencies": res.inconsistencies,
            "trace": [decision_json(d) for d in res.trace]}


# -- comparing methods ---------------------------------------------------------------------------
def select_starts(world, spec: str) -> list[str]:
    """Starts named by ``all`` (every non-goal place), ``rooms`` (every ``ro``) or ``P,Q,...``."""
    goals = set(world.goals())
    if spec == "all":
        starts = [p for p in world.places if p not in goals]
    elif spec == "rooms":
        starts = [p for p in world.places if world.labels[p] == "ro"]
    else:
        starts = [s.strip() for s in spec.split(",") if s.strip()]
        for s in starts:
            if s not in world.labels:
                raise InputError(f"start {s!r} is not a place of world {world.name!r}", path=world.source)
    if not starts:
        raise InputError(f"no starts selected by {spec!r} in world {world.name!r}")
    return starts


def compare(world, policy, starts: list[str], *, runs: int = 10, seed: int = 0,
            max_steps: int | None = None, methods=METHODS,
            executor: str = DEFAULT_EXECUTOR) -> dict:
    """Every method from every start, ``runs`` times (optimal once per start);
    ``executor`` runs method ``policy``.

    Returns the ``relnav compare --json`` object: per method ``mean`` and ``sd`` of
    the steps of the runs that reached the goal, ``reached`` (count), ``runs`` and
    ``per_start`` {place: mean steps or null}; plus ``world``, ``starts``,
    ``runs_per_start``, ``seed``, ``max_steps`` and, when both ran,
    ``policy_vs_lrta`` (Welch t-test; runs where LRTA* needed fewer steps than the
    policy on the same start and run index).
    """
    if runs < 1:
        raise InputError(f"--runs must be at least 1, got {runs}")
    limit = default_max_steps(world) if max_steps is None else max_steps
    out: dict[str, Any] = {}
    steps_of: dict[str, dict[tuple[str, int], int | None]] = {}
    total = sum((1 if m in DETERMINISTIC else runs) * len(starts) for m in methods)
    with progress.bar(total=total, desc="compare", unit="run") as advance:
        for m in methods:
            k_runs = 1 if m in DETERMINISTIC else runs
            keys = [(s, k) for s in starts for k in range(k_runs)]
            if m in BATCH_RUNNERS:
                st, ok_ = BATCH_RUNNERS[m](world, [s for s, _ in keys],
                                           [run_seed(seed, k, m, s) for s, k in keys], max_steps=limit)
                results = list(zip(st.tolist(), ok_.tolist()))
                advance(len(keys))
            else:
                results = []
                for s, k in keys:
                    r = run_method(world, m, s, policy=policy, seed=run_seed(seed, k, m, s),
                                   max_steps=limit, executor=executor)
                    advance(1)
                    results.append((r.steps, bool(r.reached)))
            per_start: dict[str, float | None] = {}
            ok: list[int] = []
            cell: dict[tuple[str, int], int | None] = {}
            here: list[int] = []
            for (s, k), (steps, reached) in zip(keys, results):
                cell[(s, k)] = steps if reached else None
                if reached:
                    here.append(steps)
                    ok.append(steps)
                if k == k_runs - 1:
                    per_start[s] = float(np.mean(here)) if here else None
                    here = []
            mean, sd = mean_sd(ok)
            out[m] = {"mean": mean, "sd": sd, "reached": len(ok), "runs": len(keys), "per_start": per_start}
            steps_of[m] = cell
    meta: dict[str, Any] = {"world": world.name, "starts": list(starts), "runs_per_start": runs,
                            "seed": seed, "max_steps": limit, "executor": executor}
    if "policy" in steps_of and "lrta" in steps_of:
        meta["policy_vs_lrta"] = _policy_vs_lrta(steps_of["policy"], steps_of["lrta"], limit)
    return {**out, **meta}


def _policy_vs_lrta(pol: dict, lrta: dict, limit: int) -> dict:
    a = [v for v in pol.values() if v is not None]
    b = [v for v in lrta.values() if v is not None]
    t, p = welch_tp(a, b)
    better = 0
    for key, v in pol.items():
        w = lrta.get(key)
        pv = limit + 1 if v is None else v
        wv = limit + 1 if w is None else w
        if key in lrta and wv < pv:
            better += 1
    return {"test": "Welch two-sample t-test on the steps of the runs that reached the goal",
            "t": t, "p": p, "lrta_better_runs": better, "paired_runs": len(pol)}
