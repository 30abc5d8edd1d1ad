"""Gymnasium environments of relnav, for RL users who want to set learned relational and
T-R policies against their own agents.

Registered ids (registered when this package is imported; ``gymnasium.make`` also accepts
``"relnav.envs:relnav/Navigate-v0"``, which imports it first):

* ``relnav/Navigate-v0`` -- :class:`~relnav.envs.navigate.NavigateEnv`: find the goal of a
  building whose map the agent does not know; observation = the local view (the robot's
  label and the label behind each door), action = a door.
* ``relnav/Botworld-v0`` -- :class:`~relnav.envs.botworld.BotworldEnv`: Nilsson's
  bar-grabbing bot (N1).
* ``relnav/Corner-v0`` -- :class:`~relnav.envs.corner.CornerEnv`: corner finding with 16
  noisy range sensors (N2).

:mod:`relnav.envs.agents` turns relnav policies into Gymnasium agents
(``action = agent(observation, info)``): a learned relational tree or any
``alternatives(view)`` policy (:class:`~relnav.envs.agents.RelationalAgent`) and a T-R
program run by relnav's interpreter (:class:`~relnav.envs.agents.TRAgent`).

Gymnasium is an optional dependency (``pip install 'relnav[gym]'``).
"""
from __future__ import annotations

import gymnasium

ENV_IDS = ("relnav/Navigate-v0", "relnav/Botworld-v0", "relnav/Corner-v0")

_ENTRY_POINTS = {
    "relnav/Navigate-v0": "relnav.envs.navigate:NavigateEnv",
    "relnav/Botworld-v0": "relnav.envs.botworld:BotworldEnv",
    "relnav/Corner-v0": "relnav.envs.corner:CornerEnv",
}


def register_envs() -> None:
    """Register relnav's environments with Gymnasium (idempotent)."""
    for env_id, entry in _ENTRY_POINTS.items():
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point=entry)


register_envs()

__all__ = ["ENV_IDS", "register_envs"]
