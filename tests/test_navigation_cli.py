"""``relnav navigate``, ``compare``, ``import``, ``generate``, ``sketch`` end to end (in-process)."""
import json
from pathlib import Path

import pytest

from relnav.cli import main
from relnav.loading import read_world
from relnav.navigation import optimal_steps

DATA = Path(__file__).parent / "data" / "indoorgml"
POL = "builtin:label-preference"


def run_json(capsys, argv):
    rc = main(argv)
    return rc, json.loads(capsys.readouterr().out)


def test_navigate_json_and_exit_code(capsys, tmp_path):
    rc, out = run_json(capsys, ["navigate", "office_fig3", "--policy", POL, "--start", "s",
                                "--seed", "3", "--json"])
    assert rc == 0 and out["reached"] is True
    assert out["steps"] == len(out["path"]) - 1 and out["path"][0] == "s" and out["path"][-1] == "e"
    assert out["optimal_steps"] == 3 and out["trace"][0]["place"] == "s"
    for m in ("lrta", "optimal", "random"):
        rc, o = run_json(capsys, ["navigate", "office_fig3", "--method", m, "--start", "o",
                                  "--json"])
        assert rc == 0 and o["reached"] and o["method"] == m
    # a goal that cannot be reached: exit code 1, reached false, within the step limit
    w = tmp_path / "cut.pl"
    w.write_text("ro(a). hPass(b). ro(c). main(g). con(a, b). con(b, c).\n")
    rc, out = run_json(capsys, ["navigate", str(w), "--policy", POL, "--start", "a",
                                "--max-steps", "50", "--json"])
    assert rc == 1 and out["reached"] is False and out["steps"] <= 50
    assert sorted(set(out["path"])) == ["a", "b", "c"]


def test_navigate_same_seed_same_json(capsys):
    argv = ["navigate", "e2_test", "--policy", "builtin:all-neighbours", "--start", "r6",
            "--json"]
    outs = [run_json(capsys, argv + ["--seed", str(s)])[1] for s in (5, 5, 6, 7, 8)]
    assert outs[0] == outs[1]
    assert len({tuple(o["path"]) for o in outs[1:]}) > 1  # the seed matters


def test_compare_json(capsys):
    argv = ["compare", "office_fig3", "--policy", POL, "--runs", "3", "--seed", "1", "--json"]
    rc, out = run_json(capsys, argv)
    assert rc == 0
    w = read_world("office_fig3")
    starts = [p for p in w.places if p != "e"]
    for m in ("optimal", "policy", "lrta", "random"):
        r = out[m]
        assert set(r) == {"mean", "sd", "reached", "runs", "per_start"}
        assert set(r["per_start"]) == set(starts)
        assert r["runs"] == (len(starts) if m == "optimal" else 3 * len(starts))
    d = optimal_steps(w)
    assert out["optimal"]["per_start"] == {s: float(d[s]) for s in starts}
    assert out["optimal"]["mean"] <= out["policy"]["mean"] < out["lrta"]["mean"]
    assert out["policy_vs_lrta"]["p"] < 0.05
    assert run_json(capsys, argv)[1] == out
    rc, rooms = run_json(capsys, ["compare", "office_fig3", "--policy", POL, "--runs", "1",
                                  "--starts", "rooms", "--json"])
    assert set(rooms["policy"]["per_start"]) == {p for p in w.places if w.labels[p] == "ro"}
    rc, some = run_json(capsys, ["compare", "office_fig3", "--policy", POL, "--runs", "2",
                                 "--starts", "s,o", "--json"])
    assert set(some["lrta"]["per_start"]) == {"s", "o"}


def test_compare_text_and_errors(capsys):
    assert main(["compare", "office_fig3", "--policy", POL, "--runs", "2"]) == 0
    text = capsys.readouterr().out
    assert "policy vs LRTA*" in text and "optimal" in text
    assert main(["compare", "office_fig3", "--policy", POL, "--starts", "s,nowhere"]) == 2
    assert "nowhere" in capsys.readouterr().err
    # no --policy: the policy shipped with relnav, followed by the bounded executor
    assert main(["navigate", "office_fig3", "--start", "s", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["reached"] is True
    with pytest.raises(SystemExit) as exc:
        main(["navigate", "office_fig3", "--start", "s", "--executor", "nosuch"])
    assert exc.value.code == 2 and "--executor" in capsys.readouterr().err
    assert main(["navigate", "office_fig3", "--policy", "missing.pl", "--start", "s"]) == 2
    assert "missing.pl" in capsys.readouterr().err


def test_import_indoorgml_end_to_end(capsys, tmp_path):
    out = tmp_path / "clean.pl"
    assert main(["import", "indoorgml", str(DATA / "clean.gml"), "--out", str(out)]) == 0
    assert "wrote world clean: 9 places" in capsys.readouterr().out
    w = read_world(out)
    assert len(w.labels) == 9 and w.goals() == ["S_lobby"]
    rc, nav = run_json(capsys, ["navigate", str(out), "--policy", POL, "--start", "S_r3",
                                "--json"])
    assert rc == 0 and nav["reached"] and nav["steps"] == 4
    # a label mapping file adds to the default mapping
    m = tmp_path / "map.json"
    m.write_text(json.dumps({"entrance hall": "ro", "stairs": "main"}))
    out2 = tmp_path / "mapped.pl"
    assert main(["import", "indoorgml", str(DATA / "clean.gml"), "--labels", str(m), "--out", str(out2)]) == 0
    w2 = read_world(out2)
    assert w2.labels["S_lobby"] == "ro" and w2.labels["S_stairs"] == "main"
    capsys.readouterr()
    # the broken file imports with warnings naming file and line; the unrepairable one is rejected
    out3 = tmp_path / "broken.pl"
    assert main(["import", "indoorgml", str(DATA / "broken.gml"), "--out", str(out3)]) == 0
    err = capsys.readouterr().err
    assert "relnav: warning:" in err and "broken.gml" in err and "(line " in err
    assert "cannot reach" in err
    out4 = tmp_path / "reject.pl"
    assert main(["import", "indoorgml", str(DATA / "reject.gml"), "--out", str(out4)]) == 2
    err = capsys.readouterr().err
    assert "reject.gml:" in err and "T_far" in err
    assert not out4.exists()


def test_generate_and_sketch(capsys, tmp_path):
    out = tmp_path / "b.pl"
    assert main(["generate", "--places", "40", "--floors", "2", "--seed", "4", "--out", str(out)]) == 0
    w = read_world(out)
    assert len(w.labels) == 40 and set(w.floors) == set(w.labels)
    capsys.readouterr()
    start = w.start
    assert main(["sketch", str(out), "--start", start, "--seed", "1", "--runs", "3"]) == 0
    text = capsys.readouterr().out
    assert start in text


def test_generate_whole_corridors(tmp_path):
    out = tmp_path / "c.pl"
    assert main(["generate", "--places", "60", "--floors", "2", "--seed", "4", "--corridors", "corridors",
                 "--out", str(out)]) == 0
    w = read_world(out)
    assert len(w.labels) == 60
    assert sorted(p for p in w.labels if "_s" in p and w.labels[p] == "hPass") == ["f0_s", "f1_s"]
