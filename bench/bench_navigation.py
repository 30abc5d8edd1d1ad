"""Benchmark: the learned navigation policy in unknown buildings (issue 4).

1. **Per-decision latency.**  A relational decision tree is learned (the
   navigation policy of E3: optimal traces of generated hotels of 15-20 areas,
   or ``--train builtin``: the E2 training buildings).  Its decision --
   ``TreePolicy.alternatives(view)``: the local view turned into facts, one
   bridge call that runs the decision list and collects every proposed
   action, the answer decoded -- is timed on the views of every place of a
   generated building, next to a trivial pyswip query round trip
   (``X = 1`` through pyswip's own ``Prolog.query``) and the relnav bridge's
   bare round trip (``engine.once("true")``), all in the same process.
   Target: a decision costs at most 3 x the trivial pyswip round trip.
2. **Steps / optimal steps** of the policy-guided executor, of the same executor with
   the hand-written floor-aware ``LabelPreferencePolicy`` (a reference) and of uninformed
   LRTA* on generated buildings of 10^2, 10^3, 10^4 places (``--buildings``
   buildings x ``--starts`` starts per size, starts uniform among non-goal
   places, step limit 10 x places), for each way of cutting corridors into
   places (``--corridors``, :data:`relnav.buildings.generator.CORRIDORS`):
   whole corridors (the paper's areas), corridors cut at junctions, and 6 m
   segments.  The policy should stay near-optimal as the buildings grow;
   LRTA* does not.
3. Seconds to generate the buildings (the generator's speed target: 10^5
   places in seconds).
4. **``compare`` on a 2,000-place building** (issue 15; ``--only compare``): every start,
   the four methods (optimal, the learned E2 policy on the default bounded executor, LRTA*,
   random walk), one run each.  Baselines in the same process: the same ``compare`` with
   LRTA* and the random walk run one call per run (the code before this change, still
   :func:`relnav.navigation.lrta_star` / :func:`~relnav.navigation.random_walk`), and the
   step-by-step implementations of :mod:`relnav.navigation.reference` on every ``--every``-th
   start (their time scaled up).  Every result must be identical.  CPU time
   (``time.process_time``) and wall time are printed with the load average.  Target: the
   whole call in at most 30 s.

   Profile (cProfile; ``compare`` per method on all 1,999 starts of the 2,000-place
   building, load average 2 on the 2 cores, before the change): optimal 0.05 s, policy
   6.0 s, LRTA* 6.1 s, random walk 4.8 s of CPU.  LRTA* one run at a time: 67% of its time in
   the run loop itself (the breadth-first searches through the visited places for the
   closest frontier places, and following the routes place by place), 11% drawing the ties,
   7% entering places; random walk: one Python step per step, 10^3-10^4 steps per run.
   Now both run every start at once (:func:`~relnav.navigation.baselines.lrta_star_runs`,
   :func:`~relnav.navigation.baselines.random_walk_runs`): a numpy step moves every
   unfinished run by one place, or one layer of its search, on ``(runs, places)`` boolean
   arrays; a route costs one step for its length (it runs through visited places, none a
   goal); the ties are drawn from each run's own stream exactly as before, and the last
   few runs finish one by one.  What is left of LRTA*'s time is the searches' layers (real
   work: up to 10^5 (run, place) cells per step); the policy's time is the bounded executor.

Run:  .venv/bin/python bench/bench_navigation.py [--quick] [--sizes 100 1000 10000]
      .venv/bin/python bench/bench_navigation.py --only compare [--every 10]
The machine may be shared: absolute times are noisy, the ratios are measured in
the same process and are what to compare.
"""
from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from relnav.buildings.generator import CORRIDORS


def learn(train: str, seed: int):
    """The learned TreePolicy and a one-line description of its training set."""
    from relnav.navigation.treepolicy import learn_policy

    t = time.perf_counter()
    if train == "builtin":
        worlds = ["e2_train_1", "e2_train_2"]
        desc = "optimal traces of e2_train_1, e2_train_2"
    else:
        from relnav.experiments.e3 import make_hotels

        worlds = make_hotels(seed, 6)
        desc = "optimal traces of 6 generated hotels (15-20 areas, 1-3 floors)"
    pol = learn_policy(worlds, seed=seed)
    return pol, f"{desc}; learned in {time.perf_counter() - t:.1f} s"


def _batch(fn, items) -> float:
    """Mean seconds per call of ``fn`` over ``items``."""
    t = time.perf_counter()
    for x in items:
        fn(x)
    return (time.perf_counter() - t) / len(items)


def bench_latency(policy, n_places: int = 1000, rounds: int = 7, seed: int = 0) -> dict:
    """Interleaved rounds (pyswip, bridge, policy) over the same views; the ratio is taken per
    round, so load from other processes hits all three alike; medians over the rounds."""
    from relnav.bridge import get_engine
    from relnav.buildings.generator import generate_building
    from relnav.navigation import adjacency, true_view

    w = generate_building(n_places, seed=seed)
    adj = adjacency(w)
    views = [true_view(w, p, adj) for p in w.places]
    engine = get_engine()
    def pyswip_trivial(_):
        engine.pyswip_round_trip()

    def bridge_trivial(_):
        engine.once("true")

    for v in views[:50]:  # warm up: indexes, the fact-text cache
        policy.alternatives(v)
        pyswip_trivial(v)
        bridge_trivial(v)
    # time real decisions: TreePolicy memoises decisions per state (a repeated state costs a
    # dictionary look-up), which would turn every round after the first into memo hits
    memo = getattr(policy, "memo", None)
    if memo is not None:
        policy.memo = None
    t_py, t_br, t_pol = [], [], []
    try:
        for _ in range(rounds):
            t_py.append(_batch(pyswip_trivial, views))
            t_br.append(_batch(bridge_trivial, views))
            t_pol.append(_batch(policy.alternatives, views))
    finally:
        if memo is not None:
            policy.memo = memo
    t_hit = None
    if memo is not None:
        for v in views:
            policy.alternatives(v)
        t_hit = _batch(policy.alternatives, views)
    r_py = [c / a for a, c in zip(t_py, t_pol)]
    r_br = [c / b for b, c in zip(t_br, t_pol)]
    n_alt = [len(policy.alternatives(v)) for v in views]
    return {"views": len(views), "rounds": rounds, "pyswip_s": statistics.median(t_py),
            "bridge_s": statistics.median(t_br), "policy_s": statistics.median(t_pol),
            "ratio_pyswip": statistics.median(r_py), "ratio_pyswip_range": (min(r_py), max(r_py)),
            "ratio_bridge": statistics.median(r_br), "memo_hit_s": t_hit,
            "mean_alternatives": float(np.mean(n_alt)),
            "mean_doors": float(np.mean([len(v.doors) for v in views]))}


def bench_steps(policy, sizes, buildings: int, starts: int, seed: int,
                corridors: str = "segments") -> tuple[list, list]:
    """Steps / optimal of the learned policy, of the hand-written floor-aware
    :class:`~relnav.navigation.LabelPreferencePolicy` (a reference: what local labels plus floors
    can achieve) and of LRTA*, from the same starts with the same seeds."""
    from relnav.buildings.generator import generate_building
    from relnav.navigation import LabelPreferencePolicy, lrta_star, navigate, optimal_steps

    hand = LabelPreferencePolicy()
    rows, gen = [], []
    ss = np.random.SeedSequence(seed)
    for n in sizes:
        stats = {"policy": [], "hand-written": [], "lrta*": []}
        secs = {k: 0.0 for k in stats}
        reached = {k: 0 for k in stats}
        opt = []
        t_gen = 0.0
        for child in ss.spawn(buildings):
            rng = np.random.default_rng(child)
            t = time.perf_counter()
            w = generate_building(n, seed=int(rng.integers(2 ** 31)), corridors=corridors)
            t_gen += time.perf_counter() - t
            dist = optimal_steps(w)
            cands = [p for p in w.places if dist.get(p, 0) > 0]
            for s in rng.choice(len(cands), size=min(starts, len(cands)), replace=False):
                start = cands[int(s)]
                rs = int(rng.integers(2 ** 31))
                opt.append(dist[start])
                for name, run in (("policy", lambda: navigate(w, policy, start, seed=rs)),
                                  ("hand-written", lambda: navigate(w, hand, start, seed=rs)),
                                  ("lrta*", lambda: lrta_star(w, start, seed=rs))):
                    t = time.perf_counter()
                    res = run()
                    secs[name] += time.perf_counter() - t
                    reached[name] += res.reached
                    stats[name].append(res.steps / dist[start])
        gen.append((n, buildings, t_gen / buildings))
        for name in stats:
            r = np.array(stats[name])
            rows.append((n, name, len(r), float(np.mean(opt)), float(r.mean()), float(r.std()),
                         float(np.median(r)), reached[name] / len(r), secs[name] / len(r)))
    return rows, gen


def _timed(fn):
    """``(result, CPU s, wall s)`` of ``fn()``."""
    c, t = time.process_time(), time.perf_counter()
    out = fn()
    return out, time.process_time() - c, time.perf_counter() - t


def bench_compare(seed: int, quick: bool, every: int = 10) -> bool:
    """Section 4: ``compare`` on a 2,000-place building against its baselines (see the module
    docstring); True when the target is met and every result is identical."""
    import os

    from relnav.buildings.generator import generate_building
    from relnav.experiments import e2
    from relnav.experiments.common import learn_policy
    from relnav.loading import read_world
    from relnav.navigation import reference, runs

    n = 500 if quick else 2000
    w = generate_building(n, seed=seed)
    pol, _ = learn_policy([read_world(x) for x in e2.DEFAULT["train"]],
                          max_per_start=e2.DEFAULT["max_per_start"], seed=seed)
    starts = runs.select_starts(w, "all")
    sub = starts[::every]
    methods = ("optimal", "policy", "lrta", "random")
    for s in sub[:5]:       # warm the policy's decision memo and the bridge
        runs.compare(w, pol, [s], runs=1, seed=seed)
    print(f"\n== compare on a {n}-place building: {len(starts)} starts, methods {', '.join(methods)}, "
          f"one run each; load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print("| method | step-by-step reference, CPU s (every %dth start, scaled) | one call per run, CPU s "
          "| now, CPU s | speed-up | identical |" % every)
    print("|---|---:|---:|---:|---:|---|")
    batch = dict(runs.BATCH_RUNNERS)
    same = True
    tot_old = tot_new = 0.0
    for m in methods:
        t_ref = "-"
        if m in batch:
            one = {"lrta": reference.lrta_star, "random": reference.random_walk}[m]
            saved = runs.BATCH_RUNNERS.pop(m)
            real = runs.RUNNERS[m]
            runs.RUNNERS[m] = (lambda world, start, *, seed, max_steps, one=one, **_:
                               one(world, start, seed=seed, max_steps=max_steps))
            try:
                ref, c_ref, _ = _timed(lambda: runs.compare(w, pol, sub, runs=1, seed=seed, methods=(m,)))
                t_ref = f"{c_ref * len(starts) / len(sub):.1f}"
                runs.RUNNERS[m] = real
                old_sub = runs.compare(w, pol, sub, runs=1, seed=seed, methods=(m,))
                old, c_old, _ = _timed(lambda: runs.compare(w, pol, starts, runs=1, seed=seed, methods=(m,)))
            finally:
                runs.RUNNERS[m] = real
                runs.BATCH_RUNNERS[m] = saved
            new_sub = runs.compare(w, pol, sub, runs=1, seed=seed, methods=(m,))
            same &= ref == old_sub == new_sub
        new, c_new, _ = _timed(lambda: runs.compare(w, pol, starts, runs=1, seed=seed, methods=(m,)))
        if m not in batch:
            old, c_old = new, c_new
        ok = old == new
        same &= ok
        tot_old += c_old
        tot_new += c_new
        print(f"| {m} | {t_ref} | {c_old:.2f} | {c_new:.2f} | {c_old / max(c_new, 1e-9):.1f}x "
              f"| {'yes' if ok else 'NO'} |")
    full, c_full, w_full = _timed(lambda: runs.compare(w, pol, starts, runs=1, seed=seed))
    met = c_full <= 30.0 and w_full <= 30.0
    print(f"one compare call, all {len(starts)} starts, four methods: {c_full:.1f} s CPU, {w_full:.1f} s wall "
          f"(load average {os.getloadavg()[0]:.1f}); the methods one by one: {tot_new:.1f} s CPU now, "
          f"{tot_old:.1f} s one call per run ({tot_old / tot_new:.1f}x) -> target <= 30 s: {'PASS' if met else 'FAIL'}")
    print(f"every result identical to the baselines': {'yes' if same else 'NO'}; reached: "
          + ", ".join(f"{m} {full[m]['reached']}/{full[m]['runs']}" for m in methods))
    return met and same


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[100, 1000, 10000])
    ap.add_argument("--buildings", type=int, default=3)
    ap.add_argument("--starts", type=int, default=5)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--train", choices=("generated", "builtin"), default="generated")
    ap.add_argument("--corridors", nargs="+", choices=CORRIDORS,
                    default=["corridors", "junctions", "segments"])
    ap.add_argument("--quick", action="store_true", help="sizes 100 1000, 2 buildings x 3 starts")
    ap.add_argument("--only", nargs="+", choices=("latency", "steps", "compare"),
                    default=["latency", "steps", "compare"])
    ap.add_argument("--every", type=int, default=10,
                    help="compare: time the step-by-step reference on every N-th start")
    a = ap.parse_args(argv)
    if a.quick:
        a.sizes, a.buildings, a.starts = [100, 1000], 2, 3
    if "latency" in a.only or "steps" in a.only:
        bench_policy(a)
    ok = bench_compare(a.seed, a.quick, a.every) if "compare" in a.only else True
    print("\n(machine shared with other jobs: absolute times are noisy; ratios are same-process)")
    raise SystemExit(0 if ok else 1)


def bench_policy(a) -> None:
    """Sections 1-3."""
    policy, desc = learn(a.train, a.seed)
    print(f"policy: {policy!r}, {desc}")

    if "latency" in a.only:
        print_latency(bench_latency(policy, seed=a.seed))
    if "steps" in a.only:
        print_steps(policy, a)


def print_latency(lat: dict) -> None:
    print(f"\n== per-decision latency ({lat['views']} views of a generated 1000-place building; "
          f"mean {lat['mean_doors']:.1f} doors, {lat['mean_alternatives']:.2f} alternatives proposed)")
    print(f"  trivial pyswip query round trip (X = 1): {lat['pyswip_s'] * 1e6:8.1f} µs")
    print(f"  relnav bridge round trip (once(true)):   {lat['bridge_s'] * 1e6:8.1f} µs")
    print(f"  policy decision (alternatives(view)):    {lat['policy_s'] * 1e6:8.1f} µs  (memo off)")
    if lat["memo_hit_s"] is not None:
        print(f"  the same view again (memo hit):          {lat['memo_hit_s'] * 1e6:8.1f} µs")
    verdict = "meets" if lat["ratio_pyswip"] <= 3.0 else "MISSES"
    lo, hi = lat["ratio_pyswip_range"]
    print(f"  ratio policy / pyswip round trip: {lat['ratio_pyswip']:.2f}x (median of {lat['rounds']} "
          f"interleaved rounds, range {lo:.2f}-{hi:.2f}; {verdict} the 3x target); "
          f"policy / bridge round trip: {lat['ratio_bridge']:.2f}x")


def print_steps(policy, a) -> None:
    gen_times = []
    print(f"\n== steps / optimal steps ({a.buildings} buildings x {a.starts} starts per size)")
    print("| corridors | places | method | runs | optimal steps (mean) | steps/optimal mean | sd "
          "| median | reached | s/run |")
    print("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|")
    for mode in a.corridors:
        rows, gen = bench_steps(policy, a.sizes, a.buildings, a.starts, a.seed, corridors=mode)
        gen_times += [(mode, *g) for g in gen]
        for n, name, k, o, m, sd, med, rr, t in rows:
            print(f"| {mode} | {n} | {name} | {k} | {o:.1f} | {m:.2f} | {sd:.2f} | {med:.2f} | {rr:.0%} "
                  f"| {t:.3f} |")
    print("\n== building generator")
    for mode, n, b, t in gen_times:
        print(f"  {n:>6} places ({mode}): {t:.3f} s per building")
    t = time.perf_counter()
    from relnav.buildings.generator import generate_building

    generate_building(10 ** 5, seed=a.seed)
    print(f"  {10 ** 5:>6} places: {time.perf_counter() - t:.3f} s")


if __name__ == "__main__":
    main()
