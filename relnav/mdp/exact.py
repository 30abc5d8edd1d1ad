"""Exact discounted values and optimal actions of goal MDPs, by Dijkstra in log space.

Value iteration compares discounted values, and far from the goal those values
fall below any absolute tolerance (``0.9**200 < 1e-9``; ``0.9**7000`` is not
even a double), so every action looks optimal there.  For the MDPs that
grounding an RMDP produces the Bellman equation can instead be solved exactly.

A *goal MDP* here is one in which every (state, action) pair

* succeeds with probability ``p`` by moving to one other state ``t`` and
  otherwise stays where it is (the success-or-stay outcome of an abstract
  action ``H <-p:A- B``), possibly with ``p = 1`` or with no move at all,
* earns nothing when it fails, nothing when it moves to a state that has
  actions, and a reward ``r >= 0`` when it moves to a state without actions
  (an absorbing goal; ``V = 0`` there).

Then, writing ``c = p / (1 - gamma (1 - p))``, the fixed point satisfies

    V(s) = max_a  c_a * X_a,    X_a = r_a  if t_a has no actions,  else  gamma * V(t_a),

because ``Q(s, a) = p X_a + (1 - p) gamma V(s) <= V(s)`` exactly when
``c_a X_a <= V(s)``.  So ``D(s) = -log V(s)`` is a shortest-path distance:
an edge ``t_a -> s`` of weight ``-log(c_a gamma) > 0`` for every move, and an
edge from a virtual root of weight ``-log(c_a r_a)`` for every move into a goal.
:func:`scipy.sparse.csgraph.dijkstra` computes it with no tolerance and no
underflow at any distance.  An action is **optimal** in ``s`` when its own
distance ``-log(c_a X_a)`` equals ``D(s)`` up to a relative tolerance
``tie_rtol`` on the log scale (default ``1e-9``): ties are exactly the actions
whose discounted values are equal, not artefacts of discounting.  States with
``D = inf`` (no reward reachable) have no optimal action.

With one success probability for every action (the navigation domain) the
optimal actions are exactly the first steps of the shortest paths to the goal
(fewest moves), which is also what minimises the expected number of steps.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from .value_iteration import PairModel

#: Default relative tie tolerance on the log-value scale.
TIE_RTOL = 1e-9


@dataclass
class GoalStructure:
    """Per pair of a :class:`PairModel`: success target (-1: none), probability, reward."""

    target: np.ndarray
    p: np.ndarray
    r: np.ndarray


@dataclass
class ExactResult:
    """``D[s] = -log V(s)`` (``inf`` where no reward is reachable) and the optimal-pair mask."""

    D: np.ndarray
    optimal: np.ndarray

    @property
    def V(self) -> np.ndarray:
        """The discounted values ``exp(-D)`` (0 where they underflow or no reward is reachable)."""
        return np.exp(-self.D)


def goal_structure(model: PairModel, src, act, dst, prob, reward) -> GoalStructure | None:
    """The success-or-stay structure of the model's pairs, or None if it is not a goal MDP."""
    src = np.asarray(src, dtype=np.int64)
    act = np.asarray(act, dtype=np.int64)
    dst = np.asarray(dst, dtype=np.int64)
    prob = np.asarray(prob, dtype=float)
    reward = np.asarray(reward, dtype=float)
    n_pairs = len(model.pair_state)
    n_act = int(act.max()) + 1 if len(act) else 1
    keys = model.pair_state * n_act + model.pair_action
    pair_of = np.searchsorted(keys, src * n_act + act)
    moves = (dst != src) & (prob > 0)
    stays = dst == src
    if np.any(reward[stays] != 0):
        return None
    if np.any(np.bincount(pair_of[moves], minlength=n_pairs) > 1):
        return None
    target = np.full(n_pairs, -1, dtype=np.int64)
    p = np.zeros(n_pairs)
    r = np.zeros(n_pairs)
    target[pair_of[moves]] = dst[moves]
    p[pair_of[moves]] = prob[moves]
    r[pair_of[moves]] = reward[moves]
    has = target >= 0
    into_acting = has & model.has_action[np.where(has, target, 0)]
    if np.any(r[into_acting] != 0) or np.any(r[has] < 0):
        return None
    return GoalStructure(target=target, p=p, r=r)


def exact_values(model: PairModel, goal: GoalStructure, *, gamma: float,
                 tie_rtol: float = TIE_RTOL) -> ExactResult:
    """Solve a goal MDP exactly (see module docstring)."""
    from scipy.sparse.csgraph import dijkstra

    n = model.n_states
    root = n
    t, p, r, s = goal.target, goal.p, goal.r, model.pair_state
    c = p / (1.0 - gamma * (1.0 - p))
    has = t >= 0
    into_acting = has & model.has_action[np.where(has, t, 0)]
    into_goal = has & ~into_acting & (r > 0)
    with np.errstate(divide="ignore"):
        w_move = -np.log(c * gamma)          # > 0: c <= 1, gamma < 1
        w_goal = -np.log(c * r)
    move = into_acting & np.isfinite(w_move)
    goal_k = into_goal & np.isfinite(w_goal)
    shift = 1.0 - float(w_goal[goal_k].min()) if goal_k.any() else 0.0
    rows = np.concatenate([t[move], np.full(int(goal_k.sum()), root)])
    cols = np.concatenate([s[move], s[goal_k]])
    wts = np.concatenate([w_move[move], w_goal[goal_k] + shift])
    # several pairs may join the same two states: keep the lightest edge (csr would add them)
    order = np.lexsort((wts, cols, rows))
    rows, cols, wts = rows[order], cols[order], wts[order]
    first = np.ones(len(rows), dtype=bool)
    first[1:] = (rows[1:] != rows[:-1]) | (cols[1:] != cols[:-1])
    g = sp.csr_matrix((wts[first], (rows[first], cols[first])), shape=(n + 1, n + 1))
    dist = dijkstra(g, directed=True, indices=root)[:n]
    # each candidate's distance, computed by the same floating operations as Dijkstra's
    cand = np.full(len(s), np.inf)
    cand[move] = w_move[move] + dist[t[move]]
    cand[goal_k] = w_goal[goal_k] + shift
    ds = dist[s]
    optimal = np.isfinite(ds) & (cand <= ds + tie_rtol * (1.0 + np.abs(ds)))
    return ExactResult(D=dist - shift, optimal=optimal)
