"""Command-line front ends of the tree learner (wired into ``relnav`` by :mod:`relnav.cli`).

* ``relnav tilde SETTINGS.s [--kb FILE] [--bg FILE] [--out model.pl] [--cv K] [--json]``
  learns from an ACE data set and prints ACE's report (compact tree and
  equivalent program); ``--cv K`` adds K-fold (``--cv loo``: leave-one-out)
  cross-validation.
* ``relnav learn WORLD_OR_TRACES... [--bias FILE] --out policy.pl`` learns a
  navigation policy from the optimal traces of worlds (built-in names or
  world files) or from trace files; no argument: the built-in training
  buildings.
* ``relnav policy WORLD --policy policy.pl --at PLACE [--json]`` shows the
  alternatives the policy proposes at a place and the clause that fired.

The ``cmd_*`` functions return an exit status and raise
:class:`~relnav.errors.RelnavError` on bad input (the main CLI turns those
into messages and exit codes).
"""
from __future__ import annotations

import argparse
import json
import sys
from typing import Sequence

from ..cliargs import nonneg_int, positive_int
from ..errors import InputError, RelnavError
from ..files import check_output


def add_parsers(subparsers) -> None:
    """Register ``tilde``, ``learn`` and ``policy`` on an argparse subparsers object."""
    p = subparsers.add_parser("tilde", help="learn a relational decision tree from ACE files")
    p.add_argument("settings", help="ACE settings file (.s)")
    p.add_argument("--kb", help="examples (.kb; default: the settings file's stem)")
    p.add_argument("--bg", help="background knowledge (.bg; default: the stem's .bg if present)")
    p.add_argument("--out", help="save the equivalent program here (.pl; default: not saved)")
    p.add_argument("--cv", help="K-fold cross-validation: an integer K, or 'loo' (default: none)")
    p.add_argument("--seed", type=nonneg_int, default=0, help="seed of the cross-validation folds")
    p.add_argument("--heuristic", choices=("gain", "gainratio"),
                   help="override the settings' heuristic/1 (default: the settings')")
    p.add_argument("--min-cases", type=positive_int, help="override minimal_cases/1 (default: the settings')")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_tilde)

    p = subparsers.add_parser("learn", help="learn a navigation policy from optimal traces")
    p.add_argument("sources", nargs="*", metavar="WORLD_OR_TRACES",
                   help="built-in world names, world files, trace files or sketch files (hand-drawn "
                        "paths; default: the mix of building families of "
                        "relnav.buildings.families.default_training_worlds, two buildings of each "
                        "family, drawn with --seed)")
    p.add_argument("--sketch-world", metavar="WORLD",
                   help="the world of the sketch files (default: the built-in world their "
                        "'world:' header names)")
    p.add_argument("--bias", help="language bias (.s; default: the built-in navigation.s)")
    p.add_argument("--out", required=True, help="policy program to write (.pl)")
    p.add_argument("--seed", type=nonneg_int, default=0,
                   help="seed of the choice among optimal traces (and of the default buildings)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_learn)

    p = subparsers.add_parser("policy", help="apply a learned policy at a place of a world")
    p.add_argument("world", metavar="WORLD",
                   help="built-in world name (relnav worlds lists them) or world file")
    p.add_argument("--policy", help="policy program (.pl) written by relnav learn "
                                    "(default: the policy shipped with relnav)")
    p.add_argument("--at", required=True, metavar="PLACE", help="the robot's place")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_policy)


def cmd_tilde(args) -> int:
    from .data import Dataset
    from .export import save_model
    from .learner import TreeLearner, cross_validate

    if args.out:
        check_output(args.out)
    ds = Dataset.from_ace(args.settings, kb=args.kb, bg=args.bg)
    for note in ds.settings.notes + ds.notes:
        print("note: " + note, file=sys.stderr)
    for w in ds.settings.warnings:
        print("warning: " + w, file=sys.stderr)
    learner = TreeLearner(heuristic=getattr(args, "heuristic", None),
                          min_cases=getattr(args, "min_cases", None)).fit(ds)
    s = learner.summary()
    out = {"tree": learner.compact(), "program": learner.program(), "nodes": s["nodes"],
           "literals": s["literals"], "training_accuracy": s["training_accuracy"],
           "induction_seconds": s["induction_seconds"],
           "c45_error_estimate": s["c45_error_estimate"], "examples": ds.n,
           "candidates_evaluated": s["candidates_evaluated"], "coverage_calls": s["coverage_calls"],
           "coverage_seconds": s["coverage_seconds"],
           "coverage_prolog_seconds": s["coverage_prolog_seconds"], "layout": ds.layout,
           "facts": ds.n_facts}
    if args.out:
        save_model(learner, args.out)
        out["saved"] = str(args.out)
    if args.cv:
        k = args.cv if args.cv == "loo" else _int(args.cv, "--cv")
        out["cv"] = cross_validate(TreeLearner(heuristic=getattr(args, "heuristic", None),
                                               min_cases=getattr(args, "min_cases", None)),
                                   ds, k=k, seed=args.seed).as_dict()
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        print(report(learner, out))
    return 0


def report(learner, out: dict) -> str:
    """ACE's report layout (the parts relnav reproduces, with ACE's labels and number format)."""
    from .tree import num

    lines = [f"Induction time: {out['induction_seconds']:.3f} seconds.", ""]
    for title, prefix, tree in (("after safe pruning:", "compact", learner.safe_tree_),
                                ("after pruning:", "pruned", learner.tree_)):
        t = learner.tree_summary(tree)
        lines += ["--------------------------", "", title, "", "",
                  f"{prefix}_complexity : {t['nodes']} nodes ({t['literals']} literals)",
                  f"{prefix}_training_accuracy : {num(t['accuracy'])}={int(t['correct'])}/{int(t['total'])}",
                  f"{prefix}_C4.5_error_estimation : {num(t['c45_error_estimate'])} "
                  f"(relative: {num(t['c45_relative_error'])})", ""]
    if "cv" in out:
        cv = out["cv"]
        lines += ["--------------------------", "",
                  f"cross-validation ({cv['folds']} folds, seed {cv.get('seed', 0)}): accuracy "
                  f"{cv['accuracy']:.4f} (sd {cv['accuracy_std']:.4f}), {cv['nodes']:.1f} nodes, "
                  f"{cv['literals']:.1f} literals, {cv['seconds']:.3f} s", ""]
    lines += ["--------------------------", "", "Compact notation of pruned tree:", "",
              learner.compact(), "", "--------------------------", "",
              "Equivalent prolog program:", "", learner.program()]
    if "saved" in out:
        lines.append(f"saved: {out['saved']}")
    return "\n".join(lines)


def _int(text: str, what: str) -> int:
    try:
        k = int(text)
    except ValueError:
        raise InputError(f"{what} needs an integer or 'loo', not {text!r}") from None
    if k < 2:
        raise InputError(f"{what} needs at least 2 folds (or 'loo'), not {text!r}")
    return k


def cmd_learn(args) -> int:
    from relnav import progress
    from relnav.policies.learning import learn_from_sources

    progress.configure(quiet=args.quiet)
    check_output(args.out)
    if args.sources:
        sources = list(args.sources)
        pol = learn_from_sources(sources, bias=args.bias, seed=args.seed,
                                 sketch_world=args.sketch_world)
    else:
        if args.sketch_world is not None:
            raise InputError("--sketch-world names the world of sketch files; give them as sources")
        from ..buildings.families import default_training_worlds

        worlds = default_training_worlds(seed=args.seed)
        sources = [w.name for w in worlds]
        pol = learn_from_sources(worlds, bias=args.bias, seed=args.seed)
    pol.save(args.out)
    s = pol.learner.summary()
    if args.json:
        print(json.dumps({"tree": pol.learner.compact(), "program": pol.learner.program(),
                          "nodes": s["nodes"], "literals": s["literals"],
                          "training_accuracy": s["training_accuracy"],
                          "induction_seconds": s["induction_seconds"], "examples": pol.learner.dataset_.n,
                          "sources": sources, "saved": str(args.out)}, indent=2))
    else:
        print(f"learned from {', '.join(sources)}: {pol.learner.dataset_.n} examples, "
              f"{s['nodes']} nodes, training accuracy {s['training_accuracy']:.3f}")
        print()
        print(pol.learner.compact())
        print(pol.learner.program())
        print(f"saved: {args.out}")
    return 0


def cmd_policy(args) -> int:
    from relnav.loading import read_world
    from relnav.mdp.traces import local_interpretation

    from ..navigation.treepolicy import TreePolicy

    if args.policy is None:
        from ..policies import default_policy_path

        args.policy = default_policy_path()
    pol = TreePolicy.from_file(args.policy)
    world = read_world(args.world)
    if args.at not in world.labels:
        raise InputError(f"{args.at!r} is not a place of world {world.name}", path=world.source)
    facts = local_interpretation(world, args.at)
    ex = pol.explain(facts)
    alts = sorted({str(a.args[-1]) for a in pol.actions(facts)})
    if args.json:
        print(json.dumps({"world": world.name, "at": args.at, "alternatives": alts,
                          "actions": ex["actions"], "leaf": ex["leaf"], "clause": ex["clause"]},
                         indent=2))
    else:
        at_goal = " (a goal place: the run ends here)" if args.at in world.goals() else ""
        print(f"at {args.at} in {world.name}{at_goal}: " + (", ".join(ex["actions"]) or "no advice"))
        print(f"alternatives: {', '.join(alts) or '-'}")
        print(f"fired: clause {ex['leaf']}: {ex['clause']}")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Stand-alone entry point (``python -m relnav.tilde.cli``)."""
    parser = argparse.ArgumentParser(prog="relnav")
    sub = parser.add_subparsers(dest="command", required=True)
    add_parsers(sub)
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except RelnavError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
