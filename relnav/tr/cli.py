"""``relnav tr ...``: run, learn and check T-R programs (registered by relnav/cli.py, which
also adds ``relnav tr rl`` from :mod:`relnav.rl.cli`).

* ``relnav tr programs [--json]`` -- the built-in T-R programs and action models
  (:mod:`relnav.tr.builtin`), usable by name from any folder.
* ``relnav tr run PROGRAM [--env botworld|corner] [--seed S]`` -- run the program's first
  (or ``--root``) program from a random start; ``PROGRAM`` is a file or a built-in name
  (whose world is then the default ``--env``); a program whose actions are not the
  world's is refused before it runs (exit 2); exit 1 when the goal is not reached.  A
  condition atom that is no percept of the world is warned about once, at the first tick.
* ``relnav tr demos --env botworld|corner --runs N --out DIR`` -- record scripted
  teacher runs as CSV demo files.
* ``relnav tr learn --demos DIR --generalizer box|classifier|nn --out program.pl``
  -- Squish.
* ``relnav tr check PROGRAM --model MODEL`` -- regression property and completeness
  (``MODEL`` a model file, a built-in model name such as ``botworld``, or a building --
  world name or file -- whose explicit model is built from its places); exit 1 when a
  check fails.  Condition atoms that are no percept of the model (a misspelt percept is
  silently false) are warned about on stderr, with the file and line.
* ``relnav tr convert POLICY.pl --out program.pl [--world W ...]`` -- a learned
  navigation policy (``relnav learn`` output) as a T-R program; prints how often
  its decisions agree with the tree's on every place of the built-in worlds (or of
  the given worlds) and its regression check against the first world's building;
  exit 1 when a decision differs.

``--env`` names a simulated world (not a building); ``--sim irsim|own`` chooses the corner
world's simulator (default IR-SIM when installed, see :mod:`relnav.sim.corner_irsim`;
``own`` is the fast ray-casting one).
"""
from __future__ import annotations

import itertools
import json
import sys
from pathlib import Path

from relnav.cliargs import nonneg_float, nonneg_int, positive_int
from relnav.errors import InputError, ResourceLimitError
from relnav.files import check_output, make_output_dir, write_atomic



ENVS = ("botworld", "corner")
ENV_HELP = ("simulated world (--world is another name for it): botworld (Nilsson's bar grabbing) "
            "or corner (16 range sensors)")
SIM_HELP = "simulator of the corner world (default: irsim when installed, else own)"


def _env(name: str, sim: str | None = None):
    if name == "botworld":
        from relnav.sim.botworld import ACTIONS, Botworld, TRAdapter
        return Botworld(), TRAdapter, ACTIONS
    if name == "corner":
        from relnav.sim.corner import ACTIONS, TRAdapter
        from relnav.sim.corner_irsim import make_world
        return make_world(sim), TRAdapter, ACTIONS
    raise InputError(f"unknown simulated world {name!r}; expected {' or '.join(ENVS)}")


def cmd_programs(args) -> int:
    from relnav.tr.builtin import MODELS, PROGRAMS

    rows = {"programs": [{"name": b.name, "env": b.world, "file": str(b.path), "about": b.doc}
                         for b in PROGRAMS.values()],
            "models": [{"name": b.name, "env": b.world, "file": str(b.path), "about": b.doc}
                       for b in MODELS.values()]}
    if args.json:
        json.dump(rows, sys.stdout, indent=2)
        sys.stdout.write("\n")
        return 0
    print("T-R programs (relnav tr run NAME, relnav tr check NAME --model M):")
    for r in rows["programs"]:
        print(f"  {r['name']:<14} --env {r['env']:<9} {r['about']}")
    print("action models (relnav tr check PROGRAM --model NAME):")
    for r in rows["models"]:
        print(f"  {r['name']:<14} --env {r['env']:<9} {r['about']}")
    return 0


def cmd_run(args) -> int:
    from relnav.tr.analysis import PerceptWarnings
    from relnav.tr.builtin import PROGRAMS, check_actions, program_path
    from relnav.tr.interpreter import Interpreter
    from relnav.tr.program import load_programs
    env_name = args.env
    if env_name is None:
        if args.program not in PROGRAMS:
            raise InputError(f"give --env {'|'.join(ENVS)}: the simulated world to run "
                             f"{args.program} in", path=args.program)
        env_name = PROGRAMS[args.program].world
    ps = load_programs(program_path(args.program))
    env, adapter, actions = _env(env_name, args.sim)
    check_actions(ps, actions, env_name)
    root = _root(ps, args.root)
    env.reset(seed=args.seed)
    with Interpreter(ps, confirm=args.confirm) as it:
        try:
            world = PerceptWarnings(adapter(env), ps, lambda w: print("warning: " + w, file=sys.stderr),
                                    what=f"world {env_name}")
            run = it.run(world, root, max_ticks=args.max_ticks, raise_on_error=False)
        except ResourceLimitError as exc:
            raise ResourceLimitError(f"a condition of the program hit the bridge's {exc.limit} limit "
                                     "while it ran", limit=exc.limit, path=ps.path) from None
    segments = [(k, len(list(g))) for k, g in itertools.groupby(t.path for t in run.ticks)]
    out = {"status": run.status, "detail": run.detail, "ticks": len(run.ticks),
           "active": [{"path": [f"{c}#{i}" for c, i in k], "ticks": n} for k, n in segments]}
    if env_name == "corner":
        out.update(in_corner=bool(env.in_corner()), collisions=env.collisions)
    if args.json:
        json.dump(out, sys.stdout, indent=2)
        sys.stdout.write("\n")
    else:
        print(f"{run.status} after {len(run.ticks)} ticks" + (f": {run.detail}" if run.detail else "")
              + (f" (in a true corner: {'yes' if out['in_corner'] else 'no'}, refused moves: "
                 f"{out['collisions']})" if env_name == "corner" else ""))
        for seg in out["active"]:
            print(f"  {' > '.join(seg['path'])}  x{seg['ticks']}")
    return 0 if run.status == "goal" else 1


def _root(ps, name: str | None):
    """The program to run: ``name`` (a program of the file) or the file's first one."""
    if name is None:
        return next(iter(ps.programs.values())).head
    matches = [p.head for k, p in ps.programs.items() if k[0] == name]
    if len(matches) != 1:
        raise InputError(f"--root {name!r} is not a program of the file (programs: "
                         + ", ".join(sorted(f"{k[0]}/{k[1]}" for k in ps.programs)) + ")",
                         path=ps.path)
    return matches[0]


def cmd_demos(args) -> int:
    from relnav import progress
    from relnav.sim.demos import record_teacher_runs
    from relnav.tr.demos import write_demo
    if args.runs < 1:
        raise InputError("--runs must be at least 1")
    progress.configure(quiet=args.quiet)
    out = make_output_dir(args.out, what="demo folder")
    demos, names = record_teacher_runs(args.env, args.runs, seed=args.seed, sim=args.sim)
    for i, demo in enumerate(demos):
        write_demo(out / f"demo_{i:03d}.csv", demo, names)
    print(f"wrote {args.runs} demos to {out}")
    return 0


def cmd_learn(args) -> int:
    from relnav.tr.demos import read_demos
    from relnav.tr.squish import Squish
    check_output(args.out)
    demos, names = read_demos(args.demos)
    sq = Squish(args.generalizer, willeke=not args.no_willeke, model=args.model,
                margin=args.margin, seed=args.seed).fit(demos)
    kinds = {a: "ballistic" for a in (args.ballistic or [])}
    text = sq.to_program(args.name, names, action_kinds=kinds,
                         comment=f"learned from {len(demos)} demos in {args.demos}")
    write_atomic(args.out, text)
    print(f"wrote a {len(sq.tree_)}-rule T-R program to {args.out}")
    return 0


def cmd_check(args) -> int:
    from relnav.tr.analysis import building_percepts, check_program, load_model
    from relnav.tr.builtin import MODELS, model_path, program_path
    from relnav.tr.program import load_programs
    percepts = None
    if args.model in MODELS or Path(args.model).exists():
        model = model_path(args.model)
    else:
        model = _building_model(args.model)
        percepts = building_percepts()
    ps = load_programs(program_path(args.program))
    facts = model if isinstance(model, list) else load_model(model)
    _check_model_fits(ps, facts, args.model)
    rep = check_program(ps, facts, None if args.root is None else _root(ps, args.root),
                        percepts=percepts)
    for w in rep.warnings:
        print("warning: " + w, file=sys.stderr)
    print(rep.text())
    return 0 if rep.regression_ok and rep.complete else 1


def _check_model_fits(programs, facts: list, model: str) -> None:
    """A program none of whose actions the model has would pass both checks vacuously:
    that is a program written for another world (an InputError, as in ``tr run``)."""
    from relnav.tr.builtin import primitive_actions
    from relnav.prolog_text import functor_args

    acts = {functor_args(f.args[0] if f.name == "action" else f.args[1])[0]
            for f in facts if getattr(f, "name", None) in ("action", "next")}
    used = primitive_actions(programs)
    if used and acts and not used & acts:
        raise InputError(f"none of the program's actions ({', '.join(sorted(used))}) is an action of "
                         f"model {model!r} (its actions: {', '.join(sorted(acts))}); is the program "
                         f"written for another world?", path=programs.path)


def _building_model(name: str) -> list:
    """The explicit action model of a building (a built-in world name or a world file)."""
    from relnav.loading import load_domain, read_world
    from relnav.navigation.tr_program import navigation_model
    try:
        world = read_world(name)
    except InputError:
        from relnav.tr.builtin import MODELS
        raise InputError(f"no model file {name}, no built-in model of that name (built-in: "
                         f"{', '.join(sorted(MODELS))}) and no world of that name") from None
    return navigation_model(world, load_domain().actions)


def cmd_convert(args) -> int:
    from relnav.bridge import get_engine
    from relnav.loading import builtin_worlds, load_domain, read_world
    from relnav.navigation.treepolicy import TreePolicy
    from relnav.tr.analysis import check_program
    from relnav.navigation.tr_program import (compare, navigation_model, run_from_every_place,
                                              tree_program)
    from relnav.tr.program import load_programs_text
    check_output(args.out)
    eng = get_engine()
    pol = TreePolicy.from_file(args.policy, engine=eng)
    conv = tree_program(pol, name=args.name)
    write_atomic(args.out, conv.text)
    names = args.world or sorted(builtin_worlds(), key=lambda n: (n != "hotel_h", n))  # hotel h first
    worlds = [read_world(w, eng) for w in names]
    res = compare(pol, conv, worlds, engine=eng)
    print(f"wrote {args.out} ({len(conv.leaf_of)} rules for {max(conv.leaf_of.values())} leaves)")
    print(f"decisions: {res['agree']}/{res['states']} places agree "
          f"({res['goal_states']} goal places) over {len(worlds)} worlds")
    for w, p, tree, tr in res["disagreements"][:20]:
        print(f"  {w}/{p}: tree leaf {tree[0]} {[str(a) for a in tree[1]]}, T-R rule {tr[0]} {tr[1]}")
    domain = load_domain(engine=eng)
    rep = check_program(load_programs_text(conv.text, engine=eng),
                        navigation_model(worlds[0], domain.actions), args.name, engine=eng)
    print(f"regression check against {worlds[0].name}:")
    print(rep.text())
    print(f"T-R interpreter runs in {worlds[0].name} from every place (limit {args.max_ticks} ticks):")
    for start, run, path in run_from_every_place(conv, worlds[0], root=args.name,
                                                 max_ticks=args.max_ticks, engine=eng):
        print(f"  {start}: {run.status} after {len(run.ticks)} ticks, path "
              + " ".join(path[:12]) + (" ..." if len(path) > 12 else ""))
    return 0 if not res["disagreements"] else 1


def add_parser(subparsers):
    """Register ``tr`` and its subcommands; returns the ``tr`` subparsers object (on which
    :mod:`relnav.cli` registers ``relnav tr rl``)."""
    tr = subparsers.add_parser("tr", help="teleo-reactive programs: run, learn, check, convert, rl",
                               description="Teleo-reactive (T-R) programs: run them in a simulated "
                                           "world, learn them from teacher runs (Squish) or by "
                                           "reinforcement learning, check them against a model.")
    sub = tr.add_subparsers(dest="tr_command", required=True, metavar="TR_COMMAND")

    p = sub.add_parser("programs", help="list the built-in T-R programs and action models")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_programs)

    p = sub.add_parser("run", help="run a T-R program in a simulated world")
    p.add_argument("program", metavar="PROGRAM",
                   help="T-R program file, or a built-in program's name (relnav tr programs)")
    p.add_argument("--env", "--world", dest="env", choices=ENVS, default=None,
                   help=ENV_HELP + " (default: the built-in program's world; needed for a file)")
    p.add_argument("--seed", type=nonneg_int, default=0, help="seed of the start")
    p.add_argument("--root", default=None, help="program to run (default: the file's first)")
    p.add_argument("--max-ticks", type=positive_int, default=1000, help="tick limit of the run")
    p.add_argument("--confirm", type=positive_int, default=1,
                   help="evaluations that must agree before the active rule switches")
    p.add_argument("--sim", choices=("irsim", "own"), default=None, help=SIM_HELP)
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_run)

    p = sub.add_parser("demos", help="record scripted teacher runs as CSV demo files")
    p.add_argument("--env", "--world", dest="env", choices=ENVS, required=True, help=ENV_HELP)
    p.add_argument("--runs", type=positive_int, default=5, help="number of teacher runs")
    p.add_argument("--seed", type=nonneg_int, default=0, help="seed of the starts")
    p.add_argument("--out", required=True, help="directory to write demo_NNN.csv into")
    p.add_argument("--sim", choices=("irsim", "own"), default=None, help=SIM_HELP)
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_demos)

    p = sub.add_parser("learn", help="learn a T-R program from demos with Squish")
    p.add_argument("--demos", required=True, help="directory of *.csv demo files")
    p.add_argument("--generalizer", choices=("box", "classifier", "nn"), default="box",
                   help="how a rule's condition generalises its examples")
    p.add_argument("--out", required=True, help="T-R program file to write")
    p.add_argument("--name", default="learned", help="name of the learned program")
    p.add_argument("--model", choices=("logistic", "tlu"), default="logistic",
                   help="classifier: the per-node model")
    p.add_argument("--no-willeke", action="store_true",
                   help="classifier: keep same-action negatives (Willeke's rule drops them)")
    p.add_argument("--margin", type=nonneg_float, default=0.1, help="box: enlargement of each box")
    p.add_argument("--ballistic", action="append",
                   help="an action to mark ballistic (repeatable; default: all durative)")
    p.add_argument("--seed", type=nonneg_int, default=0, help="seed of the generaliser")
    p.set_defaults(func=cmd_learn)

    p = sub.add_parser("check", help="check regression property and completeness")
    p.add_argument("program", metavar="PROGRAM",
                   help="T-R program file, or a built-in program's name (relnav tr programs)")
    p.add_argument("--model", required=True,
                   help="model file, built-in model name (botworld) or a building (hotel_h)")
    p.add_argument("--root", default=None, help="program to check (default: the file's first)")
    p.set_defaults(func=cmd_check)

    p = sub.add_parser("convert", help="a learned navigation policy as a T-R program")
    p.add_argument("policy", help="a policy file written by relnav learn")
    p.add_argument("--out", required=True, help="T-R program file to write")
    p.add_argument("--name", default="navigate", help="name of the T-R program")
    p.add_argument("--world", action="append",
                   help="compare on this world (repeatable; default: every built-in world, "
                        "hotel_h first); the first is the building of the regression check")
    p.add_argument("--max-ticks", type=positive_int, default=50, help="tick limit of each run")
    p.set_defaults(func=cmd_convert)
    return sub
