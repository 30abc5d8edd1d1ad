"""ACE settings (``.s`` files): the language bias and the learning parameters.

A settings file is data: it is read term by term (directives rejected, with
file and line) with ACE's mode operators ``+-`` and ``#``.  Understood:

* ``classes(L)``, ``predict(p(+Key, -Class))`` (key layout target; with
  models the class is a bare atom of ``classes/1``); in the key layout
  ``classes/1`` may be left out: the classes are then the values of the
  target's class argument, in order of first appearance;
* ``typed_language(yes|no)``, ``type(p(T1, ..., Tn))``; a variable in
  place of a type (``type(eq(X, Y))``, ``type(member(_, _))``) leaves that
  argument untyped: it fits any type;
* ``rmode(M)`` and ``rmode(N: M)`` where ``M`` is a literal or a
  conjunction ``(L1, L2)``; arguments ``+X`` (input: an existing variable of
  the same type), ``-X`` (output: a new variable), ``+-X`` (either), ``#``
  (any constant found in the data at that place), ``#[c1, ...]`` (these
  constants), a bare variable (the same variable as an earlier argument of
  the mode; at its first occurrence, either an existing or a new
  variable), ``_`` (a new variable shared with nothing), a constant; ``+type``/``-type`` with an atom name a declared
  type explicitly.  ``N`` caps the occurrences of the mode in one query.
  Comparisons ``+X < #``, ``+X >= #``, ... give numeric thresholds.
* ``lookahead(L1, L2)``: whenever a literal matching ``L1`` is a candidate,
  so is the conjunction of it and ``L2`` (a literal or a conjunction;
  variables of ``L2`` shared with ``L1`` denote the same arguments; other
  arguments use mode symbols, ``#[c1, ...]`` and ``_`` as in ``rmode``);
  several lookaheads for one literal each add their extensions;
  ``max_lookahead(N)`` bounds the chain (default 1);
* ``minimal_cases(N)``, ``heuristic(gain|gainratio)``,
  ``confidence_level(C)``, ``pruning(P)`` (ACE's ``c45_safe_pruning``,
  ``safe_pruning``, ``none``, or ``c45``/``safe``),
  ``discretization``/``granularity(N)`` (thresholds tried per numeric mode);
* ``tilde_mode(classify)`` (any other mode, e.g. ``regression``, is refused).

Settings that do not change what is learned (``load``, ``talking``,
``use_packs``, ``resume``, ``output_options``, ``accuracy(1.0)``, ...), Warmr's
settings (``warmode``, ``warmode_key``, ``warmr_*``, ``minfreq``, ...) and
``execute/1`` commands (never run: a settings file is data) are accepted
with a note; ``accuracy(A)`` below 1 (a leaf when a node is that pure) is
not used and warned about; unknown settings give a warning; malformed ones raise
:class:`~relnav.errors.InputError` naming file and line.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import InputError
from ..prolog_text import Compound, Var, term

#: Settings accepted and ignored (they only affect ACE's I/O, speed or other tools).
IGNORED = {
    "load", "talking", "use_packs", "resume", "sampling_strategy", "outerloop", "huge",
    "odbc", "expert_implicit_language", "mi_distance_maxsample", "generation_order",
    "old_expand", "default_preprocessing", "default_min", "leave_out",
    "ftest", "multiscore", "random_validation_set", "output_options",
    "prune_rules", "precompute", "complexity_penalty", "bias", "query_batch_size",
    "compatibility", "write_predictions", "show_averages", "nfold", "random_test_set",
    "transform_queries", "language", "exhaustive_lookahead", "stopping_criterion",
    "max_query_len", "m_estimate", "report_timings", "tilde_test",
}

#: Settings of Warmr (frequent patterns), which Tilde does not read: these prefixes and names.
WARMR_PREFIXES = ("warmr", "warmode")
WARMR_ONLY = {"minfreq", "minconf", "maxfreq", "max_support", "min_support"}

#: ``pruning/1`` values: ACE's names and relnav's short ones.
PRUNING = {"c45": "c45", "c45_safe_pruning": "c45", "c45_pruning": "c45", "safe": "safe",
           "safe_pruning": "safe", "none": "none", "no_pruning": "none", "off": "none"}

COMPARISONS = ("<", "=<", ">", ">=")


@dataclass(frozen=True)
class ModeArg:
    """One argument of a mode literal.

    ``kind``: ``"+"``, ``"-"``, ``"+-"``, ``"#"`` (constants; ``consts`` the
    list or ``None`` for "from the data"), ``"same"`` (a bare variable
    ``name`` of the mode), ``"const"`` (the constant ``value``).  ``type``
    is an explicitly named type, else ``None``.
    """

    kind: str
    name: str | None = None
    consts: tuple | None = None
    value: Any = None
    type: str | None = None


@dataclass(frozen=True)
class ModeLit:
    name: str
    args: tuple[ModeArg, ...]

    @property
    def arity(self) -> int:
        return len(self.args)


@dataclass(frozen=True)
class Mode:
    """An ``rmode``: a conjunction of mode literals, at most ``max_occ`` times per query."""

    lits: tuple[ModeLit, ...]
    max_occ: int | None
    line: int | None = None
    text: str | None = None


@dataclass(frozen=True)
class Lookahead:
    """``lookahead(trigger, then)``: ``then`` may be added together with ``trigger``.

    ``trigger_vars[i]`` is the variable name at argument ``i`` of the
    trigger (or ``None`` for ``_``); ``then`` is the conjunction of mode
    literals added (one or more), whose bare variables that name trigger
    variables are those arguments.
    """

    trigger: str
    trigger_arity: int
    trigger_vars: tuple[str | None, ...]
    then: tuple[ModeLit, ...]
    line: int | None = None


@dataclass(frozen=True)
class Target:
    """``predict(p(+Key, ..., -Class))``."""

    name: str
    arity: int
    key_pos: int          # 1-based
    class_pos: int        # 1-based


@dataclass
class Settings:
    """Everything a settings file says (defaults are ACE's)."""

    classes: list[str] | None = None
    classes_line: int | None = None       #: the line of classes/1 in the settings file
    typed: bool = False
    types: dict[tuple[str, int], tuple[str, ...]] = field(default_factory=dict)
    modes: list[Mode] = field(default_factory=list)
    lookaheads: list[Lookahead] = field(default_factory=list)
    max_lookahead: int = 1
    minimal_cases: int = 2
    heuristic: str = "gainratio"
    confidence_level: float = 0.25
    pruning: str = "c45"
    granularity: int = 10
    target: Target | None = None
    path: str | None = None
    notes: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)

    def type_of(self, name: str, arity: int, pos: int) -> str:
        """Type of argument ``pos`` (0-based) of ``name/arity`` (``"any"`` untyped)."""
        t = self.types.get((name, arity))
        return t[pos] if t else "any"

    def declared_types(self) -> set[str]:
        return {t for ts in self.types.values() for t in ts if t != "any"}

    def language_lines(self) -> list[str]:
        """ACE's "Language:" listing."""
        out = [f"  rmode({m.text})" if m.text else "" for m in self.modes]
        out += [f"  type({n}({','.join(ts)}))" for (n, _), ts in self.types.items()]
        return [o for o in out if o]


def read_settings(path: str | Path, engine=None) -> Settings:
    """Read an ACE settings file (see module docstring)."""
    from relnav.bridge import get_engine

    engine = engine or get_engine()
    path = Path(path)
    rows = engine.query("relnav_tilde:tilde_read_settings(F, _Ts), member(t(T, L, X), _Ts)",
                        F=str(path))
    return parse_settings([(r["T"], int(r["L"]), str(r["X"])) for r in rows], path=str(path))


def parse_settings(terms: list[tuple[Any, int, str]], path: str | None = None) -> Settings:
    """Build :class:`Settings` from ``(term, line, text)`` triples (pure)."""
    s = Settings(path=path)
    raw_modes: list[tuple[Any, int, str]] = []
    raw_look: list[tuple[Any, int, str]] = []

    def bad(msg: str, line: int, text: str) -> InputError:
        return InputError(msg, path=path, line=line, term=text)

    for t, line, text in terms:
        if isinstance(t, str):
            name, args = t, ()
        elif isinstance(t, Compound):
            name, args = t.name, t.args
        else:
            raise bad("a setting must be a term such as classes([a, b])", line, text)
        one = args[0] if len(args) == 1 else None
        if name == "classes" and len(args) == 1:
            if not isinstance(one, list) or not one or not all(isinstance(c, (str, int)) for c in one):
                raise bad("classes/1 needs a non-empty list of atoms", line, text)
            dup = next((str(c) for i, c in enumerate(one) if c in one[:i]), None)
            if dup is not None:
                raise bad(f"classes/1 lists {dup} twice", line, text)
            s.classes = [str(c) for c in one]
            s.classes_line = line
        elif name == "typed_language" and len(args) == 1:
            if one not in ("yes", "no"):
                raise bad("typed_language/1 must be yes or no", line, text)
            s.typed = one == "yes"
        elif name == "type" and len(args) == 1:
            if isinstance(one, str):
                one = Compound(one, ())
            if not isinstance(one, Compound) or not all(isinstance(a, (str, Var)) for a in one.args):
                raise bad("type/1 needs a term p(Type1, ..., TypeN) with atom types or variables",
                          line, text)
            # a variable (type(eq(X, Y)), type(member(_, _))) is an untyped argument: any type
            s.types.setdefault((one.name, len(one.args)),
                               tuple("any" if isinstance(a, Var) else a for a in one.args))
        elif name == "rmode" and len(args) == 1:
            raw_modes.append((one, line, text))
        elif name == "lookahead" and len(args) == 2:
            raw_look.append((t, line, text))
        elif name == "max_lookahead" and len(args) == 1:
            if not isinstance(one, int) or one < 0:
                raise bad("max_lookahead/1 needs a non-negative integer", line, text)
            s.max_lookahead = one
        elif name == "minimal_cases" and len(args) == 1:
            if not isinstance(one, int) or one < 1:
                raise bad("minimal_cases/1 needs a positive integer", line, text)
            s.minimal_cases = one
        elif name == "heuristic" and len(args) == 1:
            if one not in ("gain", "gainratio"):
                raise bad("heuristic/1 must be gain or gainratio", line, text)
            s.heuristic = one
        elif name == "confidence_level" and len(args) == 1:
            if not isinstance(one, (int, float)) or not 0 < float(one) < 1:
                raise bad("confidence_level/1 needs a number in (0, 1)", line, text)
            s.confidence_level = float(one)
        elif name == "pruning" and len(args) == 1:
            if one not in PRUNING:
                raise bad(f"pruning/1 must be one of {', '.join(PRUNING)}", line, text)
            s.pruning = PRUNING[one]
        elif name == "tilde_mode" and len(args) == 1:
            if one != "classify":
                raise bad(f"tilde_mode({one}) is not supported: relnav learns classification trees "
                          "only (tilde_mode(classify))", line, text)
            s.notes.append(f"{path}:{line}: setting {text} is relnav's only mode; noted")
        elif name == "accuracy" and len(args) == 1:
            if not isinstance(one, (int, float)) or not 0 < float(one) <= 1:
                raise bad("accuracy/1 needs a number in (0, 1]", line, text)
            if float(one) == 1.0:
                s.notes.append(f"{path}:{line}: setting {text} is ACE's default (nodes are split "
                               "until they are pure); noted")
            else:
                s.warnings.append(f"{path}:{line}: setting {text} is not used: relnav splits a node "
                                  "until it is pure or minimal_cases/1 stops it, as ACE does with accuracy(1.0)")
        elif name == "execute":
            s.notes.append(f"{path}:{line}: command {text} not run (settings are data; "
                           "relnav learn does the induction)")
        elif name.startswith(WARMR_PREFIXES) or name in WARMR_ONLY:
            s.notes.append(f"{path}:{line}: setting {text} is read by Warmr only; ignored")
        elif name in ("granularity",) and len(args) == 1:
            if not isinstance(one, int) or one < 1:
                raise bad("granularity/1 needs a positive integer", line, text)
            s.granularity = one
        elif name == "discretization" and len(args) == 1:
            s.notes.append(f"{path}:{line}: discretization({one}) noted; thresholds come from "
                           "the data (at most granularity/1 per numeric mode)")
        elif name == "predict" and len(args) == 1:
            s.target = _target(one, bad, line, text)
        elif name in IGNORED:
            s.notes.append(f"{path}:{line}: setting {text} does not change what is learned; ignored")
        else:
            s.warnings.append(f"{path}:{line}: unknown setting {text} ignored")
    for one, line, text in raw_modes:
        s.modes.append(_mode(one, s, bad, line, text))
    for t, line, text in raw_look:
        s.lookaheads.append(_lookahead(t, s, bad, line, text))
    return s


def _target(t: Any, bad, line: int, text: str) -> Target:
    if not isinstance(t, Compound):
        raise bad("predict/1 needs a term such as bongard(+B, -C)", line, text)
    key = cls = None
    for i, a in enumerate(t.args, 1):
        if isinstance(a, Compound) and a.name == "+" and key is None:
            key = i
        elif isinstance(a, Compound) and a.name == "-":
            cls = i
    if key is None or cls is None:
        raise bad("predict/1 needs a +Key and a -Class argument", line, text)
    return Target(t.name, len(t.args), key, cls)


def _conj(t: Any) -> list[Any]:
    if isinstance(t, Compound) and t.name == "," and len(t.args) == 2:
        return _conj(t.args[0]) + _conj(t.args[1])
    return [t]


def _mode_arg(a: Any, seen: set[str], s: Settings, bad, line: int, text: str,
              gen: dict[str, tuple] | None = None) -> ModeArg:
    if gen and isinstance(a, Var) and a.name in gen:
        return ModeArg("#", consts=gen[a.name])
    if isinstance(a, Compound) and len(a.args) == 1 and a.name in ("+", "-", "+-", "-+"):
        kind = "+-" if a.name in ("+-", "-+") else a.name
        x = a.args[0]
        if isinstance(x, Var):
            seen.add(x.name)
            return ModeArg(kind, name=x.name)
        if isinstance(x, str):
            if s.typed and x not in s.declared_types():
                raise bad(f"rmode names type {x!r}, which no type/1 declaration uses", line, text)
            return ModeArg(kind, type=x)
        raise bad("mode symbol must be followed by a variable or a type name", line, text)
    if isinstance(a, Compound) and a.name == "#" and len(a.args) == 1:
        cs = a.args[0]
        if not isinstance(cs, list) or not cs:
            raise bad("#[...] needs a non-empty list of constants", line, text)
        return ModeArg("#", consts=tuple(cs))
    if a == "#":
        return ModeArg("#")
    if isinstance(a, Var):
        if _anonymous(a):
            return ModeArg("-")           # `_`: a fresh variable, shared with nothing
        if a.name not in seen:
            seen.add(a.name)
            return ModeArg("+-", name=a.name)
        return ModeArg("same", name=a.name)
    if isinstance(a, (str, int, float)):
        return ModeArg("const", value=a)
    raise bad(f"cannot read mode argument {term(a)} (one of +T, -T, +-T, #, #[...], a variable "
              "or a constant)", line, text)


def _anonymous(v: Var) -> bool:
    """``_`` as written (the reader names anonymous variables ``_G0``, ``_G1``, ...)."""
    return v.name == "_" or (v.name.startswith("_G") and v.name[2:].isdigit())


def _mode_lit(t: Any, seen: set[str], s: Settings, bad, line: int, text: str,
              gen: dict[str, tuple] | None = None) -> ModeLit:
    if isinstance(t, str):
        return ModeLit(t, ())
    if not isinstance(t, Compound):
        raise bad("rmode/1 needs a literal or a conjunction of literals", line, text)
    args = tuple(_mode_arg(a, seen, s, bad, line, text, gen) for a in t.args)
    if t.name in COMPARISONS:
        if len(args) != 2:
            raise bad("a comparison mode needs two arguments", line, text)
    elif t.name in ("\\+", "not", "\\=", "=", "==", "is"):
        raise bad(f"mode literal {t.name} is not supported", line, text)
    return ModeLit(t.name, args)


def _mode(t: Any, s: Settings, bad, line: int, text: str) -> Mode:
    max_occ = None
    body = t
    if isinstance(t, Compound) and t.name == ":" and len(t.args) == 2:
        if not isinstance(t.args[0], int) or t.args[0] < 1:
            raise bad("rmode(N: Mode) needs a positive integer N", line, text)
        max_occ, body = t.args[0], t.args[1]
    gen = None
    if isinstance(body, Compound) and body.name == "#" and len(body.args) == 2:
        gen, body = _generated(body.args[0], bad, line, text), body.args[1]
    seen: set[str] = set()
    lits = tuple(_mode_lit(x, seen, s, bad, line, text, gen) for x in _conj(body))
    for lit in lits:
        if s.typed and lit.name not in COMPARISONS and (lit.name, lit.arity) not in s.types:
            raise bad(f"rmode uses {lit.name}/{lit.arity}, which has no type/1 declaration "
                      "(typed_language(yes))", line, text)
    return Mode(lits, max_occ, line, text[len("rmode("):-1] if text.startswith("rmode(") else text)


def _generated(spec: Any, bad, line: int, text: str) -> dict[str, tuple]:
    """The constants of ACE's ``#(Counts*Var: Query, Mode)``: ``Var`` takes the answers of
    ``Query`` (``member(Var, [c1, ...])`` or ``between(Low, High, Var)``), at most
    ``NConstants`` of them for ``NExamples*NConstants*Var`` or ``NConstants*Var``."""
    if not (isinstance(spec, Compound) and spec.name == ":" and len(spec.args) == 2):
        raise bad("rmode(#(Counts*Var: Query, Mode)) needs a generator Counts*Var: Query", line, text)
    counts, query = spec.args
    var = _last_var(counts)
    nums = _spec_numbers(counts)
    if var is None or not all(isinstance(n, int) and n > 0 for n in nums):
        raise bad("rmode(#(Counts*Var: Query, Mode)): Counts*Var must be positive integers times "
                  "a variable, e.g. 1*5*C", line, text)
    if isinstance(query, Compound) and query.name == "member" and len(query.args) == 2 \
            and query.args[0] == var and isinstance(query.args[1], list) and query.args[1]:
        consts = list(dict.fromkeys(query.args[1]))
    elif isinstance(query, Compound) and query.name == "between" and len(query.args) == 3 \
            and query.args[2] == var and all(isinstance(x, int) for x in query.args[:2]) \
            and query.args[1] - query.args[0] < 10_000:
        consts = list(range(query.args[0], query.args[1] + 1))
    else:
        raise bad("rmode(#(Counts*Var: Query, Mode)): the query is not run (settings are data); "
                  "relnav reads member(Var, [c1, ...]) and between(Low, High, Var); "
                  "write the constants as #[c1, ...] instead", line, text)
    if not consts or any(isinstance(c, (Var, Compound)) for c in consts):
        raise bad("rmode(#(...)): the generated constants must be atoms or numbers", line, text)
    if nums:
        consts = consts[:nums[-1]]
    return {var.name: tuple(consts)}


def _spec_numbers(t: Any) -> list:
    if isinstance(t, Compound) and t.name == "*" and len(t.args) == 2:
        return _spec_numbers(t.args[0]) + _spec_numbers(t.args[1])
    return [] if isinstance(t, Var) else [t]


def _last_var(t: Any) -> Var | None:
    if isinstance(t, Var):
        return t
    if isinstance(t, Compound) and t.name == "*" and len(t.args) == 2:
        return _last_var(t.args[1])
    return None


def _lookahead(t: Compound, s: Settings, bad, line: int, text: str) -> Lookahead:
    trig, then = t.args
    if not isinstance(trig, Compound):
        raise bad("lookahead/2 needs a trigger literal p(X, ...)", line, text)
    tv: list[str | None] = []
    for a in trig.args:
        if isinstance(a, Compound) and len(a.args) == 1 and a.name in ("+", "-", "+-", "-+"):
            a = a.args[0]
        tv.append(a.name if isinstance(a, Var) and not _anonymous(a) else None)
    seen = {v for v in tv if v}
    then_lits = tuple(_mode_lit(x, seen, s, bad, line, text) for x in _conj(then))
    for lit in then_lits:
        if s.typed and lit.name not in COMPARISONS and (lit.name, lit.arity) not in s.types:
            raise bad(f"lookahead uses {lit.name}/{lit.arity}, which has no type/1 declaration",
                      line, text)
    return Lookahead(trig.name, len(trig.args), tuple(tv), then_lits, line)
