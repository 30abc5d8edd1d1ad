"""``relnav tr rl``: reinforcement learning of T-R programs from the command line.

``relnav tr rl --method prototypes|trnet --world botworld|corner [--teacher]
[--episodes N] [--seed S] [--out DIR]``

* ``prototypes`` (Botworld only: the method needs a goal region over the inputs):
  Nilsson's seven prototypes; with ``--teacher`` primed backwards from the goal
  (``--prime-runs`` per stage), then ``--episodes`` runs without the teacher.
* ``trnet``: a T-R net Q-learned for ``--episodes`` episodes; with ``--teacher``
  the first ``--teacher-episodes`` are driven by the scripted teacher.

Prints the success rates and the learned T-R program; with ``--out`` writes
``rl_<method>_<world>.pl`` and ``.json`` there.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from relnav.errors import InputError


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


def _eval_seeds(seed: int, n: int) -> list[int]:
    return [2_000_000 + seed * 1000 + i for i in range(n)]


def cmd_rl(args) -> int:
    """Run one learning session; returns the exit code."""
    if args.episodes is not None and args.episodes < 0:
        raise InputError("--episodes must be >= 0")
    if args.method == "prototypes":
        if args.world != "botworld":
            raise InputError("--method prototypes needs a goal region over the inputs; "
                             "only --world botworld has one (x1 = grabbing)")
        result, program = _prototypes(args)
    else:
        result, program = _trnet(args)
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
        stem.with_suffix(".pl").write_text(program)
        stem.with_suffix(".json").write_text(json.dumps(result, indent=1, default=float))
        print(f"wrote {stem}.pl and {stem}.json")
    return 0


def _prototypes(args):
    from relnav.rl import botworld_rl as br
    from relnav.rl.episodes import run_learning_episode, success_rate
    from relnav.rl.export import program_text, prototype_rules
    from relnav.rl.prototypes import PrototypeLearner
    from relnav.sim.botworld import Botworld

    world = Botworld()
    rng = np.random.default_rng([args.seed, 1])
    ln = PrototypeLearner.nilsson(decay=0.1, random_duration=(1, 40),
                                  seed=int(rng.integers(2**31))).reset_learning()
    seeds = _eval_seeds(args.seed, args.eval)

    def rate():
        return success_rate(world, ln.select, seeds, features=br.nilsson_features,
                            goal=br.goal)[0]
    out = {"method": "prototypes", "world": "botworld", "seed": args.seed,
           "success_before": rate()}
    if args.teacher:
        br.prime_backwards(world, ln, rng, args.prime_runs)
        out["success_primed"] = rate()
    episodes = 100 if args.episodes is None else args.episodes
    online = sum(run_learning_episode(world, ln, features=br.nilsson_features, goal=br.goal,
                                      seed=int(rng.integers(2**31))).success
                 for _ in range(episodes))
    out.update(episodes=episodes, online_success=online / max(episodes, 1),
               success_final=rate(), table=ln.table())
    program = program_text("rl_prototypes", prototype_rules(ln, digits=6), br.FEATURE_NAMES,
                           goal=("x1", 0.5), binary=True, action_kinds={"grab": "ballistic"},
                           comment=f"relnav tr rl --method prototypes, seed {args.seed}")
    return out, program


def _trnet(args):
    from relnav.experiments import n3
    from relnav.rl.export import program_text, rules_policy
    from relnav.rl.qlearning import run_q_episode, train_trnet
    from relnav.rl.trnet import TRNet

    teach = args.teacher_episodes if args.teacher else 0
    if args.world == "botworld":
        from relnav.rl import botworld_rl as br
        from relnav.sim.botworld import Botworld
        world, P = Botworld(), dict(n3.BOT_PROTOCOL)
        if args.episodes is not None:
            P["episodes"] = args.episodes
            P["backward"] = min(P["backward"], int(0.6 * args.episodes))
        net = TRNet(9, n3.BOT_ACTIONS, seed=args.seed, **n3.TRNET_BOT).reset_learning()
        seeds = _eval_seeds(args.seed, args.eval)
        greedy = br.GreedyEvaluator(world, seeds)

        def evaluate(n):
            return greedy(n.select)[0]
        curve = train_trnet(world, net, P["episodes"], features=br.nilsson_features,
                            goal=br.goal, start=n3._bot_start_fn(world, P),
                            teacher=lambda w, x: br.ideal_policy(x), teacher_episodes=teach,
                            replay=P["replay"], evaluate=evaluate, eval_every=P["eval_every"],
                            max_steps=P["max_steps"], tick_discount=P["tick_discount"])
        rules = net.extract_rules(inputs=n3._visited_inputs(world, net.select, seeds))
        extracted = greedy(rules_policy(rules))[0]
        program = program_text("rl_trnet", rules, br.FEATURE_NAMES,
                               goal=("x1", 0.5), binary=True, action_kinds={"grab": "ballistic"},
                               comment=f"relnav tr rl --method trnet, seed {args.seed}")
    else:
        extracted = None
        from relnav.sim.corner import ACTIONS, BEAM_NAMES, CornerWorld, Teacher
        world, P = CornerWorld(), dict(n3.CORNER_PROTOCOL)
        if args.episodes is not None:
            P["episodes"] = args.episodes
        rmax = world.config.range_max
        net = TRNet(16, ACTIONS, seed=args.seed, **n3.TRNET_CORNER).reset_learning()
        drv = Teacher()
        seeds = _eval_seeds(args.seed, min(args.eval, 20))

        def feat(w):
            return w.reading() / rmax

        def start(ep, rng):
            drv.reset()
            return int(rng.integers(2**31)), None

        def evaluate(n):
            return sum(run_q_episode(world, n, features=feat, goal=None, seed=s, learn=False,
                                     binary=False, max_steps=P["max_steps"],
                                     max_segment=P["max_segment"]).success
                       for s in seeds) / len(seeds)
        curve = train_trnet(world, net, P["episodes"], features=feat, goal=None, start=start,
                            teacher=lambda w, x: drv(w), teacher_episodes=teach,
                            replay=P["replay"], evaluate=evaluate, eval_every=P["eval_every"],
                            binary=False, max_steps=P["max_steps"],
                            max_segment=P["max_segment"], tick_discount=P["tick_discount"])
        program = program_text("rl_trnet_corner", net.extract_rules(digits=3), BEAM_NAMES,
                               comment=f"relnav tr rl --method trnet --world corner, "
                                       f"seed {args.seed}; inputs are ranges / range_max")
    out = {"method": "trnet", "world": args.world, "seed": args.seed,
           "teacher_episodes": teach, "episodes": P["episodes"], "curve": curve,
           "success_final": curve[-1]["success"] if curve else None,
           "extracted_program_success": extracted}
    return out, program
