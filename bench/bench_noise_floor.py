"""Benchmark: where the bounded executor loses against uninformed LRTA* at noise 1 (E4's target).

E4's target (issue 11) is that the bounded executor's Strategy 1 at noise 1 scores at least
LRTA*'s normalised success, judged on the mean paired difference (bounded minus LRTA*, the same
start and seed) over E4's runs at noise 1 and 8 more seed sets per start: 585 paired runs.  At
noise 1 every label observation is wrong, so labels and advice carry no information; the best an
executor can do is to become greedy mapping (LRTA*) as soon as the evidence allows.  This
benchmark splits the paired difference into its sources by running, on the same runs, executors
that differ from the bounded one in one respect each:

* ``bounded``: :func:`relnav.navigation.navigate_bounded` as it is;
* ``labels never trusted``: the same with the labels' credit held below zero (the
  ``"goal-seen"`` rule never fires);
* ``first decision only``: the advice at the first decision and nothing after it, labels never
  trusted -- the executor makes the bounded executor's first decision (before any entry has
  shown whether the labels are right) and is greedy mapping from then on, whatever it observes.
  This is the *floor*: an executor that follows the advice at the first decision cannot, in
  expectation, be closer to LRTA* at noise 1, because at that decision noise 0 and noise 1 look
  the same (no place has been entered yet);
* ``no advice, labels never trusted``: must be LRTA* run for run (difference exactly 0; a check
  of the construction).

The variants are built from the public executor: a policy wrapper that proposes its advice only
at the first (or from the second) decision, and the executor's module constants set for the
run (labels' credit pinned at -1; a dead end costing all the advice's credit, so that the empty
proposals after the first decision discount the advice at once).  Every variant's trace is
checked: no ``"goal-seen"`` decision when the labels are never trusted, and only ``"frontier"``
decisions after the first in the floor variant.

Also printed: the floor over ``--more`` seed sets per start (its expectation, not only E4's
draw), and the price, at noise 0, of the only way to remove the floor -- ignoring the advice at
the first decision: normalised success of the bounded executor with the policy's advice from the
second decision on, against the bounded executor, on E4's noise-0 runs and the same 8 extra seed
sets (issue 11 allows at most 5% below the paper executor at noise 0, which the bounded executor
matches exactly there).

Figures are normalised success (l*/l)·r differences, deterministic for a seed; nothing is timed
(the machine may be shared with other jobs: the figures do not depend on its load).
The exit code is 1 when a variant is not built as described (its trace shape, or the last
variant not LRTA* run for run); the target itself is E4's verdict, printed here per seed.

Run:  .venv/bin/python bench/bench_noise_floor.py [--seeds 0 1 2 3 4] [--more 40] [--cache DIR]
"""
from __future__ import annotations

import argparse
import contextlib
import sys
import tempfile
from pathlib import Path
from unittest import mock

import numpy as np


class _Window:
    """``policy``'s advice at decisions ``first..last`` (1-based), nothing at the others."""

    def __init__(self, policy, first: int = 1, last: int | None = None):
        self.policy, self.first, self.last, self.n = policy, first, last, 0

    def alternatives(self, view):
        self.n += 1
        if self.n < self.first or (self.last is not None and self.n > self.last):
            return []
        return self.policy.alternatives(view)


@contextlib.contextmanager
def _constants(labels_trusted: bool, drop_on_dead_end: bool):
    from relnav.navigation import bounded

    patch = {}
    if not labels_trusted:
        patch.update(LABEL_START=-1.0, LABEL_CREDIT=-1.0, LABEL_FLOOR=-1.0)
    if drop_on_dead_end:
        patch.update(FAILURE=bounded.CREDIT)
    with mock.patch.multiple(bounded, **patch) if patch else contextlib.nullcontext():
        yield


def _setup(seed: int, cache: Path):
    """E4's hotels, starts, leave-one-out policies and step limits for ``seed``
    (:func:`relnav.experiments.e4.setup` and :func:`~relnav.experiments.e4.policy`)."""
    from relnav.experiments import e4
    from relnav.navigation import optimal_steps
    from relnav.navigation.executor import default_max_steps

    cfg, e3cfg = e4.configs()
    hotels, traces, starts = e4.setup(seed, cfg, e3cfg)
    return [(hotels[i], starts[i], e4.policy(i, hotels, traces, e3cfg, cache)[0], optimal_steps(hotels[i]),
             default_max_steps(hotels[i])) for i in range(cfg["n_hotels"])]


def _seeds(seed: int, h: int, r: int, sets: int, own: bool) -> list[int]:
    from relnav.experiments import e4

    li = len(e4.DEFAULT["levels"]) - 1
    return ([e4.run_seed(seed, h, r, li)] if own else []) + \
        [e4.run_seed(seed, h, r, 1000 + k) for k in range(sets)]


def _score(opt, s, res) -> float:
    return (opt[s] / res.steps if res.steps else 1.0) if res.reached else 0.0


def _variant(name: str):
    """``(policy wrapper, constants context, trace check)`` of a variant."""
    if name == "bounded":
        return (lambda p: p), lambda: _constants(True, False), lambda tr: True
    if name == "labels never trusted":
        return (lambda p: p), lambda: _constants(False, False), \
            lambda tr: all(d.reason != "goal-seen" for d in tr)
    if name == "first decision only":
        return (lambda p: _Window(p, 1, 1)), lambda: _constants(False, True), \
            lambda tr: all(d.reason == "frontier" for d in tr[1:])
    if name == "no advice, labels never trusted":
        return (lambda p: _Window(p, 1, 0)), lambda: _constants(False, False), \
            lambda tr: all(d.reason == "frontier" for d in tr)
    raise ValueError(name)


VARIANTS = ("bounded", "labels never trusted", "first decision only", "no advice, labels never trusted")


def paired(setup, seed: int, variant: str, sets: int, own: bool, noise: float = 1.0):
    """Per-run differences (variant minus LRTA*, same start and seed) and whether every trace
    has the variant's shape."""
    from relnav.navigation import lrta_star, navigate_bounded

    wrap, consts, check = _variant(variant)
    d, ok = [], True
    with consts():
        for h, (w, starts, pol, opt, limit) in enumerate(setup):
            for r, s in enumerate(starts):
                for sd in _seeds(seed, h, r, sets, own):
                    b = navigate_bounded(w, wrap(pol), s, seed=sd, noise=noise, strategy=1, max_steps=limit)
                    a = lrta_star(w, s, seed=sd, max_steps=limit)
                    ok = ok and check(b.trace)
                    d.append(_score(opt, s, b) - _score(opt, s, a))
    return np.array(d), ok


def noise0_price(setup, seed: int, sets: int) -> tuple[float, float]:
    """Normalised success at noise 0 of the bounded executor, and of the same with the advice
    ignored at the first decision (E4's noise-0 runs and ``sets`` more seed sets)."""
    from relnav.experiments import e4
    from relnav.navigation import navigate_bounded

    a, b = [], []
    for h, (w, starts, pol, opt, limit) in enumerate(setup):
        for r, s in enumerate(starts):
            for sd in [e4.run_seed(seed, h, r, 0)] + _seeds(seed, h, r, sets, False):
                a.append(_score(opt, s, navigate_bounded(w, pol, s, seed=sd, max_steps=limit)))
                b.append(_score(opt, s, navigate_bounded(w, _Window(pol, 2), s, seed=sd, max_steps=limit)))
    return float(np.mean(a)), float(np.mean(b))


def _fmt(d: np.ndarray) -> str:
    se = d.std(ddof=1) / np.sqrt(len(d)) if len(d) > 1 else 0.0
    return f"{d.mean():+.4f} ± {se:.4f}"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2, 3, 4])
    ap.add_argument("--sets", type=int, default=8, help="extra seed sets per start (E4: 8)")
    ap.add_argument("--more", type=int, default=40, help="seed sets per start for the floor's expectation")
    ap.add_argument("--cache", type=Path, default=None,
                    help="policy cache directory (e.g. an E4 output's e3_policies/); default: a temporary one")
    a = ap.parse_args(argv)
    print("E4 at noise 1, Strategy 1: mean paired difference in normalised success, variant minus LRTA* "
          f"(E4's runs + {a.sets} seed sets per start; ± s.e.)")
    print("| seed | runs | " + " | ".join(VARIANTS) + f" | first decision only, {a.more} sets "
          "| noise 0: bounded | noise 0: advice from the 2nd decision | ratio |")
    print("|---:|---:|" + "---:|" * (len(VARIANTS) + 4))
    checks, floor_pass, bounded_pass, pooled = True, [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        for seed in a.seeds:
            cache = a.cache / f"seed{seed}" if a.cache else Path(tmp) / f"seed{seed}"
            cache.mkdir(parents=True, exist_ok=True)
            setup = _setup(seed, cache)
            cells = []
            for v in VARIANTS:
                d, ok = paired(setup, seed, v, a.sets, True)
                checks = checks and ok
                if v == "no advice, labels never trusted":
                    checks = checks and bool(np.all(d == 0))
                if v == "first decision only":
                    floor_pass.append(d.mean() >= 0)
                if v == "bounded":
                    bounded_pass.append(d.mean() >= 0)
                cells.append(_fmt(d))
            more, ok = paired(setup, seed, "first decision only", a.more, False)
            checks = checks and ok
            pooled.append(more)
            n0, n0_skip = noise0_price(setup, seed, a.sets)
            print(f"| {seed} | {len(d)} | " + " | ".join(cells) + f" | {_fmt(more)} | {n0:.3f} | {n0_skip:.3f} "
                  f"| {n0_skip / n0:.3f} |", flush=True)
    print(f"\nfirst decision only, {a.more} seed sets per start, every seed pooled: {_fmt(np.concatenate(pooled))}")
    print(f"variants built as described (trace shapes; no advice + labels never trusted = LRTA* run for run): "
          f"{'yes' if checks else 'NO'}")
    print(f"target (bounded >= LRTA*) met at {sum(bounded_pass)} of {len(a.seeds)} seeds; the floor (first "
          f"decision only) would meet it at {sum(floor_pass)} of {len(a.seeds)}")
    return 0 if checks else 1


if __name__ == "__main__":
    sys.exit(main())
