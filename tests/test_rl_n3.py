"""N3 on the real Botworld: priming, repeatability, export run by the T-R interpreter, CLI."""
from __future__ import annotations

import argparse
import json

import numpy as np
import pytest

from relnav.rl import botworld_rl as br
from relnav.rl.episodes import run_learning_episode, run_policy_episode, success_rate
from relnav.rl.export import program_text, prototype_rules, rules_policy
from relnav.rl.prototypes import PrototypeLearner
from relnav.sim.botworld import Botworld

SMALL = dict(prime_runs=2, continue_runs=10, block=5, eval_runs=10)


def _n3():
    from relnav.experiments import n3
    return n3


def test_nilsson_features_are_the_worlds_and_info_path_agrees():
    w = Botworld()
    rng = np.random.default_rng(0)
    for s in range(30):
        _, info = w.reset(seed=s)
        for _ in range(40):
            x = br.nilsson_features(w)
            np.testing.assert_array_equal(x, w.features())
            np.testing.assert_array_equal(x, br.nilsson_features(w, info))
            _, _, _, _, info = w.step(("move", "turn_ccw", "turn_cw")[int(rng.integers(3))])


def test_ideal_program_over_the_nine_inputs_solves_botworld():
    rate, _ = success_rate(Botworld(), br.ideal_policy, range(30), features=br.nilsson_features,
                           goal=br.goal)
    assert rate == 1.0


def test_stuck_detection_changes_no_outcome():
    w = Botworld()
    always_move = (lambda x: "move")
    for s in range(5):
        a = run_policy_episode(w, always_move, features=br.nilsson_features, goal=br.goal, seed=s)
        b = run_policy_episode(w, always_move, features=br.nilsson_features, goal=br.goal, seed=s,
                               stop_when_stuck=True)
        assert a.success == b.success is False
        assert b.stuck and b.steps < a.steps == 1000     # the bot ends against the arena wall


def test_greedy_evaluator_memoises_by_policy_table():
    w = Botworld()
    ev = br.GreedyEvaluator(w, range(8))
    r1 = ev(br.ideal_policy)
    r2 = ev(lambda x: br.ideal_policy(np.asarray(x)))          # same table, new function
    assert r1 == r2 and (ev.calls, ev.runs) == (2, 1)
    assert ev(lambda x: "move")[0] == 0.0 and ev.runs == 2
    direct = success_rate(w, br.ideal_policy, range(8), features=br.nilsson_features, goal=br.goal,
                          stop_when_stuck=False, memo=False)
    assert direct == r1


def test_priming_backwards_with_the_teacher_gives_every_prototype_a_rank():
    w = Botworld()
    ln = PrototypeLearner.nilsson(decay=0.1, random_duration=(1, 40), seed=1).reset_learning()
    log = br.prime_backwards(w, ln, np.random.default_rng(1), 2)
    assert [e["stage"] for e in log] == [s for s in br.PRIME_ORDER for _ in range(2)]
    assert all(e["success"] for e in log)           # the teacher always reaches the grab
    assert (ln.ranks_ > 0).all() and (ln.masses_ > 0).all()
    E = ln.index("E")
    assert ln.ranks_[E] == ln.ranks_.max()          # the goal's predecessor ranks highest


def test_n3_variant_is_seeded_and_repeatable():
    n3 = _n3()
    a = n3.run_variant("paper", 3, SMALL)
    b = n3.run_variant("paper", 3, SMALL)
    c = n3.run_variant("paper", 4, SMALL)
    assert a["table_final"] == b["table_final"] and a["curve"] == b["curve"]
    assert a["table_final"] != c["table_final"]
    assert a["success_before"] == 0.0 and a["success_primed"][0] >= 0.9
    assert min(p["greedy"] for p in a["curve"]) >= 0.9          # stable over continued learning
    assert a["export_agrees_on_all_512_inputs"]
    assert a["program_success_python"] == a["success_final"]


def test_no_teacher_variant_learns_nothing_in_a_few_runs():
    r = _n3().run_variant("no-teacher", 0, SMALL)
    assert r["protocol"]["prime_runs"] == 0 and r["success_final"][0] == 0.0
    assert all(row["rank"] == 0 for row in r["table_final"])


def test_exported_prototypes_run_in_the_interpreter_at_the_measured_rate(engine):
    from relnav.rl.tr_run import run_program
    w = Botworld()
    ln = PrototypeLearner.nilsson(decay=0.1, random_duration=(1, 40), seed=2).reset_learning()
    br.prime_backwards(w, ln, np.random.default_rng(2), 2)
    rules = prototype_rules(ln, digits=4)
    assert rules[0].name == "E"                      # highest rank first, right after the goal
    txt = program_text("n3_test", rules, br.FEATURE_NAMES, goal=("x1", 0.5), binary=True,
                       action_kinds={"grab": "ballistic"})
    seeds = range(100, 106)
    measured, _ = success_rate(w, rules_policy(rules), seeds, features=br.nilsson_features,
                               goal=br.goal)
    out = run_program(txt, "n3_test", Botworld(), br.nilsson_features, br.FEATURE_NAMES, seeds,
                      policy=rules_policy(rules), engine=engine)
    assert measured > 0.5
    assert out["success"] == measured and out["agree"] is True and out["ticks_compared"] > 0


def _cli(argv):
    from relnav.rl.cli import add_parser
    ap = argparse.ArgumentParser()
    add_parser(ap.add_subparsers(dest="cmd"))
    return ap.parse_args(argv)


def test_cli_prototypes_with_teacher(tmp_path, capsys):
    args = _cli(["rl", "--method", "prototypes", "--env", "botworld", "--teacher",
                 "--runs", "3", "--prime-runs", "1", "--eval-runs", "5", "--seed", "1",
                 "--out", str(tmp_path)])
    assert args.func(args) == 0
    out = json.loads((tmp_path / "rl_prototypes_botworld.json").read_text())
    assert out["success_before"] == 0.0 and out["episodes"] == 3
    assert len(out["table"]) == 7
    assert "tr_program(rl_prototypes)." in (tmp_path / "rl_prototypes_botworld.pl").read_text()
    assert "mass" in capsys.readouterr().out


def test_cli_rejects_prototypes_on_corner():
    from relnav.errors import InputError
    args = _cli(["rl", "--method", "prototypes", "--env", "corner"])
    with pytest.raises(InputError, match="botworld"):
        args.func(args)


@pytest.mark.parametrize("world", ["botworld", "corner"])
def test_cli_trnet_runs_and_is_seeded(world, tmp_path):
    def run(d):
        args = _cli(["rl", "--method", "trnet", "--env", world, "--teacher", "--runs", "4",
                     "--teacher-runs", "2", "--eval-runs", "3", "--seed", "5", "--out", str(d)])
        assert args.func(args) == 0
        return (d / f"rl_trnet_{world}.pl").read_text()
    p1, p2 = run(tmp_path / "a"), run(tmp_path / "b")
    assert p1 == p2 and "tr_rule(" in p1


def test_learning_episode_is_deterministic_given_seeds():
    def go():
        w = Botworld()
        ln = PrototypeLearner.nilsson(seed=9).reset_learning()
        return [run_learning_episode(w, ln, features=br.nilsson_features, goal=br.goal, seed=s,
                                     max_steps=200).steps for s in range(3)], ln.table()
    assert go() == go()


@pytest.mark.slow
def test_reproduce_n3_quick_writes_reports(tmp_path):
    n3 = _n3()
    res = n3.run(tmp_path, seed=0, jobs=1, quick=True)
    for f in ("n3.md", "n3.json", "n3.png", "n3_program.pl", "trnet.md", "trnet.json",
              "trnet.png"):
        assert (tmp_path / f).stat().st_size > 0, f
    md = (tmp_path / "n3.md").read_text()
    assert "Side by side with the paper" in md and "| E | grab |" in md
    assert "## Verdict" in (tmp_path / "trnet.md").read_text()
    assert res["quick"] and res["stable"]["paper"] in (True, False) and "prototypes" in res["headline"]
    rep = json.loads((tmp_path / "n3.json").read_text())
    assert rep["results"]["paper"]["interpreter"]["available"] is True
    labels = [r["label"] for r in json.loads((tmp_path / "trnet.json").read_text())["runs"]]
    assert any(lb.startswith("corner") for lb in labels) and any("tabular" in lb for lb in labels)


def test_n3_checks_report_rejected_programs_and_raise_on_bugs(monkeypatch, tmp_path):
    from relnav.experiments import n3_checks

    bad = "tr_program(p).\nrule(p, r1, (x1 >= ), grab).\n"   # a program Prolog cannot read
    res = n3_checks.run_in_interpreter(bad, [1], 10, None)
    assert res["available"] is False and res["reason"]

    def broken(*a, **kw):
        raise TypeError("a bug in the check")
    monkeypatch.setattr(n3_checks, "run_program_on_botworld", broken)
    with pytest.raises(TypeError):
        n3_checks.run_in_interpreter(bad, [1], 10, None)
    import relnav.rl.regression as regression
    monkeypatch.setattr(regression, "prolog_check", broken)
    with pytest.raises(TypeError):
        n3_checks.prolog_regression(bad, "", tmp_path)
