"""E4: observation noise (Cocora et al. 2006, §IV-E).

Protocol (everything seeded from ``seed``):

1. the first ``n_hotels`` (5) of E3's generated hotels (:func:`relnav.experiments.e3.make_hotels`,
   same seed, so the same buildings); for each, the policy learned leave-one-out from the
   optimal traces of the other 19 hotels (the very policies of E3, reused from
   ``e3_policies/`` when E3 ran first in the same output directory);
2. label noise ``eps`` in ``0, 0.1, ..., 1``: every label observation is replaced by a
   different label with probability ``eps`` (:mod:`relnav.navigation.noise`); on a noticed
   inconsistency **Strategy 0** goes back to the previous place, **Strategy 1** stays,
   corrects its belief and goes on;
3. per hotel ``runs`` random starts (the same starts and noise seeds for both strategies and
   every level: common random numbers); uninformed LRTA* from the same starts (it does not
   use labels, so its score does not depend on ``eps``); step limit ``10 x places``;
4. the same runs (same starts, same seeds) with the bounded executor
   (:func:`relnav.navigation.navigate_bounded`), both strategies: curves ``bounded_strategy0`` and
   ``bounded_strategy1`` beside the paper executor's ``strategy0`` and ``strategy1``, whose runs do
   not change;
5. normalised success ``(1/N) Σ (l*/l_i)·r_i`` (r_i: reached within the step limit) and mean
   steps per level and method; Welch t-tests Strategy 1 vs Strategy 0 per level, and bounded
   Strategy 1 vs paper Strategy 1;
6. the target (``target`` in the JSON): the bounded Strategy 1 at the highest level against
   LRTA* from the same starts *with the same seeds* (``lrta_paired``; common random numbers, as
   between the strategies -- LRTA*'s own reference runs use other seeds, and its score moves by
   several points between seed sets): the per-run differences over these runs and
   ``paired_sets`` (8) more seed sets per start at that level
   (``extra_lrta``/``extra_bounded_strategy1`` rows); ``pass`` when their mean is at least 0,
   with the standard error beside it.

``runs = 13`` gives 11 levels x 5 hotels x 2 strategies x 13 = 1430 runs of the paper's executor
(and as many of the bounded one) plus
65 LRTA* runs (the paper: 1470 runs in five hotels), 65 more LRTA* runs with the seeds of the
policy runs at the highest noise level (``lrta_paired``), plus 65 runs of the executor without
advice (:class:`~relnav.navigation.AllNeighboursPolicy`: every neighbour proposed), the
reference for "the policy's advice is worth nothing", plus 2 x 8 x 65 paired runs at the highest
level (item 6).

Outputs in ``out_dir``: ``e4.md``, ``e4.json``, ``e4.png``.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .common import (Timer, derive_seed, md_table, mean_sd, pool_map, pyplot, rng, save_figure,
                     welch, write_json, write_text)

DEFAULT = {"n_hotels": 5, "pool": 20, "levels": [round(0.1 * i, 1) for i in range(11)], "runs": 13,
           "paired_sets": 8, "cache": True}
QUICK = {**DEFAULT, "n_hotels": 2, "pool": 4, "levels": [0.0, 0.5, 1.0], "runs": 3, "paired_sets": 1,
         "cache": False}

_START, _RUN = 42, 43

#: The policy runs per noise level: the paper's executor (§IV-A) and the bounded one
#: (:func:`relnav.navigation.navigate_bounded`), each with both inconsistency strategies.
CURVES = ("strategy0", "strategy1", "bounded_strategy0", "bounded_strategy1")


def configs(quick: bool = False, config: dict | None = None) -> tuple[dict, dict]:
    """E4's configuration (``DEFAULT`` or ``QUICK``, updated by ``config``) and the E3
    configuration its hotels and policies come from."""
    from . import e3

    cfg = {**(QUICK if quick else DEFAULT), **(config or {})}
    return cfg, {**(e3.QUICK if quick else e3.DEFAULT), "n_hotels": cfg["pool"]}


def setup(seed: int, cfg: dict, e3cfg: dict, *, jobs: int = 1) -> tuple[list, list, list]:
    """Step 1 of the protocol without the policies, and the starts: ``(hotels, traces, starts)``:
    E3's ``cfg["pool"]`` hotels, the optimal traces of each, and ``starts[h]`` the
    ``cfg["runs"]`` starts on hotel ``h`` for the first ``cfg["n_hotels"]``."""
    from . import e3

    hotels = e3.make_hotels(seed, cfg["pool"], e3cfg["sizes"], e3cfg["floors"])
    starts = []
    for i in range(cfg["n_hotels"]):
        cand = e3.non_goal_starts(hotels[i])
        r = rng(seed, _START, i)
        starts.append([cand[int(r.integers(len(cand)))] for _ in range(cfg["runs"])])
    demo = pool_map(e3._demo_task, [(h, "optimal", seed, i, e3cfg) for i, h in enumerate(hotels)],
                    jobs=jobs, desc="e4 optimal traces")
    return hotels, [d[0] for d in demo], starts


def policy(h: int, hotels: list, traces: list, e3cfg: dict, cache: Path | None = None):
    """``(policy, info)``: hotel ``h``'s policy, learned from the other hotels' traces (E3's
    leave-one-out policy; reused from ``cache`` when it holds it)."""
    from .e3 import _learn_cached

    train = [w for i, w in enumerate(hotels) if i != h]
    tr = [t for i, ts in enumerate(traces) if i != h for t in ts]
    return _learn_cached(train, tr, cache, f"optimal_{hotels[h].name}", {"dedupe": e3cfg["dedupe"]})


def run_seed(seed: int, h: int, r: int, key: int) -> int:
    """The seed of run ``r`` on hotel ``h``: ``key`` is the noise level's index for the policy
    runs (and ``lrta_paired`` at the highest level), 99 for LRTA*, 98 without advice, ``1000 + k``
    for the ``k``-th extra seed set at the highest level."""
    return derive_seed(seed, _RUN, h, r, key)


def _hotel_task(task):
    """Learn (or reuse) the hotel's leave-one-out policy and run every level and strategy."""
    from relnav.navigation import AllNeighboursPolicy, lrta_star, navigate, navigate_bounded
    from relnav.navigation.executor import default_max_steps

    h, hotels, traces, starts, levels, seed, e3cfg, cache, paired_sets = task
    test = hotels[h]
    with Timer() as t:
        pol, info = policy(h, hotels, traces, e3cfg, Path(cache) if cache else None)
    limit = default_max_steps(test)
    rows = []
    for r, s in enumerate(starts):
        lr = lrta_star(test, s, seed=run_seed(seed, h, r, 99), max_steps=limit)
        rows.append(("lrta", None, h, r, s, int(lr.steps), bool(lr.reached), 0))
        na = navigate(test, AllNeighboursPolicy(), s, seed=run_seed(seed, h, r, 98), max_steps=limit)
        rows.append(("noadvice", None, h, r, s, int(na.steps), bool(na.reached), 0))
        # LRTA* with the seeds of the policy runs at the highest level: the bounded executor degrades
        # to LRTA* there, and LRTA*'s score varies by several points between seed sets
        li = len(levels) - 1
        lp = lrta_star(test, s, seed=run_seed(seed, h, r, li), max_steps=limit)
        rows.append(("lrta_paired", None, h, r, s, int(lp.steps), bool(lp.reached), 0))
        # more seed sets at the highest level, LRTA* and the bounded Strategy 1 with the same seed
        for k in range(paired_sets):
            sd = run_seed(seed, h, r, 1000 + k)
            a = lrta_star(test, s, seed=sd, max_steps=limit)
            b = navigate_bounded(test, pol, s, seed=sd, max_steps=limit, noise=levels[-1], strategy=1)
            rows.append(("extra_lrta", levels[-1], h, r, s, int(a.steps), bool(a.reached), 0))
            rows.append(("extra_bounded_strategy1", levels[-1], h, r, s, int(b.steps), bool(b.reached),
                         int(b.inconsistencies)))
        for li, eps in enumerate(levels):
            for prefix, run_fn in (("", navigate), ("bounded_", navigate_bounded)):
                for strategy in (0, 1):
                    res = run_fn(test, pol, s, seed=run_seed(seed, h, r, li), max_steps=limit,
                                 noise=eps, strategy=strategy)
                    rows.append((f"{prefix}strategy{strategy}", eps, h, r, s, int(res.steps),
                                 bool(res.reached), int(res.inconsistencies)))
    return rows, {"hotel": test.name, "learn_seconds": t.seconds, "cached": info.get("cached", False),
                  "policy": info["kind"]}


def run(out_dir: Path, seed: int = 0, jobs: int = 1, *, quick: bool = False,
        config: dict | None = None) -> dict:
    """Run E4 and write its results into ``out_dir`` (see the module docstring)."""
    from relnav.navigation import optimal_steps

    cfg, e3cfg = configs(quick, config)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    cache = out_dir / "e3_policies"
    cache.mkdir(exist_ok=True)
    timing = {}
    with Timer() as t:
        hotels, traces, starts = setup(seed, cfg, e3cfg, jobs=jobs)
    timing["traces_seconds"] = round(t.seconds, 2)
    with Timer() as t:
        parts = pool_map(_hotel_task, [(h, hotels, traces, starts[h], cfg["levels"], seed, e3cfg,
                                        str(cache) if cfg["cache"] else None, cfg.get("paired_sets", 0))
                                       for h in range(cfg["n_hotels"])], jobs=jobs, desc="e4 hotels")
    timing["runs_seconds"] = round(t.seconds, 2)
    timing["policies_from_cache"] = sum(1 for _, i in parts if i["cached"])
    rows = [r for rs, _ in parts for r in rs]
    opt = {h: optimal_steps(hotels[h]) for h in range(cfg["n_hotels"])}
    res = _analyse(rows, opt, cfg["levels"])
    data = {"experiment": "e4", "seed": seed, "config": cfg, "policy_kind": parts[0][1]["policy"],
            "hotels": [{"name": hotels[h].name, "places": len(hotels[h].labels), "starts": starts[h]}
                       for h in range(cfg["n_hotels"])],
            "n_runs": len(rows), **res, "runs": [list(r) for r in rows], "timing": timing}
    write_json(out_dir / "e4.json", data)
    _plot(res, cfg["levels"], out_dir / "e4.png")
    write_text(out_dir / "e4.md", _markdown(data, cfg))
    s0, s1 = res["curves"]["strategy0"], res["curves"]["strategy1"]
    b1 = res["curves"]["bounded_strategy1"]
    wins = sum(1 for a, b in zip(s0, s1) if b > a)
    lr = res["lrta"]["normalised_success"]
    tg = res["target"]
    head = (f"normalised success S1/S0 at noise 0: {s1[0]:.2f}/{s0[0]:.2f}, at noise 0.5: "
            f"{_at(res, 0.5, 'strategy1')}/{_at(res, 0.5, 'strategy0')}, at 1: {s1[-1]:.2f}/{s0[-1]:.2f}; "
            f"LRTA* {lr:.2f}; S1 > S0 at {wins} of {len(s0)} levels; bounded executor S1 "
            f"{b1[0]:.2f} at noise 0, {b1[-1]:.3f} at {cfg['levels'][-1]:g} "
            f"(LRTA* with the same seeds {tg['lrta_same_seeds']:.3f}; paired difference "
            f"{_signed(tg['paired_difference']['mean'])}: {'PASS' if tg['pass'] else 'FAIL'})")
    return {"headline": head, "curves": res["curves"], "lrta": res["lrta"], "target": tg}


def _end_txt(c, lr, na) -> str:
    """Where Strategy 1 ends at the highest noise level, relative to LRTA* and to the executor
    without advice (computed, so the sentence follows the numbers)."""
    end, l, n = c["strategy1"][-1], lr["normalised_success"], na["normalised_success"]
    if abs(end - l) <= 0.05:
        return (f"At the highest noise level Strategy 1 ({end:.2f}) ends where the paper says: at "
                f"LRTA* ({l:.2f}); the executor without advice scores {n:.2f}.")
    side = "below" if end < l else "above"
    head = (f"**Difference:** at the highest noise level Strategy 1 ends {side} LRTA* ({end:.2f} vs "
            f"{l:.2f}); the executor without advice scores {n:.2f}. ")
    if end < min(l, n) - 0.05:
        return head + ("Advice computed from labels that are all wrong is worse than no advice: the "
                       "policy sends the robot to the wrong kind of place (a room seen as a corridor, "
                       "the corridor towards the exit seen as a room), and the executor only falls "
                       "back on its search after loops and dead ends. The paper's curve meets LRTA* at "
                       "noise 1; with our noise model (every observation replaced by a *different* "
                       "label) the advice is systematically misleading there, not merely uninformative.")
    if abs(end - n) <= 0.05 and n < l:
        return head + ("With every label wrong the advice is worth nothing, and what remains is the "
                       "executor's own search (uniform choice, backtracking to the nearest AltS entry), "
                       "which explores these hotels less efficiently than LRTA*'s nearest-frontier rule.")
    return head + "See the table for the levels in between."


def _fmt(x) -> str:
    return "-" if x is None else f"{x:.1f}"


def _signed(x) -> str:
    return "-" if x is None else f"{x:+.4f}"


def _bounded_txt(t) -> str:
    """The target's verdict: the bounded executor's Strategy 1 at the highest level against LRTA*
    with the same seeds (the paper's Fig. 6: the curves meet LRTA* at noise 1)."""
    end, same, own = t["bounded_strategy1"], t["lrta_same_seeds"], t["lrta_own_seeds"]
    d = t["paired_difference"]
    out = (f"**Target** (bounded Strategy 1 at noise {t['noise']:g} at least LRTA*'s normalised success, "
           f"judged on the mean per-run difference from LRTA* with the same starts and seeds): "
           f"{'PASS' if t['pass'] else 'FAIL'}. E4's own runs: bounded {end:.3f}, LRTA* {same:.3f} with "
           f"the same seeds; LRTA*'s reference runs above, with seeds of their own, score {own:.3f}.")
    if d["mean"] is not None and d["se"] is not None:
        close = abs(d["mean"]) <= 2 * d["se"]
        out += (f" Over {d['runs']} paired runs (these and the extra seed sets) the bounded executor scores "
                f"{d['bounded']:.3f} and LRTA* {d['lrta']:.3f}: difference {d['mean']:+.4f} ± {d['se']:.4f} "
                f"(s.e.)" + (", within two standard errors of zero." if close else "."))
    return out


def _at(res, eps, m) -> str:
    lv = res["levels"]
    if eps in lv:
        return f"{res['curves'][m][lv.index(eps)]:.2f}"
    return "-"


def _analyse(rows, opt, levels) -> dict:
    def score(h, s, steps, ok):
        l_star = opt[h][s]
        return (l_star / steps if steps else 1.0) if ok else 0.0

    curves = {m: [] for m in CURVES}
    steps = {m: [] for m in CURVES}
    incons = {m: [] for m in CURVES}
    reached = {m: [] for m in CURVES}
    tests = []
    bounded_tests = []
    per_run = {}
    for m in curves:
        for eps in levels:
            rs = [r for r in rows if r[0] == m and r[1] == eps]
            sc = [score(r[2], r[4], r[5], r[6]) for r in rs]
            per_run[(m, eps)] = sc
            curves[m].append(float(np.mean(sc)) if sc else None)
            mu, sd = mean_sd([r[5] for r in rs if r[6]])
            steps[m].append([mu, sd])
            incons[m].append(float(np.mean([r[7] for r in rs])) if rs else None)
            reached[m].append([sum(r[6] for r in rs), len(rs)])
    for eps in levels:
        tests.append({"noise": eps, **welch(per_run[("strategy1", eps)], per_run[("strategy0", eps)])})
        bounded_tests.append({"noise": eps, **welch(per_run[("bounded_strategy1", eps)],
                                                    per_run[("strategy1", eps)])})
    def ref(name):
        lr = [r for r in rows if r[0] == name]
        lsc = [score(r[2], r[4], r[5], r[6]) for r in lr]
        mu, sd = mean_sd([r[5] for r in lr if r[6]])
        return {"normalised_success": float(np.mean(lsc)) if lsc else None, "steps_mean": mu,
                "steps_sd": sd, "reached": sum(r[6] for r in lr), "runs": len(lr)}

    out = {"levels": list(levels), "curves": curves, "steps": steps, "inconsistencies": incons,
           "reached": reached, "tests_s1_vs_s0": tests, "tests_bounded_s1_vs_s1": bounded_tests,
           "lrta": ref("lrta"), "lrta_paired": ref("lrta_paired"), "noadvice": ref("noadvice")}
    out["target"] = _target(rows, levels, curves, out, score)
    return out


def _target(rows, levels, curves, res, score) -> dict:
    """The bounded executor's Strategy 1 at the highest level against LRTA* with the same seeds
    (E4's own runs, and every extra seed set: per-run differences, their mean and standard error)."""
    top = levels[-1]
    own_b = {(r[2], r[3]): score(r[2], r[4], r[5], r[6]) for r in rows if r[0] == "bounded_strategy1" and r[1] == top}
    own_l = {(r[2], r[3]): score(r[2], r[4], r[5], r[6]) for r in rows if r[0] == "lrta_paired"}
    diffs = [own_b[k] - own_l[k] for k in own_b if k in own_l]
    xb = [score(r[2], r[4], r[5], r[6]) for r in rows if r[0] == "extra_bounded_strategy1"]
    xl = [score(r[2], r[4], r[5], r[6]) for r in rows if r[0] == "extra_lrta"]
    diffs += [a - b for a, b in zip(xb, xl)]
    mean = float(np.mean(diffs)) if diffs else None
    se = float(np.std(diffs, ddof=1) / np.sqrt(len(diffs))) if len(diffs) > 1 else None
    b, lp = curves["bounded_strategy1"][-1], res["lrta_paired"]["normalised_success"]
    return {"target": f"bounded Strategy 1 at noise {top:g} >= LRTA* (same starts, same seeds)",
            "noise": top, "bounded_strategy1": b, "lrta_same_seeds": lp,
            "lrta_own_seeds": res["lrta"]["normalised_success"],
            "paired_difference": {"mean": mean, "se": se, "runs": len(diffs),
                                  "bounded": float(np.mean(list(own_b.values()) + xb)) if own_b else None,
                                  "lrta": float(np.mean(list(own_l.values()) + xl)) if own_l else None},
            "pass": mean is not None and mean >= 0.0,
            "not_significantly_below": mean is not None and se is not None and mean >= -2 * se}


def _plot(res, levels, path: Path) -> None:
    plt = pyplot()
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(9.6, 3.8))
    for m, c, ls, mk, name in (("strategy1", "#1f77b4", "-", "o", "Strategy 1 (stay, fix label)"),
                               ("strategy0", "#d62728", "--", "o", "Strategy 0 (go back)"),
                               ("bounded_strategy1", "#9467bd", "-", "s", "bounded executor, Strategy 1"),
                               ("bounded_strategy0", "#ff7f0e", "--", "s", "bounded executor, Strategy 0")):
        ax.plot(levels, res["curves"][m], color=c, linestyle=ls, marker=mk, ms=3, label=name)
        bx.plot(levels, [s[0] for s in res["steps"][m]], color=c, linestyle=ls, marker=mk, ms=3, label=name)
    ax.axhline(res["lrta"]["normalised_success"], color="#7f7f7f", linestyle=":", label="uninformed LRTA*")
    bx.axhline(res["lrta"]["steps_mean"], color="#7f7f7f", linestyle=":", label="uninformed LRTA*")
    ax.axhline(res["noadvice"]["normalised_success"], color="#2ca02c", linestyle="-.",
               label="executor without advice")
    bx.axhline(res["noadvice"]["steps_mean"], color="#2ca02c", linestyle="-.", label="executor without advice")
    ax.set_xlabel("noise level (probability a label is observed wrongly)")
    ax.set_ylabel("normalised success rate")
    ax.set_ylim(0, 1.02)
    ax.set_title("E4 (cf. Fig. 6 right)")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    bx.set_xlabel("noise level")
    bx.set_ylabel("steps (mean, runs that reached the exit)")
    bx.set_title("E4: steps")
    bx.grid(alpha=0.3)
    save_figure(fig, path)


def _markdown(data, cfg) -> str:
    lv = data["levels"]
    c = data["curves"]
    st = data["steps"]
    inc = data["inconsistencies"]
    rows = []
    brows = []
    for i, eps in enumerate(lv):
        t = data["tests_s1_vs_s0"][i]
        rows.append((f"{eps:.1f}", f"{c['strategy0'][i]:.3f}", f"{c['strategy1'][i]:.3f}",
                     f"{st['strategy0'][i][0]:.1f}", f"{st['strategy1'][i][0]:.1f}",
                     f"{inc['strategy0'][i]:.2f} / {inc['strategy1'][i]:.2f}",
                     "-" if t["p"] is None else f"{t['p']:.2g}"))
        tb = data["tests_bounded_s1_vs_s1"][i]
        brows.append((f"{eps:.1f}", f"{c['bounded_strategy0'][i]:.3f}", f"{c['bounded_strategy1'][i]:.3f}",
                      _fmt(st['bounded_strategy0'][i][0]), _fmt(st['bounded_strategy1'][i][0]),
                      f"{c['strategy1'][i]:.3f}", "-" if tb["p"] is None else f"{tb['p']:.2g}"))
    lr = data["lrta"]
    na = data["noadvice"]
    wins = sum(1 for a, b in zip(c["strategy0"], c["strategy1"]) if b > a)
    ties = sum(1 for a, b in zip(c["strategy0"], c["strategy1"]) if b == a)
    nh = cfg["n_hotels"]
    lines = [
        "# E4 — observation noise",
        "",
        f"{nh} generated hotels (E3's first {nh}), each with its leave-one-out policy learned from optimal "
        f"traces; {cfg['runs']} random starts per hotel; {len(lv)} noise levels; Strategy 0 and Strategy 1 "
        f"from the same starts with the same noise seeds. {data['n_runs']} runs in total (paper: 1470 in "
        f"five hotels). Seed {data['seed']}.",
        "",
        "![E4: normalised success against the noise level](e4.png)",
        "",
        md_table(("noise", "norm. success S0", "norm. success S1", "steps S0", "steps S1",
                  "inconsistencies S0 / S1", "Welch p (S1 vs S0)"), rows),
        "",
        "The same runs with the bounded executor (`--executor bounded`, the users' default: it follows "
        "the advice while it makes progress, enters a goal it sees once an entry has confirmed the labels, "
        "and falls back on uninformed LRTA* when the advice keeps leading into loops, dead ends or label "
        "inconsistencies; same starts and seeds):",
        "",
        md_table(("noise", "norm. success bounded S0", "norm. success bounded S1", "steps bounded S0",
                  "steps bounded S1", "norm. success paper S1", "Welch p (bounded S1 vs paper S1)"), brows),
        "",
        _bounded_txt(data["target"]),
        "",
        f"Uninformed LRTA* (does not use labels; same starts): normalised success "
        f"{lr['normalised_success']:.3f}, {lr['steps_mean']:.1f} ± {lr['steps_sd']:.1f} steps, "
        f"reached {lr['reached']}/{lr['runs']}.",
        "",
        f"The executor without advice (every neighbour proposed, uniform choice, AltS/frontier "
        f"backtracking; same starts): normalised success {na['normalised_success']:.3f}, "
        f"{na['steps_mean']:.1f} ± {na['steps_sd']:.1f} steps, reached {na['reached']}/{na['runs']}.",
        "",
        "## Published vs measured",
        "",
        md_table(("finding", "published (Fig. 6 right, §IV-E)", "measured"), [
            ("Strategy 1 vs Strategy 0", "Strategy 1 better at every noise level",
             f"Strategy 1 better at {wins} of {len(lv)} levels" + (f" ({ties} equal)" if ties else "")),
            ("degradation", "smooth, towards uninformed LRTA* as noise → 1",
             f"S1 {c['strategy1'][0]:.2f} → {c['strategy1'][-1]:.2f}, S0 {c['strategy0'][0]:.2f} → "
             f"{c['strategy0'][-1]:.2f}; LRTA* {lr['normalised_success']:.2f}, executor without advice "
             f"{na['normalised_success']:.2f}"),
            ("bounded executor, Strategy 1", "(not in the paper; relnav's target: at least LRTA* at noise 1, "
             "where Fig. 6's curves meet LRTA*)",
             f"{c['bounded_strategy1'][0]:.2f} → {c['bounded_strategy1'][-1]:.3f} vs LRTA* "
             f"{data['target']['lrta_same_seeds']:.3f} (same seeds); mean paired difference over "
             f"{data['target']['paired_difference']['runs']} runs "
             f"{_signed(data['target']['paired_difference']['mean'])}: "
             f"{'PASS' if data['target']['pass'] else 'FAIL'}"),
        ]),
        "",
        _end_txt(c, lr, na),
        "",
        f"Reproduce: `relnav reproduce e4 --seed {data['seed']}`.",
        "",
        "## Differences from the paper, honestly",
        "",
        "* **Hotels and policies** are E3's generated hotels and leave-one-out policies, not the paper's.",
        "* **Noise model.** Every single observation (own place on entering, each neighbour seen "
        "through a door) is independently flipped to a uniformly drawn *different* label with probability "
        "ε; a place's belief is fixed once entered. The paper does not spell out its model; at ε = 1 every "
        "observation is wrong, so the policy's advice is systematically misleading, not merely "
        "uninformative — the executor's AltS/frontier fallback is what still brings the robot home.",
        "* **Score.** The paper's y-axis is the normalised success rate; we use (1/N) Σ (l*/lᵢ)·rᵢ with rᵢ "
        "= reached within the step limit (10 × places), the same score as E3 at its largest budget.",
        "* **The goal test** uses the true label (the robot knows when it is in the entrance hall), for "
        "every method.",
        "",
    ]
    return "\n".join(lines)
