"""Split heuristics and C4.5's pessimistic error estimate (pure numpy).

``counts`` arrays hold the number of examples per class.  Entropies are in
bits.  :func:`add_errs` is C4.5's ``AddErrs`` (Quinlan 1993, release 8):
the number of errors to add to ``e`` observed errors among ``n`` cases for
the upper limit of the binomial confidence interval at level ``cf``.
"""
from __future__ import annotations

import math

import numpy as np

#: C4.5's table of confidence levels and normal deviates.
_CF_VAL = (0.0, 0.001, 0.005, 0.01, 0.05, 0.10, 0.20, 0.40, 1.00)
_CF_DEV = (4.0, 3.09, 2.58, 2.33, 1.65, 1.28, 0.84, 0.25, 0.00)


def entropy(counts: np.ndarray) -> np.ndarray:
    """Entropy of each row of ``counts`` (last axis = classes); 0 for empty rows."""
    c = np.asarray(counts, dtype=float)
    n = c.sum(axis=-1, keepdims=True)
    with np.errstate(divide="ignore", invalid="ignore"):
        p = np.where(n > 0, c / np.where(n > 0, n, 1), 0.0)
        h = -np.where(p > 0, p * np.log2(np.where(p > 0, p, 1)), 0.0).sum(axis=-1)
    return h


def split_scores(parent: np.ndarray, yes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(information gain, gain ratio) of binary splits; ``yes`` is (candidates, classes)."""
    parent = np.asarray(parent, dtype=float)
    yes = np.asarray(yes, dtype=float).reshape(-1, parent.shape[-1])
    no = parent[None, :] - yes
    n = parent.sum()
    ny, nn = yes.sum(axis=1), no.sum(axis=1)
    gain = entropy(parent) - (ny / n) * entropy(yes) - (nn / n) * entropy(no)
    split_info = entropy(np.stack([ny, nn], axis=1))
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(split_info > 0, gain / np.where(split_info > 0, split_info, 1), 0.0)
    gain = np.where(np.abs(gain) < 1e-12, 0.0, gain)
    return gain, ratio


def _coeff(cf: float) -> float:
    i = 0
    while cf > _CF_VAL[i]:
        i += 1
    c = _CF_DEV[i - 1] + (_CF_DEV[i] - _CF_DEV[i - 1]) * (cf - _CF_VAL[i - 1]) / (_CF_VAL[i] - _CF_VAL[i - 1])
    return c * c


def add_errs(n: float, e: float, cf: float = 0.25) -> float:
    """C4.5's extra pessimistic errors for ``e`` errors in ``n`` cases at confidence ``cf``."""
    if n <= 0:
        return 0.0
    if e < 1e-6:
        return n * (1 - math.exp(math.log(cf) / n))
    if e < 0.9999:
        v0 = n * (1 - math.exp(math.log(cf) / n))
        return v0 + e * (add_errs(n, 1.0, cf) - v0)
    if e + 0.5 >= n:
        return 0.67 * (n - e)
    coeff = _coeff(cf)
    pr = (e + 0.5 + coeff / 2 + math.sqrt(coeff * ((e + 0.5) * (1 - (e + 0.5) / n) + coeff / 4))) / (n + coeff)
    return n * pr - e


def leaf_error(counts: np.ndarray, cf: float = 0.25) -> float:
    """Pessimistic error estimate of a leaf predicting its majority class."""
    c = np.asarray(counts, dtype=float)
    n = float(c.sum())
    e = n - float(c.max()) if n else 0.0
    return e + add_errs(n, e, cf)
