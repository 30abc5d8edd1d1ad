"""Query packs count exactly what proving every candidate's query on its own counts.

Every node of every induction below is scored both ways (``Dataset.query_packs``)
and the counts must be equal, including candidates whose queries raise errors
on some examples (comparisons of atoms with numbers) and a data set with
hypothesis-drawn facts.
"""
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings as hsettings, strategies as st

from relnav.prolog_text import Compound, Var
from relnav.tilde import synth
from relnav.tilde.data import Dataset, Example, candidate_forest
from relnav.tilde.learner import TreeLearner
from relnav.tilde.settings import parse_settings

DATA = Path(__file__).parent / "data" / "ace"


class Checked(Dataset):
    """A data set whose every scoring call is made both ways and compared."""

    calls = 0

    def score(self, node, path, cands):
        self.query_packs = True
        a = Dataset.score(self, node, path, cands)
        self.query_packs = False
        b = Dataset.score(self, node, path, cands)
        self.query_packs = None
        c = Dataset.score(self, node, path, cands)
        assert (a == b).all(), [cands[i] for i in np.flatnonzero((a != b).any(axis=1))][:3]
        assert (a == c).all()
        Checked.calls += 1
        return a


def _checked(ds: Dataset) -> Dataset:
    ds.__class__ = Checked
    return ds


@pytest.mark.parametrize("files", ["mach/mach.s", "quirks.s",
                                   "conformance/lookahead/nitro.s",
                                   "conformance/bg_prolog/loans.s",
                                   "conformance/untyped/shop.s"])
def test_packs_equal_per_candidate_on_files(files):
    ds = _checked(Dataset.from_ace(DATA / files))
    n0 = Checked.calls
    TreeLearner(min_cases=1).fit(ds)
    assert Checked.calls > n0


def test_packs_equal_per_candidate_on_generated(tmp_path):
    for name, data in (("b", synth.ace_bongard(120, 2)), ("m", synth.ace_mutagenesis(60, 1)),
                       ("g", synth.lookahead_graph(60, 2)), ("n", synth.numeric_price(60, 2, 0.1))):
        ds = _checked(Dataset.from_ace(synth.write_dataset(tmp_path, name, data)))
        TreeLearner(min_cases=1).fit(ds)


MIXED = parse_settings([(Compound("rmode", (Compound(",", (
    Compound("val", (Compound("-", (Var("X"),)),)),
    Compound(">", (Compound("+", (Var("X"),)), "#")))),)), 1, "rmode((val(-X), +X > #))"),
    (Compound("rmode", (Compound("tag", (Compound("-", (Var("T"),)),)),)), 2, "rmode(tag(-T))"),
    (Compound("minimal_cases", (1,)), 3, "minimal_cases(1)")])


@hsettings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.tuples(st.lists(st.one_of(st.integers(0, 5), st.sampled_from(["a", "b"])),
                                   max_size=3),
                          st.lists(st.sampled_from(["x", "y"]), max_size=2),
                          st.sampled_from(["pos", "neg"])),
                min_size=2, max_size=12))
def test_packs_equal_per_candidate_with_errors(rows):
    """val/1 holds numbers and atoms: ``X > 3`` raises on atoms, deciding a candidate as not
    covered only where its own search meets the error first."""
    exs = [Example(tuple([Compound("val", (v,)) for v in vs] + [Compound("tag", (t,)) for t in ts]), c)
           for vs, ts, c in rows]
    ds = Dataset.from_examples(exs, MIXED, classes=["pos", "neg"])
    try:
        ds = _checked(ds)
        ds.set_node(1, ds.ids)
        cands = [(Compound("val", (Compound("$VAR", (1,)),)), Compound(">", (Compound("$VAR", (1,)), k)))
                 for k in range(6)] + [(Compound("tag", (Compound("$VAR", (1,)),)),)]
        ds.score(1, (), cands)
        ds.score(1, (Compound("tag", (Compound("$VAR", (2,)),)),), cands)
        TreeLearner(min_cases=1).fit(ds)
    finally:
        ds.close()


def test_candidate_forest_shares_prefixes():
    a, b, c = (Compound(x, ()) for x in "abc")
    forest = candidate_forest([(a,), (a, b), (c,), (a, b, c)])
    assert forest == [Compound("p", (a, [1], [Compound("p", (b, [2], [Compound("p", (c, [4], []))]))])),
                      Compound("p", (c, [3], []))]
