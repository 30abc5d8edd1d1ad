"""relnav tr run / demos / learn / check (relnav/tr/cli.py)."""
import argparse

import pytest

from relnav.loading import DOMAINS_DIR
from relnav.tr import cli

pytest.importorskip("relnav.bridge")


def parse(*argv):
    ap = argparse.ArgumentParser()
    cli.add_parser(ap.add_subparsers(dest="command"))
    return ap.parse_args(argv)


def test_run_check_demos_learn(tmp_path, capsys):
    hand = str(DOMAINS_DIR / "botworld_tr.pl")
    a = parse("tr", "run", hand, "--env", "botworld", "--seed", "1")
    assert a.func(a) == 0
    a = parse("tr", "check", hand, "--model", "botworld")
    assert a.func(a) == 0 and "regression property: holds" in capsys.readouterr().out
    a = parse("tr", "demos", "--env", "botworld", "--runs", "3", "--out", str(tmp_path / "d"))
    assert a.func(a) == 0
    out = tmp_path / "p.pl"
    a = parse("tr", "learn", "--demos", str(tmp_path / "d"), "--generalizer", "classifier",
              "--ballistic", "grab", "--out", str(out))
    assert a.func(a) == 0 and "tr_rule(learned, 1" in out.read_text()
    a = parse("tr", "run", str(out), "--env", "botworld", "--seed", "2", "--json")
    assert a.func(a) in (0, 1)


def test_bad_demo_file_names_the_line(tmp_path):
    from relnav.errors import InputError
    from relnav.tr.demos import read_demos
    (tmp_path / "a.csv").write_text("x,action\n1.0,move\nfoo,move\n2.0,goal\n")
    with pytest.raises(InputError, match=r"a.csv:3"):
        read_demos(tmp_path)


def test_demo_files_as_spreadsheets_and_pandas_write_them(tmp_path):
    """Blank lines (a trailing one too) are skipped, blanks after commas are not part of a
    field, CRLF line ends are read; errors name the line of the file, blank lines counted;
    an empty first header field (pandas' index) gets a hint."""
    from relnav.errors import InputError
    from relnav.tr.demos import read_demo

    plain = "x,y,action\n1.0,2.0,move\n3.0,4.0,goal\n"
    f = tmp_path / "a.csv"
    f.write_text(plain)
    ref, names = read_demo(f)
    for text in ("x, y, action\r\n1.0, 2.0, move\r\n3.0, 4.0, goal\r\n\r\n",
                 "\nx,y,action\n\n1.0,2.0,move\n3.0,4.0,goal\n\n\n"):
        f.write_bytes(text.encode())
        d, n = read_demo(f)
        assert n == names == ["x", "y"]
        assert d.actions == ref.actions and (d.X == ref.X).all() and (d.goal == ref.goal).all()
    f.write_text("x,y,action\n\n1.0,2.0,move\n\nfoo,4.0,goal\n")
    with pytest.raises(InputError, match=r"a\.csv:5: percept values must be numbers"):
        read_demo(f)
    f.write_text(",x,y,action\n0,1.0,2.0,move\n1,3.0,4.0,goal\n")
    with pytest.raises(InputError, match=r"a\.csv:1: a percept name in the header is empty "
                                         r"\(an index column, as pandas writes it"):
        read_demo(f)


def test_corner_world_run_on_both_simulators(capsys):
    pytest.importorskip("irsim")
    hand = str(DOMAINS_DIR / "corner_tr.pl")
    for sim in ("irsim", "own"):
        a = parse("tr", "run", hand, "--env", "corner", "--sim", sim, "--seed", "3", "--json")
        assert a.func(a) == 0
        assert '"in_corner": true' in capsys.readouterr().out


def test_convert_a_saved_policy(tmp_path, capsys):
    from relnav.navigation.treepolicy import learn_policy
    policy = tmp_path / "policy.pl"
    learn_policy(["hotel_h"]).save(policy)
    out = tmp_path / "nav.pl"
    a = parse("tr", "convert", str(policy), "--out", str(out), "--world", "hotel_h")
    assert a.func(a) == 0
    text = capsys.readouterr().out
    assert "decisions: 6/6 places agree" in text and "regression check against hotel_h" in text
    assert out.read_text().startswith("% T-R program converted")


MISSPELT = """tr_program(grab_bar).
tr_rule(grab_bar, 1, grabing, nil).
tr_rule(grab_bar, 2, (at_bar, facing_bar), ballistic(grab)).
tr_rule(grab_bar, 3, (facing_bar, \\+ blocked(x)), durative(move)).
tr_rule(grab_bar, 4, near, durative(turn_cw)).
tr_rule(grab_bar, 5, aggregate_all(count, on_midlin, N), durative(move)) .
tr_define(near, (on_midline ; close_to_bar)).
"""


def test_check_and_run_warn_about_atoms_that_are_no_percepts(tmp_path, capsys):
    prog = tmp_path / "misspelt.pl"
    prog.write_text(MISSPELT)
    want = [f"{prog}:2: grabing/0 in the condition of rule 1 of grab_bar",
            f"{prog}:4: blocked/1 in the condition of rule 3 of grab_bar",
            f"{prog}:6: on_midlin/0 in the condition of rule 5 of grab_bar",
            f"{prog}:7: close_to_bar/0 in the condition of the definition of near/0"]
    a = parse("tr", "check", str(prog), "--model", "botworld")
    a.func(a)
    err = [l for l in capsys.readouterr().err.splitlines() if l.startswith("warning: ")]
    assert len(err) == len(want)
    assert all(l.startswith("warning: " + w) for l, w in zip(err, want))
    assert all("is not a percept of the model" in l and "never holds" in l for l in err)
    a = parse("tr", "run", str(prog), "--env", "botworld", "--seed", "1", "--max-ticks", "20")
    a.func(a)
    err = [l for l in capsys.readouterr().err.splitlines() if l.startswith("warning: ")]
    assert len(err) == 4 and all("is not a percept of world botworld" in l for l in err)   # once
    hand = str(DOMAINS_DIR / "botworld_tr.pl")
    for argv in (("check", hand, "--model", "botworld"), ("run", hand, "--env", "botworld")):
        a = parse("tr", *argv)
        a.func(a)
        assert "warning" not in capsys.readouterr().err


def test_a_building_model_warns_against_the_domain_not_the_building(tmp_path, capsys):
    from relnav.tr.analysis import building_percepts, check_program, model_percepts
    from relnav.tr.program import load_programs_text
    from relnav.loading import load_domain, read_world
    from relnav.navigation.tr_program import navigation_model

    text = ("tr_program(nav).\ntr_rule(nav, 1, (in(P), main(P)), nil).\n"
            "tr_rule(nav, 2, (in(P), con(P, Q), vPass(Q)), durative(gotoRVP(P, Q))).\n"
            "tr_rule(nav, 3, (in(P), con(P, Q), hPas(Q)), durative(gotoRHP(P, Q))).\n")
    ps = load_programs_text(text, name="nav.pl")
    facts = navigation_model(read_world("office_a"), load_domain().actions)
    assert ("vPass", 1) not in model_percepts(facts)            # office_a has no stairs
    rep = check_program(ps, facts, percepts=building_percepts())
    assert [w.split(" in the")[0] for w in rep.warnings] == ["nav.pl:4: hPas/1"]
    assert "the navigation domain" in rep.warnings[0]


def test_percept_names_of_a_tick():
    from relnav.tr.analysis import percept_names
    assert percept_names({"at_bar": True, "x": 0.5, "seen": "door"}) == {
        ("at_bar", 0), ("val", 2), ("seen", 1)}
    assert percept_names(["at_bar"]) is None
