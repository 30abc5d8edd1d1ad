"""Benchmark: grounding and value iteration (issue 2).

1. Generated buildings of 10^3, 10^4, 10^5 places: seconds to ground the
   navigation RMDP in Prolog (world load + fixpoint + bulk transfer) and to
   solve it by value iteration.
2. A synthetic MDP of 10^6 states x 4 actions x 3 successors: seconds per
   Bellman sweep of relnav's value iteration next to a bare scipy CSR mat-vec
   loop doing the same sweep in the same process, and next to pymdptoolbox's
   ValueIteration where it runs (it takes one dense-indexed matrix per action
   and checks its input in time that grows quickly with the state count).

Run:  .venv/bin/python bench/bench_mdp.py [--quick]
"""
from __future__ import annotations

import argparse
import statistics
import time

import numpy as np
import scipy.sparse as sp


def bench_buildings(sizes):
    from relnav.buildings.generator import generate_building
    from relnav.mdp.grounding import ground
    from relnav.mdp.solve import solve_mdp

    print("\n== generated buildings: ground (Prolog) + value iteration (numpy)")
    print(f"{'places':>8} {'states':>8} {'transitions':>12} {'ground s':>9} {'solve s':>8} "
          f"{'sweeps':>6} {'total s':>8}")
    for n in sizes:
        w = generate_building(n, seed=1)
        t0 = time.perf_counter()
        mdp = ground(w)
        t1 = time.perf_counter()
        sol = solve_mdp(mdp)
        t2 = time.perf_counter()
        print(f"{n:>8} {mdp.n_states:>8} {len(mdp.src):>12} {t1 - t0:>9.2f} {t2 - t1:>8.2f} "
              f"{sol.vi.iterations:>6} {t2 - t0:>8.2f}")


def synthetic(n_states, n_actions=4, n_succ=3, seed=0):
    rng = np.random.default_rng(seed)
    src = np.repeat(np.arange(n_states), n_actions * n_succ)
    act = np.tile(np.repeat(np.arange(n_actions), n_succ), n_states)
    dst = rng.integers(0, n_states, size=len(src))
    prob = rng.random(len(src)).reshape(-1, n_succ)
    prob /= prob.sum(axis=1, keepdims=True)
    reward = (rng.random(len(src)) < 0.01).astype(float)
    return src, act, dst, prob.ravel(), reward


def bench_sweeps(n_states, sweeps, with_mdptoolbox_up_to, rounds=5):
    from relnav.mdp.value_iteration import _vi_core, compile_pairs

    print(f"\n== synthetic MDP: {n_states:,} states x 4 actions x 3 successors")
    src, act, dst, prob, reward = synthetic(n_states)
    t = time.perf_counter()
    model = compile_pairs(n_states, src, act, dst, prob, reward)
    print(f"compile (pairs, CSR): {time.perf_counter() - t:.2f} s")
    # relnav (a fixed number of sweeps: tol=-1 never stops early) and the same sweep written
    # directly with scipy, in interleaved rounds so that load from other processes hits both
    # alike; the ratio is taken per round, medians over the rounds
    P, R, idx = model.P, model.R, model.starts[:-1][model.has_action]

    def bare(k):
        V = np.zeros(n_states)
        for _ in range(k):
            Q = R + 0.9 * (P @ V)
            V = np.maximum.reduceat(Q, idx)

    _vi_core(model, 0.9, -1.0, 1, None)
    bare(1)
    ours, theirs = [], []
    for _ in range(rounds):
        t = time.perf_counter()
        _vi_core(model, 0.9, -1.0, sweeps, None)
        ours.append((time.perf_counter() - t) / sweeps)
        t = time.perf_counter()
        bare(sweeps)
        theirs.append((time.perf_counter() - t) / sweeps)
    ratios = [a / b for a, b in zip(ours, theirs)]
    relnav_s = statistics.median(ours)
    print(f"relnav value_iteration: {relnav_s * 1e3:8.1f} ms/sweep")
    print(f"bare scipy CSR loop:    {statistics.median(theirs) * 1e3:8.1f} ms/sweep   ratio relnav/bare = "
          f"{statistics.median(ratios):.2f} (median of {rounds} interleaved rounds, range "
          f"{min(ratios):.2f}-{max(ratios):.2f}; target <= 1.2)")
    try:
        import mdptoolbox.mdp as mdpt
    except ImportError:
        print("pymdptoolbox: not installed (pip install -e '.[bench]')")
        return
    for n in [10 ** k for k in range(2, 8) if 10 ** k <= with_mdptoolbox_up_to]:
        s2, a2, d2, p2, r2 = synthetic(n)
        Ps = [sp.csr_matrix((p2[a2 == a], (s2[a2 == a], d2[a2 == a])), shape=(n, n)) for a in range(4)]
        Rs = np.stack([np.bincount(s2[a2 == a], weights=(p2 * r2)[a2 == a], minlength=n)
                       for a in range(4)], axis=1)
        t = time.perf_counter()
        try:
            vi = mdpt.ValueIteration(Ps, Rs, 0.9, epsilon=1e-300, max_iter=sweeps)
        except MemoryError as exc:
            print(f"pymdptoolbox n={n:>9,}: unusable: its input check needs an n x n dense "
                  f"array ({str(exc).split('for an array')[0].strip()})")
            break
        setup = time.perf_counter() - t
        t = time.perf_counter()
        vi.run()
        per = (time.perf_counter() - t) / max(vi.iter, 1)
        m = compile_pairs(n, s2, a2, d2, p2, r2)
        t = time.perf_counter()
        _vi_core(m, 0.9, -1.0, sweeps, None)
        ours = (time.perf_counter() - t) / sweeps
        print(f"pymdptoolbox n={n:>9,}: set-up+checks {setup:7.2f} s, {per * 1e3:8.2f} ms/sweep "
              f"(relnav {ours * 1e3:7.2f} ms/sweep)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="smaller sizes (seconds, not minutes)")
    args = ap.parse_args()
    if args.quick:
        bench_buildings([10 ** 3, 10 ** 4])
        bench_sweeps(10 ** 5, 5, 10 ** 4)
    else:
        bench_buildings([10 ** 3, 10 ** 4, 10 ** 5])
        bench_sweeps(10 ** 6, 10, 10 ** 5)


if __name__ == "__main__":
    main()
