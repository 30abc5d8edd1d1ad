"""Regression property and completeness of a T-R program against an action model.

The checks run in Prolog (``tr_check_regression/4``, ``tr_check_complete/4`` in
``prolog/relnav_tr.pl``); this module loads and validates the model file and
turns the answers into a :class:`Report`.

Action model file (facts only, read safely)::

    fluent(F).                    % a propositional or ground fact of a state
    constraint(Condition).        % every valid state satisfies it
    init([F, ...]).               % optional initial states (reachability)
    action(Name, Pre, Add, Del).  % one conditional effect of action Name

Semantics.  States are the subsets of the fluents that satisfy every constraint
(enumerated: keep models small).  Applying action ``A`` in state ``S`` applies
the effects of every ``action(A, Pre, Add, Del)`` whose ``Pre`` holds in ``S``;
``A`` is inapplicable when none does.  A durative action is modelled by its
*eventual* effect under continuous execution.

*Regression*: for every valid state in which rule ``i`` is the **active** rule
(the first true one) and its action is ``durative(A)``/``ballistic(A)``, the
successor state must be valid and make some rule ``j < i`` true.  A rule is
reported once per violating state.  ``call(P)`` rules are checked only when the
model has an action named ``P``; otherwise they are listed as unchecked.

*Completeness*: every valid state (and every state reachable from the
``init/1`` states) makes some condition true.

*Percepts*.  A belief atom of a condition that is no percept of the world is
silently false (a misspelt percept is not an error of the file format).  The
check names each such atom as a warning (:attr:`Report.warnings`, with the
program file's line), against the model's percepts: the functors of its
fluents, or of the facts of its states and initial states
(:func:`model_percepts`).  :class:`PerceptWarnings` does the same once for a run,
against the names of the world's first percepts.

Explicit models (relational domains, e.g. a building; see
:func:`relnav.navigation.tr_program.navigation_model`) list their states instead::

    state(Id, [Fact, ...]).       % every valid state
    next(Id, Action, Id1).        % the ground Action leads from Id to Id1
    init([Fact, ...]).            % optional

A model is propositional (``fluent/1``, ``constraint/1``, ``action/4``) or explicit
(``state/2``, ``next/3``), not both.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Any

from relnav.errors import InputError, ResourceLimitError
from relnav.prolog_text import Compound, functor_args, term
from relnav.tr.program import ProgramSet, called_atoms, check_condition, normalize

MODEL_FACTS = {("fluent", 1), ("constraint", 1), ("init", 1), ("action", 4),
               ("state", 2), ("next", 3)}


@dataclass(frozen=True)
class Violation:
    rule: int
    action: str
    state: tuple
    reason: str
    successor: tuple | None = None
    successor_rule: int | None = None
    line: int | None = None

    def __str__(self) -> str:
        where = f"line {self.line}: " if self.line else ""
        s = f"{where}rule {self.rule} ({self.action}) in state {{{', '.join(self.state)}}}: "
        if self.reason == "inapplicable":
            return s + "the action is not applicable"
        if self.reason == "invalid_successor":
            return s + f"leads to an invalid state {{{', '.join(self.successor)}}}"
        k = "no rule" if self.successor_rule is None else f"rule {self.successor_rule}"
        return s + (f"leads to {{{', '.join(self.successor)}}} where {k} is active, "
                    "not a higher one")


@dataclass
class Report:
    program: str
    violations: list = field(default_factory=list)
    unchecked: list = field(default_factory=list)
    uncovered: list = field(default_factory=list)   # (mode, state)
    #: condition atoms that are no percept of the model ("FILE:LINE: ..." texts)
    warnings: list = field(default_factory=list)

    @property
    def regression_ok(self) -> bool:
        return not self.violations

    @property
    def complete(self) -> bool:
        return not self.uncovered

    def violating_rules(self) -> list[int]:
        return sorted({v.rule for v in self.violations})

    def text(self) -> str:
        lines = [f"T-R program {self.program}:",
                 "  regression property: " + ("holds" if self.regression_ok else
                                              f"VIOLATED by rules {self.violating_rules()}")]
        lines += ["    " + str(v) for v in self.violations]
        lines += [f"    rule {i} ({a}): not checked (no model action)" for i, a in self.unchecked]
        lines.append("  completeness: " + ("every state is covered" if self.complete else
                                           f"{len(self.uncovered)} uncovered states"))
        lines += [f"    {mode}: {{{', '.join(s)}}}" for mode, s in self.uncovered[:20]]
        return "\n".join(lines)


class ModelFacts(list):
    """The facts of a model file (a list), with the file's ``path`` and each fact's ``lines``."""

    path: str | None = None
    lines: list


def load_model(path: str | os.PathLike, *, engine=None) -> list:
    """Read and validate an action model file; returns its facts (a :class:`ModelFacts`)."""
    eng = engine or _engine()
    facts = ModelFacts()
    facts.path, facts.lines = str(path), []
    for t in eng.read_file(path):
        value = normalize(t.term)
        try:
            name, args = functor_args(value)
        except TypeError:
            name, args = None, ()
        if (name, len(args)) not in MODEL_FACTS:
            raise InputError("an action model has only fluent/1, constraint/1, init/1 and "
                             "action/4 facts (propositional) or state/2, next/3 and init/1 "
                             "facts (explicit)", path=str(path), line=t.line, term=t.text)
        try:
            if name == "constraint":
                check_condition(args[0])
            elif name == "action":
                check_condition(args[1])
                if not (isinstance(args[2], list) and isinstance(args[3], list)):
                    raise ValueError("Add and Del of action/4 must be lists")
            elif name in ("init", "state") and not isinstance(args[-1], list):
                raise ValueError(f"{name}/{len(args)} needs a list of facts")
        except ValueError as exc:
            raise InputError(str(exc), path=str(path), line=t.line, term=t.text) from None
        facts.append(value)
        facts.lines.append(t.line)
    kinds = {functor_args(f)[0] for f in facts}
    if "state" in kinds and kinds & {"fluent", "constraint", "action"}:
        raise InputError("the action model mixes explicit states (state/2) with fluent/1, "
                         "constraint/1 or action/4", path=str(path))
    if not kinds & {"fluent", "state"}:
        raise InputError("the action model declares no fluent/1 (or state/2)", path=str(path))
    return facts


def check_program(programs: ProgramSet, model: str | os.PathLike | list, root: Any = None, *,
                  engine=None, percepts: set[tuple[str, int]] | None = None) -> Report:
    """Check the regression property and completeness of program ``root`` (default: the
    only or first program of the set) against ``model`` (a path or its facts).

    The report warns about condition atoms that are not ``percepts`` (default: the
    model's, :func:`model_percepts`; for a building's model, say, the navigation
    domain's, :func:`building_percepts`, so that a label the building lacks is no
    warning)."""
    eng = engine or _engine()
    if root is None:
        root = next(iter(programs.programs.values())).head
    facts = load_model(model, engine=eng) if not isinstance(model, list) else model
    pm, mm = eng.new_module("trchk"), eng.new_module("trmodel")
    try:
        eng.set_facts(pm, programs.facts())
        eng.set_facts(mm, facts)
        # A model without a valid state would make both checks hold vacuously.
        try:
            row = eng.once("relnav_tr:tr_model_states(MM, all, Ss), length(Ss, N), "
                           "( N =:= 0 -> Vs = [], Us = [] "
                           "; relnav_tr:tr_check_regression(PM, MM, Root, Vs), "
                           "relnav_tr:tr_check_complete(PM, MM, Root, Us) )", PM=pm, MM=mm, Root=root)
        except ResourceLimitError as exc:
            what = "inference" if exc.limit == "inferences" else "wall-clock"
            raise ResourceLimitError(f"checking {term(root)} against the model hit the {what} limit: "
                                     "a condition takes too long in some state, or the model has "
                                     "too many states", limit=exc.limit, path=programs.path) from None
    finally:
        eng.clear_module(pm)
        eng.clear_module(mm)
    if row["N"] == 0:
        _no_states(facts, eng)
    prog = programs.programs[(functor_args(root)[0], len(functor_args(root)[1]))]
    lines = {r.index: r.line for r in prog.rules}
    rep = Report(term(root))
    for v in row["Vs"]:
        v = normalize(v)
        if v.name == "unchecked":
            rep.unchecked.append((v.args[0], term(v.args[1])))
            continue
        i, act, state, reason = v.args
        succ, k = None, None
        if isinstance(reason, Compound):
            succ = tuple(term(f) for f in reason.args[0])
            if reason.name == "no_higher":
                k = None if reason.args[1] == "none" else reason.args[1]
            reason = reason.name
        rep.violations.append(Violation(i, term(act), tuple(term(f) for f in state), reason,
                                        succ, k, lines.get(i)))
    rep.uncovered = [(u.args[0], tuple(term(f) for f in u.args[1])) for u in map(normalize, row["Us"])]
    what = f"the model {facts.path}" if getattr(facts, "path", None) else "the model"
    if percepts is None:
        percepts = model_percepts(facts)
    else:
        what = "the navigation domain"
    rep.warnings = unknown_atoms(programs, percepts, what)
    return rep


def model_percepts(facts: list) -> set[tuple[str, int]]:
    """The percepts a model's states are made of, as (name, arity): the functors of its
    ``fluent/1`` facts, or of the facts in its ``state/2`` and ``init/1`` lists."""
    out: set = set()
    for f in facts:
        name, args = functor_args(f)
        items = ([args[0]] if name == "fluent" else args[-1] if name in ("state", "init") else [])
        for x in items if isinstance(items, list) else ():
            if isinstance(x, (str, Compound)):
                n, a = functor_args(x)
                out.add((n, len(a)))
    return out


def building_percepts() -> set[tuple[str, int]]:
    """The percepts of the navigation domain (a policy state, see a policy file's header):
    ``in/1``, ``con/2``, ``floor/2`` and one ``Label/1`` per place label."""
    from relnav.world import LABELS

    return {("in", 1), ("con", 2), ("floor", 2)} | {(label, 1) for label in LABELS}


def percept_names(percepts: Any) -> set[tuple[str, int]] | None:
    """The belief atoms a tick's percepts (a dict, see
    :func:`relnav.tr.program.percept_facts`) can give, as (name, arity): ``name/0`` for
    a boolean, ``val/2`` for a number or a boolean, ``name/1`` for a term.  ``None``
    for percepts given as facts (their set may change from tick to tick)."""
    if not isinstance(percepts, dict):
        return None
    out: set = set()
    for k, v in percepts.items():
        if hasattr(v, "item"):
            v = v.item()
        if isinstance(v, bool):
            out.update({(k, 0), ("val", 2)})
        elif isinstance(v, (int, float)):
            out.add(("val", 2))
        else:
            out.add((k, 1))
    return out


def unknown_atoms(programs: ProgramSet, percepts: set[tuple[str, int]], what: str) -> list[str]:
    """One warning per rule (or ``tr_define/2``) and condition atom that is neither
    defined in the file nor one of ``percepts``: such an atom never holds.  The texts
    name the program file and line (``what`` names the percepts' source)."""
    defined = {(functor_args(f.args[0])[0], len(functor_args(f.args[0])[1]))
               for f in programs.extra if getattr(f, "name", None) == "tr_define"}
    known = sorted(f"{n}/{a}" for n, a in percepts)
    shown = ", ".join(known[:12]) + (", ..." if len(known) > 12 else "")
    path = programs.path or "<program>"
    out: list[str] = []

    def check(cond, line, where):
        for n, a in sorted(called_atoms(cond)):
            if (n, a) not in defined and (n, a) not in percepts:
                at = f"{path}:{line}" if line else path
                out.append(f"{at}: {n}/{a} in the condition of {where} is not a percept of {what} "
                           f"(percepts: {shown or 'none'}) and not defined by tr_define/2, so it "
                           "never holds")

    for prog in programs.programs.values():
        for r in prog.rules:
            check(r.condition, r.line, f"rule {r.index} of {term(prog.head)}")
    lines = getattr(programs, "define_lines", {})
    for f in programs.extra:
        if getattr(f, "name", None) == "tr_define":
            n, a = functor_args(f.args[0])
            check(f.args[1], lines.get((n, len(a))), f"the definition of {n}/{len(a)}")
    return out


class PerceptWarnings:
    """A T-R world (:class:`relnav.tr.interpreter.TRWorld`) that passes ``world`` through
    and, at its first percepts, calls ``warn(text)`` once for every condition atom of
    ``programs`` that is not one of them (:func:`unknown_atoms`; percepts given as
    facts, not as a dict, are not checked)."""

    def __init__(self, world, programs: ProgramSet, warn, what: str = "the world"):
        self.world, self.programs, self.warn, self.what = world, programs, warn, what
        self._first = True

    def percepts(self):
        p = self.world.percepts()
        if self._first:
            self._first = False
            names = percept_names(p)
            if names is not None:
                for w in unknown_atoms(self.programs, names, self.what):
                    self.warn(w)
        return p

    def execute(self, action) -> bool:
        return self.world.execute(action)


def _no_states(facts: list, eng) -> None:
    """The :class:`InputError` for a model in which no state is valid: it names the
    first constraint that no set of fluents satisfies on its own, if there is one."""
    path = getattr(facts, "path", None)
    lines = getattr(facts, "lines", None) or [None] * len(facts)
    cons = [(f, ln) for f, ln in zip(facts, lines) if functor_args(f)[0] == "constraint"]
    if not cons:
        raise InputError("the model has no state (no state/2 fact, or no fluent/1 fact)", path=path)
    fluents = [f for f in facts if functor_args(f)[0] == "fluent"]
    for c, ln in cons:
        mm = eng.new_module("trcons")
        try:
            eng.set_facts(mm, fluents + [c])
            n = eng.once("relnav_tr:tr_model_states(MM, all, Ss), length(Ss, N)", MM=mm)["N"]
        finally:
            eng.clear_module(mm)
        if n == 0:
            raise InputError("no state satisfies this constraint, so no state of the model is valid "
                             "and neither regression nor completeness can be checked",
                             path=path, line=ln, term=term(c))
    where = ", ".join(str(ln) for _, ln in cons if ln is not None)
    raise InputError("no state of the model is valid: its constraint/1 facts"
                     + (f" (lines {where})" if where else "") + " together exclude every set of "
                     "fluents, so neither regression nor completeness can be checked",
                     path=path, line=cons[-1][1])


def _engine():
    from relnav.bridge import get_engine
    return get_engine()
