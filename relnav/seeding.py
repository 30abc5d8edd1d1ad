"""Seeds: every random choice of relnav comes from a numpy ``Generator`` built here.

:data:`SeedLike` is what public functions accept as ``seed``: an int, a numpy
``SeedSequence`` or ``Generator``, or ``None`` (fresh entropy).
"""
from __future__ import annotations

import numpy as np

from .errors import InputError

SeedLike = int | np.random.SeedSequence | np.random.Generator | None


def make_rngs(seed: SeedLike, n: int) -> list[np.random.Generator]:
    """``n`` independent Generators derived from ``seed`` (int, SeedSequence, Generator or None)."""
    if isinstance(seed, np.random.Generator):
        return list(seed.spawn(n))
    if isinstance(seed, bool) or not (seed is None or isinstance(seed, (int, np.integer, np.random.SeedSequence))):
        raise InputError(f"seed must be an int, a numpy SeedSequence/Generator or None, got {seed!r}")
    ss = seed if isinstance(seed, np.random.SeedSequence) else np.random.SeedSequence(seed)
    return [np.random.default_rng(s) for s in ss.spawn(n)]
