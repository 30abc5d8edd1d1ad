"""E2: navigating an unseen building (Cocora et al. 2006, §IV-C).

Protocol (everything seeded from ``seed``):

1. learn a navigation policy (relational decision tree) from the optimal traces of
   the two built-in training buildings ``e2_train_1`` and ``e2_train_2``;
2. on the unseen building ``e2_test``, from every non-goal place as start and
   ``runs`` runs per start (the paper: a few random starts): the optimal path
   (full map, once per start), the policy-guided executor (unknown map),
   uninformed LRTA* with maximal lookahead and a random walk, all with the step
   limit ``10 x places``;
3. mean ± sd of the steps of the runs that reached the goal, Welch's two-sample
   t-test policy vs LRTA*, the number of (start, run) pairs in which LRTA*
   needed fewer steps than the policy, and the policy's overhead over optimal.

Run ``k`` of a method from start ``p`` uses exactly the seed of
``relnav compare`` (:func:`relnav.navigation.runs.run_seed`), so
``relnav compare e2_test --policy OUT/e2_policy.pl --runs 10 --seed S``
prints the same numbers.

Outputs in ``out_dir``: ``e2.md``, ``e2.json``, ``e2.png``, ``e2_policy.pl``.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .common import (Timer, fmt_ms, learn_policy, load_policy, md_table, mean_sd, policy_ref,
                     policy_text, pool_map, pyplot, save_figure, welch, write_json, write_text)

PUBLISHED = {"optimal": (3.1, 0.99), "policy": (4.9, 2.18), "policy_bounded": (None, None),
             "lrta": (30.7, 18.25), "random": (None, None)}
NAMES = {"optimal": "optimal", "policy": "learned policy", "policy_bounded": "policy, bounded executor",
         "lrta": "uninformed LRTA*", "random": "random walk"}
#: ``policy`` runs the paper's executor (§IV-A); ``policy_bounded`` the same policy, starts and
#: seeds with the bounded executor (:func:`relnav.navigation.navigate_bounded`).
METHODS = ("optimal", "policy", "policy_bounded", "lrta", "random")
COMPARE_METHODS = ("optimal", "policy", "lrta", "random")

DEFAULT = {"train": ("e2_train_1", "e2_train_2"), "test": "e2_test", "runs": 10, "max_per_start": 16,
           "robot": True}
QUICK = {**DEFAULT, "runs": 2, "robot": False}
ROBOT_METHODS = ("optimal", "policy", "lrta")


def _runs_task(task: tuple) -> list[tuple[str, str, int, int, bool]]:
    """Worker: all runs of ``methods`` from ``starts``; rows (method, start, k, steps, reached)."""
    from relnav.loading import read_world
    from relnav.navigation import navigate_bounded
    from relnav.navigation.runs import run_method, run_seed
    from relnav.navigation.executor import default_max_steps

    world_name, pref, starts, runs, seed = task
    world = read_world(world_name)
    policy = load_policy(pref)
    limit = default_max_steps(world)
    rows = []
    for s in starts:
        for m in METHODS:
            for k in range(1 if m == "optimal" else runs):
                if m == "policy_bounded":  # the policy's seed: paired with the paper executor's run
                    r = navigate_bounded(world, policy, s, seed=run_seed(seed, k, "policy", s), max_steps=limit)
                else:
                    r = run_method(world, m, s, policy=policy, seed=run_seed(seed, k, m, s), max_steps=limit,
                                   executor="paper")
                rows.append((m, s, k, int(r.steps), bool(r.reached)))
    return rows


def _robot_task(task: tuple) -> list[tuple[str, str, int, float, float, bool]]:
    """Worker: one run per start and method on the simulated pyrobosim robot (run index 0, the
    seed of the topological run 0); rows (method, start, steps, metres, seconds, reached)."""
    from relnav.loading import read_world
    from relnav.navigation.runs import run_seed
    from relnav.sim.robot import drive

    world_name, pref, starts, seed = task
    world = read_world(world_name)
    policy = load_policy(pref)
    rows = []
    for s in starts:
        for m in ROBOT_METHODS:
            r = drive(world, policy, s, method=m, seed=run_seed(seed, 0, m, s), backend="pyrobosim")
            rows.append((m, s, r.steps, r.distance_m, r.time_s, r.reached))
    return rows


def robot_rows(world_name: str, pref, starts: list[str], seed: int, jobs: int = 1) -> list[tuple]:
    """The simulated-robot runs of E2: rows (method, start, steps, metres, seconds, reached), one
    per start and method of :data:`ROBOT_METHODS`, in the order of ``starts`` and then of the
    methods, whatever ``jobs`` or scheduler ran them (the order fixes the float sums of the means)."""
    parts = pool_map(_robot_task, [(world_name, pref, c, seed) for c in _chunks(starts, jobs)], jobs=jobs,
                     desc="e2 simulated robot")
    where = {s: i for i, s in enumerate(starts)}
    return sorted((tuple(r) for part in parts for r in part),
                  key=lambda r: (where[r[1]], ROBOT_METHODS.index(r[0])))


def _chunks(starts: list[str], jobs: int) -> list[list[str]]:
    """``starts`` dealt round-robin into ``jobs`` tasks (at most one per start)."""
    return [starts[i::max(1, jobs)] for i in range(max(1, min(jobs, len(starts))))]


def run(out_dir: Path, seed: int = 0, jobs: int = 1, *, quick: bool = False,
        config: dict | None = None) -> dict:
    """Run E2 and write its results into ``out_dir`` (see the module docstring)."""
    from relnav.loading import read_world
    from relnav.navigation.executor import default_max_steps

    cfg = {**(QUICK if quick else DEFAULT), **(config or {})}
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    test = read_world(cfg["test"])
    with Timer() as t_learn:
        policy, info = learn_policy([read_world(w) for w in cfg["train"]],
                                    max_per_start=cfg["max_per_start"], seed=seed)
    pref = policy_ref(policy, out_dir / "e2_policy.pl")
    tree = _tree_text(policy)
    starts = [p for p in test.places if p not in set(test.goals())]
    chunks = _chunks(starts, jobs)
    with Timer() as t_runs:
        parts = pool_map(_runs_task, [(cfg["test"], pref, c, cfg["runs"], seed) for c in chunks],
                         jobs=jobs, desc="e2 runs")
    rows = sorted((r for part in parts for r in part), key=lambda r: (METHODS.index(r[0]), r[1], r[2]))
    res = _analyse(rows, starts, default_max_steps(test))
    robot = None
    if cfg["robot"]:
        from relnav.sim.robot import pyrobosim_available

        if pyrobosim_available():
            with Timer() as t_robot:
                rrows = robot_rows(cfg["test"], pref, starts, seed, jobs=jobs)
            robot = _robot_summary(rrows, t_robot.seconds, rows)
    data = {"experiment": "e2", "seed": seed, "config": {**cfg, "train": list(cfg["train"])},
            "policy_kind": info["kind"], "starts": starts,
            "methods": res["methods"], "policy_vs_lrta": res["policy_vs_lrta"],
            "policy_overhead": res["policy_overhead"], "published": {k: list(v) for k, v in PUBLISHED.items()},
            "runs": [list(r) for r in rows], "robot": robot,
            "timing": {"learn_seconds": round(t_learn.seconds, 2), "runs_seconds": round(t_runs.seconds, 2),
                       "robot_seconds": None if robot is None else robot.pop("seconds")}}
    write_json(out_dir / "e2.json", data)
    _plot(res, out_dir / "e2.png")
    write_text(out_dir / "e2.md", _markdown(data, tree, test, cfg))
    m = res["methods"]
    head = (f"optimal {fmt_ms(m['optimal']['mean'], m['optimal']['sd'])}, policy "
            f"{fmt_ms(m['policy']['mean'], m['policy']['sd'])}, LRTA* {fmt_ms(m['lrta']['mean'], m['lrta']['sd'])} "
            f"steps (paper 3.1 ± 0.99, 4.9 ± 2.18, 30.7 ± 18.25); Welch p = "
            f"{_p(res['policy_vs_lrta']['p'])}; LRTA* better in {res['policy_vs_lrta']['lrta_better_runs']} runs; "
            f"bounded executor {fmt_ms(m['policy_bounded']['mean'], m['policy_bounded']['sd'])}")
    return {"headline": head, **{k: data[k] for k in ("methods", "policy_vs_lrta", "policy_overhead")}}


def demo(seed: int = 0, runs: int = 10) -> str:
    """The E2 comparison in one process, as text for ``make demo``: learn the policy from the
    training buildings, print its tree, then optimal / policy / LRTA* / random from every
    non-goal place of the unseen building (the seeds of ``relnav compare``), next to the
    paper's figures."""
    from relnav.loading import read_world
    from relnav.navigation.runs import compare

    cfg = DEFAULT
    test = read_world(cfg["test"])
    policy, info = learn_policy([read_world(w) for w in cfg["train"]],
                                max_per_start=cfg["max_per_start"], seed=seed)
    starts = [p for p in test.places if p not in set(test.goals())]
    data = compare(test, policy, starts, runs=runs, seed=seed, executor="paper")
    rows = []
    for k in COMPARE_METHODS:
        pub = PUBLISHED[k]
        rows.append((NAMES[k], "-" if pub[0] is None else f"{pub[0]} ± {pub[1]}",
                     fmt_ms(data[k]["mean"], data[k]["sd"]), f"{data[k]['reached']}/{data[k]['runs']}"))
    pv = data["policy_vs_lrta"]
    lines = [f"Navigation policy learned ({info['kind']}) from the optimal traces of "
             f"{', '.join(cfg['train'])}:", "", (_tree_text(policy) or "").rstrip(), "",
             f"Unseen building {cfg['test']} ({len(test.labels)} places): every non-goal place as start "
             f"x {runs} seeded runs, steps to the entrance hall (mean ± sd):", "",
             md_table(("method", "published (Cocora et al. 2006)", "measured", "reached/runs"), rows), "",
             f"Policy vs LRTA*: Welch t-test p = {_p(pv['p'])}; LRTA* needed fewer steps than the policy "
             f"in {pv['lrta_better_runs']} of {pv['paired_runs']} paired runs.",
             f"Same numbers: relnav compare {cfg['test']} --policy POLICY.pl --runs {runs} "
             f"--seed {seed} (POLICY.pl from relnav learn {' '.join(cfg['train'])} --out POLICY.pl)."]
    return "\n".join(lines) + "\n"


def _robot_summary(rows, seconds: float, topo) -> dict:
    """Metric means per method; ``same_steps``: every robot run entered exactly as many places as
    the topological run 0 from the same start (same seed, so the same decisions)."""
    steps0 = {(m, s): st for m, s, k, st, ok in topo if k == 0}
    out: dict = {"seconds": round(seconds, 2), "runs": [list(r) for r in rows],
                 "same_steps": all(steps0[(r[0], r[1])] == r[2] for r in rows)}
    for m in ROBOT_METHODS:
        mine = [r for r in rows if r[0] == m and r[5]]
        dm, ds = mean_sd([r[3] for r in mine])
        tm, ts = mean_sd([r[4] for r in mine])
        out[m] = {"metres_mean": dm, "metres_sd": ds, "seconds_mean": tm, "seconds_sd": ts,
                  "reached": len(mine), "runs": sum(1 for r in rows if r[0] == m)}
    return out


def _tree_text(policy) -> str | None:
    lr = getattr(policy, "learner", None)
    if lr is not None and callable(getattr(lr, "compact", None)):
        try:
            return lr.compact()
        except Exception:  # pragma: no cover - best effort
            pass
    return policy_text(policy) or repr(policy)


def _p(p) -> str:
    return "n/a" if p is None else f"{p:.2g}"


def _robot_md(data) -> list[str]:
    rb = data.get("robot")
    if not rb:
        return []
    rows = [(NAMES[m], fmt_ms(rb[m]["metres_mean"], rb[m]["metres_sd"], 1),
             fmt_ms(rb[m]["seconds_mean"], rb[m]["seconds_sd"], 1), f"{rb[m]['reached']}/{rb[m]['runs']}")
            for m in ROBOT_METHODS]
    ratio = (rb["lrta"]["metres_mean"] / rb["policy"]["metres_mean"]
             if rb["policy"]["metres_mean"] and rb["lrta"]["metres_mean"] else None)
    return ["## On the simulated robot (pyrobosim)", "",
            "Run 0 of every start again, driven by a pyrobosim robot (`relnav drive`): rooms and door "
            "passages from the building's rectangles, A* on a 0.2 m occupancy grid, 1 m/s. The paper "
            "drove a real Pioneer robot with CARMEN in the office of its Fig. 3 and reports no metric "
            "figures.", "",
            md_table(("method", "metres driven", "simulated seconds", "reached/runs"), rows), "",
            "Every robot run entered exactly the places of the topological run with the same seed: "
            + ("yes." if rb["same_steps"] else "**no** (a bug: see e2.json)"), "",
            "" if ratio is None else f"LRTA* drives {ratio:.1f}× the policy's distance.", ""]


def _compare_txt(measured, published, what: str, why: str) -> str:
    """A sentence putting a measured mean next to the published one."""
    if measured is None:
        return f"{what}: no run reached the goal."
    rel = measured / published
    if 0.85 <= rel <= 1.15:
        return f"{what}: {measured:.2f} steps, close to the paper's {published}."
    word = "fewer" if rel < 1 else "more"
    return f"{what}: {measured:.2f} steps, {word} than the paper's {published} ({rel:.2f}×) — {why}."


def _ratio_txt(m) -> str:
    lr, po = m["lrta"]["mean"], m["policy"]["mean"]
    if lr is None or po is None:
        return ""
    return (f"LRTA* needs {lr / po:.1f}× the policy's steps (paper: "
            f"{PUBLISHED['lrta'][0] / PUBLISHED['policy'][0]:.1f}×).")


def _analyse(rows, starts, limit) -> dict:
    methods = {}
    cell = {m: {} for m in METHODS}
    for m, s, k, steps, ok in rows:
        cell[m][(s, k)] = steps if ok else None
    for m in METHODS:
        ok = [v for v in cell[m].values() if v is not None]
        mean, sd = mean_sd(ok)
        per_start = {}
        for s in starts:
            vals = [v for (ss, _), v in cell[m].items() if ss == s and v is not None]
            per_start[s] = float(np.mean(vals)) if vals else None
        methods[m] = {"mean": mean, "sd": sd, "reached": len(ok), "runs": len(cell[m]),
                      "per_start": per_start}
    pol, lrta, opt = cell["policy"], cell["lrta"], cell["optimal"]
    t = welch([v for v in pol.values() if v is not None], [v for v in lrta.values() if v is not None])
    won = sorted(key for key, v in pol.items()
                 if (limit + 1 if lrta.get(key) is None else lrta[key]) < (limit + 1 if v is None else v))
    better = len(won)
    over = [v - opt[(s, 0)] for (s, k), v in pol.items() if v is not None and opt.get((s, 0)) is not None]
    om, osd = mean_sd(over)
    ratio = [v / opt[(s, 0)] for (s, k), v in pol.items()
             if v is not None and opt.get((s, 0))]
    return {"methods": methods,
            "policy_vs_lrta": {**t, "lrta_better_runs": better, "paired_runs": len(pol),
                               "lrta_better_at": [[s, k, pol[(s, k)], lrta[(s, k)]] for s, k in won]},
            "policy_overhead": {"extra_steps_mean": om, "extra_steps_sd": osd,
                                "ratio_mean": float(np.mean(ratio)) if ratio else None}}


def _plot(res, path: Path) -> None:
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7.6, 3.6))
    x = np.arange(len(METHODS))
    w = 0.38
    pm = [PUBLISHED[m][0] or 0 for m in METHODS]
    ps = [PUBLISHED[m][1] or 0 for m in METHODS]
    mm = [res["methods"][m]["mean"] or 0 for m in METHODS]
    ms = [res["methods"][m]["sd"] or 0 for m in METHODS]
    ax.bar(x - w / 2, pm, w, yerr=ps, capsize=3, label="published (Cocora et al. 2006)", color="#bbbbbb")
    ax.bar(x + w / 2, mm, w, yerr=ms, capsize=3, label="measured (relnav)", color="#3b6ea8")
    for i, m in enumerate(METHODS):
        if PUBLISHED[m][0] is None:
            ax.text(x[i] - w / 2, 1, "n/a", ha="center", fontsize=8)
    ax.set_xticks(x, [NAMES[m] for m in METHODS])
    ax.set_ylabel("steps to the exit (mean ± sd)")
    ax.set_title("E2: unseen building, random starts")
    ax.legend(fontsize=8)
    save_figure(fig, path)


def _markdown(data, tree, test, cfg) -> str:
    m = data["methods"]
    pv = data["policy_vs_lrta"]
    ov = data["policy_overhead"]
    rows = []
    for k in METHODS:
        pub = PUBLISHED[k]
        rows.append((NAMES[k], "-" if pub[0] is None else f"{pub[0]} ± {pub[1]}",
                     fmt_ms(m[k]["mean"], m[k]["sd"]), f"{m[k]['reached']}/{m[k]['runs']}"))
    kind = data["policy_kind"]
    t_txt = "n/a" if pv["t"] is None else f"{pv['t']:.2f}"
    r_txt = "-" if ov["ratio_mean"] is None else f"{ov['ratio_mean']:.2f}"
    lines = [
        "# E2 — navigating an unseen building",
        "",
        f"Policy learned from the optimal traces of {', '.join(cfg['train'])}; tested on "
        f"`{cfg['test']}` ({len(test.labels)} places, {len(test.edges)} doors) from all "
        f"{len(data['starts'])} non-goal places × {cfg['runs']} seeded runs (optimal: once per start). "
        f"Step = a place entered; step limit {10 * len(test.labels)}. Seed {data['seed']}.",
        "",
        md_table(("method", "published (steps)", "measured (steps)", "reached/runs"), rows),
        "",
        f"* Policy vs LRTA*: {pv['test']}: t = {t_txt}, "
        f"p = {_p(pv['p'])} (paper: significant at α = 0.05).",
        f"* Runs (same start, same run index) in which LRTA* needed fewer steps than the policy: "
        f"**{pv['lrta_better_runs']} of {pv['paired_runs']}** (paper: none)"
        + (": " + ", ".join(f"{s} run {k} ({a} vs {b})" for s, k, a, b in pv["lrta_better_at"][:8])
           + (" ..." if len(pv["lrta_better_at"]) > 8 else "") + "." if pv["lrta_better_at"] else "."),
        f"* Policy overhead over optimal: {fmt_ms(ov['extra_steps_mean'], ov['extra_steps_sd'])} extra steps "
        f"(paper: 1.8 ± 1.55), mean ratio {r_txt} × optimal.",
        f"* The bounded executor (relnav's default, `--executor bounded`) with the same policy, starts and "
        f"seeds: {fmt_ms(m['policy_bounded']['mean'], m['policy_bounded']['sd'])} steps against the paper "
        f"executor's {fmt_ms(m['policy']['mean'], m['policy']['sd'])}"
        + (f" ({m['policy_bounded']['mean'] / m['policy']['mean']:.3f}×)."
           if m['policy_bounded']['mean'] and m['policy']['mean'] else "."),
        "",
        "![E2: published vs measured](e2.png)",
        "",
    ] + _robot_md(data) + [
        "Reproduce: `relnav reproduce e2 --seed " + str(data["seed"]) + "`; the same table for any "
        "building: `relnav compare e2_test --policy results/e2_policy.pl --runs "
        f"{cfg['runs']} --seed {data['seed']}`.",
        "",
        "## The learned tree",
        "",
        "```",
        (tree or "(no text)").rstrip(),
        "```",
        "",
    ]
    if kind != "learned":
        lines += ["**Note:** the tree learner (`relnav.navigation.treepolicy`) was not installed when this "
                  "ran; the 'policy' is the hand-written `LabelPreferencePolicy` placeholder.", ""]
    lines += [
        "## Differences from the paper, honestly",
        "",
        "* **Buildings.** The paper's Fig. 5 maps (outlines of real buildings, annotated by hand) are not "
        "published as data. `e2_train_1`, `e2_train_2` and `e2_test` are hand-made stand-ins of similar "
        "size and kind (a two-storey teaching building, a T-shaped clinic; the test building is a courtyard "
        "ring of corridors). Absolute step counts therefore differ; the comparison between methods is "
        "what carries over.",
        "* **Starts.** The paper used a few random starts (yellow labels in Fig. 5); here every non-goal "
        "place is a start, with several seeded runs each, so the means weigh every place equally and the "
        "standard deviations include the executor's random choices among equally good alternatives.",
        "* **LRTA\\*.** Uninformed LRTA* with maximal lookahead is implemented as greedy mapping (always "
        "travel a shortest known path to the closest unvisited place seen; ties uniform); every place "
        "entered on the way counts as a step, as for the policy. " + _compare_txt(
            m["lrta"]["mean"], PUBLISHED["lrta"][0], "LRTA*", "the test building is smaller than the "
            "paper's, so exploring it takes fewer steps") + " " + _ratio_txt(m),
        "* **Optimal.** Shortest door count to the nearest entrance hall with the full map. "
        + _compare_txt(m["optimal"]["mean"], PUBLISHED["optimal"][0], "The optimal path",
                       "the stand-in buildings differ from the paper's"),
        "* **Policy never worse than LRTA\\*?** " + (
            "Yes, in every paired run." if not pv["lrta_better_runs"] else
            f"Not quite: {pv['lrta_better_runs']} paired runs went the other way. Where the local view "
            "cannot tell the way to the exit (two corridors behind the doors of a corridor, as on the "
            "test building's ring), the policy proposes both and the executor draws one uniformly; when "
            "it draws the long way round while LRTA*'s uniform tie-break among its nearest frontier "
            "places happens to pick the short one, LRTA* wins that run."),
        "",
    ]
    return "\n".join(lines)
