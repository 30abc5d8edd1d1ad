"""What ``relnav solve`` reports about a solution."""
from __future__ import annotations

from typing import Any

from .solve import Solution


def solution_data(world_name: str, sol: Solution) -> dict[str, Any]:
    """The report of ``relnav solve``: per place its value and optimal actions.

    ``unreachable`` names the places (or states) from which the goal cannot
    be reached.
    """
    mdp = sol.mdp
    return {"world": world_name, "gamma": sol.gamma, "states": mdp.states,
            "iterations": sol.vi.iterations, "converged": sol.vi.converged,
            "value": sol.place_values(), "optimal": sol.place_optimal(),
            "unreachable": [mdp.place[s] or mdp.states[s] for s in sol.unreachable]}
