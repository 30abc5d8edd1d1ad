"""Grounding an RMDP to an explicit MDP, in bulk, by Prolog.

:func:`ground` asks ``relnav_rmdp:ground_mdp/5`` to apply the domain's
abstract actions from the initial states to a fixpoint; Prolog writes the
states and ground actions as text lines and the transitions as four lines of
numbers (the reward of a transition is its successor's value) to one temporary file, which is parsed here into numpy arrays (no
Python round trip per state or transition).
"""
from __future__ import annotations

import itertools
import os
import re
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import ModelError
from ..loading import Domain, load_domain, load_world, remove_world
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
           initial: list[list] | None = None, *, method: str = "auto") -> GroundMDP:
    """Ground ``domain`` (default: the navigation domain) on ``world``.

    ``initial`` lists initial ground states as lists of fluent terms; by
    default the domain's ``initial/1`` rule enumerates them.  ``method``:
    ``"general"`` is ``ground_mdp/5``; ``"tokens"`` the bulk path of
    :mod:`relnav.mdp.tokens` (a :class:`ModelError` when the model is not a
    token model); ``"auto"`` the bulk path where it applies, else the general
    one.  All give the same :class:`GroundMDP`.
    """
    from relnav.bridge import get_engine

    if method not in ("auto", "general", "tokens"):
        raise ValueError(f"method must be 'auto', 'general' or 'tokens', not {method!r}")
    engine = engine or get_engine()
    domain = domain or load_domain(engine=engine)
    wmod = load_world(world, engine=engine, domain=domain)
    try:
        if method != "general":
            from .tokens import ground_tokens

            mdp = ground_tokens(engine, domain.module, wmod, initial)
            if mdp is not None:
                return mdp
            if method == "tokens":
                raise ModelError("the domain is not a token model on this world "
                                 "(see relnav.mdp.tokens); ground it with method='general'")
        fd, tmp = tempfile.mkstemp(prefix="relnav-ground-", suffix=".txt")
        os.close(fd)
        try:
            if initial is None:
                goal = ("findall(S, relnav_bridge:user_call(W:initial(S)), _Init), "
                        "relnav_rmdp:ground_mdp(D, W, _Init, F, _C)")
                engine.once(goal, D=domain.module, W=wmod, F=tmp)
            else:
                engine.once("relnav_rmdp:ground_mdp(D, W, Init, F, _C)",
                            D=domain.module, W=wmod, Init=initial, F=tmp)
            return parse_ground_file(Path(tmp))
        finally:
            os.unlink(tmp)
    finally:
        remove_world(wmod, engine)


def parse_ground_file(path: Path) -> GroundMDP:
    """Parse the file written by ``ground_mdp/5`` (success transitions; failures are implied)."""
    states: list[str] = []
    actions: list[str] = []
    absorbing: list[np.ndarray] = []
    value: list[np.ndarray] = []
    cols: list[list[np.ndarray]] = [[], [], [], []]
    # read block by block: the whole text and its lines are never held at once
    with open(path, encoding="utf-8", newline="\n") as fh:
        for header in fh:
            tag, _, k = header.partition(" ")
            k = int(k)
            if tag == "S":
                states += _text_lines(fh, k)
                absorbing.append(_numbers(_line(fh), k, int))
                value.append(_numbers(_line(fh), k, float))
            elif tag == "A":
                actions += _text_lines(fh, k)
            elif tag == "T":
                for c in range(4):
                    cols[c].append(_numbers(_line(fh), k, float if c == 3 else int))
            else:
                raise ModelError(f"ground file: unexpected block {header[:40]!r}")
    src, act, dst = (np.concatenate(c) if c else np.zeros(0, dtype=np.int64) for c in cols[:3])
    prob = np.concatenate(cols[3]) if cols[3] else np.zeros(0)
    values = np.concatenate(value) if value else np.zeros(0)
    flags = np.concatenate(absorbing) if absorbing else np.zeros(0, dtype=np.int64)
    return assemble(states, actions, src, act, dst, prob, values, flags)


def assemble(states: list[str], actions: list[str], src, act, dst, prob, values,
             absorbing, place: list[str | None] | None = None) -> GroundMDP:
    """The :class:`GroundMDP` of the success transitions ``src --act--> dst`` (probability
    ``prob``): each success is rewarded with its successor's value, and each one with
    ``prob < 1`` implies a failure (stay, probability ``1 - prob``, reward 0), appended after
    the successes in the same order.  ``place`` defaults to :func:`place_of` of each state."""
    if len(dst) and (dst.min() < 0 or dst.max() >= len(values)):
        raise ModelError("ground file: a transition leads to a state it does not list")
    reward = values[dst]
    fails = prob < 1.0
    src_all = np.concatenate([src, src[fails]])
    if place is None:
        place = [place_of(s) for s in states]
    return GroundMDP(states=states, actions=actions,
                     src=src_all, act=np.concatenate([act, act[fails]]),
                     dst=np.concatenate([dst, src[fails]]),
                     prob=np.concatenate([prob, 1.0 - prob[fails]]),
                     reward=np.concatenate([reward, np.zeros(int(fails.sum()))]),
                     absorbing=np.asarray(absorbing).astype(bool),
                     value=values, place=place)


def _line(fh) -> str:
    line = fh.readline()
    if not line:
        raise ModelError("ground file ends inside a block")
    return line


def _text_lines(fh, k: int) -> list[str]:
    lines = [line[:-1] for line in itertools.islice(fh, k)]
    if len(lines) != k:
        raise ModelError(f"ground file: expected {k} lines, got {len(lines)}")
    return lines


def _numbers(line: str, k: int, kind) -> np.ndarray:
    dtype = np.int64 if kind is int else float
    arr = np.fromstring(line, dtype=dtype, sep=" ") if k else np.zeros(0, dtype=dtype)
    if len(arr) != k:
        raise ModelError(f"ground file: expected {k} numbers, got {len(arr)}")
    return arr


_SIMPLE_ESCAPES = {"\\": "\\", "'": "'", '"': '"', "`": "`", "n": "\n", "t": "\t", "r": "\r",
                   "a": "\a", "b": "\b", "f": "\f", "v": "\v", "0": "\0", "e": "\x1b",
                   "s": " "}
_ESC = r"\\(u[0-9a-fA-F]{4}|U[0-9a-fA-F]{8}|x[0-9a-fA-F]+\\|[0-7]+\\|.)"
_ESCAPE = re.compile(_ESC, re.S)
_QUOTED = re.compile(r"'(?:[^'\\]|" + _ESC + r")*'", re.S)


def _unescape(m: re.Match) -> str:
    e = m.group(1)
    if e[0] in "uU":
        return chr(int(e[1:], 16))
    if e[0] == "x" and len(e) > 1:
        return chr(int(e[1:-1], 16))
    if e[0] in "01234567" and e.endswith("\\"):
        return chr(int(e[:-1], 8))
    if e in _SIMPLE_ESCAPES:
        return _SIMPLE_ESCAPES[e]
    raise ModelError(f"ground file: unknown escape \\{e} in a quoted atom")


def place_of(state_text: str) -> str | None:
    """``'[in(r5)]'`` -> ``'r5'``; None for states that are not a single in/1 fluent.

    The text is SWI-Prolog's quoted writing; quoted atoms are decoded.
    """
    if not (state_text.startswith("[in(") and state_text.endswith(")]")):
        return None
    inner = state_text[4:-2]
    if inner.startswith("'"):
        if not _QUOTED.fullmatch(inner):
            return None
        body = inner[1:-1]
        return _ESCAPE.sub(_unescape, body) if "\\" in body else body
    if "(" in inner or "," in inner or " " in inner or "'" in inner:
        return None
    return inner
