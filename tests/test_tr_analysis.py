"""Regression property and completeness checks (prolog/relnav_tr.pl)."""
from pathlib import Path

import pytest

from relnav.errors import InputError
from relnav.tr.analysis import check_program, load_model
from relnav.tr.program import load_programs, load_programs_text

pytest.importorskip("relnav.bridge")
DOMAINS = Path(__file__).resolve().parent.parent / "relnav" / "domains"
PROGRAM = DOMAINS / "botworld_tr.pl"
MODEL = DOMAINS / "botworld_model.pl"


def test_bar_grabbing_tree_has_the_regression_property_and_is_complete():
    rep = check_program(load_programs(PROGRAM), MODEL)
    assert rep.regression_ok, rep.text()
    assert rep.complete and not rep.unchecked


def test_planted_violation_is_found_and_named():
    text = PROGRAM.read_text().replace(
        "tr_rule(grab_bar, 6, facing_midline, durative(move)).",
        "tr_rule(grab_bar, 6, facing_midline, durative(turn_cw)).")
    rep = check_program(load_programs_text(text), MODEL)
    assert rep.violating_rules() == [6]
    v = rep.violations[0]
    assert v.reason == "no_higher" and v.successor_rule == 6 and v.line is not None
    assert "rule 6" in rep.text()


def test_inapplicable_action_and_incompleteness():
    rep = check_program(load_programs_text("""
        tr_program(p).
        tr_rule(p, 1, grabbing, nil).
        tr_rule(p, 2, (at_bar, facing_bar), ballistic(grab)).
        tr_rule(p, 3, on_midline, durative(move)).
        tr_rule(p, 4, facing_midline, durative(move)).
        """), MODEL)
    assert 3 in rep.violating_rules()
    assert any(v.reason == "inapplicable" for v in rep.violations if v.rule == 3)
    assert not rep.complete
    assert ("all", ()) in rep.uncovered and ("reachable", ()) in rep.uncovered


def test_model_file_is_validated(tmp_path):
    bad = tmp_path / "m.pl"
    bad.write_text("fluent(a).\nteleport(a).\n")
    with pytest.raises(InputError, match=r"m.pl:2"):
        load_model(bad)


def test_explicit_state_model_file(tmp_path):
    """A relational model given as explicit states and transitions (file format)."""
    m = tmp_path / "corridor.pl"
    m.write_text("state(a, [in(a), con(a, b)]).\nstate(b, [in(b), con(b, a), goal(b)]).\n"
                 "next(a, go(a, b), b).\nnext(b, go(b, a), a).\n")
    ok = load_programs_text("""tr_program(p).
        tr_rule(p, 1, (in(X), goal(X)), nil).
        tr_rule(p, 2, (in(X), con(X, Y)), durative(go(X, Y))).""")
    rep = check_program(ok, m)
    assert rep.regression_ok and rep.complete
    bad = load_programs_text("""tr_program(p).
        tr_rule(p, 1, (in(X), goal(X)), nil).
        tr_rule(p, 2, in(a), durative(go(a, a))).""")
    rep = check_program(bad, m)
    assert rep.violating_rules() == [2] and rep.violations[0].reason == "inapplicable"
    mixed = tmp_path / "mixed.pl"
    mixed.write_text("fluent(x).\nstate(a, [x]).\n")
    with pytest.raises(InputError, match="mixes"):
        load_model(mixed)
