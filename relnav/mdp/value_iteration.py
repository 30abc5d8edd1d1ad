"""Value iteration on an explicit MDP, vectorised with scipy.sparse.

The MDP is given as transition arrays (``src``, ``act``, ``dst``, ``prob``,
``reward``).  Every distinct (state, action) pair becomes a row of a sparse
matrix ``P`` (pairs x states); one Bellman sweep is

    Q = R + gamma * (P @ V);   V(s) = max over the pairs of s of Q

with ``R`` the expected immediate reward of each pair.  States without
actions (absorbing states, dead ends) keep ``V = 0``.  Iteration stops when
the Bellman residual ``max |V_new - V|`` falls below ``tol`` (or after
``max_iter`` sweeps; ``converged`` then says so).

Optimal actions are not read off these values when the MDP is a goal MDP:
:mod:`relnav.mdp.exact` decides them exactly (discounted values far from the
goal are below any absolute tolerance).  :func:`optimal_pairs` is the
tolerance test used for other MDPs.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from ..errors import ModelError


@dataclass
class PairModel:
    """The MDP compiled for value iteration.

    Pair ``k`` is action ``pair_action[k]`` in state ``pair_state[k]``; pairs
    are sorted by state, so the pairs of state ``s`` are
    ``starts[s]:starts[s+1]``.  ``P`` is CSR (pairs x states), ``R`` the
    expected reward per pair.
    """

    n_states: int
    pair_state: np.ndarray
    pair_action: np.ndarray
    P: sp.csr_matrix
    R: np.ndarray
    starts: np.ndarray
    has_action: np.ndarray


@dataclass
class VIResult:
    """Values ``V``, pair values ``Q`` (aligned with the model's pairs), sweeps run."""

    V: np.ndarray
    Q: np.ndarray
    iterations: int
    residual: float
    converged: bool
    model: PairModel


def compile_pairs(n_states: int, src, act, dst, prob, reward) -> PairModel:
    """Group transitions into (state, action) pairs; validate probabilities."""
    src = np.asarray(src, dtype=np.int64)
    act = np.asarray(act, dtype=np.int64)
    dst = np.asarray(dst, dtype=np.int64)
    prob = np.asarray(prob, dtype=float)
    reward = np.asarray(reward, dtype=float)
    if not (len(src) == len(act) == len(dst) == len(prob) == len(reward)):
        raise ModelError("transition arrays differ in length")
    if len(src) and (src.min() < 0 or src.max() >= n_states or dst.min() < 0 or dst.max() >= n_states):
        raise ModelError("transition refers to a state outside 0..n_states-1")
    if np.any(prob < 0) or np.any(prob > 1 + 1e-12):
        raise ModelError("transition probability outside [0, 1]")
    n_act = int(act.max()) + 1 if len(act) else 1
    key = src * n_act + act
    uniq, pair_of = np.unique(key, return_inverse=True)
    pair_state = uniq // n_act
    pair_action = uniq % n_act
    P = sp.csr_matrix((prob, (pair_of, dst)), shape=(len(uniq), n_states))
    P.sum_duplicates()
    totals = np.asarray(P.sum(axis=1)).ravel()
    bad = np.flatnonzero(np.abs(totals - 1.0) > 1e-6)
    if len(bad):
        k = bad[0]
        raise ModelError(f"probabilities of action {pair_action[k]} in state {pair_state[k]} "
                         f"sum to {totals[k]:.6g}, not 1")
    R = np.bincount(pair_of, weights=prob * reward, minlength=len(uniq))
    starts = np.searchsorted(pair_state, np.arange(n_states + 1))
    has_action = starts[1:] > starts[:-1]
    return PairModel(n_states, pair_state, pair_action, P, R, starts, has_action)


def value_iteration(model: PairModel, *, gamma: float = 0.9, tol: float = 1e-9,
                    max_iter: int = 10_000, V0: np.ndarray | None = None) -> VIResult:
    """Run value iteration on a compiled model (see module docstring)."""
    if not 0 <= gamma < 1:
        raise ModelError(f"discount gamma must be in [0, 1), got {gamma}")
    if max_iter < 1:
        raise ModelError("max_iter must be at least 1")
    return _vi_core(model, float(gamma), float(tol), int(max_iter), V0)


def _vi_core(m: PairModel, gamma: float, tol: float, max_iter: int, V0) -> VIResult:
    V = np.zeros(m.n_states) if V0 is None else np.array(V0, dtype=float)
    idx = m.starts[:-1][m.has_action]
    act_states = np.flatnonzero(m.has_action)
    residual = np.inf
    it = 0
    Q = m.R.copy()
    PT = m.P
    every_state_acts = len(act_states) == m.n_states
    diff = np.empty_like(V)
    for it in range(1, max_iter + 1):
        Q = PT @ V
        Q *= gamma
        Q += m.R
        if every_state_acts:            # the usual case: no scatter into a zero vector
            Vn = np.maximum.reduceat(Q, idx) if len(idx) else np.zeros_like(V)
        else:
            Vn = np.zeros_like(V)
            if len(idx):
                Vn[act_states] = np.maximum.reduceat(Q, idx)
        if len(V):
            np.subtract(Vn, V, out=diff)
            np.abs(diff, out=diff)
            residual = float(diff.max())
        else:
            residual = 0.0
        V = Vn
        if residual < tol:
            break
    return VIResult(V=V, Q=Q, iterations=it, residual=residual,
                    converged=residual < tol, model=m)


def optimal_pairs(result: VIResult, *, atol: float = 1e-6,
                  useful: np.ndarray | None = None) -> np.ndarray:
    """Boolean mask over pairs: ``Q >= V - atol`` in its state (ties within ``atol``).

    Exact only while values stay well above ``atol``; see :mod:`relnav.mdp.exact`.

    ``useful`` (a mask over states) restricts the answer to states from which
    some rewarding transition is reachable: elsewhere every action ties and
    none is reported as optimal.
    """
    m = result.model
    mask = result.Q >= result.V[m.pair_state] - atol
    if useful is not None:
        mask &= useful[m.pair_state]
    return mask


def reward_reachable(n_states: int, src, dst, reward) -> np.ndarray:
    """Mask of states from which a transition with non-zero reward is reachable."""
    from scipy.sparse.csgraph import breadth_first_order

    src = np.asarray(src)
    dst = np.asarray(dst)
    seeds = np.unique(src[np.asarray(reward) != 0])
    out = np.zeros(n_states, dtype=bool)
    if not len(seeds):
        return out
    # reverse graph plus a virtual root linked to every seed
    root = n_states
    rows = np.concatenate([dst, np.full(len(seeds), root)])
    cols = np.concatenate([src, seeds])
    g = sp.csr_matrix((np.ones(len(rows)), (rows, cols)), shape=(n_states + 1, n_states + 1))
    order = breadth_first_order(g, root, directed=True, return_predecessors=False)
    out[order[order < n_states]] = True
    return out
