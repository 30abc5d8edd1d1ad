"""The T-R net learning protocol of N3 (Nilsson §VIII-B/C), shared by the experiment
(:mod:`relnav.experiments.n3_trnet`) and ``relnav tr rl --method trnet``.

:data:`TRNET_BOT` / :data:`TRNET_CORNER` are the :class:`~relnav.rl.trnet.TRNet`
hyper-parameters on Botworld's nine inputs and on the corner world's sixteen
ranges; :data:`BOT_PROTOCOL` / :data:`CORNER_PROTOCOL` the training settings of
:func:`~relnav.rl.qlearning.train_trnet` (``episodes``, ``backward`` curriculum
length, ``replay``, ``max_steps``, ``eval_every``, ``eval_runs``,
``tick_discount``, and on the corner world ``max_segment``).
"""
from __future__ import annotations

import numpy as np

from relnav.rl import botworld_rl as br
from relnav.rl.episodes import success_rate
from relnav.rl.qlearning import run_q_episode, train_trnet

BOT_ACTIONS = ("move", "turn_ccw", "turn_cw", "grab")
TRNET_BOT = dict(n_conditions=8, and_gain=10.0, cond_gain=4.0, lr=0.1, gamma=0.9, epsilon=0.2,
                 init_scale=0.1, init_bias=-0.5)
TRNET_CORNER = dict(n_conditions=8, and_gain=10.0, cond_gain=4.0, lr=0.1, gamma=0.9,
                    epsilon=0.1, init_scale=0.1, init_bias=-0.5)
BOT_PROTOCOL = dict(episodes=1000, backward=600, replay=200, max_steps=600, eval_every=50,
                    eval_runs=50, tick_discount=0.99)
CORNER_PROTOCOL = dict(episodes=150, replay=200, max_steps=600, max_segment=15, eval_every=25,
                       eval_runs=10, tick_discount=0.99)


def bot_start_fn(world, protocol):
    """The ``start(episode, rng)`` of Botworld training: for the first ``protocol["backward"]``
    episodes a pose where one of the ideal rules fires, the goal's predecessors first (a
    backward curriculum), then the world's seeded random starts."""
    order = [[r for r, _ in br.IDEAL_RULES].index(s) for s in br.PRIME_ORDER]

    def start(ep, rng):
        if ep < protocol["backward"]:     # backward curriculum: start near the goal first
            k = min(ep * len(order) // protocol["backward"], len(order) - 1)
            rule = order[int(rng.integers(k + 1))]
            return None, {"pose": br.sample_pose_for_rule(world, rule, rng)}
        return int(rng.integers(2**31)), None
    return start


def visited_inputs(world, policy, seeds) -> list[np.ndarray]:
    """The distinct inputs at which ``policy`` acts during Botworld runs from ``seeds``."""
    seen: dict = {}

    def recording(x):
        seen.setdefault(x.tobytes(), np.array(x))
        return policy(x)
    success_rate(world, recording, seeds, features=br.nilsson_features, goal=br.goal,
                 max_steps=1000)
    return list(seen.values())


def train_on_botworld(world, net, protocol: dict, greedy, teacher_episodes: int) -> list[dict]:
    """Q-learn ``net`` on Botworld's nine inputs by ``protocol`` (starts of
    :func:`bot_start_fn`; the ideal teacher drives the first ``teacher_episodes``),
    evaluated by ``greedy`` (a :class:`~relnav.rl.botworld_rl.GreedyEvaluator`); the curve."""
    def evaluate(n):
        return greedy(n.select)[0]
    return train_trnet(world, net, protocol["episodes"], features=br.nilsson_features,
                       goal=br.goal, start=bot_start_fn(world, protocol),
                       teacher=lambda w, x: br.ideal_policy(x), teacher_episodes=teacher_episodes,
                       replay=protocol["replay"], evaluate=evaluate,
                       eval_every=protocol["eval_every"], max_steps=protocol["max_steps"],
                       tick_discount=protocol["tick_discount"])


def train_on_corner(world, net, protocol: dict, teacher, eval_seeds, teacher_episodes: int
                    ) -> list[dict]:
    """Q-learn ``net`` on the corner world's ranges / ``range_max`` by ``protocol``
    (``teacher(world)``, reset at every start, drives the first ``teacher_episodes``),
    evaluated by the success rate from ``eval_seeds``; the curve."""
    rmax = world.config.range_max

    def feat(w):
        return w.reading() / rmax

    def start(ep, rng):
        teacher.reset()
        return int(rng.integers(2**31)), None

    def evaluate(n):
        ok = sum(run_q_episode(world, n, features=feat, goal=None, seed=s, learn=False,
                               binary=False, max_steps=protocol["max_steps"],
                               max_segment=protocol["max_segment"]).success for s in eval_seeds)
        return ok / len(eval_seeds)
    return train_trnet(world, net, protocol["episodes"], features=feat, goal=None, start=start,
                       teacher=lambda w, x: teacher(w), teacher_episodes=teacher_episodes,
                       replay=protocol["replay"], evaluate=evaluate,
                       eval_every=protocol["eval_every"], binary=False,
                       max_steps=protocol["max_steps"], max_segment=protocol["max_segment"],
                       tick_discount=protocol["tick_discount"])
