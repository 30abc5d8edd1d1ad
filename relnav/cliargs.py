"""Argument types for the command line: a bad value is an argparse error naming the option.

``argparse`` reports ``argument --places: must be an integer >= 1, got '-5'`` and exits
with status 2, so no internal parameter name ever reaches the user.
"""
from __future__ import annotations

import argparse
import math


def _int(text: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be an integer, got {text!r}") from None


def _float(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number, got {text!r}") from None
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError(f"must be a finite number, got {text!r}")
    return v


def int_at_least(low: int, high: int | None = None):
    """An argparse type: an integer ``>= low`` (and ``<= high`` when given)."""
    def parse(text: str) -> int:
        v = _int(text)
        if v < low:
            raise argparse.ArgumentTypeError(f"must be an integer >= {low}, got {text!r}")
        if high is not None and v > high:
            raise argparse.ArgumentTypeError(f"must be an integer <= {high:,}, got {text!r}")
        return v
    parse.__name__ = f"integer >= {low}"
    return parse


def float_in(low: float, high: float, *, low_open: bool = False, high_open: bool = False):
    """An argparse type: a finite number in the interval from ``low`` to ``high``."""
    def parse(text: str) -> float:
        v = _float(text)
        if v < low or v > high or (low_open and v == low) or (high_open and v == high):
            lo, hi = "(" if low_open else "[", ")" if high_open else "]"
            raise argparse.ArgumentTypeError(f"must be in {lo}{low:g}, {high:g}{hi}, got {text!r}")
        return v
    parse.__name__ = "number"
    return parse


positive_int = int_at_least(1)
#: Places of a generated building: relnav is measured up to 10^5 places; 10^6 is the limit.
place_count = int_at_least(1, 1_000_000)
nonneg_int = int_at_least(0)
probability = float_in(0.0, 1.0)
discount = float_in(0.0, 1.0, high_open=True)
nonneg_float = float_in(0.0, math.inf)
