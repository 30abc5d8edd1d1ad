"""Migrating prototype points: reinforcement learning of a T-R program (Nilsson 2000, §VIII-D).

Model
-----
``m`` prototype points ``P_i`` in the input space, each with a fixed action
``a_i``, a *mass* ``m_i`` and a *rank* ``r_i`` (initially 0).  Prototype ``P_i``
owns the region of inputs closer to it than to every other prototype (squared
Euclidean distance; ties go to the higher rank, then to the lower index).  The
goal region (given by the caller, e.g. ``x1 = 1``) has the fixed rank
``goal_rank`` (100).

Control and learning (one *segment* = one prototype's action run)
------------------------------------------------------------------
A segment starts at an input ``x`` with :meth:`PrototypeLearner.begin`:

* **teacher**: the teacher names a prototype ``P``; its action runs;
* **greedy**: otherwise, if the nearest prototype has rank > 0, it is ``P``;
* **explore**: if the nearest prototype has rank 0 (or, with probability
  ``epsilon``, in any case -- an option, 0 in the paper), a random action runs for a
  random number of ticks drawn from ``random_duration`` (inclusive range).  The
  segment is credited to the nearest prototype carrying that action
  (``explore_credit="action_nearest"``) or to a uniformly drawn prototype
  carrying it (``"random"``) -- the paper leaves the credited point open.

After every tick the caller reports the new input with :meth:`PrototypeLearner.tick`.
The rank of the executing prototype first decays by ``decay`` (never below 0).
The segment then ends

* when the new input is in the goal region (target rank ``goal_rank``);
* greedy: when the nearest prototype becomes ``P' != P`` (target rank ``r_P'``);
  also, with no update, when ``r_P`` has decayed to 0;
* teacher: when the teacher's choice is no longer ``P`` (target rank of the new
  nearest prototype, no update if that is ``P`` itself);
* explore: when the nearest prototype differs from the one at the segment start
  (target rank of the new nearest, no update if it is ``P``), or, with no update,
  when the random duration is used up.

The update of ``P`` with old mass ``m``, (decayed) rank ``r``, target rank ``r'``
and ``x_avg`` the mean input over the segment's ticks before the switch (the
final, switching input excluded) is (:func:`update_prototype`):

* ``r' > r`` or goal entered: ``r <- r + rank_mix (r' - r)``, ``m <- m + 1``,
  ``P <- (m P + x_avg) / (m + 1)`` (a running mean of successful inputs);
* ``r' < r``: ``r <- r + rank_mix (r' - r)``, mass unchanged and, by
  ``lower_rule``:

  - ``"paper"``: ``P <- (m P - x_avg) / (m + 1)`` exactly as printed.  This is
    not a move away from ``x_avg``: it shrinks ``P`` towards the origin and
    subtracts ``x_avg / (m+1)``; for ``m = 1`` it gives ``(P - x_avg)/2``, which
    leaves the input cube ``[0, 1]^n``.  ``m = 0`` (``P <- -x_avg``) cannot occur
    under these rules: a positive rank is only reached through a "higher"
    update, which adds 1 to the mass, and the mass is reset only together with
    the rank.
  - ``"paper_clipped"``: the printed rule, then clipped into ``bounds``;
  - ``"repel"``: ``P <- P + (P - x_avg)/(m + 1)`` clipped into ``bounds`` (a step
    of size ``1/(m+1)`` directly away from ``x_avg``);
* ``r' == r``: nothing changes.

Whenever a rank falls to ``rank_threshold`` or below (by decay or update) it is
set to 0 and the mass is reset to 0.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from relnav.errors import InputError, ModelError

LOWER_RULES = ("paper", "paper_clipped", "repel")
EXPLORE_CREDITS = ("action_nearest", "random")
NILSSON_PROTOTYPES = (("B", "move"), ("C", "turn_ccw"), ("D", "turn_cw"),
                      ("BB", "move"), ("CC", "turn_ccw"), ("DD", "turn_cw"),
                      ("E", "grab"))


# ---------------------------------------------------------------- pure rules
def decay_rank(rank: float, mass: float, decay: float,
               threshold: float = 0.0) -> tuple[float, float]:
    """``(rank, mass)`` after one tick of the prototype's action.

    The rank drops by ``decay`` but not below 0; a rank at or below
    ``threshold`` becomes 0 and resets the mass to 0.
    """
    if rank > 0:
        rank = max(0.0, rank - decay)
    if rank <= threshold:
        return 0.0, 0.0
    return rank, mass


def update_prototype(position: np.ndarray, mass: float, rank: float,
                     target_rank: float, x_avg: np.ndarray, *, goal: bool = False,
                     rank_mix: float = 0.5, lower_rule: str = "paper",
                     bounds: tuple[float, float] = (0.0, 1.0),
                     threshold: float = 0.0) -> tuple[np.ndarray, float, float, str]:
    """One §VIII-D update of a prototype; returns ``(position, mass, rank, kind)``.

    ``kind`` is ``"higher"`` (target above the rank, or ``goal``), ``"lower"`` or
    ``"equal"`` (no change).  See the module docstring for the formulas.
    """
    p = np.asarray(position, dtype=float)
    xa = np.asarray(x_avg, dtype=float)
    if goal or target_rank > rank:
        kind = "higher"
        new_rank = rank + rank_mix * (target_rank - rank)
        new_pos = (mass * p + xa) / (mass + 1.0)
        new_mass = mass + 1.0
    elif target_rank < rank:
        kind = "lower"
        new_rank = rank + rank_mix * (target_rank - rank)
        new_mass = mass
        if lower_rule == "paper":
            new_pos = (mass * p - xa) / (mass + 1.0)
        elif lower_rule == "paper_clipped":
            new_pos = np.clip((mass * p - xa) / (mass + 1.0), *bounds)
        elif lower_rule == "repel":
            new_pos = np.clip(p + (p - xa) / (mass + 1.0), *bounds)
        else:
            raise InputError(f"unknown lower_rule {lower_rule!r}; expected one of {LOWER_RULES}")
    else:
        return p.copy(), float(mass), float(rank), "equal"
    if new_rank <= threshold:
        new_rank, new_mass = 0.0, 0.0
    return new_pos, float(new_mass), float(new_rank), kind


# ------------------------------------------------------------------- records
@dataclass
class Segment:
    """The running action: credited prototype, how it was chosen, accumulated inputs."""

    proto: int
    action: str
    kind: str                 # "teacher" | "greedy" | "explore"
    start_nearest: int
    remaining: int | None     # ticks left of a random (explore) action
    x_sum: np.ndarray
    n: int = 1
    ticks: int = 0


@dataclass(frozen=True)
class Update:
    """What happened to prototype ``proto`` when a segment ended."""

    proto: int
    reason: str               # "goal" | "switch" | "expired" | "duration" | "own"
    kind: str                 # "higher" | "lower" | "equal" | "none"
    target: int | None        # index of P' (None for the goal or no update)
    old_rank: float
    new_rank: float
    old_mass: float
    new_mass: float
    x_avg: np.ndarray = field(repr=False)


# ------------------------------------------------------------------- learner
class PrototypeLearner:
    """Migrating prototype points (§VIII-D); semantics in the module docstring.

    Parameters
    ----------
    actions : the action of each prototype, in order.
    names : prototype names (default ``P0, P1, ...``).
    n_features : input dimension.
    init_position : initial coordinate of every prototype (scalar or vector).
    goal_rank : fixed rank of the goal region.
    decay : rank lost per tick by the executing prototype.
    rank_mix : fraction of the way the rank moves towards the target rank.
    rank_threshold : ranks at or below it are zeroed (and the mass reset).
    random_duration : inclusive ``(lo, hi)`` range of random-action ticks.
    lower_rule : ``"paper"``, ``"paper_clipped"`` or ``"repel"``.
    bounds : the input box used by the clipped rules.
    explore_credit : ``"action_nearest"`` or ``"random"``.
    epsilon : probability of exploring although the nearest rank is positive.
    seed : seed of the learner's own ``numpy`` Generator (exploration).

    Learned state (after :meth:`reset_learning` or the first :meth:`begin`):
    ``positions_`` (m, n), ``masses_`` (m,), ``ranks_`` (m,).
    """

    def __init__(self, actions: Sequence[str], names: Sequence[str] | None = None, *,
                 n_features: int = 9, init_position: float | Sequence[float] = 0.5,
                 goal_rank: float = 100.0, decay: float = 0.1, rank_mix: float = 0.5,
                 rank_threshold: float = 0.0, random_duration: tuple[int, int] = (1, 20),
                 lower_rule: str = "paper", bounds: tuple[float, float] = (0.0, 1.0),
                 explore_credit: str = "action_nearest", epsilon: float = 0.0,
                 seed: int | None = None):
        self.actions = tuple(actions)
        self.names = tuple(names) if names is not None else tuple(f"P{i}" for i in range(len(self.actions)))
        self.n_features = n_features
        self.init_position = init_position
        self.goal_rank = goal_rank
        self.decay = decay
        self.rank_mix = rank_mix
        self.rank_threshold = rank_threshold
        self.random_duration = random_duration
        self.lower_rule = lower_rule
        self.bounds = bounds
        self.explore_credit = explore_credit
        self.epsilon = epsilon
        self.seed = seed
        self._validate()
        self.segment: Segment | None = None

    @classmethod
    def nilsson(cls, **params) -> "PrototypeLearner":
        """The seven Botworld prototypes B, C, D, BB, CC, DD, E of §VIII-D."""
        names, actions = zip(*NILSSON_PROTOTYPES)
        return cls(actions, names, **params)

    def _validate(self) -> None:
        if not self.actions:
            raise InputError("a prototype learner needs at least one prototype")
        if len(self.names) != len(self.actions) or len(set(self.names)) != len(self.names):
            raise InputError("prototype names must be distinct and one per action")
        if self.lower_rule not in LOWER_RULES:
            raise InputError(f"unknown lower_rule {self.lower_rule!r}; expected one of {LOWER_RULES}")
        if self.explore_credit not in EXPLORE_CREDITS:
            raise InputError(f"unknown explore_credit {self.explore_credit!r}; "
                             f"expected one of {EXPLORE_CREDITS}")
        lo, hi = self.random_duration
        if not (1 <= lo <= hi):
            raise InputError(f"random_duration must be 1 <= lo <= hi, got {self.random_duration}")
        if self.decay < 0 or not (0 < self.rank_mix <= 1) or self.rank_threshold < 0:
            raise InputError("need decay >= 0, 0 < rank_mix <= 1, rank_threshold >= 0")
        if not 0 <= self.epsilon <= 1:
            raise InputError(f"epsilon must be in [0, 1], got {self.epsilon}")

    # ------------------------------------------------------------- state
    def reset_learning(self) -> "PrototypeLearner":
        """(Re)initialise positions, masses, ranks and the exploration Generator."""
        m, n = len(self.actions), self.n_features
        init = np.broadcast_to(np.asarray(self.init_position, dtype=float), (n,))
        self.positions_ = np.tile(init, (m, 1))
        self.masses_ = np.zeros(m)
        self.ranks_ = np.zeros(m)
        self.rng_ = np.random.default_rng(self.seed)
        self.segment = None
        return self

    def _ensure(self) -> None:
        if not hasattr(self, "positions_"):
            self.reset_learning()

    def index(self, proto: int | str) -> int:
        """Index of a prototype given by index or name."""
        if isinstance(proto, str):
            try:
                return self.names.index(proto)
            except ValueError:
                raise InputError(f"no prototype named {proto!r}; have {list(self.names)}") from None
        i = int(proto)
        if not 0 <= i < len(self.actions):
            raise InputError(f"prototype index {i} out of range 0..{len(self.actions) - 1}")
        return i

    def _x(self, x) -> np.ndarray:
        x = np.asarray(x, dtype=float)
        if x.shape != (self.n_features,):
            raise InputError(f"input must have shape ({self.n_features},), got {x.shape}")
        return x

    # ------------------------------------------------------------ policy
    def distances(self, x) -> np.ndarray:
        """Squared distances from ``x`` to every prototype."""
        self._ensure()
        d = self.positions_ - self._x(x)
        return np.einsum("ij,ij->i", d, d)

    def _tied_nearest(self, x) -> tuple[int, ...]:
        """Indices of the prototypes at minimal distance from ``x`` (increasing).

        Memoised per input while the positions are unchanged (the cache is keyed by
        the positions' bytes, so any change of ``positions_`` invalidates it); the
        inputs of Botworld are binary, so an episode visits only a few distinct ones.
        """
        self._ensure()
        pos_key = self.positions_.tobytes()
        if getattr(self, "_cache_pos", None) != pos_key:
            self._cache_pos, self._near_cache = pos_key, {}
        x = self._x(x)
        key = x.tobytes()
        tied = self._near_cache.get(key)
        if tied is None:
            d = self.positions_ - x
            d = np.einsum("ij,ij->i", d, d)
            tied = tuple(int(i) for i in np.flatnonzero(d <= d.min() + 1e-12))
            if len(self._near_cache) < 4096:
                self._near_cache[key] = tied
        return tied

    def nearest(self, x, among: Sequence[int] | None = None) -> int:
        """Index of the nearest prototype (ties: higher rank, then lower index)."""
        if among is None:
            tied = self._tied_nearest(x)
            if len(tied) == 1:
                return tied[0]
            r = self.ranks_
            return max(tied, key=lambda i: (r[i], -i))
        d = self.distances(x)
        idx = np.asarray(among)
        dd = d[idx]
        best = dd.min()
        tied = idx[dd <= best + 1e-12]
        return int(tied[np.argmax(self.ranks_[tied])])  # argmax keeps the first on ties

    def select(self, x) -> str:
        """The greedy action at ``x``: that of the nearest prototype (no learning)."""
        return self.actions[self.nearest(x)]

    # ----------------------------------------------------------- learning
    def begin(self, x, teacher: int | str | None = None) -> str:
        """Start a segment at input ``x`` (not in the goal region); returns its action."""
        self._ensure()
        x = self._x(x)
        near = self.nearest(x)
        remaining = None
        if teacher is not None:
            p, kind = self.index(teacher), "teacher"
        elif self.ranks_[near] > 0 and not (self.epsilon > 0 and self.rng_.random() < self.epsilon):
            p, kind = near, "greedy"
        else:
            kind = "explore"
            distinct = sorted(set(self.actions), key=self.actions.index)
            action = distinct[int(self.rng_.integers(len(distinct)))]
            carriers = [i for i, a in enumerate(self.actions) if a == action]
            if self.explore_credit == "action_nearest":
                p = self.nearest(x, among=carriers)
            else:
                p = carriers[int(self.rng_.integers(len(carriers)))]
            lo, hi = self.random_duration
            remaining = int(self.rng_.integers(lo, hi + 1))
        self.segment = Segment(p, self.actions[p], kind, near, remaining, x.copy())
        return self.actions[p]

    def tick(self, x_next, in_goal: bool = False, teacher: int | str | None = None) -> Update | None:
        """Report the input after one tick of the running action.

        ``teacher`` is the teacher's current choice (only consulted in a teacher
        segment).  Returns the :class:`Update` if the segment ended (the caller
        then calls :meth:`begin` again unless the goal was reached), else None.
        """
        seg = self.segment
        if seg is None:
            raise ModelError("tick() called with no running segment; call begin() first")
        x_next = self._x(x_next)
        p = seg.proto
        seg.ticks += 1
        self.ranks_[p], self.masses_[p] = decay_rank(self.ranks_[p], self.masses_[p],
                                                     self.decay, self.rank_threshold)
        if in_goal:
            return self._finish("goal", None, goal=True)
        near = self.nearest(x_next)
        if seg.kind == "greedy":
            if near != p:
                return self._finish("switch", near)
            if self.ranks_[p] <= 0:
                return self._finish("expired", None)
        elif seg.kind == "teacher":
            if teacher is None or self.index(teacher) != p:
                return self._finish("switch" if near != p else "own", near if near != p else None)
        else:
            if near != seg.start_nearest:
                return self._finish("switch" if near != p else "own", near if near != p else None)
            seg.remaining -= 1
            if seg.remaining <= 0:
                return self._finish("duration", None)
        seg.x_sum += x_next
        seg.n += 1
        return None

    def _finish(self, reason: str, target: int | None, goal: bool = False) -> Update:
        seg = self.segment
        self.segment = None
        p = seg.proto
        x_avg = seg.x_sum / seg.n
        old_r, old_m = float(self.ranks_[p]), float(self.masses_[p])
        kind = "none"
        if goal or target is not None:
            target_rank = self.goal_rank if goal else float(self.ranks_[target])
            pos, mass, rank, kind = update_prototype(
                self.positions_[p], old_m, old_r, target_rank, x_avg, goal=goal,
                rank_mix=self.rank_mix, lower_rule=self.lower_rule, bounds=self.bounds,
                threshold=self.rank_threshold)
            self.positions_[p], self.masses_[p], self.ranks_[p] = pos, mass, rank
        return Update(p, reason, kind, target, old_r, float(self.ranks_[p]), old_m,
                      float(self.masses_[p]), x_avg)

    def abort(self) -> None:
        """Drop the running segment without any update (e.g. at an episode's step limit)."""
        self.segment = None

    # ------------------------------------------------------------ reporting
    def table(self) -> list[dict]:
        """The prototype table: name, action, position (list), mass, rank."""
        self._ensure()
        return [{"name": n, "action": a, "position": [float(v) for v in self.positions_[i]],
                 "mass": float(self.masses_[i]), "rank": float(self.ranks_[i])}
                for i, (n, a) in enumerate(zip(self.names, self.actions))]
