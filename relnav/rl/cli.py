"""``relnav tr rl``: reinforcement learning of T-R programs from the command line.

``relnav tr rl --method prototypes|trnet --env botworld|corner [--teacher]
[--runs N] [--seed S] [--export argmax|actions|calibrated] [--out DIR]``

* ``prototypes`` (Botworld only: the method needs a goal region over the inputs):
  Nilsson's seven prototypes; with ``--teacher`` primed backwards from the goal
  (``--prime-runs`` per stage), then ``--runs`` learning runs without the teacher.
* ``trnet``: a T-R net Q-learned for ``--runs`` learning runs (episodes); with
  ``--teacher`` the first ``--teacher-runs`` are driven by the scripted teacher.
  ``--export`` picks the reading of the net written as a T-R program
  (:data:`relnav.rl.sessions.EXPORTS`).

Prints the success rates and the learned T-R program; with ``--out`` writes
``rl_<method>_<env>.pl`` and ``.json`` there.  The sessions are
:mod:`relnav.rl.sessions`'; this module parses and prints.
"""
from __future__ import annotations

import json
from pathlib import Path

from relnav.errors import InputError
from relnav.files import write_atomic


#: ``--export`` choices (those of relnav.rl.sessions.EXPORTS, literal so that building the
#: parser imports no numpy; a test checks they agree).
EXPORTS = ("argmax", "actions", "calibrated")


def add_parser(subparsers) -> None:
    """Register the ``rl`` command on ``subparsers`` (e.g. those of ``relnav tr``)."""
    p = subparsers.add_parser("rl", help="reinforcement learning of a T-R program "
                                         "(migrating prototypes or a T-R net)",
                              description="Learn a T-R program by reinforcement: Nilsson's migrating "
                                          "prototypes, or a T-R net; prints success rates and the "
                                          "program.")
    p.add_argument("--method", choices=("prototypes", "trnet"), required=True,
                   help="migrating prototypes (botworld only) or a T-R net")
    p.add_argument("--env", choices=("botworld", "corner"), default="botworld",
                   help="simulated world: botworld (Nilsson's bar grabbing) or corner "
                        "(16 range sensors)")
    p.add_argument("--teacher", action="store_true", help="prime / start with the scripted teacher")
    p.add_argument("--runs", type=int, default=None,
                   help="learning runs (episodes; for prototypes those after the teacher) "
                        "(default: 100 for prototypes, the N3 protocol's for trnet)")
    p.add_argument("--prime-runs", type=int, default=5,
                   help="prototypes with --teacher: teacher runs per stage")
    p.add_argument("--teacher-runs", type=int, default=100,
                   help="trnet with --teacher: learning runs driven by the teacher")
    p.add_argument("--eval-runs", type=int, default=100,
                   help="held-out evaluation starts (corner: at most 20)")
    p.add_argument("--export", choices=EXPORTS, default=None,
                   help="trnet: the net's reading written as the T-R program: argmax (each rule's "
                        "strongest action), actions (the net's most frequent action where the "
                        "rule is first), calibrated (thresholds re-fitted to follow the net) "
                        "(default: calibrated on botworld; argmax on corner, the only one there)")
    p.add_argument("--seed", type=int, default=0, help="seed of the session")
    p.add_argument("--out", type=Path, default=None,
                   help="directory to write rl_<method>_<env>.pl and .json into (default: none)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_rl)


def _teacher_episodes(args) -> int:
    return args.teacher_runs if args.teacher else 0


def cmd_rl(args) -> int:
    """Run one learning session; returns the exit code."""
    from relnav import progress

    if args.runs is not None and args.runs < 0:
        raise InputError("--runs must be >= 0")
    if args.export is not None and args.method != "trnet":
        raise InputError("--export reads a T-R net: it needs --method trnet")
    progress.configure(quiet=args.quiet)
    if args.method == "prototypes":
        if args.env != "botworld":
            raise InputError("--method prototypes needs a goal region over the inputs; "
                             "only --env botworld has one (x1 = grabbing)")
        from relnav.rl.sessions import prototype_session
        from relnav.sim.botworld import Botworld

        result, program = prototype_session(Botworld(), seed=args.seed, teacher=args.teacher,
                                            prime_runs=args.prime_runs, episodes=args.runs,
                                            eval_runs=args.eval_runs)
    elif args.env == "botworld":
        from relnav.rl.sessions import trnet_botworld_session
        from relnav.sim.botworld import Botworld

        result, program = trnet_botworld_session(Botworld(), seed=args.seed,
                                                 teacher_episodes=_teacher_episodes(args),
                                                 episodes=args.runs, eval_runs=args.eval_runs,
                                                 export=args.export or "calibrated")
    else:
        if args.export not in (None, "argmax"):
            raise InputError(f"--export {args.export}: on the corner world only the argmax "
                             "reading is available (its continuous inputs give no finite set "
                             "of visited inputs to read the net's actions from)")
        from relnav.rl.sessions import trnet_corner_session
        from relnav.sim.corner import ACTIONS, BEAM_NAMES, CornerWorld, Teacher

        result, program = trnet_corner_session(CornerWorld(), Teacher(), ACTIONS, BEAM_NAMES,
                                               seed=args.seed,
                                               teacher_episodes=_teacher_episodes(args),
                                               episodes=args.runs, eval_runs=args.eval_runs)
    print(json.dumps({k: v for k, v in result.items() if k != "table"}, indent=1, default=float))
    if "table" in result:
        for row in result["table"]:
            pos = " ".join(f"{v:5.2f}" for v in row["position"])
            print(f"{row['name']:>3} {row['action']:>9} | {pos} | mass {row['mass']:4.0f} "
                  f"rank {row['rank']:6.2f}")
    print(program)
    if args.out is not None:
        args.out.mkdir(parents=True, exist_ok=True)
        stem = args.out / f"rl_{args.method}_{args.env}"
        write_atomic(stem.with_suffix(".pl"), program)
        write_atomic(stem.with_suffix(".json"), json.dumps(result, indent=1, default=float))
        print(f"wrote {stem}.pl and {stem}.json")
    return 0
