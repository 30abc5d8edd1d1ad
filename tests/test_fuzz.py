"""The fuzz suite in CI: a bounded budget of generated cases per input kind, plus every
reproducer of issue 12 (``make fuzz`` runs the long campaign; see tests/fuzz).

Each case runs ``relnav.cli.main`` in a worker process under a wall-clock limit and must
end in success or a clear error (exit 2, the message naming the file, and the line where
the fault has one): never a traceback, a crash, a hang, user output on stdout or a broken
promise about output files.  Hypothesis runs derandomized here, so CI sees the same
cases every time; ``make fuzz`` draws 10,000 fresh ones.
"""
from __future__ import annotations

import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, Phase, given, settings

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tests.fuzz.cases import KINDS, reproducers  # noqa: E402
from tests.fuzz.runner import BAD, Pool  # noqa: E402

#: Generated cases per input kind in CI (about 200 in all).
PER_KIND = 15

#: Kinds whose generated cases can still hit failures owned by other branches.
#: Kinds and reproducers (by note) whose remaining failures belong to other branches
#: (xfail, non-strict, with the reason); empty since the reader, bridge and ACE fixes landed.
OTHER_AREAS: dict[str, str] = {}
OTHER_REPRODUCERS: dict[str, str] = {}


@pytest.fixture(scope="module")
def pool():
    with Pool(timeout=20.0, bridge_seconds=4.0) as p:
        yield p


def _check(pool, case):
    res = pool.run(case)
    assert res.outcome not in BAD, f"{res.outcome}: {case.describe()[:300]}\n  -> {res.detail[:400]}"
    return res


def _marks(reasons: dict, key: str):
    return [pytest.mark.xfail(reason=reasons[key], strict=False)] if key in reasons else []


@pytest.mark.parametrize("kind", [pytest.param(k, marks=_marks(OTHER_AREAS, k)) for k in KINDS])
def test_generated_cases_end_in_success_or_a_clear_error(pool, kind):
    @settings(max_examples=PER_KIND, deadline=None, database=None, derandomize=True,
              phases=[Phase.generate], suppress_health_check=list(HealthCheck))
    @given(KINDS[kind]())
    def run(case):
        _check(pool, case)

    run()


REPRODUCERS = reproducers()


@pytest.mark.parametrize("case", [pytest.param(c, id=c.note, marks=_marks(OTHER_REPRODUCERS, c.note))
                                  for c in REPRODUCERS])
def test_issue_reproducer(pool, case):
    _check(pool, case)


def test_the_classifier_catches_each_bad_outcome(pool, tmp_path):
    """The harness itself: a traceback, user output on stdout and a message that names no
    file are told apart from success and clear errors."""
    from tests.fuzz.runner import MARK, Case, classify

    ok = {"status": "returned", "code": 0, "stdout": "", "stderr": "", "traceback": None}
    assert classify(Case("x", []), ok, "/d")[0] == "success"
    assert classify(Case("x", []), {**ok, "status": "exception", "traceback": "Traceback\nKeyError: 1"},
                    "/d")[0] == "traceback"
    assert classify(Case("x", []), {**ok, "stdout": MARK}, "/d")[0] == "foreign"
    err = {**ok, "code": 2, "stderr": "relnav: error: /d/w.pl:3: bad\n"}
    assert classify(Case("x", [], subject="{d}/w.pl", line=True), err, "/d")[0] == "clear"
    assert classify(Case("x", [], subject="{d}/v.pl"), err, "/d")[0] == "unclear"
    nolines = {**err, "stderr": "relnav: error: /d/w.pl: bad\n"}
    assert classify(Case("x", [], subject="{d}/w.pl", line=True), nolines, "/d")[0] == "unclear"
    internal = {**err, "stderr": "relnav: error: /d/w.pl:3: nb_getval/2: variable x does not exist\n"}
    assert classify(Case("x", [], subject="{d}/w.pl"), internal, "/d")[0] == "unclear"
    user = {**err, "stderr": "relnav: error: /d/w.pl: the code of p/1 raised error(existence_error("
                             "variable,x),context(system:nb_getval/2,_))\n"}
    assert classify(Case("x", [], subject="{d}/w.pl"), user, "/d")[0] == "clear"
    # and a real case through a worker: stdout and stderr are captured at the fd level
    res = pool.run(Case("x", ["show", "{d}/w.pl"], {"w.pl": "nonsense((.\n"}, subject="{d}/w.pl"))
    assert res.outcome == "clear" and "w.pl" in res.detail
