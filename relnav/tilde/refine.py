"""Candidate refinements of a node's query, from the modes and types of the settings.

A *literal* is a :class:`~relnav.prolog_text.Compound` (or an atom ``str``
for a 0-ary predicate) whose variables are ``Compound('$VAR', (i,))`` with
``i >= 1`` (index 0 is reserved for the hidden example key); that is also
the form sent to Prolog.  A *candidate* is a tuple of literals (one, or more
for conjunction modes and lookahead) plus the types of the new variables it
introduces.

Generation order (the tie-break order of the learner, see
:mod:`relnav.tilde.learner`): modes in file order; within a mode the
arguments left to right, for each input argument the existing variables in
order of introduction, then (for ``+-``) a new variable; constants in
sorted order; each candidate is followed by its lookahead extensions.
Duplicates and candidates made only of literals already in the query are
dropped.  Pure: the data's constants come in through ``constants``.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Iterator

from ..prolog_text import Compound
from .settings import COMPARISONS, Lookahead, Mode, ModeArg, ModeLit, Settings


def qvar(i: int) -> Compound:
    """The query variable number ``i``."""
    return Compound("$VAR", (i,))


def is_qvar(x: Any) -> bool:
    return isinstance(x, Compound) and x.name == "$VAR" and len(x.args) == 1


def lit_vars(lit: Any) -> list[int]:
    if isinstance(lit, Compound):
        return [a.args[0] for a in lit.args if is_qvar(a)]
    return []


@dataclass
class Context:
    """What a node's query offers to refinements.

    ``var_types`` maps the variables of the yes-path (in order of
    introduction) to their types; ``mode_uses`` counts the mode instances
    in the path; ``path`` is the set of its literals; ``next_var`` the
    first free variable number.
    """

    var_types: dict[int, str] = field(default_factory=dict)
    mode_uses: dict[int, int] = field(default_factory=dict)
    path: frozenset = frozenset()
    next_var: int = 1


@dataclass(frozen=True)
class Candidate:
    lits: tuple
    new_vars: tuple[tuple[int, str], ...]   # (var, type) introduced, in order
    mode: int                                # index into settings.modes (-1: lookahead only)


def _compatible(t1: str, t2: str) -> bool:
    return t1 == t2 or t1 == "any" or t2 == "any"


def _arg_type(settings: Settings, lit: ModeLit, pos: int, arg: ModeArg) -> str:
    if arg.type:
        return arg.type
    if lit.name in COMPARISONS:
        return "any"
    return settings.type_of(lit.name, lit.arity, pos)


ConstFn = Callable[[str, int, int], list]      # (name, arity, pos0) -> constants
ThreshFn = Callable[[str], list]               # type -> numeric thresholds


def candidates(settings: Settings, ctx: Context, constants: ConstFn,
               thresholds: ThreshFn) -> list[Candidate]:
    """All candidate refinements of a node (see module docstring for the order)."""
    out: list[Candidate] = []
    seen: set = set()
    for mi, mode in enumerate(settings.modes):
        if mode.max_occ is not None and ctx.mode_uses.get(mi, 0) >= mode.max_occ:
            continue
        for lits, new in _instances(settings, mode.lits, ctx.var_types, ctx.next_var, {},
                                    constants, thresholds):
            base = Candidate(tuple(lits), tuple(new), mi)
            for cand in [base] + list(_lookaheads(settings, base, ctx, constants, thresholds,
                                                  settings.max_lookahead)):
                key = cand.lits
                if key in seen or all(l in ctx.path for l in cand.lits):
                    continue
                if len(set(cand.lits)) < len(cand.lits):
                    continue
                seen.add(key)
                out.append(cand)
    return out


def _instances(settings: Settings, mlits: tuple[ModeLit, ...], var_types: dict[int, str],
               next_var: int, env: dict[str, Any], constants: ConstFn,
               thresholds: ThreshFn) -> Iterator[tuple[list, list]]:
    """Instances of a conjunction of mode literals: (literals, new (var, type) pairs)."""
    if not mlits:
        yield [], []
        return
    first, rest = mlits[0], mlits[1:]
    for args, env1, new1, nv1 in _args(settings, first, 0, var_types, next_var, env, constants,
                                       thresholds):
        lit = Compound(first.name, tuple(args)) if first.args else first.name
        vt = dict(var_types)
        vt.update(dict(new1))
        for lits, new2 in _instances(settings, rest, vt, nv1, env1, constants, thresholds):
            yield [lit] + lits, new1 + new2


def _args(settings: Settings, lit: ModeLit, pos: int, var_types: dict[int, str], next_var: int,
          env: dict[str, Any], constants: ConstFn, thresholds: ThreshFn):
    if pos == len(lit.args):
        yield [], env, [], next_var
        return
    arg = lit.args[pos]
    typ = _arg_type(settings, lit, pos, arg)
    if lit.name in COMPARISONS and pos == 1 and arg.kind == "#" and arg.consts is None:
        # threshold of a comparison: values of the compared variable's type
        left = lit.args[0]
        ltype = "any"
        if left.name and left.name in env and is_qvar(env[left.name]):
            ltype = var_types.get(env[left.name].args[0], "any")
        options = [(c, None) for c in thresholds(ltype)]
    else:
        options = list(_options(arg, typ, var_types, next_var, env, lambda: constants(lit.name, lit.arity, pos)))
    for value, newvar in options:
        env1 = env
        if arg.name and arg.kind != "same" and arg.name != "_":
            env1 = dict(env)
            env1[arg.name] = value
        new = [(newvar, typ)] if newvar is not None else []
        nv = next_var + (1 if newvar is not None else 0)
        vt = var_types
        if newvar is not None:
            vt = dict(var_types)
            vt[newvar] = typ
        for rest, env2, new2, nv2 in _args(settings, lit, pos + 1, vt, nv, env1, constants,
                                           thresholds):
            yield [value] + rest, env2, new + new2, nv2


def _options(arg: ModeArg, typ: str, var_types: dict[int, str], next_var: int,
             env: dict[str, Any], consts: Callable[[], list]):
    """(value, new-variable-number-or-None) choices for one mode argument."""
    if arg.kind == "const":
        yield arg.value, None
        return
    if arg.kind == "#":
        for c in (arg.consts if arg.consts is not None else consts()):
            yield c, None
        return
    if arg.name and arg.name != "_" and arg.name in env:
        yield env[arg.name], None
        return
    if arg.kind in ("+", "+-", "same"):
        for v, t in var_types.items():
            if _compatible(t, typ):
                yield qvar(v), None
    if arg.kind in ("-", "+-", "same"):
        yield qvar(next_var), next_var


def _lookaheads(settings: Settings, cand: Candidate, ctx: Context, constants: ConstFn,
                thresholds: ThreshFn, depth: int) -> Iterator[Candidate]:
    if depth <= 0 or not settings.lookaheads:
        return
    last = cand.lits[-1]
    lname, largs = (last.name, last.args) if isinstance(last, Compound) else (last, ())
    for la in settings.lookaheads:
        if la.trigger != lname or la.trigger_arity != len(largs):
            continue
        env = {v: largs[i] for i, v in enumerate(la.trigger_vars) if v}
        vt = dict(ctx.var_types)
        vt.update(dict(cand.new_vars))
        nv = max([ctx.next_var - 1] + [v for v, _ in cand.new_vars]) + 1
        for lits, new in _instances(settings, la.then, vt, nv, env, constants, thresholds):
            ext = Candidate(cand.lits + tuple(lits), cand.new_vars + tuple(new), cand.mode)
            yield ext
            yield from _lookaheads(settings, ext, ctx, constants, thresholds, depth - 1)


def lit_text(lit: Any, names: dict[int, str]) -> str:
    """ACE's way of writing a literal: ``not_replaceable(A)``, no spaces."""
    from ..prolog_text import term

    if isinstance(lit, str):
        return term(lit)
    if lit.name in COMPARISONS and len(lit.args) == 2:
        return f"{_arg_text(lit.args[0], names)}{lit.name}{_arg_text(lit.args[1], names)}"
    return term(lit.name) + "(" + ",".join(_arg_text(a, names) for a in lit.args) + ")"


def _arg_text(a: Any, names: dict[int, str]) -> str:
    from ..prolog_text import term

    if is_qvar(a):
        return names.get(a.args[0], "_" if a.args[0] >= 10_000 else f"V{a.args[0]}")
    if isinstance(a, Compound):
        return term(a.name) + "(" + ",".join(_arg_text(x, names) for x in a.args) + ")"
    return term(a)


def var_name(i: int) -> str:
    """A, B, ..., Z, A1, ..., as SWI-Prolog's numbervars (i from 0)."""
    letter = chr(ord("A") + i % 26)
    return letter if i < 26 else f"{letter}{i // 26}"
