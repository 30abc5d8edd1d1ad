"""Benchmark: RL episodes per second on Botworld (prototypes, T-R net) and the corner world.

``python bench/bench_rl.py [--episodes N]`` prints episodes/s and world ticks/s of
(a) a primed prototype learner (learning runs), (b) its greedy policy, (c) T-R net
Q-learning episodes, (d) T-R net episodes on the corner world, (e) bare world steps.
"""
from __future__ import annotations

import argparse
import time

import numpy as np


def _rate(fn, n):
    t = time.perf_counter()
    steps = sum(fn(i) for i in range(n))
    dt = time.perf_counter() - t
    return n / dt, steps / dt


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--episodes", type=int, default=50)
    args = ap.parse_args(argv)
    from relnav.rl import botworld_rl as br
    from relnav.rl.episodes import run_learning_episode, run_policy_episode
    from relnav.rl.prototypes import PrototypeLearner
    from relnav.rl.qlearning import run_q_episode
    from relnav.rl.trnet import TRNet
    from relnav.sim.botworld import Botworld

    w = Botworld()
    rows = []
    rows.append(("botworld bare step (move)", *_rate(lambda i: (w.step("move"), 1)[1], 20000)))
    ln = PrototypeLearner.nilsson(seed=0).reset_learning()
    br.prime_backwards(w, ln, np.random.default_rng(0), 5)
    rows.append(("prototypes, learning runs", *_rate(
        lambda i: run_learning_episode(w, ln, features=br.nilsson_features, goal=br.goal,
                                       seed=i).steps, args.episodes)))
    rows.append(("prototypes, greedy policy", *_rate(
        lambda i: run_policy_episode(w, ln.select, features=br.nilsson_features, goal=br.goal,
                                     seed=i).steps, args.episodes)))
    net = TRNet(9, ("move", "turn_ccw", "turn_cw", "grab"), seed=0).reset_learning()
    rows.append(("T-R net Q-learning episodes (600 ticks max)", *_rate(
        lambda i: run_q_episode(w, net, features=br.nilsson_features, goal=br.goal, seed=i,
                                max_steps=600, tick_discount=0.99).steps, args.episodes)))
    from relnav.sim.corner import ACTIONS, CornerWorld
    cw = CornerWorld()
    cnet = TRNet(16, ACTIONS, seed=0).reset_learning()
    rows.append(("corner: T-R net episodes (600 ticks max)", *_rate(
        lambda i: run_q_episode(cw, cnet, features=lambda c: c.reading() / 2.0, goal=None,
                                seed=i, binary=False, max_steps=600, max_segment=15).steps,
        max(5, args.episodes // 5))))
    width = max(len(r[0]) for r in rows)
    print(f"{'benchmark':<{width}}  episodes/s   ticks/s")
    for name, eps, ticks in rows:
        print(f"{name:<{width}}  {eps:10.1f}  {ticks:9.0f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
