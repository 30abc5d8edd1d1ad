"""Relational decision trees: nodes, leaves, and ACE's two ways of printing them.

A :class:`Node` holds a conjunction (tuple of literals, see
:mod:`relnav.tilde.refine`) that may share variables with the conjunctions
on the yes-path above it; its test is the conjunction of the whole yes-path
plus its own.  ``yes`` is the left branch.  A :class:`Leaf` predicts class
``klass`` (index into the class list); for navigation policies ``action``
is the leaf's abstract action, whose arguments may be path variables.

Printing follows ACE (Tilde 2.2) exactly::

    worn(A) ?
    +--yes: not_replaceable(A) ?
    |       +--yes: [sendback] [6.0/6.0]
    |       +--no:  [fix] [6.0/6.0]
    +--no:  [ok] [3.0/3.0]

and the equivalent Prolog program, an ordered decision list (one clause per
leaf, left to right, a cut after every clause but the last, and a comment
``% correct/covered=accuracy.`` under each)::

    class([sendback]) :- worn(A),not_replaceable(A), !.
    % 6.0/6.0=1.0.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Iterator, Union

import numpy as np

from .heuristics import leaf_error
from .refine import is_qvar, lit_text, lit_vars, var_name


#: Variables numbered from here are free action arguments (printed ``_``).
FREE_VAR_BASE = 10_000


@dataclass
class Leaf:
    counts: np.ndarray
    klass: int
    node_id: int = -1
    action: Any = None

    @property
    def total(self) -> float:
        return float(np.sum(self.counts))

    @property
    def correct(self) -> float:
        return float(self.counts[self.klass]) if len(self.counts) else 0.0


@dataclass
class Node:
    conj: tuple
    yes: "Tree"
    no: "Tree"
    counts: np.ndarray
    node_id: int = -1
    new_vars: tuple = ()
    mode: int = -1
    #: Other candidates whose heuristic value equalled the chosen one's (lost the tie-break).
    ties: tuple = ()


Tree = Union[Node, Leaf]


def num(x: float) -> str:
    """ACE's number format: ``6.0``, ``1.0``, ``0.833333333333333``."""
    s = "%.15g" % float(x)
    return s if any(c in s for c in ".en") else s + ".0"


def leaves(tree: Tree) -> Iterator[Leaf]:
    if isinstance(tree, Leaf):
        yield tree
    else:
        yield from leaves(tree.yes)
        yield from leaves(tree.no)


def internal_nodes(tree: Tree) -> Iterator[Node]:
    if isinstance(tree, Node):
        yield tree
        yield from internal_nodes(tree.yes)
        yield from internal_nodes(tree.no)


def n_nodes(tree: Tree) -> int:
    """Internal (test) nodes, as ACE counts them."""
    return sum(1 for _ in internal_nodes(tree))


def n_literals(tree: Tree) -> int:
    return sum(len(n.conj) for n in internal_nodes(tree))


def error_estimate(tree: Tree, cf: float = 0.25) -> float:
    """C4.5 pessimistic error estimate: sum over the leaves."""
    return float(sum(leaf_error(l.counts, cf) for l in leaves(tree)))


def decision_list(tree: Tree, path: tuple = ()) -> list[tuple[tuple, Leaf]]:
    """(yes-path literals, leaf) for every leaf, left to right."""
    if isinstance(tree, Leaf):
        return [(path, tree)]
    return decision_list(tree.yes, path + tuple(tree.conj)) + decision_list(tree.no, path)


def variable_names(tree: Tree, first: tuple[int, ...] = ()) -> dict[int, str]:
    """A, B, ... for the variables in order of first appearance (depth first, yes first).

    ``first`` are variables named before any (e.g. the key variable).
    """
    names: dict[int, str] = {}
    for v in first:
        names.setdefault(v, var_name(len(names)))

    def visit(t: Tree) -> None:
        if isinstance(t, Node):
            for lit in t.conj:
                for v in _all_vars(lit):
                    names.setdefault(v, var_name(len(names)))
            visit(t.yes)
            visit(t.no)
        elif t.action is not None:
            for v in _all_vars(t.action):
                if v < FREE_VAR_BASE:
                    names.setdefault(v, var_name(len(names)))

    visit(tree)
    return names


def _all_vars(t: Any) -> list[int]:
    if is_qvar(t):
        return [t.args[0]]
    if hasattr(t, "args") and isinstance(getattr(t, "args"), tuple):
        out = []
        for a in t.args:
            out += _all_vars(a)
        return out
    return []


def leaf_label(leaf: Leaf, classes: list[str], names: dict[int, str]) -> str:
    if leaf.action is not None:
        return lit_text(leaf.action, names)
    from ..prolog_text import atom

    return atom(classes[leaf.klass])


#: The class argument of the key layout's target, named in the compact tree's first line.
CLASS_VAR = -1


def compact_text(tree: Tree, classes: list[str], names: dict[int, str] | None = None,
                 target: tuple[str, int, int, int] | None = None) -> str:
    """ACE's compact notation of the tree (lines end with a newline).

    In the key layout (``target`` = (name, arity, key position, class
    position), positions from 1) the tree is preceded by the target with
    its key and class variables, e.g. ``bongard(A,B)``; ``names`` must then
    name the key variable 1 and :data:`CLASS_VAR`.
    """
    names = names if names is not None else variable_names(tree)
    lines: list[str] = []
    if target is not None:
        lines.append(_target_head(target, names.get(1, "A"), names.get(CLASS_VAR, "B")))

    def leaf_str(l: Leaf) -> str:
        return f"[{leaf_label(l, classes, names)}] [{num(l.correct)}/{num(l.total)}]"

    def node_str(n: Node) -> str:
        return ",".join(lit_text(x, names) for x in n.conj) + " ? "

    def visit(t: Tree, prefix: str) -> None:
        # t is a Node already printed on the current line
        for branch, child, label, cont in (("yes", t.yes, "+--yes: ", "|       "),
                                           ("no", t.no, "+--no:  ", "        ")):
            if isinstance(child, Leaf):
                lines.append(prefix + label + leaf_str(child))
            else:
                lines.append(prefix + label + node_str(child))
                visit(child, prefix + cont)

    if isinstance(tree, Leaf):
        lines.append(leaf_str(tree))
    else:
        lines.append(node_str(tree))
        visit(tree, "")
    return "\n".join(lines) + "\n"


def _target_head(target: tuple[str, int, int, int], key: str, klass: str) -> str:
    from ..prolog_text import atom

    name, arity, kp, cp = target
    args = ["_"] * arity
    args[kp - 1], args[cp - 1] = key, klass
    return f"{atom(name)}({','.join(args)})"


def clause_names(lits: tuple, first: tuple[int, ...] = ()) -> dict[int, str]:
    """A, B, ... for the variables of one clause in order of appearance (``first`` first)."""
    names: dict[int, str] = {}
    for v in first:
        names.setdefault(v, var_name(len(names)))
    for lit in lits:
        for v in _all_vars(lit):
            names.setdefault(v, var_name(len(names)))
    return names


def program_text(tree: Tree, classes: list[str], names: dict[int, str] | None = None,
                 head: str = "class", target: tuple[str, int, int, int] | None = None) -> str:
    """ACE's "Equivalent prolog program" (the decision list, with coverage comments).

    Variables are named per clause, in order of appearance (the key
    variable first).  The head is ``class([C])`` (models layout) or, with
    ``target`` (key layout, see :func:`compact_text`), the target with the
    key and the class, e.g. ``bongard(A,pos)``.  A tree whose leaves are
    actions (a navigation policy) keeps the tree's names, which its actions
    share.
    """
    names = names if names is not None else variable_names(tree)
    rules = decision_list(tree)
    per_clause = all(leaf.action is None for _, leaf in rules)
    out: list[str] = []
    for i, (path, leaf) in enumerate(rules):
        if per_clause:
            names = clause_names(path, (1,) if target is not None else ())
        if target is not None:
            from ..prolog_text import atom

            h = _target_head(target, names.get(1, "A"), atom(classes[leaf.klass]))
        else:
            h = f"{head}([{leaf_label(leaf, classes, names)}])"
        if path:
            body = ",".join(lit_text(x, names) for x in path)
            out.append(f"{h} :- {body}" + (", !." if i < len(rules) - 1 else "."))
        else:
            out.append(h + ".")
        acc = leaf.correct / leaf.total if leaf.total else 0.0
        out.append(f"% {num(leaf.correct)}/{num(leaf.total)}={num(acc)}.")
    return "\n".join(out) + "\n"


def tree_to_dict(tree: Tree, classes: list[str], names: dict[int, str]) -> dict:
    """A JSON-friendly view of the tree."""
    if isinstance(tree, Leaf):
        d = {"class": classes[tree.klass], "counts": [float(c) for c in tree.counts]}
        if tree.action is not None:
            d["action"] = lit_text(tree.action, names)
        return d
    return {"test": ",".join(lit_text(x, names) for x in tree.conj),
            "counts": [float(c) for c in tree.counts],
            "yes": tree_to_dict(tree.yes, classes, names),
            "no": tree_to_dict(tree.no, classes, names)}
