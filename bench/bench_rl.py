"""Benchmark: RL of T-R programs on Botworld and the corner world.

``python bench/bench_rl.py [--episodes N]`` prints, for each workload, episodes/s,
world ticks/s and the cost per tick relative to a bare ``Botworld.step`` measured
in the same process (so the ratios, not the absolute figures, are comparable
across machines and loads):

(a) bare world steps (the baseline), (b) a primed prototype learner's learning runs,
(c) its greedy policy, evaluated plainly and with the exact shortcuts of
:func:`relnav.rl.episodes.success_rate` (memoised policy, stop at a fixed point) and
of :class:`relnav.rl.botworld_rl.GreedyEvaluator` (memo per policy table),
(d) T-R net Q-learning episodes, (e) T-R net episodes on the corner world.
"""
from __future__ import annotations

import argparse
import time

import numpy as np


def _timed(fn):
    t = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--episodes", type=int, default=50)
    args = ap.parse_args(argv)
    from relnav.rl import botworld_rl as br
    from relnav.rl.episodes import run_learning_episode, success_rate
    from relnav.rl.prototypes import PrototypeLearner
    from relnav.rl.qlearning import run_q_episode
    from relnav.rl.trnet import TRNet
    from relnav.sim.botworld import Botworld

    n = args.episodes
    w = Botworld()
    rows = []                                  # (name, episodes, ticks, seconds)

    def bare():
        w.reset(seed=0)
        for _ in range(20000):
            w.step("turn_ccw")
        return 20000
    ticks, dt = _timed(bare)
    base = dt / ticks
    rows.append(("botworld bare step (baseline)", 0, ticks, dt))

    ln = PrototypeLearner.nilsson(decay=0.1, random_duration=(1, 40), seed=0).reset_learning()
    br.prime_backwards(w, ln, np.random.default_rng(0), 5)
    ticks, dt = _timed(lambda: sum(run_learning_episode(
        w, ln, features=br.nilsson_features, goal=br.goal, seed=i).steps for i in range(n)))
    rows.append(("prototypes, learning runs", n, ticks, dt))

    seeds = range(10_000, 10_000 + n)
    never = (lambda x: "move")                 # fails every run: worst case for evaluation
    for name, pol in (("primed greedy", ln.select), ("always-move (all fail)", never)):
        (plain, _), dt0 = _timed(lambda: success_rate(
            w, pol, seeds, features=br.nilsson_features, goal=br.goal, memo=False,
            stop_when_stuck=False))
        (fast, _), dt1 = _timed(lambda: success_rate(
            w, pol, seeds, features=br.nilsson_features, goal=br.goal))
        assert plain == fast, (plain, fast)
        ev = br.GreedyEvaluator(w, seeds)
        ev(pol)
        _, dt2 = _timed(lambda: [ev(pol) for _ in range(5)])
        print(f"evaluation of {name} on {n} starts: plain {dt0:.2f} s, memo+stuck {dt1:.2f} s "
              f"(x{dt0 / max(dt1, 1e-9):.1f}), repeated with an unchanged table "
              f"{dt2 / 5 * 1000:.1f} ms (x{dt0 / max(dt2 / 5, 1e-9):.0f}); success {fast:.2f}")

    net = TRNet(9, ("move", "turn_ccw", "turn_cw", "grab"), seed=0, epsilon=0.2).reset_learning()
    ticks, dt = _timed(lambda: sum(run_q_episode(
        w, net, features=br.nilsson_features, goal=br.goal, seed=i, max_steps=600,
        tick_discount=0.99).steps for i in range(n)))
    rows.append(("T-R net Q-learning episodes (600 ticks max)", n, ticks, dt))

    from relnav.sim.corner import ACTIONS, CornerWorld
    cw = CornerWorld()
    cnet = TRNet(16, ACTIONS, seed=0).reset_learning()
    m = max(3, n // 10)
    ticks, dt = _timed(lambda: sum(run_q_episode(
        cw, cnet, features=lambda c: c.reading() / 2.0, goal=None, seed=i, binary=False,
        max_steps=600, max_segment=15).steps for i in range(m)))
    rows.append(("corner: T-R net episodes (600 ticks max)", m, ticks, dt))

    width = max(len(r[0]) for r in rows)
    print(f"\n{'workload':<{width}}  episodes/s   ticks/s  cost/tick vs bare Botworld step")
    for name, eps, ticks, dt in rows:
        eps_s = f"{eps / dt:10.1f}" if eps else f"{'-':>10}"
        print(f"{name:<{width}}  {eps_s}  {ticks / dt:9.0f}  x{dt / ticks / base:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
