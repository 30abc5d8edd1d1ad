"""``executor="paper"`` (:func:`relnav.navigation.navigate`) reproduces the §IV-A runs byte for byte.

``data/navigation/paper_runs.json.gz`` was recorded by ``data/navigation/record_paper_runs.py``
from the executor as it was before the bounded executor existed: every built-in world, the
first six non-goal starts, four policies (the two hand-written example policies, no advice,
and a tree learned from the E2 training buildings, stored in ``e2_policy.pl``), seeds 0, 1
and 7, noise 0, 0.3 (both strategies) and 1.  Every path, step count, inconsistency count and
decision reason must be the same today.
"""
import gzip
import json
from pathlib import Path

import pytest

from relnav.loading import read_world
from relnav.navigation import EXECUTORS, AllNeighboursPolicy, LabelPreferencePolicy, navigate

DATA = Path(__file__).parent / "data" / "navigation"


class NoAdvice:
    def alternatives(self, view):
        return []


@pytest.fixture(scope="module")
def recorded():
    with gzip.open(DATA / "paper_runs.json.gz", "rt", encoding="utf-8") as f:
        return json.load(f)


@pytest.fixture(scope="module")
def policies():
    from relnav.navigation.treepolicy import TreePolicy

    return {"label-preference": LabelPreferencePolicy(), "all-neighbours": AllNeighboursPolicy(),
            "no-advice": NoAdvice(), "learned-e2": TreePolicy.from_file(DATA / "e2_policy.pl")}


def test_paper_is_navigate():
    assert EXECUTORS["paper"] is navigate


def test_paper_executor_reproduces_recorded_runs(recorded, policies):
    worlds = {}
    assert len(recorded) > 1000
    for rec in recorded:
        w = worlds.get(rec["world"]) or worlds.setdefault(rec["world"], read_world(rec["world"]))
        r = EXECUTORS["paper"](w, policies[rec["policy"]], rec["start"], seed=rec["seed"],
                               noise=rec["noise"], strategy=rec["strategy"])
        got = {"steps": r.steps, "reached": r.reached, "path": " ".join(r.path),
               "inconsistencies": r.inconsistencies, "reasons": " ".join(d.reason for d in r.trace)}
        want = {k: rec[k] for k in got}
        assert got == want, {k: rec[k] for k in ("world", "policy", "start", "seed", "noise", "strategy")}
