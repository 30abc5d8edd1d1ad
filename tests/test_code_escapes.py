"""Names in a user's file that would call a system or library predicate are refused.

A refinement literal of an ACE ``.s`` (an ``rmode`` or a lookahead's
extension) and a domain's ``background``/``world_predicate`` declaration name
predicates that relnav later calls in a data module; a name the data do not
define would resolve to the built-in or library predicate of that name
(``shell/1``, ``maplist/2``).  Each test checks by a side effect (a file
``shell`` would create) that nothing ran, and that the error names file, line
and term.
"""
from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from relnav.cli import main
from relnav.errors import UnsafeInputError
from relnav.loading import NAVIGATION_DOMAIN, load_domain, load_world, read_world

ROOT = Path(__file__).resolve().parents[1]
LOANS = ROOT / "tests" / "data" / "ace" / "conformance" / "bg_prolog"


def _loans(tmp_path: Path, extra: str, typed: bool = True) -> Path:
    for suffix in (".kb", ".bg"):
        shutil.copy(LOANS / f"loans{suffix}", tmp_path / f"loans{suffix}")
    lines = (LOANS / "loans.s").read_text().splitlines()
    if not typed:
        lines = [ln for ln in lines if not ln.startswith(("type(", "typed_language("))]
    s = tmp_path / "loans.s"
    s.write_text("\n".join(lines) + "\n" + extra)
    return s


def _run(capsys, *argv) -> tuple[int, str]:
    code = main([str(a) for a in argv])
    return code, capsys.readouterr().err


def test_ace_rmode_and_lookahead_cannot_call_shell(tmp_path, capsys):
    p1, p2 = tmp_path / "pwned_1", tmp_path / "pwned_2"
    s = _loans(tmp_path, f"type(shell(cmd)).\nlookahead(risky(C), shell('touch {p1}')).\n"
                         f"rmode(shell('touch {p2}')).\n")
    code, err = _run(capsys, "tilde", s)
    assert not p1.exists() and not p2.exists()
    assert code == 2, err
    assert "Traceback" not in err
    assert f"{s}:" in err and "shell/1" in err and "built-in or library predicate" in err
    assert "touch" in err                                   # the offending term


def test_ace_lookahead_alone_in_untyped_settings(tmp_path, capsys):
    p = tmp_path / "pwned"
    s = _loans(tmp_path, f"lookahead(risky(C), shell('touch {p}')).\n", typed=False)
    line = len(s.read_text().splitlines())
    code, err = _run(capsys, "tilde", s)
    assert not p.exists()
    assert code == 2, err
    assert f"{s}:{line}:" in err and "lookahead names shell/1" in err and "touch" in err
    assert "Traceback" not in err


def test_ace_library_literal_refused(tmp_path, capsys):
    s = _loans(tmp_path, "rmode(last(+C, -D)).\n", typed=False)
    code, err = _run(capsys, "tilde", s)
    assert code == 2 and "rmode names last/2, a built-in or library predicate" in err, err


def test_ace_undefined_literal_still_an_input_error(tmp_path, capsys):
    s = _loans(tmp_path, "rmode(nosuch(+C)).\n", typed=False)
    code, err = _run(capsys, "tilde", s)
    assert code == 2 and "nosuch/1" in err and "neither in the knowledge base" in err, err


def _domain(tmp_path: Path, decl: str, body: str) -> Path:
    f = tmp_path / "d.pl"
    f.write_text(NAVIGATION_DOMAIN.read_text() + f"\n{decl}\ninitial([in(P)]) :- {body}, place(P).\n")
    return f


@pytest.mark.parametrize("decl, body", [
    ("background(shell/1).", "shell('touch {p}')"),
    ("background(maplist/2).", "maplist(shell, ['touch {p}'])"),
    ("world_predicate(shell/1).", "shell('touch {p}')"),
    ("world_predicate(maplist/2).", "maplist(shell, ['touch {p}'])"),
])
def test_domain_cannot_declare_system_or_library_predicates(tmp_path, decl, body):
    from relnav.bridge import get_engine

    p = tmp_path / "pwned"
    f = _domain(tmp_path, decl, body.format(p=p))
    line = len(f.read_text().splitlines()) - 1
    try:
        with pytest.raises(UnsafeInputError) as ei:
            d = load_domain(f)
            m = load_world(read_world("hotel_h"), domain=d)
            get_engine().query("initial(X)", module=m)
    finally:
        assert not p.exists()
    e = ei.value
    assert e.path == str(f) and e.line == line and e.term == decl[:-1], e
    assert "built-in or library predicate" in e.message


def test_domain_world_predicate_may_share_a_library_name(tmp_path):
    """floor/2 is also library(quintus)'s; the world defines it, so it stays declarable."""
    d = load_domain(_domain(tmp_path, "", "true"))
    assert ("floor", 2) in d.world_predicates


def test_allowed_builtin_is_still_checked(tmp_path):
    """An allowed-list entry naming a built-in or data-library predicate does not let its call through."""
    from relnav.bridge import get_engine

    f = tmp_path / "x.pl"
    for body in ("shell('touch x')", "maplist(shell, ['touch x'])"):
        f.write_text(f"p :- {body}.\n")
        with pytest.raises(UnsafeInputError, match="shell"):
            get_engine().read_file(f, allow_clauses=True, allowed=[("shell", 1), ("maplist", 2)])
