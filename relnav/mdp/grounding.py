"""Grounding an RMDP to an explicit MDP, in bulk, by Prolog.

:func:`ground` asks ``relnav_rmdp:ground_mdp/5`` to apply the domain's
abstract actions from the initial states to a fixpoint; Prolog writes the
states, ground actions and transitions to one temporary file, which is parsed
here into numpy arrays (no Python round trip per state).
"""
from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import ModelError
from ..loading import Domain, load_domain, load_world
from ..world import World


@dataclass
class GroundMDP:
    """An explicit MDP.

    States ``0..n_states-1`` (``states[i]`` is the fluent list as Prolog text);
    ground actions ``0..n_actions-1`` (``actions[j]`` as Prolog text).
    Transition ``k`` goes from ``src[k]`` under ``act[k]`` to ``dst[k]`` with
    probability ``prob[k]`` and reward ``reward[k]``.  ``absorbing[i]`` marks
    terminal states, ``value[i]`` is the state's value by the value rules.
    """

    states: list[str]
    actions: list[str]
    src: np.ndarray
    act: np.ndarray
    dst: np.ndarray
    prob: np.ndarray
    reward: np.ndarray
    absorbing: np.ndarray
    value: np.ndarray
    place: list[str | None] = field(default_factory=list)

    @property
    def n_states(self) -> int:
        return len(self.states)

    @property
    def n_actions(self) -> int:
        return len(self.actions)

    def state_of_place(self) -> dict[str, int]:
        """For navigation MDPs: place -> state id of ``[in(place)]``."""
        return {p: i for i, p in enumerate(self.place) if p is not None}


def ground(world: World, domain: Domain | None = None, engine=None,
           initial: list[list] | None = None) -> GroundMDP:
    """Ground ``domain`` (default: the navigation domain) on ``world``.

    ``initial`` lists initial ground states as lists of fluent terms; by
    default the domain's ``initial/1`` rule enumerates them.
    """
    from relnav.bridge import get_engine

    engine = engine or get_engine()
    domain = domain or load_domain(engine=engine)
    wmod = load_world(world, engine=engine, domain=domain)
    try:
        fd, tmp = tempfile.mkstemp(prefix="relnav-ground-", suffix=".txt")
        os.close(fd)
        try:
            if initial is None:
                goal = ("findall(S, W:initial(S), _Init), "
                        "relnav_rmdp:ground_mdp(D, W, _Init, F, _C)")
                engine.once(goal, D=domain.module, W=wmod, F=tmp)
            else:
                engine.once("relnav_rmdp:ground_mdp(D, W, Init, F, _C)",
                            D=domain.module, W=wmod, Init=initial, F=tmp)
            return parse_ground_file(Path(tmp))
        finally:
            os.unlink(tmp)
    finally:
        engine.clear_module(wmod)


def parse_ground_file(path: Path) -> GroundMDP:
    """Parse the file written by ``ground_mdp/5`` (success lines; failures are implied)."""
    states: list[str] = []
    absorbing: list[int] = []
    value: list[float] = []
    actions: list[str] = []
    trans: list[str] = []
    with open(path, encoding="utf-8") as fh:
        for line in fh:
            tag = line[0]
            if tag == "t":
                trans.append(line[2:])
            elif tag == "s":
                _, sid, ab, val, text = line.rstrip("\n").split(" ", 4)
                if int(sid) != len(states):
                    raise ModelError(f"ground file out of order at state {sid}")
                states.append(text)
                absorbing.append(int(ab))
                value.append(float(val))
            elif tag == "a":
                _, aid, text = line.rstrip("\n").split(" ", 2)
                if int(aid) != len(actions):
                    raise ModelError(f"ground file out of order at action {aid}")
                actions.append(text)
    if trans:
        ok = np.fromstring("".join(trans), dtype=float, sep=" ").reshape(-1, 5)
    else:
        ok = np.zeros((0, 5))
    # each success line implies a failure: stay, probability 1 - p, reward 0
    fail = ok[ok[:, 3] < 1.0].copy()
    fail[:, 2] = fail[:, 0]
    fail[:, 3] = 1.0 - fail[:, 3]
    fail[:, 4] = 0.0
    arr = np.concatenate([ok, fail])
    place = [_place_of(s) for s in states]
    return GroundMDP(states=states, actions=actions,
                     src=arr[:, 0].astype(np.int64), act=arr[:, 1].astype(np.int64),
                     dst=arr[:, 2].astype(np.int64), prob=arr[:, 3].copy(),
                     reward=arr[:, 4].copy(), absorbing=np.array(absorbing, dtype=bool),
                     value=np.array(value, dtype=float), place=place)


def _place_of(state_text: str) -> str | None:
    """``'[in(r5)]'`` -> ``'r5'``; None for states that are not a single in/1 fluent."""
    if state_text.startswith("[in(") and state_text.endswith(")]") and state_text.count("(") == 1:
        inner = state_text[4:-2]
        if inner.startswith("'"):
            return inner[1:-1].replace("\\'", "'").replace("\\\\", "\\")
        return inner
    return None
