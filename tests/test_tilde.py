"""TILDE learner: ACE's mach example, synthetic concepts, export round trips, CLI."""
import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from relnav.prolog_text import Compound
from relnav.tilde.data import Dataset, Example
from relnav.tilde.export import load_program, program_predict, program_predict_keys, save_model
from relnav.tilde.learner import TreeLearner, cross_validate
from relnav.tilde.settings import read_settings
from relnav.tilde import synth

# ACE's mach example: shared/ beside the repository (RELNAV_SHARED may point elsewhere), or the
# copy in tests/data/ace/mach.
MACH = Path(os.environ.get("RELNAV_SHARED", Path(__file__).resolve().parents[2] / "shared")) \
    / "data" / "ace-mach"
if not (MACH / "mach.out.tilde").exists():
    MACH = Path(__file__).parent / "data" / "ace" / "mach"
needs_mach = pytest.mark.skipif(not (MACH / "mach.out.tilde").exists(),
                                reason=f"ACE's mach example not found at {MACH}")

ACE_TREE = """worn(A) ? 
+--yes: not_replaceable(A) ? 
|       +--yes: [sendback] [6.0/6.0]
|       +--no:  [fix] [6.0/6.0]
+--no:  [ok] [3.0/3.0]
"""

ACE_PROGRAM = """class([sendback]) :- worn(A),not_replaceable(A), !.
% 6.0/6.0=1.0.
class([fix]) :- worn(A), !.
% 6.0/6.0=1.0.
class([ok]).
% 3.0/3.0=1.0.
"""


@pytest.fixture(scope="module")
def mach():
    if not (MACH / "mach.out.tilde").exists():
        pytest.skip(f"ACE's mach example not found at {MACH}")
    ds = Dataset.from_ace(MACH / "mach.s", MACH / "mach.kb", MACH / "mach.bg")
    return ds, TreeLearner().fit(ds)


def test_mach_reproduces_ace(mach):
    ds, model = mach
    assert ds.layout == "models" and ds.n == 15
    assert model.compact() == ACE_TREE
    assert model.program() == ACE_PROGRAM
    s = model.summary()
    assert (s["nodes"], s["literals"], s["training_accuracy"]) == (2, 2, 1.0)
    # ACE: compact_C4.5_error_estimation : 3.58571211334849 (relative: 0.239047474223233)
    assert s["c45_error_estimate"] == pytest.approx(3.58571211334849, abs=1e-12)
    assert s["c45_relative_error"] == pytest.approx(0.239047474223233, abs=1e-12)


@needs_mach
def test_mach_settings_notes():
    s = read_settings(MACH / "mach.s")
    assert s.classes == ["fix", "sendback", "ok"] and s.typed
    assert len(s.modes) == 3 and s.modes[2].lits[0].args[0].kind == "+-"
    assert any("use_packs" in n for n in s.notes) and not s.warnings


def test_unknown_setting_warned(tmp_path):
    p = tmp_path / "x.s"
    p.write_text("classes([a]).\nfrobnicate(3).\n")
    s = read_settings(p)
    assert s.warnings and "x.s:2" in s.warnings[0]


def test_sklearn_protocol(mach):
    ds, _ = mach
    m = TreeLearner(heuristic="gain", min_cases=1)
    assert m.get_params()["heuristic"] == "gain"
    assert m.set_params(min_cases=2) is m
    assert m.fit(ds) is m and m.tree_ is not None
    assert m.predict(ds) == [ds.classes[i] for i in ds.y]
    assert m.score(ds) == 1.0


def test_cross_validation(mach):
    ds, _ = mach
    loo = cross_validate(TreeLearner(), ds, k="loo")
    assert len(loo.accuracy) == 15 and loo.as_dict()["accuracy"] > 0.7
    cv = cross_validate(TreeLearner(), ds, k=3, seed=1).as_dict()
    assert cv["folds"] == 3 and cv["nodes"] >= 1 and cv["seconds"] >= 0


def test_cross_validation_clones_the_learner(mach):
    """scikit-learn's rule: the caller's learner is not refitted; fitted state ends with _."""
    ds, model = mach
    before = (model.compact(), model.train_ids_.tolist())
    unfitted = TreeLearner(min_cases=1)
    cross_validate(model, ds, k=3, seed=2)
    cross_validate(unfitted, ds, k=3, seed=2)
    assert (model.compact(), model.train_ids_.tolist()) == before
    assert not hasattr(unfitted, "tree_")
    fitted = {k for k in vars(model) if not k.startswith("__")} - set(TreeLearner._PARAMS)
    assert fitted and all(k.endswith("_") for k in fitted), sorted(fitted)


def test_package_facade():
    import doctest
    import sys
    import relnav.tilde as tilde
    assert set(tilde.__all__) >= {"TreeLearner", "Dataset", "cross_validate", "save_model"}
    assert tilde.__all__ == sorted(tilde.__all__)
    assert all(hasattr(tilde, name) for name in tilde.__all__)
    code = "import sys, relnav.tilde; print(sorted(m for m in sys.modules if m.startswith('relnav.tilde.')))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
    res = doctest.testmod(tilde)
    assert res.attempted > 0 and res.failed == 0


def test_round_trip_safe_reader(mach, tmp_path):
    ds, model = mach
    path = save_model(model, tmp_path / "mach.pl")
    module = load_program(path)
    assert program_predict(module, ds.example_facts()) == model.predict(ds)


@pytest.mark.skipif(shutil.which("swipl") is None, reason="swipl not installed")
def test_plain_swipl_predictions(mach, tmp_path):
    ds, model = mach
    path = save_model(model, tmp_path / "mach.pl")
    from relnav.prolog_text import term
    exs = term(ds.example_facts())
    goal = (f"consult({term(str(path))}), forall(member(E, {exs}), "
            "((class(E, C) -> true ; C = none), writeln(C)))")
    out = subprocess.run(["swipl", "-q", "-g", goal, "-t", "halt"], capture_output=True, text=True,
                         timeout=60)
    assert out.returncode == 0, out.stderr
    assert "Warning" not in out.stderr, out.stderr
    assert out.stdout.split() == model.predict(ds)


def _fit(tmp_path, name, data, test_data=None):
    ds = Dataset.from_ace(synth.write_dataset(tmp_path, name, data))
    model = TreeLearner().fit(ds)
    acc = None
    if test_data is not None:
        acc = model.score(Dataset.from_ace(synth.write_dataset(tmp_path, name + "_t", test_data)))
    return ds, model, acc


def test_relational_join_with_output_variables(tmp_path):
    ds, model, acc = _fit(tmp_path, "bongard", synth.bongard(150, 0), synth.bongard(150, 1))
    assert ds.layout == "keys"
    assert model.score(ds) == 1.0 and acc >= 0.97
    text = model.compact()
    # ACE's key layout: the target's line first (key A, class B), then the tree
    assert text.startswith("bongard(A,B)\n")
    assert "inside(A,C,D)" in text and "triangle(A,C)" in text and "circle(A,D)" in text


def test_lookahead_needed(tmp_path):
    _, without, _ = _fit(tmp_path, "nolook", synth.lookahead_graph(120, 0, lookahead=False))
    assert without.compact().startswith("[")          # a single leaf: edge/2 alone has no gain
    _, model, acc = _fit(tmp_path, "look", synth.lookahead_graph(120, 0), synth.lookahead_graph(120, 1))
    assert model.compact().startswith("edge(A,B),red(B) ?") and acc == 1.0


def test_numeric_threshold(tmp_path):
    _, model, acc = _fit(tmp_path, "num", synth.numeric_price(100, 0), synth.numeric_price(100, 1))
    assert model.compact().startswith("price(A),A>=50 ?") and acc == 1.0


@needs_mach
def test_python_examples_api():
    s = read_settings(MACH / "mach.s")
    C = Compound
    X = [[C("worn", ("gear",))], [C("worn", ("engine",))], [], [C("worn", ("chain",))],
         [C("worn", ("control_unit",))], []]
    y = ["fix", "sendback", "ok", "fix", "sendback", "ok"]
    bg = [C("not_replaceable", ("engine",)), C("not_replaceable", ("control_unit",))]
    m = TreeLearner(min_cases=1, settings=s, background=bg).fit(X, y)
    assert m.predict(m.dataset_) == y
    assert m.predict([Example((C("worn", ("engine",)),), "ok")]) == ["sendback"]


@needs_mach
def test_cli_tilde_json(tmp_path, capsys):
    from relnav.tilde.cli import main
    out = tmp_path / "m.pl"
    assert main(["tilde", str(MACH / "mach.s"), "--kb", str(MACH / "mach.kb"), "--bg",
                 str(MACH / "mach.bg"), "--out", str(out), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["tree"] == ACE_TREE and d["program"] == ACE_PROGRAM
    assert d["nodes"] == 2 and d["literals"] == 2 and d["training_accuracy"] == 1.0
    assert "induction_seconds" in d and out.exists()


@needs_mach
def test_cli_tilde_text_cv(capsys):
    from relnav.tilde.cli import main
    assert main(["tilde", str(MACH / "mach.s"), "--cv", "5"]) == 0
    text = capsys.readouterr().out
    assert ACE_TREE in text and "cross-validation (5 folds, seed 0)" in text


def _ace_block(text, title):
    """The block of an ACE report after ``title`` up to the next rule line."""
    i = text.index(title)
    return text[i:].split("--------------------------")[0].rstrip("\n")


@needs_mach
def test_mach_matches_ace_output_file(capsys):
    """The report's tree, program, complexity, accuracy and C4.5 lines equal mach.out.tilde's."""
    from relnav.tilde.cli import main
    ace = (MACH / "mach.out.tilde").read_text()
    assert main(["tilde", str(MACH / "mach.s"), "--kb", str(MACH / "mach.kb"), "--bg",
                 str(MACH / "mach.bg")]) == 0
    ours = capsys.readouterr().out
    for title in ("Compact notation of pruned tree:", "Equivalent prolog program:"):
        assert _ace_block(ours, title) == _ace_block(ace, title)
    for prefix in ("compact", "pruned"):
        for what in ("complexity", "training_accuracy", "C4.5_error_estimation"):
            line = next(l for l in ace.splitlines() if l.startswith(f"{prefix}_{what} :"))
            assert line in ours.splitlines(), line


def _swipl_classes(path, examples):
    from relnav.prolog_text import term
    goal = (f"consult({term(str(path))}), forall(member(E, {term(examples)}), "
            "((class(E, C) -> true ; C = none), writeq(C), nl))")
    out = subprocess.run(["swipl", "-q", "-g", goal, "-t", "halt"], capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0, out.stderr
    assert "Warning" not in out.stderr, out.stderr
    return out.stdout.split()


def _swipl_key_classes(path, name, keys, examples):
    """Plain swipl: consult the program; per key assert its facts, ask name(Key, C), retract."""
    from relnav.prolog_text import term
    pairs = [[k, fs] for k, fs in zip(keys, examples)]
    goal = (f"consult({term(str(path))}), forall(member([K, Fs], {term(pairs)}), "
            f"(maplist(assertz, Fs), ({term(name)}(K, C) -> true ; C = none), writeq(C), nl, "
            "maplist(retract, Fs)))")
    out = subprocess.run(["swipl", "-q", "-g", goal, "-t", "halt"], capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0, out.stderr
    assert "Warning" not in out.stderr, out.stderr
    return out.stdout.split()


SYNTH = {"bongard_keys": (lambda: synth.bongard(80, 3), lambda: synth.bongard(40, 4)),
         "lookahead_models": (lambda: synth.lookahead_graph(80, 3), lambda: synth.lookahead_graph(40, 4)),
         "numeric_models": (lambda: synth.numeric_price(60, 3), lambda: synth.numeric_price(40, 4))}


@pytest.mark.parametrize("name", sorted(SYNTH))
def test_synthetic_save_load_predict_and_plain_swipl(tmp_path, name):
    """Saved program: safe reader and plain swipl both predict what the learner predicts."""
    train, test = SYNTH[name]
    ds, model, _ = _fit(tmp_path, name, train())
    tds = Dataset.from_ace(synth.write_dataset(tmp_path, name + "_t", test()))
    path = save_model(model, tmp_path / f"{name}.pl")
    want = model.predict(tds)
    facts = tds.example_facts()
    if tds.layout == "keys":      # ACE's program: ?- bongard(Key, C). over the key's facts
        target = model._key_target()
        assert program_predict_keys(load_program(path), target, tds.names, facts) == want
        if shutil.which("swipl"):
            assert _swipl_key_classes(path, target[0], tds.names, facts) == want
        assert model.predict(ds) == program_predict_keys(load_program(path), target, ds.names,
                                                         ds.example_facts())
        return
    assert program_predict(load_program(path), facts) == want
    if shutil.which("swipl"):
        assert _swipl_classes(path, facts) == want
    assert model.predict(ds) == program_predict(load_program(path), ds.example_facts())


def test_c45_pruning_removes_noise_splits(tmp_path):
    """20% label noise: the unpruned tree splits on noise, C4.5 pruning keeps the concept."""
    ds = Dataset.from_ace(synth.write_dataset(tmp_path, "noisy", synth.numeric_price(300, 5, noise=0.2)))
    clean = Dataset.from_ace(synth.write_dataset(tmp_path, "clean", synth.numeric_price(500, 6)))
    full = TreeLearner(min_cases=1, prune=False).fit(ds)
    pruned = TreeLearner(min_cases=1, prune=True).fit(ds)
    assert full.summary()["nodes"] > 3
    assert pruned.compact().startswith("price(A),A>=50 ?") and pruned.summary()["nodes"] == 1
    assert pruned.summary()["c45_error_estimate"] < full.summary()["c45_error_estimate"]
    assert pruned.score(clean) == 1.0 and full.score(clean) < 1.0
    # confidence_level: a higher level is less pessimistic, so it prunes less
    sizes = [TreeLearner(min_cases=1, confidence_level=c).fit(ds).summary()["nodes"]
             for c in (0.05, 0.25, 0.9)]
    assert sizes == sorted(sizes)
    assert TreeLearner(min_cases=1, confidence_level=0.999).fit(ds).summary()["nodes"] <= \
        full.summary()["nodes"]


def test_c45_add_errs_matches_quinlan():
    """C4.5 (release 8) AddErrs: e.g. 6 cases without error count as 1.238 errors at CF 0.25."""
    from relnav.tilde.heuristics import add_errs, leaf_error
    assert add_errs(6, 0) == pytest.approx(6 * (1 - 0.25 ** (1 / 6)))
    assert 1 + add_errs(16, 1) == pytest.approx(2.507, abs=1e-3)     # book: U(1,16)=0.157
    assert leaf_error(np.array([15.0, 1.0])) == pytest.approx(1 + add_errs(16, 1))


def test_mode_constants_and_max_occurrences(tmp_path):
    """``#[c,...]`` tries only the listed constants; ``N:`` caps a mode's uses on one path."""
    from relnav.tilde.refine import Context, candidates
    (tmp_path / "c.s").write_text(
        "classes([pos, neg]).\ntyped_language(yes).\ntype(colour(obj, paint)).\n"
        "type(shape(obj)).\nrmode(colour(+-X, #[red, blue])).\nrmode(2: shape(+-X)).\n")
    (tmp_path / "c.kb").write_text("".join(
        f"begin(model({i})).\n{'pos' if i % 2 else 'neg'}.\nshape(o{i}).\ncolour(o{i}, "
        f"{['red', 'green', 'blue'][i % 3]}).\nend(model({i})).\n" for i in range(1, 13)))
    ds = Dataset.from_ace(tmp_path / "c.s")
    cands = candidates(ds.settings, Context(), ds.constants, ds.thresholds)
    colours = sorted({c.lits[0].args[1] for c in cands if c.lits[0].name == "colour"})
    assert colours == ["blue", "red"]                   # never green: it is not in #[...]
    used = Context(mode_uses={1: 2})
    assert not [c for c in candidates(ds.settings, used, ds.constants, ds.thresholds)
                if c.lits[0].name == "shape"]
    once = Context(mode_uses={1: 1})
    assert [c for c in candidates(ds.settings, once, ds.constants, ds.thresholds)
            if c.lits[0].name == "shape"]


def test_deterministic(tmp_path, mach):
    """Same data and seed, same tree, program and cross-validation folds."""
    ds, model = mach
    a = cross_validate(TreeLearner(), ds, k=4, seed=3).as_dict()
    b = cross_validate(TreeLearner(), ds, k=4, seed=3).as_dict()
    assert a["per_fold"] == b["per_fold"] and a["nodes"] == b["nodes"]
    s = synth.write_dataset(tmp_path, "det", synth.ace_mutagenesis(60, 9))
    p1 = TreeLearner().fit(Dataset.from_ace(s)).program()
    p2 = TreeLearner().fit(Dataset.from_ace(s)).program()
    assert p1 == p2 and synth.ace_mutagenesis(60, 9) == synth.ace_mutagenesis(60, 9)
