"""Durative Q-learning episodes for a :class:`~relnav.rl.trnet.TRNet` (§VIII-A/C).

An episode is a sequence of *segments*: at the segment's first input ``x`` an
action ``a`` is chosen (epsilon-greedy from the net, or the teacher's choice) and
run, tick by tick, until

* the goal is reached (TD target ``goal_reward``, terminal) -- ``goal(x)`` on the
  inputs, or, with ``goal=None``, the world's ``terminated`` flag,
* the input vector changes (``binary=True``) or the net's active rule changes,
  or the teacher's choice changes (teacher episodes), or ``max_segment`` ticks
  pass -- then ``x --a--> y`` is one TD(0) transition with reward ``step_reward``.

Q-learning is off-policy, so teacher-driven episodes train the greedy policy too.
World protocol as in :mod:`relnav.rl.episodes`.
"""
from __future__ import annotations

from typing import Callable

import numpy as np

from relnav import progress
from relnav.rl.episodes import EpisodeResult, observe
from relnav.rl.trnet import EpsilonGreedy, TRNet


def run_q_episode(world, net: TRNet, *, features: Callable, goal: Callable | None,
                  seed: int | None = None, options: dict | None = None,
                  teacher: Callable | None = None, learn: bool = True, binary: bool = True,
                  max_steps: int = 1000, max_segment: int = 200,
                  step_reward: float = 0.0, goal_reward: float = 1.0,
                  tick_discount: float | None = None,
                  buffer: "ReplayBuffer | None" = None) -> EpisodeResult:
    """One (learning) episode; ``teacher(world, x) -> action name`` drives it if given.

    With ``tick_discount`` the discount of a segment of ``tau`` ticks is
    ``tick_discount ** tau`` (SMDP Q-learning), else the net's ``gamma``.  Every
    TD transition is also stored in ``buffer`` if given.
    """
    def update(x, a, r, y=None, terminal=False, discount=None):
        net.td_update(x, a, r, y, terminal, discount)
        if buffer is not None:
            buffer.add(x, a, r, y, terminal, discount)

    _, info = world.reset(seed=seed, options=options)
    x = observe(features, world, info)
    if goal is not None and goal(x):
        return EpisodeResult(True, 0)

    def choose(x):
        if teacher is not None:
            return net.actions.index(teacher(world, x))
        return net.act(x) if learn else int(np.argmax(net.q(x)))

    a = choose(x)
    seg_x, seg_rule, tau = x, net.active_rule(x), 0
    res = EpisodeResult(False, 0, 1)
    while res.steps < max_steps:
        _, _, terminated, truncated, info = world.step(net.actions[a])
        res.steps += 1
        if not info.get("action_done", True):
            continue
        y = observe(features, world, info)
        tau += 1
        if (goal(y) if goal is not None else terminated):
            if learn:
                update(seg_x, a, goal_reward, terminal=True)
            res.success = True
            return res
        # the net does not change within a segment, so an unchanged input keeps its rule
        same_x = bool((y == seg_x).all())         # np.array_equal, without its overhead
        ended = (tau >= max_segment or (binary and not same_x)
                 or (not same_x and net.active_rule(y) != seg_rule)
                 or (teacher is not None and net.actions.index(teacher(world, y)) != a))
        if ended:
            if learn:
                update(seg_x, a, step_reward, y,
                              discount=None if tick_discount is None else tick_discount ** tau)
            a = choose(y)
            seg_x, seg_rule, tau = y, net.active_rule(y), 0
            res.decisions += 1
        if truncated:
            break
    return res


class ReplayBuffer:
    """A bounded store of TD transitions ``(x, a, r, y, terminal)`` (Lin 1992's replay)."""

    def __init__(self, capacity: int = 5000):
        self.capacity = capacity
        self.items: list = []
        self._next = 0

    def add(self, x, a, r, y, terminal, discount=None) -> None:
        item = (np.array(x, dtype=float), int(a), float(r),
                None if y is None else np.array(y, dtype=float), bool(terminal), discount)
        if len(self.items) < self.capacity:
            self.items.append(item)
        else:
            self.items[self._next] = item
        self._next = (self._next + 1) % self.capacity

    def replay(self, net: TRNet, n: int, rng: np.random.Generator) -> float:
        """``n`` TD(0) updates on transitions drawn uniformly; mean |TD error|."""
        if not self.items or n <= 0:
            return 0.0
        err = 0.0
        for i in rng.integers(len(self.items), size=n):
            x, a, r, y, term, disc = self.items[i]
            err += abs(net.td_update(x, a, r, y, term, disc))
        return err / n


def train_trnet(world, net: TRNet, episodes: int, *, features: Callable, goal: Callable | None,
                start: Callable, teacher: Callable | None = None, teacher_episodes: int = 0,
                replay: int = 0, replay_capacity: int = 5000, evaluate: Callable | None = None,
                eval_every: int = 50, binary: bool = True, max_steps: int = 1000,
                max_segment: int = 200, step_reward: float = 0.0,
                goal_reward: float = 1.0, tick_discount: float | None = None) -> list[dict]:
    """Q-learn ``net`` for ``episodes`` episodes; returns the learning curve.

    ``start(episode, rng) -> (seed, options)`` places the robot; the first
    ``teacher_episodes`` episodes are driven by ``teacher``.  With ``replay > 0``
    every TD transition is also stored and ``replay`` extra updates from the
    buffer follow each episode.  ``evaluate(net) -> float`` is called every
    ``eval_every`` episodes (and before the first).
    """
    net._ensure()
    rng = np.random.default_rng(net.rng_.integers(2**63))
    buf = ReplayBuffer(replay_capacity) if replay > 0 else None
    curve = []
    ok = 0
    if evaluate is not None:
        curve.append({"episodes": 0, "success": evaluate(net), "online": None})
    for ep in progress.track(range(episodes), desc="learning", unit="episode"):
        seed, options = start(ep, rng)
        res = run_q_episode(world, net, features=features, goal=goal, seed=seed,
                            options=options,
                            teacher=teacher if ep < teacher_episodes else None,
                            binary=binary, max_steps=max_steps, max_segment=max_segment,
                            step_reward=step_reward, goal_reward=goal_reward,
                            tick_discount=tick_discount, buffer=buf)
        ok += res.success
        if buf is not None:
            buf.replay(net, replay, rng)
        if evaluate is not None and (ep + 1) % eval_every == 0:
            curve.append({"episodes": ep + 1, "success": evaluate(net),
                          "online": ok / eval_every})
            ok = 0
    return curve


class TabularQ(EpsilonGreedy):
    """Tabular Q-learning over exact input vectors: the calibration baseline for T-R nets.

    Same interface as :class:`~relnav.rl.trnet.TRNet` for the episode drivers;
    ``Q(x, a)`` is a table entry (initially 0), ``td_update`` moves it ``lr`` of
    the way to the TD(0) target; ``active_rule`` is constant (segments end on
    input changes).
    """

    def __init__(self, actions, *, lr: float = 0.5, gamma: float = 0.9, epsilon: float = 0.1,
                 seed: int | None = None):
        self.actions = tuple(actions)
        self.lr, self.gamma, self.epsilon, self.seed = lr, gamma, epsilon, seed

    def reset_learning(self) -> "TabularQ":
        self.rng_ = np.random.default_rng(self.seed)
        self.table_: dict = {}
        return self

    def _ensure(self):
        if not hasattr(self, "table_"):
            self.reset_learning()

    def q(self, x) -> np.ndarray:
        self._ensure()
        return self.table_.get(tuple(np.asarray(x, dtype=float)), np.zeros(len(self.actions)))

    def active_rule(self, x) -> int:
        return 0

    def td_update(self, x, a, reward, y=None, terminal=False, discount=None) -> float:
        self._ensure()
        a = self.actions.index(a) if isinstance(a, str) else int(a)
        key = tuple(np.asarray(x, dtype=float))
        row = self.table_.setdefault(key, np.zeros(len(self.actions)))
        g = self.gamma if discount is None else discount
        target = reward if terminal else reward + g * float(np.max(self.q(y)))
        delta = target - row[a]
        row[a] += self.lr * delta
        return delta
