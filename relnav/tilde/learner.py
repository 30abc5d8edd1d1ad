"""TILDE: top-down induction of relational decision trees (learning from interpretations).

:class:`TreeLearner` follows scikit-learn: ``__init__`` stores the
hyper-parameters, :meth:`TreeLearner.fit` returns ``self`` with the learned
tree in ``tree_``, :meth:`TreeLearner.predict` and :meth:`TreeLearner.score`.

Induction (C4.5 scheme, Blockeel & De Raedt 1998):

* a node's candidates come from the modes (:mod:`relnav.tilde.refine`);
  one Prolog call counts, for every candidate, the node's examples per
  class that the yes-path plus the candidate covers;
* a candidate is admissible if both branches keep at least ``min_cases``
  examples and its information gain is positive; with ``gainratio`` only
  candidates whose gain is at least the mean gain of the admissible ones
  compete (C4.5's rule) and the highest gain ratio wins; with ``gain`` the
  highest gain;
* **ties** go to the candidate generated first (modes in file order, then
  argument choices in order of variable introduction, then constants in
  standard order of terms; a literal before its lookahead extensions); the
  candidates that lost a tie are kept in ``Node.ties``;
* a node becomes a leaf when it is pure, has fewer than ``2*min_cases``
  examples, reaches ``max_depth``, or no candidate is admissible; the
  leaf predicts the majority class (ties: the class listed first);
* pruning (``prune=True``): C4.5's pessimistic error pruning at
  ``confidence_level``: a subtree is replaced by a leaf when the leaf's
  estimated errors do not exceed the subtree's by more than 0.1; "safe"
  pruning (always) merges two sibling leaves predicting the same class.

Hyper-parameters left ``None`` are taken from the settings file (ACE's
defaults when the file does not set them).
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from ..errors import InputError, ModelError
from .data import Dataset, Example
from .heuristics import leaf_error, split_scores
from .refine import Context, candidates, lit_vars
from .settings import Settings, read_settings
from .tree import (CLASS_VAR, Leaf, Node, Tree, compact_text, decision_list, error_estimate, internal_nodes,
                   leaves, n_literals, n_nodes, program_text, variable_names)


class TreeLearner:
    """A TILDE learner (see module docstring).

    Parameters: ``heuristic`` (``"gainratio"`` or ``"gain"``), ``min_cases``
    (minimal examples per leaf), ``lookahead`` (``False`` disables the
    settings' lookahead), ``max_lookahead``, ``confidence_level``,
    ``prune`` (C4.5 pruning), ``max_depth``, ``settings`` (path or
    :class:`Settings`, needed when fitting Python examples),
    ``background`` (clause terms for Python examples).
    """

    _PARAMS = ("heuristic", "min_cases", "lookahead", "max_lookahead", "confidence_level",
               "prune", "max_depth", "settings", "background")

    def __init__(self, heuristic: str | None = None, min_cases: int | None = None,
                 lookahead: bool = True, max_lookahead: int | None = None,
                 confidence_level: float | None = None, prune: bool | None = None,
                 max_depth: int | None = None, settings: Any = None, background: Any = ()):
        self.heuristic = heuristic
        self.min_cases = min_cases
        self.lookahead = lookahead
        self.max_lookahead = max_lookahead
        self.confidence_level = confidence_level
        self.prune = prune
        self.max_depth = max_depth
        self.settings = settings
        self.background = background

    # -- scikit-learn protocol --------------------------------------------------------------
    def get_params(self, deep: bool = True) -> dict:
        return {k: getattr(self, k) for k in self._PARAMS}

    def set_params(self, **params) -> "TreeLearner":
        for k, v in params.items():
            if k not in self._PARAMS:
                raise InputError(f"unknown parameter {k!r} of TreeLearner")
            setattr(self, k, v)
        return self

    def __repr__(self) -> str:
        ps = ", ".join(f"{k}={v!r}" for k, v in self.get_params().items()
                       if v not in (None, (), True) or k == "lookahead" and v is not True)
        return f"TreeLearner({ps})"

    # -- fitting --------------------------------------------------------------------------------
    def _dataset(self, X, y=None) -> Dataset:
        if isinstance(X, Dataset):
            return X
        settings = self.settings
        if settings is None:
            raise InputError("TreeLearner needs settings= (a .s file or Settings) to fit Python examples")
        if not isinstance(settings, Settings):
            settings = read_settings(settings)
        X = list(X)
        if y is not None:
            y = list(y)
            if len(y) != len(X):
                raise InputError(f"{len(X)} examples but {len(y)} labels")
            X = [Example(tuple(f), str(c)) for f, c in zip(X, y)]
        return Dataset.from_examples(X, settings, background=self.background)

    def _resolved(self, s: Settings) -> dict:
        heur = self.heuristic or s.heuristic
        if heur not in ("gain", "gainratio"):
            raise InputError(f"heuristic must be 'gain' or 'gainratio', not {heur!r}")
        mc = int(self.min_cases if self.min_cases is not None else s.minimal_cases)
        if mc < 1:
            raise InputError("min_cases must be at least 1")
        cf = float(self.confidence_level if self.confidence_level is not None else s.confidence_level)
        if not 0 < cf < 1:
            raise InputError("confidence_level must be in (0, 1)")
        prune = self.prune if self.prune is not None else (s.pruning == "c45")
        maxla = self.max_lookahead if self.max_lookahead is not None else s.max_lookahead
        if not self.lookahead:
            maxla = 0
        return dict(heuristic=heur, min_cases=mc, cf=cf, prune=bool(prune), max_lookahead=int(maxla),
                    max_depth=self.max_depth)

    def fit(self, X, y=None, ids: Sequence[int] | None = None) -> "TreeLearner":
        """Learn a tree from a :class:`Dataset` (optionally only examples ``ids``) or examples."""
        ds = self._dataset(X, y)
        opts = self._resolved(ds.settings)
        s = ds.settings
        if opts["max_lookahead"] != s.max_lookahead:
            import copy
            s = copy.copy(s)
            s.max_lookahead = opts["max_lookahead"]
        ids = ds.ids if ids is None else np.asarray(ids, dtype=int)
        if len(ids) == 0:
            raise InputError("the example set is empty", path=ds.settings.path)
        t0 = time.perf_counter()
        self.dataset_, self.settings_, self.options_ = ds, s, opts
        self._next_node = 1
        self._next_var = 1 + len(ds.key_types())
        self.n_candidates_ = 0
        self.n_calls_ = 0
        prof0 = dict(ds.profile)
        root = self._new_node()
        counts = ds.set_node(root, ids)
        ctx = Context(var_types=dict(ds.key_types()), path=frozenset(ds.root_path()),
                      next_var=self._next_var)
        try:
            tree = self._grow(root, ds.root_path(), ctx, counts, 0)
            self.unpruned_tree_ = tree
            tree = _safe_prune(tree)
            self.safe_tree_ = tree
            self.safe_error_ = error_estimate(tree, opts["cf"])
            if opts["prune"]:
                tree = _c45_prune(tree, opts["cf"])
            self.tree_ = tree
            self._after_fit(ds)
        finally:
            del self._next_node, self._next_var          # scratch of one fit
            if not getattr(self, "_keep_nodes", False):
                ds.free_nodes()
        self.induction_seconds_ = time.perf_counter() - t0
        self.profile_ = {k: ds.profile[k] - prof0[k] for k in prof0}
        self.dataset_ = ds
        self.classes_ = list(ds.classes)
        self.train_ids_ = ids
        first = tuple(ds.key_types())
        self.names_ = variable_names(self.tree_, first + ((CLASS_VAR,) if first else ()))
        return self

    def _after_fit(self, ds: Dataset) -> None:
        """Hook for subclasses (policy learning binds leaf actions here, nodes still stored)."""

    def _new_node(self) -> int:
        n = self._next_node
        self._next_node += 1
        return n

    def _leaf(self, counts: np.ndarray, node: int) -> Leaf:
        return Leaf(counts=counts, klass=int(np.argmax(counts)), node_id=node)

    def _grow(self, node: int, path: tuple, ctx: Context, counts: np.ndarray, depth: int) -> Tree:
        o, ds = self.options_, self.dataset_
        n = counts.sum()
        if (np.count_nonzero(counts) <= 1 or n < 2 * o["min_cases"]
                or (o["max_depth"] is not None and depth >= o["max_depth"])):
            return self._leaf(counts, node)
        ctx.next_var = self._next_var
        cands = candidates(self.settings_, ctx, ds.constants, ds.thresholds)
        if not cands:
            return self._leaf(counts, node)
        yes = ds.score(node, path, [c.lits for c in cands])
        self.n_candidates_ += len(cands)
        self.n_calls_ += 1
        best, score = _choose(counts, yes, o["min_cases"], o["heuristic"])
        if best is None:
            return self._leaf(counts, node)
        cand = cands[best]
        ties = tuple(cands[i].lits for i in np.flatnonzero(np.abs(score - score[best]) <= 1e-12)
                     if i != best)
        yid, nid = self._new_node(), self._new_node()
        yc, nc = ds.split(node, path, cand.lits, yid, nid)
        if cand.new_vars:
            self._next_var = max(v for v, _ in cand.new_vars) + 1
        yctx = Context(var_types={**ctx.var_types, **dict(cand.new_vars)},
                       mode_uses={**ctx.mode_uses, cand.mode: ctx.mode_uses.get(cand.mode, 0) + 1},
                       path=ctx.path | frozenset(cand.lits), next_var=self._next_var)
        ytree = self._grow(yid, path + cand.lits, yctx, yc, depth + 1)
        nctx = Context(var_types=dict(ctx.var_types), mode_uses=dict(ctx.mode_uses),
                       path=ctx.path, next_var=self._next_var)
        ntree = self._grow(nid, path, nctx, nc, depth + 1)
        return Node(conj=cand.lits, yes=ytree, no=ntree, counts=counts, node_id=node,
                    new_vars=cand.new_vars, mode=cand.mode, ties=ties)

    # -- using the tree ---------------------------------------------------------------------
    def _check(self) -> None:
        if not hasattr(self, "tree_"):
            raise ModelError("this TreeLearner is not fitted yet; call fit() first")

    def rules(self) -> list[tuple[tuple, int]]:
        """The decision list: (yes-path literals, class index) per leaf, in order."""
        self._check()
        root = self.dataset_.root_path()
        return [(root + tuple(l for l in p if l not in root), leaf.klass)
                for p, leaf in decision_list(self.tree_)]

    def predict_index(self, X=None, ids: Sequence[int] | None = None) -> np.ndarray:
        """Class indices for a :class:`Dataset` (``ids`` of it) or a list of examples."""
        self._check()
        ds, ids, tmp = self._target(X, ids)
        try:
            return ds.classify(self.rules(), ids)
        finally:
            if tmp:
                ds.close()

    def predict(self, X=None, ids: Sequence[int] | None = None) -> list[str]:
        """Predicted class labels (see :meth:`predict_index`)."""
        return [self.classes_[i] if i >= 0 else None for i in self.predict_index(X, ids)]

    def score(self, X=None, y=None, ids: Sequence[int] | None = None) -> float:
        """Accuracy on a data set (its own labels) or on examples with labels ``y``."""
        ds, idx, tmp = self._target(X, ids)
        try:
            pred = ds.classify(self.rules(), idx)
            truth = ds.y[np.asarray(idx) - 1]
            return float(np.mean(pred == truth)) if len(idx) else 0.0
        finally:
            if tmp:
                ds.close()

    def _target(self, X, ids):
        if X is None:
            X = self.dataset_
        if isinstance(X, Dataset):
            return X, (X.ids if ids is None else np.asarray(ids, dtype=int)), False
        exs = [e if isinstance(e, Example) else Example(tuple(e), self.classes_[0]) for e in X]
        ds = Dataset.from_examples(exs, self.dataset_.settings, background=self.dataset_.background_terms(),
                                   classes=self.classes_)
        return ds, ds.ids, True

    # -- reports ----------------------------------------------------------------------------
    def _key_target(self):
        """(name, arity, key position, class position) of the key layout's target, else ``None``."""
        t = self.dataset_.settings.target
        if self.dataset_.layout == "keys" and t is not None:
            return (t.name, t.arity, t.key_pos, t.class_pos)
        return None

    def compact(self) -> str:
        """ACE's compact notation of the tree (key layout: the target's line first)."""
        self._check()
        return compact_text(self.tree_, self.classes_, self.names_, target=self._key_target())

    def program(self) -> str:
        """ACE's equivalent Prolog program (key layout: ``target(A,pos) :- ..., !.``)."""
        self._check()
        return program_text(self.tree_, self.classes_, self.names_, target=self._key_target())

    def tree_summary(self, tree: Tree | None = None) -> dict:
        """Size, training accuracy (from the leaves' counts) and C4.5 error estimate of ``tree``.

        ``tree`` defaults to the final tree; ACE reports these figures for the
        tree after safe pruning (``self.safe_tree_``) and after C4.5 pruning.
        """
        self._check()
        tree = self.tree_ if tree is None else tree
        n = float(sum(l.total for l in leaves(tree)))
        correct = float(sum(l.correct for l in leaves(tree)))
        err = error_estimate(tree, self.options_["cf"])
        return {"nodes": n_nodes(tree), "literals": n_literals(tree), "correct": correct,
                "total": n, "accuracy": correct / n if n else 0.0, "c45_error_estimate": err,
                "c45_relative_error": err / n if n else 0.0}

    def summary(self) -> dict:
        """Tree size, training accuracy and the C4.5 error estimate (as ACE prints them)."""
        self._check()
        n = int(sum(l.total for l in leaves(self.tree_)))
        correct = int(sum(l.correct for l in leaves(self.tree_)))
        acc = self.score(self.dataset_, ids=self.train_ids_)
        err = error_estimate(self.tree_, self.options_["cf"])
        return {"nodes": n_nodes(self.tree_), "literals": n_literals(self.tree_),
                "training_accuracy": acc, "training_correct": correct, "training_total": n,
                "c45_error_estimate": err, "c45_relative_error": err / n if n else 0.0,
                "candidates_evaluated": self.n_candidates_, "coverage_calls": self.n_calls_,
                "induction_seconds": self.induction_seconds_,
                "coverage_seconds": self.profile_["score_seconds"],
                "coverage_prolog_seconds": self.profile_["prolog_seconds"],
                "split_seconds": self.profile_["split_seconds"]}


def choose(parent: np.ndarray, yes: np.ndarray, min_cases: int, heuristic: str) -> int | None:
    """Index of the best candidate split, or ``None`` (see module docstring)."""
    return _choose(parent, yes, min_cases, heuristic)[0]


def _choose(parent: np.ndarray, yes: np.ndarray, min_cases: int,
            heuristic: str) -> tuple[int | None, np.ndarray]:
    """(best index or ``None``, heuristic value per candidate, ``-inf`` if not admissible)."""
    if len(yes) == 0:
        return None, np.zeros(0)
    gain, ratio = split_scores(parent, yes)
    ny = yes.sum(axis=1)
    nn = parent.sum() - ny
    ok = (ny >= min_cases) & (nn >= min_cases) & (gain > 1e-12)
    if not ok.any():
        return None, np.full(len(yes), -np.inf)
    if heuristic == "gainratio":
        avg = gain[ok].mean()
        ok = ok & (gain >= avg - 1e-12)
        score = np.where(ok, ratio, -np.inf)
    else:
        score = np.where(ok, gain, -np.inf)
    best = int(np.argmax(score))          # first maximum: generation order breaks ties
    return (best if np.isfinite(score[best]) else None), score


def _safe_prune(t: Tree) -> Tree:
    if isinstance(t, Leaf):
        return t
    yes, no = _safe_prune(t.yes), _safe_prune(t.no)
    if isinstance(yes, Leaf) and isinstance(no, Leaf) and yes.klass == no.klass and yes.action is None:
        return Leaf(counts=t.counts, klass=int(np.argmax(t.counts)), node_id=t.node_id)
    return Node(t.conj, yes, no, t.counts, t.node_id, t.new_vars, t.mode, t.ties)


def _c45_prune(t: Tree, cf: float) -> Tree:
    if isinstance(t, Leaf):
        return t
    t = Node(t.conj, _c45_prune(t.yes, cf), _c45_prune(t.no, cf), t.counts, t.node_id,
             t.new_vars, t.mode, t.ties)
    if leaf_error(t.counts, cf) <= error_estimate(t, cf) + 0.1:
        return Leaf(counts=t.counts, klass=int(np.argmax(t.counts)), node_id=t.node_id)
    return t


@dataclass
class CVResult:
    """Cross-validation figures: per fold and means."""

    accuracy: list[float]
    nodes: list[int]
    literals: list[int]
    seconds: list[float]
    seed: int = 0

    def as_dict(self) -> dict:
        return {"folds": len(self.accuracy), "seed": self.seed, "accuracy": float(np.mean(self.accuracy)),
                "accuracy_std": float(np.std(self.accuracy)),
                "nodes": float(np.mean(self.nodes)), "literals": float(np.mean(self.literals)),
                "seconds": float(np.sum(self.seconds)), "per_fold": self.accuracy}


def clone(learner: TreeLearner) -> TreeLearner:
    """A new, unfitted learner with the same hyper-parameters (scikit-learn's ``clone``)."""
    return type(learner)(**learner.get_params())


def cross_validate(learner: TreeLearner, ds: Dataset, k: int | str = 10, seed: int = 0) -> CVResult:
    """k-fold (or ``k="loo"``: leave-one-out) cross-validation on a data set.

    Folds are a seeded permutation of the examples cut into ``k`` near-equal
    parts; every fold's tree is learned by a clone of ``learner`` (which is
    left as it was) on the others and scored on it.
    """
    n = ds.n
    if k == "loo":
        k = n
    k = int(k)
    if not 2 <= k <= n:
        raise InputError(f"cross-validation needs 2 <= k <= {n} examples, got k={k}")
    perm = np.random.default_rng(seed).permutation(ds.ids)
    folds = np.array_split(perm, k)
    res = CVResult([], [], [], [], seed=seed)
    for f in folds:
        train = np.setdiff1d(ds.ids, f)
        t0 = time.perf_counter()
        fold = clone(learner).fit(ds, ids=train)
        res.seconds.append(time.perf_counter() - t0)
        res.accuracy.append(fold.score(ds, ids=f))
        res.nodes.append(n_nodes(fold.tree_))
        res.literals.append(n_literals(fold.tree_))
    return res
