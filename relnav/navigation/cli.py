"""``relnav navigate``, ``relnav compare`` and ``relnav drive``: run a policy in a building.

* ``relnav navigate WORLD --policy policy.pl --start P [--method policy|lrta|optimal|random]
  [--seed S] [--max-steps N] [--noise E --strategy 0|1] [--json]`` -- one run; JSON keys
  ``steps``, ``path``, ``reached``, ``method``, ``trace`` (one object per decision),
  plus ``world``, ``start``, ``seed``, ``optimal_steps``.  Exit code 1 when the goal was not
  reached.
* ``relnav compare WORLD --policy policy.pl [--starts all|rooms|P,Q,...] [--runs K]
  [--seed S] [--per-start] [--json]`` -- every method from every start; JSON: one object per
  method under ``optimal``, ``policy``, ``lrta``, ``random`` with ``mean`` and ``sd`` of the
  steps of the runs that reached the goal, ``reached`` (count), ``runs`` and ``per_start``
  {place: mean steps or null}; plus ``policy_vs_lrta`` (Welch t-test, runs where LRTA*
  needed fewer steps than the policy on the same start and run index).  The text form
  prints the per-start rows only for at most :data:`PER_START_ROWS` starts, or with
  ``--per-start``.
* ``relnav drive WORLD --policy policy.pl --start P [--method policy|lrta|optimal]
  [--planner astar|rrt|prm] [--backend auto|pyrobosim|kinematic] [--json]`` -- the same
  run on a simulated pyrobosim robot (:mod:`relnav.sim.robot`): metric distance and time;
  JSON keys ``steps``, ``path``, ``reached``, ``distance_m``, ``time_s``, ``hops``, ...

``--policy`` is a learned policy file (``relnav learn`` writes one) or one of the
hand-written example policies ``builtin:label-preference`` and ``builtin:all-neighbours``;
without it the policy shipped with relnav (learned from the default mix of building
families, :mod:`relnav.policies`) is used.  ``--executor bounded`` (the default) or
``paper`` runs the policy (:data:`relnav.navigation.EXECUTORS`).

Seeds: run ``k`` of method ``m`` from start ``p`` draws from a seed derived from
``(--seed, k, m, crc32(p))`` (:func:`relnav.navigation.runs.run_seed`), so a start's results
do not depend on the other starts.  Optimal paths are deterministic and computed once per start.

The runs, the method registry and the JSON objects live in :mod:`relnav.navigation.runs`;
this module only parses arguments and prints.
"""
from __future__ import annotations

import json
import sys
from typing import Any

from .. import progress
from ..cliargs import nonneg_int, positive_int, probability
from ..errors import InputError

#: ``--method`` choices: the keys of :data:`relnav.navigation.runs.RUNNERS` (kept literal here
#: so that building the parser imports nothing heavy; a test checks they agree).
METHODS = ("optimal", "policy", "lrta", "random")
DRIVE_METHODS = ("policy", "lrta", "optimal")
#: ``--executor`` choices: the keys of :data:`relnav.navigation.EXECUTORS` (literal, as METHODS).
EXECUTORS = ("bounded", "paper")
#: ``relnav compare`` prints per-start rows up to this many starts (all with ``--per-start``).
PER_START_ROWS = 20
WORLD_HELP = "built-in world name (relnav worlds lists them) or world file"
POLICY_HELP = ("learned policy file (relnav learn writes one), or builtin:label-preference or "
               "builtin:all-neighbours")


# -- commands ------------------------------------------------------------------------------------
def _print_json(obj: Any) -> None:
    json.dump(obj, sys.stdout, indent=2, ensure_ascii=False)
    sys.stdout.write("\n")


def _policy_arg(args, needed: bool):
    from .runs import load_policy_file

    if args.policy is None:
        if not needed:
            return None
        from ..policies import default_policy_path

        return load_policy_file(default_policy_path())
    return load_policy_file(args.policy)


def cmd_navigate(args) -> int:
    from ..loading import read_world
    from .executor import check_run_args
    from .runs import result_json, run_method

    world = read_world(args.world)
    start, _ = check_run_args(world, args.start, args.max_steps)
    policy = _policy_arg(args, args.method == "policy")
    res = run_method(world, args.method, start, policy=policy, seed=args.seed,
                     max_steps=args.max_steps, noise=args.noise, strategy=args.strategy,
                     executor=args.executor)
    data = result_json(res, world=world, method=args.method, start=start, seed=args.seed)
    if args.json:
        _print_json(data)
    else:
        status = "reached the goal" if res.reached else "did NOT reach the goal"
        noticed = (f"; label inconsistencies noticed: {data['inconsistencies']}"
                   if args.noise and "inconsistencies" in data else "")
        print(f"{args.method} from {start} in {world.name}: {res.steps} steps, {status} "
              f"(optimal {data['optimal_steps']}{noticed})")
        print("  path: " + " -> ".join(res.path))
        goals = set(world.goals())
        for d in res.trace:
            if d.reason in ("policy",) and len(d.alternatives) <= 1:
                continue
            extra = f" ({d.cause})" if d.cause else ""
            if d.reason == "goal-seen" and d.choice not in goals:
                extra += " (a wrong label: it is not the goal)"
            print(f"  at {d.place}: {d.reason}{extra} -> {d.choice}"
                  + (f" via {' '.join(d.route)}" if len(d.route) > 1 else "")
                  + (f"  [alternatives {', '.join(d.alternatives)}]" if len(d.alternatives) > 1 else ""))
    return 0 if res.reached else 1


def cmd_compare(args) -> int:
    from ..loading import read_world
    from .runs import compare, select_starts

    world = read_world(args.world)
    if not world.goals():
        raise InputError(f"world {world.name!r} has no place labelled {world.goal_label!r} (the goal); "
                         f"re-import it with --goal ID[,ID...] naming the goal places, or with "
                         f"--labels MAP.json mapping a label text to {world.goal_label!r}",
                         path=world.source)
    starts = select_starts(world, args.starts)
    policy = _policy_arg(args, True)
    progress.configure(quiet=args.quiet)
    data = compare(world, policy, starts, runs=args.runs, seed=args.seed, max_steps=args.max_steps,
                   executor=args.executor)
    if args.json:
        _print_json(data)
        return 0
    print(f"{world.name}: {len(starts)} starts x {args.runs} runs (seed {args.seed}, "
          f"step limit {data['max_steps']}, {args.executor} executor)")
    print(f"  {'method':<8} {'mean ± sd steps':>18} {'reached':>10}")
    for m in METHODS:
        r = data[m]
        ms = "-" if r["mean"] is None else f"{r['mean']:.2f} ± {r['sd']:.2f}"
        print(f"  {m:<8} {ms:>18} {r['reached']:>5}/{r['runs']:<4}")
    pv = data.get("policy_vs_lrta")
    if pv:
        print(f"  policy vs LRTA*: Welch t-test p = {format_p(pv['p'])}; LRTA* needed fewer steps "
              f"in {pv['lrta_better_runs']} of {pv['paired_runs']} runs")
    if len(starts) > PER_START_ROWS and not args.per_start:
        print(f"  ({len(starts)} starts: --per-start prints a row for each)")
        return 0
    print(f"  {'start':<14}" + "".join(f"{m:>9}" for m in METHODS))
    for s in starts:
        cells = []
        for m in METHODS:
            v = data[m]["per_start"][s]
            cells.append(f"{'-' if v is None else f'{v:.1f}':>9}")
        print(f"  {s:<14}" + "".join(cells))
    return 0


def format_p(p: float | None) -> str:
    """A p value for the text output: 3 significant digits; one below the smallest positive
    double prints as ``< 1e-300`` rather than ``0``."""
    if p is None:
        return "n/a"
    if p < 1e-300:
        return "< 1e-300"
    return f"{p:.3g}"


def cmd_drive(args) -> int:
    from ..loading import read_world
    from ..sim import robot

    world = read_world(args.world)
    policy = _policy_arg(args, args.method == "policy")
    res = robot.drive(world, policy, args.start, method=args.method, seed=args.seed,
                      max_steps=args.max_steps, planner=args.planner, backend=args.backend,
                      noise=args.noise, strategy=args.strategy, executor=args.executor)
    if args.json:
        _print_json(res.to_json())
    else:
        print(robot.summary(res))
    return 0 if res.reached else 1


def _run_options(p, methods) -> None:
    """The options of one run, shared by ``navigate``, ``compare`` and ``drive``."""
    p.add_argument("world", metavar="WORLD", help=WORLD_HELP)
    p.add_argument("--policy", help=POLICY_HELP + " (default: the policy shipped with relnav)")
    p.add_argument("--executor", choices=EXECUTORS, default="bounded",
                   help="how the policy is followed: bounded (never much worse than uninformed "
                        "LRTA*, whatever the advice) or paper (the paper's section IV-A procedure)")
    p.add_argument("--seed", type=nonneg_int, default=0, help="seed of every random choice of the runs")
    p.add_argument("--max-steps", type=positive_int, default=None,
                   help="step limit of a run (default: 10 x the number of places)")
    if methods is not None:
        p.add_argument("--method", choices=methods, default="policy",
                       help="the learned policy, or a baseline")


def _noise_options(p) -> None:
    p.add_argument("--noise", type=probability, default=0.0,
                   help="probability that a label the robot sees is wrong (E4)")
    p.add_argument("--strategy", type=int, choices=(0, 1), default=1,
                   help="on a label inconsistency: 0 go back, 1 stay and go on")


def add_parsers(sub) -> None:
    """Register ``navigate``, ``compare`` and ``drive`` on an argparse subparsers object."""
    p = sub.add_parser("navigate", help="run a policy (or a baseline) once in a building",
                       description="One run of the robot in a building whose map it does not know, "
                                   "guided by a policy (or a baseline): the path, and each decision.")
    _run_options(p, METHODS)
    p.add_argument("--start", help="start place (default: the world's start/1)")
    _noise_options(p)
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_navigate)

    p = sub.add_parser("compare", help="optimal / policy / LRTA* / random from many starts",
                       description="Every method from every start: mean and sd of the steps, "
                                   "how many runs reached the goal, and Welch's t-test of the "
                                   "policy against LRTA*.")
    _run_options(p, None)
    p.add_argument("--starts", default="all",
                   help="all (every non-goal place), rooms, or P,Q,... (places)")
    p.add_argument("--runs", type=positive_int, default=10, help="runs per start and method (optimal: one)")
    p.add_argument("--per-start", action="store_true",
                   help=f"print a row per start also for more than {PER_START_ROWS} starts")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_compare)

    p = sub.add_parser("drive", help="drive a policy on a simulated robot (pyrobosim)",
                       description="Run the executor (or a baseline) and drive a pyrobosim robot "
                                   "along every place it enters; prints metric distance and time. "
                                   "The world needs rect/5 for every place.")
    _run_options(p, DRIVE_METHODS)
    p.add_argument("--start", help="start place (default: the world's start/1)")
    _noise_options(p)
    p.add_argument("--planner", default="astar", choices=("astar", "rrt", "prm"),
                   help="pyrobosim path planner")
    p.add_argument("--backend", default="auto", choices=("auto", "pyrobosim", "kinematic"),
                   help="simulator: pyrobosim (auto: when installed), or the kinematic fallback "
                        "(straight segments, no planner)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_drive)
