"""User code cannot write into relnav's output, pass for relnav's errors, hang or end the process.

Each case runs ``relnav navigate --json`` (a subprocess, as a user would) with a policy
file whose first ``policy_leaf/2`` clause does something hostile and then fails, so
that without containment the run would go on and succeed.
"""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

POLICY = Path(__file__).resolve().parent.parent / "docs" / "results" / "e1_policy.pl"


def _policy(tmp_path, body: str) -> Path:
    """The policy with a first ``policy_leaf/2`` clause running ``body``, on line 2 (after the
    policy's module directive)."""
    head, rest = POLICY.read_text(encoding="utf-8").split("\n", 1)
    assert head.startswith(":- module(")
    p = tmp_path / "policy.pl"
    p.write_text(f"{head}\npolicy_leaf(_, 0) :- {body}, fail.\n{rest}", encoding="utf-8")
    return p


def _navigate(policy: Path, **env):
    e = dict(os.environ, **env)
    return subprocess.run([sys.executable, "-m", "relnav.cli", "navigate", "hotel_h",
                           "--policy", str(policy), "--json"],
                          capture_output=True, text=True, timeout=120, env=e)


def test_clean_policy_baseline(tmp_path):
    r = _navigate(_policy(tmp_path, "true"))
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["reached"] is True


def test_printing_policy_does_not_corrupt_json(tmp_path):
    r = _navigate(_policy(tmp_path, "writeln('{\"garbage\": 1}')"))
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)                 # the whole of stdout is relnav's JSON
    assert out["reached"] is True and "garbage" not in r.stdout and "garbage" not in r.stderr


def test_print_message_is_refused(tmp_path):
    """print_message/2 runs the message system's hooks: a policy may not call it."""
    r = _navigate(_policy(tmp_path, "print_message(error, format(\"fake failure\", []))"))
    assert r.returncode == 2, r.stderr
    assert "clause body calls print_message(" in r.stderr and "not allowed in data" in r.stderr
    assert "ERROR" not in r.stderr and "Traceback" not in r.stderr


def test_spoofed_relnav_error_names_the_users_file(tmp_path):
    pol = _policy(tmp_path, "throw(relnav_error(input, '/etc/passwd', 1, \"spoofed error\", \"\"))")
    r = _navigate(pol)
    assert r.returncode != 0 and r.stdout == ""
    assert "Traceback" not in r.stderr
    assert "/etc/passwd:1: spoofed error" not in r.stderr
    assert str(pol) in r.stderr and "the code of policy_leaf/2 raised relnav_error(" in r.stderr


def test_abort_is_reported_as_the_users(tmp_path):
    pol = _policy(tmp_path, "abort")
    r = _navigate(pol)
    assert r.returncode != 0 and r.stdout == "" and "Traceback" not in r.stderr
    assert str(pol) in r.stderr and "abort" in r.stderr


def test_sleep_in_a_policy_is_rejected_when_read(tmp_path):
    """sleep/1 does not belong in data: the safe reader rejects it (the wall-clock limit that
    ends a sleeping call is tested on the engine in test_bridge.py)."""
    pol = _policy(tmp_path, "sleep(100000)")
    r = _navigate(pol, RELNAV_TIME_LIMIT="1")
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert f"{pol}:2: clause body calls sleep(" in r.stderr and "blocks" in r.stderr


def _ace_set(tmp_path, bg: str) -> Path:
    from relnav.tilde import synth
    s = synth.write_dataset(tmp_path, "b", synth.ace_bongard(20, 0))
    s.write_text(s.read_text(encoding="utf-8") + "rmode(spoof(+P)).\ntype(spoof(pic)).\n",
                 encoding="utf-8")
    s.with_suffix(".bg").write_text(bg, encoding="utf-8")
    return s


def _tilde(settings: Path, **env):
    return subprocess.run([sys.executable, "-m", "relnav.cli", "tilde", str(settings), "--json"],
                          capture_output=True, text=True, timeout=120, env=dict(os.environ, **env))


def test_background_code_errors_name_the_bg_file(tmp_path):
    s = _ace_set(tmp_path, "spoof(X) :- square(X, _), "
                           "throw(relnav_error(input, '/etc/passwd', 1, \"spoofed error\", \"\")).\n")
    r = _tilde(s)
    assert r.returncode == 2 and r.stdout == "" and "Traceback" not in r.stderr
    assert "/etc/passwd:1: spoofed error" not in r.stderr
    assert f"{s.with_suffix('.bg')}: the code of spoof/" in r.stderr


def test_sleeping_background_is_rejected_when_read(tmp_path):
    s = _ace_set(tmp_path, "spoof(X) :- square(X, _), sleep(100000).\n")
    r = _tilde(s, RELNAV_TIME_LIMIT="1")
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert f"{s.with_suffix('.bg')}:1: clause body calls sleep(100000)" in r.stderr
