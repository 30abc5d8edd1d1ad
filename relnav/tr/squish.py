"""Squish: learning a T-R program from a teacher's runs (Nilsson 2000, §VI, after G. John).

Input: teacher runs, each a string ``x1 a1 x2 a2 ... xn an xG`` of percept vectors
``x`` (``float[d]``) and the teacher's actions ``a``, ending in a vector ``xG`` that
satisfies the goal (a :class:`Demo`).

Stages (all pure numpy, no Prolog):

1. **T-R tree.**  The root is the goal node ``{xG1, xG2, ...}`` with action ``nil``;
   each run is a chain below it: ``{xn}`` (action ``an``) is a child of the root,
   ``{x(n-1)}`` a child of ``{xn}`` and so on.
2. **Collapse chains** of identical actions: a node and its child with the same
   action become one node labelled with the union of their vectors.
3. **Merge siblings** with the same action, from the root down, recursively (the
   merged node's children are the union of the children; they may merge in turn).
4. **Generalise** each node's set of vectors into a condition:

   ``box``        an axis-parallel box slightly bigger than the hull: each interval is
                  widened by ``margin`` times the component's range over all training
                  vectors; a side that reaches the global extreme is left open.  Binary
                  components (all training values 0/1) become a literal ``name`` or
                  ``\\+ name`` (or no test when the node has both values).
   ``classifier`` a linear threshold unit per node, ``w . x >= t``: positives are the
                  node's vectors, negatives the vectors of all nodes that are not
                  ancestors of it (nor itself).  With ``willeke=True`` negatives whose
                  node has the same action as this node are dropped (Willeke's rule).
                  Trained as class-balanced logistic regression (``model="logistic"``)
                  or as a perceptron / TLU (``model="tlu"``) on standardised inputs,
                  then written back in the original units.
   ``nn``         nearest neighbour: a vector activates the node owning the stored
                  vector closest to it (squared difference), ties going to the node
                  higher in the tree; repeated vectors are dropped.

The learned program is the list of nodes in breadth-first order (shallowest first,
ties by creation order), each ``condition -> action``; the first true condition wins.
:meth:`Squish.predict` evaluates exactly the conditions that :meth:`Squish.to_program`
writes (rounded coefficients included), so Python and Prolog agree.

Percept convention of the written program (see :mod:`relnav.tr.program`): each input
component ``name`` is the belief fact ``val(name, Number)``; a true binary component
is also the atom fact ``name``.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from relnav.errors import InputError, ModelError
from relnav.prolog_text import atom

GENERALIZERS = ("box", "classifier", "nn")
DIGITS = 4


@dataclass
class Demo:
    """One teacher run: ``X[t]`` was seen and ``actions[t]`` taken; ``goal`` ended it."""

    X: np.ndarray
    actions: Sequence[str]
    goal: np.ndarray

    def __post_init__(self):
        self.X = np.asarray(self.X, dtype=float)
        self.goal = np.asarray(self.goal, dtype=float).reshape(-1)
        if self.X.ndim != 2 or len(self.X) != len(self.actions):
            raise InputError(f"a demo needs X of shape (n, d) and n actions; got X "
                             f"{self.X.shape} and {len(self.actions)} actions")
        if self.X.shape[1] != self.goal.shape[0]:
            raise InputError("the goal vector and the percept vectors differ in length")


@dataclass
class Node:
    """A node of the Squish tree: a set of vectors and the action taken from it."""

    id: int
    parent: int | None
    action: str
    X: np.ndarray
    children: list = field(default_factory=list)
    depth: int = 0


# ---------------------------------------------------------------- tree stages
def build_tree(demos: Sequence[Demo]) -> list[Node]:
    """Stage 1: the root goal node and one chain per run (returns all nodes, id order)."""
    if not demos:
        raise InputError("Squish needs at least one teacher run")
    d = demos[0].X.shape[1]
    for demo in demos:
        if demo.X.shape[1] != d:
            raise InputError("teacher runs have percept vectors of different lengths")
    root = Node(0, None, "nil", np.array([demo.goal for demo in demos]))
    nodes = [root]
    for demo in demos:
        parent = root
        for t in range(len(demo.X) - 1, -1, -1):
            node = Node(len(nodes), parent.id, str(demo.actions[t]), demo.X[t:t + 1].copy())
            parent.children.append(node.id)
            nodes.append(node)
            parent = node
    return nodes


def collapse_chains(nodes: list[Node]) -> list[Node]:
    """Stage 2: merge every node with its children that have the same action."""
    nodes = _copy(nodes)
    by_id = {n.id: n for n in nodes}
    changed = True
    while changed:
        changed = False
        for n in list(by_id.values()):
            if n.id not in by_id:
                continue
            for cid in list(n.children):
                c = by_id[cid]
                if c.action == n.action and n.parent is not None:
                    n.X = np.vstack([n.X, c.X])
                    n.children.remove(cid)
                    for g in c.children:
                        by_id[g].parent = n.id
                        n.children.append(g)
                    del by_id[cid]
                    changed = True
    return _renumber(by_id)


def merge_siblings(nodes: list[Node]) -> list[Node]:
    """Stage 3: from the root down, merge children of a node that have the same action."""
    nodes = _copy(nodes)
    by_id = {n.id: n for n in nodes}
    queue = [0]
    while queue:
        n = by_id[queue.pop(0)]
        merged = True
        while merged:
            merged = False
            seen: dict[str, int] = {}
            for cid in list(n.children):
                c = by_id[cid]
                if c.action in seen:
                    keep = by_id[seen[c.action]]
                    keep.X = np.vstack([keep.X, c.X])
                    for g in c.children:
                        by_id[g].parent = keep.id
                        keep.children.append(g)
                    n.children.remove(cid)
                    del by_id[cid]
                    merged = True
                else:
                    seen[c.action] = cid
        queue.extend(n.children)
    return _renumber(by_id)


def squish_tree(demos: Sequence[Demo]) -> list[Node]:
    """Stages 1-3; nodes returned in breadth-first (rule) order, ``nodes[0]`` the goal."""
    return merge_siblings(collapse_chains(build_tree(demos)))


def _copy(nodes):
    return [Node(n.id, n.parent, n.action, n.X.copy(), list(n.children), n.depth) for n in nodes]


def _renumber(by_id: dict[int, Node]) -> list[Node]:
    """Breadth-first order from the root; ids become positions; depths recomputed."""
    order, queue = [], [0]
    while queue:
        n = by_id[queue.pop(0)]
        order.append(n)
        queue.extend(sorted(n.children))
    new = {n.id: i for i, n in enumerate(order)}
    out = []
    for i, n in enumerate(order):
        parent = None if n.parent is None else new[n.parent]
        depth = 0 if parent is None else out[parent].depth + 1
        out.append(Node(i, parent, n.action, n.X, sorted(new[c] for c in n.children), depth))
    return out


def ancestors(nodes: list[Node], i: int) -> set[int]:
    """Ids of the proper ancestors of node ``i``."""
    out = set()
    p = nodes[i].parent
    while p is not None:
        out.add(p)
        p = nodes[p].parent
    return out


def negatives(nodes: list[Node], i: int, willeke: bool = True) -> np.ndarray:
    """The negative vectors for node ``i``: those of every node that is neither ``i``
    nor an ancestor of it; with Willeke's rule, minus those of nodes with ``i``'s action."""
    anc = ancestors(nodes, i)
    neg = [m.X for m in nodes if m.id != i and m.id not in anc
           and not (willeke and m.action == nodes[i].action)]
    return np.vstack(neg) if neg else np.zeros((0, nodes[i].X.shape[1]))


# ------------------------------------------------------------------ learner
class Squish:
    """Squish learner (scikit-learn style).

    Parameters: ``generalizer`` (``box``/``classifier``/``nn``), ``margin`` (box
    enlargement, fraction of each component's range), ``willeke`` (drop same-action
    negatives), ``model`` (``logistic`` or ``tlu``), ``epochs``, ``lr``, ``l2``,
    ``max_vectors`` (nn: keep at most this many distinct vectors per node, a seeded
    random subset), ``seed``.  After :meth:`fit`: ``tree_`` (list of :class:`Node`, rule order) and
    ``conditions_`` (per node; box ``(lo, hi)``, classifier ``(w, t)``, nn vectors).
    """

    def __init__(self, generalizer: str = "box", *, margin: float = 0.1, willeke: bool = True,
                 model: str = "logistic", epochs: int = 300, lr: float = 0.5, l2: float = 1e-3,
                 max_vectors: int | None = None, seed: int | None = 0):
        self.generalizer = generalizer
        self.margin = margin
        self.willeke = willeke
        self.model = model
        self.epochs = epochs
        self.lr = lr
        self.l2 = l2
        self.max_vectors = max_vectors
        self.seed = seed

    # -- fit
    def fit(self, demos: Sequence[Demo]) -> "Squish":
        if self.generalizer not in GENERALIZERS:
            raise InputError(f"unknown generalizer {self.generalizer!r}; "
                             f"expected one of {', '.join(GENERALIZERS)}")
        if self.model not in ("logistic", "tlu"):
            raise InputError(f"unknown classifier model {self.model!r}")
        self.tree_ = squish_tree(demos)
        allX = np.vstack([n.X for n in self.tree_])
        self.n_features_ = allX.shape[1]
        self.binary_ = np.all((allX == 0) | (allX == 1), axis=0)
        self.min_ = allX.min(axis=0)
        self.max_ = allX.max(axis=0)
        fit = {"box": self._fit_box, "classifier": self._fit_classifier, "nn": self._fit_nn}
        self.conditions_ = fit[self.generalizer]()
        self.actions_ = [n.action for n in self.tree_]
        return self

    def _fit_box(self):
        rng = self.max_ - self.min_
        out = []
        for n in self.tree_:
            lo = n.X.min(axis=0) - self.margin * rng
            hi = n.X.max(axis=0) + self.margin * rng
            lo = np.where(lo <= self.min_, -np.inf, np.round(lo, DIGITS))
            hi = np.where(hi >= self.max_, np.inf, np.round(hi, DIGITS))
            for j in np.flatnonzero(self.binary_):
                vals = set(np.unique(n.X[:, j]).tolist())
                lo[j], hi[j] = ((0.5, np.inf) if vals == {1.0} else
                                (-np.inf, 0.5) if vals == {0.0} else (-np.inf, np.inf))
            out.append((lo, hi))
        return out

    def _fit_classifier(self):
        rng = np.random.default_rng(self.seed)
        out = []
        for i, n in enumerate(self.tree_):
            out.append(self._train_unit(n.X, negatives(self.tree_, i, self.willeke), rng))
        return out

    def _train_unit(self, pos, neg, rng):
        """A linear threshold ``w . x >= t`` separating ``pos`` from ``neg``."""
        d = self.n_features_
        if len(neg) == 0:
            return np.zeros(d), -1.0  # always true
        X = np.vstack([pos, neg])
        y = np.r_[np.ones(len(pos)), np.zeros(len(neg))]
        mu, sd = X.mean(axis=0), X.std(axis=0)
        use = sd > 1e-12
        sd = np.where(use, sd, 1.0)
        Z = np.where(use, (X - mu) / sd, 0.0)
        sw = np.where(y == 1, 0.5 / len(pos), 0.5 / len(neg))  # class-balanced weights
        w, b = np.zeros(d), 0.0
        if self.model == "logistic":
            for _ in range(self.epochs):
                p = 1.0 / (1.0 + np.exp(-np.clip(Z @ w + b, -30, 30)))
                g = sw * (p - y)
                w -= self.lr * (Z.T @ g + self.l2 * w) * 4
                b -= self.lr * g.sum() * 4
        else:  # perceptron (TLU), pocket-free, shuffled epochs, balanced steps
            lr = 0.1
            for _ in range(self.epochs):
                errors = 0
                for k in rng.permutation(len(y)):
                    out = 1.0 if Z[k] @ w + b >= 0 else 0.0
                    if out != y[k]:
                        step = lr * (y[k] - out) * sw[k] * len(y) / 2
                        w += step * Z[k]
                        b += step
                        errors += 1
                if errors == 0:
                    break
        w_orig = np.where(use, w / sd, 0.0)
        t = -b + float(np.sum(w_orig * mu))
        scale = float(np.max(np.abs(w_orig))) if np.any(w_orig) else 1.0
        w_orig, t = w_orig / scale, t / scale
        return np.round(w_orig, DIGITS), round(float(t), DIGITS)

    def _fit_nn(self):
        rng = np.random.default_rng(self.seed)
        out = []
        for n in self.tree_:
            V = np.unique(np.round(n.X, DIGITS), axis=0)
            if self.max_vectors is not None and len(V) > self.max_vectors:
                V = V[np.sort(rng.choice(len(V), self.max_vectors, replace=False))]
            out.append(V)
        return out

    # -- predict
    def truth(self, X: np.ndarray) -> np.ndarray:
        """``bool[n, m]``: which of the ``m`` node conditions hold for each row of ``X``."""
        X = np.atleast_2d(np.asarray(X, dtype=float))
        m = len(self.tree_)
        T = np.zeros((len(X), m), dtype=bool)
        if self.generalizer == "box":
            for i, (lo, hi) in enumerate(self.conditions_):
                T[:, i] = np.all((X >= lo) & (X <= hi), axis=1)
        elif self.generalizer == "classifier":
            for i, (w, t) in enumerate(self.conditions_):
                T[:, i] = X @ w >= t - 1e-9
        else:
            best = np.full(len(X), np.inf)
            owner = np.zeros(len(X), dtype=int)
            for i, V in enumerate(self.conditions_):  # in rule order: ties stay higher
                dist = ((X[:, None, :] - V[None, :, :]) ** 2).sum(axis=2).min(axis=1)
                better = dist < best - 1e-12
                best = np.where(better, dist, best)
                owner = np.where(better, i, owner)
            T[np.arange(len(X)), owner] = True
        return T

    def active(self, X: np.ndarray) -> np.ndarray:
        """Index of the first true node per row (``-1`` when none holds)."""
        T = self.truth(X)
        first = T.argmax(axis=1)
        return np.where(T.any(axis=1), first, -1)

    def predict(self, X: np.ndarray) -> list:
        """The action of the active node per row (``None`` when no condition holds)."""
        return [None if i < 0 else self.actions_[i] for i in self.active(X)]

    # -- export
    def to_program(self, name: str, feature_names: Sequence[str], *,
                   action_kinds: dict | None = None, comment: str = "") -> str:
        """The learned program as text in the T-R file format of :mod:`relnav.tr.program`.

        ``action_kinds`` maps action names to ``durative``/``ballistic`` (default
        durative); the goal node's action is ``nil``.
        """
        if len(feature_names) != self.n_features_:
            raise ModelError(f"{len(feature_names)} feature names for "
                             f"{self.n_features_} input components")
        kinds = action_kinds or {}
        lines = [f"% T-R program learned by Squish ({self.generalizer}"
                 + (f", willeke={self.willeke}, model={self.model}"
                    if self.generalizer == "classifier" else "") + ")."]
        if comment:
            lines += ["% " + c for c in comment.splitlines()]
        lines.append(f"tr_program({atom(name)}).")
        if self.generalizer == "nn":
            lines.append(f"tr_features({atom(name)}, [{', '.join(atom(f) for f in feature_names)}]).")
        for i, n in enumerate(self.tree_):
            cond = self._condition_text(i, name, feature_names)
            act = "nil" if n.parent is None else f"{kinds.get(n.action, 'durative')}({atom(n.action)})"
            parent = "goal" if n.parent is None else f"node {n.parent + 1}"
            lines.append(f"% node {i + 1}: {len(n.X)} vectors, depth {n.depth}, achieves {parent}")
            lines.append(f"tr_rule({atom(name)}, {i + 1},\n    ({cond}),\n    {act}).")
        if self.generalizer == "nn":
            for i, V in enumerate(self.conditions_):
                for v in V:
                    lines.append(f"tr_proto({atom(name)}, {i + 1}, [{', '.join(_num(x) for x in v)}]).")
        return "\n".join(lines) + "\n"

    def _condition_text(self, i: int, name: str, feats: Sequence[str]) -> str:
        if self.generalizer == "nn":
            return f"nn({atom(name)}, {i + 1})"
        parts: list[str] = []
        if self.generalizer == "box":
            lo, hi = self.conditions_[i]
            for j, f in enumerate(feats):
                if self.binary_[j]:
                    if lo[j] == 0.5:
                        parts.append(atom(f))
                    elif hi[j] == 0.5:
                        parts.append("\\+ " + atom(f))
                    continue
                if np.isinf(lo[j]) and np.isinf(hi[j]):
                    continue
                v = f"V{j + 1}"
                parts.append(f"val({atom(f)}, {v})")
                if not np.isinf(lo[j]):
                    parts.append(f"{v} >= {_num(lo[j])}")
                if not np.isinf(hi[j]):
                    parts.append(f"{v} =< {_num(hi[j])}")
            return _conjunction(parts) if parts else "true"
        w, t = self.conditions_[i]
        used = [j for j in range(len(w)) if w[j] != 0]
        if not used:
            return "true" if 0 >= t - 1e-9 else "fail"
        for j in used:
            parts.append(f"val({atom(feats[j])}, V{j + 1})")
        terms = _conjunction([f"{_num(w[j])}*V{j + 1}" for j in used], sep=" + ")
        parts.append(f"{terms} >= {_num(t - 1e-9)}")
        return _conjunction(parts)


def _conjunction(parts: list[str], width: int = 64, sep: str = ", ") -> str:
    """``parts`` as one conjunction (or sum, ``sep=" + "``); more than ``width`` parts are
    grouped in parentheses ``width`` at a time so that the term read back stays shallow
    (depth about ``width`` times log_width of the number of parts, not their number, far
    below the reader's depth bound): a condition on 100,000 inputs reads back as easily
    as one on 3, and one on up to ``width`` inputs is written flat.  Grouping does not
    change the order in which parts run."""
    while len(parts) > width:
        parts = ["(" + sep.join(parts[k:k + width]) + ")" for k in range(0, len(parts), width)]
    return sep.join(parts)


def _num(x: float) -> str:
    x = float(x)
    if x == int(x) and abs(x) < 1e15:
        return f"{int(x)}.0"
    return repr(round(x, 10))
