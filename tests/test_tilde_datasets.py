"""ACE-sized data sets in ACE's own layouts (Bongard: keys and models; mutagenesis-style models).

No real third-party ACE data set can be installed here (no package ships
one), so :mod:`relnav.tilde.synth` writes files in the layouts of ACE's
examples, with hundreds of examples and tens of thousands of facts,
lookahead, numeric arguments and minimal_cases; the files are loaded as
they are written, and the known target concept must be recovered.
"""
import json

import pytest

from relnav.tilde import synth
from relnav.tilde.data import Dataset
from relnav.tilde.learner import TreeLearner


def _learn(tmp_path, name, train, test):
    s = synth.write_dataset(tmp_path, name, train)
    ds = Dataset.from_ace(s)                # .kb/.bg found from the settings' stem
    model = TreeLearner().fit(ds)
    tds = Dataset.from_ace(synth.write_dataset(tmp_path, name + "_test", test))
    return ds, model, model.score(tds)


@pytest.mark.parametrize("layout", ["keys", "models"])
def test_ace_bongard(tmp_path, layout):
    ds, model, acc = _learn(tmp_path, f"bongard_{layout}", synth.ace_bongard(700, 0, layout),
                            synth.ace_bongard(300, 1, layout))
    assert ds.layout == layout and ds.n == 700 and ds.n_facts >= 15_000
    assert model.score(ds) == 1.0 and acc >= 0.98
    text = model.compact()
    for lit in ("triangle(", "circle(", "in(", "up)"):
        assert lit in text
    # settings that only concern ACE's I/O are noted, not warned about
    assert any("talking" in n for n in ds.settings.notes) and not ds.settings.warnings


def test_ace_mutagenesis(tmp_path):
    ds, model, acc = _learn(tmp_path, "muta", synth.ace_mutagenesis(300, 0),
                            synth.ace_mutagenesis(200, 1))
    assert ds.layout == "models" and ds.n == 300 and ds.n_facts >= 20_000
    s = ds.settings
    assert s.minimal_cases == 5 and len(s.lookaheads) == 2 and s.max_lookahead == 1
    text = model.compact()
    # the numeric part of the concept (lumo =< -2.0, thresholds from the data) ...
    assert "lumo(A),A=<-2" in text
    # ... and the nitro group, found only through the lookahead after bond/3
    assert "bond(" in text and ",2),atm(" in text and ("atm(B,o," in text or "atm(B,n," in text)
    assert acc >= 0.9                         # 3% label noise
    leaves = model.summary()["training_total"]
    assert leaves == 300 and all(l.total >= 5 for l in _leaves(model.tree_))


def _leaves(t):
    from relnav.tilde.tree import leaves
    return list(leaves(t))


@pytest.mark.slow
def test_ace_mutagenesis_without_lookahead_misses_nitro(tmp_path):
    """With lookahead switched off, bond(+A,-B,#) alone cannot single out N=O."""
    s = synth.write_dataset(tmp_path, "muta", synth.ace_mutagenesis(300, 0))
    ds = Dataset.from_ace(s)
    with_la = TreeLearner().fit(ds).score(ds)
    no_la = TreeLearner(lookahead=False).fit(ds)
    assert ",2),atm(" not in no_la.compact()
    assert no_la.score(ds) < with_la


@pytest.mark.slow
def test_cli_on_ace_layout(tmp_path, capsys):
    from relnav.tilde.cli import main
    s = synth.write_dataset(tmp_path, "muta", synth.ace_mutagenesis(200, 2))
    assert main(["tilde", str(s), "--json", "--cv", "3", "--out", str(tmp_path / "m.pl")]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["examples"] == 200 and d["layout"] == "models" and d["nodes"] >= 2
    assert 0.8 <= d["cv"]["accuracy"] <= 1.0 and d["cv"]["folds"] == 3
    assert (tmp_path / "m.pl").exists()


DATA = __import__("pathlib").Path(__file__).parent / "data" / "ace"


def test_hand_written_ace_files_load_as_they_are(tmp_path):
    """Block comments, several terms a line, quoted keys/atoms, exponent floats, bg built-ins."""
    import shutil
    import subprocess
    from relnav.prolog_text import term
    from relnav.tilde.export import save_model

    ds = Dataset.from_ace(DATA / "quirks.s")
    assert ds.layout == "models" and ds.n == 80 and "mol-3" in ds.names
    charges = ds.constants("atm", 3, 2)
    assert all(isinstance(c, float) for c in charges) and min(charges) < -0.1
    assert "O" in ds.constants("atm", 3, 1) and "c" in ds.constants("atm", 3, 1)
    model = TreeLearner().fit(ds)
    assert model.score(ds) >= 0.95
    assert "nbonds(" in model.compact()          # a background clause with findall/length
    path = save_model(model, tmp_path / "quirks.pl")
    if shutil.which("swipl"):
        goal = (f"consult({term(str(path))}), forall(member(E, {term(ds.example_facts())}), "
                "((class(E, C) -> true ; C = none), writeq(C), nl))")
        out = subprocess.run(["swipl", "-q", "-g", goal, "-t", "halt"], capture_output=True,
                             text=True, timeout=60)
        assert out.returncode == 0 and "Warning" not in out.stderr, out.stderr
        assert out.stdout.split() == model.predict(ds)
