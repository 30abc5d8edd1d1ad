"""``relnav navigate``, ``relnav compare`` and ``relnav drive``: run a policy in a building.

* ``relnav navigate --world W --policy policy.pl --start P [--method policy|lrta|optimal|random]
  [--seed S] [--max-steps N] [--noise E --strategy 0|1] [--json]`` -- one run; JSON keys
  ``steps``, ``path``, ``reached``, ``method``, ``trace`` (one object per decision),
  plus ``world``, ``start``, ``seed``, ``optimal_steps``.  Exit code 1 when the goal was not
  reached.
* ``relnav compare --world W --policy policy.pl [--starts all|rooms|P,Q,...] [--runs K]
  [--seed S] [--json]`` -- every method from every start; JSON: one object per method
  under ``optimal``, ``policy``, ``lrta``, ``random`` with ``mean`` and ``sd`` of the steps
  of the runs that reached the goal, ``reached`` (count), ``runs`` and ``per_start``
  {place: mean steps or null}; plus ``policy_vs_lrta`` (Welch t-test, runs where LRTA*
  needed fewer steps than the policy on the same start and run index).
* ``relnav drive WORLD --policy policy.pl --start P [--method policy|lrta|optimal]
  [--planner astar|rrt|prm] [--backend auto|pyrobosim|kinematic] [--json]`` -- the same
  run on a simulated pyrobosim robot (:mod:`relnav.sim.robot`): metric distance and time;
  JSON keys ``steps``, ``path``, ``reached``, ``distance_m``, ``time_s``, ``hops``, ...

``--policy`` is a learned policy file (``relnav learn`` writes one) or one of the
hand-written example policies ``builtin:label-preference`` and ``builtin:all-neighbours``.

Seeds: run ``k`` of method ``m`` from start ``p`` draws from a seed derived from
``(--seed, k, m, crc32(p))``, so a start's results do not depend on the other starts.
Optimal paths are deterministic and computed once per start.
"""
from __future__ import annotations

import argparse
import json
import sys
import zlib
from pathlib import Path
from typing import Any

import numpy as np

from ..cliargs import nonneg_int, positive_int, probability
from ..errors import InputError

METHODS = ("optimal", "policy", "lrta", "random")
BUILTIN_POLICIES = ("builtin:label-preference", "builtin:all-neighbours")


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
    try:
        from ..tilde.navpolicy import TreePolicy
    except ImportError:
        raise InputError("reading learned policy files needs relnav.tilde.navpolicy, which is not "
                         "installed; use a builtin: policy", path=str(p)) from None
    return TreePolicy.from_file(p)


# -- running -----------------------------------------------------------------------------------
def run_seed(seed: int, k: int, method: str, start: str) -> int:
    """The seed of run ``k`` of ``method`` from ``start`` (see the module docstring)."""
    ss = np.random.SeedSequence([int(seed) & 0xFFFFFFFF, int(k), METHODS.index(method),
                                 zlib.crc32(start.encode("utf-8"))])
    return int(ss.generate_state(1, dtype=np.uint64)[0] >> 1)


def run_method(world, method: str, start: str, *, policy=None, seed: int = 0,
               max_steps: int | None = None, noise: float = 0.0, strategy: int = 1):
    """One run of ``method`` (``policy``, ``lrta``, ``optimal``, ``random``) -> NavResult."""
    from .baselines import lrta_star, optimal_path, random_walk
    from .executor import navigate

    if method == "policy":
        if policy is None:
            raise InputError("method 'policy' needs --policy")
        return navigate(world, policy, start, seed=seed, max_steps=max_steps, noise=noise,
                        strategy=strategy)
    if method == "lrta":
        return lrta_star(world, start, seed=seed, max_steps=max_steps)
    if method == "optimal":
        return optimal_path(world, start)
    if method == "random":
        return random_walk(world, start, seed=seed, max_steps=max_steps)
    raise InputError(f"unknown method {method!r} (use {', '.join(METHODS)})")


def decision_json(d) -> dict:
    out: dict[str, Any] = {"place": d.place, "alternatives": list(d.alternatives), "choice": d.choice,
                           "reason": d.reason, "route": list(d.route)}
    if d.cause is not None:
        out["cause"] = d.cause
    if d.view is not None:
        out["label"] = d.view.label
        out["doors"] = dict(sorted(d.view.doors.items()))
    return out


def result_json(res, *, world, method: str, start: str, seed: int) -> dict:
    from .baselines import optimal_steps

    opt = optimal_steps(world).get(start)
    return {"world": world.name, "method": method, "start": start, "seed": seed,
            "steps": res.steps, "path": list(res.path), "reached": bool(res.reached),
            "optimal_steps": opt, "inconsistencies": res.inconsistencies,
            "trace": [decision_json(d) for d in res.trace]}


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


def _mean_sd(v: list[float]) -> tuple[float | None, float | None]:
    a = np.asarray(v, dtype=float)
    if a.size == 0:
        return None, None
    return float(a.mean()), (float(a.std(ddof=1)) if a.size > 1 else 0.0)


def compare(world, policy, starts: list[str], *, runs: int = 10, seed: int = 0,
            max_steps: int | None = None, methods=METHODS) -> dict:
    """Every method from every start, ``runs`` times (optimal once per start).

    Returns the ``relnav compare --json`` object (see the module docstring).
    """
    from .executor import default_max_steps

    if runs < 1:
        raise InputError(f"--runs must be at least 1, got {runs}")
    limit = default_max_steps(world) if max_steps is None else max_steps
    out: dict[str, Any] = {}
    steps_of: dict[str, dict[tuple[str, int], int | None]] = {}
    for m in methods:
        k_runs = 1 if m == "optimal" else runs
        per_start: dict[str, float | None] = {}
        ok: list[int] = []
        n = 0
        cell: dict[tuple[str, int], int | None] = {}
        for s in starts:
            here = []
            for k in range(k_runs):
                r = run_method(world, m, s, policy=policy, seed=run_seed(seed, k, m, s), max_steps=limit)
                n += 1
                cell[(s, k)] = r.steps if r.reached else None
                if r.reached:
                    here.append(r.steps)
                    ok.append(r.steps)
            per_start[s] = float(np.mean(here)) if here else None
        mean, sd = _mean_sd(ok)
        out[m] = {"mean": mean, "sd": sd, "reached": len(ok), "runs": n, "per_start": per_start}
        steps_of[m] = cell
    meta: dict[str, Any] = {"world": world.name, "starts": list(starts), "runs_per_start": runs,
                            "seed": seed, "max_steps": limit}
    if "policy" in steps_of and "lrta" in steps_of:
        meta["policy_vs_lrta"] = _policy_vs_lrta(steps_of["policy"], steps_of["lrta"], limit)
    return {**out, **meta}


def _policy_vs_lrta(pol: dict, lrta: dict, limit: int) -> dict:
    from scipy import stats

    a = [v for v in pol.values() if v is not None]
    b = [v for v in lrta.values() if v is not None]
    t = p = None
    if len(a) >= 2 and len(b) >= 2 and (np.std(a) > 0 or np.std(b) > 0):
        r = stats.ttest_ind(a, b, equal_var=False)
        t, p = float(r.statistic), float(r.pvalue)
    better = 0
    for key, v in pol.items():
        w = lrta.get(key)
        pv = limit + 1 if v is None else v
        wv = limit + 1 if w is None else w
        if key in lrta and wv < pv:
            better += 1
    return {"test": "Welch two-sample t-test on the steps of the runs that reached the goal",
            "t": t, "p": p, "lrta_better_runs": better, "paired_runs": len(pol)}


# -- commands ------------------------------------------------------------------------------------
def _print_json(obj: Any) -> None:
    json.dump(obj, sys.stdout, indent=2, ensure_ascii=False)
    sys.stdout.write("\n")


def _policy_arg(args, needed: bool):
    if args.policy is None:
        if needed:
            raise InputError("--policy is required (a learned policy file, or builtin:label-preference)")
        return None
    return load_policy_file(args.policy)


def cmd_navigate(args) -> int:
    from ..loading import read_world
    from .executor import check_run_args

    world = read_world(args.world)
    start, _ = check_run_args(world, args.start, args.max_steps)
    policy = _policy_arg(args, args.method == "policy")
    res = run_method(world, args.method, start, policy=policy, seed=args.seed,
                     max_steps=args.max_steps, noise=args.noise, strategy=args.strategy)
    data = result_json(res, world=world, method=args.method, start=start, seed=args.seed)
    if args.json:
        _print_json(data)
    else:
        status = "reached the goal" if res.reached else "did NOT reach the goal"
        print(f"{args.method} from {start} in {world.name}: {res.steps} steps, {status} "
              f"(optimal {data['optimal_steps']})")
        print("  path: " + " -> ".join(res.path))
        for d in res.trace:
            if d.reason in ("policy",) and len(d.alternatives) <= 1:
                continue
            extra = f" ({d.cause})" if d.cause else ""
            print(f"  at {d.place}: {d.reason}{extra} -> {d.choice}"
                  + (f" via {' '.join(d.route)}" if len(d.route) > 1 else "")
                  + (f"  [alternatives {', '.join(d.alternatives)}]" if len(d.alternatives) > 1 else ""))
    return 0 if res.reached else 1


def cmd_compare(args) -> int:
    from ..loading import read_world

    world = read_world(args.world)
    if not world.goals():
        raise InputError(f"world {world.name!r} has no place labelled {world.goal_label!r} (the goal); "
                         f"re-import it with --goal ID[,ID...] naming the goal places, or with "
                         f"--labels MAP.json mapping a label text to {world.goal_label!r}",
                         path=world.source)
    starts = select_starts(world, args.starts)
    policy = _policy_arg(args, True)
    data = compare(world, policy, starts, runs=args.runs, seed=args.seed, max_steps=args.max_steps)
    if args.json:
        _print_json(data)
        return 0
    print(f"{world.name}: {len(starts)} starts x {args.runs} runs (seed {args.seed}, "
          f"step limit {data['max_steps']})")
    print(f"  {'method':<8} {'mean ± sd steps':>18} {'reached':>10}")
    for m in METHODS:
        r = data[m]
        ms = "-" if r["mean"] is None else f"{r['mean']:.2f} ± {r['sd']:.2f}"
        print(f"  {m:<8} {ms:>18} {r['reached']:>5}/{r['runs']:<4}")
    pv = data.get("policy_vs_lrta")
    if pv:
        p = "n/a" if pv["p"] is None else f"{pv['p']:.3g}"
        print(f"  policy vs LRTA*: Welch t-test p = {p}; LRTA* needed fewer steps in "
              f"{pv['lrta_better_runs']} of {pv['paired_runs']} runs")
    print(f"  {'start':<14}" + "".join(f"{m:>9}" for m in METHODS))
    for s in starts:
        cells = []
        for m in METHODS:
            v = data[m]["per_start"][s]
            cells.append(f"{'-' if v is None else f'{v:.1f}':>9}")
        print(f"  {s:<14}" + "".join(cells))
    return 0


def cmd_drive(args) -> int:
    from ..loading import read_world
    from ..sim import robot

    world = read_world(args.world)
    policy = _policy_arg(args, args.method == "policy")
    res = robot.drive(world, policy, args.start, method=args.method, seed=args.seed,
                      max_steps=args.max_steps, planner=args.planner, backend=args.backend,
                      noise=args.noise, strategy=args.strategy)
    if args.json:
        _print_json(res.to_json())
    else:
        print(robot.summary(res))
    return 0 if res.reached else 1


def add_parsers(sub) -> None:
    """Register ``navigate``, ``compare`` and ``drive`` on an argparse subparsers object."""
    p = sub.add_parser("navigate", help="run a policy (or a baseline) once in a building",
                       description=cmd_navigate.__doc__ or __doc__.splitlines()[0])
    p.add_argument("--world", required=True, help="built-in world name or world file")
    p.add_argument("--policy", help="learned policy file or builtin:label-preference")
    p.add_argument("--start", help="start place (default: the world's start/1)")
    p.add_argument("--method", choices=METHODS, default="policy")
    p.add_argument("--seed", type=nonneg_int, default=0)
    p.add_argument("--max-steps", type=positive_int, default=None)
    p.add_argument("--noise", type=probability, default=0.0, help="label flip probability (E4)")
    p.add_argument("--strategy", type=int, choices=(0, 1), default=1,
                   help="on a label inconsistency: 0 go back, 1 stay and go on")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_navigate)

    p = sub.add_parser("compare", help="optimal / policy / LRTA* / random from many starts")
    p.add_argument("--world", required=True)
    p.add_argument("--policy", help="learned policy file or builtin:label-preference")
    p.add_argument("--starts", default="all", help="all | rooms | P,Q,... (default all non-goal places)")
    p.add_argument("--runs", type=positive_int, default=10, help="runs per start and method (default 10)")
    p.add_argument("--seed", type=nonneg_int, default=0)
    p.add_argument("--max-steps", type=positive_int, default=None)
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_compare)

    p = sub.add_parser("drive", help="drive a policy on a simulated robot (pyrobosim)",
                       description="Run the executor (or a baseline) and drive a pyrobosim robot "
                                   "along every place it enters; prints metric distance and time.")
    p.add_argument("world", help="built-in world name or world file (needs rect/5 for every place)")
    p.add_argument("--policy", help="learned policy file or builtin:label-preference")
    p.add_argument("--start", help="start place (default: the world's start/1)")
    p.add_argument("--method", choices=("policy", "lrta", "optimal"), default="policy")
    p.add_argument("--noise", type=probability, default=0.0, help="label flip probability (E4)")
    p.add_argument("--strategy", type=int, choices=(0, 1), default=1)
    p.add_argument("--seed", type=nonneg_int, default=0)
    p.add_argument("--max-steps", type=positive_int, default=None)
    p.add_argument("--planner", default="astar", choices=("astar", "rrt", "prm"),
                   help="pyrobosim path planner (default astar)")
    p.add_argument("--backend", default="auto", choices=("auto", "pyrobosim", "kinematic"),
                   help="simulator: pyrobosim (auto: when installed), or the secondary kinematic "
                        "fallback (straight segments, no planner)")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_drive)


def _cli_main(argv=None) -> int:  # pragma: no cover - convenience
    ap = argparse.ArgumentParser(prog="relnav")
    add_parsers(ap.add_subparsers(dest="command", required=True))
    args = ap.parse_args(argv)
    return args.func(args)
