"""``relnav demo``: the main job on the built-in worlds.

1. Hotel *h* (the paper's Fig. 1): ground the navigation RMDP, solve it by
   value iteration and print every optimal action and the optimal traces.
"""
from __future__ import annotations


def run(args) -> int:
    from .loading import read_world
    from .mdp.solve import solve_world
    from .mdp.traces import optimal_traces

    w = read_world("hotel_h")
    sol = solve_world(w)
    print(f"== hotel h (Fig. 1): {sol.mdp.n_states} states, {sol.mdp.n_actions} ground actions, "
          f"value iteration {sol.vi.iterations} sweeps")
    for p, acts in sol.place_optimal().items():
        print(f"  {p} ({w.labels[p]}): V={sol.place_values()[p]:.3f}  optimal: {' | '.join(acts) or '(goal)'}")
    print("== optimal traces (ties branch)")
    for t in optimal_traces(w, sol, seed=args.seed):
        print(f"  from {t.start}: " + " -> ".join(str(s.action) for s in t.steps))
    return 0
