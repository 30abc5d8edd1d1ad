"""Solving a world: ground the navigation RMDP, run value iteration, read off optimal actions."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..loading import Domain
from ..world import World
from .grounding import GroundMDP, ground
from .value_iteration import (VIResult, compile_pairs, optimal_pairs, reward_reachable,
                              value_iteration)


@dataclass
class Solution:
    """A solved MDP: ``optimal[s]`` lists the ids of all optimal ground actions in state ``s``.

    ``unreachable`` lists the non-absorbing states from which no reward can be
    reached (they have no optimal action; their value stays finite, 0).
    """

    mdp: GroundMDP
    vi: VIResult
    optimal: list[list[int]]
    successors: dict[tuple[int, int], int]
    unreachable: list[int]
    gamma: float

    def place_values(self) -> dict[str, float]:
        return {p: float(self.vi.V[i]) for p, i in self.mdp.state_of_place().items()}

    def place_optimal(self) -> dict[str, list[str]]:
        return {p: [self.mdp.actions[a] for a in self.optimal[i]]
                for p, i in self.mdp.state_of_place().items()}


def solve_mdp(mdp: GroundMDP, *, gamma: float = 0.9, tol: float = 1e-9,
              max_iter: int = 10_000, atol: float = 1e-6) -> Solution:
    """Value iteration on a ground MDP and the set of all optimal actions per state."""
    model = compile_pairs(mdp.n_states, mdp.src, mdp.act, mdp.dst, mdp.prob, mdp.reward)
    vi = value_iteration(model, gamma=gamma, tol=tol, max_iter=max_iter)
    useful = reward_reachable(mdp.n_states, mdp.src, mdp.dst, mdp.reward)
    mask = optimal_pairs(vi, atol=atol, useful=useful)
    optimal: list[list[int]] = [[] for _ in range(mdp.n_states)]
    for k in np.flatnonzero(mask):
        optimal[int(model.pair_state[k])].append(int(model.pair_action[k]))
    # success outcome of each (state, action): the successor other than the state itself
    successors: dict[tuple[int, int], int] = {}
    moved = mdp.src != mdp.dst
    for s, a, d in zip(mdp.src[moved], mdp.act[moved], mdp.dst[moved]):
        successors[(int(s), int(a))] = int(d)
    unreachable = [int(s) for s in np.flatnonzero(~useful & ~mdp.absorbing)]
    return Solution(mdp=mdp, vi=vi, optimal=optimal, successors=successors,
                    unreachable=unreachable, gamma=gamma)


def solve_world(world: World, *, domain: Domain | None = None, engine=None,
                gamma: float = 0.9, tol: float = 1e-9, max_iter: int = 10_000) -> Solution:
    """Ground the navigation RMDP on ``world`` and solve it."""
    return solve_mdp(ground(world, domain=domain, engine=engine), gamma=gamma, tol=tol,
                     max_iter=max_iter)
