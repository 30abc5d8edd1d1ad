"""``relnav demo``: the main job on the built-in worlds.

1. Hotel *h* (the paper's Fig. 1): ground the navigation RMDP, solve it by
   value iteration, print every optimal action and the optimal traces.
2. Learn a relational decision tree (TILDE-style) from the optimal traces of
   the two E2 training buildings; print the tree and its Prolog program.
3. On the unseen building ``e2_test``, from every non-goal place, run the
   optimal path (full map), the tree-guided robot (unknown map) with the paper's
   §IV-A executor and with the bounded one, and uninformed LRTA*, ``--runs``
   times each (seeded), and print mean ± sd steps next to the paper's figures,
   with Welch's t-test policy (paper executor) vs LRTA*.

``--out FILE`` also saves the learned policy program.
"""
from __future__ import annotations

TRAIN = ("e2_train_1", "e2_train_2")
TEST = "e2_test"
#: Cocora et al. (2006), §IV-C: steps on the unseen building (mean, sd).
PUBLISHED = {"optimal": (3.1, 0.99), "policy": (4.9, 2.18), "lrta": (30.7, 18.25)}
NAMES = {"optimal": "optimal path (full map)", "policy": "learned policy (paper executor)",
         "lrta": "uninformed LRTA* (unknown map)"}


def _hotel(seed: int) -> None:
    from .loading import read_world
    from .mdp.solve import solve_world
    from .mdp.traces import optimal_traces

    w = read_world("hotel_h")
    sol = solve_world(w)
    values = sol.place_values()
    print(f"== 1. hotel h (Fig. 1): {sol.mdp.n_states} states, {sol.mdp.n_actions} ground actions, "
          f"value iteration {sol.vi.iterations} sweeps")
    for p, acts in sol.place_optimal().items():
        print(f"  {p} ({w.labels[p]}): V={values[p]:.3f}  optimal: {' | '.join(acts) or '(goal)'}")
    print("  optimal traces (ties branch):")
    for t in optimal_traces(w, sol, seed=seed):
        print(f"    from {t.start}: " + " -> ".join(str(s.action) for s in t.steps))


def _learn(seed: int):
    from .navigation.treepolicy import learn_policy

    pol = learn_policy(worlds=TRAIN, seed=seed)
    s = pol.learner.summary()
    print(f"\n== 2. policy learned from the optimal traces of {' and '.join(TRAIN)}: "
          f"{pol.learner.dataset_.n} examples, {s['nodes']} nodes ({s['literals']} literals), "
          f"training accuracy {s['training_accuracy']:.3f}, {s['induction_seconds']:.2f} s")
    print()
    print(pol.learner.compact().rstrip())
    print()
    print(pol.learner.program().rstrip())
    return pol


def _navigate(pol, runs: int, seed: int) -> None:
    from .loading import read_world
    from .navigation.runs import compare, select_starts

    w = read_world(TEST)
    starts = select_starts(w, "all")
    data = compare(w, pol, starts, runs=runs, seed=seed, methods=("optimal", "policy", "lrta"),
                   executor="paper")
    bounded = compare(w, pol, starts, runs=runs, seed=seed, methods=("policy",),
                      executor="bounded")["policy"]
    print(f"\n== 3. unseen building {TEST}: {len(w.places)} places, {len(starts)} starts, "
          f"{runs} runs per start (seed {seed}), step limit {data['max_steps']}")
    print(f"  {'method':<32} {'steps mean ± sd':>16} {'reached':>9}   paper")
    for m in ("optimal", "policy", "lrta"):
        r = data[m]
        ms = "-" if r["mean"] is None else f"{r['mean']:.2f} ± {r['sd']:.2f}"
        pm, psd = PUBLISHED[m]
        print(f"  {NAMES[m]:<32} {ms:>16} {r['reached']:>4}/{r['runs']:<4}   {pm} ± {psd}")
    bs = "-" if bounded["mean"] is None else f"{bounded['mean']:.2f} ± {bounded['sd']:.2f}"
    print(f"  {'  same policy, bounded executor':<32} {bs:>16} {bounded['reached']:>4}/{bounded['runs']:<4}")
    pv = data["policy_vs_lrta"]
    p = "n/a" if pv["p"] is None else f"{pv['p']:.3g}"
    print(f"  policy vs LRTA*: Welch t-test p = {p}; LRTA* needed fewer steps than the policy in "
          f"{pv['lrta_better_runs']} of {pv['paired_runs']} runs")


def run(args) -> int:
    seed = args.seed
    _hotel(seed)
    pol = _learn(seed)
    if getattr(args, "out", None):
        print(f"  saved: {pol.save(args.out)}")
    _navigate(pol, getattr(args, "runs", 10), seed)
    return 0
