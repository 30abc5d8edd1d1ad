"""Saving a learned tree as a Prolog program that runs on its own.

The saved ``.pl`` file is data for relnav's safe reader (no directives but
``:- dynamic`` and ``:- discontiguous`` declarations) and plain Prolog for
``swipl``.  A predicate the background declares ``dynamic`` without giving
it clauses is declared so in the saved program too (calling it fails).

* Key layout (:func:`key_model_text`): ACE's program itself, e.g.
  ``bongard(A, pos) :- triangle(A, B), config(A, B, up), !.`` ...
  ``bongard(_, neg).``, plus the background; consult it, load the facts of
  a key and ask ``?- bongard(Key, C).``
* Models layout and Python examples: consult it and ask
  ``?- class(Example, C).`` where ``Example`` is the list of the example's
  facts (a model's facts as written in the ``.kb``).  For a navigation
  policy the query is ``?- policy_action(State, A).`` with ``State`` the
  list of facts of a local interpretation (see :mod:`relnav.navigation.treepolicy`).

Layout of a classification file::

    % the compact tree and ACE's program, as comments
    tilde_classes([fix, sendback, ok]).
    class(Ex, sendback) :- worn(Ex, A), not_replaceable(A), !.
    % 6.0/6.0=1.0.
    ...
    worn(Ex, A) :- tilde_fact(worn(A), Ex).      % example facts: looked up in Ex
    replaceable(gear).                           % background, key threaded as Ex
    tilde_fact(F, [F|_]).
    tilde_fact(F, [_|T]) :- tilde_fact(F, T).

Every keyed predicate (one with facts in the examples, or background
calling such) takes the example list as its first argument.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any, Iterable, Sequence

from ..errors import InputError
from ..prolog_text import Compound, term
from .refine import is_qvar
from .tree import decision_list, num

EX = Compound("$VAR", ("Ex",))
HELPERS = ["tilde_fact(F, [F|_]).", "tilde_fact(F, [_|T]) :- tilde_fact(F, T).",
           "tilde_fact(F, '$relnav_state') :- tilde_state_fact('$relnav_state', F).",
           "tilde_state_fact('$none', '$none').",
           "tilde_key([F|_], K) :- arg(1, F, K).", "tilde_key([], _)."]


def named(t: Any, names: dict[int, str]) -> Any:
    """Replace query variables by '$VAR'(Name) with the model's names."""
    if is_qvar(t):
        return Compound("$VAR", (names.get(t.args[0], f"V{t.args[0]}"),))
    if isinstance(t, Compound):
        return Compound(t.name, tuple(named(a, names) for a in t.args))
    return t


def thread(lit: Any, keyed: set, ex: Any = EX) -> Any:
    """A literal of the tree as called in the exported program (example list first)."""
    if isinstance(lit, Compound) and lit.name == "$key":
        return Compound("tilde_key", (ex, lit.args[0]))
    if isinstance(lit, str):
        return Compound(lit, (ex,)) if (lit, 0) in keyed else lit
    if (lit.name, len(lit.args)) in keyed:
        return Compound(lit.name, (ex,) + tuple(lit.args))
    return lit


def conj(lits: Sequence[Any]) -> Any:
    if not lits:
        return "true"
    out = lits[-1]
    for l in reversed(lits[:-1]):
        out = Compound(",", (l, out))
    return out


def clause_texts(engine, clauses: list[Any]) -> list[str]:
    """One-line texts of clauses (variables '$VAR'(Name); singletons written ``_``)."""
    if not clauses:
        return []
    return [str(t) for t in engine.value("relnav_tilde:tilde_clause_texts(Cs, Ts)", "Ts", Cs=clauses)]


def accessor_texts(engine, ds, extra: Iterable[tuple[str, int]] = ()) -> tuple[list[str], set]:
    """Accessor clauses for the example predicates, background clause texts, keyed set."""
    info = engine.value("relnav_tilde:tilde_pred_info(D, E, B)", "E", D=ds.module)
    ex_preds = {(str(p.args[0]), int(p.args[1])) for p in info}
    keyed = set(ds.keyed())
    bg_rows = engine.value("relnav_tilde:tilde_thread_clauses(D, 'Ex', Ts)", "Ts", D=ds.module)
    bg = [str(t) for t in bg_rows]
    defined_bg = set()
    for t in bg:
        head = t.split(":-")[0].strip().rstrip(".")
        name = head.split("(")[0]
        defined_bg.add(name)
    preds = set(ex_preds)
    for n, a in extra:
        if (n, a) not in keyed and n not in defined_bg:
            preds.add((n, a))
            keyed.add((n, a))
    acc = []
    for n, a in sorted(preds):
        xs = tuple(Compound("$VAR", (f"X{i}",)) for i in range(1, a + 1))
        head = Compound(n, (EX,) + xs)
        fact = Compound(n, xs) if a else n
        acc.append(Compound(":-", (head, Compound("tilde_fact", (fact, EX)))))
    return clause_texts(engine, acc), bg, keyed


def _spec_pis(spec: Any) -> list[tuple[str, int]]:
    """The Name/Arity pairs of a declaration's predicate indicators (``p/1, q/2`` or a list)."""
    if isinstance(spec, list):
        return [pi for x in spec for pi in _spec_pis(x)]
    if isinstance(spec, Compound) and spec.name == "," and len(spec.args) == 2:
        return _spec_pis(spec.args[0]) + _spec_pis(spec.args[1])
    return [(str(spec.args[0]), int(spec.args[1]))]


def _declaration(t: Any) -> Any:
    """The declaration ``D`` of a background term ``:- D``, else ``None``."""
    if isinstance(t, Compound) and t.name == ":-" and len(t.args) == 1:
        return t.args[0]
    return None


def _head_pi(t: Any) -> tuple[str, int]:
    head = t.args[0] if isinstance(t, Compound) and t.name == ":-" and len(t.args) == 2 else t
    return (head.name, len(head.args)) if isinstance(head, Compound) else (str(head), 0)


def declared_only(terms: Sequence[Any], exclude: Iterable[tuple[str, int]] = ()) -> list[tuple[str, int]]:
    """Predicates the background declares ``dynamic`` and gives no clauses (in order), except
    ``exclude``: a saved program declares them, so that calling one fails as in learning."""
    own = {_head_pi(t) for t in terms if _declaration(t) is None} | set(exclude)
    out: list[tuple[str, int]] = []
    for t in terms:
        d = _declaration(t)
        if isinstance(d, Compound) and d.name == "dynamic" and len(d.args) == 1:
            out += [pi for pi in _spec_pis(d.args[0]) if pi not in own and pi not in out]
    return out


def dynamic_lines(comment: str, pis: Sequence[tuple[str, int]]) -> list[str]:
    """``comment`` and one ``:- dynamic`` declaration of ``pis`` (nothing if there are none)."""
    if not pis:
        return []
    return [comment, ":- dynamic " + ", ".join(f"{term(n)}/{a}" for n, a in pis) + ".", ""]


def decision_list_lines(header: str, texts, rules) -> list[str]:
    """``header``, then each clause text of a decision list followed by its leaf's
    ``% covered/total=accuracy.`` comment, as ACE writes them."""
    out = [header]
    for t, (_path, leaf) in zip(texts, rules):
        acc = leaf.correct / leaf.total if leaf.total else 0.0
        out += [t, f"% {num(leaf.correct)}/{num(leaf.total)}={num(acc)}."]
    return out


def comment_block(title: str, text: str) -> list[str]:
    """``text`` as Prolog comment lines under the comment ``title``."""
    return [f"% {title}"] + [("%   " + l).rstrip() for l in text.rstrip("\n").split("\n")] + ["%"]


def model_text(model) -> str:
    """The saved program of a fitted :class:`~relnav.tilde.learner.TreeLearner`."""
    from relnav.bridge import get_engine

    engine = get_engine()
    ds = model.dataset_
    if model._key_target() is not None:
        return key_model_text(model, engine)
    names = model.names_
    typed = [(n, a) for (n, a) in ds.settings.types]
    acc, bg, keyed = accessor_texts(engine, ds, extra=typed)
    rules = decision_list(model.tree_)
    clauses = []
    for i, (path, leaf) in enumerate(rules):
        lits = [thread(named(l, names), keyed) for l in ds.root_path() + tuple(path)]
        head = Compound("class", (EX, model.classes_[leaf.klass]))
        if i < len(rules) - 1:
            lits.append("!")
        clauses.append(Compound(":-", (head, conj(lits))) if lits else head)
    texts = clause_texts(engine, clauses)
    s = model.summary()
    out = ["% relnav TILDE model (learning from interpretations).",
           "% Query: ?- class(Example, Class).  Example = the list of the example's facts,",
           "% e.g. ?- class([worn(gear), worn(engine)], C).",
           f"% Learned from {ds.settings.path or 'Python examples'}: {ds.n} examples, "
           f"{s['nodes']} nodes ({s['literals']} literals), training accuracy {num(s['training_accuracy'])}.",
           "%"]
    out += comment_block("Compact notation of the tree:", model.compact())
    out += comment_block("Equivalent prolog program (ACE's notation, the example's facts implicit):",
                          model.program())
    out.append("")
    out.append(f"tilde_classes({term(list(model.classes_))}).")
    out.append("")
    out += dynamic_lines("% Declared dynamic by the background, without clauses: calling them fails.",
                         declared_only(ds.background_terms(), exclude=keyed))
    out += decision_list_lines("% The decision list: the first clause whose body holds gives the class.",
                               texts, rules)
    out += support_lines(acc, bg)
    return "\n".join(out) + "\n"


def _clause_names(lits: Sequence[Any], first: tuple = ()) -> dict[int, str]:
    """A, B, ... for the variables of a clause occurring more than once, in order of appearance.

    ``first`` (the key variable) comes first; variables occurring once get ``_``.
    """
    from .refine import var_name

    order: list[int] = list(first)
    count: dict[int, int] = {v: 1 for v in first}

    def visit(t):
        if is_qvar(t):
            v = t.args[0]
            if v not in count:
                order.append(v)
            count[v] = count.get(v, 0) + 1
        elif isinstance(t, Compound):
            for a in t.args:
                visit(a)

    for l in lits:
        visit(l)
    names: dict[int, str] = {}
    shared = 0
    for v in order:
        if count[v] > 1:
            names[v] = var_name(shared)
            shared += 1
        else:
            names[v] = "_"
    return names


def key_model_text(model, engine) -> str:
    """The saved program of a key-layout tree: ACE's program as plain Prolog.

    ``target(A, pos) :- triangle(A, B), ..., !.`` down to the last leaf's
    ``target(_, neg).``, then the background's clauses (except the target's
    own, which the tree replaces), and ``:- dynamic`` declarations of the
    example predicates so that a key whose facts lack one of them still gets
    its class.  Query, once the key's facts are loaded (consulted or
    asserted): ``?- target(Key, C).``
    """
    from .data import _to_prolog_vars

    ds = model.dataset_
    name, arity, kp, cp = model._key_target()
    rules = decision_list(model.tree_)
    clauses = []
    for i, (path, leaf) in enumerate(rules):
        names = _clause_names(path, (1,))
        lits = [named(l, names) for l in path]
        args = [Compound("$VAR", ("_",))] * arity
        args[kp - 1] = Compound("$VAR", (names[1],))
        args[cp - 1] = model.classes_[leaf.klass]
        head = Compound(name, tuple(args))
        if i < len(rules) - 1:
            lits.append("!")
        clauses.append(Compound(":-", (head, conj(lits))) if lits else head)
    texts = clause_texts(engine, clauses)
    info = engine.value("relnav_tilde:tilde_pred_info(D, E, B)", "E", D=ds.module)
    ex_preds = sorted({(str(p.args[0]), int(p.args[1])) for p in info} - {(name, arity)})
    terms = ds.background_terms()
    bg = []
    for t in terms:
        d = _declaration(t)
        if d is None and _head_pi(t) != (name, arity):
            bg.append(_to_prolog_vars(t))
        elif isinstance(d, Compound) and d.name == "discontiguous":
            bg.append(_to_prolog_vars(t))       # the clauses keep the file's order
    declared = declared_only(terms, exclude=set(ex_preds) | {(name, arity)})
    s = model.summary()
    target_q = f"{term(name)}(Key, Class)" if (kp, cp) == (1, 2) else f"{term(name)}/{arity}"
    out = ["% relnav TILDE model (learning from interpretations, ACE's key layout).",
           f"% Query, once the facts of a key are loaded: ?- {target_q}.",
           f"% Learned from {ds.settings.path or 'Python examples'}: {ds.n} examples, "
           f"{s['nodes']} nodes ({s['literals']} literals), training accuracy {num(s['training_accuracy'])}.",
           "%"]
    out += comment_block("Compact notation of the tree:", model.compact())
    out += comment_block("Equivalent prolog program:", model.program())
    out.append("")
    if ex_preds:
        out.append("% The example predicates: their facts are the keys' (loaded by the user).")
        out.append(":- dynamic " + ", ".join(f"{term(n)}/{a}" for n, a in ex_preds) + ".")
        out.append("")
    out += dynamic_lines("% Declared dynamic by the background, without clauses: calling them fails.",
                         declared)
    out += decision_list_lines("% The decision list: the first clause whose body holds gives the class.",
                               texts, rules)
    if bg:
        out += ["", "% Background knowledge."] + clause_texts(engine, bg)
    return "\n".join(out) + "\n"


def support_lines(acc: list[str], bg: list[str]) -> list[str]:
    """The tail of a saved program: fact accessors ``acc``, background ``bg``, lookup helpers."""
    out = [""]
    if acc or bg:
        out.append("% Facts of the example (looked up in the list Ex) and background knowledge.")
        # keep the clauses of one predicate together
        groups: dict[str, list[str]] = {}
        for t in acc + bg:
            key = t.split(":-")[0].strip().rstrip(".")
            name = key.split("(")[0]
            arity = key.count(",") + 1 if "(" in key else 0
            groups.setdefault(name, []).append(t)
        for _, ts in groups.items():
            out += ts
        out.append("")
    out.append("% Looking up a fact in a list of facts (member/2, without library dependence);")
    out.append("% relnav's policy_decide/4 may instead assert a state's facts as tilde_state_fact/2")
    out.append("% and pass '$relnav_state', so that lookups use Prolog's clause indexing.")
    out += HELPERS
    return out


def write_text(path: str | Path, text: str) -> Path:
    """Write ``text`` atomically (temporary file renamed)."""
    from relnav.files import write_atomic

    return write_atomic(path, text)


def save_model(model, path: str | Path) -> Path:
    """Save a fitted tree as a stand-alone Prolog program (see module docstring)."""
    return write_text(path, model_text(model))


def load_program(path: str | Path, engine=None) -> str:
    """Load a saved program as data (safe reader) into a fresh module; returns the module.

    Its ``:- dynamic`` declarations (key layout) declare predicates; nothing
    in the file is run.
    """
    from relnav.bridge import get_engine

    engine = engine or get_engine()
    path = Path(path)
    if not path.exists():
        raise InputError("program file does not exist", path=str(path))
    module = engine.new_module("program")
    engine.once("relnav_tilde:tilde_load_program(F, M)", F=str(path), M=module)
    engine.note_file(module, path)          # errors raised by the program's code name the file
    return module


def program_predict(module: str, examples: Sequence[Sequence[Any]], engine=None,
                    head: str = "class") -> list:
    """Classes the loaded program gives to each example (list of facts); ``None`` if none."""
    from relnav.bridge import get_engine

    engine = engine or get_engine()
    cs = engine.value("relnav_tilde:tilde_program_classify(M, H, Es, Cs)", "Cs", M=module, H=head,
                      Es=[list(e) for e in examples])
    return [None if c == "none" else c for c in cs]


def program_predict_keys(module: str, target: tuple[str, int, int, int], keys: Sequence[Any],
                         examples: Sequence[Sequence[Any]], engine=None) -> list:
    """Classes a loaded key-layout program gives to each key, its facts added for the query.

    ``target`` is (name, arity, key position, class position); ``examples[i]``
    the facts of ``keys[i]`` (key as written in them); ``None`` if no class.
    """
    from relnav.bridge import get_engine

    engine = engine or get_engine()
    t = Compound("target", tuple(target))
    exs = [Compound("k", (k, list(fs))) for k, fs in zip(keys, examples)]
    cs = engine.value("relnav_tilde:tilde_program_classify_keys(M, T, Es, Cs)", "Cs", M=module,
                      T=t, Es=exs)
    return [None if c == "none" else c for c in cs]
