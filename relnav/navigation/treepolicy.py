"""Navigation policies as relational decision trees (Cocora et al. 2006, §III-C).

Examples are the local interpretations of optimal traces (see
:mod:`relnav.mdp.traces`), the class of each is the *name* of the abstract
action taken (``gotoRHP``); the language bias is a data file
(``relnav/domains/navigation.s``); the background knowledge
(``lowestconnected/2``, ``lowest_floor/2``) comes from the domain file.

Leaves are abstract actions.  After the tree is grown, each leaf's action
``gotoRHP(X, Y)`` gets its arguments bound to variables of the leaf's path
or left free, choosing the binding (one Prolog call per leaf, all bindings
scored at once) that

1. reproduces the most demonstrated ground actions of the leaf's examples,
2. then proposes the fewest alternatives,
3. then binds the most arguments (ties: first in order of enumeration).

Applying the policy to a state gives every ground instance of the fired
leaf's action whose domain precondition holds under a binding of the
leaf's path: several instances are equally good alternatives.

The saved policy (``.pl``) is a Prolog module, ``policy_`` + the file's stem,
exporting :data:`POLICY_EXPORTS`; it runs in plain ``swipl``
(``?- use_module('default.pl'), policy_action([in(r5), ro(r5), con(r5, r4),
hPass(r4)], A).`` gives ``A = gotoRHP(r5, r4).`` with no choice point), and its
header documents the state format, ``policy_action/2`` and ``policy_explain/3``.
relnav reads it with the safe reader, which accepts that leading directive only.
:class:`TreePolicy` evaluates it with one bridge call per decision and
implements the executor's ``Policy`` protocol (``alternatives(view)``).
"""
from __future__ import annotations

import itertools
import re
import tempfile
from pathlib import Path
from typing import Any, Iterable, Sequence

import numpy as np

from ..errors import InputError, ModelError, UnsafeInputError
from ..files import read_text
from ..loading import DOMAINS_DIR, Domain, load_domain, read_world
from ..prolog_text import Compound, String, Var, atom, functor_args, term
from ..tilde.data import Dataset, Example
from ..tilde.export import (EX, accessor_texts, clause_texts, comment_block, conj,
                            decision_list_lines, named, support_lines, thread, write_text)
from ..tilde.learner import TreeLearner
from ..tilde.refine import is_qvar, lit_text, qvar
from ..tilde.settings import Settings, read_settings
from ..tilde.tree import Leaf, Node, decision_list, leaves, num

NAVIGATION_BIAS = DOMAINS_DIR / "navigation.s"
#: Built-in buildings used for learning when no world is given (E1's training set).
TRAINING_WORLDS = ("hotel_h", "hotel_tall", "office_a")

_FRESH = 10_000


def trace_examples(traces: Iterable, dedupe: bool = True) -> list[Example]:
    """One example per (local interpretation, ground action) of the traces."""
    out: list[Example] = []
    seen: set = set()
    for tr in traces:
        for st in tr.steps:
            key = (getattr(tr, "world", None), st.facts, st.action)
            if dedupe and key in seen:
                continue
            seen.add(key)
            out.append(Example(tuple(st.facts), st.action.name, st.action))
    return out


def _domain_actions(domain: Domain, engine) -> dict[str, tuple[Compound, list]]:
    rows = engine.query("action(A, _P, Pre, _O)", module=domain.module)
    out: dict[str, tuple[Compound, list]] = {}
    for r in rows:
        a = r["A"]
        if isinstance(a, Compound) and a.name not in out:
            out[a.name] = (a, list(r["Pre"]))
    return out


def class_order(domain: Domain, labels) -> list[str]:
    """The classes of a policy learned from examples labelled ``labels``: the domain's actions
    in the domain's order, then any other label, sorted."""
    labels = set(labels)
    order = [a for a in domain.actions if a in labels]
    return order + sorted(labels - set(order))


def background_clauses(domain: Domain, engine) -> list:
    """The domain's background clauses as terms (variables Var), read with the safe reader."""
    heads = set(domain.background)
    out = []
    for rt in engine.read_file(domain.path, allow_clauses=True, check_bodies=False):
        t = rt.term
        h = t.args[0] if isinstance(t, Compound) and t.name == ":-" and len(t.args) == 2 else t
        name, args = functor_args(h)
        if (name, len(args)) in heads:
            out.append(t)
    return out


def _subst(t: Any, m: dict) -> Any:
    if isinstance(t, Var):
        return m[t.name]
    if isinstance(t, Compound):
        return Compound(t.name, tuple(_subst(a, m) for a in t.args))
    if isinstance(t, list):
        return [_subst(a, m) for a in t]
    return t


def _pre_vars(t: Any, acc: list) -> list:
    if isinstance(t, Var):
        if t.name not in acc:
            acc.append(t.name)
    elif isinstance(t, Compound):
        for a in t.args:
            _pre_vars(a, acc)
    elif isinstance(t, list):
        for a in t:
            _pre_vars(a, acc)
    return acc


def instantiate_action(template: Compound, pre: list, args: Sequence[Any]) -> tuple[Compound, list]:
    """The action with ``args`` and its precondition (plus object identity of the arguments)."""
    m = {v.name: a for v, a in zip(template.args, args) if isinstance(v, Var)}
    fresh = _FRESH + 100
    for name in _pre_vars(pre, []):
        if name not in m:
            m[name] = qvar(fresh)
            fresh += 1
    action = Compound(template.name, tuple(args))
    lits = [_subst(p, m) for p in pre]
    vs = [a for a in args if is_qvar(a)]
    for x, y in itertools.combinations(vs, 2):
        if x != y:
            lits.append(Compound("\\==", (x, y)))
    return action, lits


class PolicyLearner(TreeLearner):
    """A :class:`TreeLearner` whose leaves become abstract actions of ``domain``."""

    _PARAMS = TreeLearner._PARAMS + ("domain",)
    #: The tree's node clauses stay in Prolog after ``fit``: :meth:`_after_fit` binds the
    #: leaves' actions with them (and then frees them).
    _keep_nodes = True

    def __init__(self, domain: Domain | None = None, **params):
        super().__init__(**params)
        self.domain = domain

    def _after_fit(self, ds: Dataset) -> None:
        from relnav.bridge import get_engine

        engine = get_engine()
        domain = self.domain or load_domain()
        acts = _domain_actions(domain, engine)
        self.action_templates_ = acts
        root = ds.root_path()
        for path, leaf in decision_list(self.tree_):
            name = ds.classes[leaf.klass]
            if name not in acts:
                raise ModelError(f"class {name!r} is not an action of the domain {domain.path}")
            template, pre = acts[name]
            full = root + tuple(path)
            pvars: list[int] = []
            for l in full:
                for a in (l.args if isinstance(l, Compound) else ()):
                    if is_qvar(a) and a.args[0] not in pvars:
                        pvars.append(a.args[0])
            choices = [[qvar(_FRESH + i)] + [qvar(v) for v in pvars] for i in range(len(template.args))]
            options, insts = [], []
            for combo in itertools.product(*choices):
                bound = [a for a in combo if a.args[0] < _FRESH]
                if len(set(bound)) < len(bound):
                    continue
                action, lits = instantiate_action(template, pre, combo)
                options.append(Compound("a", (action, lits)))
                insts.append((action, lits, len(bound)))
            scores = engine.value("relnav_tilde:tilde_leaf_bindings(D, N, P, Os, Ss)", "Ss",
                                  D=ds.module, N=leaf.node_id, P=list(full), Os=options)
            best = max(range(len(insts)),
                       key=lambda i: (scores[i].args[0], -scores[i].args[1], insts[i][2], -i))
            leaf.action = insts[best][0]
            leaf.action_pre = insts[best][1]
            leaf.action_hits = int(scores[best].args[0])
        ds.free_nodes()


#: The predicates a policy module exports (its first term names them).
POLICY_EXPORTS = ("policy_action/2", "policy_explain/3", "policy_leaf/2", "policy_rule/2",
                  "policy_classes/1", "policy_check_state/1")

_MODULE_RE = re.compile(r"\A(\s*):- module\(([a-z][A-Za-z0-9_]*),")


def policy_module_name(name: str) -> str:
    """The module name of a policy called ``name`` (a file stem or a learner's name).

    Characters other than letters, digits and ``_`` become ``_``; the result
    starts with ``policy_`` (added unless ``name`` already starts so).
    ``policy_module_name("hotel-a")`` is ``policy_hotel_a``.
    """
    s = re.sub(r"[^A-Za-z0-9_]", "_", str(name)) or "learned"
    return s if s.startswith("policy_") else "policy_" + s


_USE_RE = re.compile(r"^% Use it from SWI-Prolog: the file is the module [A-Za-z0-9_]+\.\n"
                     r"%   \?- use_module\('[^'\n]*'\)\.$", re.M)


def with_module_name(text: str, name: str, file: str | None = None) -> str:
    """``text`` of a policy module with its module renamed after ``name``
    (:func:`policy_module_name`), the header's usage lines naming ``file``;
    a file without the directive is returned unchanged."""
    module = policy_module_name(name)
    out, n = _MODULE_RE.subn(lambda m: f"{m.group(1)}:- module({module},", text, count=1)
    if n:
        q = (file or module[len("policy_"):] + ".pl").replace("'", "\\'")
        out = _USE_RE.sub(lambda m: f"% Use it from SWI-Prolog: the file is the module {module}.\n"
                                    f"%   ?- use_module('{q}').", out, count=1)
    return out


_HEADER = """\
%
% Use it from SWI-Prolog: the file is the module {module}.
%   ?- use_module('{file}').
%   ?- policy_action([in(r5), ro(r5), con(r5, r4), hPass(r4)], A).
%   A = gotoRHP(r5, r4).
% To use several policies in one session, load each without importing and
% qualify the calls with the module names:
%   ?- use_module('a.pl', []), use_module('b.pl', []).
%   ?- policy_a:policy_action(S, A), policy_b:policy_action(S, B).
% (relnav itself reads the file as data with its safe reader, which accepts this
% leading module/2 directive and no other directive.)
%
% The state: a list of ground facts, the robot's local view (relnav's
% navigation executor builds it at every step):
%   in(P)         the place P the robot is in (exactly one such fact);
%   Label(Q)      one label fact per place seen: P and each neighbour, e.g.
%                 ro(Q) room, hPass(Q) horizontal passage, vPass(Q) vertical
%                 passage, eExit(Q) emergency exit, main(Q) entrance hall;
%   con(P, N)     one per neighbour N: a door from the robot's place P to N
%                 (always from P: con(N, P) is an error, not a silent failure);
%   floor(Q, F)   optional: place Q is on floor F (an integer), for P and
%                 the neighbours; places without one count as floor 0.
% Labels this policy tests: {labels}.
%
% The predicates (exported):
%   policy_action(+State, -Action) is nondet
%       An action the policy proposes in State: deterministic when there is
%       one, the equally good alternatives on backtracking (in standard order)
%       when there are several; fails when the clause that fires proposes none.
%   policy_explain(+State, ?Action, -Rule) is nondet
%       As policy_action/2, with Rule = policy_rule(N, Text): the clause of the
%       decision list below that fired, N its number, Text its ACE form.
%   policy_leaf(+State, -N) is semidet
%       N is the number of the clause that fires in State (no state check).
%   policy_rule(?N, ?Text) is nondet
%       The clauses of the decision list, numbered from 1.
%   policy_classes(-Actions) is det
%       The action names the policy was learned over.
%   policy_check_state(+State) is det
%       Throws type_error(list, State), instantiation_error, or a domain_error
%       (policy_state: not exactly one in/1 fact; con_from(P): a con/2 fact
%       that does not start at the robot's place P) unless State has the form
%       above.  policy_action/2 and policy_explain/3 call it first.
"""

_STATE_CHECK = [
    "% The state check (see the header); lookups by policy_member/2, which leaves no",
    "% choice point after the last element (as library(lists) member/2).",
    "policy_check_state(S) :- (is_list(S)->true;throw(error(type_error(list, S), "
    "context(policy_check_state/1, _)))), (ground(S)->true;throw(error(instantiation_error, "
    "context(policy_check_state/1, 'a state is a list of ground facts')))), "
    "findall(P, policy_member(in(P), S), Ps), (Ps=[P]->true;throw(error(domain_error(policy_state, S), "
    "context(policy_check_state/1, 'a state has exactly one in(Place) fact')))), "
    "forall(policy_member(con(X, Y), S), (X==P->true;throw(error(domain_error(con_from(P), con(X, Y)), "
    "context(policy_check_state/1, 'con(P, N) goes from the robot''s place P, in(P), to a neighbour N'))))).",
    "policy_member(X, [Y|T]) :- policy_member_(T, X, Y).",
    "policy_member_(_, X, X).",
    "policy_member_([Y|T], X, _) :- policy_member_(T, X, Y).",
]


def policy_text(model: PolicyLearner, name: str = "learned") -> str:
    """The saved policy module of a fitted :class:`PolicyLearner`.

    Its first term is ``:- module(policy_NAME, [policy_action/2, ...])``
    (:func:`policy_module_name` of ``name``; :meth:`TreePolicy.save` renames
    it after the file); its header documents the state format and the
    exported predicates.
    """
    from relnav.bridge import get_engine

    engine = get_engine()
    ds = model.dataset_
    names = dict(model.names_)
    typed = [(n, a) for (n, a) in ds.settings.types]
    acc, bg, keyed = accessor_texts(engine, ds, extra=typed)
    S = EX
    rules = decision_list(model.tree_)
    root = ds.root_path()
    leaf_clauses, action_clauses, rule_facts = [], [], []
    labels: set[str] = set()
    for i, (path, leaf) in enumerate(rules, 1):
        full = root + tuple(path)
        for v in [a.args[0] for l in [leaf.action] + list(leaf.action_pre)
                  for a in _qvars(l)]:
            names.setdefault(v, f"V{v}" if v < _FRESH else f"X{v - _FRESH}")
        for l in list(full) + list(leaf.action_pre):
            if isinstance(l, Compound) and len(l.args) == 1 and l.name != "in":
                labels.add(l.name)
        lits = [thread(named(l, names), keyed) for l in full]
        head = Compound("policy_leaf", (S, i))
        # a cut ends every clause with a body, so that policy_leaf/2 leaves no choice point
        body = lits + (["!"] if lits or i < len(rules) else [])
        leaf_clauses.append(Compound(":-", (head, conj(body))) if body else head)
        pre = [thread(named(l, names), keyed) for l in leaf.action_pre if l not in full]
        ahead = Compound("leaf_action", (S, i, named(leaf.action, names)))
        action_clauses.append(Compound(":-", (ahead, conj(lits + pre))))
        ace = (lit_text(leaf.action, model.names_) + (" :- " + ",".join(lit_text(l, model.names_) for l in path)
                                                if path else ""))
        rule_facts.append(Compound("policy_rule", (i, ace)))
    lt = clause_texts(engine, leaf_clauses)
    at = clause_texts(engine, action_clauses)
    s = model.summary()
    module = policy_module_name(name)
    out = [f":- module({module}, [{', '.join(POLICY_EXPORTS)}]).",
           "% relnav navigation policy: a relational decision tree learned from optimal traces.",
           f"% {ds.n} examples, {s['nodes']} nodes ({s['literals']} literals), "
           f"training accuracy {num(s['training_accuracy'])}."]
    out += _HEADER.format(module=module, file=module[len("policy_"):] + ".pl",
                          labels=", ".join(f"{l}/1" for l in sorted(labels)) or "none").splitlines()
    out.append("%")
    out += comment_block("Compact notation of the tree:", model.compact())
    out += comment_block("Equivalent prolog program (ACE's notation):", model.program())
    out.append("")
    out.append(f"policy_classes({term(list(model.classes_))}).")
    out += [clause_texts(engine, [r])[0] for r in rule_facts]
    out.append("")
    out.append("% All distinct ground actions the fired leaf proposes (equally good alternatives).")
    out.append("policy_action(S, A) :- policy_explain(S, A, _).")
    out.append("policy_explain(S, A, policy_rule(L, T)) :- policy_check_state(S), policy_leaf(S, L), "
               "policy_rule(L, T), findall(X, leaf_action(S, L, X), Xs), sort(Xs, Ys), "
               "policy_member(A, Ys).")
    out.append("")
    out += _STATE_CHECK
    out.append("")
    out += decision_list_lines("% The decision list: the first clause whose path holds gives the leaf.",
                               lt, rules)
    out.append("")
    out.append("% The ground instances of each leaf's action: path bindings + the action's precondition.")
    out += at
    out += support_lines(acc, bg)
    return "\n".join(out) + "\n"


def _qvars(t: Any) -> list:
    if is_qvar(t):
        return [t]
    if isinstance(t, Compound):
        out = []
        for a in t.args:
            out += _qvars(a)
        return out
    return []


def check_state(facts: Sequence[Any]) -> None:
    """Raise :class:`InputError` unless ``facts`` is a policy state: exactly one ``in(P)``
    and every ``con(X, Y)`` starting at the robot's place ``P`` (see a policy file's header)."""
    ins = [f.args[0] for f in facts if isinstance(f, Compound) and f.name == "in" and len(f.args) == 1]
    if len(ins) != 1:
        raise InputError(f"a policy state has exactly one in(Place) fact, this one has {len(ins)}",
                         term=term(list(facts)))
    p = ins[0]
    for f in facts:
        if isinstance(f, Compound) and f.name == "con" and len(f.args) == 2 and f.args[0] != p:
            raise InputError(f"con(P, N) goes from the robot's place P = {term(p)} to a neighbour N; "
                             f"{term(f)} does not", term=term(f))


def view_facts(view) -> list[Compound]:
    """The local interpretation of a :class:`~relnav.navigation.percept.LocalView`."""
    facts: list = [Compound("in", (view.place,)), Compound(view.label, (view.place,))]
    for n in sorted(view.doors):
        facts.append(Compound("con", (view.place, n)))
        facts.append(Compound(view.doors[n], (n,)))
    for p in [view.place] + sorted(view.doors):
        for f in view.floors.get(p, ()) if view.floors else ():
            facts.append(Compound("floor", (p, int(f))))
    return facts


def view_text(view) -> str:
    """The Prolog text of ``view_facts(view)``, written directly (the executor's per-step path)."""
    p = atom(view.place)
    parts = [f"in({p})", f"{atom(view.label)}({p})"]
    doors = view.doors
    ns = sorted(doors)
    for n in ns:
        q = atom(n)
        parts.append(f"con({p}, {q})")
        parts.append(f"{atom(doors[n])}({q})")
    floors = view.floors
    if floors:
        for n in [view.place] + ns:
            q = atom(n)
            for fl in floors.get(n, ()):
                parts.append(f"floor({q}, {int(fl)})")
    return "[" + ", ".join(parts) + "]"


def _load_policy_program(path: str | Path, engine) -> str:
    """Load a saved policy with the safe reader into a fresh data module; returns the module.

    The file's leading ``:- module(...)`` directive is accepted (and its
    name ignored); files written before policies were modules load too.
    """
    path = Path(path)
    if not path.exists():
        raise InputError("policy file does not exist", path=str(path))
    own = set()
    for rt in engine.read_file(path, allow_clauses=True, check_bodies=False, policy_module=True):
        t = rt.term
        head = t.args[0] if isinstance(t, Compound) and t.name == ":-" and len(t.args) == 2 else t
        if isinstance(head, Compound):
            own.add((head.name, len(head.args)))
        elif isinstance(head, str):
            own.add((head, 0))
    module = engine.new_module("program")
    engine.load_clauses(module, path, allow_clauses=True, allowed=sorted(own), policy_module=True)
    return module


class TreePolicy:
    """A learned navigation policy program, loaded into Prolog.

    :meth:`actions` and :meth:`explain` answer a decision with one bridge
    call; :meth:`alternatives` implements the executor's Policy protocol.
    """

    def __init__(self, module: str, path: str | None, rules: dict[int, str], text: str | None = None,
                 learner: PolicyLearner | None = None, engine=None):
        from relnav.bridge import get_engine

        self.module = module
        self.path = path
        self.rules = rules
        self.text = text
        self.learner = learner
        self.engine = engine or get_engine()
        self._fact_text: dict = {}
        #: Decisions already made, by state (the loaded program never changes, so a state's
        #: decision is fixed); ``None`` switches memoisation off.
        self.memo: dict | None = {}

    @classmethod
    def from_file(cls, path: str | Path, engine=None) -> "TreePolicy":
        """Load a saved policy with the safe reader."""
        from relnav.bridge import get_engine

        engine = engine or get_engine()
        text = read_text(path, "a policy file")
        try:
            module = _load_policy_program(path, engine)
        except UnsafeInputError as exc:
            if "policy_leaf(" in text:
                raise
            # a relnav tilde model, say, whose directives the reader refuses
            raise UnsafeInputError(f"{exc.message}; the file defines no policy_leaf/2, so it is not a policy "
                                   "program (relnav learn writes those; a relnav tilde model is queried in "
                                   "Prolog)", path=exc.path, line=exc.line, term=exc.term) from None
        if not engine.holds("current_predicate(policy_leaf/2)", module=module):
            raise InputError("not a policy program: it defines no policy_leaf/2", path=str(path))
        rows = engine.query("policy_rule(I, T)", module=module)
        return cls(module, str(path), {int(r["I"]): str(r["T"]) for r in rows}, text, engine=engine)

    @classmethod
    def from_text(cls, text: str, learner: PolicyLearner | None = None, engine=None) -> "TreePolicy":
        with tempfile.TemporaryDirectory() as d:
            p = write_text(Path(d) / "policy.pl", text)
            pol = cls.from_file(p, engine)
        pol.path, pol.learner = None, learner
        return pol

    def save(self, path: str | Path) -> Path:
        """Write the policy module to ``path``, its module named after the file's stem
        (:func:`policy_module_name`), so that policies saved under different names
        load side by side in one Prolog session."""
        if self.text is None:
            raise ModelError("this policy has no program text to save")
        p = Path(path)
        return write_text(p, with_module_name(self.text, p.stem, p.name))

    def _state_text(self, facts: Sequence[Any]) -> String:
        """The state as Prolog text; each fact is quoted once by relnav's ``term`` and cached."""
        cache = self._fact_text
        parts = []
        for f in facts:
            t = cache.get(f)
            if t is None:
                if len(cache) > 100_000:
                    cache.clear()
                t = cache[f] = term(f)
            parts.append(t)
        return String("[" + ", ".join(parts) + "]")

    def decide(self, facts: Sequence[Any]) -> tuple[int, list[Compound]]:
        """(leaf number, sorted ground actions) for a state (list of facts).

        The state is checked as the policy file's ``policy_check_state/1`` does
        (:func:`check_state`).  One bridge call for a state not seen before; a
        state seen before (same facts in the same order) is answered from :attr:`memo`.
        """
        check_state(facts)
        return self._decide_text(self._state_text(facts))

    def _decide_text(self, text: str) -> tuple[int, list[Compound]]:
        memo = self.memo
        if memo is not None:
            hit = memo.get(text)
            if hit is not None:
                return hit[0], list(hit[1])
        d = self.engine.apply("relnav_policy", "policy_decide_text", [self.module, String(text)])
        leaf, acts = d.args
        if memo is not None:
            if len(memo) > 100_000:
                memo.clear()
            memo[text] = (leaf, tuple(acts))
        return leaf, list(acts)

    def actions(self, facts: Sequence[Any]) -> list[Compound]:
        """Every ground action the policy proposes in the state ``facts``."""
        return self.decide(facts)[1]

    def explain(self, facts: Sequence[Any]) -> dict:
        """The clause that fired and the actions it proposes."""
        leaf, acts = self.decide(facts)
        return {"leaf": leaf, "clause": self.rules.get(leaf), "actions": [term(a) for a in acts]}

    def alternatives(self, view) -> list[str]:
        """Neighbour places the proposed actions lead to (the navigation Policy protocol)."""
        acts = self._decide_text(view_text(view))[1]
        targets = {str(a.args[-1]) for a in acts if isinstance(a, Compound) and a.args}
        return sorted(t for t in targets if t in view.doors)

    def __repr__(self) -> str:
        return f"TreePolicy({self.path or '<learned>'}, {len(self.rules)} rules)"


def learn_policy(worlds: Iterable[Any] = TRAINING_WORLDS, traces: Iterable | None = None,
                 bias: str | Path | Settings | None = None, domain: Domain | None = None,
                 max_per_start: int = 16, seed: int = 0, dedupe: bool = True,
                 **params) -> TreePolicy:
    """Learn a navigation policy from the optimal traces of ``worlds`` (or from ``traces``).

    ``worlds`` are built-in names, paths or :class:`~relnav.world.World`
    objects; ``bias`` defaults to the bundled ``navigation.s``; ``params``
    go to :class:`PolicyLearner` (``heuristic``, ``min_cases``, ...).
    """
    from relnav.bridge import get_engine

    engine = get_engine()
    settings = bias if isinstance(bias, Settings) else read_settings(bias or NAVIGATION_BIAS, engine)
    domain = domain or load_domain(engine=engine)
    if traces is None:
        from relnav.mdp.solve import solve_world
        from relnav.mdp.traces import optimal_traces

        traces = []
        for w in worlds:
            world = w if hasattr(w, "labels") else read_world(w, engine)
            traces += optimal_traces(world, solve_world(world), max_per_start=max_per_start, seed=seed)
    examples = trace_examples(traces, dedupe=dedupe)
    if not examples:
        raise InputError("no examples: the traces are empty")
    ds = Dataset.from_examples(examples, settings, background=background_clauses(domain, engine),
                               engine=engine,
                               classes=settings.classes or class_order(domain, {e.label for e in examples}))
    learner = PolicyLearner(domain=domain, **params).fit(ds)
    return TreePolicy.from_text(policy_text(learner), learner=learner, engine=engine)
