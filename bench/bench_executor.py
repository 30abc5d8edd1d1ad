"""Benchmark: the bounded executor against uninformed LRTA* and the paper's executor (issue 11).

Every figure is a ratio of mean steps measured in this process on the same starts with the
same seeds (steps are deterministic for a seed; nothing here is timed).

1. **Worthless and bad advice, no noise.**  On every built-in world, on generated buildings
   (:func:`relnav.buildings.generate_building`, each corridor mode) and, when
   :mod:`relnav.buildings.families` is installed, on two buildings of every family: mean steps
   of the bounded executor / mean steps of uninformed LRTA* with
   - no advice (a policy proposing nothing) and every neighbour proposed
     (:class:`~relnav.navigation.AllNeighboursPolicy`, E4's "executor without advice"):
     target <= 1.1;
   - uniformly random advice (:class:`~relnav.navigation.RandomAdvicePolicy`): target <= 1.1;
   - adversarial advice (:class:`~relnav.navigation.AdversarialPolicy`: always the neighbours
     farthest from the goal, true door-count distance): target <= 1.5;
   the paper executor's ratio printed beside it.
2. **The same at every E4 noise level** (0, 0.1, ..., 1) in E4's hotels (E3's first five) from
   E4's starts, Strategy 1 and Strategy 0.  LRTA* does not read labels, so its steps do not
   depend on the noise.
3. **Learned policies**: bounded / paper mean steps with the policy of E2 (learned from
   ``e2_train_1``/``e2_train_2``, every start of ``e2_test`` x 10 runs, ``relnav compare``'s
   seeds), with E3's leave-one-out policies (optimal traces of the other hotels; E3's starts and
   seeds) and with the same policies on E4's hotels at noise 0: target <= 1.05 (at most 5%
   worse); the normalised success (l*/l)·r is printed too.

4. **``compare`` on a 2,000-place building** (issue 15): every start, the four methods
   (optimal, the learned E2 policy on the paper executor -- the one ``compare`` had when the
   row was measured --, LRTA*, random walk), one run each,
   timed against the implementations it replaced (:mod:`relnav.navigation.reference`) in the
   same process: the old ones on every ``--every``-th start (their time scaled up), the new ones
   on the same starts and on all of them; the two must give the same ``compare`` result.
   Target: all starts in at most 30 s.

   Profile (cProfile, ``compare`` on 100 starts of a 2,000-place building, before the change):
   LRTA* 7.2 s, random walk 2.4 s, optimal 1.8 s, policy 1.1 s.  LRTA*: 56% of its time in
   perceiving every place entered (a ``LocalView`` and a networkx ``add_edge`` per door for the
   known map), 23% in the breadth-first searches for the nearest unvisited place (re-sorting the
   networkx neighbour views at every expansion).  Optimal: a networkx graph built and a
   Dijkstra run per start.  Random walk: one ``Generator.integers`` call per step (about 10^4
   steps per run).  Policy: 31% rebuilding the adjacency lists and sorting the goal list for
   every run, the rest the executor and the policy's memoised decisions.  Now: optimal is one
   BFS from the goals per world (the tree kept while the world lives); LRTA* runs on integer
   arrays with a bit-array known map (a visited place's doors are all known, so the search needs
   no graph of its own), and builds its trace (a ``Decision`` with a ``LocalView`` per decision,
   half of what was left of its time) only when the trace is read; the random walk computes
   numpy's bounded draws from the raw bit stream in bulk; the executor shares the adjacency and
   goal lists of a world.  Measured (2 cores shared with other work): old 139-245 s, new
   27-56 s for the whole call before the lazy trace, depending on the load.

Every ratio is printed with PASS/FAIL against its target; the exit code is 1 when one fails.

Run:  .venv/bin/python bench/bench_executor.py [--quick] [--only guarantee noise learned compare]
The machine may be shared with other jobs: steps do not depend on its speed; the times of
section 4 do, which is why the old implementation is timed in the same process.
"""
from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np

TARGETS = {"none": 1.1, "all-neighbours": 1.1, "random": 1.1, "adversarial": 1.5}
LEARNED_TARGET = 1.05


class NoAdvice:
    """Proposes nothing."""

    def alternatives(self, view):
        return []


def _advice(kind: str, world, seed: int):
    from relnav.navigation import AdversarialPolicy, AllNeighboursPolicy, RandomAdvicePolicy

    if kind == "none":
        return NoAdvice()
    if kind == "all-neighbours":
        return AllNeighboursPolicy()
    if kind == "random":
        return RandomAdvicePolicy(np.random.SeedSequence([seed, 1]))  # not the run's own stream
    return AdversarialPolicy(world)


def _seed(*key: int) -> int:
    return int(np.random.SeedSequence([k & 0xFFFFFFFF for k in key]).generate_state(1, dtype=np.uint64)[0] >> 1)


def worlds(seed: int, quick: bool) -> list:
    """The benchmark's buildings: built-in worlds, generated buildings, families if present."""
    from relnav.buildings import generate_building
    from relnav.buildings.generator import CORRIDORS
    from relnav.loading import builtin_worlds, read_world

    out = [read_world(n) for n in builtin_worlds()]
    sizes = (40, 150) if quick else (40, 150, 400)
    for n in sizes:
        for mode in CORRIDORS:
            for k in range(1 if quick else 2):
                out.append(generate_building(n, seed=_seed(seed, n, k), corridors=mode,
                                             name=f"generated_{n}_{mode}_{k}"))
    try:
        from relnav.buildings.families import family_names, generate_family
    except ImportError:
        print("(relnav.buildings.families is not installed: no family buildings)")
        return out
    for fam in family_names():
        for k, n in enumerate((20,) if quick else (20, 60)):
            out.append(generate_family(fam, places=n, seed=_seed(seed, 7, k), world_name=f"{fam}_{n}"))
    return out


def _starts(world, n: int, seed: int) -> list[str]:
    from relnav.navigation import optimal_steps

    d = optimal_steps(world)
    cand = [p for p in world.places if d.get(p, 0) > 0]
    if len(cand) <= n:
        return cand
    r = np.random.default_rng(seed)
    return [cand[i] for i in sorted(r.choice(len(cand), size=n, replace=False))]


def _runs(world, starts, runs, seed, fn) -> list[int]:
    return [fn(s, _seed(seed, i, k)).steps for i, s in enumerate(starts) for k in range(runs)]


def guarantee(seed: int, quick: bool) -> list[bool]:
    """Section 1: bounded / LRTA* and paper / LRTA* per world and advice."""
    from relnav.navigation import lrta_star, navigate, navigate_bounded

    print("\n== 1. worthless and bad advice, no noise: mean steps / uninformed LRTA*'s "
          "(same starts, same seeds)")
    print("| world | places | runs | LRTA* steps | advice | bounded / LRTA* | paper / LRTA* | target | |")
    print("|---|---:|---:|---:|---|---:|---:|---:|---|")
    ok = []
    worst = {k: 0.0 for k in TARGETS}
    for w in worlds(seed, quick):
        starts = _starts(w, 8 if quick else 20, _seed(seed, 1))
        runs = 3 if quick else 10
        lr = np.mean(_runs(w, starts, runs, seed, lambda s, sd: lrta_star(w, s, seed=sd)))
        for kind, target in TARGETS.items():
            b = np.mean(_runs(w, starts, runs, seed,
                              lambda s, sd: navigate_bounded(w, _advice(kind, w, sd), s, seed=sd)))
            p = np.mean(_runs(w, starts, runs, seed,
                              lambda s, sd: navigate(w, _advice(kind, w, sd), s, seed=sd)))
            r = b / lr
            worst[kind] = max(worst[kind], r)
            ok.append(r <= target)
            print(f"| {w.name} | {len(w.labels)} | {len(starts) * runs} | {lr:.1f} | {kind} | {r:.2f} "
                  f"| {p / lr:.2f} | {target} | {'PASS' if r <= target else 'FAIL'} |")
    print("worst bounded / LRTA*: " + ", ".join(f"{k} {v:.2f} (target {TARGETS[k]})" for k, v in worst.items()))
    return ok


def noise(seed: int, quick: bool) -> list[bool]:
    """Section 2: the same ratios at every E4 noise level, in E4's hotels from E4's starts."""
    from relnav.experiments import e4
    from relnav.navigation import lrta_star, navigate, navigate_bounded

    cfg, e3cfg = e4.configs(quick)
    hotels, _, starts = e4.setup(seed, cfg, e3cfg)
    hotels = hotels[:len(starts)]
    tasks = [(h, r, s, e4.run_seed(seed, h, r, 99)) for h in range(len(hotels))
             for r, s in enumerate(starts[h])]
    lr = np.mean([lrta_star(hotels[h], s, seed=sd).steps for h, r, s, sd in tasks])
    print(f"\n== 2. every E4 noise level: {len(hotels)} hotels x {cfg['runs']} starts (E4's), "
          f"LRTA* {lr:.2f} steps (does not read labels)")
    print("| noise | strategy | advice | bounded / LRTA* | paper / LRTA* | target | |")
    print("|---:|---:|---|---:|---:|---:|---|")
    ok = []
    for eps in cfg["levels"]:
        for strategy in (1, 0):
            for kind, target in TARGETS.items():
                b = np.mean([navigate_bounded(hotels[h], _advice(kind, hotels[h], sd), s, seed=sd, noise=eps,
                                              strategy=strategy).steps for h, r, s, sd in tasks])
                p = np.mean([navigate(hotels[h], _advice(kind, hotels[h], sd), s, seed=sd, noise=eps,
                                      strategy=strategy).steps for h, r, s, sd in tasks])
                ok.append(b / lr <= target)
                print(f"| {eps:.1f} | {strategy} | {kind} | {b / lr:.2f} | {p / lr:.2f} | {target} "
                      f"| {'PASS' if b / lr <= target else 'FAIL'} |")
    return ok


def _score(opt, steps, reached) -> float:
    return float(np.mean([(o / s if s else 1.0) if ok else 0.0 for o, s, ok in zip(opt, steps, reached)]))


def _row(name, opt, pb, pp) -> bool:
    sb, sp = np.mean([r.steps for r in pb]), np.mean([r.steps for r in pp])
    nb = _score(opt, [r.steps for r in pb], [r.reached for r in pb])
    np_ = _score(opt, [r.steps for r in pp], [r.reached for r in pp])
    r = sb / sp
    print(f"| {name} | {len(pb)} | {sp:.2f} | {sb:.2f} | {r:.3f} | {np_:.3f} | {nb:.3f} | {LEARNED_TARGET} "
          f"| {'PASS' if r <= LEARNED_TARGET else 'FAIL'} |")
    return r <= LEARNED_TARGET


def learned(seed: int, quick: bool) -> list[bool]:
    """Section 3: bounded / paper with the learned policies of E2, E3 and E4 (noise 0)."""
    from relnav.experiments import e2, e3, e4
    from relnav.experiments.common import learn_policy
    from relnav.loading import read_world
    from relnav.navigation import navigate, navigate_bounded, optimal_steps
    from relnav.navigation.runs import run_seed

    print("\n== 3. learned policies: bounded / paper mean steps (target <= 1.05), normalised success")
    print("| setting | runs | paper steps | bounded steps | bounded / paper | paper norm. success "
          "| bounded norm. success | target | |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---|")
    ok = []
    test = read_world(e2.DEFAULT["test"])
    pol, _ = learn_policy([read_world(w) for w in e2.DEFAULT["train"]], max_per_start=e2.DEFAULT["max_per_start"],
                          seed=seed)
    dist = optimal_steps(test)
    starts = [p for p in test.places if p not in set(test.goals())]
    runs = 2 if quick else e2.DEFAULT["runs"]
    keys = [(s, k) for s in starts for k in range(runs)]
    pp = [navigate(test, pol, s, seed=run_seed(seed, k, "policy", s)) for s, k in keys]
    pb = [navigate_bounded(test, pol, s, seed=run_seed(seed, k, "policy", s)) for s, k in keys]
    ok.append(_row(f"E2 ({test.name})", [dist[s] for s, _ in keys], pb, pp))

    cfg = e3.QUICK if quick else e3.DEFAULT
    hotels = e3.make_hotels(seed, cfg["n_hotels"], cfg["sizes"], cfg["floors"])
    traces = [e3.demonstrations(h, "optimal", seed, i, cfg)[0] for i, h in enumerate(hotels)]
    opt = [optimal_steps(h) for h in hotels]
    e3_starts = e3.restart_starts(seed, hotels, cfg["restarts"])
    e4cfg, e4_e3cfg = e4.configs(quick)
    e4_starts = e4.setup(seed, e4cfg, e4_e3cfg)[2][:len(hotels)]
    res = {"e3": ([], [], []), "e4": ([], [], [])}
    e4_pols = []
    with tempfile.TemporaryDirectory() as tmp:
        for f, test in enumerate(hotels):
            fp, _ = e4.policy(f, hotels, traces, cfg, Path(tmp))     # E3's leave-one-out policy
            for r, s in enumerate(e3_starts[f]):
                sd = e3.run_seed(seed, f, r, "optimal")
                res["e3"][0].append(opt[f][s])
                res["e3"][1].append(navigate_bounded(test, fp, s, seed=sd))
                res["e3"][2].append(navigate(test, fp, s, seed=sd))
            if f < len(e4_starts):
                e4_pols.append(fp)
                for r, s in enumerate(e4_starts[f]):
                    sd = e4.run_seed(seed, f, r, 0)
                    res["e4"][0].append(opt[f][s])
                    res["e4"][1].append(navigate_bounded(test, fp, s, seed=sd))
                    res["e4"][2].append(navigate(test, fp, s, seed=sd))
    ok.append(_row(f"E3 ({len(hotels)} hotels, leave-one-out)", *res["e3"]))
    ok.append(_row(f"E4 noise 0 ({len(e4_starts)} hotels)", *res["e4"]))
    ok.append(_noise_one(hotels, e4_pols, e4_starts, opt, seed, e4cfg, 2 if quick else 8))
    return ok


def _noise_one(hotels, pols, starts, opt, seed, e4cfg, reps) -> bool:
    """E4's target at the highest noise level: the bounded executor's Strategy 1 scores at least
    LRTA*'s normalised success -- on E4's own runs, and paired (the same seed for both) over
    ``reps`` more seed sets, whose difference has a standard error."""
    from relnav.experiments import e4
    from relnav.navigation import lrta_star, navigate, navigate_bounded

    eps, li = e4cfg["levels"][-1], len(e4cfg["levels"]) - 1

    def sc(h, s, r):
        return (opt[h][s] / r.steps if r.steps else 1.0) if r.reached else 0.0

    tasks = [(h, r, s) for h in range(len(starts)) for r, s in enumerate(starts[h])]
    own_b = np.mean([sc(h, s, navigate_bounded(hotels[h], pols[h], s, seed=e4.run_seed(seed, h, r, li),
                                               noise=eps)) for h, r, s in tasks])
    own_p = np.mean([sc(h, s, navigate(hotels[h], pols[h], s, seed=e4.run_seed(seed, h, r, li),
                                       noise=eps)) for h, r, s in tasks])
    own_l = np.mean([sc(h, s, lrta_star(hotels[h], s, seed=e4.run_seed(seed, h, r, 99))) for h, r, s in tasks])
    own_lp = np.mean([sc(h, s, lrta_star(hotels[h], s, seed=e4.run_seed(seed, h, r, li)))
                      for h, r, s in tasks])
    d, lr, b = [], [], []
    for rep in range(reps):
        for h, r, s in tasks:
            sd = e4.run_seed(seed, h, r, 1000 + rep)
            lr.append(sc(h, s, lrta_star(hotels[h], s, seed=sd)))
            b.append(sc(h, s, navigate_bounded(hotels[h], pols[h], s, seed=sd, noise=eps)))
            d.append(b[-1] - lr[-1])
    se = float(np.std(d, ddof=1) / np.sqrt(len(d)))
    print(f"\nE4 at noise {eps:g}, normalised success: E4's own runs ({len(tasks)}): bounded S1 {own_b:.3f}, "
          f"paper S1 {own_p:.3f}, LRTA* with the same seeds {own_lp:.3f}, LRTA* with E4's reference seeds "
          f"{own_l:.3f} (LRTA*'s own score varies by about +-0.05 between seed sets); paired over {reps} more "
          f"seed sets ({len(d)} runs): bounded S1 "
          f"{np.mean(b):.3f}, LRTA* {np.mean(lr):.3f}, difference {np.mean(d):+.3f} +- {se:.3f} (s.e.) "
          f"-> target bounded >= LRTA*: {'PASS' if np.mean(d) >= 0 else 'FAIL'}"
          f"{' (within 2 s.e.)' if np.mean(d) < 0 and np.mean(d) >= -2 * se else ''}")
    return bool(np.mean(d) >= 0)


def _compare_fn():
    from relnav.navigation.runs import compare

    return compare


class _Old:
    """Within the block, the baselines and the executor are the reference implementations."""

    NAMES = {"lrta_star": "lrta_star", "optimal_path": "optimal_path", "random_walk": "random_walk",
             "navigate": "navigate"}

    def __enter__(self):
        import importlib

        from relnav.navigation import reference

        self.saved = []
        mods = ["relnav.navigation.baselines", "relnav.navigation.executor", "relnav.navigation",
                "relnav.navigation.runs"]
        for name in mods:
            try:
                m = importlib.import_module(name)
            except ImportError:
                continue
            for attr in self.NAMES:
                if hasattr(m, attr):
                    self.saved.append((m, attr, getattr(m, attr)))
                    setattr(m, attr, getattr(reference, attr))
        from relnav.navigation.bounded import EXECUTORS
        from relnav.navigation.runs import BATCH_RUNNERS

        self.paper = EXECUTORS["paper"]
        EXECUTORS["paper"] = reference.navigate
        self.batch = dict(BATCH_RUNNERS)
        BATCH_RUNNERS.clear()   # compare then runs LRTA* and the random walk one run at a time
        return self

    def __exit__(self, *exc):
        from relnav.navigation.bounded import EXECUTORS

        from relnav.navigation.runs import BATCH_RUNNERS

        EXECUTORS["paper"] = self.paper
        BATCH_RUNNERS.update(self.batch)
        for m, attr, v in reversed(self.saved):
            setattr(m, attr, v)


def compare_speed(seed: int, quick: bool, every: int = 10) -> list[bool]:
    """Section 4: ``compare`` on a 2,000-place building, new against old in this process."""
    import functools
    import time

    from relnav.buildings import generate_building
    from relnav.experiments import e2
    from relnav.experiments.common import learn_policy
    from relnav.loading import read_world
    from relnav.navigation.runs import select_starts

    compare = _compare_fn()
    n = 500 if quick else 2000
    w = generate_building(n, seed=seed)
    pol, _ = learn_policy([read_world(x) for x in e2.DEFAULT["train"]], max_per_start=e2.DEFAULT["max_per_start"],
                          seed=seed)
    starts = select_starts(w, "all")
    sub = starts[::every]
    methods = ("optimal", "policy", "lrta", "random")
    compare = functools.partial(compare, executor="paper")  # the executor the old code had
    for s in sub[:5]:  # warm the policy's decision memo and the bridge alike for both
        compare(w, pol, [s], runs=1, seed=seed)
    print(f"\n== 4. compare on a {n}-place building: {len(starts)} starts, methods {', '.join(methods)}, one run "
          f"each; the old implementation on every {every}th start ({len(sub)}), scaled x{len(starts) / len(sub):.1f}")
    print("| method | old s (scaled) | new s (same starts, scaled) | new s (all starts) | speed-up |")
    print("|---|---:|---:|---:|---:|")
    tot_old = tot_new_all = 0.0
    same = True
    for m in methods:
        with _Old():
            t = time.perf_counter()
            old = compare(w, pol, sub, runs=1, seed=seed, methods=(m,))
            t_old = (time.perf_counter() - t) * len(starts) / len(sub)
        t = time.perf_counter()
        new = compare(w, pol, sub, runs=1, seed=seed, methods=(m,))
        t_new = (time.perf_counter() - t) * len(starts) / len(sub)
        same &= old == new
        t = time.perf_counter()
        compare(w, pol, starts, runs=1, seed=seed, methods=(m,))
        t_all = time.perf_counter() - t
        tot_old += t_old
        tot_new_all += t_all
        print(f"| {m} | {t_old:.1f} | {t_new:.1f} | {t_all:.1f} | {t_old / t_new:.1f}x |")
    t = time.perf_counter()
    full = compare(w, pol, starts, runs=1, seed=seed)
    t_full = time.perf_counter() - t
    ok = t_full <= 30.0
    print(f"one compare call, all {len(starts)} starts, four methods: {t_full:.1f} s (old, scaled: {tot_old:.1f} s, "
          f"{tot_old / t_full:.1f}x) -> target <= 30 s: {'PASS' if ok else 'FAIL'}")
    print(f"old and new give the same compare result on the timed starts: {'yes' if same else 'NO'}; "
          f"reached: " + ", ".join(f"{m} {full[m]['reached']}/{full[m]['runs']}" for m in methods))
    return [ok, same]


SECTIONS = {"guarantee": guarantee, "noise": noise, "learned": learned, "compare": compare_speed}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--quick", action="store_true", help="fewer buildings, starts and hotels")
    ap.add_argument("--only", nargs="+", choices=list(SECTIONS), default=list(SECTIONS))
    ap.add_argument("--every", type=int, default=10, help="time the old implementation on every N-th start")
    a = ap.parse_args(argv)
    ok: list[bool] = []
    for name in a.only:
        ok += (compare_speed(a.seed, a.quick, a.every) if name == "compare" else SECTIONS[name](a.seed, a.quick))
    print(f"\n{sum(ok)} of {len(ok)} ratios meet their targets: {'PASS' if all(ok) else 'FAIL'}")
    print("(steps are seeded and deterministic; only the times of section 4 depend on the machine's load)")
    return 0 if all(ok) else 1


if __name__ == "__main__":
    sys.exit(main())
