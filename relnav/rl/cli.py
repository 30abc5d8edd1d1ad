"""``relnav tr rl``: reinforcement learning of T-R programs from the command line.

``relnav tr rl --method prototypes|trnet --world botworld|corner [--teacher]
[--episodes N] [--seed S] [--out DIR]``

* ``prototypes`` (Botworld only: the method needs a goal region over the inputs):
  Nilsson's seven prototypes; with ``--teacher`` primed backwards from the goal
  (``--prime-runs`` per stage), then ``--episodes`` runs without the teacher.
* ``trnet``: a T-R net Q-learned for ``--episodes`` episodes; with ``--teacher``
  the first ``--teacher-episodes`` are driven by the scripted teacher.

Prints the success rates and the learned T-R program; with ``--out`` writes
``rl_<method>_<world>.pl`` and ``.json`` there.  The sessions are
:mod:`relnav.rl.sessions`'; this module parses and prints.
"""
from __future__ import annotations

import json
from pathlib import Path

from relnav.errors import InputError
from relnav.files import write_atomic


def add_parser(subparsers) -> None:
    """Register the ``rl`` command on ``subparsers`` (e.g. those of ``relnav tr``)."""
    p = subparsers.add_parser("rl", help="reinforcement learning of a T-R program "
                                         "(migrating prototypes or a T-R net)")
    p.add_argument("--method", choices=("prototypes", "trnet"), required=True)
    p.add_argument("--world", choices=("botworld", "corner"), default="botworld")
    p.add_argument("--teacher", action="store_true", help="prime / start with a teacher")
    p.add_argument("--episodes", type=int, default=None,
                   help="learning episodes (without the teacher for prototypes)")
    p.add_argument("--prime-runs", type=int, default=5, help="prototypes: teacher runs per stage")
    p.add_argument("--teacher-episodes", type=int, default=100,
                   help="trnet: teacher-driven episodes when --teacher")
    p.add_argument("--eval", type=int, default=100, help="held-out evaluation starts")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", type=Path, default=None)
    p.set_defaults(func=cmd_rl)


def _teacher_episodes(args) -> int:
    return args.teacher_episodes if args.teacher else 0


def cmd_rl(args) -> int:
    """Run one learning session; returns the exit code."""
    if args.episodes is not None and args.episodes < 0:
        raise InputError("--episodes must be >= 0")
    if args.method == "prototypes":
        if args.world != "botworld":
            raise InputError("--method prototypes needs a goal region over the inputs; "
                             "only --world botworld has one (x1 = grabbing)")
        from relnav.rl.sessions import prototype_session
        from relnav.sim.botworld import Botworld

        result, program = prototype_session(Botworld(), seed=args.seed, teacher=args.teacher,
                                            prime_runs=args.prime_runs, episodes=args.episodes,
                                            eval_runs=args.eval)
    elif args.world == "botworld":
        from relnav.rl.sessions import trnet_botworld_session
        from relnav.sim.botworld import Botworld

        result, program = trnet_botworld_session(Botworld(), seed=args.seed,
                                                 teacher_episodes=_teacher_episodes(args),
                                                 episodes=args.episodes, eval_runs=args.eval)
    else:
        from relnav.rl.sessions import trnet_corner_session
        from relnav.sim.corner import ACTIONS, BEAM_NAMES, CornerWorld, Teacher

        result, program = trnet_corner_session(CornerWorld(), Teacher(), ACTIONS, BEAM_NAMES,
                                               seed=args.seed,
                                               teacher_episodes=_teacher_episodes(args),
                                               episodes=args.episodes, eval_runs=args.eval)
    print(json.dumps({k: v for k, v in result.items() if k != "table"}, indent=1, default=float))
    if "table" in result:
        for row in result["table"]:
            pos = " ".join(f"{v:5.2f}" for v in row["position"])
            print(f"{row['name']:>3} {row['action']:>9} | {pos} | mass {row['mass']:4.0f} "
                  f"rank {row['rank']:6.2f}")
    print(program)
    if args.out is not None:
        args.out.mkdir(parents=True, exist_ok=True)
        stem = args.out / f"rl_{args.method}_{args.world}"
        write_atomic(stem.with_suffix(".pl"), program)
        write_atomic(stem.with_suffix(".json"), json.dumps(result, indent=1, default=float))
        print(f"wrote {stem}.pl and {stem}.json")
    return 0
