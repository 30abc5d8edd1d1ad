"""T-R programs as data: the file format, loading (safe) and validation.

File format
-----------
A T-R program file is a Prolog data file of facts only (no directives, no
clauses with bodies), read with the bridge's safe reader (nothing in it runs):

.. code-block:: prolog

    % tr_program(Head): declares a program; Head is Name or Name(Param, ...).
    tr_program(grab_bar).
    tr_program(goto(X)).

    % tr_rule(Head, Index, Condition, Action): rule Index of program Head.
    % Rules are scanned by increasing Index; the first true condition wins.
    tr_rule(grab_bar, 1, grabbing, nil).
    tr_rule(grab_bar, 2, (at_bar, facing_bar), ballistic(grab)).
    tr_rule(grab_bar, 3, facing_bar, durative(move)).
    tr_rule(goto(X), 1, at(X), nil).
    tr_rule(deliver(X), 2, holding(X), call(goto(X))).

    % optional, for learned programs with nearest-neighbour conditions nn(Name, Rank):
    tr_features(Name, [FeatureName, ...]).
    tr_proto(Name, Rank, [Number, ...]).
    tr_doc(Name, "free text").

    % optional background knowledge: a defined predicate, one fact per clause
    tr_define(lowestconnected(A, B), (con(A, B), main(B))).

*Variables.*  Each fact is its own clause, so a variable is local to its rule.
The rule's head is unified with the call (``goto(X)`` called as ``goto(r3)``
binds ``X = r3``); the condition may bind further variables; all bindings flow
into the action and into called programs.

*Conditions* are conjunctions ``(A, B)``, disjunctions ``(A ; B)``,
if-then-else, negation ``\\+ A``, ``true``/``fail``, comparisons and arithmetic
(``<, >, =<, >=, =:=, =\\=, is``; without the random functions ``random/1`` and
``random_float``, as relnav's seed does not set Prolog's generator), ``=``, ``\\=``,
``==``, ``\\==``, ``member/2``, ``between/3``, ``nn(Name, Rank)``, ``aggregate_all(Spec, Goal, R)``
(``Spec`` one of ``count``, ``sum(E)``, ``max(E)``, ``min(E)``, ``bag(E)``,
``set(E)``), *defined atoms* (their predicate has ``tr_define(Head, Body)``
facts: true when a body, itself a condition, holds) and *belief atoms* (any
other atom or compound), which are looked up in the robot's belief store.  A
condition may not be module-qualified (``M:G`` or ``G@M``, ``:`` and ``@`` of any
arity) nor a meta-call of Prolog (``call/N``, ``once/1``, ``ignore/1``,
``findall/3``, ``forall/2``, ``*->``, ``|``, ``^``, ``{}``): the file is
refused, naming the line and the condition.  They are
evaluated by a meta-interpreter in ``prolog/relnav_tr.pl``: a condition can
never run arbitrary code.

*Percepts* (the convention used by the interpreter's belief store): a percept
``name`` with a boolean value is the atom fact ``name`` when true; every
numeric or boolean percept is also ``val(name, Number)``; a percept given
already as a term (atom or compound) is stored as is.

*Actions*: ``nil`` (the goal rule), ``durative(A)`` (runs while its rule stays
active), ``ballistic(A)`` (runs to completion once started), ``call(Head)``
(a call of another T-R program of the same file).

Validation errors are :class:`~relnav.errors.InputError` naming file:line and
the offending term.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable

from relnav.errors import InputError, UnsafeInputError
from relnav.prolog_text import Compound, Var, functor_args, term

ACTION_KINDS = ("durative", "ballistic", "call")
CONTROL = {(",", 2), (";", 2), ("->", 2), ("\\+", 1), ("not", 1)}
BUILTIN = {("<", 2), (">", 2), ("=<", 2), (">=", 2), ("=:=", 2), ("=\\=", 2), ("is", 2),
           ("=", 2), ("\\=", 2), ("==", 2), ("\\==", 2), ("member", 2), ("between", 3),
           ("nn", 2), ("aggregate_all", 3), ("true", 0), ("fail", 0), ("false", 0)}
KNOWN = ("tr_program", "tr_rule", "tr_features", "tr_proto", "tr_doc", "tr_define")
AGGREGATES = {("count", 0), ("sum", 1), ("max", 1), ("min", 1), ("bag", 1), ("set", 1)}
# Names a condition may not use as belief atoms: a module qualification (M:G, G@M, of any
# arity) would make the belief lookup reach M's predicates, and Prolog's meta-calls would
# read as belief atoms that are never true while looking like goals.
QUALIFIERS = {":", "@"}
META_CALLS = {"call"}
META_CONTROL = {("once", 1), ("ignore", 1), ("findall", 3), ("findall", 4), ("forall", 2),
                ("*->", 2), ("|", 2), ("^", 2), ("{}", 1), ("$", 1)}


@dataclass(frozen=True)
class Action:
    """``kind`` is ``nil``, ``durative``, ``ballistic`` or ``call``; ``term`` the action."""

    kind: str
    term: Any = None

    def to_term(self) -> Any:
        return "nil" if self.kind == "nil" else Compound(self.kind, (self.term,))

    def __str__(self) -> str:
        return term(self.to_term())


@dataclass(frozen=True)
class Rule:
    head: Any
    index: int
    condition: Any
    action: Action
    line: int | None = None
    text: str | None = None


@dataclass
class Program:
    """A named T-R program: its declared ``head`` and its rules in scan order."""

    head: Any
    rules: list = field(default_factory=list)
    line: int | None = None

    @property
    def key(self) -> tuple[str, int]:
        name, args = functor_args(self.head)
        return name, len(args)


@dataclass
class ProgramSet:
    """All programs of one file (calls resolve within the set)."""

    programs: dict = field(default_factory=dict)      # (name, arity) -> Program
    extra: list = field(default_factory=list)         # tr_features / tr_proto / tr_doc facts
    path: str | None = None

    def __getitem__(self, key) -> Program:
        if isinstance(key, str):
            matches = [p for k, p in self.programs.items() if k[0] == key]
            if len(matches) != 1:
                raise KeyError(key)
            return matches[0]
        return self.programs[key]

    def facts(self) -> list:
        """The set as Prolog facts (rules in scan order) for a program module."""
        out: list = []
        for p in self.programs.values():
            out.append(Compound("tr_program", (p.head,)))
        for p in self.programs.values():
            for r in p.rules:
                out.append(Compound("tr_rule", (r.head, r.index, r.condition, r.action.to_term())))
        out.extend(self.extra)
        return out

    def to_text(self) -> str:
        """The set written back in the file format (canonical Prolog syntax)."""
        return "".join(term(f) + ".\n" for f in self.facts())


def load_programs(path: str | os.PathLike, *, engine=None) -> ProgramSet:
    """Read and validate a T-R program file (safe: nothing in it is executed)."""
    eng = engine or _engine()
    terms = eng.read_file(path)
    return parse_terms(((t.term, t.line, t.text) for t in terms), path=str(path))


def load_programs_text(text: str, *, name: str = "<text>", engine=None) -> ProgramSet:
    """As :func:`load_programs` on program text."""
    eng = engine or _engine()
    terms = eng.read_text(text, name=name)
    return parse_terms(((t.term, t.line, t.text) for t in terms), path=name)


def _engine():
    from relnav.bridge import get_engine
    return get_engine()


def parse_terms(items: Iterable[tuple[Any, int | None, str | None]], *,
                path: str | None = None) -> ProgramSet:
    """Validate decoded facts ``(term, line, text)`` into a :class:`ProgramSet`."""
    ps = ProgramSet(path=path)
    rules: list[tuple[Rule, int | None, str | None]] = []
    nn_refs: list = []
    define_lines: dict = {}
    for t, line, text in items:
        t = normalize(t)
        def err(msg, _line=line, _text=text):
            cls = UnsafeInputError if isinstance(msg, UnsafeCondition) else InputError
            return cls(str(msg), path=path, line=_line, term=_text or _safe_text(t))
        if not isinstance(t, (Compound, str)):
            raise err("expected a tr_program/1, tr_rule/4, tr_features/2, tr_proto/3 or tr_doc/2 fact")
        name, args = functor_args(t)
        if name == "tr_program" and len(args) == 1:
            head = args[0]
            if not isinstance(head, (str, Compound)):
                raise err("tr_program/1 needs a program name or Name(Params...)")
            p = Program(head, line=line)
            if p.key in ps.programs:
                raise err(f"program {p.key[0]}/{p.key[1]} declared twice")
            ps.programs[p.key] = p
        elif name == "tr_rule" and len(args) == 4:
            head, index, cond, act = args
            if not isinstance(head, (str, Compound)):
                raise err("the first argument of tr_rule/4 must be a program head")
            if not isinstance(index, int) or isinstance(index, bool) or index < 1:
                raise err("the rule index must be a positive integer")
            try:
                refs = condition_refs(cond)
                action = parse_action(act)
            except ValueError as exc:
                raise err(exc) from None
            nn_refs += [(ref, line, text) for ref in refs]
            rules.append((Rule(head, index, cond, action, line, text), line, text))
        elif name == "tr_define" and len(args) == 2:
            if not isinstance(args[0], (str, Compound)):
                raise err("tr_define/2 needs a predicate head (an atom or compound)")
            dkey = (functor_args(args[0])[0], len(functor_args(args[0])[1]))
            if dkey in BUILTIN | CONTROL | META_CONTROL or dkey[0] in QUALIFIERS | META_CALLS:
                raise err(f"tr_define/2 cannot redefine {functor_args(args[0])[0]}")
            try:
                nn_refs += [(ref, line, text) for ref in condition_refs(args[1])]
            except ValueError as exc:
                raise err(exc) from None
            ps.extra.append(t)
            dname, dargs = functor_args(args[0])
            define_lines.setdefault((dname, len(dargs)), line)
        elif name in ("tr_features", "tr_proto", "tr_doc") and len(args) in (2, 3):
            if name == "tr_features" and not (len(args) == 2 and isinstance(args[1], list)):
                raise err("tr_features/2 needs a program name and a list of feature names")
            if name == "tr_proto" and not (len(args) == 3 and isinstance(args[1], int)
                                           and isinstance(args[2], list)
                                           and all(isinstance(v, (int, float)) for v in args[2])):
                raise err("tr_proto/3 needs a program name, a rank and a list of numbers")
            ps.extra.append(t)
        else:
            raise err(f"unknown fact {name}/{len(args)}; a T-R program file has only "
                      + ", ".join(KNOWN) + " facts")
    for rule, line, text in rules:
        key = (functor_args(rule.head)[0], len(functor_args(rule.head)[1]))
        if key not in ps.programs:
            raise InputError(f"rule of undeclared program {key[0]}/{key[1]} "
                             f"(add tr_program({term(rule.head)}))", path=path, line=line, term=text)
        prog = ps.programs[key]
        if any(r.index == rule.index for r in prog.rules):
            raise InputError(f"program {key[0]}/{key[1]} has two rules with index {rule.index}",
                             path=path, line=line, term=text)
        prog.rules.append(rule)
    ps.define_lines = define_lines
    _check_definitions_not_recursive(ps, path)
    if not ps.programs:
        raise InputError("no T-R program: the file declares no tr_program/1 (an empty or "
                         "comment-only file is not a program)", path=path)
    features = {f.args[0] for f in ps.extra if f.name == "tr_features"}
    protos = {(f.args[0], f.args[1]) for f in ps.extra if f.name == "tr_proto"}
    for (nm, rank), line, text in nn_refs:
        if nm not in features:
            raise InputError(f"nn({term(nm)}, {rank}) names no features: the file has no "
                             f"tr_features({term(nm)}, [...]) fact", path=path, line=line, term=text)
        if (nm, rank) not in protos:
            raise InputError(f"nn({term(nm)}, {rank}) names no prototype: the file has no "
                             f"tr_proto({term(nm)}, {rank}, [...]) fact", path=path, line=line, term=text)
    for prog in ps.programs.values():
        prog.rules.sort(key=lambda r: r.index)
        for r in prog.rules:
            if r.action.kind == "call":
                k = functor_args(r.action.term)
                if (k[0], len(k[1])) not in ps.programs:
                    raise InputError(f"call of undeclared program {k[0]}/{len(k[1])}",
                                     path=path, line=r.line, term=r.text)
    return ps


def called_atoms(cond: Any) -> set[tuple[str, int]]:
    """The (name, arity) of every atom a condition calls that is not control or built-in:
    its belief and defined atoms."""
    out: set = set()
    stack = [cond]
    while stack:
        c = stack.pop()
        if not isinstance(c, (str, Compound)):
            continue
        name, args = functor_args(c)
        if (name, len(args)) in CONTROL:
            stack.extend(args)
        elif (name, len(args)) == ("aggregate_all", 3):
            stack.append(args[1])
        elif (name, len(args)) not in BUILTIN:
            out.add((name, len(args)))
    return out


def _check_definitions_not_recursive(ps: "ProgramSet", path: str | None) -> None:
    """:class:`InputError` at the line of a ``tr_define/2`` that reaches itself: the
    conditions' meta-interpreter would never end on a recursive definition."""
    defs: dict = {}
    for f in ps.extra:
        if f.name == "tr_define":
            name, args = functor_args(f.args[0])
            defs.setdefault((name, len(args)), set()).update(called_atoms(f.args[1]))
    for start in defs:
        seen, stack = set(), list(defs[start])
        while stack:
            k = stack.pop()
            if k == start:
                raise InputError(f"tr_define of {start[0]}/{start[1]} is recursive (it calls itself, "
                                 "directly or through other definitions); conditions must end",
                                 path=path, line=getattr(ps, "define_lines", {}).get(start))
            if k in defs and k not in seen:
                seen.add(k)
                stack.extend(defs[k])


def normalize(value: Any) -> Any:
    """Undo the JSON decoding of the atoms ``true``/``false``/``null`` as Python values.

    Iterative (no recursion), so terms as deep as the reader allows are fine."""
    special = {True: "true", False: "false", None: "null"}
    if not isinstance(value, (Compound, list)):
        return special.get(value, value) if isinstance(value, bool) or value is None else value
    # post-order rebuild with an explicit stack of (node, children-done)
    out: list = []
    stack: list = [(value, False)]
    while stack:
        node, done = stack.pop()
        if isinstance(node, (Compound, list)):
            kids = node.args if isinstance(node, Compound) else node
            if not done:
                stack.append((node, True))
                stack.extend((k, False) for k in reversed(kids))
                continue
            n = len(kids)
            vals = out[len(out) - n:] if n else []
            del out[len(out) - n:]
            out.append(Compound(node.name, tuple(vals)) if isinstance(node, Compound) else vals)
        elif isinstance(node, bool) or node is None:
            out.append(special[node])
        else:
            out.append(node)
    return out[0]


def parse_action(act: Any) -> Action:
    """An :class:`Action` from its term; ``ValueError`` for anything else."""
    if act == "nil":
        return Action("nil")
    if isinstance(act, Compound) and act.name in ACTION_KINDS and len(act.args) == 1:
        inner = act.args[0]
        if not isinstance(inner, (str, Compound)):
            raise ValueError(f"the action of {act.name}/1 must be an atom or compound")
        return Action(act.name, inner)
    raise ValueError("an action must be nil, durative(A), ballistic(A) or call(Program)")


def check_condition(cond: Any) -> None:
    """``ValueError`` unless ``cond`` is a condition of the file format."""
    condition_refs(cond)


class UnsafeCondition(ValueError):
    """A condition that could reach code outside the format (a module-qualified goal, a
    meta-call); the loader reports it as :class:`~relnav.errors.UnsafeInputError`."""


def condition_refs(cond: Any) -> set[tuple[str, Any]]:
    """Check ``cond`` (``ValueError`` unless it is a condition of the file format) and
    return the ``nn(Name, Rank)`` references in it as ``(Name, Rank)`` pairs.

    Iterative, so conjunctions of any length and depth are fine."""
    refs: set = set()
    stack = [cond]
    while stack:
        c = stack.pop()
        if isinstance(c, Var):
            raise ValueError(f"a variable ({c.name}) cannot stand as a condition")
        if isinstance(c, (int, float)) or isinstance(c, list):
            raise ValueError(f"not a condition: {_safe_text(c)[:200]}")
        name, args = functor_args(c)
        if (name, len(args)) in CONTROL:
            stack.extend(args)
        elif name in QUALIFIERS:
            raise UnsafeCondition(f"the condition {_safe_text(c)[:200]} is module-qualified ({name}/"
                             f"{len(args)}), which could reach a predicate of any module; a "
                             "condition names belief atoms, defined atoms and the format's "
                             "built-ins, without a module")
        elif name in META_CALLS or (name, len(args)) in META_CONTROL:
            raise UnsafeCondition(f"the condition {_safe_text(c)[:200]} is a meta-call of Prolog "
                             f"({name}/{len(args)}), which a condition cannot make; write the "
                             "condition it stands for")
        elif (name, len(args)) == ("aggregate_all", 3):
            spec = args[0]
            sname, sargs = functor_args(spec) if isinstance(spec, (str, Compound)) else ("", ())
            if (sname, len(sargs)) not in AGGREGATES:
                raise ValueError(f"aggregate_all/3: unknown aggregate {_safe_text(spec)[:200]} "
                                 "(expected count, sum(E), max(E), min(E), bag(E) or set(E))")
            if sname in ("sum", "max", "min") and _draws_random(sargs):
                raise ValueError(_RANDOM_MESSAGE.format(_safe_text(c)[:200]))
            if sname in ("sum", "max", "min") and _draws_random(sargs, _CLOCK):
                raise ValueError(_CLOCK_MESSAGE.format(_safe_text(c)[:200]))
            stack.append(args[1])
        elif (name, len(args)) in ARITHMETIC and _draws_random(args):
            raise ValueError(_RANDOM_MESSAGE.format(_safe_text(c)[:200]))
        elif (name, len(args)) in ARITHMETIC and _draws_random(args, _CLOCK):
            raise ValueError(_CLOCK_MESSAGE.format(_safe_text(c)[:200]))
        elif (name, len(args)) == ("nn", 2):
            if not isinstance(args[0], str) or not isinstance(args[1], int) or isinstance(args[1], bool):
                raise ValueError("nn/2 needs a program name and an integer rank: nn(Name, Rank)")
            refs.add((args[0], args[1]))
    return refs


ARITHMETIC = {("<", 2), (">", 2), ("=<", 2), (">=", 2), ("=:=", 2), ("=\\=", 2), ("is", 2)}
_RANDOM_MESSAGE = ("the condition {} uses Prolog's random number generator (random/1 or "
                   "random_float); relnav's seed does not set it, so the user's seed would not "
                   "decide what it draws (conditions must be deterministic)")


_CLOCK_MESSAGE = ("the condition {} reads the clock (the arithmetic function cputime or "
                  "realtime), so the same seed could give other output on another run "
                  "(conditions must be deterministic)")
_RANDOM = ({"random_float"}, {"random"})
_CLOCK = ({"cputime", "realtime"}, set())


def _draws_random(terms: Iterable[Any], functions=_RANDOM) -> bool:
    """Whether the arithmetic function random/1 or random_float/0 (with ``_CLOCK``: cputime/0
    or realtime/0) occurs in ``terms`` (iterative, for terms of any depth)."""
    atoms, unary = functions
    stack = list(terms)
    while stack:
        t = stack.pop()
        if isinstance(t, str) and t in atoms:
            return True
        if isinstance(t, Compound):
            if t.name in unary and len(t.args) == 1:
                return True
            stack.extend(t.args)
        elif isinstance(t, list):
            stack.extend(t)
    return False


INFIX = {",": 1000, ";": 1100, "->": 1050, "<": 700, ">": 700, "=<": 700, ">=": 700,
         "=:=": 700, "=\\=": 700, "is": 700, "=": 700, "\\=": 700, "==": 700, "\\==": 700,
         "+": 500, "-": 500, "*": 400, "/": 400}


def pretty(t: Any, prec: int = 1200) -> str:
    """A condition (or any term) as readable Prolog text: operators infix, as few
    parentheses as the standard priorities need; reads back as the same term."""
    if isinstance(t, Compound):
        if len(t.args) == 2 and t.name in INFIX:
            p = INFIX[t.name]
            # xfy for , ; -> (right-associative), yfx for + - * /, xfx for comparisons
            if t.name in (",", ";", "->"):
                lp, rp = p - 1, p
            elif t.name in ("+", "-", "*", "/"):
                lp, rp = p, p - 1
            else:
                lp, rp = p - 1, p - 1
            sep = ", " if t.name == "," else f" {t.name} "
            s = pretty(t.args[0], lp) + sep + pretty(t.args[1], rp)
            return f"({s})" if p > prec else s
        if len(t.args) == 1 and t.name == "\\+":
            s = "\\+ " + pretty(t.args[0], 900)
            return f"({s})" if 900 > prec else s
        return _compound_text(t)
    return term(t)


def _compound_text(t: Compound) -> str:
    head = term(t.name)
    return head + "(" + ", ".join(pretty(a, 999) for a in t.args) + ")"


def _safe_text(t: Any) -> str:
    try:
        return term(t)
    except (TypeError, ValueError):
        return repr(t)


# ------------------------------------------------------------------- percepts
def percept_facts(percepts: Any) -> list:
    """Belief facts of a tick's percepts (see "Percepts" in the module docstring).

    ``percepts`` is a mapping name -> bool/number/term, or an iterable of facts.
    """
    if isinstance(percepts, dict):
        out: list = []
        for k, v in percepts.items():
            if hasattr(v, "item"):  # numpy scalar
                v = v.item()
            if isinstance(v, bool):
                if v:
                    out.append(k)
                out.append(Compound("val", (k, 1 if v else 0)))
            elif isinstance(v, (int, float)):
                out.append(Compound("val", (k, float(v))))
            else:
                out.append(Compound(k, (v,)))
        return out
    return list(percepts)
