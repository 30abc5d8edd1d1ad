"""Botworld as a reinforcement-learning task with Nilsson's nine inputs (§VIII-D).

:func:`nilsson_features` computes x1..x9 from the percepts of a
:class:`relnav.sim.botworld.Botworld`, in the paper's reading of the turn
predicates: ``ccwg``/``cwg`` are true only if the bot *should* turn to face the
preparatory area (it does not face it yet), ``ccwb``/``cwb`` only if the heading
is outside the world's ``heading_tol`` of the bar's normal -- exactly the world's
own percepts, so an input vector of all zeros off the midline means "facing the
preparatory area: move".

x1 grabbing, x2 at_bar, x3 facing_bar, x4 on_midline, x5 in_prep_box,
x6 = ¬x4 ∧ ccwg, x7 = ¬x4 ∧ cwg, x8 = x4 ∧ ccwb, x9 = x4 ∧ cwb.
The goal region is x1 = 1.

:data:`IDEAL_RULES` is the bar-grabbing T-R program over these inputs that the
paper's "ideal" prototype table encodes; :func:`ideal_teacher` follows it and
:data:`PRIME_ORDER` are the backward priming stages (the goal's predecessor
first).
"""
from __future__ import annotations

import math

import numpy as np

from relnav.rl.prototypes import NILSSON_PROTOTYPES

FEATURE_NAMES = ("x1", "x2", "x3", "x4", "x5", "x6", "x7", "x8", "x9")

# (name, required feature values {index: value}, prototype) in T-R order below the goal.
IDEAL_RULES = (
    ("E", {1: 1, 2: 1}),    # at bar and facing it -> grab
    ("B", {2: 1}),          # facing the bar (its grab zone ahead) -> move
    ("C", {3: 1, 7: 1}),    # on midline, turn ccw to the normal
    ("D", {3: 1, 8: 1}),    # on midline, turn cw to the normal
    ("CC", {5: 1}),         # off midline, turn ccw to face the preparatory area
    ("DD", {6: 1}),         # off midline, turn cw to face it
    ("BB", {}),             # otherwise (off midline, facing it) -> move
)

# Paper's tables (§VIII-D): learned after priming + continued learning, and ideal.
PAPER_LEARNED = {
    "B": ([0, 0.006, 0.85, 0.84, 0.29, 0, 0.17, 0.08, 0.03], 33, 92),
    "C": ([0, 0, 0.01, 0.94, 0.33, 0, 0.05, 0.88, 0.06], 18, 63),
    "D": ([0, 0, 0.02, 0.83, 0.28, 0, 0.16, 0, 0.8], 18, 66),
    "BB": ([0, 0, 0, 0, 0.125, 0, 0, 0, 0], 2, 47),
    "CC": ([0, 0, 0.02, 0, 0, 1, 0, 0, 0], 3, 23),
    "DD": ([0, 0, 0.02, 0, 0, 0, 1, 0, 0], 3, 34),
    "E": ([0, 0.97, 0.82, 0.71, 0, 0, 0.29, 0.03, 0], 35, 99),
}
PAPER_IDEAL = {
    "B": [0, 0, 1, 1, 0.5, 0, 0, 0, 0],
    "C": [0, 0, 0, 1, 0.5, 0, 0, 1, 0],
    "D": [0, 0, 0, 1, 0.5, 0, 0, 0, 1],
    "BB": [0, 0, 0, 0, 0, 0, 0, 0, 0],
    "CC": [0, 0, 0, 0, 0, 1, 0, 0, 0],
    "DD": [0, 0, 0, 0, 0, 0, 1, 0, 0],
    "E": [0, 1, 1, 1, 0, 0, 0, 0, 0],
}
PROTO_ACTION = dict(NILSSON_PROTOTYPES)


def features_from_percepts(p: dict) -> np.ndarray:
    """x1..x9 of §VIII-D from a Botworld percept dict, ``float64[9]``."""
    x4 = p["on_midline"]
    return np.array([p["grabbing"], p["at_bar"], p["facing_bar"], x4, p["in_prep_box"],
                     (not x4) and p["ccwg"], (not x4) and p["cwg"],
                     x4 and p["ccwb"], x4 and p["cwb"]], dtype=float)


def nilsson_features(world, info: dict | None = None) -> np.ndarray:
    """x1..x9 of §VIII-D for ``world`` (see the module docstring), ``float64[9]``.

    ``info`` may be the dict the world's last ``step``/``reset`` returned: its
    ``features`` (Botworld's x1..x9 of the same percepts, the same formula) or else
    its ``percepts`` are then reused instead of recomputed.
    """
    if info is not None:
        f = info.get("features")
        if f is not None:
            return f
        p = info.get("percepts")
        if p is not None:
            return features_from_percepts(p)
    return features_from_percepts(world.percepts())


nilsson_features.uses_info = True


def goal(x: np.ndarray) -> bool:
    """The goal region: x1 (grabbing) = 1."""
    return bool(x[0] >= 0.5)


def ideal_rule(x: np.ndarray) -> int:
    """Index into :data:`IDEAL_RULES` of the highest true rule at ``x``."""
    for i, (_, req) in enumerate(IDEAL_RULES):
        if all(x[k] == v for k, v in req.items()):
            return i
    return len(IDEAL_RULES) - 1


def ideal_teacher(world, x: np.ndarray) -> str:
    """The teacher's choice at ``x``: the prototype of the highest true ideal rule."""
    return IDEAL_RULES[ideal_rule(x)][0]


def ideal_policy(x: np.ndarray) -> str:
    """The action of the ideal T-R program at ``x``."""
    return PROTO_ACTION[ideal_teacher(None, x)]


def sample_pose_for_rule(world, rule: int, rng: np.random.Generator, *,
                         max_tries: int = 20000) -> tuple[float, float, float]:
    """A random pose (near the bar's midline region) whose highest true ideal rule is ``rule``.

    Rejection sampling over the world's start box (widened to the grab point);
    raises ``RuntimeError`` if none is found in ``max_tries``.
    """
    c = world.config
    for _ in range(max_tries):
        if rule <= 3 and rng.random() < 0.8:   # midline rules: sample close to the midline
            x = rng.uniform(-c.midline_tol, c.midline_tol)
            y = rng.uniform(c.start_y[0], -c.grab_dist + c.at_bar_depth)
        else:
            x = rng.uniform(*c.start_x)
            y = rng.uniform(c.start_y[0], -c.grab_dist + c.at_bar_depth)
        if rule <= 2 and rng.random() < 0.7:   # facing-bar rules need the exact heading
            h = math.pi / 2 + rng.uniform(-c.heading_tol, c.heading_tol)
        else:
            h = rng.uniform(-math.pi, math.pi)
        if rule == 0 and rng.random() < 0.9:
            y = -c.grab_dist + rng.uniform(-c.at_bar_depth, c.at_bar_depth)
        world.reset(options={"pose": (x, y, h)})
        if ideal_rule(nilsson_features(world)) == rule:
            return (x, y, h)
    raise RuntimeError(f"no pose found for ideal rule {rule} in {max_tries} tries")


PRIME_ORDER = ("E", "B", "C", "D", "BB", "CC", "DD")


def prime_backwards(world, learner, rng: np.random.Generator, runs_per_stage: int = 5, *,
                    order=PRIME_ORDER, max_steps: int = 1000) -> list[dict]:
    """Teacher priming of §VIII-D, backwards from the goal.

    For each prototype in ``order`` the bot is placed ``runs_per_stage`` times at a
    random pose where that prototype's ideal rule is the highest true one, and the
    teacher (:func:`ideal_teacher`) selects prototypes until the grab.
    """
    from relnav.rl.episodes import run_learning_episode
    names = [r for r, _ in IDEAL_RULES]
    log = []
    for stage in order:
        for _ in range(runs_per_stage):
            pose = sample_pose_for_rule(world, names.index(stage), rng)
            res = run_learning_episode(world, learner, features=nilsson_features, goal=goal,
                                       options={"pose": pose}, teacher=ideal_teacher,
                                       max_steps=max_steps)
            log.append({"stage": stage, "success": res.success, "steps": res.steps})
    return log


#: All 512 binary input vectors x1..x9 (row ``b`` has bit ``j`` of ``b`` as x_{j+1}).
BINARY_INPUTS = np.array([[(b >> j) & 1 for j in range(9)] for b in range(512)], dtype=float)


def policy_table(policy) -> tuple:
    """``policy``'s action on each of the 512 binary inputs (which is all it can see)."""
    return tuple(policy(x) for x in BINARY_INPUTS)


class GreedyEvaluator:
    """Success rate of a policy over the nine inputs on fixed seeded Botworld starts.

    Calling it with a policy runs :func:`relnav.rl.episodes.success_rate`; the
    result is memoised per :func:`policy_table` -- exact, because the inputs are
    binary, so two policies with the same table behave identically from every
    start.  (During learning the table often stays the same for many episodes.)
    ``calls`` / ``runs`` count evaluations asked for / actually simulated.
    """

    def __init__(self, world, seeds, max_steps: int = 1000):
        self.world = world
        self.seeds = [int(s) for s in seeds]
        self.max_steps = max_steps
        self._memo: dict = {}
        self.calls = self.runs = 0

    def __call__(self, policy) -> tuple[float, float]:
        from relnav.rl.episodes import success_rate
        self.calls += 1
        table = policy_table(policy)
        if table not in self._memo:
            self.runs += 1
            act = dict(zip((x.tobytes() for x in BINARY_INPUTS), table))
            self._memo[table] = success_rate(self.world, lambda x: act[x.tobytes()],
                                             self.seeds, features=nilsson_features, goal=goal,
                                             max_steps=self.max_steps, memo=False)
        return self._memo[table]
