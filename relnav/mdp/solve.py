"""Solving a world: ground the navigation RMDP, compute its values and all optimal actions.

Values are the discounted values of value iteration (``gamma``, Bellman residual
below ``tol``).  Optimal actions are decided exactly, not by comparing those
values with a tolerance (far from the goal every discounted value is below any
absolute tolerance):

* a *goal MDP* (every action succeeds into one state or stays; only entering a
  state without actions is rewarded, which is what grounding a domain whose
  value rules reward only absorbing states gives) is solved exactly in log space
  by Dijkstra (:mod:`relnav.mdp.exact`); an action is optimal when its
  discounted value equals the state's, up to a relative ``tie_rtol`` on the log
  scale, at any distance from the goal.  Value iteration then starts from that
  exact solution and checks it (one sweep normally suffices);
* any other MDP is solved by value iteration from ``V = 0``, and an action is
  optimal when ``Q >= V - atol`` (exact only while values stay well above
  ``atol``).

States from which no reward can be reached have no optimal action.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from ..loading import Domain
from ..world import World
from .exact import TIE_RTOL, ExactResult, exact_values, goal_structure
from .grounding import GroundMDP, ground
from .value_iteration import (VIResult, compile_pairs, optimal_pairs, reward_reachable,
                              value_iteration)


class Successors(Mapping):
    """``(state, action) -> success state`` (the successor other than the state itself)."""

    def __init__(self, n_actions: int, src, act, dst):
        src = np.asarray(src, dtype=np.int64)
        moved = src != np.asarray(dst)
        keys = src[moved] * max(n_actions, 1) + np.asarray(act, dtype=np.int64)[moved]
        order = np.argsort(keys, kind="stable")
        self._n = max(n_actions, 1)
        self._keys = keys[order]
        self._src = src[moved][order]
        self._act = np.asarray(act, dtype=np.int64)[moved][order]
        self._dst = np.asarray(dst, dtype=np.int64)[moved][order]

    def __getitem__(self, sa):
        s, a = sa
        if not 0 <= a < self._n:
            raise KeyError(sa)
        k = int(s) * self._n + int(a)
        i = int(np.searchsorted(self._keys, k))
        if i < len(self._keys) and self._keys[i] == k:
            return int(self._dst[i])
        raise KeyError(sa)

    def __iter__(self):
        return zip(self._src.tolist(), self._act.tolist())

    def __len__(self):
        return len(self._keys)


class OptimalActions(Sequence):
    """``optimal[s]``: the ids of the optimal ground actions of state ``s``, as a list.

    Built from the optimal pairs (sorted by state) without a list per state.
    """

    def __init__(self, actions: list[int], bounds: list[int]):
        self._acts = actions
        self._bounds = bounds

    def __len__(self) -> int:
        return len(self._bounds) - 1

    def __getitem__(self, s):
        if isinstance(s, slice):
            return [self[i] for i in range(*s.indices(len(self)))]
        n = len(self)
        if s < 0:
            s += n
        if not 0 <= s < n:
            raise IndexError(s)
        return self._acts[self._bounds[s]:self._bounds[s + 1]]

    def __eq__(self, other) -> bool:
        return isinstance(other, Sequence) and list(self) == list(other)

    def __repr__(self) -> str:
        return f"OptimalActions({list(self)!r})"


@dataclass
class Solution:
    """A solved MDP: ``optimal[s]`` lists the ids of all optimal ground actions in state ``s``.

    ``unreachable`` lists the non-absorbing states from which no reward can be
    reached (they have no optimal action; their value stays finite, 0).
    ``exact`` holds the exact log-space solution when the MDP is a goal MDP.
    """

    mdp: GroundMDP
    vi: VIResult
    optimal: Sequence[list[int]]
    successors: Mapping
    unreachable: list[int]
    gamma: float
    exact: ExactResult | None = None

    def place_values(self) -> dict[str, float]:
        V = self.vi.V.tolist()
        return {p: V[i] for p, i in self.mdp.state_of_place().items()}

    def place_optimal(self) -> dict[str, list[str]]:
        acts = self.mdp.actions
        opt = self.optimal
        if isinstance(opt, OptimalActions):     # slices of one list of names, no call per state
            names = [acts[a] for a in opt._acts]
            b = opt._bounds
            return {p: names[b[i]:b[i + 1]] for p, i in self.mdp.state_of_place().items()}
        return {p: [acts[a] for a in opt[i]] for p, i in self.mdp.state_of_place().items()}


def solve_mdp(mdp: GroundMDP, *, gamma: float = 0.9, tol: float = 1e-9,
              max_iter: int = 10_000, atol: float = 1e-6,
              tie_rtol: float = TIE_RTOL) -> Solution:
    """Values and the set of all optimal actions per state (see module docstring)."""
    model = compile_pairs(mdp.n_states, mdp.src, mdp.act, mdp.dst, mdp.prob, mdp.reward)
    structure = goal_structure(model, mdp.src, mdp.act, mdp.dst, mdp.prob, mdp.reward)
    exact = None
    if structure is not None and 0 <= gamma < 1:
        exact = exact_values(model, structure, gamma=gamma, tie_rtol=tie_rtol)
        vi = value_iteration(model, gamma=gamma, tol=tol, max_iter=max_iter, V0=exact.V)
        mask = exact.optimal
        useful = np.isfinite(exact.D) if gamma > 0 else reward_reachable(
            mdp.n_states, mdp.src, mdp.dst, mdp.reward)
    else:
        vi = value_iteration(model, gamma=gamma, tol=tol, max_iter=max_iter)
        useful = reward_reachable(mdp.n_states, mdp.src, mdp.dst, mdp.reward)
        mask = optimal_pairs(vi, atol=atol, useful=useful)
    idx = np.flatnonzero(mask)
    acts = model.pair_action[idx].tolist()
    bounds = np.searchsorted(model.pair_state[idx], np.arange(mdp.n_states + 1)).tolist()
    optimal = OptimalActions(acts, bounds)
    successors = Successors(mdp.n_actions, mdp.src, mdp.act, mdp.dst)
    unreachable = np.flatnonzero(~useful & ~mdp.absorbing).tolist()
    return Solution(mdp=mdp, vi=vi, optimal=optimal, successors=successors,
                    unreachable=unreachable, gamma=gamma, exact=exact)


def solve_world(world: World, *, domain: Domain | None = None, engine=None,
                gamma: float = 0.9, tol: float = 1e-9, max_iter: int = 10_000) -> Solution:
    """Ground the navigation RMDP on ``world`` and solve it."""
    return solve_mdp(ground(world, domain=domain, engine=engine), gamma=gamma, tol=tol,
                     max_iter=max_iter)
