"""Label observation noise (experiment E4, paper §IV-E).

Model.  Every single label observation -- the robot's own place on entering
it, and the place behind each door whenever the robot stands at the door's
other end -- is independently replaced, with probability ``eps``, by a
*different* label drawn uniformly from the other labels of
:data:`relnav.world.LABELS` (so ``eps = 1`` always reports a wrong label).
All draws come from one seeded numpy ``Generator``.

Beliefs and inconsistencies (used by :mod:`relnav.navigation.executor`):

* the robot's belief about a place is its latest observation of it; once a
  place has been entered, its belief is the label observed on entering it and
  is no longer re-observed (neither on re-entering nor through doors);
* an *inconsistency* is noticed when the robot enters a place for the first
  time and observes a label different from its belief, i.e. from what it saw
  through the door;
* the belief is then corrected to the label observed on entering;
* **Strategy 0** then goes back to the previous place (one more step) and
  decides again from there; **Strategy 1** stays and goes on from the new
  place.

With ``eps = 0`` no random number is drawn and the executor behaves exactly
as without noise.
"""
from __future__ import annotations

import numpy as np

from ..errors import InputError
from ..world import LABELS

#: The two strategies of the paper for a noticed inconsistency.
STRATEGIES = {0: "go back to the previous place", 1: "stay, correct the belief, go on"}


def validate_noise(eps: float, strategy: int) -> tuple[float, int]:
    """Check ``0 <= eps <= 1`` and ``strategy in {0, 1}``; return them normalised."""
    try:
        e = float(eps)
    except (TypeError, ValueError):
        raise InputError(f"noise must be a number in [0, 1], got {eps!r}") from None
    if not 0.0 <= e <= 1.0:
        raise InputError(f"noise must be in [0, 1], got {eps!r}")
    if strategy not in STRATEGIES or isinstance(strategy, bool):
        raise InputError(f"strategy must be 0 or 1, got {strategy!r}")
    return e, int(strategy)


class LabelSensor:
    """Noisy label observations of one world (see the module docstring).

    ``observations`` and ``flips`` count the draws made and the labels
    replaced, so the observed flip rate is ``flips / observations``.
    """

    def __init__(self, labels: dict[str, str] | object, eps: float,
                 rng: np.random.Generator, vocabulary: tuple[str, ...] = LABELS):
        self._labels = labels
        self.eps = float(eps)
        self.rng = rng
        self.vocabulary = tuple(vocabulary)
        self._others = {lab: tuple(o for o in self.vocabulary if o != lab) for lab in self.vocabulary}
        self.observations = 0
        self.flips = 0

    def observe(self, place: str) -> str:
        """One observation of the label of ``place``."""
        true = self._labels[place]  # type: ignore[index]
        if self.eps <= 0.0:
            return true
        self.observations += 1
        if self.rng.random() < self.eps:
            others = self._others[true]
            self.flips += 1
            return others[int(self.rng.integers(len(others)))]
        return true


def flip_label(label: str, eps: float, rng: np.random.Generator,
               vocabulary: tuple[str, ...] = LABELS) -> str:
    """``label``, or with probability ``eps`` a uniformly drawn different label."""
    if eps <= 0.0:
        return label
    if rng.random() < eps:
        others = [o for o in vocabulary if o != label]
        return others[int(rng.integers(len(others)))]
    return label
