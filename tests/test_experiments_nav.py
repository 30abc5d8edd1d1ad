"""E2-E4 drivers in small configurations: files written, the protocol's invariants, determinism.

The numbers of these configurations are not the experiments' (``relnav reproduce e2|e3|e4``
without ``--quick`` gives those); what is checked here holds for any configuration.
"""
import json

import numpy as np
import pytest

from relnav.errors import InputError
from relnav.experiments import common, e2, e3, e4
from relnav.experiments import cli as experiments_cli
from relnav.experiments.reproduce import EXPERIMENTS, run_experiment


def load(path):
    return json.loads(path.read_text(encoding="utf-8"))


def test_normalised_success_and_seeds():
    # two runs: optimal 2 reached in 4 steps, optimal 3 not reached
    curve = common.normalised_success([2, 3], [4, 30], [True, False], [0, 3, 4, 100])
    assert curve == [0.0, 0.0, 0.25, 0.25]
    assert common.normalised_success([2], [0], [True], [0]) == [1.0]
    assert common.derive_seed(1, 2, 3) == common.derive_seed(1, 2, 3) != common.derive_seed(1, 3, 2)
    a, b = common.rng(5, 1).random(3), common.rng(5, 1).random(3)
    assert np.array_equal(a, b)
    t = common.welch([1, 2, 3, 4], [10, 11, 12, 14])
    assert t["p"] < 0.01 and t["n_a"] == 4
    assert common.welch([1, 1], [1, 1])["p"] is None


@pytest.fixture(scope="module")
def e2_quick(tmp_path_factory):
    """``relnav reproduce e2 --quick --seed 3 --jobs 1`` once for the E2 tests."""
    from relnav.cli import main

    out = tmp_path_factory.mktemp("e2")
    assert main(["reproduce", "e2", "--quick", "--seed", "3", "--out", str(out), "--jobs", "1"]) == 0
    return out


def test_e2_quick_files_protocol_and_determinism(e2_quick, tmp_path):
    for f in ("e2.md", "e2.json", "e2.png", "e2_policy.pl"):
        assert (e2_quick / f).stat().st_size > 0
    d = load(e2_quick / "e2.json")
    m = d["methods"]
    n_starts = len(d["starts"])
    assert m["optimal"]["runs"] == n_starts and m["policy"]["runs"] == 2 * n_starts
    assert m["optimal"]["mean"] <= m["policy"]["mean"] < m["lrta"]["mean"]
    # optimal never loses to anything, run by run
    opt = {r[1]: r[3] for r in d["runs"] if r[0] == "optimal"}
    assert all(r[3] >= opt[r[1]] for r in d["runs"] if r[4])
    assert d["policy_kind"] == "learned"
    assert "LRTA*" in (e2_quick / "e2.md").read_text()
    # same seed, same results (except timing), with 2 worker processes instead of 1
    s = e2.run(tmp_path, seed=3, jobs=2, quick=True)
    assert "optimal" in s["headline"]
    assert common.strip_timing(load(tmp_path / "e2.json")) == common.strip_timing(d)


def test_e2_matches_relnav_compare(e2_quick, capsys):
    from relnav.cli import main

    d = load(e2_quick / "e2.json")
    assert main(["compare", "e2_test", "--policy", str(e2_quick / "e2_policy.pl"),
                 "--runs", "2", "--seed", "3", "--json"]) == 0
    c = json.loads(capsys.readouterr().out)
    for k in ("optimal", "policy", "lrta", "random"):
        assert c[k]["mean"] == pytest.approx(d["methods"][k]["mean"])
        assert c[k]["reached"] == d["methods"][k]["reached"]


def test_e2_demo_text():
    text = e2.demo(runs=1)
    assert "in(" in text and "uninformed LRTA*" in text and "3.1 ± 0.99" in text


@pytest.mark.slow
def test_e3_small_protocol(tmp_path):
    cfg = {"n_hotels": 2, "restarts": 2, "budgets": 20, "cache": True}
    e3.run(tmp_path, seed=2, config=cfg)
    d = load(tmp_path / "e3.json")
    assert len(d["hotels"]) == 2 and all(len(h["starts"]) == 2 for h in d["hotels"])
    for m in e3.METHODS:
        c = d["curves"][m]
        assert len(c) == 21 and all(a <= b + 1e-12 for a, b in zip(c, c[1:]))  # non-decreasing in j
        assert d["summary"][m]["runs"] == 4
    assert d["curves"]["optimal"][-1] == 1.0
    assert max(d["curves"][m][-1] for m in e3.METHODS) == 1.0
    assert d["demonstrations"]["optimal"]["length_ratio_mean"] == 1.0
    assert d["demonstrations"]["handdrawn"]["length_ratio_mean"] > 1.2
    assert d["timing"]["folds_from_cache"] == 0
    # every leave-one-out policy is saved with the key of its training data for reuse (E4)
    keys = sorted(p.stem for p in (tmp_path / "e3_policies").glob("*.key"))
    assert keys == sorted(f"{k}_hotel{i:02d}" for k in e3.KINDS for i in range(2))


def test_e3_policy_cache_key_covers_the_learner_and_the_policy_writer(tmp_path, monkeypatch):
    from relnav.loading import PACKAGE_DIR

    files = e3._learner_files()
    assert PACKAGE_DIR / "navigation" / "treepolicy.py" in files
    assert any(f.parent.name == "tilde" for f in files)
    # the digest follows the files' contents
    a, b = tmp_path / "treepolicy.py", tmp_path / "x.py"
    a.write_text("one"), b.write_text("two")
    monkeypatch.setattr(e3, "_learner_files", lambda: [a, b])
    before = e3._learner_sources()
    a.write_text("one, changed")
    assert e3._learner_sources() != before


def test_e4_small_protocol(tmp_path):
    cfg = {"n_hotels": 2, "pool": 3, "levels": [0.0, 1.0], "runs": 3, "paired_sets": 1, "cache": False}
    e4.run(tmp_path, seed=1, config=cfg)
    d = load(tmp_path / "e4.json")
    # per start: LRTA* (twice: its own seeds, the last level's), no advice, 2 levels x 2
    # strategies x 2 executors (paper, bounded), and one extra paired seed set (LRTA*, bounded S1)
    assert d["n_runs"] == 2 * 3 * (2 * 2 * 2 + 3 + 2)
    # noise 0: both strategies are the noise-free executor, run by run
    rows = {(r[0], r[1], r[2], r[3]): r for r in d["runs"]}
    for h in range(2):
        for r in range(3):
            a, b = rows[("strategy0", 0.0, h, r)], rows[("strategy1", 0.0, h, r)]
            assert a[5:] == b[5:] and a[7] == 0
            # noise 1: every place entered for the first time after being seen is inconsistent
            assert rows[("strategy1", 1.0, h, r)][7] > 0 or rows[("strategy1", 1.0, h, r)][5] <= 1
    assert d["curves"]["strategy0"][0] == d["curves"]["strategy1"][0]
    assert set(d["curves"]) == {"strategy0", "strategy1", "bounded_strategy0", "bounded_strategy1"}
    assert all(len(c) == 2 for c in d["curves"].values())
    # noise 0, same seeds: the bounded executor follows these learned policies as the paper's does
    assert d["curves"]["bounded_strategy1"][0] == d["curves"]["strategy1"][0]
    assert 0 < d["lrta"]["normalised_success"] <= 1 and 0 < d["noadvice"]["normalised_success"] <= 1
    assert (tmp_path / "e4.png").stat().st_size > 0 and "Strategy 1" in (tmp_path / "e4.md").read_text()
    assert "bounded executor" in (tmp_path / "e4.md").read_text()
    # the target: bounded S1 at the highest level against LRTA* with the same seeds, run by run
    t = d["target"]
    assert t["bounded_strategy1"] == d["curves"]["bounded_strategy1"][-1]
    assert t["lrta_same_seeds"] == d["lrta_paired"]["normalised_success"]
    assert t["pass"] == (t["paired_difference"]["mean"] >= 0)
    assert t["paired_difference"]["runs"] == 2 * 3 * 2
    extra = [r for r in d["runs"] if r[0].startswith("extra_")]
    assert len(extra) == 2 * 2 * 3 and {r[1] for r in extra} == {1.0}


def test_experiment_registry():
    assert EXPERIMENTS[:4] == ("e1", "e2", "e3", "e4")
    assert experiments_cli.EXPERIMENTS == EXPERIMENTS
    with pytest.raises(InputError, match="unknown experiment"):
        run_experiment("nope", None)


def test_e2_simulated_robot_rows(e2_quick):
    pytest.importorskip("pyrobosim")
    d = load(e2_quick / "e2.json")
    rows = e2._robot_task(("e2_test", str(e2_quick / "e2_policy.pl"), ["i1"], 3))
    assert [r[0] for r in rows] == list(e2.ROBOT_METHODS) and all(r[5] for r in rows)
    summ = e2._robot_summary(rows, 0.0, [tuple(r) for r in d["runs"]])
    assert summ["same_steps"] is True
    assert summ["optimal"]["metres_mean"] <= summ["policy"]["metres_mean"] <= summ["lrta"]["metres_mean"]
