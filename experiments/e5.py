"""E5: leave-one-family-out -- do learned policies carry over to buildings unlike their training set?

Protocol (everything seeded from ``seed``):

1. For every family of :data:`relnav.buildings.families.FAMILIES`, ``n_train``
   training and ``n_test`` test buildings (:func:`make_buildings`; sizes
   uniform in ``sizes``, one or two floors, ``stair_core`` always two).
2. The optimal traces of every training building (all optimal actions, up to
   ``max_per_start`` traces per start, from every non-goal place).
3. For every family ``F`` (a fold): a policy is learned from the traces of the
   training buildings of all the *other* families and tested on the test
   buildings of ``F`` from ``restarts`` random non-goal starts each (the same
   starts for every method), ``runs`` seeded runs per start:

   * ``optimal`` -- the shortest path with the full map (deterministic: the same
     path in every run);
   * ``policy`` -- the learned policy with the bounded executor (the users'
     default, ``relnav.navigation.EXECUTORS["bounded"]``);
   * ``policy_paper`` -- the learned policy with the paper's §IV-A executor;
   * ``lrta`` -- uninformed LRTA* with maximal lookahead.

   Step limit ``10 x places``; a run that does not reach the goal counts its
   steps at the limit (reported beside).  Run 0 of a start has the seeds
   ``derive_seed(seed, 53, family, building, start, m)`` (``m`` 0 for the policy
   runs, 1 for LRTA*), run ``k > 0`` the same key with ``k`` appended.  With one
   run per start a family's mean rests on 32 runs and the median ratio moves by
   several hundredths between seeds; ten runs per start make it an estimate of
   the executors' expected steps on these starts.
4. Per family: mean and sd of the steps of every method; the targets:
   policy <= LRTA* on every family, policy <= 0.5 x LRTA* on the median
   family, median over families of policy/optimal <= 1.5 (ratios of means).

Outputs in ``out_dir``: ``e5.md``, ``e5.json``, ``e5.png`` (steps per held-out
family and method), ``e5_run.png`` (a typical run: the median family's first
test building) and ``e5_policies/<family>.pl`` (each fold's policy).

:func:`measure` runs the same protocol in this process for a few held-out families and an
executor of the caller's choice and writes nothing: the way to try an executor variant
(``measure(my_executor, seed=1, held_out=["foyer", "entrances"])`` takes a few seconds).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .common import (Timer, derive_seed, learn_policy, md_table, mean_sd, pool_map, pyplot, rng,
                     save_figure, welch, write_json, write_text)

METHODS = ("optimal", "policy", "policy_paper", "lrta")
NAMES = {"optimal": "optimal path", "policy": "policy, bounded executor",
         "policy_paper": "policy, paper executor", "lrta": "uninformed LRTA*"}
COLOURS = {"optimal": "#222222", "policy": "#1f77b4", "policy_paper": "#9ecae1", "lrta": "#bdbdbd"}

DEFAULT = {"n_train": 4, "n_test": 4, "sizes": (16, 30), "restarts": 8, "runs": 10, "max_per_start": 8}
QUICK = {"n_train": 1, "n_test": 1, "sizes": (12, 15), "restarts": 2, "runs": 2, "max_per_start": 4}

# key namespaces of derive_seed
_BUILD, _TRACE, _START, _RUN = 5, 51, 52, 53


def families() -> list[str]:
    from relnav.buildings.families import FAMILIES

    return list(FAMILIES)


def make_buildings(seed: int, cfg: dict) -> dict[str, dict[str, list]]:
    """``{family: {"train": [World], "test": [World]}}`` (seeded; see the module docstring)."""
    from relnav.buildings.families import generate_family
    from relnav.errors import InputError

    out = {}
    for k, fam in enumerate(families()):
        out[fam] = {}
        for part, count in (("train", cfg["n_train"]), ("test", cfg["n_test"])):
            ws = []
            for i in range(count):
                r = rng(seed, _BUILD, k, part == "test", i)
                n = int(r.integers(cfg["sizes"][0], cfg["sizes"][1] + 1))
                floors = 2 if fam == "stair_core" else int(r.integers(1, 3))
                s = derive_seed(seed, _BUILD, k, part == "test", i, 1)
                name = f"{fam}_{part}{i}"
                try:
                    w = generate_family(fam, places=n, floors=floors, seed=s, world_name=name)
                except InputError:
                    w = generate_family(fam, places=n, floors=1, seed=s, world_name=name)
                ws.append(w)
            out[fam][part] = ws
    return out


def non_goal_starts(world) -> list[str]:
    """Non-goal places from which a goal can be reached."""
    from relnav.navigation import optimal_steps

    d = optimal_steps(world)
    return [p for p in world.places if d.get(p, 0) > 0]


def trace_task(task):
    """The optimal traces of one building: ``(world, seed, max_per_start) -> [Trace]``."""
    from relnav.mdp.solve import solve_world
    from relnav.mdp.traces import optimal_traces

    world, seed, max_per_start = task
    return optimal_traces(world, solve_world(world), starts=non_goal_starts(world),
                          max_per_start=max_per_start, seed=seed)


def executor(name: str):
    """The navigation executor ``name`` (``"paper"`` or ``"bounded"``)."""
    import relnav.navigation as nav

    reg = getattr(nav, "EXECUTORS", None) or {"paper": nav.navigate}
    if name not in reg:
        from relnav.errors import InputError

        raise InputError(f"executor {name!r} is not installed (relnav.navigation.EXECUTORS has "
                         f"{', '.join(sorted(reg))})")
    return reg[name]


def run_seed(seed: int, key: tuple, m: int, k: int) -> int:
    """The seed of run ``k`` of method group ``m`` (0 policy, 1 LRTA*) from start ``key``."""
    return derive_seed(seed, _RUN, *key, m) if k == 0 else derive_seed(seed, _RUN, *key, m, k)


def family_rows(fam: str, pol, tests, starts, seed: int, cfg: dict, policy_runs) -> list[tuple]:
    """The run rows ``(method, building, start index, start, steps, reached, k)`` of held-out family
    ``fam``: per test building and start, the optimal path, ``pol`` run by every
    ``(method, executor)`` of ``policy_runs`` and LRTA*, ``cfg["runs"]`` times (the seeds of
    :func:`run_seed`; run ``k`` of every policy method shares one seed)."""
    from relnav.navigation import lrta_star, optimal_path
    from relnav.navigation.executor import default_max_steps

    fi = families().index(fam)
    rows = []
    for b, (w, ss) in enumerate(zip(tests, starts)):
        limit = default_max_steps(w)
        for r, s in enumerate(ss):
            key = (fi, b, r)
            o = optimal_path(w, s)
            for k in range(cfg.get("runs", 1)):
                rows.append(("optimal", b, r, s, o.steps, o.reached, k))
                for m, run in policy_runs:
                    res = run(w, pol, s, seed=run_seed(seed, key, 0, k), max_steps=limit)
                    rows.append((m, b, r, s, int(res.steps), bool(res.reached), k))
                lr_ = lrta_star(w, s, seed=run_seed(seed, key, 1, k), max_steps=limit)
                rows.append(("lrta", b, r, s, int(lr_.steps), bool(lr_.reached), k))
    return rows


def fold_task(task):
    """Learn without family ``fam`` and run every method on its test buildings."""
    from .common import policy_ref

    fam, train, traces, tests, starts, seed, cfg, policy_dir = task
    with Timer() as t:
        pol, info = learn_policy(train, traces=traces)
    tree = None
    lr = getattr(pol, "learner", None)
    if lr is not None and hasattr(lr, "compact"):
        tree = lr.compact()
    ref = policy_ref(pol, Path(policy_dir) / f"{fam}.pl") if policy_dir else None
    rows = family_rows(fam, pol, tests, starts, seed, cfg,
                       (("policy", executor("bounded")), ("policy_paper", executor("paper"))))
    return {"family": fam, "rows": rows, "tree": tree, "policy_file": ref if isinstance(ref, str) else None,
            "policy_kind": info["kind"], "learn_seconds": t.seconds,
            "examples": sum(len(tr.steps) for tr in traces)}


def setup(seed: int, cfg: dict, *, jobs: int = 1, scheduler=None) -> tuple[dict, dict, dict]:
    """Steps 1-2 of the protocol and the starts: ``(buildings, traces, starts)``, where
    ``buildings`` is :func:`make_buildings`'s, ``traces[family]`` the optimal traces of the
    family's training buildings and ``starts[family][b]`` the starts on its test building ``b``."""
    fams = families()
    build = make_buildings(seed, cfg)
    train_list = [(f, i, w) for f in fams for i, w in enumerate(build[f]["train"])]
    tr = pool_map(trace_task, [(w, derive_seed(seed, _TRACE, fams.index(f), i), cfg["max_per_start"])
                               for f, i, w in train_list],
                  jobs=jobs, desc="e5 optimal traces", scheduler=scheduler)
    traces = {f: [] for f in fams}
    for (f, _, _), ts in zip(train_list, tr):
        traces[f].extend(ts)
    starts = {}
    for k, f in enumerate(fams):
        starts[f] = []
        for b, w in enumerate(build[f]["test"]):
            cand = non_goal_starts(w)
            r = rng(seed, _START, k, b)
            starts[f].append([cand[int(r.integers(len(cand)))] for _ in range(cfg["restarts"])])
    return build, traces, starts


def training_set(build: dict, traces: dict, family: str) -> tuple[list, list]:
    """``(worlds, traces)`` of ``family``'s fold: the training buildings of every other family
    and their optimal traces (leave one family out)."""
    others = [g for g in families() if g != family]
    return [w for g in others for w in build[g]["train"]], [x for g in others for x in traces[g]]


def measure(run_policy=None, seed: int = 0, held_out: list[str] | None = None, quick: bool = False, *,
            config: dict | None = None) -> dict:
    """E5's protocol in this process for the ``held_out`` families (default: all), with the fold's
    policy run by ``run_policy`` (an executor with the signature of
    :func:`relnav.navigation.navigate`; default the bounded one): the buildings, traces, starts,
    policies and run seeds of :func:`run` with the same ``seed``, ``quick`` and ``config``, so
    ``policy`` here is :func:`run`'s ``policy`` (or ``policy_paper``) for the executor it ran.
    Writes nothing: it is for measuring an executor variant on a few families.

    Returns ``{"families": {F: {"optimal", "policy", "lrta": mean steps, "policy_over_lrta",
    "policy_over_optimal"}}, "median_policy_over_lrta", "median_policy_over_optimal"}``; the
    medians are over the families measured.
    """
    cfg = {**(QUICK if quick else DEFAULT), **(config or {})}
    fams = families()
    wanted = fams if held_out is None else list(held_out)
    unknown = sorted(set(wanted) - set(fams))
    if unknown:
        from relnav.errors import InputError

        raise InputError(f"unknown building families {', '.join(unknown)} (known: {', '.join(fams)})")
    run_policy = run_policy or executor("bounded")
    build, traces, starts = setup(seed, cfg)
    out = {}
    for f in wanted:
        worlds, tr = training_set(build, traces, f)
        pol, _ = learn_policy(worlds, traces=tr)
        rows = family_rows(f, pol, build[f]["test"], starts[f], seed, cfg, (("policy", run_policy),))
        st = {m: float(np.mean([r[4] for r in rows if r[0] == m])) for m in ("optimal", "policy", "lrta")}
        st["policy_over_lrta"] = _ratio(st["policy"], st["lrta"])
        st["policy_over_optimal"] = _ratio(st["policy"], st["optimal"])
        out[f] = st
    return {"families": out,
            "median_policy_over_lrta": float(np.median([v["policy_over_lrta"] for v in out.values()])),
            "median_policy_over_optimal": float(np.median([v["policy_over_optimal"] for v in out.values()]))}


def run(out_dir: Path, seed: int = 0, jobs: int = 1, quick: bool = False, *,
        config: dict | None = None, scheduler=None) -> dict:
    """Run E5 and write its results into ``out_dir`` (see the module docstring).

    ``scheduler``: a Dask scheduler for the jobs (see :func:`~.common.pool_map`).
    """
    cfg = {**(QUICK if quick else DEFAULT), **(config or {})}
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    pdir = out_dir / "e5_policies"
    pdir.mkdir(exist_ok=True)
    fams = families()
    timing = {}
    with Timer() as t:
        build, traces, starts = setup(seed, cfg, jobs=jobs, scheduler=scheduler)
    timing["traces_seconds"] = round(t.seconds, 2)
    tasks = [(f, *training_set(build, traces, f), build[f]["test"], starts[f], seed, cfg, str(pdir))
             for f in fams]
    with Timer() as t:
        folds = pool_map(fold_task, tasks, jobs=jobs, desc="e5 folds (learn + test)", scheduler=scheduler)
    timing["folds_seconds"] = round(t.seconds, 2)
    timing["learn_seconds_per_fold"] = round(float(np.mean([f["learn_seconds"] for f in folds])), 2)
    res = analyse(folds)
    for f in fams:
        res["families"][f]["hall_room_share"] = {
            "test": _hall_room_share(build[f]["test"]),
            "training": _hall_room_share(training_set(build, traces, f)[0])}
    data = {"experiment": "e5", "seed": seed,
            "config": {k: (list(v) if isinstance(v, tuple) else v) for k, v in cfg.items()},
            "policy_kind": folds[0]["policy_kind"] if folds else None,
            "buildings": {f: {part: [{"name": w.name, "places": len(w.labels), "doors": len(w.edges),
                                      "floors": len({x for fl in w.floors.values() for x in fl}),
                                      "goals": len(w.goals())} for w in build[f][part]]
                              for part in ("train", "test")} for f in fams},
            "starts": starts, **res,
            "examples": {f["family"]: f["examples"] for f in folds},
            "trees": {f["family"]: f["tree"] for f in folds},
            "runs": {f["family"]: [list(r) for r in f["rows"]] for f in folds},
            "timing": timing}
    write_json(out_dir / "e5.json", data)
    _plot(res, out_dir / "e5.png")
    typical = _typical_run(res, build, starts, folds, out_dir / "e5_run.png", seed)
    write_text(out_dir / "e5.md", _markdown(data, cfg, typical))
    tg = res["targets"]
    head = (f"policy (bounded) / LRTA* median {tg['median_policy_over_lrta']['value']:.2f}, "
            f"policy / optimal median {tg['median_policy_over_optimal']['value']:.2f}, "
            f"policy <= LRTA* on {tg['policy_le_lrta_every_family']['families_ok']} of {len(fams)} families "
            f"({'all targets PASS' if all(v['pass'] for v in tg.values()) else 'some targets FAIL'})")
    return {"headline": head, "families": res["families"], "targets": tg}


def analyse(folds: list[dict]) -> dict:
    """Per family and method ``{"mean", "sd", "reached", "runs"}``, ratios and the three targets."""
    fam_stats = {}
    for f in folds:
        per = {m: [] for m in METHODS}
        ok = {m: 0 for m in METHODS}
        for m, b, r, s, steps, reached, *_ in f["rows"]:
            per[m].append(steps)
            ok[m] += bool(reached)
        st = {}
        for m in METHODS:
            mean, sd = mean_sd(per[m])
            st[m] = {"mean": mean, "sd": sd, "reached": ok[m], "runs": len(per[m])}
        st["policy_over_lrta"] = _ratio(st["policy"]["mean"], st["lrta"]["mean"])
        st["policy_over_optimal"] = _ratio(st["policy"]["mean"], st["optimal"]["mean"])
        st["paper_over_lrta"] = _ratio(st["policy_paper"]["mean"], st["lrta"]["mean"])
        st["policy_vs_lrta"] = welch(per["policy"], per["lrta"])
        fam_stats[f["family"]] = st
    pl = [v["policy_over_lrta"] for v in fam_stats.values() if v["policy_over_lrta"] is not None]
    po = [v["policy_over_optimal"] for v in fam_stats.values() if v["policy_over_optimal"] is not None]
    le = [f for f, v in fam_stats.items() if v["policy"]["mean"] is not None and v["lrta"]["mean"] is not None
          and v["policy"]["mean"] <= v["lrta"]["mean"]]
    med_pl = float(np.median(pl)) if pl else None
    med_po = float(np.median(po)) if po else None
    targets = {
        "policy_le_lrta_every_family": {"target": "policy (bounded) mean steps <= LRTA*'s on every held-out family",
                                        "families_ok": len(le), "families": len(fam_stats),
                                        "failing": sorted(set(fam_stats) - set(le)),
                                        "pass": len(le) == len(fam_stats)},
        "median_policy_over_lrta": {"target": "median over families of policy/LRTA* <= 0.5",
                                    "value": med_pl, "pass": med_pl is not None and med_pl <= 0.5},
        "median_policy_over_optimal": {"target": "median over families of policy/optimal <= 1.5",
                                       "value": med_po, "pass": med_po is not None and med_po <= 1.5},
    }
    return {"families": fam_stats, "targets": targets}


def _hall_room_share(worlds) -> float | None:
    """The share of rooms among the places next to an entrance hall (over ``worlds``)."""
    nb = [w.labels[q] for w in worlds for g in w.goals() for q in w.neighbours(g)]
    return (sum(lab == "ro" for lab in nb) / len(nb)) if nb else None


def _ratio(a, b):
    return None if a is None or not b else float(a) / float(b)


def _plot(res, path: Path) -> None:
    plt = pyplot()
    fams = list(res["families"])
    fig, ax = plt.subplots(figsize=(max(6.4, 0.9 * len(fams) + 2), 4.0))
    width = 0.8 / len(METHODS)
    x = np.arange(len(fams))
    for k, m in enumerate(METHODS):
        means = [res["families"][f][m]["mean"] or 0 for f in fams]
        sds = [res["families"][f][m]["sd"] or 0 for f in fams]
        ax.bar(x + (k - (len(METHODS) - 1) / 2) * width, means, width, yerr=sds, capsize=2,
               color=COLOURS[m], label=NAMES[m], error_kw={"elinewidth": 0.7})
    ax.set_xticks(x)
    ax.set_xticklabels(fams, rotation=30, ha="right", fontsize=8)
    ax.set_ylabel("steps to the entrance hall (mean ± sd)")
    ax.set_title("E5: leave-one-family-out (test family on the axis, trained on the others)", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(axis="y", alpha=0.3)
    save_figure(fig, path)


def _typical_run(res, build, starts, folds, path: Path, seed: int) -> dict | None:
    """Draw the median family's first test building with the runs from its first start."""
    from .common import load_policy

    fams = [f for f in res["families"] if res["families"][f]["policy_over_lrta"] is not None]
    fold = {f["family"]: f for f in folds}
    if not fams:
        return None
    fams.sort(key=lambda f: (res["families"][f]["policy_over_lrta"], f))
    fam = fams[len(fams) // 2]
    if not fold[fam]["policy_file"]:
        return None
    from relnav.navigation import lrta_star, optimal_path
    from relnav.navigation.executor import default_max_steps
    from relnav.viz.draw import plot_world

    w = build[fam]["test"][0]
    s = starts[fam][0][0]
    pol = load_policy(fold[fam]["policy_file"])
    key = (families().index(fam), 0, 0)
    limit = default_max_steps(w)
    paths = {"optimal": optimal_path(w, s).path,
             "policy (bounded)": executor("bounded")(w, pol, s, seed=derive_seed(seed, _RUN, *key, 0),
                                                     max_steps=limit).path,
             "policy (paper)": executor("paper")(w, pol, s, seed=derive_seed(seed, _RUN, *key, 0),
                                                 max_steps=limit).path,
             "lrta": lrta_star(w, s, seed=derive_seed(seed, _RUN, *key, 1), max_steps=limit).path}
    plot_world(w, path, paths, title=f"E5, held-out family {fam}: {w.name} from {s}")
    return {"family": fam, "world": w.name, "start": s, "steps": {m: len(p) - 1 for m, p in paths.items()}}


def _fmt(st) -> str:
    return "-" if st["mean"] is None else f"{st['mean']:.1f} ± {st['sd']:.1f}"


def _markdown(data, cfg, typical) -> str:
    fs = data["families"]
    tg = data["targets"]
    rows = []
    for f, st in fs.items():
        p = st["policy_vs_lrta"]["p"]
        rows.append((f, *[_fmt(st[m]) for m in METHODS],
                     ("-" if st["policy_over_lrta"] is None else f"{st['policy_over_lrta']:.2f}")
                     + ("" if p is None else f" (p = {p:.2g})"),
                     "-" if st["policy_over_optimal"] is None else f"{st['policy_over_optimal']:.2f}",
                     " / ".join(f"{st[m]['reached']}" for m in METHODS) + f" of {st['optimal']['runs']}"))
    trow = []
    for k, v in tg.items():
        val = (f"{v['families_ok']} of {v['families']}" + (f" (fails: {', '.join(v['failing'])})" if v["failing"] else "")
               if k == "policy_le_lrta_every_family" else f"{v['value']:.2f}")
        trow.append((v["target"], val, "PASS" if v["pass"] else "FAIL"))
    n_fam = len(fs)
    lines = [
        "# E5 — leave-one-family-out: policies on buildings unlike their training set",
        "",
        f"{n_fam} building families; per family {cfg['n_train']} training and {cfg['n_test']} test buildings "
        f"({cfg['sizes'][0]}–{cfg['sizes'][1]} places, one or two floors). For each held-out family a policy "
        f"is learned from the optimal traces of the training buildings of the other {n_fam - 1} families and "
        f"run on the held-out family's test buildings from {cfg['restarts']} random starts each, "
        f"{cfg.get('runs', 1)} seeded runs per start (the same starts for every method; step limit 10 × "
        f"places, a run that misses the goal counts its steps). "
        f"Seed {data['seed']}.",
        "",
        "![E5: steps per held-out family and method](e5.png)",
        "",
        "Steps (mean ± sd) per held-out family:",
        "",
        md_table(("held-out family", *[NAMES[m] for m in METHODS], "policy / LRTA* (Welch p)", "policy / optimal",
                  "reached (opt / pol / paper / lrta)"), rows),
        "",
        "## Targets",
        "",
        md_table(("target", "measured", ""), trow),
        "",
    ]
    if typical:
        lines += [f"A typical run: held-out family **{typical['family']}** (the median family by policy/LRTA*), "
                  f"building {typical['world']} from {typical['start']}: "
                  + ", ".join(f"{m} {s} steps" for m, s in typical["steps"].items()) + ".", "",
                  "![E5: a typical run](e5_run.png)", ""]
    lines += [
        "## What the numbers say",
        "",
        *_discussion(fs, tg, data["trees"]),
        "",
        f"Reproduce: `relnav reproduce e5 --seed {data['seed']}`. Learning: "
        f"{data['timing']['learn_seconds_per_fold']:.1f} s per fold on average.",
        "",
        "## Trees learned per held-out family",
        "",
    ]
    for f, tree in data["trees"].items():
        lines += [f"Without {f}:", "", "```", (tree or "(no tree text)").rstrip(), "```", ""]
    if data["policy_kind"] != "learned":
        lines += ["**Note:** the tree learner was not installed; the 'policies' are the hand-written "
                  "placeholder.", ""]
    return "\n".join(lines)


def _discussion(fs, tg, trees) -> list[str]:
    out = []
    worst = max(fs, key=lambda f: fs[f]["policy_over_lrta"] or 0)
    best = min(fs, key=lambda f: fs[f]["policy_over_lrta"] if fs[f]["policy_over_lrta"] is not None else 9)
    out.append(f"* Best transfer: **{best}** (policy/LRTA* {fs[best]['policy_over_lrta']:.2f}); worst: "
               f"**{worst}** ({fs[worst]['policy_over_lrta']:.2f}).")
    bad = [f for f, v in fs.items() if v["paper_over_lrta"] is not None and v["paper_over_lrta"] > 1]
    if bad:
        out.append("* With the paper's executor the policy is worse than LRTA* on " + ", ".join(bad) +
                   ": advice learned in other families leads it astray there, and the paper's executor "
                   "follows advice until a loop or dead end.")
    else:
        out.append("* With the paper's executor too the policy is never worse than LRTA* on average.")
    for f in tg["policy_le_lrta_every_family"]["failing"]:
        h = fs[f]["hall_room_share"]
        p = fs[f]["policy_vs_lrta"]["p"]
        sig = "" if p is None else (f" (Welch p = {p:.2g}{': not significant at 0.05' if p >= 0.05 else ''})")
        out.append(f"* **{f}**: the policy needs more steps than LRTA*{sig}. Next to its entrance halls "
                   f"{_pct(h['test'])} of the places are rooms, against {_pct(h['training'])} in the "
                   "training buildings of the other families: a tree learned there sends the robot from "
                   "rooms into corridors and along corridors, where the hall of this family is not.")
    import re

    for f, v in fs.items():
        if v["policy_over_optimal"] is not None and v["policy_over_optimal"] > 1.5 and \
                f not in tg["policy_le_lrta_every_family"]["failing"] and \
                re.search(r"gotoHPHP\(\w+,_\)", trees.get(f) or ""):
            out.append(f"* **{f}**: policy/optimal {v['policy_over_optimal']:.2f}. The local view does not "
                       "tell which corridor leads to the hall (the tree's corridor leaf proposes every "
                       "corridor neighbour), so runs along long arms and dead-end wings try the wrong "
                       "way first.")
    worse = [f"{f} ({v['policy']['mean']:.1f} against {v['policy_paper']['mean']:.1f})" for f, v in fs.items()
             if v["policy"]["mean"] is not None and v["policy_paper"]["mean"] is not None
             and v["policy"]["mean"] > v["policy_paper"]["mean"]]
    if worse:
        out.append("* The bounded executor needs more steps than the paper's on " + ", ".join(worse) +
                   ": where the corridor advice runs into several dead-end arms before the right one, it "
                   "loses its credit (its guard against bad advice) and the robot searches nearest-first "
                   "like LRTA*, while the paper's executor keeps following the corridors.")
    if all(v["pass"] for v in tg.values()):
        out.append("* Every target is met.")
    return out


def _pct(x) -> str:
    return "-" if x is None else f"{100 * x:.0f}%"
