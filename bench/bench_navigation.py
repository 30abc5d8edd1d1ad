"""Benchmark: steps / optimal steps of a policy-guided search and of uninformed LRTA*
on generated buildings of 10^2, 10^3, 10^4 places.

    python bench/bench_navigation.py                       # LabelPreferencePolicy
    python bench/bench_navigation.py --policy pkg.mod:make_policy --sizes 100 1000

``--policy`` names a zero-argument callable (or class) returning an object with
``alternatives(view)`` (the :class:`relnav.navigation.Policy` protocol); the
learned tree policy adapter plugs in here.  Starts are drawn uniformly among
the places that are not goals; each run is capped at ``10 * places`` steps.
Prints one Markdown table row per size and method.
"""
from __future__ import annotations

import argparse
import importlib
import time

import numpy as np

from relnav.buildings.generator import generate_building
from relnav.navigation import LabelPreferencePolicy, lrta_star, navigate, optimal_steps


def load_policy(spec: str | None):
    if not spec:
        return LabelPreferencePolicy
    mod, _, attr = spec.partition(":")
    return getattr(importlib.import_module(mod), attr)


def bench(policy_factory, sizes=(100, 1000, 10000), buildings=3, starts=5, seed=0, noise=0.0):
    rows = []
    ss = np.random.SeedSequence(seed)
    for n in sizes:
        stats = {"policy": [], "lrta*": []}
        times = {"policy": 0.0, "lrta*": 0.0}
        reached = {"policy": 0, "lrta*": 0}
        for b, child in enumerate(ss.spawn(buildings)):
            rng = np.random.default_rng(child)
            w = generate_building(n, seed=int(rng.integers(2 ** 31)))
            dist = optimal_steps(w)
            cands = [p for p in w.places if dist.get(p, 0) > 0]
            for s in rng.choice(len(cands), size=min(starts, len(cands)), replace=False):
                start = cands[int(s)]
                rs = int(rng.integers(2 ** 31))
                for name, run in (("policy", lambda: navigate(w, policy_factory(), start, seed=rs, noise=noise)),
                                  ("lrta*", lambda: lrta_star(w, start, seed=rs))):
                    t = time.perf_counter()
                    res = run()
                    times[name] += time.perf_counter() - t
                    reached[name] += res.reached
                    stats[name].append(res.steps / dist[start])
        for name in stats:
            r = np.array(stats[name])
            rows.append((n, name, len(r), float(r.mean()), float(r.std()), float(np.median(r)),
                         reached[name] / len(r), times[name] / len(r)))
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--policy", help="module:callable returning a Policy (default LabelPreferencePolicy)")
    ap.add_argument("--sizes", type=int, nargs="+", default=[100, 1000, 10000])
    ap.add_argument("--buildings", type=int, default=3)
    ap.add_argument("--starts", type=int, default=5)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--noise", type=float, default=0.0)
    a = ap.parse_args(argv)
    rows = bench(load_policy(a.policy), a.sizes, a.buildings, a.starts, a.seed, a.noise)
    print("| places | method | runs | steps/optimal mean | std | median | reached | s/run |")
    print("|---:|---|---:|---:|---:|---:|---:|---:|")
    for n, name, k, m, sd, med, rr, t in rows:
        print(f"| {n} | {name} | {k} | {m:.2f} | {sd:.2f} | {med:.2f} | {rr:.0%} | {t:.3f} |")


if __name__ == "__main__":
    main()
