"""The interface between a navigation policy and the executor.

A policy sees one :class:`~relnav.navigation.percept.LocalView` and proposes
the neighbours it would move to.  Several proposals are equally good
alternatives (relational policies are non-deterministic: a leaf
``gotoRHP(R, R')`` has one instance per matching neighbour); an empty list is
"no advice" (the executor treats it as a dead end).  The learned relational
tree policy is an adapter implementing the same protocol.
"""
from __future__ import annotations

from typing import Protocol, Sequence, runtime_checkable

from ..errors import InputError
from ..world import LABELS
from .percept import LocalView


@runtime_checkable
class Policy(Protocol):
    """Anything with ``alternatives(view) -> list[str]`` (neighbour places of ``view``)."""

    def alternatives(self, view: LocalView) -> list[str]:  # pragma: no cover - protocol
        ...


#: Default preference of :class:`LabelPreferencePolicy`, best first.
DEFAULT_ORDER: tuple[str, ...] = ("main", "vPass-down", "hPass", "vPass", "ro", "eExit")


class LabelPreferencePolicy:
    """A hand-written example policy, for tests, demos and benchmarks (not learned).

    It ranks the neighbours by ``order`` (best first) and proposes all
    neighbours of the best class present.  Classes are the labels of
    :data:`relnav.world.LABELS` plus ``"vPass-down"``: a vertical passage whose
    lowest floor is below the robot's lowest floor (only when floors are
    declared).  Within a class, only the neighbours on the lowest floor are
    kept (when floors are declared), so in a staircase it heads for the lowest
    corridor.  Labels not mentioned in ``order`` are never proposed.  The policy
    does not remember anything: loops are the executor's business.
    """

    def __init__(self, order: Sequence[str] = DEFAULT_ORDER):
        allowed = set(LABELS) | {"vPass-down"}
        for o in order:
            if o not in allowed:
                raise InputError(f"unknown label class {o!r} in preference order; use {sorted(allowed)}")
        self.order = tuple(order)
        self._rank = {o: i for i, o in enumerate(self.order)}

    def _klass(self, view: LocalView, n: str) -> str:
        lab = view.doors[n]
        if lab == "vPass" and "vPass-down" in self._rank:
            here, there = view.lowest_floor(view.place), view.lowest_floor(n)
            if here is not None and there is not None and there < here:
                return "vPass-down"
        return lab

    def alternatives(self, view: LocalView) -> list[str]:
        """All neighbours of the best-ranked class present (sorted); ``[]`` if none is ranked."""
        best: list[str] = []
        best_rank = len(self.order)
        for n in sorted(view.doors):
            r = self._rank.get(self._klass(view, n))
            if r is None:
                continue
            if r < best_rank:
                best, best_rank = [n], r
            elif r == best_rank:
                best.append(n)
        if len(best) > 1 and view.floors:
            fl = [view.lowest_floor(n) for n in best]
            if all(f is not None for f in fl):
                low = min(fl)  # type: ignore[type-var]
                best = [n for n, f in zip(best, fl) if f == low]
        return best

    def __repr__(self) -> str:
        return f"LabelPreferencePolicy(order={self.order!r})"


class AllNeighboursPolicy:
    """Proposes every neighbour (no advice beyond the map): the executor then explores
    by uniform choice plus backtracking.  An example/test policy."""

    def alternatives(self, view: LocalView) -> list[str]:
        return sorted(view.doors)

    def __repr__(self) -> str:
        return "AllNeighboursPolicy()"


class RandomAdvicePolicy:
    """Proposes one neighbour drawn uniformly (seeded): advice that is worth nothing.
    A benchmark/test policy for the bounded executor's guarantee."""

    def __init__(self, seed=None):
        from .executor import make_rngs

        (self._rng,) = make_rngs(seed, 1)

    def alternatives(self, view: LocalView) -> list[str]:
        nb = sorted(view.doors)
        return [nb[int(self._rng.integers(len(nb)))]] if nb else []

    def __repr__(self) -> str:
        return "RandomAdvicePolicy()"


class AdversarialPolicy:
    """Proposes the neighbours farthest from the goal (true door-count distance in ``world``,
    which it reads: an oracle, not a local policy).  Unreachable neighbours count as
    farthest.  A benchmark/test policy: the worst advice for the bounded executor."""

    def __init__(self, world):
        from .baselines import optimal_steps

        self._dist = optimal_steps(world)
        self._far = len(world.labels) + 1

    def alternatives(self, view: LocalView) -> list[str]:
        nb = sorted(view.doors)
        if not nb:
            return []
        d = [self._dist.get(n, self._far) for n in nb]
        top = max(d)
        return [n for n, x in zip(nb, d) if x == top]

    def __repr__(self) -> str:
        return "AdversarialPolicy()"
