"""Learning-from-interpretations data sets, kept in SWI-Prolog.

A :class:`Dataset` is a data module holding the examples (numbered 1..N
once, each fact stored with its example number as an extra first argument)
and the background knowledge (key threaded through it); Python keeps only
the class of each example as a numpy array.  Sources:

* :meth:`Dataset.from_ace`: an ACE settings file plus ``.kb`` (models or
  keys layout, detected) and optional ``.bg``; the files are read and
  stored by Prolog (``relnav_ace_read``), so their facts never cross the
  bridge.  In the key layout ``classes/1`` is optional (the classes are the
  target's values in order of first appearance), and the target may be
  defined by background rules instead of ``.kb`` facts: every key of a
  ``.kb`` fact is then an example whose class is the target's first answer
  for it; keys without an answer are skipped, with a note in ``notes``;
* :meth:`Dataset.from_examples`: :class:`Example` objects (facts as
  :class:`~relnav.prolog_text.Compound`), stored a batch at a time by an
  :class:`ExampleStore`, which a caller can also fill as examples stream
  in (one bridge call per batch, an example's facts written once).
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Sequence

import numpy as np

from ..errors import InputError, UnsafeInputError
from ..prolog_text import Compound, String, Var, atom, functor_args, term
from .refine import qvar
from .settings import COMPARISONS, Settings, read_settings


@dataclass(frozen=True)
class Example:
    """One interpretation: ground ``facts``, its class ``label``, and an optional ``name``."""

    facts: tuple
    label: str
    name: Any = None


def _to_prolog_vars(t: Any) -> Any:
    """Var(name) -> '$VAR'(name), so that each clause keeps its own variable scope."""
    if isinstance(t, Var):
        return Compound("$VAR", (t.name,))
    if isinstance(t, Compound):
        return Compound(t.name, tuple(_to_prolog_vars(a) for a in t.args))
    if isinstance(t, list):
        return [_to_prolog_vars(a) for a in t]
    return t


@dataclass
class Dataset:
    """Examples and background knowledge in the Prolog data module ``module``.

    ``y[i]`` is the class index (into ``classes``) of example ``i + 1``;
    ``names`` the example names (model key, example key, or given names).
    ``layout`` is ``models``, ``keys`` or ``examples``.
    """

    module: str
    settings: Settings
    classes: list[str]
    y: np.ndarray
    names: list
    layout: str
    engine: Any
    background: list = field(default_factory=list)   # ("clauses", terms as read, declarations too)
    n_facts: int = 0
    #: Score a node's candidates as one query pack (True), one query per candidate (False),
    #: or choose per node (None, see :meth:`score`).
    query_packs: bool | None = None
    #: Notes about how the files were read (e.g. keys skipped for want of a class).
    notes: list = field(default_factory=list)
    _consts: dict = field(default_factory=dict)
    _thresh: dict = field(default_factory=dict)
    #: Profile: scoring calls, their wall seconds (bridge included) and seconds inside Prolog;
    #: wall seconds of storing node sets (root and splits).
    profile: dict = field(default_factory=lambda: {"score_calls": 0, "score_seconds": 0.0,
                                                    "prolog_seconds": 0.0, "split_seconds": 0.0})

    # -- construction -------------------------------------------------------------
    @classmethod
    def from_ace(cls, settings: str | Path | Settings, kb: str | Path | None = None,
                 bg: str | Path | None = None, engine=None) -> "Dataset":
        """Load an ACE data set; ``kb``/``bg`` default to the settings file's stem."""
        from relnav.bridge import get_engine

        engine = engine or get_engine()
        if not isinstance(settings, Settings):
            spath = Path(settings)
            settings = read_settings(spath, engine)
            if kb is None:
                kb = spath.with_suffix(".kb")
            if bg is None and spath.with_suffix(".bg").exists():
                bg = spath.with_suffix(".bg")
        if kb is None:
            raise InputError("no knowledge base (.kb) given")
        kb = Path(kb)
        module = engine.new_module("tilde")
        engine.once("relnav_tilde:tilde_new_data(D, Cs)", D=module, Cs=list(settings.classes or []))
        t = settings.target
        target = Compound("target", (t.name, t.arity, t.key_pos, t.class_pos)) if t else "none"
        # a knowledge base that disagrees with the settings names the settings file too
        where = (Compound("settings", (str(settings.path), int(settings.classes_line or 0)))
                 if settings.path else "none")
        info = engine.value("relnav_tilde:tilde_load_kb(F, D, T, S, I)", "I", F=str(kb), D=module,
                            T=target, S=where)
        layout = info.args[0]
        n_facts = int(info.args[2])
        background = []
        if bg is not None:
            terms = engine.value("relnav_tilde:tilde_load_bg(F, D, Ts)", "Ts", F=str(Path(bg)),
                                 D=module)
            engine.note_file(module, bg)       # errors of the background's code name it
            background.append(("clauses", list(terms)))
        res = engine.value("relnav_tilde:tilde_resolve_targets(D, I)", "I", D=module)
        notes = []
        if int(res.args[2]) >= 0:
            n_facts = int(res.args[2])
            skipped = int(res.args[1])
            notes.append(f"{kb}: no {t.name}/{t.arity} facts; classes from the background's "
                         f"{t.name}/{t.arity} for {int(res.args[0])} keys"
                         + (f"; {skipped} key{'' if skipped == 1 else 's'} without an answer "
                            "skipped" if skipped else ""))
        classes = [str(c) for c in engine.value("relnav_tilde:tilde_classes(D, Cs)", "Cs", D=module)]
        if len(classes) < 1:
            raise InputError("the knowledge base gives no class to any example", path=str(kb))
        ds = cls._finish(module, settings, engine, layout, background, classes=classes)
        ds.n_facts = n_facts
        ds.notes = notes
        _check_language(ds)
        return ds

    @classmethod
    def from_examples(cls, examples: Iterable[Example | tuple], settings: Settings,
                      background: Sequence[Any] = (), engine=None,
                      classes: Sequence[str] | None = None) -> "Dataset":
        """A data set of Python examples; ``background`` are clause terms (Var for variables).

        The examples are stored through an :class:`ExampleStore` as they are
        iterated (each example's name defaults to its number, from 1); the
        classes are ``classes``, else ``settings.classes``, else the labels in
        order of first appearance.
        """
        with ExampleStore(settings, classes=classes, engine=engine) as store:
            for e in examples:
                if isinstance(e, Example):
                    store.add(e.facts, e.label, e.name)
                else:
                    store.add(tuple(e[0]), str(e[1]), e[2] if len(e) > 2 else None)
            return store.dataset(background)

    @classmethod
    def _finish(cls, module, settings, engine, layout, background, classes=None) -> "Dataset":
        rows = engine.value("relnav_tilde:tilde_examples(D, Rs)", "Rs", D=module)
        y = np.array([int(r.args[1]) - 1 for r in rows], dtype=np.int64)
        names = [r.args[2] for r in rows]
        _check_literals(engine, module, settings)
        return cls(module=module, settings=settings, classes=list(classes or settings.classes),
                   y=y, names=names, layout=layout, engine=engine, background=background)

    def background_terms(self) -> list:
        """The background as it was read: clause terms and declarations (Var variables)."""
        return [t for _kind, terms in self.background for t in terms]

    # -- facts about the data --------------------------------------------------------------
    @property
    def n(self) -> int:
        return len(self.y)

    @property
    def ids(self) -> np.ndarray:
        return np.arange(1, self.n + 1)

    def keyed(self) -> list[tuple[str, int]]:
        rows = self.engine.value("relnav_tilde:tilde_keyed(D, Ks)", "Ks", D=self.module)
        return [(str(r.args[0]), int(r.args[1])) for r in rows]

    def constants(self, name: str, arity: int, pos: int) -> list:
        """Constants at argument ``pos`` (0-based) of ``name/arity`` in the data (cached)."""
        key = (name, arity, pos)
        if key not in self._consts:
            self._consts[key] = self.engine.value(
                "relnav_tilde:tilde_constants(D, N/A, P, Cs)", "Cs", D=self.module, N=name,
                A=arity, P=pos + 1)
        return self._consts[key]

    def thresholds(self, typ: str) -> list:
        """At most ``granularity`` numeric thresholds for variables of type ``typ``."""
        if typ not in self._thresh:
            values: set = set()
            for mode in self.settings.modes:
                for lit in mode.lits:
                    if lit.name in COMPARISONS:
                        continue
                    for i in range(lit.arity):
                        t = self.settings.type_of(lit.name, lit.arity, i)
                        if typ == "any" or t == typ or t == "any":
                            values.update(c for c in self.constants(lit.name, lit.arity, i)
                                          if isinstance(c, (int, float)) and not isinstance(c, bool))
            vals = sorted(values)
            g = self.settings.granularity
            if len(vals) > g:
                idx = np.linspace(0, len(vals) - 1, g + 2)[1:-1]
                vals = sorted({vals[int(round(i))] for i in idx})
            self._thresh[typ] = vals
        return self._thresh[typ]

    def key_types(self) -> dict[int, str]:
        """Variables every query starts with: the example key (key layout only)."""
        t = self.settings.target
        if self.layout == "keys" and t is not None:
            return {1: self.settings.type_of(t.name, t.arity, t.key_pos - 1)}
        return {}

    def root_path(self) -> tuple:
        """Literals every query starts with (binds the key variable in the key layout)."""
        return (Compound("$key", (qvar(1),)),) if self.key_types() else ()

    # -- Prolog-side operations (one call each) ----------------------------------------------
    def set_node(self, node: int, ids: Sequence[int]) -> np.ndarray:
        t0 = time.perf_counter()
        self._set_node(node, ids)
        counts = self._node_counts(node)
        self.profile["split_seconds"] += time.perf_counter() - t0
        return counts

    def _node_counts(self, node: int) -> np.ndarray:
        return np.array(self.engine.value("relnav_tilde:tilde_node_counts(D, N, Cs)", "Cs",
                                          D=self.module, N=node), dtype=float)

    def _set_node(self, node: int, ids: Sequence[int]) -> None:
        self.engine.once("relnav_tilde:tilde_set_node(D, N, Is)", D=self.module, N=node,
                         Is=[int(i) for i in ids])

    def score(self, node: int, path: tuple, cands: list[tuple]) -> np.ndarray:
        """Per-class counts of the node's examples covered by ``path + c`` for every candidate.

        As one query pack (``relnav_coverage``): the candidates go to Prolog
        as the forest of their literals, so a literal shared by several
        candidates (a literal and its lookahead extensions) is sent and
        proved once, and the node's path once per example.  Or every
        candidate's query proved on its own.  ``query_packs``: ``None``
        chooses the pack when it saves many proofs (a path of three
        literals or more, or most literals shared), ``True``/``False`` force one way.  Both
        ways give the same counts.
        """
        t0 = time.perf_counter()
        forest = candidate_forest(cands)
        pack = self.query_packs
        if pack is None:
            # the pack's bookkeeping costs a few times a compiled query's per literal; it pays
            # when it saves many proofs: a path of three or more literals proved once instead
            # of once per candidate, or most literals shared by candidates (lookahead)
            pack = (len(path) - len(self.root_path()) >= 3
                    or _forest_size(forest) < 0.5 * sum(len(c) for c in cands))
        if pack:
            # variables as Prolog variables (_V<n>, one per number across the whole query):
            # shorter text than '$VAR'(n) terms to write and to parse
            conv: dict = {}
            r = self.engine.once("relnav_tilde:tilde_score_pack_vars_timed(D, N, _K, P, F, C, R, T)",
                                 D=self.module, N=node, _K=Var("_V0"),
                                 P=[_as_vars(l, conv) for l in path],
                                 F=_forest_vars(forest, conv), C=len(cands))
        else:
            r = self.engine.once("get_time(T0), relnav_tilde:tilde_score_per_candidate(D, N, P, "
                                 "Cs, R), get_time(T1), T is T1 - T0", D=self.module, N=node,
                                 P=list(path), Cs=[list(c) for c in cands])
        self.profile["score_calls"] += 1
        self.profile["score_seconds"] += time.perf_counter() - t0
        self.profile["prolog_seconds"] += float(r["T"])
        return np.array(r["R"], dtype=float).reshape(len(cands), len(self.classes))

    def split(self, node: int, path: tuple, cand: tuple, yes: int, no: int):
        t0 = time.perf_counter()
        r = self.engine.value("relnav_tilde:tilde_split(D, N, P, C, Y, O, R)", "R", D=self.module,
                              N=node, P=list(path), C=list(cand), Y=yes, O=no)
        self.profile["split_seconds"] += time.perf_counter() - t0
        return np.array(r.args[0], dtype=float), np.array(r.args[1], dtype=float)

    def classify(self, rules: list[tuple[tuple, int]], ids: Sequence[int]) -> np.ndarray:
        """Class index (or -1) of each example by the decision list ``rules``."""
        rs = [Compound("r", (list(p), int(k) + 1)) for p, k in rules]
        out = self.engine.value("relnav_tilde:tilde_classify(D, Rs, Is, Cs)", "Cs", D=self.module,
                                Rs=rs, Is=[int(i) for i in ids])
        return np.array(out, dtype=np.int64) - 1

    def example_facts(self, ids: Sequence[int] | None = None) -> list[list]:
        """The facts of examples ``ids`` (default all), as written, one list per example."""
        ids = self.ids if ids is None else ids
        return self.engine.value("relnav_tilde:tilde_example_facts(D, Is, Fs)", "Fs", D=self.module,
                                 Is=[int(i) for i in ids])

    def free_nodes(self) -> None:
        self.engine.once("relnav_tilde:tilde_free_nodes(D)", D=self.module)

    def close(self) -> None:
        """Forget the data (the module's facts and node sets)."""
        self.free_nodes()
        self.engine.once("relnav_tilde:tilde_drop(D)", D=self.module)


class ExampleStore:
    """Examples stored into a new data module a batch at a time, as they arrive.

    The learner's example store: :meth:`add` writes an example's facts as
    Prolog text once (:func:`~relnav.prolog_text.term`) and stores the
    pending text with one bridge call per ``batch_chars`` characters (the
    text is parsed once, in Prolog; no bridge term is larger than a batch),
    so memory on the Python side stays at one batch plus, with
    ``distinct=True``, the texts of the examples stored.  :meth:`dataset`
    turns the store into a :class:`Dataset` (numbered 1..N in the order
    added).

    ``classes`` (else ``settings.classes``) fixes the class labels: a label
    outside them is an :class:`InputError` naming the settings file.
    Without them the labels are those of the examples in order of first
    appearance, until :meth:`dataset` gets an order.

    With ``distinct=True`` an example whose ``group`` (for traces: the
    world), facts, label and name were all added before is skipped.  Used
    as a context manager, the store drops its data module when the block
    raises; otherwise the data module belongs to the :class:`Dataset`.
    """

    def __init__(self, settings: Settings, *, classes: Sequence[str] | None = None, engine=None,
                 distinct: bool = False, batch_chars: int = 1 << 21):
        from relnav.bridge import get_engine

        self.settings = settings
        self.engine = engine or get_engine()
        self.classes = list(classes or settings.classes or [])
        self._fixed = bool(self.classes)
        self.distinct = distinct
        self.batch_chars = int(batch_chars)
        #: examples stored or pending, and their facts
        self.n = 0
        self.n_facts = 0
        self.module = self.engine.new_module("tilde")
        self.engine.once("relnav_tilde:tilde_new_data(D, Cs)", D=self.module, Cs=self.classes)
        self._seen: dict = {}
        self._buf: list[str] = []
        self._chars = 0
        self._done = False

    def __enter__(self) -> "ExampleStore":
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        if exc_type is not None and not self._done:
            self.close()

    def __len__(self) -> int:
        return self.n

    def add(self, facts: Sequence[Any], label: str, name: Any = None, group: Any = None) -> bool:
        """Add one example: ground ``facts``, class ``label``, ``name`` (default: its number).

        Returns ``False`` when ``distinct`` and the example was added before (it is skipped).
        """
        if self._done:
            raise RuntimeError("the examples of this store are already a data set")
        if not isinstance(label, str):
            raise InputError(f"a class label is an atom (a str), not {label!r}", path=self.settings.path)
        text = term(list(facts))
        ntext = term(name) if name is not None else None
        if self.distinct:
            seen = self._seen.setdefault(group, set())
            key = (text, label, ntext)
            if key in seen:
                return False
            seen.add(key)
        if label not in self.classes:
            if self._fixed:
                raise InputError(f"class {label!r} is not in classes/1 {self.classes}",
                                 path=self.settings.path)
            self.classes.append(label)
        self.n += 1
        self.n_facts += len(facts)
        row = f"e({text}, {atom(label)}, {ntext if ntext is not None else self.n})"
        self._buf.append(row)
        self._chars += len(row)
        if self._chars >= self.batch_chars:
            self.flush()
        return True

    def flush(self) -> None:
        """Store the pending examples (one bridge call)."""
        if self._buf:
            text = "[" + ",\n".join(self._buf) + "]"
            self._buf, self._chars = [], 0
            self.engine.once("relnav_tilde:tilde_add_examples_text(D, T, _N)", D=self.module,
                             T=String(text))

    def dataset(self, background: Sequence[Any] = (), classes: Sequence[str] | None = None) -> Dataset:
        """The examples as a :class:`Dataset`; ``background`` are clause terms (Var for variables).

        ``classes`` orders the class labels (it must contain every label added;
        default: as they are).
        """
        self.flush()
        if not self.n:
            self.close()
            raise InputError("the example set is empty")
        engine, module = self.engine, self.module
        if classes is not None and list(classes) != self.classes:
            missing = [c for c in self.classes if c not in classes]
            if missing:
                self.close()
                raise InputError(f"class {missing[0]!r} is not in classes/1 {list(classes)}",
                                 path=self.settings.path)
            self.classes = list(classes)
            engine.once("relnav_tilde:tilde_order_classes(D, Cs)", D=module, Cs=self.classes)
        background = list(background)
        if background:
            engine.once("relnav_tilde:tilde_add_background(D, Cs)", D=module,
                        Cs=[_to_prolog_vars(c) for c in background])
        ds = Dataset._finish(module, self.settings, engine, "examples",
                             [("clauses", background)] if background else [], classes=self.classes)
        ds.n_facts = self.n_facts
        self._done = True
        self._seen = {}
        return ds

    def close(self) -> None:
        """Forget the examples (drop the data module), unless they became a data set."""
        if not self._done:
            self._done = True
            self._buf, self._seen = [], {}
            self.engine.once("relnav_tilde:tilde_drop(D)", D=self.module)


def _as_vars(t: Any, conv: dict) -> Any:
    """``t`` with every query variable '$VAR'(n) as the Prolog variable ``_V<n>`` (memoised)."""
    if isinstance(t, Compound):
        out = conv.get(t)
        if out is None:
            if t.name == "$VAR" and len(t.args) == 1 and isinstance(t.args[0], int):
                out = Var(f"_V{t.args[0]}")
            else:
                out = Compound(t.name, tuple(_as_vars(a, conv) for a in t.args))
            conv[t] = out
        return out
    if isinstance(t, list):
        return [_as_vars(a, conv) for a in t]
    return t


def _forest_vars(forest: list, conv: dict) -> list:
    return [Compound("p", (_as_vars(p.args[0], conv), p.args[1], _forest_vars(p.args[2], conv)))
            for p in forest]


def _forest_size(forest: list) -> int:
    return sum(1 + _forest_size(p.args[2]) for p in forest)


def candidate_forest(cands: Sequence[tuple]) -> list:
    """The candidates as a forest of their literals (``relnav_coverage:tilde_score_pack/6``).

    ``p(Lit, Ends, Kids)``: ``Ends`` are the numbers (from 1) of the
    candidates whose last literal this is, ``Kids`` the literals that follow.
    """
    root: dict = {}
    for i, cand in enumerate(cands, 1):
        level = root
        last = len(cand) - 1
        for j, lit in enumerate(cand):
            node = level.get(lit)
            if node is None:
                node = level[lit] = ([], {})
            if j == last:
                node[0].append(i)
            level = node[1]

    def build(level: dict) -> list:
        return [Compound("p", (lit, ends, build(kids))) for lit, (ends, kids) in level.items()]

    return build(root)


def _mode_literals(settings: Settings):
    """``(kind, line, text, lit)`` for every literal of an rmode or of a lookahead's extension."""
    for mode in settings.modes:
        for lit in mode.lits:
            yield "rmode", mode.line, mode.text, lit
    for la in settings.lookaheads:
        for lit in la.then:
            yield "lookahead", la.line, None, lit


def _check_literals(engine, module, settings: Settings) -> None:
    """No refinement literal may run a built-in or library predicate (else an unsafe error).

    A literal is evaluated as a goal in the data module; one whose predicate
    has no facts or clauses there would call the system or library
    predicate of that name (``shell/1``, ``maplist/2``).  Only the
    comparisons of the ACE language are built-ins a literal may name.
    """
    seen: set = set()
    for kind, line, text, lit in _mode_literals(settings):
        key = (lit.name, lit.arity)
        if lit.name in COMPARISONS or key in seen:
            continue
        seen.add(key)
        if engine.once("relnav_tilde:tilde_foreign_literal(D, N, A)", D=module, N=lit.name,
                       A=lit.arity) is not None:
            raise UnsafeInputError(
                f"{kind} names {lit.name}/{lit.arity}, a built-in or library predicate that the "
                "data does not define; a refinement literal may only name predicates of the "
                "knowledge base or background (or a comparison " + ", ".join(COMPARISONS) + ")",
                path=settings.path, line=line, term=text or _lit_text(lit))


def _lit_text(lit) -> str:
    """A mode literal as Prolog text (its constants as written, ``+X``/``-X``/``#`` otherwise)."""
    def arg(a) -> str:
        if a.kind == "const":
            return term(a.value)
        if a.kind == "#":
            return "#"
        return ("" if a.kind == "same" else a.kind) + (a.name or "_")
    return f"{atom(lit.name)}({', '.join(arg(a) for a in lit.args)})" if lit.args else atom(lit.name)


def _check_language(ds: Dataset) -> None:
    """Every rmode predicate must exist in the examples or background (else file:line error)."""
    rows = ds.engine.value("relnav_tilde:tilde_defined(D, Ps)", "Ps", D=ds.module)
    defined = {(str(r.args[0]), int(r.args[1])) for r in rows}
    for kind, line, text, lit in _mode_literals(ds.settings):
        if lit.name in COMPARISONS:
            continue
        if (lit.name, lit.arity) not in defined:
            if (lit.name, lit.arity) in ds.settings.types:
                ds.settings.warnings.append(
                    f"{ds.settings.path}:{line}: {lit.name}/{lit.arity} is declared but has "
                    "no facts or clauses in the data")
                continue
            raise InputError(f"{kind} names predicate {lit.name}/{lit.arity}, which is defined "
                             "neither in the knowledge base nor in the background",
                             path=ds.settings.path, line=line, term=text or _lit_text(lit))
