"""Learned RL policies written as T-R programs (the file format of :mod:`relnav.tr.program`).

Both exporters produce an ordered list of :class:`LinearRule` -- a conjunction of
linear threshold tests ``w . x >= theta`` and an action -- and render it as
``tr_program/1`` + ``tr_rule/4`` clauses.  Percepts follow the Squish convention:
input component ``name`` is the belief fact ``val(name, Number)``.

*Prototypes* (§VIII-D): the goal rule comes first (``nil``), then the prototypes by
decreasing rank (ties: lower index).  Prototype ``P_i``'s rule says "``P_i`` is at
least as close to ``x`` as every prototype *below* it in the list":
``2 (P_i - P_j) . x >= |P_i|^2 - |P_j|^2`` for each later ``j``.  Because the first
true rule wins, rule ``i`` fires exactly when ``P_i`` is the nearest prototype
(ties to the higher rule), i.e. the program is the nearest-prototype policy.

*T-R nets* (§VIII-B/C): see :func:`relnav.rl.trnet.TRNet.extract_rules`.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from relnav.prolog_text import atom

TIE_EPS = 1e-9


@dataclass(frozen=True)
class LinearRule:
    """``all(w . x >= theta for (w, theta) in tests) -> action``; empty tests = true."""

    name: str
    action: str
    tests: tuple[tuple[tuple[float, ...], float], ...]
    comment: str = ""

    def holds(self, x: np.ndarray) -> bool:
        return all(float(np.dot(w, x)) >= t - TIE_EPS for w, t in self.tests)


def prototype_rules(learner, digits: int | None = None) -> list[LinearRule]:
    """The nearest-prototype policy of a fitted :class:`PrototypeLearner` as ordered rules.

    ``digits`` rounds the coefficients (for readability; the rounded rules are
    what is written, so compare policies with the rounded rules).
    """
    rnd = (lambda v: float(v)) if digits is None else (lambda v: round(float(v), digits))
    P, R = learner.positions_, learner.ranks_
    order = sorted(range(len(P)), key=lambda i: (-R[i], i))
    rules = []
    for k, i in enumerate(order):
        tests = []
        for j in order[k + 1:]:
            w = 2.0 * (P[i] - P[j])
            theta = float(P[i] @ P[i] - P[j] @ P[j])
            tests.append((tuple(rnd(v) for v in w), rnd(theta)))
        rules.append(LinearRule(learner.names[i], learner.actions[i], tuple(tests),
                                f"prototype {learner.names[i]}: rank {R[i]:.2f}, "
                                f"mass {learner.masses_[i]:.0f}"))
    return rules


def rules_policy(rules: Sequence[LinearRule]):
    """``x -> action`` of the first rule that holds (the T-R semantics), in Python."""
    def policy(x):
        x = np.asarray(x, dtype=float)
        for r in rules:
            if r.holds(x):
                return r.action
        raise ValueError("no rule holds")
    return policy


def _num(v: float) -> str:
    v = float(v)
    return repr(v) if v >= 0 else f"({v!r})"


def _test_text(w, theta, feats) -> str:
    used = [j for j in range(len(w)) if w[j] != 0.0]
    if not used:
        return "true" if 0.0 >= theta - TIE_EPS else "fail"
    lhs = " + ".join(f"{_num(w[j])}*V{j + 1}" for j in used)
    return f"{lhs} >= {_num(theta)} - {TIE_EPS!r}"


def condition_text(rule: LinearRule, feats: Sequence[str], *, binary: bool = False) -> str:
    """The rule's condition as a Prolog goal.

    Inputs are read from ``val/2`` percept facts, or, with ``binary=True``, from
    the presence of the atom fact (``(x1 -> V1 = 1 ; V1 = 0)``), which is also the
    form the propositional action models of :mod:`relnav.tr.analysis` understand.
    """
    if not rule.tests:
        return "true"
    used = sorted({j for w, _ in rule.tests for j in range(len(w)) if w[j] != 0.0})
    if binary:
        parts = [f"({atom(feats[j])} -> V{j + 1} = 1 ; V{j + 1} = 0)" for j in used]
    else:
        parts = [f"val({atom(feats[j])}, V{j + 1})" for j in used]
    parts += [_test_text(w, t, feats) for w, t in rule.tests]
    parts = [p for p in parts if p != "true"]
    return ", ".join(parts) if parts else "true"


def program_text(name: str, rules: Sequence[LinearRule], feats: Sequence[str], *,
                 goal: tuple[str, float] | None = None, binary: bool = False,
                 action_kinds: dict | None = None, comment: str = "") -> str:
    """Rules as a T-R program file; ``goal=(feature, threshold)`` adds the goal rule first
    (with ``binary=True`` the goal rule is the atom ``feature``)."""
    kinds = action_kinds or {}
    lines = [f"% {c}" for c in comment.splitlines()] if comment else []
    lines.append(f"tr_program({atom(name)}).")
    k = 1
    if goal is not None:
        g, th = goal
        lines.append("% goal region")
        cond = atom(g) if binary else f"val({atom(g)}, G), G >= {_num(th)}"
        lines.append(f"tr_rule({atom(name)}, {k},\n    ({cond}),\n    nil).")
        k += 1
    for r in rules:
        if r.comment:
            lines.append(f"% {r.comment}")
        act = f"{kinds.get(r.action, 'durative')}({atom(r.action)})"
        lines.append(f"tr_rule({atom(name)}, {k},\n    ({condition_text(r, feats, binary=binary)}),\n    {act}).")
        k += 1
    return "\n".join(lines) + "\n"
