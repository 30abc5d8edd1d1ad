"""E3: behavioural cloning from optimal, sub-optimal and hand-drawn paths (Cocora et al. 2006, §IV-D).

Protocol (everything seeded from ``seed``):

1. ``n_hotels`` (20) hotels of 15-20 areas from :func:`relnav.buildings.generate_building`
   (1-3 floors each, sizes and floors drawn from the seed; :func:`make_hotels`).
2. For every hotel three kinds of demonstrations, one set per hotel:

   * ``optimal`` -- the optimal traces of the solved navigation MDP (all ties, up
     to ``max_per_start`` per start) from every non-goal place;
   * ``suboptimal`` -- one epsilon-greedy path (``eps``) from every non-goal place
     (:func:`relnav.buildings.epsilon_greedy_path`);
   * ``handdrawn`` -- one imitated human sketch from every non-goal place
     (:func:`relnav.buildings.human_sketch`, calibrated to ~1.8 x optimal length).

3. Leave-one-out: for every hotel and every kind, a policy is learned from the
   demonstrations of the other 19 hotels and tested on the left-out hotel from
   ``restarts`` (5) random starts (the same starts for every method), next to the
   optimal path and uninformed LRTA*.  Step limit ``10 x places``.  Every policy
   run is made twice with the same seed: with the paper's executor (``policy_<kind>``,
   the figures compared with the paper) and with the bounded executor
   (``bounded_<kind>``, :func:`relnav.navigation.navigate_bounded`).
4. Normalised success rate ``(1/N) Σ (l*/l_i)·r_i^j`` over the ``N = hotels x restarts``
   runs, for every step budget ``j``; the sketch-length overhead and the path
   overhead of the policies; Welch t-tests on the per-run scores ``l*/l_i·r_i``.

Each fold's three policies are learned once (one process task per fold and kind)
and saved as ``e3_policies/<kind>_<hotel>.pl``; a saved policy is reused by a
later run when the key file beside it matches the training traces, the config
and the learner's source files exactly.

Outputs in ``out_dir``: ``e3.md``, ``e3.json``, ``e3.png``, ``e3_policies/``.
"""
from __future__ import annotations

import hashlib
import pickle
from pathlib import Path

import numpy as np

from .common import (Timer, derive_seed, fmt_ms, learn_policy, md_table, mean_sd,
                     normalised_success, pool_map, pyplot, rng, save_figure, welch, write_json,
                     write_text)

KINDS = ("optimal", "suboptimal", "handdrawn")
#: ``policy_<kind>`` runs the paper's executor (§IV-A), ``bounded_<kind>`` the same policy from
#: the same starts with the same seeds on the bounded executor (``navigate_bounded``).
METHODS = ("optimal", "policy_optimal", "policy_suboptimal", "policy_handdrawn", "bounded_optimal",
           "bounded_suboptimal", "bounded_handdrawn", "lrta")
NAMES = {"optimal": "optimal path", "policy_optimal": "policy from optimal traces",
         "policy_suboptimal": "policy from sub-optimal traces",
         "policy_handdrawn": "policy from hand-drawn paths",
         "bounded_optimal": "policy from optimal traces, bounded executor",
         "bounded_suboptimal": "policy from sub-optimal traces, bounded executor",
         "bounded_handdrawn": "policy from hand-drawn paths, bounded executor", "lrta": "uninformed LRTA*"}
STYLE = {"optimal": ("k", "-"), "policy_optimal": ("#1f77b4", "-"), "policy_suboptimal": ("#2ca02c", "--"),
         "policy_handdrawn": ("#d62728", "-."), "bounded_optimal": ("#9467bd", (0, (1, 1))),
         "bounded_suboptimal": ("#8c564b", (0, (1, 1))), "bounded_handdrawn": ("#ff7f0e", (0, (1, 1))),
         "lrta": ("#7f7f7f", ":")}

DEFAULT = {"n_hotels": 20, "sizes": (15, 20), "floors": (1, 3), "restarts": 5, "eps": 0.3,
           "max_per_start": 16, "mean_ratio": 1.8, "budgets": 60, "cache": True,
           "dedupe": False}
QUICK = {**DEFAULT, "n_hotels": 4, "restarts": 2, "budgets": 30, "cache": False}

# key namespaces of derive_seed
_HOTEL, _DEMO, _START, _RUN = 3, 31, 32, 33


def make_hotels(seed: int, n: int = 20, sizes=(15, 20), floors=(1, 3)) -> list:
    """``n`` generated hotels: size uniform in ``sizes``, floors uniform in ``floors`` (seeded)."""
    from relnav.buildings import generate_building
    from relnav.errors import InputError

    out = []
    for i in range(n):
        r = rng(seed, _HOTEL, i)
        size = int(r.integers(sizes[0], sizes[1] + 1))
        fl = int(r.integers(floors[0], floors[1] + 1))
        while True:
            try:
                out.append(generate_building(size, floors=fl, seed=derive_seed(seed, _HOTEL, i, 1),
                                             name=f"hotel{i:02d}"))
                break
            except InputError:
                if fl == 1:
                    raise
                fl -= 1
    return out


def non_goal_starts(world) -> list[str]:
    """Non-goal places from which a goal can be reached."""
    from relnav.navigation import optimal_steps

    d = optimal_steps(world)
    return [p for p in world.places if d.get(p, 0) > 0]


def restart_starts(seed: int, hotels: list, restarts: int) -> list[list[str]]:
    """``starts[f]``: the ``restarts`` random starts on hotel ``f`` (non-goal places, seeded)."""
    starts = []
    for i, h in enumerate(hotels):
        cand = non_goal_starts(h)
        r = rng(seed, _START, i)
        starts.append([cand[int(r.integers(len(cand)))] for _ in range(restarts)])
    return starts


def run_seed(seed: int, fold: int, r: int, kind: str) -> int:
    """The seed of restart ``r`` on hotel ``fold`` for the policy learned from ``kind`` traces
    (the paper's and the bounded executor's runs share it)."""
    return derive_seed(seed, _RUN, fold, r, KINDS.index(kind))


def demonstrations(world, kind: str, seed: int, index: int, cfg: dict):
    """(traces, path-length ratios to optimal) of one hotel and one kind."""
    from relnav.buildings import epsilon_greedy_path, human_sketch
    from relnav.mdp.solve import solve_world
    from relnav.mdp.traces import optimal_traces, traces_from_paths
    from relnav.navigation import optimal_steps

    d = optimal_steps(world)
    starts = non_goal_starts(world)
    if kind == "optimal":
        traces = optimal_traces(world, solve_world(world), starts=starts,
                                max_per_start=cfg["max_per_start"], seed=derive_seed(seed, _DEMO, index, 0))
        ratios = [len(t.steps) / d[t.start] for t in traces]
        return traces, ratios
    paths = []
    for k, p in enumerate(starts):
        s = derive_seed(seed, _DEMO, index, KINDS.index(kind), k)
        if kind == "suboptimal":
            paths.append(epsilon_greedy_path(world, p, eps=cfg["eps"], seed=s))
        else:
            paths.append(human_sketch(world, p, seed=s, mean_ratio=cfg["mean_ratio"]))
    ratios = [(len(ps) - 1) / d[ps[0]] for ps in paths]
    return traces_from_paths(world, paths), ratios


def _demo_task(task):
    world, kind, seed, index, cfg = task
    traces, ratios = demonstrations(world, kind, seed, index, cfg)
    return traces, ratios


def _learner_files() -> list[Path]:
    """The source files of the learner and of the policy writer: a change in any of them
    makes a cached policy file stale (see :func:`_learner_sources`)."""
    from relnav.loading import DOMAINS_DIR, PACKAGE_DIR

    root = PACKAGE_DIR
    files = (sorted((root / "tilde").glob("*.py")) + [root / "navigation" / "treepolicy.py"]
             + [DOMAINS_DIR / "navigation.s", DOMAINS_DIR / "navigation.pl"])
    try:
        import relnav.prolog as rp

        files += sorted(Path(next(iter(rp.__path__))).glob("relnav_*.pl"))
    except (ImportError, StopIteration):  # pragma: no cover
        pass
    return files


def _learner_sources() -> bytes:
    """A digest of :func:`_learner_files` (part of the policy cache key)."""
    h = hashlib.sha256()
    for f in _learner_files():
        if f.exists():
            h.update(f.name.encode() + b"\0" + f.read_bytes())
    return h.digest()


def _learn_cached(worlds, traces, cache: Path | None, name: str, params: dict):
    """Learn (or reuse a cached) policy; returns (policy, info)."""
    from .common import load_policy, policy_ref

    key = None
    if cache is not None:
        h = hashlib.sha256(pickle.dumps((traces, sorted(params.items())), protocol=4))
        h.update(_learner_sources())
        key = h.hexdigest()
        pl, kf = cache / f"{name}.pl", cache / f"{name}.key"
        tf = cache / f"{name}.tree"
        if pl.exists() and kf.exists() and kf.read_text().strip() == key:
            pol = load_policy(str(pl))
            tree = tf.read_text(encoding="utf-8") if tf.exists() else None
            return pol, {"kind": "learned", "seconds": 0.0, "cached": True, "tree": tree}
    pol, info = learn_policy(worlds, traces=traces, **params)
    tree = None
    lr = getattr(pol, "learner", None)
    if lr is not None and hasattr(lr, "compact"):
        tree = lr.compact()
    if cache is not None:
        ref = policy_ref(pol, cache / f"{name}.pl")
        if isinstance(ref, str):
            write_text(cache / f"{name}.tree", tree or "")
            write_text(cache / f"{name}.key", key + "\n")
    return pol, {**info, "cached": False, "tree": tree}


def _fold_task(task):
    """Learn the ``kind`` policy without hotel ``fold`` and run it from the fold's starts."""
    from relnav.navigation import navigate, navigate_bounded
    from relnav.navigation.executor import default_max_steps

    kind, fold, hotels, traces, starts, seed, cfg, cache = task
    test = hotels[fold]
    train = [h for i, h in enumerate(hotels) if i != fold]
    tr = [t for i, ts in enumerate(traces) if i != fold for t in ts]
    with Timer() as t:
        pol, info = _learn_cached(train, tr, Path(cache) if cache else None, f"{kind}_{test.name}",
                                  {"dedupe": cfg["dedupe"]})
    tree = info.get("tree")
    rows = []
    limit = default_max_steps(test)
    for r, s in enumerate(starts):
        sd = run_seed(seed, fold, r, kind)
        res = navigate(test, pol, s, seed=sd, max_steps=limit)
        rows.append((f"policy_{kind}", fold, r, s, int(res.steps), bool(res.reached)))
        res = navigate_bounded(test, pol, s, seed=sd, max_steps=limit)
        rows.append((f"bounded_{kind}", fold, r, s, int(res.steps), bool(res.reached)))
    return rows, {"kind": kind, "fold": fold, "learn_seconds": t.seconds, "policy": info["kind"],
                  "cached": info.get("cached", False), "examples": len(tr), "tree": tree}


def _baseline_task(task):
    from relnav.navigation import lrta_star, optimal_path
    from relnav.navigation.executor import default_max_steps

    fold, hotel, starts, seed = task
    rows = []
    limit = default_max_steps(hotel)
    for r, s in enumerate(starts):
        o = optimal_path(hotel, s)
        rows.append(("optimal", fold, r, s, int(o.steps), bool(o.reached)))
        lr = lrta_star(hotel, s, seed=derive_seed(seed, _RUN, fold, r, 9), max_steps=limit)
        rows.append(("lrta", fold, r, s, int(lr.steps), bool(lr.reached)))
    return rows


def run(out_dir: Path, seed: int = 0, jobs: int = 1, *, quick: bool = False,
        config: dict | None = None) -> dict:
    """Run E3 and write its results into ``out_dir`` (see the module docstring)."""
    from relnav.navigation import optimal_steps

    cfg = {**(QUICK if quick else DEFAULT), **(config or {})}
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    cache = out_dir / "e3_policies"
    cache.mkdir(exist_ok=True)
    hotels = make_hotels(seed, cfg["n_hotels"], cfg["sizes"], cfg["floors"])
    starts = restart_starts(seed, hotels, cfg["restarts"])
    timing = {}
    with Timer() as t:
        demo = pool_map(_demo_task, [(h, k, seed, i, cfg) for k in KINDS for i, h in enumerate(hotels)],
                        jobs=jobs, desc="e3 demonstrations")
    timing["demonstrations_seconds"] = round(t.seconds, 2)
    traces = {k: [demo[KINDS.index(k) * len(hotels) + i][0] for i in range(len(hotels))] for k in KINDS}
    ratios = {k: [x for i in range(len(hotels)) for x in demo[KINDS.index(k) * len(hotels) + i][1]]
              for k in KINDS}
    with Timer() as t:
        tasks = [(k, f, hotels, traces[k], starts[f], seed, cfg, str(cache) if cfg["cache"] else None)
                 for k in KINDS for f in range(len(hotels))]
        folds = pool_map(_fold_task, tasks, jobs=jobs, desc="e3 folds (learn + test)")
        base = pool_map(_baseline_task, [(f, hotels[f], starts[f], seed) for f in range(len(hotels))],
                        jobs=1, desc="e3 baselines")
    timing["folds_seconds"] = round(t.seconds, 2)
    timing["learn_seconds_per_fold"] = round(float(np.mean([i["learn_seconds"] for _, i in folds])), 3)
    timing["folds_from_cache"] = sum(1 for _, i in folds if i["cached"])
    rows = sorted([r for rs, _ in folds for r in rs] + [r for rs in base for r in rs],
                  key=lambda r: (METHODS.index(r[0]), r[1], r[2]))
    opt = {h: optimal_steps(hotels[h]) for h in range(len(hotels))}
    res = _analyse(rows, opt, cfg["budgets"])
    demo_stats = {k: {"paths": len(ratios[k]), "length_ratio_mean": float(np.mean(ratios[k])),
                      "length_ratio_sd": float(np.std(ratios[k], ddof=1)) if len(ratios[k]) > 1 else 0.0,
                      "decisions": int(sum(len(t.steps) for ts in traces[k] for t in ts))}
                  for k in KINDS}
    infos = [i for _, i in folds]
    policy_kind = infos[0]["policy"] if infos else None
    data = {"experiment": "e3", "seed": seed, "config": {k: (list(v) if isinstance(v, tuple) else v)
                                                          for k, v in cfg.items()},
            "policy_kind": policy_kind,
            "hotels": [{"name": h.name, "places": len(h.labels), "doors": len(h.edges),
                        "floors": len({f for fl in h.floors.values() for f in fl}), "starts": starts[i]}
                       for i, h in enumerate(hotels)],
            "demonstrations": demo_stats, **res,
            "trees_fold0": {i["kind"]: i["tree"] for i in infos if i["fold"] == 0},
            "runs": [list(r) for r in rows], "timing": timing}
    write_json(out_dir / "e3.json", data)
    _plot(res, out_dir / "e3.png")
    write_text(out_dir / "e3.md", _markdown(data, cfg))
    s = res["summary"]
    head = (f"normalised success at j={cfg['budgets']}: " +
            ", ".join(f"{m.replace('policy_', 'π_').replace('bounded_', 'π-bounded_')} "
                      f"{s[m]['normalised_success']:.2f}" for m in METHODS) +
            f"; hand-drawn paths {demo_stats['handdrawn']['length_ratio_mean']:.2f}× optimal, policy from them "
            f"{s['policy_handdrawn']['overhead_pct']:.0f}% overhead")
    return {"headline": head, "summary": s, "demonstrations": demo_stats}


def _analyse(rows, opt, n_budgets: int) -> dict:
    budgets = list(range(0, n_budgets + 1))
    per = {m: [] for m in METHODS}
    for m, fold, r, s, steps, ok in rows:
        per[m].append((opt[fold][s], steps, ok))
    curves, summary, scores = {}, {}, {}
    for m in METHODS:
        o = [x[0] for x in per[m]]
        st = [x[1] for x in per[m]]
        ok = [x[2] for x in per[m]]
        curves[m] = normalised_success(o, st, ok, budgets)
        sc = [(a / b if b else 1.0) if k else 0.0 for a, b, k in per[m]]
        scores[m] = sc
        reached = [b for a, b, k in per[m] if k]
        ratio = [b / a for a, b, k in per[m] if k and a]
        mean, sd = mean_sd(reached)
        summary[m] = {"runs": len(per[m]), "reached": sum(ok), "steps_mean": mean, "steps_sd": sd,
                      "normalised_success": float(np.mean(sc)) if sc else None,
                      "overhead_pct": (float(np.mean(ratio)) - 1) * 100 if ratio else None}
    base = summary["policy_optimal"]["normalised_success"] or 0.0
    for k in ("policy_suboptimal", "policy_handdrawn"):
        v = summary[k]["normalised_success"]
        summary[k]["worse_than_optimal_policy_pct"] = ((base - v) / base * 100) if base and v is not None else None
    tests = {}
    for a, b in (("policy_optimal", "lrta"), ("policy_suboptimal", "lrta"), ("policy_handdrawn", "lrta"),
                 ("policy_optimal", "policy_suboptimal"), ("policy_optimal", "policy_handdrawn"),
                 ("optimal", "policy_optimal"), ("bounded_optimal", "policy_optimal")):
        tests[f"{a} vs {b}"] = welch(scores[a], scores[b])
    return {"budgets": budgets, "curves": curves, "summary": summary, "tests": tests}


def _plot(res, path: Path) -> None:
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    for m in METHODS:
        c, ls = STYLE[m]
        ax.plot(res["budgets"], res["curves"][m], color=c, linestyle=ls, label=NAMES[m])
    ax.set_xlabel("maximal number of steps j")
    ax.set_ylabel("normalised success rate")
    ax.set_ylim(0, 1.02)
    ax.set_title("E3 (cf. Fig. 6 left): leave-one-out over generated hotels")
    ax.legend(fontsize=8, loc="lower right")
    ax.grid(alpha=0.3)
    save_figure(fig, path)


def _markdown(data, cfg) -> str:
    s = data["summary"]
    d = data["demonstrations"]
    t = data["tests"]
    nh = cfg["n_hotels"]
    rows = [(NAMES[m], f"{s[m]['normalised_success']:.3f}", fmt_ms(s[m]["steps_mean"], s[m]["steps_sd"]),
             f"{s[m]['reached']}/{s[m]['runs']}",
             "-" if s[m]["overhead_pct"] is None else f"{s[m]['overhead_pct']:.0f}%") for m in METHODS]
    trows = [(k, "-" if v["t"] is None else f"{v['t']:.2f}", "-" if v["p"] is None else f"{v['p']:.2g}")
             for k, v in t.items()]
    drows = [(k, d[k]["paths"] if k != "optimal" else f"{d[k]['paths']} traces", d[k]["decisions"],
              f"{d[k]['length_ratio_mean']:.2f} ± {d[k]['length_ratio_sd']:.2f}") for k in KINDS]
    hs = data["hotels"]
    sizes = [h["places"] for h in hs]
    ws, wh = s["policy_suboptimal"]["worse_than_optimal_policy_pct"], s["policy_handdrawn"]["worse_than_optimal_policy_pct"]
    tm = data["timing"]
    lines = [
        "# E3 — learning from optimal, sub-optimal and hand-drawn paths",
        "",
        f"{nh} generated hotels ({min(sizes)}–{max(sizes)} areas, 1–3 floors), leave-one-out: a policy "
        f"is learned from the demonstrations of the other {nh - 1} hotels and tested on the left-out "
        f"one from {cfg['restarts']} random starts (N = {nh * cfg['restarts']} runs per method; the same "
        f"starts for every method). Seed {data['seed']}.",
        "",
        "![E3: normalised success rate against the step budget](e3.png)",
        "",
        "Normalised success rate (1/N) Σ (l*/lᵢ)·rᵢʲ at the largest budget "
        f"j = {cfg['budgets']} (the curve's right end), steps of the runs that reached the exit, "
        "and path overhead mean(lᵢ/l*) − 1:",
        "",
        md_table(("method", "norm. success", "steps (mean ± sd)", "reached", "overhead"), rows),
        "",
        "The `bounded_` rows are the same policies, starts and seeds on the bounded executor (relnav's "
        "default, `--executor bounded`); the `policy_` rows are the paper's executor (§IV-A). Bounded / "
        "paper mean steps: " + ", ".join(
            f"{k} {s[f'bounded_{k}']['steps_mean'] / s[f'policy_{k}']['steps_mean']:.3f}×"
            for k in KINDS if s[f"bounded_{k}"]["steps_mean"] and s[f"policy_{k}"]["steps_mean"]) + ".",
        "",
        "Demonstrations (length ratio = path length / optimal length from the same start):",
        "",
        md_table(("kind", "paths", "decisions", "length ratio"), drows),
        "",
        "Welch two-sample t-tests on the per-run scores (l*/lᵢ)·rᵢ:",
        "",
        md_table(("comparison", "t", "p"), trows),
        "",
        "## Published vs measured",
        "",
        md_table(("finding", "published (Fig. 6 left, §IV-D)", "measured"), [
            ("policy vs uninformed LRTA*", "policy ≫ LRTA*, all differences significant (α = 0.05)",
             f"{s['policy_optimal']['normalised_success']:.2f} vs {s['lrta']['normalised_success']:.2f}, "
             f"p = {_p(t['policy_optimal vs lrta']['p'])}"),
            ("policy from sub-optimal traces", "~10% worse than from optimal",
             "-" if ws is None else f"{ws:.0f}% worse (p = {_p(t['policy_optimal vs policy_suboptimal']['p'])})"),
            ("policy from hand-drawn paths", "~10% worse than from optimal",
             "-" if wh is None else f"{wh:.0f}% worse (p = {_p(t['policy_optimal vs policy_handdrawn']['p'])})"),
            ("hand-drawn path length", "~1.8 × optimal", f"{d['handdrawn']['length_ratio_mean']:.2f} × optimal"),
            ("policy from hand-drawn paths: overhead", "~25%",
             "-" if s['policy_handdrawn']['overhead_pct'] is None else f"{s['policy_handdrawn']['overhead_pct']:.0f}%"),
        ]),
        "",
        f"Reproduce: `relnav reproduce e3 --seed {data['seed']}`. Learning: "
        f"{tm['learn_seconds_per_fold']:.2f} s per fold and kind on average "
        f"({tm['folds_from_cache']} of {3 * nh} folds reused a cached policy).",
        "",
        "## Trees learned in fold 0",
        "",
    ]
    for k, tree in data["trees_fold0"].items():
        lines += [f"From {k} demonstrations:", "", "```", (tree or "(no tree text)").rstrip(), "```", ""]
    if data["policy_kind"] != "learned":
        lines += ["**Note:** the tree learner was not installed; the 'policies' are the hand-written "
                  "`LabelPreferencePolicy` placeholder and do not depend on the demonstrations.", ""]
    lines += [
        "## Differences from the paper, honestly",
        "",
        "* **Hotels.** The paper's 20 hotel maps are not published; ours come from relnav's building "
        "generator (a corridor spine with wings, rooms off the wings, stairs/elevators between floors, one "
        "entrance hall, emergency exits), 15–20 areas each as in the paper. Their structure is more regular "
        "than real hotels, which makes the relational policy generalise easily.",
        "* **Demonstrations.** The paper's sub-optimal traces and hand-drawn paths came from people/other "
        f"policies we do not have. Ours: epsilon-greedy paths (ε = {cfg['eps']}) and an imitation of human "
        "sketches (a detour through a waypoint, lengths calibrated to a mean of 1.8 × optimal). "
        "Only the length statistics of the paper are matched, not the way people actually draw.",
        "* **What the learner sees.** A detour or a random move in a demonstration becomes an example whose "
        "class is that move; the tree learns the majority behaviour per local situation, so occasional "
        "detours mostly average out. " + _beats_sketches(s, d),
        "* **Budgets.** The paper does not give its x-axis range; we plot j = 0 … "
        f"{cfg['budgets']}. Scores count a run only if it reached the exit within j steps.",
        "",
    ]
    return "\n".join(lines)


def _p(p) -> str:
    return "n/a" if p is None else f"{p:.2g}"


def _beats_sketches(s, d) -> str:
    """Whether the policy learned from hand-drawn paths is shorter than the paths themselves."""
    pol = s["policy_handdrawn"]["overhead_pct"]
    sk = (d["handdrawn"]["length_ratio_mean"] - 1) * 100
    if pol is None:
        return ""
    if pol < sk:
        return (f"The policy learned from the sketches has {pol:.0f}% overhead, the sketches themselves "
                f"{sk:.0f}%: as in the paper, the policy beats the paths it learned from.")
    return (f"Unlike the paper, the policy learned from the sketches ({pol:.0f}% overhead) is not shorter "
            f"than the sketches themselves ({sk:.0f}%).")
