"""E1: the relational navigation policy learned from optimal traces (Cocora et al. 2006, Fig. 2).

Protocol (deterministic in ``seed``, which only picks among tied optimal branches):

1. solve hotel *h* (Fig. 1) and the built-in training buildings (a hotel with
   three floors, ``hotel_tall``; an office, ``office_a``); collect their
   optimal traces (all optimal branches, at most 16 per start);
2. learn a relational decision tree with the bundled navigation bias
   (``relnav/domains/navigation.s``); print its compact tree and equivalent
   program;
3. compare with the paper's Fig. 2, written here as a policy program in the
   same format: structurally (which tests appear where) and behaviourally
   (at every non-goal place of every building, do the two policies propose
   the same actions, and are the proposals optimal?).

Outputs in ``out_dir``: ``e1.md``, ``e1.json``, ``e1_policy.pl``, ``e1_fig2.pl``.
"""
from __future__ import annotations

import json
import time
from pathlib import Path

TRAIN = ("hotel_h", "hotel_tall", "office_a")
#: Buildings for the behavioural comparison (training ones plus unseen ones when present).
EVAL = ("hotel_h", "hotel_tall", "office_a", "office_fig3", "e2_train_1", "e2_train_2", "e2_test")

#: The paper's Fig. 2 as a decision list over a local interpretation S (leaf, action).
FIG2 = """% The relational decision tree of Cocora et al. (2006), Fig. 2, as a policy program.
%   in(R),ro(R) ?
%   +--yes: con(R,R1),hPass(R1) ?
%   |       +--yes: [gotoRHP(R,R1)]
%   |       +--no:  [gotoRR(R,_)]
%   +--no:  vPass(R) ?                (read: in(R),vPass(R))
%           +--yes: lowestconnected(R,R1) ?
%           |       +--yes: [gotoVPLC(R,R1)]
%           |       +--no:  [gotoVPHP(R,_)]
%           +--no:  [gotoHPVP(R,_)]
policy_classes([gotoRHP, gotoRR, gotoVPLC, gotoVPHP, gotoHPVP]).
policy_rule(1, 'gotoRHP(R,R1) :- in(R),ro(R),con(R,R1),hPass(R1)').
policy_rule(2, 'gotoRR(R,_) :- in(R),ro(R)').
policy_rule(3, 'gotoVPLC(R,R1) :- in(R),vPass(R),lowestconnected(R,R1)').
policy_rule(4, 'gotoVPHP(R,_) :- in(R),vPass(R)').
policy_rule(5, 'gotoHPVP(_,_)').
policy_action(S, A) :- policy_leaf(S, L), findall(X, leaf_action(S, L, X), Xs), sort(Xs, Ys), tilde_fact(A, Ys).
policy_leaf(S, 1) :- in(S, R), ro(S, R), con(S, R, R1), hPass(S, R1), !.
policy_leaf(S, 2) :- in(S, R), ro(S, R), !.
policy_leaf(S, 3) :- in(S, R), vPass(S, R), lowestconnected(S, R, _), !.
policy_leaf(S, 4) :- in(S, R), vPass(S, R), !.
policy_leaf(_, 5).
leaf_action(S, 1, gotoRHP(R, R1)) :- in(S, R), ro(S, R), con(S, R, R1), hPass(S, R1), R\\==R1.
leaf_action(S, 2, gotoRR(R, R1)) :- in(S, R), ro(S, R), con(S, R, R1), ro(S, R1), R\\==R1.
leaf_action(S, 3, gotoVPLC(R, R1)) :- in(S, R), vPass(S, R), lowestconnected(S, R, R1), con(S, R, R1), R\\==R1.
leaf_action(S, 4, gotoVPHP(R, R1)) :- in(S, R), vPass(S, R), con(S, R, R1), hPass(S, R1), R\\==R1.
leaf_action(S, 5, gotoHPVP(R, R1)) :- in(S, R), hPass(S, R), con(S, R, R1), vPass(S, R1), R\\==R1.
"""


def _support(policy_text: str) -> str:
    """The accessor/background/helper part of a learned policy program."""
    i = policy_text.index("% Facts of the example")
    return policy_text[i:]


def _norm(a) -> str:
    from relnav.prolog_text import term

    return (a if isinstance(a, str) else term(a)).replace(" ", "")


def compare(learned, fig2, worlds) -> dict:
    """Per building: places where both agree, and where each proposes only optimal actions."""
    from relnav.loading import read_world
    from relnav.mdp.solve import solve_world
    from relnav.mdp.traces import local_interpretation

    out = {}
    for name in worlds:
        try:
            w = read_world(name)
        except Exception:  # a building another engineer has not added yet
            continue
        opt = {p: {_norm(a) for a in acts} for p, acts in solve_world(w).place_optimal().items()}
        rows = []
        for p in sorted(w.labels):
            if not opt.get(p):
                continue
            facts = local_interpretation(w, p)
            la = {_norm(a) for a in learned.actions(facts)}
            fa = {_norm(a) for a in fig2.actions(facts)}
            rows.append({"place": p, "label": w.labels[p], "optimal": sorted(opt[p]),
                         "learned": sorted(la), "fig2": sorted(fa),
                         "learned_optimal": bool(la) and la <= opt[p],
                         "fig2_optimal": bool(fa) and fa <= opt[p], "agree": la == fa})
        n = len(rows)
        out[name] = {"places": n, "agree": sum(r["agree"] for r in rows),
                     "learned_optimal": sum(r["learned_optimal"] for r in rows),
                     "fig2_optimal": sum(r["fig2_optimal"] for r in rows),
                     "trained_on": name in TRAIN, "rows": rows}
    return out


def _names(node) -> list[str]:
    from relnav.tilde.tree import Node

    return [x.name if hasattr(x, "name") else str(x) for x in node.conj] if isinstance(node, Node) else []


def structure(learner) -> dict:
    """Which of Fig. 2's tests the learned tree has, and where (checked on the tree itself)."""
    from relnav.tilde.tree import Leaf, Node

    tree = learner.tree_
    classes = learner.classes_
    room = tree.yes if isinstance(tree, Node) else None
    vp = None
    t = tree
    while isinstance(t, Node):            # the vPass test on the root's no-spine
        if "vPass" in _names(t) and "in" in _names(t):
            vp = t
            break
        t = t.no
    leaf_name = lambda x: classes[x.klass] if isinstance(x, Leaf) else None
    text = learner.compact()
    return {
        "root_is_in_ro": _names(tree) == ["in", "ro"],
        "room_branch_con_hPass_gotoRHP": _names(room) == ["con", "hPass"]
        and leaf_name(room.yes) == "gotoRHP",
        "room_else_leaf": leaf_name(room.no) if isinstance(room, Node) else None,
        "vPass_tested": vp is not None,
        "vPass_lowestconnected_gotoVPLC": vp is not None and _names(vp.yes) == ["lowestconnected"]
        and leaf_name(vp.yes.yes) == "gotoVPLC" and leaf_name(vp.yes.no) == "gotoVPHP",
        "uses_lowestconnected": "lowestconnected(" in text,
        "leaves": [l.split("[")[1].split("]")[0] for l in text.split("\n") if "[" in l],
    }


def run(out_dir: str | Path, seed: int = 0, jobs: int = 1) -> dict:
    """Run E1 and write its results into ``out_dir`` (see the module docstring)."""
    from relnav.tilde.export import write_text
    from relnav.navigation.treepolicy import TreePolicy, learn_policy

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    pol = learn_policy(list(TRAIN), seed=seed)
    seconds = time.perf_counter() - t0
    pol.save(out_dir / "e1_policy.pl")
    fig2_path = write_text(out_dir / "e1_fig2.pl", FIG2 + "\n" + _support(pol.text))
    fig2 = TreePolicy.from_file(fig2_path)
    learner = pol.learner
    s = learner.summary()
    cmp_ = compare(pol, fig2, EVAL)
    st = structure(learner)
    alone = learn_policy(["hotel_h"], seed=seed).learner
    result = {"experiment": "E1", "seed": seed, "train": list(TRAIN), "examples": learner.dataset_.n,
              "classes": learner.classes_, "tree": learner.compact(), "program": learner.program(),
              "nodes": s["nodes"], "literals": s["literals"],
              "training_accuracy": s["training_accuracy"], "learn_seconds": seconds,
              "induction_seconds": s["induction_seconds"], "structure": st,
              "facts": facts(learner),
              "hotel_h_alone": {"examples": alone.dataset_.n, "tree": alone.compact(),
                                "nodes": alone.summary()["nodes"]},
              "comparison": {k: {kk: vv for kk, vv in v.items() if kk != "rows"} for k, v in cmp_.items()},
              "comparison_rows": {k: v["rows"] for k, v in cmp_.items()}}
    write_text(out_dir / "e1.json", json.dumps(result, indent=2) + "\n")
    write_text(out_dir / "e1.md", _markdown(result))
    return result


def _markdown(r: dict) -> str:
    st = r["structure"]
    lines = ["# E1: a relational navigation policy learned from optimal traces", "",
             f"Training buildings: {', '.join(r['train'])} ({r['examples']} distinct "
             "(local interpretation, optimal action) examples; classes = abstract action names).",
             f"Tree: {r['nodes']} nodes, {r['literals']} literals, training accuracy "
             f"{r['training_accuracy']:.3f}; learned in {r['learn_seconds']:.2f} s "
             f"(induction {r['induction_seconds']:.3f} s).", "",
             "## Learned tree (ACE's compact notation)", "", "```", r["tree"].rstrip(), "```", "",
             "## Equivalent Prolog program", "", "```prolog", r["program"].rstrip(), "```", "",
             f"## Hotel h alone ({r['hotel_h_alone']['examples']} distinct examples)", "",
             "```", r["hotel_h_alone"]["tree"].rstrip(), "```", "",
             "## The paper's Fig. 2", "", "```", FIG2.split("policy_classes")[0].replace("% ", "").rstrip(),
             "```", "", "## Comparison", "",
             f"* root test `in(R),ro(R)` as in Fig. 2: **{'yes' if st['root_is_in_ro'] else 'no'}**",
             f"* rooms: `con(R,R1),hPass(R1)` → `gotoRHP(R,R1)`: "
             f"**{'yes' if st['room_branch_con_hPass_gotoRHP'] else 'no'}**; else-leaf "
             f"`{st['room_else_leaf']}` (Fig. 2: `gotoRR`)",
             f"* vertical passages: `vPass` tested: **{'yes' if st['vPass_tested'] else 'no'}**; "
             f"`lowestconnected(R,R1)` → `gotoVPLC` else `gotoVPHP`: "
             f"**{'yes' if st['vPass_lowestconnected_gotoVPLC'] else 'no'}**",
             f"* leaves: {', '.join('`' + l + '`' for l in st['leaves'])}", "",
             "Behaviour at every non-goal place (`agree`: same set of proposed actions; "
             "`optimal`: proposals non-empty and all optimal):", "",
             "| building | trained on | places | agree | learned optimal | Fig. 2 optimal |",
             "|---|---|---|---|---|---|"]
    for k, v in r["comparison"].items():
        lines.append(f"| {k} | {'yes' if v['trained_on'] else 'no'} | {v['places']} | {v['agree']} | "
                     f"{v['learned_optimal']} | {v['fig2_optimal']} |")
    lines += ["", "Where they differ:", ""]
    for k, rows in r["comparison_rows"].items():
        diffs = [x for x in rows if not x["agree"]]
        for x in diffs[:6]:
            lines.append(f"* {k} {x['place']} ({x['label']}): learned {x['learned'] or '-'}, "
                         f"Fig. 2 {x['fig2'] or '-'}, optimal {x['optimal']}")
        if len(diffs) > 6:
            lines.append(f"* {k}: {len(diffs) - 6} more")
    lines += ["", _discussion(r), ""]
    return "\n".join(lines)


FIG2_LEAVES = ("gotoRHP", "gotoRR", "gotoVPLC", "gotoVPHP", "gotoHPVP")


def facts(learner) -> dict:
    """What the discussion says, measured on the learned tree and its data."""
    from relnav.tilde.refine import lit_text
    from relnav.tilde.tree import Leaf, Node, leaves

    names = learner.names_
    classes = learner.classes_
    ds = learner.dataset_
    counts = {c: int((ds.y == i).sum()) for i, c in enumerate(ds.classes)}
    spine, t = [], learner.tree_
    while isinstance(t, Node):
        spine.append(",".join(lit_text(x, names) for x in t.conj))
        t = t.no
    learned = []
    for l in leaves(learner.tree_):
        if classes[l.klass] not in learned:
            learned.append(classes[l.klass])
    impure = [{"leaf": lit_text(l.action, names) if l.action is not None else classes[l.klass],
               "correct": l.correct, "total": l.total,
               "others": {classes[i]: int(c) for i, c in enumerate(l.counts) if c and i != l.klass}}
              for l in leaves(learner.tree_) if l.correct < l.total]
    ties = []

    def visit(t):
        if isinstance(t, Node):
            if t.ties:
                ties.append({"chosen": ",".join(lit_text(x, names) for x in t.conj),
                             "tied": [",".join(lit_text(x, names) for x in c) for c in t.ties]})
            visit(t.yes)
            visit(t.no)

    visit(learner.tree_)
    return {"no_spine": spine, "learned_leaves": learned,
            "extra_leaves": [c for c in learned if c not in FIG2_LEAVES],
            "missing_leaves": {c: counts.get(c, 0) for c in FIG2_LEAVES if c not in learned},
            "class_counts": counts, "impure_leaves": impure, "ties": ties}


def _discussion(r: dict) -> str:
    st, f = r["structure"], r["facts"]
    parts = []
    same = [k for k in ("root_is_in_ro", "room_branch_con_hPass_gotoRHP", "vPass_lowestconnected_gotoVPLC")
            if st[k]]
    parts.append(f"Fig. 2's three characteristic tests found in the learned tree: {len(same)} of 3 "
                 f"({', '.join(same) or 'none'}).")
    reintro = [x for x in f["no_spine"][1:] if x.startswith("in(")]
    if reintro:
        parts.append("(1) Fig. 2 tests `vPass(R)` in the root's no-branch without `in(R)`; in TILDE "
                     "a variable introduced in a node is not visible in its no-branch, so the learned "
                     "tree re-introduces the robot's place there (" +
                     ", ".join(f"`{x}`" for x in reintro) + ").")
    if f["extra_leaves"] or f["missing_leaves"]:
        miss = ", ".join(f"`{c}` ({n} training examples)" for c, n in f["missing_leaves"].items())
        parts.append("(2) Leaves: the learned tree has " +
                     (", ".join(f"`{c}`" for c in f["extra_leaves"]) or "no leaves") +
                     " that Fig. 2 lacks" + (f", and lacks Fig. 2's {miss}" if miss else "") +
                     ". The training buildings contain situations hotel h does not (rooms next to "
                     "the entrance hall, corridors next to the hall or to other corridors, "
                     "emergency exits), and a class with no training example cannot become a leaf.")
    if f["ties"]:
        parts.append("(3) Ties between equally good tests were broken by the order of the modes in "
                     "`navigation.s` (the first generated candidate wins): " +
                     "; ".join(f"`{t['chosen']}` tied with " + ", ".join(f"`{x}`" for x in t["tied"][:4])
                               + (f" and {len(t['tied']) - 4} more" if len(t["tied"]) > 4 else "")
                               for t in f["ties"]) + ".")
    else:
        parts.append("(3) No test was chosen by a tie-break: every split had a unique best value.")
    if f["impure_leaves"]:
        parts.append("(4) Impure leaves (minimal cases or no admissible test stopped the split): " +
                     "; ".join(f"`{x['leaf']}` {num(x['correct'])}/{num(x['total'])} (others: " +
                               ", ".join(f"{k} {v}" for k, v in x["others"].items()) + ")"
                               for x in f["impure_leaves"]) + ".")
    empty = [f"{k} {x['place']} ({x['label']})" for k, rows in r["comparison_rows"].items()
             for x in rows if not x["learned"]]
    if empty:
        parts.append("(5) Places where the fired leaf's action has no ground instance, so the learned "
                     "policy proposes nothing (the executor then falls back on its alternatives "
                     f"stack): {', '.join(empty)}.")
    unseen = [v for v in r["comparison"].values() if not v["trained_on"]]
    if unseen:
        n = sum(v["places"] for v in unseen)
        lo = sum(v["learned_optimal"] for v in unseen)
        fo = sum(v["fig2_optimal"] for v in unseen)
        parts.append(f"(6) On the {len(unseen)} buildings not trained on ({n} places), the learned "
                     f"policy proposes only optimal actions at {lo} places, Fig. 2's tree at {fo}.")
    return " ".join(parts)


def num(x: float) -> str:
    from relnav.tilde.tree import num as _num

    return _num(x)


if __name__ == "__main__":  # pragma: no cover
    import sys

    res = run(sys.argv[1] if len(sys.argv) > 1 else "results")
    print(res["tree"])
    print(res["program"])
