"""Learned navigation trees are T-R programs (issue 5; Nilsson 2000 §IV, Cocora et al. 2006 §III-C).

:func:`tree_program` converts a navigation policy learned by the tree learner
(:class:`relnav.navigation.treepolicy.TreePolicy`, or its saved ``.pl`` file) into a
T-R program of the file format of :mod:`relnav.tr.program`:

* rule 1 is the goal, ``(in(P), main(P)) -> nil`` (the world's goal label);
* rule ``i + 1`` is leaf ``i`` of the tree's decision list (the saved
  ``leaf_action/3`` clause ``i``): its condition is the leaf's path plus the
  precondition of its abstract action, its action ``durative(gotoXY(A, B))``
  with the arguments bound by the condition.  All solutions of the condition
  are the tree's equally good alternatives (``relnav_tr:tr_actions/5``);
* when a leaf's action precondition adds tests beyond its path, the tree's leaf
  can fire with no executable action (it proposes nothing); rule ``i + 1`` is
  then followed by ``path_i -> durative(none)`` so that the T-R program decides
  exactly as the tree does (``none`` is "no move": the navigation world leaves
  the robot where it is);
* the background predicates of the policy (``lowestconnected/2``,
  ``lowest_floor/2``) become ``tr_define/2`` facts, interpreted by the condition
  meta-interpreter (nothing of the policy file is ever called).

Decisions are compared with :func:`decide` (the T-R side) and
``TreePolicy.decide`` (the tree side).  :func:`navigation_model` builds the
explicit action model of a building (one state per place: its local view;
``next(P, Action(P, Q), Q)`` for every door and abstract action) for the
regression check of :mod:`relnav.tr.analysis`.  :class:`NavigationWorld` runs
a program in a building with the T-R interpreter.
"""
from __future__ import annotations

import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable

from relnav.errors import InputError
from relnav.prolog_text import Compound, Var, functor_args, term
from relnav.tilde.export import conj
from relnav.tr.program import pretty

#: Predicates of a saved policy program that are machinery, not background knowledge.
MACHINERY = {"policy_classes", "policy_rule", "policy_action", "policy_leaf", "leaf_action",
             "policy_explain", "policy_check_state", "policy_member", "policy_member_",
             "tilde_fact", "tilde_state_fact", "tilde_key"}
NO_MOVE = "none"


def _policy_terms(policy) -> list:
    """The clauses of a saved policy (path or :class:`TreePolicy`), read safely."""
    from relnav.bridge import get_engine
    eng = get_engine()
    path = policy if isinstance(policy, (str, Path)) else getattr(policy, "path", None)
    if path is not None and Path(path).exists():
        return [t.term for t in eng.read_file(path, allow_clauses=True, check_bodies=False,
                                                policy_module=True)]
    text = getattr(policy, "text", None)
    if text is None:
        raise InputError("the policy has neither a file nor program text")
    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / "policy.pl"
        p.write_text(text, encoding="utf-8")
        return [t.term for t in eng.read_file(p, allow_clauses=True, check_bodies=False,
                                                    policy_module=True)]


def _split(t: Any) -> tuple[Any, Any]:
    if isinstance(t, Compound) and t.name == ":-" and len(t.args) == 2:
        return t.args[0], t.args[1]
    return t, "true"


def _conj(t: Any) -> list:
    if isinstance(t, Compound) and t.name == "," and len(t.args) == 2:
        return _conj(t.args[0]) + _conj(t.args[1])
    return [t]


def _and(lits: list) -> Any:
    return conj([l for l in lits if l != "true"])


def _strip(t: Any, ex: Var, accessors: set) -> Any:
    """Drop the example argument ``ex`` from every literal; remove cuts."""
    if isinstance(t, Compound):
        if t.name in (",", ";", "->") and len(t.args) == 2:
            a, b = (_strip(x, ex, accessors) for x in t.args)
            if t.name == ",":
                return _and([x for x in _conj(a) + _conj(b) if x != "!"])
            return Compound(t.name, (a, b))
        if t.name in ("\\+",) and len(t.args) == 1:
            return Compound(t.name, (_strip(t.args[0], ex, accessors),))
        if t.name in ("aggregate_all", "findall") and len(t.args) == 3:
            return Compound(t.name, (t.args[0], _strip(t.args[1], ex, accessors), t.args[2]))
        if t.args and t.args[0] == ex:
            rest = t.args[1:]
            return Compound(t.name, rest) if rest else t.name
    return "true" if t == "!" else t


@dataclass
class Converted:
    """A converted policy: the program ``text`` and, per rule index, the tree leaf it
    stands for (``0`` for the goal rule)."""

    text: str
    leaf_of: dict = field(default_factory=dict)
    name: str = "navigate"


def tree_program(policy, *, name: str = "navigate", goal_label: str = "main") -> Converted:
    """The T-R program of a learned navigation policy (see the module docstring)."""
    terms = _policy_terms(policy)
    accessors: set = set()
    leaf_paths: dict[int, Any] = {}
    leaf_actions: dict[int, tuple] = {}
    background: list = []
    for t in terms:
        head, body = _split(t)
        hname, hargs = functor_args(head)
        if (hname == "tilde_fact" or hname in MACHINERY) and hname not in ("policy_leaf",
                                                                           "leaf_action"):
            continue
        if hname == "policy_leaf":
            ex = hargs[0]
            leaf_paths[int(hargs[1])] = (ex, body)
        elif hname == "leaf_action":
            leaf_actions[int(hargs[1])] = (hargs[0], hargs[2], body)
        elif isinstance(body, Compound) and body.name == "tilde_fact":
            accessors.add((hname, len(hargs) - 1))     # an accessor: a belief atom
        else:
            background.append((head, body))
    if not leaf_actions:
        raise InputError("not a navigation policy: no leaf_action/3 clauses")
    out = [f"% T-R program converted from a learned navigation tree (relnav/navigation/tr_program.py).",
           f"% Rule 1 is the goal; rule i+1 is leaf i of the tree's decision list.",
           f"tr_program({name}).",
           f"tr_doc({name}, \"Learned navigation tree as a T-R program, goal first.\").",
           f"tr_rule({name}, 1, (in(P), {goal_label}(P)), nil)."]
    index = 2
    leaf_of = {1: 0}
    for i in sorted(leaf_actions):
        ex, action, body = leaf_actions[i]
        cond = _strip(body, ex, accessors)
        out.append(f"% leaf {i}")
        out.append(f"tr_rule({name}, {index},\n    {pretty(cond, 999)},\n    durative({term(action)})).")
        leaf_of[index] = i
        index += 1
        if i in leaf_paths:
            pex, pbody = leaf_paths[i]
            path = _strip(pbody, pex, accessors)
            if _needs_guard(path, cond):
                out.append(f"% leaf {i} fires but its action's precondition fails: no move")
                out.append(f"tr_rule({name}, {index}, {pretty(path, 999)}, durative({NO_MOVE})).")
                leaf_of[index] = i
                index += 1
    for head, body in background:
        h = _strip(head, functor_args(head)[1][0], accessors) if functor_args(head)[1] else head
        ex = functor_args(head)[1][0] if functor_args(head)[1] else None
        b = _strip(body, ex, accessors) if ex is not None else body
        out.append(f"tr_define({term(h)},\n    {pretty(b, 999)}).")
    return Converted("\n".join(out) + "\n", leaf_of, name)


def _needs_guard(path: Any, cond: Any) -> bool:
    """Whether the leaf's action condition tests more than its path.  ``X \\== Y`` is
    implied when the path has ``con(X, Y)`` (a door never connects a place to itself)."""
    p = {term(x) for x in _conj(path)}
    for x in _conj(cond):
        if term(x) in p:
            continue
        if isinstance(x, Compound) and x.name == "\\==" and len(x.args) == 2:
            a, b = x.args
            if {term(Compound("con", (a, b))), term(Compound("con", (b, a)))} & p:
                continue
        return True
    return False


def decide(engine, module: str, facts: Iterable[Any], root: Any = "navigate") -> tuple[int | None, list]:
    """``(rule index, sorted ground actions)`` of the T-R program in ``module`` on the
    state ``facts`` (``(None, [])`` when no rule holds); one Prolog call."""
    from relnav.tr.program import normalize
    r = engine.once("(relnav_tr:tr_actions(PM, state(S), Root, I, As) -> true ; I = none, As = [])",
                    PM=module, S=list(facts), Root=root)
    if r["I"] == "none":
        return None, []
    return int(r["I"]), [normalize(a) for a in r["As"]]


def navigation_model(world, domain_actions: Iterable[str]) -> list:
    """The explicit action model of a building: ``state(P, Facts)`` (P's true local view)
    for every place, ``next(P, A(P, Q), Q)`` for every door P-Q and abstract action name
    A, and ``init(Facts)`` for every place (every place is a possible start)."""
    from relnav.navigation.percept import adjacency, true_view
    from relnav.navigation.treepolicy import view_facts
    adj = adjacency(world)
    facts: list = []
    for p in world.places:
        view = view_facts(true_view(world, p, adj))
        facts.append(Compound("state", (p, view)))
        facts.append(Compound("init", (view,)))
        facts.append(Compound("next", (p, NO_MOVE, p)))
        for q in adj[p]:
            for a in domain_actions:
                facts.append(Compound("next", (p, Compound(a, (p, q)), q)))
    return facts


def tree_decision(policy, facts) -> tuple[int, list]:
    """The tree policy's decision ``(leaf, sorted ground actions)`` on ``facts``."""
    leaf, acts = policy.decide(list(facts))
    return int(leaf), sorted(acts, key=term)


def compare(policy, converted: Converted, worlds, *, engine=None) -> dict:
    """Decisions of the tree and of its T-R program on every place of every world.

    A non-goal place agrees when the T-R active rule stands for the tree's leaf and
    the rule's set of ground actions equals the tree's (``none`` = the empty set);
    a goal place agrees when the T-R goal rule is active.  Returns counts and the
    disagreeing ``(world, place, tree decision, T-R decision)``.
    """
    from relnav.bridge import get_engine
    from relnav.navigation.percept import adjacency, true_view
    from relnav.navigation.treepolicy import view_facts
    from relnav.tr.program import load_programs_text
    eng = engine or get_engine()
    ps = load_programs_text(converted.text, engine=eng)
    pm = eng.new_module("trnav")
    out = {"states": 0, "agree": 0, "goal_states": 0, "disagreements": []}
    try:
        eng.set_facts(pm, ps.facts())
        for world in worlds:
            adj = adjacency(world)
            goals = set(world.goals())
            for p in world.places:
                facts = view_facts(true_view(world, p, adj))
                rule, tacts = decide(eng, pm, facts, converted.name)
                out["states"] += 1
                if p in goals:
                    out["goal_states"] += 1
                    ok, tree = rule == 1, None
                else:
                    tree = tree_decision(policy, facts)
                    moves = sorted((a.args[0] for a in tacts
                                    if isinstance(a, Compound) and a.args[0] != NO_MOVE), key=term)
                    ok = converted.leaf_of.get(rule) == tree[0] and \
                        [term(a) for a in moves] == [term(a) for a in tree[1]]
                if ok:
                    out["agree"] += 1
                else:
                    out["disagreements"].append((world.name, p, tree, (rule, [term(a) for a in tacts])))
    finally:
        eng.clear_module(pm)
    return out


class NavigationWorld:
    """A building as a T-R world: the percepts are the true local view of the robot's
    place; ``execute(gotoXY(A, B))`` moves to ``B`` when ``B`` is a neighbour
    (``none`` and anything else leaves the robot in place)."""

    def __init__(self, world, start: str):
        from relnav.navigation.percept import adjacency
        self.world = world
        self.adj = adjacency(world)
        self.place = start
        self.path = [start]

    def percepts(self) -> list:
        from relnav.navigation.percept import true_view
        from relnav.navigation.treepolicy import view_facts
        return view_facts(true_view(self.world, self.place, self.adj))

    def execute(self, action) -> bool:
        if isinstance(action, Compound) and action.args and str(action.args[-1]) in self.adj[self.place]:
            self.place = str(action.args[-1])
        self.path.append(self.place)
        return True


def run_from_every_place(converted: Converted, world, *, root: str = "navigate",
                         max_ticks: int = 50, engine=None) -> list[tuple[str, Any, list[str]]]:
    """Run the converted program with the T-R interpreter in ``world`` from every place:
    ``(start, Run, path)`` per place, in the world's order."""
    from relnav.tr.interpreter import Interpreter
    from relnav.tr.program import load_programs_text

    out = []
    with Interpreter(load_programs_text(converted.text, engine=engine), engine=engine) as it:
        for start in world.places:
            nw = NavigationWorld(world, start)
            run = it.run(nw, root, max_ticks=max_ticks, raise_on_error=False)
            out.append((start, run, nw.path))
    return out
