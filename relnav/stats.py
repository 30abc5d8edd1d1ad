"""Summary statistics of runs: mean and sample standard deviation, Welch's t-test.

Used by the navigation comparison (:func:`relnav.navigation.runs.compare`) and the
experiment drivers, so that every table of relnav computes them the same way.
"""
from __future__ import annotations

import math
from typing import Any, Iterable, Sequence

import numpy as np

WELCH = "Welch two-sample t-test (scipy.stats.ttest_ind, equal_var=False)"


def mean_sd(values: Iterable[float | None]) -> tuple[float | None, float | None]:
    """Mean and sample standard deviation (ddof=1; 0 for one value) of the values that are
    not ``None``; ``(None, None)`` when there are none."""
    v = np.asarray([x for x in values if x is not None], dtype=float)
    if v.size == 0:
        return None, None
    return float(v.mean()), float(v.std(ddof=1)) if v.size > 1 else 0.0


def welch_tp(a: Sequence[float], b: Sequence[float]) -> tuple[float | None, float | None]:
    """Welch's two-sample t statistic and two-sided p value (scipy).

    ``(None, None)`` when undefined: fewer than two values in a sample, or both
    samples constant; a non-finite statistic is ``None`` too.
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    if not (a.size >= 2 and b.size >= 2 and (a.std() > 0 or b.std() > 0)):
        return None, None
    import warnings

    from scipy import stats

    with warnings.catch_warnings():  # nearly identical samples: scipy warns, the p value stands
        warnings.simplefilter("ignore", RuntimeWarning)
        r = stats.ttest_ind(a, b, equal_var=False)
    return _finite(r.statistic), _finite(r.pvalue)


def welch(a: Sequence[float], b: Sequence[float]) -> dict[str, Any]:
    """:func:`welch_tp` as ``{"test", "n_a", "n_b", "t", "p"}``."""
    t, p = welch_tp(a, b)
    return {"test": WELCH, "n_a": len(a), "n_b": len(b), "t": t, "p": p}


def _finite(x: float) -> float | None:
    x = float(x)
    return x if math.isfinite(x) else None
