"""Botworld as a reinforcement-learning task with Nilsson's nine inputs (§VIII-D).

:func:`nilsson_features` computes x1..x9 from a :class:`relnav.sim.botworld.Botworld`
with the paper's reading of the turn predicates: ``ccwg``/``cwg`` are true only if
the bot *should* turn to face the preparatory area, i.e. it is not already facing
it (the world's ``facing_midline`` percept), and ``ccwb``/``cwb`` are true only if
the heading is outside the world's ``heading_tol`` of the bar's normal.  (The
world's own ``features()`` uses the bare sign of the heading error, so off the
midline exactly one of x6, x7 is always 1 and no input says "facing the
preparatory area, move"; with it a policy over the nine inputs cannot approach
the midline.)

x1 grabbing, x2 at_bar, x3 facing_bar, x4 on_midline, x5 in_prep_box,
x6 = ¬x4 ∧ ccwg, x7 = ¬x4 ∧ cwg, x8 = x4 ∧ ccwb, x9 = x4 ∧ cwb.
The goal region is x1 = 1.

:data:`IDEAL_RULES` is the bar-grabbing T-R program over these inputs that the
paper's "ideal" prototype table encodes; :func:`ideal_teacher` follows it and
:data:`PRIMING_STAGES` are the backward priming stages (the goal's predecessor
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


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def nilsson_features(world) -> np.ndarray:
    """x1..x9 of §VIII-D for ``world`` (see the module docstring), ``float64[9]``."""
    c = world.config
    p = world.percepts()
    _, _, h = world.pose
    dh_bar = _wrap(math.pi / 2 - h)
    x4 = p["on_midline"]
    facing_prep = p["facing_midline"]
    ccwg = p["ccwg"] and not facing_prep
    cwg = p["cwg"] and not facing_prep
    ccwb = dh_bar > c.heading_tol
    cwb = dh_bar < -c.heading_tol
    return np.array([p["grabbing"], p["at_bar"], p["facing_bar"], x4, p["in_prep_box"],
                     (not x4) and ccwg, (not x4) and cwg, x4 and ccwb, x4 and cwb], dtype=float)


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
