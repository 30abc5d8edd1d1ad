"""``relnav demo``: the main job prints hotel h's optimal actions, the learned tree and the E2 table."""
import re

from relnav.cli import main


def test_demo_prints_optimal_actions_tree_and_comparison(capsys, tmp_path):
    out_file = tmp_path / "policy.pl"
    assert main(["demo", "--runs", "2", "--out", str(out_file)]) == 0
    out = capsys.readouterr().out
    # hotel h: r5 -> r4, r4 -> r2 | r6 (ties), r2/r6 -> r1
    assert "r5 (ro): " in out and "optimal: gotoRHP(r5, r4)" in out
    assert "optimal: gotoHPVP(r4, r2) | gotoHPVP(r4, r6)" in out
    assert "optimal: gotoVPLC(r2, r1)" in out and "optimal: gotoVPLC(r6, r1)" in out
    # a learned tree in ACE's compact notation and its program
    assert "+--yes:" in out and "class([" in out
    assert out_file.exists() and "policy_leaf(" in out_file.read_text()
    rows = {m: re.search(rf"{re.escape(m)}.*?(\d+\.\d+) ± (\d+\.\d+)\s+(\d+)/(\d+)", out)
            for m in ("optimal path", "learned policy", "uninformed LRTA")}
    assert all(rows.values()), out
    mean = {m: float(r.group(1)) for m, r in rows.items()}
    # optimal is a lower bound of any run that reached the goal
    assert mean["optimal path"] <= mean["learned policy"]
    assert all(r.group(3) == r.group(4) for r in rows.values())  # every run reached the goal
