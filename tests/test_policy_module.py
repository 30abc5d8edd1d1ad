"""Policy files as Prolog modules: plain ``swipl`` use, the state check, and the safe reader.

A written policy's first term is ``:- module(policy_NAME, [...])``; the safe
reader accepts exactly that directive, first, in policy files only.
"""
import json
import shutil
import subprocess
from pathlib import Path

import pytest

from relnav.cli import main
from relnav.errors import InputError, UnsafeInputError
from relnav.loading import DOMAINS_DIR, load_domain, read_world, world_path
from relnav.navigation.treepolicy import (POLICY_EXPORTS, TreePolicy, learn_policy,
                                          policy_module_name)
from relnav.policies import default_policy_path

SWIPL = shutil.which("swipl")
needs_swipl = pytest.mark.skipif(SWIPL is None, reason="swipl is not on PATH")
#: A policy file written before policies were modules (no directive, old policy_action/2).
OLD = Path(__file__).parent / "data" / "navigation" / "e2_policy.pl"
STATE = "[in(r5), ro(r5), con(r5, r4), hPass(r4)]"
TWO = "[in(r5), ro(r5), con(r5, r4), hPass(r4), con(r5, r6), hPass(r6)]"


def swipl(goal: str, *files: Path) -> subprocess.CompletedProcess:
    """Run ``goal`` in a fresh plain swipl (no relnav code loaded); halts after it."""
    return subprocess.run([SWIPL, "-q", "-g", goal, "-t", "halt"], capture_output=True,
                          text=True, timeout=60, cwd=str(files[0].parent) if files else None)


def q(path: Path) -> str:
    return "'" + str(path).replace("\\", "\\\\").replace("'", "\\'") + "'"


@pytest.fixture(scope="module")
def policies(tmp_path_factory):
    """Two different learned policies saved as a.pl and hotel-b.pl."""
    d = tmp_path_factory.mktemp("policies")
    a = TreePolicy.from_file(default_policy_path()).save(d / "a.pl")
    b = learn_policy(["hotel_h"]).save(d / "hotel-b.pl")
    return a, b


def test_module_names():
    assert policy_module_name("a") == "policy_a"
    assert policy_module_name("hotel-b") == "policy_hotel_b"
    assert policy_module_name("policy_x") == "policy_x"


def test_saved_policy_is_a_module_named_after_its_file(policies):
    a, b = policies
    first = a.read_text(encoding="utf-8").splitlines()[0]
    assert first == f":- module(policy_a, [{', '.join(POLICY_EXPORTS)}])."
    text = b.read_text(encoding="utf-8")
    assert text.startswith(":- module(policy_hotel_b, [")
    assert "% Use it from SWI-Prolog: the file is the module policy_hotel_b." in text
    assert "?- use_module('hotel-b.pl')." in text
    for doc in ("in(P)", "con(P, N)", "floor(Q, F)", "policy_explain(+State, ?Action, -Rule)"):
        assert doc in text
    shipped = default_policy_path().read_text(encoding="utf-8")
    assert shipped.startswith(":- module(policy_default, [")


@needs_swipl
def test_plain_swipl_single_action_is_deterministic():
    p = default_policy_path()
    r = swipl(f"use_module({q(p)}), S = {STATE}, call_cleanup(policy_action(S, A), Det = true), "
              "(Det == true -> D = det ; D = nondet), print(A-D), nl")
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "gotoRHP(r5,r4)-det"
    assert r.stderr == ""


@needs_swipl
def test_plain_swipl_alternatives_on_backtracking():
    p = default_policy_path()
    r = swipl(f"use_module({q(p)}), S = {TWO}, "
              "call_cleanup(policy_action(S, _), Det = true), (var(Det) -> writeln(open) ; writeln(det)), "
              "findall(A, policy_action(S, A), As), print(As), nl")
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == ["open", "[gotoRHP(r5,r4),gotoRHP(r5,r6)]"]


@needs_swipl
def test_plain_swipl_explain_names_the_clause():
    p = default_policy_path()
    pol = TreePolicy.from_file(p)
    r = swipl(f"use_module({q(p)}), S = {STATE}, "
              "call_cleanup(policy_explain(S, A, policy_rule(N, T)), Det = true), "
              "Det == true, print(A), nl, print(N), nl, write(T), nl")
    assert r.returncode == 0, r.stderr
    action, n, text = r.stdout.strip().split("\n")
    assert action == "gotoRHP(r5,r4)"
    assert text == pol.rules[int(n)]
    assert pol.decide(_facts(STATE))[0] == int(n)


def _facts(text):
    from relnav.prolog_text import Compound

    out = []
    for part in text.strip("[]").split("), "):
        name, args = part.rstrip(")").split("(")
        out.append(Compound(name, tuple(a.strip() for a in args.split(","))))
    return out


@needs_swipl
def test_wrong_way_con_is_a_domain_error():
    p = default_policy_path()
    r = swipl(f"use_module({q(p)}), "
              "catch(policy_action([in(r5), ro(r5), con(r4, r5), hPass(r4)], _), "
              "error(E, _), (print(E), nl))")
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "domain_error(con_from(r5),con(r4,r5))"
    # and the same through policy_explain/3, and for a state without in/1
    r = swipl(f"use_module({q(p)}), "
              "catch(policy_explain([ro(r5), con(r5, r4), hPass(r4)], _, _), error(E, _), (print(E), nl))")
    assert r.stdout.startswith("domain_error(policy_state,")
    # uncaught, swipl prints a message that says what is wrong
    r = swipl(f"use_module({q(p)}), policy_action([in(r5), ro(r5), con(r4, r5), hPass(r4)], _)")
    assert "con(r4,r5)" in r.stderr and "robot's place" in r.stderr


@needs_swipl
def test_two_policies_in_one_swipl(policies):
    a, b = policies
    goal = (f"S = {STATE}, policy_a:policy_action(S, A), policy_hotel_b:policy_action(S, B), "
            "policy_a:policy_rule(1, T), print(A), nl, print(B), nl, write(T), nl")
    r = swipl(f"use_module({q(a)}), use_module({q(b)}), " + goal, a)
    assert r.returncode == 0, r.stderr
    assert "Redefined static procedure" not in r.stderr
    lines = r.stdout.strip().split("\n")
    assert lines[:2] == ["gotoRHP(r5,r4)", "gotoRHP(r5,r4)"]
    assert lines[2] == TreePolicy.from_file(a).rules[1]
    # loading without importing (the header's advice) is silent
    r = swipl(f"use_module({q(a)}, []), use_module({q(b)}, []), " + goal, a)
    assert r.returncode == 0 and r.stderr == ""
    assert r.stdout.strip().split("\n")[:2] == ["gotoRHP(r5,r4)", "gotoRHP(r5,r4)"]
    assert a.read_text() != b.read_text()


# -- the safe reader --------------------------------------------------------------------------
def _with(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def test_reader_accepts_the_leading_directive_in_policy_files_only(tmp_path):
    from relnav.bridge import get_engine

    eng = get_engine()
    p = _with(tmp_path, "p.pl", "% a comment first is fine\n:- module(policy_p, [f/1, g/1]).\n"
                                "f(a).\ng(X) :- f(X).\n")
    terms = eng.read_file(p, allow_clauses=True, allowed=[("f", 1)], policy_module=True)
    assert [t.line for t in terms] == [3, 4]                 # the directive is not a clause
    with pytest.raises(UnsafeInputError) as e:
        eng.read_file(p, allow_clauses=True)                  # not read as a policy
    assert e.value.line == 2 and str(p) in str(e.value) and "directive" in e.value.message


@pytest.mark.parametrize("text, line, what", [
    ("f(a).\n:- module(policy_p, [f/1]).\n", 2, "only as the first term"),
    (":- module(policy_p, [f/1]).\nf(a).\n:- module(policy_q, [f/1]).\n", 3, "only as the first term"),
    (":- module(policy_p, [f/1]).\n:- initialization(halt).\nf(a).\n", 2, "directive rejected"),
    (":- dynamic f/1.\nf(a).\n", 1, "directive rejected"),
    ("f(a).\n?- f(a).\n", 2, "directive rejected"),
    (":- use_module(library(lists)).\nf(a).\n", 1, "directive rejected"),
])
def test_reader_rejects_other_directives_in_policy_files(tmp_path, text, line, what):
    from relnav.bridge import get_engine

    p = _with(tmp_path, "p.pl", text)
    with pytest.raises(UnsafeInputError) as e:
        get_engine().read_file(p, allow_clauses=True, policy_module=True)
    assert e.value.line == line and e.value.path == str(p) and what in e.value.message


@pytest.mark.parametrize("text, what", [
    (":- module(policy_p, [f/1, h/2]).\nf(a).\n", "h/2"),
    (":- module(\"p\", [f/1]).\nf(a).\n", "atom"),
    (":- module(policy_p, [f]).\nf(a).\n", "Name/Arity"),
    (":- module(policy_p, f/1).\nf(a).\n", "Name/Arity"),
])
def test_reader_checks_the_directive(tmp_path, text, what):
    from relnav.bridge import get_engine

    p = _with(tmp_path, "p.pl", text)
    with pytest.raises(InputError) as e:
        get_engine().read_file(p, allow_clauses=True, policy_module=True)
    assert e.value.line == 1 and what in e.value.message


def test_loader_rejects_a_module_directive_later_in_a_policy(tmp_path):
    text = default_policy_path().read_text(encoding="utf-8")
    lines = text.split("\n")
    k = next(i for i, l in enumerate(lines) if l.startswith("policy_rule(1,"))
    lines.insert(k, ":- module(policy_again, [policy_action/2]).")
    p = _with(tmp_path, "late.pl", "\n".join(lines))
    with pytest.raises(UnsafeInputError) as e:
        TreePolicy.from_file(p)
    assert e.value.line == k + 1 and e.value.path == str(p)


MODULE = ":- module(policy_x, []).\n"


def test_module_directive_rejected_in_world_files(tmp_path):
    src = world_path("hotel_h").read_text(encoding="utf-8")
    p = _with(tmp_path, "w.pl", MODULE + src)
    with pytest.raises(UnsafeInputError) as e:
        read_world(p)
    assert e.value.line == 1 and e.value.path == str(p)


def test_module_directive_rejected_in_domain_files(tmp_path):
    src = (DOMAINS_DIR / "navigation.pl").read_text(encoding="utf-8")
    p = _with(tmp_path, "d.pl", MODULE + src)
    with pytest.raises(UnsafeInputError) as e:
        load_domain(p)
    assert e.value.line == 1 and e.value.path == str(p)


def test_module_directive_rejected_in_tr_programs(tmp_path):
    from relnav.tr.program import load_programs

    src = (DOMAINS_DIR / "botworld_tr.pl").read_text(encoding="utf-8")
    p = _with(tmp_path, "t.pl", MODULE + src)
    with pytest.raises(UnsafeInputError) as e:
        load_programs(p)
    assert e.value.line == 1 and e.value.path == str(p)


def test_module_directive_rejected_in_ace_files(tmp_path):
    from relnav.tilde.data import Dataset
    from relnav.tilde.settings import read_settings

    ace = Path(__file__).parent / "data" / "ace"
    s = _with(tmp_path, "q.s", MODULE + (ace / "quirks.s").read_text(encoding="utf-8"))
    with pytest.raises(UnsafeInputError) as e:
        read_settings(s)
    assert e.value.line == 1 and e.value.path == str(s)
    shutil.copy(ace / "quirks.s", tmp_path / "k.s")
    shutil.copy(ace / "quirks.bg", tmp_path / "k.bg")
    kb = _with(tmp_path, "k.kb", MODULE + (ace / "quirks.kb").read_text(encoding="utf-8"))
    with pytest.raises(UnsafeInputError) as e:
        Dataset.from_ace(tmp_path / "k.s", kb=kb)
    assert e.value.line == 1 and e.value.path == str(kb)


def test_old_and_new_policy_files_decide_alike(policies):
    a, _ = policies
    old, new = TreePolicy.from_file(OLD), TreePolicy.from_file(a)
    facts = _facts(STATE)
    assert [str(x) for x in new.actions(facts)] == [str(x) for x in old.actions(facts)]
    assert [(x.name, x.args) for x in new.actions(facts)] == [("gotoRHP", ("r5", "r4"))]


def test_python_decide_checks_the_state():
    pol = TreePolicy.from_file(default_policy_path())
    with pytest.raises(InputError, match=r"con\(r4, ?r5\)"):
        pol.actions(_facts("[in(r5), ro(r5), con(r4, r5), hPass(r4)]"))
    with pytest.raises(InputError, match="exactly one in"):
        pol.actions(_facts("[ro(r5), con(r5, r4), hPass(r4)]"))


# -- the CLI with new and old files -----------------------------------------------------------
@pytest.mark.parametrize("which", ["new", "old"])
def test_cli_policy_and_navigate(capsys, policies, which):
    f = str(policies[0] if which == "new" else OLD)
    assert main(["policy", "hotel_h", "--policy", f, "--at", "r5", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["alternatives"] == ["r4"] and out["leaf"] >= 1 and out["clause"]
    assert main(["navigate", "hotel_h", "--policy", f, "--start", "r5", "--json"]) == 0
    nav = json.loads(capsys.readouterr().out)
    assert nav["reached"] and nav["path"][0] == "r5"


def test_a_tilde_model_given_as_a_policy_is_named_as_such(tmp_path):
    from relnav.errors import InputError
    from relnav.navigation.treepolicy import TreePolicy

    model = tmp_path / "model.pl"
    model.write_text(":- dynamic triangle/2.\nbongard(A, pos) :- triangle(A, _), !.\nbongard(_, neg).\n")
    with pytest.raises(InputError, match=r"model\.pl:1: directive rejected .*; the file defines no policy_leaf/2, "
                                         r"so it is not a policy program"):
        TreePolicy.from_file(model)
