"""Regression property of a learned rule list, measured on a simulator.

A learned T-R program (an ordered list of :class:`~relnav.rl.export.LinearRule`,
rule 0 = the goal) has the *regression property* when, for every rule ``i``,
running its action from any input where ``i`` is the active (first true) rule
eventually makes a higher rule ``j < i`` active (Nilsson §IV-A).  With no action
model at hand we measure it: run the program from random starts and record every
change of the active rule.  An *activation* of rule ``i`` ends

* ``up``:    the next active rule is higher (``j < i``) -- as required;
* ``down``:  the next active rule is lower (``j > i``) -- a violation;
* ``stuck``: the run hit its tick limit while ``i`` was active -- a violation.

:func:`empirical_model` turns the observed transitions into a propositional action
model (the format of :mod:`relnav.tr.analysis`) so the Prolog checker can be run
on it: binary inputs are the fluents, the valid states are the observed input
vectors, and each observed ``(state, action)`` has as effect the input vector
seen when the active rule changed (the most frequent one).
"""
from __future__ import annotations

from collections import Counter, defaultdict
from dataclasses import dataclass, field
from typing import Callable, Sequence

import numpy as np

from relnav.prolog_text import atom


@dataclass
class RegressionReport:
    """Per-rule activation outcomes and the observed (state, action) -> successor counts."""

    counts: dict = field(default_factory=dict)         # rule -> Counter(up/down/stuck)
    transitions: dict = field(default_factory=dict)    # (state tuple, action) -> Counter(succ)
    examples: dict = field(default_factory=dict)       # rule -> (kind, from, to) of a violation

    @property
    def violating_rules(self) -> list[int]:
        return sorted(i for i, c in self.counts.items() if c.get("down", 0) or c.get("stuck", 0))

    @property
    def holds(self) -> bool:
        return not self.violating_rules

    def as_dict(self) -> dict:
        return {"rules": {int(i): dict(c) for i, c in sorted(self.counts.items())},
                "violating_rules": self.violating_rules, "holds": self.holds}


def active_rule(rules, x, goal: Callable) -> int:
    """0 if ``goal(x)``, else 1 + the index of the first rule holding at ``x``."""
    if goal(x):
        return 0
    for k, r in enumerate(rules):
        if r.holds(x):
            return k + 1
    return len(rules) + 1


def empirical_regression(world, rules: Sequence, *, features: Callable, goal: Callable,
                         seeds, max_ticks: int = 1000) -> RegressionReport:
    """Run ``rules`` (goal first implied) from each seeded start and classify activations.

    Rule numbers in the report count the goal as rule 0 (so rule ``k`` is
    ``rules[k-1]``).
    """
    from relnav.rl.episodes import observe
    rep = RegressionReport()
    memo: dict = {}

    def rule_at(x):      # the rules are fixed, so the active rule is a function of x
        key = x.tobytes()
        k = memo.get(key)
        if k is None:
            k = active_rule(rules, x, goal)
            if len(memo) < 65536:
                memo[key] = k
        return k
    for s in seeds:
        _, info = world.reset(seed=int(s))
        x = observe(features, world, info)
        cur = rule_at(x)
        start_x = x
        t = 0
        while cur != 0 and t < max_ticks:
            _, _, _, truncated, info = world.step(rules[cur - 1].action)
            t += 1
            if not info.get("action_done", True):
                continue
            x = observe(features, world, info)
            nxt = rule_at(x)
            if nxt != cur:
                kind = "up" if nxt < cur else "down"
                rep.counts.setdefault(cur, Counter())[kind] += 1
                key = (tuple(int(v >= 0.5) for v in start_x), rules[cur - 1].action)
                rep.transitions.setdefault(key, Counter())[tuple(int(v >= 0.5) for v in x)] += 1
                if kind == "down":
                    rep.examples.setdefault(cur, (kind, start_x.tolist(), x.tolist()))
                cur, start_x = nxt, x
            if truncated:
                break
        if cur != 0:
            rep.counts.setdefault(cur, Counter())["stuck"] += 1
            rep.examples.setdefault(cur, ("stuck", start_x.tolist(), None))
    return rep


def _literals(state, names) -> str:
    return "(" + ", ".join(atom(n) if v else f"\\+ {atom(n)}" for n, v in zip(names, state)) + ")"


def empirical_model(rep: RegressionReport, names: Sequence[str]) -> str:
    """The observed transitions as an action-model file for :mod:`relnav.tr.analysis`."""
    states = sorted({k[0] for k in rep.transitions} |
                    {s for c in rep.transitions.values() for s in c})
    lines = ["% Empirical action model: observed input vectors and, per (state, action),",
             "% the most frequent input vector at which the active rule changed."]
    lines += [f"fluent({atom(n)})." for n in names]
    lines.append("constraint((" + " ; ".join(_literals(s, names) for s in states) + ")).")
    for (state, action), succ in sorted(rep.transitions.items()):
        nxt = succ.most_common(1)[0][0]
        add = [n for n, a, b in zip(names, state, nxt) if b and not a]
        dele = [n for n, a, b in zip(names, state, nxt) if a and not b]
        lines.append(f"action({atom(action)}, {_literals(state, names)}, "
                     f"[{', '.join(map(atom, add))}], [{', '.join(map(atom, dele))}]).")
    return "\n".join(lines) + "\n"


def prolog_check(program_text: str, model_text: str, workdir) -> dict:
    """Run :func:`relnav.tr.analysis.check_program` on texts (written under ``workdir``)."""
    from pathlib import Path

    from relnav.tr.analysis import check_program
    from relnav.tr.program import load_programs

    wd = Path(workdir)
    wd.mkdir(parents=True, exist_ok=True)
    (wd / "program.pl").write_text(program_text)
    (wd / "model.pl").write_text(model_text)
    rep = check_program(load_programs(wd / "program.pl"), wd / "model.pl")
    return {"regression_ok": rep.regression_ok, "complete": rep.complete,
            "violating_rules": rep.violating_rules(), "text": rep.text()}
