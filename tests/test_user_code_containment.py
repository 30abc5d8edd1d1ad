"""Whatever the code of a user's file raises is reported as that file's (issue 12, item 3).

Every call relnav makes into a data module is contained (relnav_bridge:user_call/1,
user_holds/1 or a catch/3 handing the exception to user_exception/2): a policy, an ACE
background, a domain's background rules.  An exception from that code, a resource error
included, is reported as ``FILE: the code of PRED ...``; a forged ``relnav_error/5`` is
never shown as relnav's own error.  prolog/tests/relnav_user_calls.plt checks statically
that no call into a data module goes around the containment.
"""
from __future__ import annotations

from pathlib import Path

import pytest

from relnav.bridge import get_engine
from relnav.cli import main
from relnav.errors import UserCodeError

ROOT = Path(__file__).resolve().parents[1]
POLICY = ROOT / "tests" / "fuzz" / "data" / "hotel_h.policy.pl"
ACE = ROOT / "tests" / "data" / "ace" / "mach"
SPOOF = "throw(relnav_error(input, '/etc/passwd', 1, \"spoofed error\", \"\"))"


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    err = capsys.readouterr().err
    return code, next((ln for ln in err.splitlines() if ": error: " in ln), err)


@pytest.fixture
def small_stack():
    """A 64 MB Prolog stack for the call, so that running out of it is quick."""
    eng = get_engine()
    old = eng.value("current_prolog_flag(stack_limit, L)", "L")
    eng.once("set_prolog_flag(stack_limit, L)", L=64_000_000)
    yield
    eng.once("set_prolog_flag(stack_limit, L)", L=old)


def _policy(tmp_path, clauses: str) -> Path:
    p = tmp_path / "p.pl"
    p.write_text(POLICY.read_text().replace("policy_leaf(Ex, 1)", clauses + "\npolicy_leaf(Ex, 1)", 1))
    return p


@pytest.mark.parametrize("body", ["grow(f(x))", "numlist(1, 100000000, L), length(L, _)"])
def test_a_policy_that_exhausts_the_stack_names_its_file(capsys, tmp_path, small_stack, body):
    p = _policy(tmp_path, f"policy_leaf(_, 1) :- {body}.\ngrow(X) :- grow(f(X)).")
    code, msg = run(capsys, "policy", "hotel_h", "--policy", p, "--at", "r5")
    assert code == 2
    assert msg.startswith(f"relnav: error: {p}: the code of ")
    assert "ran out of a Prolog resource" in msg and "Stack limit" in msg


def test_a_policy_head_over_the_procedure_arity_is_rejected_at_its_line(capsys, tmp_path):
    p = _policy(tmp_path, "ro(a, " + ", ".join(["b"] * 2000) + ").")
    code, msg = run(capsys, "policy", "hotel_h", "--policy", p, "--at", "r5")
    assert code == 2
    line = next(i for i, ln in enumerate(p.read_text().splitlines(), 1) if ln.startswith("ro(a, b"))
    assert f"{p}:{line}: ro/2001 has more arguments than a Prolog predicate may have" in msg
    assert "max_procedure_arity" not in msg and len(msg) < 300


def _ace(tmp_path, bg_extra: str) -> tuple[Path, Path, Path]:
    for ext in ("s", "kb", "bg"):
        (tmp_path / f"m.{ext}").write_text((ACE / f"mach.{ext}").read_text())
    bg = tmp_path / "m.bg"
    bg.write_text(bg.read_text() + bg_extra + "\n")
    return tmp_path / "m.s", tmp_path / "m.kb", bg


@pytest.mark.parametrize("clause", [
    f"replaceable(X) :- {SPOOF}.",                       # the last call: no frame of it is left
    f"replaceable(X) :- X == nothing, true ; {SPOOF}.",
])
def test_a_background_that_forges_a_relnav_error_is_reported_as_its_code(capsys, tmp_path, clause):
    s, kb, bg = _ace(tmp_path, clause)
    code, msg = run(capsys, "tilde", s, "--kb", kb, "--bg", bg)
    assert code == 2
    assert "/etc/passwd:1: spoofed error" not in msg
    assert msg.startswith(f"relnav: error: {bg}: the code of replaceable/1 raised relnav_error(")


def test_a_background_that_exhausts_the_stack_names_the_bg_file(capsys, tmp_path, small_stack):
    s, kb, bg = _ace(tmp_path, "worn(X) :- grow(f(X)).\ngrow(X) :- grow(f(X)).")
    code, msg = run(capsys, "tilde", s, "--kb", kb, "--bg", bg)
    assert code == 2
    assert msg.startswith(f"relnav: error: {bg}: the code of ") and "ran out of a Prolog resource" in msg


def test_a_background_type_error_still_means_not_covered(capsys, tmp_path):
    """Errors such as comparing an atom with a number decide "not covered", as documented."""
    s, kb, bg = _ace(tmp_path, "replaceable(X) :- X > 1.")
    code, _ = run(capsys, "tilde", s, "--kb", kb, "--bg", bg)
    assert code == 0


def test_a_domain_background_rule_that_throws_names_the_domain_file(tmp_path):
    from relnav.loading import NAVIGATION_DOMAIN, load_domain, read_world
    from relnav.mdp.grounding import ground

    text = NAVIGATION_DOMAIN.read_text()
    head = "lowest_floor(P, F) :-\n"
    assert head in text
    dom = tmp_path / "domain.pl"
    dom.write_text(text.replace(head, f"lowest_floor(_, _) :- {SPOOF}.\n" + head, 1))
    with pytest.raises(UserCodeError) as ei:
        ground(read_world("hotel_h"), domain=load_domain(dom))
    err = ei.value
    assert err.path == str(dom) and "/etc/passwd" not in str(err).split(" raised ")[0]
    assert str(err).startswith(f"{dom}: the code of lowest_floor/2 raised relnav_error(")



def test_a_query_in_a_data_module_attributes_its_error_to_the_users_predicate(tmp_path):
    eng = get_engine()
    p = tmp_path / "code.pl"
    p.write_text(f"helper(X) :- X > 0, {SPOOF}.\n")
    m = eng.new_module("code")
    eng.load_clauses(m, p, allowed=[("helper", 1)])
    with pytest.raises(UserCodeError) as ei:
        eng.query("helper(1)", module=m)
    assert ei.value.path == str(p) and str(ei.value).startswith(f"{p}: the code of helper/1 raised")
    assert eng.query("helper(0)", module=m) == []


def test_apply_on_a_users_predicate_is_contained(tmp_path):
    eng = get_engine()
    p = tmp_path / "code.pl"
    p.write_text(f"decide(X, _) :- X > 0, {SPOOF}.\ndecide(_, ok).\n")
    m = eng.new_module("code")
    eng.load_clauses(m, p, allowed=[("decide", 2)])
    assert eng.apply(m, "decide", [0]) == "ok"
    with pytest.raises(UserCodeError) as ei:
        eng.apply(m, "decide", [1])
    assert str(ei.value).startswith(f"{p}: the code of decide/2 raised relnav_error(")


#: relnav's own exception terms, thrown by the user's code: each is reported as the user's.
LOOKALIKES = ["relnav_user_exception(a,b,c)", "relnav_time_limit(1,a,b)", "relnav_time_limit(1,a,_)",
              "unwind(halt(3))", "relnav_limit(5,x)"]


@pytest.mark.parametrize("thrown", LOOKALIKES)
def test_a_policy_throwing_relnavs_own_exception_terms_is_reported_as_its_code(capsys, tmp_path, thrown):
    p = _policy(tmp_path, f"policy_leaf(_, 1) :- throw({thrown}).")
    code, msg = run(capsys, "policy", "hotel_h", "--policy", p, "--at", "r5")
    assert code == 2
    assert msg.startswith(f"relnav: error: {p}: the code of policy_leaf/2 raised {thrown[:9]}"), msg
    assert "exceeded" not in msg and "Traceback" not in msg


@pytest.mark.parametrize("thrown", LOOKALIKES)
def test_a_background_throwing_relnavs_own_exception_terms_is_reported_as_its_code(capsys, tmp_path,
                                                                                  thrown):
    s, kb, bg = _ace(tmp_path, f"replaceable(X) :- throw({thrown}).")
    code, msg = run(capsys, "tilde", s, "--kb", kb, "--bg", bg)
    assert code == 2
    assert msg.startswith(f"relnav: error: {bg}: the code of replaceable/1 raised {thrown[:9]}"), msg
    assert "exceeded" not in msg


def test_print_message_is_not_allowed_in_a_data_file(capsys, tmp_path):
    p = _policy(tmp_path, "policy_leaf(_, 1) :- print_message(error, format(\"x\", [])).")
    code, msg = run(capsys, "policy", "hotel_h", "--policy", p, "--at", "r5")
    assert code == 2 and "print_message(" in msg and "not allowed in data" in msg, msg


def test_user_code_throwing_inference_limit_exceeded_is_not_taken_for_the_limit(capsys, tmp_path):
    """call_with_inference_limit/3 answers inference_limit_exceeded for the engine's limit and
    for code that throws that atom; the bridge tells them apart by the inferences used, so a
    policy or background that throws it is reported as its code, and a real limit still blames
    the limit."""
    p = _policy(tmp_path, "policy_leaf(_, 1) :- throw(inference_limit_exceeded).")
    code, msg = run(capsys, "policy", "hotel_h", "--policy", p, "--at", "r5")
    assert code == 2
    assert msg.startswith(f"relnav: error: {p}: the code of policy_leaf/2 raised inference_limit_exceeded"), msg
    assert "inference limit of" not in msg
    s, kb, bg = _ace(tmp_path, "replaceable(X) :- throw(inference_limit_exceeded).")
    code, msg = run(capsys, "tilde", s, "--kb", kb, "--bg", bg)
    assert code == 2
    assert msg.startswith(f"relnav: error: {bg}: the code of replaceable/1 raised inference_limit_exceeded"), msg

    eng = get_engine()
    f = tmp_path / "code.pl"
    f.write_text("spin(X) :- spin(X).\nthrows(_) :- throw(inference_limit_exceeded).\n")
    m = eng.new_module("code")
    eng.load_clauses(m, f, allowed=[("spin", 1), ("throws", 1)])
    from relnav.errors import ResourceLimitError
    with pytest.raises(ResourceLimitError, match="inference limit of 10,000 exceeded"):
        eng.query("spin(1)", module=m, limit=10_000)
    with pytest.raises(UserCodeError, match="the code of throws/1 raised inference_limit_exceeded"):
        eng.query("throws(1)", module=m, limit=10_000)
    with pytest.raises(UserCodeError, match="the code of throws/1 raised inference_limit_exceeded"):
        eng.apply(m, "throws", [], limit=10_000)
