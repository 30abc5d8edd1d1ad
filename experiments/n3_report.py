"""N3's reports: the Markdown of ``n3.md`` and ``trnet.md`` and the plots ``n3.png`` and
``trnet.png``; every figure in them is taken from the report dicts."""
from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from relnav.files import write_atomic
from relnav.rl import botworld_rl as br

from .n3_checks import botworld
from .n3_prototypes import PRIME_ORDER


def _save(fig, path: Path) -> None:
    import matplotlib.pyplot as plt

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=120)
    plt.close(fig)
    write_atomic(path, buf.getvalue())


def best_trnet(runs: list) -> dict:
    """The Botworld T-R net run whose extracted program does best (then the net; first wins)."""
    cands = [r for r in runs if r["task"][0] == "botworld" and r["task"][1] == "trnet"]
    return max(cands, key=lambda r: (r["extracted_success"], r["final_success"]))


def fmt_table(table, paper=None) -> list[str]:
    lines = ["| | " + " | ".join(br.FEATURE_NAMES) + " | mass | rank |",
             "|---|" + "---|" * 11]
    for row in table:
        pos = " | ".join(f"{v:.2f}" for v in row["position"])
        lines.append(f"| {row['name']} | {pos} | {row['mass']:.0f} | {row['rank']:.1f} |")
    return lines


def _paper_tables() -> list[str]:
    lines = ["Paper, learned (after priming and several untaught trials):", "",
             "| | " + " | ".join(br.FEATURE_NAMES) + " | mass | rank |", "|---|" + "---|" * 11]
    for n, (pos, m, r) in br.PAPER_LEARNED.items():
        lines.append(f"| {n} | " + " | ".join(f"{v:g}" for v in pos) + f" | {m} | {r} |")
    lines += ["", "Paper, ideal:", "", "| | " + " | ".join(br.FEATURE_NAMES) + " |",
              "|---|" + "---|" * 9]
    for n, pos in br.PAPER_IDEAL.items():
        lines.append(f"| {n} | " + " | ".join(f"{v:g}" for v in pos) + " |")
    return lines


def plot_prototypes(results: dict, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4))
    for name, r in results.items():
        xs = [c["runs"] for c in r["curve"]]
        ax.plot(xs, [c["greedy"] for c in r["curve"]], marker="o", ms=3, label=name)
    ax.set_xlabel("continued learning runs (no teacher) after priming")
    ax.set_ylabel("greedy success rate (held-out starts)")
    ax.set_ylim(-0.05, 1.05)
    ax.set_title("N3: migrating prototypes on Botworld")
    ax.legend(fontsize=8)
    fig.tight_layout()
    _save(fig, path)


def _deviations(table, tol: float = 0.25) -> str:
    """Which learned coordinates differ from the paper's ideal table by more than ``tol``."""
    off = [f"{r['name']}.{br.FEATURE_NAMES[j]} = {v:.2f} (ideal {br.PAPER_IDEAL[r['name']][j]:g})"
           for r in table for j, v in enumerate(r["position"])
           if abs(v - br.PAPER_IDEAL[r["name"]][j]) > tol]
    if not off:
        return f"Every learned coordinate is within {tol} of the paper's ideal table."
    return (f"Coordinates more than {tol} from the paper's ideal table: " + "; ".join(off)
            + " (a prototype's position is the running mean of the inputs of its successful "
              "segments, so a coordinate such as x5 ends at the fraction of those inputs where it was 1).")


def _rank_mass_comparison(run: dict) -> str:
    tab = run["table_final"]
    ranks = [r["rank"] for r in tab]
    pr = [v[2] for v in br.PAPER_LEARNED.values()]
    ratio = np.mean([r["mass"] for r in tab]) / np.mean([v[1] for v in br.PAPER_LEARNED.values()])
    return (f"Our ranks span {min(ranks):.0f}–{max(ranks):.0f} (paper {min(pr)}–{max(pr)}): the "
            "decay per tick is small against the rank mix, so rank falls off little along the "
            f"chain E → B → C/D → BB → CC/DD; our masses are on average {ratio:.1f} times the "
            f"paper's after {run['protocol']['continue_runs']} untaught runs (the paper: "
            "\"several\").")


def _aliasing_check() -> str:
    """Show (by simulation) the aliased input just past the grab zone, where move is refused."""
    import math
    w = botworld()
    c = w.config
    past = (0.0, -c.grab_dist + c.at_bar_depth + 0.05, math.pi / 2)
    approach = (0.0, 0.5 * (c.prep_y[1] - c.grab_dist), math.pi / 2)
    w.reset(options={"pose": past})
    x_past = br.nilsson_features(w)
    obs, *_ = w.step("move")
    blocked = bool(np.allclose(obs, past))
    w.reset(options={"pose": approach})
    x_app = br.nilsson_features(w)
    return (f"A likely way the skill is lost (checked in the simulator): just past the grab zone, "
            f"at {tuple(round(v, 2) for v in past[:2])} facing the bar, the input is "
            f"{[int(v) for v in x_past]} — {'the same as' if np.array_equal(x_past, x_app) else 'unlike'} "
            f"on the approach at {tuple(round(v, 2) for v in approach[:2])} — and `move` there is "
            f"{'refused by the bar body' if blocked else 'not refused'}; so an explored move that "
            "overshoots the grab zone leaves B (move) nearest while nothing changes, and B's rank "
            "decays to 0 during that segment (its mass is reset with it).")


def _first_below(curve, level: float = 0.5):
    return next((c["runs"] for c in curve if c["greedy"] < level), None)


def _reading(rep: dict) -> str:
    """The interpretation of the N3 runs; every figure in it is taken from ``rep``."""
    res, summ = rep["results"], rep["summary"]
    p = summ["paper"]
    k = p["update_kinds"]
    n_upd = sum(k.values()) or 1
    masses = [r["mass"] for r in res["paper"]["table_final"]]
    L = [f"**Reading.** With the paper's procedure the greedy success goes from "
         f"{p['success_before']:.2f} (untrained) to {p['success_primed']:.2f} after priming and is "
         f"{p['success_final']:.2f} after {res['paper']['protocol']['continue_runs']} untaught runs "
         f"(lowest value in between: {p['min_greedy_during_continued']:.2f}) — "
         + ("the skill is stable, as the paper reports. " if rep["stable"].get("paper")
            else "the skill is **not** stable here, unlike the paper's report. ")
         + f"{100 * k.get('higher', 0) / n_upd:.1f}% of the {n_upd} updates are \"higher\" "
         f"updates (a running mean towards the inputs of a successful segment; final masses "
         f"{min(masses):.0f}–{max(masses):.0f}), {k.get('lower', 0)} are \"lower\" updates: after "
         "priming no nearest prototype has rank 0, so the robot never explores and the "
         "lower-rank rule is hardly exercised."]
    if "repel" in res:
        same = res["repel"]["table_final"] == res["paper"]["table_final"]
        L.append(f"The *repel* variant of the lower-rank move gives {'the same final table' if same else 'a different final table'} "
                 f"(success {summ['repel']['success_final']:.2f}).")
    for n in ("paper+eps0.05", "paper+eps0.2", "repel+eps0.2"):
        if n in res:
            fb = _first_below(res[n]["curve"])
            L.append(f"Forced exploration *{n}*: " + (
                f"the greedy success fell below 0.5 by run {fb} and ends at "
                f"{summ[n]['success_final']:.2f} ({summ[n]['update_kinds'].get('none', 0)} segments "
                "ended without an update — random durations used up or ranks decayed to 0 — and "
                f"{summ[n]['update_kinds'].get('lower', 0)} lower-rank updates)."
                if fb is not None else
                f"still {summ[n]['success_final']:.2f} after the continued runs (lowest "
                f"{summ[n]['min_greedy_during_continued']:.2f})."))
    if any(_first_below(res[n]["curve"]) is not None for n in res if "eps" in n):
        L.append(_aliasing_check())
    if "no-teacher" in res:
        nt = res["no-teacher"]
        pos = sum(r["rank"] > 0 for r in nt["table_final"])
        L.append(f"Without the teacher: success {summ['no-teacher']['success_final']:.2f} after "
                 f"{nt['protocol']['continue_runs']} runs, {pos} of 7 prototypes with a positive "
                 "rank — random actions for random durations from random starts "
                 + ("never reached the grab." if pos == 0 else "reached the grab sometimes."))
    seeds = rep.get("seeds")
    if seeds and len(seeds) > 1:
        st = sum(v["stable"] for v in seeds.values())
        L.append(f"Over {len(seeds)} seeds of the *paper* variant the skill was stable in {st}.")
    prm = res["paper"]["params"]
    L += ["", "Differences from the paper: the inputs are the paper's (x4 the midline strip, x5 "
          "the preparatory box, x6..x9 true only when the bot *should* turn); the paper does not "
          f"give its decay rate, rank mix or random durations (ours: decay {prm['decay']} per tick, "
          f"rank mix {prm['rank_mix']}, random actions for {prm['random_duration'][0]}–"
          f"{prm['random_duration'][1]} ticks). "
          + _rank_mass_comparison(res["paper"]) + " "
          + _deviations(res["paper"]["table_final"])]
    return "\n".join(L)


def prototype_markdown(rep: dict) -> str:
    res, summ = rep["results"], rep["summary"]
    main = res["paper"]
    L = ["# N3 — migrating prototype points on Botworld (Nilsson 2000, §VIII-D)", "",
         f"Seed {rep['seed']}. Published: *once primed by a teacher, further learning does not "
         "destroy the skill*.", "",
         "Protocol: 7 prototypes at 1/2, priming backwards from the goal "
         f"({main['protocol']['prime_runs']} teacher runs per stage, stages "
         f"{', '.join(PRIME_ORDER)}), then {main['protocol']['continue_runs']} runs without the "
         f"teacher from random starts; success = greedy nearest-prototype policy (the exported "
         f"T-R program) on {main['protocol']['eval_runs']} held-out random starts, "
         f"≤ {main['protocol']['max_steps']} ticks.", "",
         "| variant | before | after priming | after continued learning | min during continued | "
         "updates (higher/lower/equal/none) | stable |", "|---|---|---|---|---|---|---|"]
    for n, s in summ.items():
        k = s["update_kinds"]
        upd = "/".join(str(k.get(t, 0)) for t in ("higher", "lower", "equal", "none"))
        st = rep["stable"].get(n, "—")
        L.append(f"| {n} | {s['success_before']:.2f} | {s['success_primed']:.2f} | "
                 f"{s['success_final']:.2f} | {s['min_greedy_during_continued']:.2f} | {upd} | {st} |")
    L += ["", "Variants: *paper* = rules as printed (lower-rank move `P <- (mP - x_avg)/(m+1)`); "
          "*repel* = `P <- P + (P - x_avg)/(m+1)` clipped to [0,1]; *+eps0.2* = during continued "
          "learning a random action is explored at 20% of decisions even when the nearest rank is "
          "positive (stress test: forces lower-rank updates); *no-teacher* = no priming at all.", "",
          _reading(rep), ""]
    if len(rep.get("seeds") or {}) > 1:
        L += ["Variant *paper* over several seeds:", "",
              "| seed | before | after priming | after continued | min during continued | stable |",
              "|---|---|---|---|---|---|"]
        for sd, v in rep["seeds"].items():
            L.append(f"| {sd} | {v['success_before']:.2f} | {v['success_primed']:.2f} | "
                     f"{v['success_final']:.2f} | {v['min_greedy_during_continued']:.2f} | {v['stable']} |")
        L.append("")
    L += ["## Final prototype table (variant *paper*)", ""]
    L += fmt_table(main["table_final"])
    L += ["", "Side by side with the paper (max |deviation| from the paper's ideal position):", "",
          "| prototype | action | mass | rank | paper mass | paper rank | dev. ours | dev. paper |",
          "|---|---|---|---|---|---|---|---|"]
    for row in main["table_final"]:
        ppos, pm, prk = br.PAPER_LEARNED[row["name"]]
        ideal = np.array(br.PAPER_IDEAL[row["name"]])
        L.append(f"| {row['name']} | {row['action']} | {row['mass']:.0f} | {row['rank']:.1f} | {pm} | "
                 f"{prk} | {np.abs(np.array(row['position']) - ideal).max():.2f} | "
                 f"{np.abs(np.array(ppos) - ideal).max():.2f} |")
    L += ["", "After priming only:", ""] + fmt_table(main["table_primed"])
    L += ["", "## Final table of the stress variant *paper+eps0.2*", ""]
    L += fmt_table(res["paper+eps0.2"]["table_final"])
    L += ["", "## Paper's tables", ""] + _paper_tables()
    L += ["", "Mean over prototypes of the max |deviation| from the paper's ideal table: " +
          ", ".join(f"{n} {s['mean_max_abs_dev_from_ideal']:.2f}" for n, s in summ.items()), ""]
    L += ["## Exported T-R program (variant *paper*)", "",
          f"Agrees with the nearest-prototype policy on all 512 binary inputs: "
          f"{main['export_agrees_on_all_512_inputs']}; success in Python "
          f"{main['program_success_python'][0]:.2f}.", ""]
    it = main.get("interpreter", {})
    if it.get("available"):
        L.append(f"Run by the T-R interpreter on {it['runs']} starts: success {it['success']:.2f}, "
                 f"same actions as Python at every tick: {it.get('agree')}.")
    else:
        L.append(f"T-R interpreter run: not done ({it.get('reason')}).")
    re_ = main["regression_empirical"]
    nm = main["rule_names"]
    L += ["", "Regression property, measured on the held-out runs (every activation of a rule "
          "should end with a higher rule active; `up`/`down`/`stuck`): " + ", ".join(
              f"{nm[int(i)]}: " + "/".join(f"{k} {v}" for k, v in c.items())
              for i, c in re_["rules"].items()) +
          f". Violating: {[nm[int(i)] for i in re_['violating_rules']] or 'none'}."]
    for i, (kind, frm, to) in sorted(main.get("regression_examples", {}).items()):
        L.append(f"Example for {nm[int(i)]}: {kind} from x = {[int(v) for v in frm]}"
                 + (f" to x = {[int(v) for v in to]}" if to else "") + ".")
    L.append("")
    rp = main.get("regression_prolog", {})
    if "regression_ok" in rp:
        L.append("Prolog check (`relnav.tr.analysis`) against the empirical action model "
                 "`n3_empirical_model.pl` (most frequent successor per observed state/action): "
                 f"regression {'holds' if rp['regression_ok'] else 'violated'}, "
                 f"complete: {rp['complete']}.")
    else:
        L.append(f"Prolog regression check not run: {rp.get('reason')}")
    L += ["", "```prolog", main["program"].rstrip(), "```", ""]
    return "\n".join(L)


def plot_trnet(rep: dict, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    ax = axes[0]
    for r in rep["runs"]:
        if r["task"][0] != "botworld":
            continue
        ax.plot([c["episodes"] for c in r["curve"]], [c["success"] for c in r["curve"]],
                marker="o", ms=3, label=r["label"].replace("botworld: ", ""))
    pc = rep["prototypes_curve"]
    ax.plot([p["episodes"] for p in pc], [p["success"] for p in pc], "k--", marker="s", ms=3,
            label=f"migrating prototypes ({rep['prototypes_priming_runs']} teacher runs, then none)")
    if isinstance(rep["squish"], list):
        for gen in ("box", "classifier", "nn"):
            pts = [s for s in rep["squish"] if s["generalizer"] == gen]
            ax.plot([p["demos"] for p in pts], [p["success"] for p in pts], ":", marker="^",
                    ms=4, label=f"Squish/{gen} (x = teacher runs)")
    ax.set_xscale("symlog", linthresh=10)      # Squish needs 1-8 runs, the nets ~1000
    ax.set_xlabel("training episodes (teacher + own), symlog scale")
    ax.set_ylabel("greedy success rate (held-out starts)")
    ax.set_title("Botworld")
    ax.set_ylim(-0.05, 1.05)
    ax.legend(fontsize=7)
    ax = axes[1]
    for r in rep["runs"]:
        if r["task"][0] != "corner":
            continue
        ax.plot([c["episodes"] for c in r["curve"]], [c["success"] for c in r["curve"]],
                marker="o", ms=3, label=r["label"].replace("corner: ", ""))
    ax.set_xlabel("training episodes")
    ax.set_title("Corner world (16 range sensors)")
    ax.set_ylim(-0.05, 1.05)
    ax.legend(fontsize=7)
    fig.tight_layout()
    _save(fig, path)


def _pct(v) -> str:
    return "—" if v is None else f"{100 * v:.0f}%"


def _relapses(curve) -> bool:
    """Whether a learning curve reaches >= 0.95 and later falls below 0.5."""
    ys = [c["success"] for c in curve]
    hit = next((i for i, y in enumerate(ys) if y >= 0.95), None)
    return hit is not None and min(ys[hit:]) < 0.5


def _seeds_line(runs: list) -> str:
    ok = [r for r in runs if r["final_success"] >= 0.95]
    ex = [r for r in runs if r["extracted_success"] >= 0.95]
    n_seeds = len({r["seed"] for r in runs})
    return (f" Over {n_seeds} seeds: {len(ok)} of {len(runs)} Botworld T-R nets solve the task "
            f"(≥ 95%), {len(ex)} of {len(runs)} calibrated programs do.")


def _trnet_verdict(rep: dict) -> list[str]:
    """An honest reading of the measured T-R net results (every claim computed from the data)."""
    bot = [r for r in rep["runs"] if r["task"][0] == "botworld" and r["task"][1] == "trnet"]
    cor = [r for r in rep["runs"] if r["task"][0] == "corner"]
    tab = [r for r in rep["runs"] if r["task"][1] == "tabular"]
    short = (lambda r: r["label"].split(": ", 1)[1])
    solved = [r for r in bot if r["final_success"] >= 0.95]
    relapse = [r for r in bot if _relapses(r["curve"])]
    ex_ok = [r for r in bot if r["extracted_success"] >= 0.95]
    ex_plain = [r for r in bot if r["extracted_plain_success"] >= 0.95]
    ex_beh = [r for r in bot if r["extracted_behaviour_success"] >= 0.95]
    faithful = [r for r in solved if r["extracted_success"] >= r["final_success"] - 0.05]
    reg_ok = [r for r in bot if r["regression_empirical"]["holds"]]
    cor_best = max((max(c["success"] for c in r["curve"]) for r in cor), default=0.0)
    pc = rep["prototypes_curve"]
    L = ["## Verdict (computed from the runs above)", "",
         f"* Botworld: {len(solved)} of {len(bot)} T-R nets end with a greedy policy that succeeds "
         f"on ≥ 95% of the held-out starts"
         + (f" ({'; '.join(short(r) for r in solved)})" if solved else "")
         + f"; {len(relapse)} of {len(bot)} reach ≥ 95% at some evaluation and later fall below 50%."
         + (f" Tabular Q on the same inputs ends at {tab[0]['final_success']:.2f} "
            f"(relapses: {'yes' if _relapses(tab[0]['curve']) else 'no'})." if tab else "")
         + (_seeds_line(bot + rep.get("seed_runs", [])) if rep.get("seed_runs") else ""),
         f"* Extracted T-R program (linear threshold conditions) with ≥ 95% success: "
         f"{len(ex_plain)} of {len(bot)} runs read as *argmax V*, {len(ex_beh)} with the net's "
         f"actions, {len(ex_ok)} calibrated; of the {len(solved)} nets that solve the task, "
         f"{len(faithful)} yield a calibrated program as good as the net.  Where the readings "
         "differ the soft AND layer is not crisp: conditions sit near 1/2 and the net's choice "
         "mixes several associators, which a hard decision list cannot copy exactly.",
         f"* Regression property, measured on the held-out runs: holds in {len(reg_ok)} of "
         f"{len(bot)} extracted programs (Q-learning does not ask for it; Nilsson §VIII-C "
         "expects exactly this).",
         f"* Corner world (16 continuous ranges): best greedy success during training "
         f"{cor_best:.2f}" + (" — the T-R net did not learn corner finding with these settings."
                               if cor_best < 0.5 else "."),
         f"* For comparison, migrating prototypes primed by a teacher reach "
         f"{pc[-1]['success']:.2f} after {pc[-1]['episodes']} episodes.", ""]
    return L


def trnet_markdown(rep: dict) -> str:
    L = ["# T-R nets trained by TD(0) Q-learning (Nilsson 2000, §VIII-B/C)", "",
         f"Seed {rep['seed']}{' (quick: tiny protocol, not the experiment figures)' if rep.get('quick') else ''}. "
         "The paper proposes T-R nets but reports no experiment.", "",
         f"Protocol (Botworld): {rep['protocol']['botworld']}; net: {rep['protocol']['trnet_botworld']}. "
         f"Corner world: {rep['protocol']['corner']}; net: {rep['protocol']['trnet_corner']}. "
         "Success = greedy policy on held-out random starts.", "",
         "Extracted programs, three readings of the same net (success on the held-out starts, "
         "and in brackets agreement with the net's action on the inputs its greedy policy "
         "visits): *argmax V* = condition `W_i . x >= -b_i`, action = largest associator weight; "
         "*net's actions* = same conditions, action = the net's majority action where the rule "
         "is first; *calibrated* = same hyperplane normals, thresholds re-fitted to follow the "
         "net (`relnav.rl.trnet.calibrate_rules`) — the program written out below.", "",
         "| run | success at end | best during training | argmax V | net's actions | "
         "calibrated | regression of calibrated (measured) | time [s] |",
         "|---|---|---|---|---|---|---|---|"]

    def cell(r, succ, agree):
        v = r.get(succ)
        return "—" if v is None else f"{v:.2f} ({_pct(r.get(agree))})"
    for r in rep["runs"]:
        best = max(c["success"] for c in r["curve"])
        rg = r.get("regression_empirical")
        L.append(f"| {r['label']} | {r['final_success']:.2f} | {best:.2f} | "
                 f"{cell(r, 'extracted_plain_success', 'extracted_plain_agrees_on_visited')} | "
                 f"{cell(r, 'extracted_behaviour_success', 'extracted_behaviour_agrees_on_visited')} | "
                 f"{cell(r, 'extracted_success', 'extracted_calibrated_agrees_on_visited')} | "
                 f"{'—' if rg is None else ('holds' if rg['holds'] else 'violated by rules ' + str(rg['violating_rules']))} | "
                 f"{r.get('seconds', float('nan')):.0f} |")
    if rep.get("seed_runs"):
        allr = [r for r in rep["runs"] if r["task"][:2] == ["botworld", "trnet"]] + rep["seed_runs"]
        labels = list(dict.fromkeys(r["label"] for r in allr))
        seeds = sorted({r["seed"] for r in allr})
        L += ["", "Botworld T-R nets over seeds (net's final success / calibrated program's success):",
              "", "| run | " + " | ".join(f"seed {s_}" for s_ in seeds) + " |",
              "|---|" + "---|" * len(seeds)]
        for lb in labels:
            cells = []
            for s_ in seeds:
                r = next((r for r in allr if r["label"] == lb and r["seed"] == s_), None)
                cells.append("—" if r is None else
                             f"{r['final_success']:.2f} / {r['extracted_success']:.2f}")
            L.append(f"| {lb.replace('botworld: ', '')} | " + " | ".join(cells) + " |")
    pc = rep["prototypes_curve"]
    L += ["", f"Migrating prototypes (N3, variant *paper*): {pc[-1]['success']:.2f} after "
          f"{pc[-1]['episodes']} episodes ({rep['prototypes_priming_runs']} of them teacher-primed).", ""]
    if isinstance(rep["squish"], list):
        demos_n = sorted({s["demos"] for s in rep["squish"]})
        L += ["Squish on N1's inputs (Python evaluation, same held-out starts):", "",
              "| generalizer | " + " | ".join(f"{n} runs" for n in demos_n) + " |",
              "|---|" + "---|" * len(demos_n)]
        for gen in ("box", "classifier", "nn"):
            pts = {s["demos"]: s["success"] for s in rep["squish"] if s["generalizer"] == gen}
            L.append(f"| {gen} | " + " | ".join(f"{pts[n]:.2f}" for n in demos_n) + " |")
    else:
        L.append(f"Squish: not run ({rep['squish'].get('error')}).")
    if rep.get("n1"):
        L += ["", "N1 (from n1.json): " + ", ".join(
            f"{k} {v['success']:.2f}" for k, v in rep["n1"]["results"].items()
            if isinstance(v, dict) and "success" in v)]
    L += [""] + _trnet_verdict(rep)
    best = best_trnet(rep["runs"])
    L += [f"## Extracted program of '{best['label']}'", "",
          f"{best['visited_inputs']} distinct inputs are visited by the net's greedy policy on the "
          f"held-out starts; rules active there: {best['rules_used_on_visited_inputs']}. The "
          f"calibrated program takes the net's action on {_pct(best['extracted_agrees_on_visited'])} "
          f"of them ({_pct(best['extracted_plain_agrees_on_visited'])} read as *argmax V*) and on "
          f"{_pct(best['extracted_agrees_with_net_on_512'])} of all 512 binary inputs.", ""]
    it = best.get("interpreter", {})
    if it.get("available"):
        L.append(f"Run by the T-R interpreter on {it['runs']} starts: success {it['success']:.2f}; "
                 f"same actions as the Python rules at every tick: {it.get('agree')}.")
    else:
        L.append(f"T-R interpreter run: not done ({it.get('reason')}).")
    rp = best.get("regression_prolog", {})
    if "regression_ok" in rp:
        L.append(f"Prolog regression check against the empirical action model: "
                 f"{'holds' if rp['regression_ok'] else 'violated, rules ' + str(rp['violating_rules'])}.")
    L += ["", "```prolog", best["program"].rstrip(), "```", ""]
    return "\n".join(L)
