"""The ``relnav`` command line.  Only this module turns errors into exit codes.

Exit codes: 0 success, 1 a run did not reach its goal where that is the
question asked, 2 bad input or model error (message names file:line).
"""
from __future__ import annotations

import argparse
import json
import os
import sys
from typing import Any

from . import files
from .buildings import cli as buildings_cli
from .cliargs import discount, nonneg_int, positive_int
from .errors import RelnavError
from .experiments import cli as experiments_cli
from .navigation import cli as navigation_cli
from .rl import cli as rl_cli
from .tilde import cli as tilde_cli
from .tr import cli as tr_cli


def _print_json(obj: Any) -> None:
    json.dump(obj, sys.stdout, indent=2, sort_keys=False, ensure_ascii=False)
    sys.stdout.write("\n")


# -- foundation commands -------------------------------------------------------------
def cmd_worlds(args) -> int:
    from .loading import builtin_worlds, read_world

    rows = []
    for name in builtin_worlds():
        w = read_world(name)
        rows.append({"name": name, "places": len(w.labels), "doors": len(w.edges),
                     "floors": sorted({f for fl in w.floors.values() for f in fl}),
                     "start": w.start})
    if args.json:
        _print_json(rows)
    else:
        for r in rows:
            fl = f", floors {r['floors'][0]}..{r['floors'][-1]}" if r["floors"] else ""
            print(f"{r['name']:<16} {r['places']:>4} places, {r['doors']:>4} doors{fl}"
                  + (f", start {r['start']}" if r["start"] else ""))
    return 0


def cmd_show(args) -> int:
    from .loading import read_world

    w = read_world(args.world)
    data = {"name": w.name, "places": {p: w.labels[p] for p in w.places},
            "edges": [list(e) for e in w.edges],
            "floors": {p: list(f) for p, f in sorted(w.floors.items())},
            "start": w.start, "goal_label": w.goal_label}
    if args.json:
        _print_json(data)
    else:
        print(f"world {w.name} ({w.source})")
        for p in w.places:
            fl = f"  floor {','.join(map(str, w.floors[p]))}" if p in w.floors else ""
            print(f"  {p:<10} {w.labels[p]:<6} -> {', '.join(w.neighbours(p))}{fl}")
    return 0


def cmd_ground(args) -> int:
    from .loading import read_world
    from .mdp.grounding import ground

    mdp = ground(read_world(args.world))
    if args.json:
        _print_json({"states": mdp.states, "actions": mdp.actions,
                     "transitions": [[int(s), mdp.actions[int(a)], int(d), float(p), float(r)]
                                     for s, a, d, p, r in zip(mdp.src, mdp.act, mdp.dst,
                                                              mdp.prob, mdp.reward)]})
        return 0
    print(f"{mdp.n_states} states, {mdp.n_actions} ground actions, {len(mdp.src)} transitions")
    for i, s in enumerate(mdp.states):
        mark = "  (absorbing)" if mdp.absorbing[i] else ""
        print(f"  s{i}: {s}{mark}")
    for s, a, d, p, r in zip(mdp.src, mdp.act, mdp.dst, mdp.prob, mdp.reward):
        print(f"  s{s} --{mdp.actions[a]}--> s{d}  p={p:g} r={r:g}")
    return 0


def cmd_solve(args) -> int:
    from .loading import read_world
    from .mdp.solve import solve_world

    w = read_world(args.world)
    sol = solve_world(w, gamma=args.gamma)
    data = {"world": w.name, "gamma": args.gamma, "states": sol.mdp.states,
            "iterations": sol.vi.iterations, "converged": sol.vi.converged,
            "value": sol.place_values(), "optimal": sol.place_optimal(),
            "unreachable": [sol.mdp.place[s] or sol.mdp.states[s] for s in sol.unreachable]}
    if args.json:
        _print_json(data)
        return 0
    print(f"{w.name}: {len(sol.mdp.states)} states, value iteration converged in "
          f"{sol.vi.iterations} sweeps (gamma {args.gamma})")
    for p, v in data["value"].items():
        print(f"  {p:<10} V={v:8.4f}  optimal: {', '.join(data['optimal'][p]) or '-'}")
    if data["unreachable"]:
        print(f"  warning: the goal cannot be reached from {', '.join(data['unreachable'])}")
    return 0


def cmd_traces(args) -> int:
    from .loading import read_world
    from .mdp.solve import solve_world
    from .mdp.traces import optimal_traces, write_traces

    files.check_output(args.out)
    w = read_world(args.world)
    traces = optimal_traces(w, solve_world(w, gamma=args.gamma), max_per_start=args.max_per_start,
                            seed=args.seed)
    write_traces(args.out, traces)
    print(f"wrote {len(traces)} traces ({sum(len(t.steps) for t in traces)} steps) to {args.out}")
    return 0


def cmd_demo(args) -> int:
    from . import demo

    if args.out:
        files.check_output(args.out)
    return demo.run(args)


# -- wiring ---------------------------------------------------------------------------
def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="relnav", description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("worlds", help="list the built-in worlds")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_worlds)

    p = sub.add_parser("show", help="show a world (built-in name or file)")
    p.add_argument("world")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_show)

    p = sub.add_parser("ground", help="ground the navigation RMDP of a world")
    p.add_argument("world")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_ground)

    p = sub.add_parser("solve", help="value iteration: values and all optimal actions per place")
    p.add_argument("world")
    p.add_argument("--gamma", type=discount, default=0.9)
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_solve)

    p = sub.add_parser("traces", help="write optimal traces of a world as a Prolog file")
    p.add_argument("world")
    p.add_argument("--out", required=True)
    p.add_argument("--gamma", type=discount, default=0.9)
    p.add_argument("--max-per-start", type=positive_int, default=16)
    p.add_argument("--seed", type=nonneg_int, default=0)
    p.set_defaults(func=cmd_traces)

    p = sub.add_parser("demo", help="the main job on the built-in worlds")
    p.add_argument("--seed", type=nonneg_int, default=0)
    p.add_argument("--runs", type=positive_int, default=10, help="runs per start on the unseen building")
    p.add_argument("--out", help="also save the learned policy program here (.pl)")
    p.set_defaults(func=cmd_demo)

    tilde_cli.add_parsers(sub)
    navigation_cli.add_parsers(sub)
    buildings_cli.add_parsers(sub)
    rl_cli.add_parser(tr_cli.add_parser(sub))
    experiments_cli.add_parsers(sub)
    return ap


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except RelnavError as exc:
        print(f"relnav: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        # the reader went away (e.g. `relnav ground W | head`): stop quietly
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0


if __name__ == "__main__":
    sys.exit(main())
