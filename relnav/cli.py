"""The ``relnav`` command line: builds the parser of every command and turns errors into
exit codes (:data:`EXIT_STATUS`).

Every parser is finished by :func:`finish_parsers`: no abbreviated options, every
option's default in its help, the exit codes in the epilog.  A command about one
building takes it as its first argument ``WORLD``; ``--world`` (repeatable) is left to
commands that take several, and ``--env`` names a simulated world (Botworld, corner).
"""
from __future__ import annotations

import argparse
import json
import os
import sys
from typing import Any

DESCRIPTION = ("relnav: learn robot navigation and control policies as readable logic programs "
               "(relational decision trees, teleo-reactive programs), and run them.")
WORLD_HELP = "built-in world name (relnav worlds lists them) or world file"
#: What exit status 1 means, per command (the others exit 0 or 2).
EXIT_ONE = {
    ("navigate",): "the goal was not reached",
    ("drive",): "the goal was not reached",
    ("reproduce",): "an experiment failed",
    ("tr", "run"): "the program did not reach its goal",
    ("tr", "check"): "a check failed (the regression property or completeness)",
    ("tr", "convert"): "a decision of the T-R program differs from the tree's",
}
#: Old spellings that now stop with a message naming the new one.
MOVED = {
    ("navigate",): ("--world", "the world is the first argument: relnav navigate WORLD ..."),
    ("compare",): ("--world", "the world is the first argument: relnav compare WORLD ..."),
    ("policy",): ("--world", "the world is the first argument and the policy an option: "
                             "relnav policy WORLD --policy FILE --at PLACE"),
}

from . import files
from .buildings import cli as buildings_cli
from .cliargs import discount, nonneg_int, positive_int
from .errors import RelnavError
from .experiments import cli as experiments_cli
from .navigation import cli as navigation_cli
from .rl import cli as rl_cli
from .tilde import cli as tilde_cli
from .tr import cli as tr_cli
from .viz import cli as viz_cli


def _print_json(obj: Any) -> None:
    # one write of the whole text: json.dump to the stream costs 2.5x as much (it writes
    # each of the 10^6 pieces of a large report to the text stream one by one)
    sys.stdout.write(json.dumps(obj, indent=2, sort_keys=False, ensure_ascii=False))
    sys.stdout.write("\n")


# -- foundation commands -------------------------------------------------------------
def cmd_worlds(args) -> int:
    from .catalog import builtin_names, world_data

    rows = []
    for name in builtin_names():
        w = world_data(name)
        rows.append({"name": name, "places": len(w["labels"]), "doors": len(w["edges"]),
                     "floors": sorted({f for fl in w["floors"].values() for f in fl}),
                     "start": w["start"]})
    if args.json:
        _print_json(rows)
    else:
        for r in rows:
            fl = f", floors {r['floors'][0]}..{r['floors'][-1]}" if r["floors"] else ""
            print(f"{r['name']:<16} {r['places']:>4} places, {r['doors']:>4} doors{fl}"
                  + (f", start {r['start']}" if r["start"] else ""))
    return 0


def cmd_show(args) -> int:
    from .catalog import neighbour_map, world_data

    w = world_data(args.world)
    places = sorted(w["labels"])
    data = {"name": w["name"], "places": {p: w["labels"][p] for p in places},
            "edges": w["edges"], "floors": w["floors"],
            "start": w["start"], "goal_label": w["goal_label"]}
    if args.json:
        _print_json(data)
    else:
        print(f"world {w['name']} ({w['source']})")
        nbrs = neighbour_map(w)
        width = _name_width(places)
        for p in places:
            fl = f"  floor {','.join(map(str, w['floors'][p]))}" if p in w["floors"] else ""
            print(f"  {p:<{width}} {w['labels'][p]:<6} -> {', '.join(nbrs[p]) or '(no doors)'}{fl}")
    return 0


def _name_width(names) -> int:
    """The width of a place-name column: the longest name, at least 10 and at most 32."""
    return min(32, max([10, *map(len, names)]))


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
    from .mdp.report import solution_data
    from .mdp.solve import solve_world

    w = read_world(args.world)
    sol = solve_world(w, gamma=args.gamma)
    data = solution_data(w.name, sol)
    if args.json:
        _print_json(data)
        return 0
    print(f"{w.name}: {len(sol.mdp.states)} states, value iteration converged in "
          f"{sol.vi.iterations} sweep{'' if sol.vi.iterations == 1 else 's'} (gamma {args.gamma})")
    width = _name_width(data["value"])
    for p, v in data["value"].items():
        print(f"  {p:<{width}} V={v:8.4f}  optimal: {', '.join(data['optimal'][p]) or '-'}")
    if data["unreachable"]:
        print(f"  warning: the goal cannot be reached from {', '.join(data['unreachable'])}")
    return 0


def cmd_traces(args) -> int:
    from . import progress
    from .loading import read_world
    from .mdp.solve import solve_world
    from .mdp.traces import optimal_traces, write_traces

    progress.configure(quiet=args.quiet)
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
class HelpFormatter(argparse.HelpFormatter):
    """Help with each option's default, unless the help names it already or there is none to
    show (``None``, or off for a flag); descriptions and epilogs wrapped paragraph by paragraph."""

    def _get_help_string(self, action):
        text = action.help or ""
        d = action.default
        if ("default" in text or d is None or d is False or d is argparse.SUPPRESS
                or action.required or not action.option_strings):
            return text
        return text + " (default: %(default)s)"

    def _fill_text(self, text, width, indent):
        return "\n\n".join(super(HelpFormatter, self)._fill_text(par, width, indent)
                             for par in text.split("\n\n"))


def _epilog(path: tuple[str, ...], has_subcommands: bool) -> str:
    if has_subcommands:
        return ("exit status: that of the command run; 2 for bad usage. "
                "Each command's --help lists its options and exit codes.")
    one = EXIT_ONE.get(path)
    return ("exit status: 0 success" + (f"; 1 {one}" if one else "")
            + "; 2 bad input or usage (the message names the file, line and term); "
              "130 interrupted")


class _Moved(argparse.Action):
    def __call__(self, parser, namespace, values, option_string=None):
        parser.error(f"{option_string} is gone: {self.help_text}")


def finish_parsers(parser: argparse.ArgumentParser, path: tuple[str, ...] = ()) -> None:
    """Make ``parser`` and every subcommand parser consistent (see the module docstring)."""
    parser.allow_abbrev = False
    parser.formatter_class = HelpFormatter
    subs = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    epilog = _epilog(path, bool(subs))
    parser.epilog = f"{parser.epilog}\n\n{epilog}" if parser.epilog else epilog
    if path in MOVED:
        opt, text = MOVED[path]
        act = parser.add_argument(opt, action=_Moved, help=argparse.SUPPRESS, dest="moved_option",
                                  nargs="?")
        act.help_text = text
    for action in subs:
        helps = {a.dest: a.help for a in action._choices_actions}
        for name, sub in action.choices.items():
            if sub.description is None and helps.get(name):
                sub.description = helps[name][0].upper() + helps[name][1:] + "."
            sub.set_defaults(command_parser=sub)      # the deepest one wins: errors show its usage
            finish_parsers(sub, path + (name,))


TOP_EPILOG = """\
The world argument: a command about one building takes it first, as WORLD (a built-in
name such as hotel_h, or a world file): show, ground, solve, traces, sketch, navigate,
compare, drive, plot, policy. --world (repeatable) is for commands that take several (tr convert);
learn takes any number of worlds or trace files. T-R commands name a simulated world with
--env botworld|corner. Counts of runs are --runs; seeds --seed; output files --out;
machine-readable output --json; long commands show progress on a terminal (--quiet: none)."""


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="relnav", description=DESCRIPTION, epilog=TOP_EPILOG)
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("worlds", help="list the built-in worlds",
                       description="The built-in worlds: places, doors, floors and start.")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_worlds)

    p = sub.add_parser("show", help="show a world (built-in name or file)",
                       description="The places of a world, their labels, doors and floors.")
    p.add_argument("world", metavar="WORLD", help=WORLD_HELP)
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_show)

    p = sub.add_parser("ground", help="ground the navigation RMDP of a world",
                       description="Ground the relational navigation MDP of a world: its states, "
                                   "ground actions and transitions.")
    p.add_argument("world", metavar="WORLD", help=WORLD_HELP)
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_ground)

    p = sub.add_parser("solve", help="value iteration: values and all optimal actions per place",
                       description="Value iteration on the grounded MDP: the value of each place "
                                   "and every optimal action there.")
    p.add_argument("world", metavar="WORLD", help=WORLD_HELP)
    p.add_argument("--gamma", type=discount, default=0.9, help="discount factor")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_solve)

    p = sub.add_parser("traces", help="write optimal traces of a world as a Prolog file",
                       description="Optimal traces from every start (ties branch), as the Prolog "
                                   "trace file relnav learn reads.")
    p.add_argument("world", metavar="WORLD", help=WORLD_HELP)
    p.add_argument("--out", required=True, help="trace file to write (.pl)")
    p.add_argument("--gamma", type=discount, default=0.9, help="discount factor")
    p.add_argument("--max-per-start", type=positive_int, default=16, help="traces per start at most")
    p.add_argument("--seed", type=nonneg_int, default=0, help="seed of the choice among optimal traces")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_traces)

    p = sub.add_parser("demo", help="the main job on the built-in worlds",
                       description="Hotel h solved, a policy learned from two buildings, and "
                                   "that policy against LRTA* on an unseen one.")
    p.add_argument("--seed", type=nonneg_int, default=0, help="seed of every random choice")
    p.add_argument("--runs", type=positive_int, default=10, help="runs per start on the unseen building")
    p.add_argument("--out", help="also save the learned policy program here (.pl; default: not saved)")
    p.set_defaults(func=cmd_demo)

    tilde_cli.add_parsers(sub)
    navigation_cli.add_parsers(sub)
    viz_cli.add_parsers(sub)
    buildings_cli.add_parsers(sub)
    rl_cli.add_parser(tr_cli.add_parser(sub))
    experiments_cli.add_parsers(sub)
    finish_parsers(ap)
    return ap


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args, extra = parser.parse_known_args(argv)
    if extra:
        getattr(args, "command_parser", parser).error(f"unrecognized arguments: {' '.join(extra)}")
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
