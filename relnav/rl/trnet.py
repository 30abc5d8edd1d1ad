"""T-R nets (Nilsson 2000, §VIII-B/C): a T-R program as a three-layer network, Q-learned.

Network (``m`` conditions, ``k`` actions, input ``x`` in R^n)
-------------------------------------------------------------
1. *Condition units* (trainable): ``c_i = sigmoid(g (W_i . x + b_i))``.  With
   ``last_true`` the last condition is the constant 1 (the T-R program's final
   ``T`` rule), so some condition is always true.
2. *AND units* (fixed weights, the inhibition pattern): unit ``i`` gets ``+h``
   from ``c_i``, ``-h`` from every higher condition ``c_j`` (``j < i``), bias
   ``-h/2``::

       and_i = sigmoid(h (c_i - sum_{j<i} c_j - 1/2))       (and_mode="sigmoid")

   With threshold units (TLUs, :func:`and_tlu`) and binary conditions exactly
   one AND unit is on, the one of the highest true condition: let
   ``i* = min{i : c_i = 1}`` (it exists when ``c_m = 1``).  For ``i < i*``,
   ``c_i = 0`` so the net input is ``<= -1/2``; for ``i = i*`` it is
   ``1 - 0 - 1/2 = 1/2 > 0``; for ``i > i*`` it is ``<= 1 - 1 - 1/2 < 0``.
   ``and_mode="product"`` uses the smooth decision list
   ``and_i = c_i prod_{j<i} (1 - c_j)`` instead (same values on binary ``c``).
3. *Associators* (trainable, summing): ``Q(x, a) = sum_i V[a, i] and_i``.

Learning: TD(0) Q-learning.  For a transition ``x --a--> y`` with reward ``r``
the target is ``r`` if ``y`` is terminal, else ``r + gamma max_b Q(y, b)``;
``Q(x, a)`` moves towards it by the semi-gradient step
``theta += lr (target - Q(x, a)) dQ(x, a)/dtheta`` for ``theta`` in ``W, b, V``
only -- the AND layer's weights (``and_weights_``, ``and_bias_``) never change.

The implied T-R program (:meth:`TRNet.extract_rules`): rule ``i`` is
``W_i . x >= -b_i`` (``c_i >= 1/2``) with action ``argmax_a V[a, i]``, in order;
the last rule is ``true`` when ``last_true``.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

from relnav.errors import InputError
from relnav.rl.export import LinearRule

AND_MODES = ("sigmoid", "product")


def _sigmoid(z):
    # 1/(1+exp(-z)) written with tanh: one ufunc call and no overflow for any z
    return 0.5 + 0.5 * np.tanh(0.5 * np.asarray(z, dtype=float))


def and_weights(m: int, gain: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """The fixed AND layer: ``A`` (m x m) with ``gain`` on the diagonal and ``-gain``
    below it (from the higher conditions), and bias ``-gain/2``."""
    A = -gain * np.tril(np.ones((m, m)), -1) + gain * np.eye(m)
    return A, np.full(m, -gain / 2)


def and_tlu(c: np.ndarray) -> np.ndarray:
    """AND layer of threshold units on binary conditions ``c`` (last axis)."""
    A, beta = and_weights(c.shape[-1])
    return (c @ A.T + beta >= 0).astype(float)


def and_product(c: np.ndarray) -> np.ndarray:
    """``c_i prod_{j<i} (1 - c_j)`` along the last axis."""
    one_minus = 1.0 - c
    prefix = np.cumprod(np.concatenate([np.ones(c.shape[:-1] + (1,)), one_minus[..., :-1]],
                                       axis=-1), axis=-1)
    return c * prefix


def _product_backward(c: np.ndarray, g_and: np.ndarray) -> np.ndarray:
    """``dL/dc`` for ``L = sum_i g_and[i] c_i P_i`` with ``P_i = prod_{j<i} (1 - c_j)``.

    Reverse accumulation: with ``H_i = dL/dP_i`` (through every later term),
    ``H_i = g_and[i] c_i + H_{i+1} (1 - c_i)``, ``H_m = 0``, and
    ``dL/dc_j = P_j (g_and[j] - H_{j+1})``.
    """
    cl, gl = c.tolist(), g_and.tolist()
    m = len(cl)
    # Python floats: the same IEEE operations in the same order as the numpy expressions
    # (``cumprod`` accumulates left to right), without numpy's per-call overhead
    P = [1.0] * m
    for i in range(1, m):
        P[i] = P[i - 1] * (1.0 - cl[i - 1])
    H = [0.0] * (m + 1)
    for i in range(m - 1, -1, -1):
        H[i] = gl[i] * cl[i] + H[i + 1] * (1.0 - cl[i])
    return np.array([P[j] * (gl[j] - H[j + 1]) for j in range(m)])


def _and_product_1d(c: np.ndarray) -> np.ndarray:
    """:func:`and_product` of one condition vector (the same operations, Python floats)."""
    out, P = [], 1.0
    for ci in c.tolist():
        out.append(ci * P)
        P *= 1.0 - ci
    return np.array(out)


def _half_tanh_(z: np.ndarray) -> np.ndarray:
    """``0.5 + 0.5 tanh(z)`` (= ``_sigmoid(2 z)``) of a float64 array, in place."""
    np.tanh(z, out=z)
    z *= 0.5
    z += 0.5
    return z


class EpsilonGreedy:
    """Action selection over ``q(x)`` for learners with ``actions``, ``epsilon``, a seeded
    Generator ``rng_`` and ``_ensure()`` (which creates ``rng_``)."""

    def select(self, x) -> str:
        """Greedy action ``argmax_a Q(x, a)``."""
        return self.actions[int(np.argmax(self.q(x)))]

    def act(self, x) -> int:
        """Epsilon-greedy action index (exploration from ``rng_``)."""
        self._ensure()
        if self.epsilon > 0 and self.rng_.random() < self.epsilon:
            return int(self.rng_.integers(len(self.actions)))
        return int(np.argmax(self.q(x)))


class TRNet(EpsilonGreedy):
    """A T-R net trained by TD(0) Q-learning (see the module docstring).

    Parameters: ``n_features``, ``actions``, ``n_conditions`` (m, including the
    constant last one when ``last_true``), ``and_mode``, ``and_gain`` (h),
    ``cond_gain`` (g), ``lr``, ``gamma``, ``epsilon`` (exploration of the
    episode drivers), ``init_scale`` (std of the initial weights), ``init_bias``
    (mean initial condition bias; negative = conditions start mostly off, so the
    lower AND units are not inhibited from the start), ``seed``.
    Learned state: ``W_`` (m, n), ``b_`` (m,), ``V_`` (k, m); fixed:
    ``and_weights_``, ``and_bias_``.
    """

    def __init__(self, n_features: int, actions: Sequence[str], n_conditions: int = 8, *,
                 and_mode: str = "sigmoid", and_gain: float = 10.0, cond_gain: float = 4.0,
                 last_true: bool = True, lr: float = 0.1, gamma: float = 0.9,
                 epsilon: float = 0.1, init_scale: float = 0.5, init_bias: float = 0.0,
                 seed: int | None = None):
        self.n_features = n_features
        self.actions = tuple(actions)
        self.n_conditions = n_conditions
        self.and_mode = and_mode
        self.and_gain = and_gain
        self.cond_gain = cond_gain
        self.last_true = last_true
        self.lr = lr
        self.gamma = gamma
        self.epsilon = epsilon
        self.init_scale = init_scale
        self.init_bias = init_bias
        self.seed = seed
        if and_mode not in AND_MODES:
            raise InputError(f"unknown and_mode {and_mode!r}; expected one of {AND_MODES}")
        if n_conditions < 1 or not self.actions:
            raise InputError("a T-R net needs at least one condition and one action")

    def reset_learning(self) -> "TRNet":
        """Random initial weights from the seeded Generator ``rng_``."""
        m, n, k = self.n_conditions, self.n_features, len(self.actions)
        self.rng_ = np.random.default_rng(self.seed)
        self.W_ = self.rng_.normal(0, self.init_scale, (m, n))
        self.b_ = self.init_bias + self.rng_.normal(0, self.init_scale, m)
        self.V_ = self.rng_.normal(0, 0.01, (k, m))
        self.and_weights_, self.and_bias_ = and_weights(m, self.and_gain)
        return self

    def _ensure(self):
        if not hasattr(self, "W_"):
            self.reset_learning()

    # ------------------------------------------------------------- forward
    def forward(self, x) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(c, and, q)`` for input ``x``."""
        self._ensure()
        return self._forward(np.asarray(x, dtype=float))

    def _forward(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        # in-place numpy on the few small arrays; each operation is the one written in
        # the module docstring, in the same order, so results are bit-for-bit those of
        # the plain expressions (this runs two or three times per TD update)
        # sigmoid(u) = 0.5 + 0.5 tanh(u / 2); for the conditions the halving is folded into
        # the gain, which is exact: scaling by a power of two commutes with rounding
        z = self.W_ @ x
        z += self.b_
        z *= 0.5 * self.cond_gain
        c = _half_tanh_(z)
        if self.last_true:
            c[-1] = 1.0
        if self.and_mode == "sigmoid":
            g = self.and_weights_ @ c
            g += self.and_bias_
            g *= 0.5
            _half_tanh_(g)
        else:
            g = _and_product_1d(c)
        return c, g, self.V_ @ g

    def q(self, x) -> np.ndarray:
        return self.forward(x)[2]

    def active_rule(self, x) -> int:
        """Index of the most active AND unit at ``x`` (the soft net's active rule)."""
        return int(np.argmax(self.forward(x)[1]))

    # ------------------------------------------------------------ learning
    def gradients(self, x, a: int, fwd=None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``dQ(x, a)/dW, /db, /dV`` (the AND layer has no trainable parameters).

        ``fwd`` may be ``forward(x)`` if the caller already has it.
        """
        x = np.asarray(x, dtype=float)
        c, g, _ = self.forward(x) if fwd is None else fwd
        gV = np.zeros_like(self.V_)
        gV[a] = g
        g_z = self._grad_z(c, g, a)
        return np.outer(g_z, x), g_z, gV

    def _grad_z(self, c: np.ndarray, g: np.ndarray, a: int) -> np.ndarray:
        """``dQ(x, a)/dz`` at the condition units' net inputs (``dQ/db``)."""
        g_and = self.V_[a]
        if self.and_mode == "sigmoid":
            g_c = self.and_weights_.T @ (g_and * g * (1 - g))
        else:
            g_c = _product_backward(c, g_and)
        g_z = g_c * c * (1 - c) * self.cond_gain
        if self.last_true:
            g_z[-1] = 0.0
        return g_z

    def td_update(self, x, a: int | str, reward: float, y=None, terminal: bool = False,
                  discount: float | None = None) -> float:
        """One TD(0) Q-learning step for ``x --a--> y``; returns the TD error.

        ``discount`` replaces ``gamma`` for this transition (e.g. ``gamma_tick ** ticks``).
        """
        self._ensure()
        a = self.actions.index(a) if isinstance(a, str) else int(a)
        g = self.gamma if discount is None else discount
        if terminal:
            target = reward
        else:
            target = reward + g * float(self._forward(np.asarray(y, dtype=float))[2].max())
        x = np.asarray(x, dtype=float)
        c, gand, q = self._forward(x)
        delta = target - float(q[a])
        g_z = self._grad_z(c, gand, a)
        step = self.lr * delta
        self.W_ += step * (g_z[:, None] * x)      # = step * np.outer(g_z, x)
        self.b_ += step * g_z
        self.V_[a] += step * gand                 # the other rows of dQ/dV are 0
        return delta

    # ------------------------------------------------------------ program
    def hard_rule(self, x) -> int:
        """Index of the first condition with ``W_i . x + b_i >= 0`` (hard thresholds)."""
        self._ensure()
        z = self.W_ @ np.asarray(x, dtype=float) + self.b_
        on = np.flatnonzero(z >= 0)
        if self.last_true:
            return int(on[0]) if len(on) and on[0] < self.n_conditions - 1 else self.n_conditions - 1
        return int(on[0]) if len(on) else self.n_conditions - 1

    def extract_rules(self, digits: int | None = 4, inputs=None) -> list[LinearRule]:
        """The implied T-R program: rule ``i`` is ``W_i . x >= -b_i -> action_i``, in order.

        ``action_i = argmax_a V[a, i]`` (the associator the AND unit of condition
        ``i`` feeds most), which is the net's action wherever condition ``i`` is
        the highest one clearly on and the higher ones clearly off.  The soft net
        need not be that crisp: with ``inputs`` (e.g. the inputs visited by the
        greedy policy) ``action_i`` is instead the net's most frequent greedy
        action among those inputs at which rule ``i`` is the first true hard rule
        (ties go to the larger associator weight; rules never first keep
        ``argmax V``).  The conditions are the same in both readings.
        """
        self._ensure()
        rnd = (lambda v: float(v)) if digits is None else (lambda v: round(float(v), digits))
        votes = [dict() for _ in range(self.n_conditions)]
        for x in (inputs if inputs is not None else ()):
            a = self.select(x)
            v = votes[self.hard_rule(x)]
            v[a] = v.get(a, 0) + 1
        rules = []
        for i in range(self.n_conditions):
            act = self.actions[int(np.argmax(self.V_[:, i]))]
            if votes[i]:
                best = max(votes[i].values())
                winners = [j for j, a in enumerate(self.actions) if votes[i].get(a, 0) == best]
                act = self.actions[max(winners, key=lambda j: self.V_[j, i])]
            if self.last_true and i == self.n_conditions - 1:
                tests = ()
            else:
                tests = ((tuple(rnd(v) for v in self.W_[i]), rnd(-self.b_[i])),)
            how = (f"; net's action at {sum(votes[i].values())} visited inputs: "
                   + ", ".join(f"{a} {k}" for a, k in sorted(votes[i].items()))) if votes[i] else ""
            rules.append(LinearRule(f"K{i + 1}", act, tests,
                                    f"condition {i + 1}: V = " + ", ".join(
                                        f"{a} {v:.3f}" for a, v in zip(self.actions, self.V_[:, i]))
                                    + how))
        return rules


def calibrate_rules(net: TRNet, inputs, *, digits: int | None = 4,
                    sweeps: int = 3) -> list[LinearRule]:
    """A hard T-R program that follows the soft net more closely on ``inputs``.

    The conditions keep the net's hyperplane normals ``W_i`` (so they are still
    the net's linear threshold units); only the thresholds are re-chosen, by
    coordinate ascent (``sweeps`` passes over the conditions, each trying every
    midpoint between successive projections ``W_i . x`` of the inputs and "never"),
    to maximise the number of ``inputs`` at which the decision list's action --
    the net's most frequent greedy action among the inputs where that rule is the
    first true one -- equals the net's greedy action.  Starts from the net's own
    thresholds ``-b_i`` and accepts only strict improvements, so it is never worse
    on ``inputs`` than :meth:`TRNet.extract_rules` with ``inputs``, and it is
    deterministic.  Action ties go to the larger associator weight; rules never
    first on ``inputs`` keep ``argmax V``.
    """
    net._ensure()
    X = np.array([np.asarray(x, dtype=float) for x in inputs])
    m = net.n_conditions
    free = m - 1 if net.last_true else m
    k = len(net.actions)
    target = np.array([net.actions.index(net.select(x)) for x in X])
    Z = X @ net.W_.T
    theta = -net.b_.copy()

    def first(th):
        on = Z[:, :free] >= th[:free]
        idx = np.where(on.any(axis=1), on.argmax(axis=1), m - 1)
        return idx

    def score(th):
        counts = np.zeros((m, k), dtype=int)
        np.add.at(counts, (first(th), target), 1)
        return int(counts.max(axis=1).sum()), counts

    best, _ = score(theta)
    for _ in range(sweeps):
        improved = False
        for i in range(free):
            proj = np.unique(Z[:, i])
            cands = list((proj[1:] + proj[:-1]) / 2) + [proj[0] - 1.0, proj[-1] + 1.0]
            for c in cands:
                trial = theta.copy()
                trial[i] = c
                sc, _ = score(trial)
                if sc > best:
                    best, theta, improved = sc, trial, True
        if not improved:
            break
    _, counts = score(theta)
    rnd = (lambda v: float(v)) if digits is None else (lambda v: round(float(v), digits))
    rules = []
    for i in range(m):
        act = net.actions[int(np.argmax(net.V_[:, i]))]
        if counts[i].sum():
            top = np.flatnonzero(counts[i] == counts[i].max())
            act = net.actions[int(max(top, key=lambda j: net.V_[j, i]))]
        tests = () if i >= free else ((tuple(rnd(v) for v in net.W_[i]), rnd(theta[i])),)
        rules.append(LinearRule(f"K{i + 1}", act, tests,
                                f"condition {i + 1} (threshold {theta[i]:.3f}, net's {-net.b_[i]:.3f}); "
                                f"net's action at {int(counts[i].sum())} of {len(X)} inputs"))
    return rules
