"""ACE conformance: the constructs of ACE's own files, one small file set each.

The files in ``tests/data/ace/conformance/`` are written from ACE's
documented behaviour (the user manual's ``.s``/``.kb``/``.bg`` conventions:
``load(key)``, ``predict``, ``classes``, ``typed_language``, ``type``,
``rmode``, ``lookahead``, ``max_lookahead``, ``minimal_cases``,
``heuristic``, ``pruning``, ``tilde_mode``, ``use_packs``,
``output_options``, ``warmode``, Warmr's settings, ``execute/1`` commands,
``#(Counts*Var: Query, Mode)`` constant generators) and ACE's output format (the real mach
example in ``tests/data/ace/mach``).  ACE's Bongard and Mutagenesis files
are not here; :mod:`relnav.tilde.synth` builds stand-ins of their shapes,
and the last tests check the figures the issue gives for the real ones
against them.
"""
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from relnav.errors import InputError
from relnav.prolog_text import Compound, term
from relnav.tilde import synth
from relnav.tilde.data import Dataset
from relnav.tilde.export import load_program, program_predict_keys, save_model
from relnav.tilde.learner import TreeLearner
from relnav.tilde.refine import Context, candidates, is_qvar

CONF = Path(__file__).parent / "data" / "ace" / "conformance"
COMMENT = re.compile(r"% \d+\.0/\d+\.0=(1\.0|0\.\d+)\.\Z")


def _fit(path, **params):
    ds = Dataset.from_ace(path)
    return ds, TreeLearner(**params).fit(ds)


# -- key layout without classes/1 ------------------------------------------------------------------

def test_key_layout_without_classes():
    ds, m = _fit(CONF / "keys_no_classes" / "bongard.s")
    assert ds.settings.classes is None
    assert ds.layout == "keys" and ds.n == 10
    # the values of bongard/2's class argument, in order of first appearance
    assert ds.classes == ["neg", "pos"]
    assert m.score(ds) == 1.0


def test_key_layout_output_is_aces():
    ds, m = _fit(CONF / "keys_no_classes" / "bongard.s")
    tree = m.compact().splitlines()
    assert tree[0] == "bongard(A,B)"                 # the target, key A and class B
    assert tree[1] == "triangle(A,C) ? "             # the tree's variables follow
    prog = m.program().splitlines()
    clauses, comments = prog[0::2], prog[1::2]
    # variables renamed per clause, in order of appearance; a cut after all but the last
    assert clauses[0] == "bongard(A,pos) :- triangle(A,B),circle(A,C),in(A,B,C), !."
    assert all(c.startswith("bongard(A,") and c.endswith(", !.") for c in clauses[:-1])
    assert clauses[-1] == "bongard(A,neg)."
    assert all(COMMENT.match(c) for c in comments), comments


def _key_facts(kb: Path, target: str) -> dict:
    """The facts of each key of a key-layout .kb (target facts left out), by key."""
    from relnav.bridge import get_engine
    out: dict = {}
    for rt in get_engine().read_file(kb):
        t = rt.term
        if isinstance(t, Compound) and t.name != target:
            out.setdefault(t.args[0], []).append(t)
    return out


@pytest.mark.skipif(shutil.which("swipl") is None, reason="swipl not installed")
def test_saved_key_program_in_plain_swipl(tmp_path):
    """The saved .pl is ACE's program: consult it, load one key's facts, ask ?- bongard(K, C)."""
    ds, m = _fit(CONF / "keys_no_classes" / "bongard.s")
    path = save_model(m, tmp_path / "bongard.pl")
    text = path.read_text()
    assert "bongard(A, pos) :- triangle(A, B), circle(A, C), in(A, B, C), !." in text
    assert "\nbongard(_, neg).\n" in text
    facts = _key_facts(CONF / "keys_no_classes" / "bongard.kb", "bongard")
    want = dict(zip(ds.names, m.predict(ds)))
    for key, fs in facts.items():          # key 7 has only a square: no triangle/2 facts at all
        kf = tmp_path / f"key{key}.pl"
        fs = sorted(fs, key=lambda f: (f.name, len(f.args)))     # each predicate's facts together
        kf.write_text("".join(term(f) + ".\n" for f in fs))
        goal = (f"consult({term(str(path))}), consult({term(str(kf))}), "
                f"(bongard({term(key)}, C) -> writeq(C) ; write(none)), nl")
        out = subprocess.run(["swipl", "-q", "-g", goal, "-t", "halt"], capture_output=True,
                             text=True, timeout=60)
        assert out.returncode == 0 and "Warning" not in out.stderr, out.stderr
        assert out.stdout.strip() == want[key], key


def test_saved_key_program_loads_back_as_data(tmp_path):
    ds, m = _fit(CONF / "keys_no_classes" / "bongard.s")
    path = save_model(m, tmp_path / "bongard.pl")
    mod = load_program(path)
    got = program_predict_keys(mod, m._key_target(), ds.names, ds.example_facts())
    assert got == m.predict(ds)


def test_models_layout_keeps_class_form():
    keys, mk = _fit(CONF / "keys_no_classes" / "bongard.s")
    models, mm = _fit(CONF / "models_class" / "bongard.s")
    assert models.layout == "models" and models.classes == ["pos", "neg"]
    prog = mm.program().splitlines()
    assert prog[0] == "class([pos]) :- triangle(A),circle(B),in(A,B), !."
    assert prog[-2] == "class([neg])."
    assert not mm.compact().startswith("class")
    # the same tree in both layouts: the key layout's tree with the key argument dropped
    drop_key = re.sub(r"\(A,", "(", mk.compact().split("\n", 1)[1])
    rename = {"C": "A", "D": "B"}
    drop_key = re.sub(r"\b([CD])\b", lambda x: rename[x.group(1)], drop_key)
    assert drop_key == mm.compact()


# -- the target defined by background rules -----------------------------------------------------------

def test_target_defined_in_background():
    ds, m = _fit(CONF / "target_in_bg" / "sensor.s")
    assert ds.layout == "keys"
    # every key of a .kb fact is an example, except k7: reading/2 has no answer for it
    assert ds.names == ["k1", "k2", "k3", "k4", "k5", "k6"]
    assert ds.classes == ["pos", "neg"]                  # first answers, in key order
    assert [ds.classes[i] for i in ds.y] == ["pos", "neg", "pos", "neg", "pos", "neg"]
    assert any("1 key without an answer skipped" in n for n in ds.notes), ds.notes
    assert m.program().splitlines()[0] == "reading(A,pos) :- colour(A,red), !."


def test_cli_notes_skipped_keys(capsys):
    from relnav.tilde.cli import main
    assert main(["tilde", str(CONF / "target_in_bg" / "sensor.s"), "--json"]) == 0
    assert "1 key without an answer skipped" in capsys.readouterr().err


def test_target_nowhere_is_an_error(tmp_path):
    for f in ("sensor.s", "sensor.kb"):
        shutil.copy(CONF / "target_in_bg" / f, tmp_path / f)
    with pytest.raises(InputError, match=r"sensor\.kb.*background does not define reading/2"):
        Dataset.from_ace(tmp_path / "sensor.s")


# -- untyped type/1 arguments ----------------------------------------------------------------------------

def test_untyped_type_arguments():
    ds, m = _fit(CONF / "untyped" / "shop.s")
    t = ds.settings.types
    assert t[("eq", 2)] == ("any", "any") and t[("member", 2)] == ("any", "any")
    assert m.compact().splitlines()[1] == "size(A,C),eq(C,3) ? "
    # an untyped argument fits any type: eq/2 takes the count and the colour alike
    ctx = Context(var_types=dict(ds.key_types()), path=frozenset(ds.root_path()), next_var=2)
    texts = {str(c.lits) for c in candidates(ds.settings, ctx, ds.constants, ds.thresholds)}
    assert any("'eq', args=(Compound(name='$VAR', args=(2,)), 3)" in x and "size" in x for x in texts)
    assert any("'eq', args=(Compound(name='$VAR', args=(2,)), 'red')" in x and "colour" in x
               for x in texts)


# -- lookahead as ACE writes it ------------------------------------------------------------------------

def test_lookahead_as_ace_writes_it():
    ds, m = _fit(CONF / "lookahead" / "nitro.s")
    s = ds.settings
    assert len(s.lookaheads) == 3 and s.max_lookahead == 2
    assert [len(la.then) for la in s.lookaheads] == [1, 1, 1]
    # atm -> bond -> atm in one refinement (two lookahead steps)
    assert m.compact().splitlines()[1] == "atm(A,C,n,D,E),bond(A,C,F,2),atm(A,F,o,G,H) ? "
    assert m.score(ds) == 1.0
    one = TreeLearner(max_lookahead=1).fit(ds)
    assert "bond(A,C,F,2),atm(A,F,o," not in one.compact()


def test_lookahead_specs_constants_and_fresh_variables():
    ds = Dataset.from_ace(CONF / "lookahead" / "nitro.s")
    ctx = Context(var_types=dict(ds.key_types()), path=frozenset(ds.root_path()), next_var=2)
    cands = [c.lits for c in candidates(ds.settings, ctx, ds.constants, ds.thresholds)]
    chains = [c for c in cands if len(c) == 3]
    # both lookaheads of bond/4: the bonded atom's element (#[c,n,o]) or its type (#[22,38,40])
    elems = {c[2].args[2] for c in chains if is_qvar(c[2].args[3])}
    types = {c[2].args[3] for c in chains if is_qvar(c[2].args[2])}
    assert elems == {"c", "n", "o"} and types == {22, 38, 40}
    # `_` in a spec is a new variable, shared with nothing
    for c in chains:
        used = [a.args[0] for l in c[:2] for a in l.args if is_qvar(a)]
        assert c[2].args[4].args[0] not in used
    # `+-` in a spec: an existing atom variable or a new one
    bonds = {c[1].args[2] for c in cands if len(c) == 2 and c[1].name == "bond"}
    assert Compound("$VAR", (2,)) in bonds and any(b.args[0] > 2 for b in bonds)


# -- background in ordinary Prolog style ----------------------------------------------------------------

def test_background_in_prolog_style():
    ds, m = _fit(CONF / "bg_prolog" / "loans.s")
    # c99 has facts in the background only: not an example
    assert ds.names == ["c1", "c2", "c3", "c4", "c5", "c6"]
    assert ds.classes == ["grant", "deny"]
    # the helper risky/1 (a disjunction over ratio/2's arithmetic and job/2) is the test
    assert m.compact().splitlines()[1] == "risky(A) ? "
    assert m.score(ds) == 1.0


# -- settings of the ACE user manual ------------------------------------------------------------------

def test_settings_conventions():
    ds, m = _fit(CONF / "settings" / "mach.s")
    s = ds.settings
    assert not s.warnings
    noted = " ".join(s.notes)
    for name in ("load(models)", "talking(0)", "tilde_mode(classify)", "use_packs(ilp)",
                 "output_options", "warmode"):
        assert name in noted, name
    assert (s.minimal_cases, s.heuristic, s.pruning, s.max_lookahead) == (1, "gain", "none", 1)
    assert m._resolved(s)["prune"] is False and m._resolved(s)["min_cases"] == 1
    assert m.compact().splitlines()[0] == "worn(A) ? "


def test_settings_of_a_batch_run():
    """An ACE .s with the run-control, output and Warmr settings of a batch run loads unedited:
    each gets a note naming its line, none a warning, and the tree is the one without them."""
    ds, m = _fit(CONF / "settings_full" / "bongard.s")
    s = ds.settings
    assert s.warnings == []
    noted = "\n".join(s.notes)
    for line, text in [(5, "load(key)"), (6, "talking(3)"), (7, "tilde_mode(classify)"), (8, "use_packs(ilp)"),
                       (9, "output_options([c45, c45c, c45e, lp, prolog])"), (11, "sampling_strategy(none)"),
                       (36, "accuracy(1.0)"), (38, "discretization(bounds(4))"),
                       (40, "warmode_key(bongard(A))"), (42, "warmr_maxdepth(4)"), (43, "minfreq(0.1)"),
                       (45, "command execute(t) not run"), (46, "execute(nfold(tilde, 10)) not run"),
                       (47, "execute(quit) not run")]:
        assert f"bongard.s:{line}: " in noted and text in noted, text
    assert s.pruning == "c45" and s.heuristic == "gainratio"          # pruning(c45_safe_pruning)
    assert [mode.max_occ for mode in s.modes] == [5] * 5              # rmode(5: ...)
    _, plain = _fit(CONF / "keys_no_classes" / "bongard.s")
    assert m.compact() == plain.compact() and m.score(ds) == 1.0


def test_execute_commands_are_never_run(tmp_path):
    for f in ("bongard.s", "bongard.kb"):
        shutil.copy(CONF / "settings_full" / f, tmp_path / f)
    flag = tmp_path / "ran"
    with (tmp_path / "bongard.s").open("a") as fh:
        fh.write(f"execute(shell({term('touch ' + str(flag))})).\nexecute(halt).\n")
    ds = Dataset.from_ace(tmp_path / "bongard.s")
    assert not flag.exists()
    assert any("command execute(shell(" in n and "not run" in n for n in ds.settings.notes)


def test_a_kb_that_disagrees_with_the_settings_names_both(tmp_path):
    for f in ("mach.s", "mach.kb", "mach.bg"):
        shutil.copy(CONF / "settings" / f, tmp_path / f)
    s = tmp_path / "mach.s"
    text = s.read_text()
    s.write_text(text.replace("classes([fix,sendback,ok]).", "classes([fix,sendbak,ok])."))
    line = 1 + next(i for i, l in enumerate(text.splitlines()) if l.startswith("classes("))
    with pytest.raises(InputError, match=rf"mach\.kb:\d+: class sendback is not in classes/1 \[fix,sendbak,ok\]; "
                                         rf"classes/1 is at {re.escape(str(s))}:{line}"):
        Dataset.from_ace(s)
    s.write_text(text.replace("classes([fix,sendback,ok]).", ""))
    with pytest.raises(InputError, match=rf"mach\.kb:\d+: models layout: the settings declare neither classes/1 .*; "
                                         rf"the settings are {re.escape(str(s))}"):
        Dataset.from_ace(s)
    s.write_text(text.replace("classes([fix,sendback,ok]).", "classes([fix,ok,fix])."))
    with pytest.raises(InputError, match=rf"mach\.s:{line}: classes/1 lists fix twice"):
        Dataset.from_ace(s)


def test_accuracy_below_one_is_warned_about():
    from relnav.tilde.settings import parse_settings
    s = parse_settings([(Compound("accuracy", (0.9,)), 8, "accuracy(0.9)")], path="a.s")
    assert s.warnings == ["a.s:8: setting accuracy(0.9) is not used: relnav splits a node until it is pure "
                          "or minimal_cases/1 stops it, as ACE does with accuracy(1.0)"]
    with pytest.raises(InputError, match=r"a\.s:8: accuracy/1 needs a number in \(0, 1\]"):
        parse_settings([(Compound("accuracy", (2,)), 8, "accuracy(2)")], path="a.s")


@pytest.mark.parametrize("value,short", [("c45_safe_pruning", "c45"), ("safe_pruning", "safe"),
                                         ("none", "none"), ("c45", "c45"), ("safe", "safe")])
def test_pruning_names(value, short):
    from relnav.tilde.settings import parse_settings
    assert parse_settings([(Compound("pruning", (value,)), 3, f"pruning({value})")]).pruning == short


def test_settings_that_change_the_learning_task_are_refused(tmp_path):
    for f in ("bongard.s", "bongard.kb"):
        shutil.copy(CONF / "settings_full" / f, tmp_path / f)
    text = (tmp_path / "bongard.s").read_text()
    for bad, why in [("tilde_mode(regression).", r"bongard\.s:7: tilde_mode\(regression\) is not supported: "
                                                  r"relnav learns classification trees only"),
                     ("pruning(vsb).", r"bongard\.s:7: pruning/1 must be one of c45, c45_safe_pruning")]:
        (tmp_path / "bongard.s").write_text(text.replace("tilde_mode(classify).", bad))
        with pytest.raises(InputError, match=why):
            Dataset.from_ace(tmp_path / "bongard.s")


def test_rmode_constant_generator(tmp_path):
    """ACE's ``#(Counts*Var: Query, Mode)``: Var takes the answers of a member/2 or between/3 query
    (at most the last count of them); any other query is refused (it is not run), with the line."""
    from relnav.tilde.settings import parse_settings
    from relnav.prolog_text import Var

    def mode(t):
        return parse_settings([(Compound("rmode", (t,)), 4, "rmode(...)")], path="g.s").modes[0]
    cfg = Compound("config", (Compound("+", (Var("P"),)), Compound("+", (Var("S"),)), Var("X")))

    def gen(counts, query):
        return Compound("#", (Compound(":", (counts, query)), cfg))
    m = mode(gen(Compound("*", (Compound("*", (1, 5)), Var("X"))),
                 Compound("member", (Var("X"), ["up", "down", "up"]))))
    assert m.lits[0].args[2].kind == "#" and m.lits[0].args[2].consts == ("up", "down")
    m = mode(Compound(":", (3, gen(Compound("*", (2, Var("X"))), Compound("between", (1, 9, Var("X")))))))
    assert m.max_occ == 3 and m.lits[0].args[2].consts == (1, 2)
    with pytest.raises(InputError, match=r"g\.s:4: rmode\(#\(Counts\*Var: Query, Mode\)\): the query is not run"):
        mode(gen(Var("X"), Compound("config", (Var("_A"), Var("_B"), Var("X")))))
    # an argument no mode reading knows is shown as Prolog text, with the line
    with pytest.raises(InputError, match=r"g\.s:4: cannot read mode argument '>='\('\+'\(N\), '#'\)"):
        mode(Compound("load", (Compound(">=", (Compound("+", (Var("N"),)), "#")),)))
    # a whole file: the generated constants are the test's constants
    for f in ("bongard.s", "bongard.kb"):
        shutil.copy(CONF / "settings_full" / f, tmp_path / f)
    text = (tmp_path / "bongard.s").read_text()
    (tmp_path / "bongard.s").write_text(text.replace(
        "rmode(5: config(+P,+S,#)).", "rmode(5: #(1*5*D: member(D,[up,down]), config(+P,+S,D)))."))
    ds, m = _fit(tmp_path / "bongard.s")
    assert m.score(ds) == 1.0 and ds.settings.modes[4].lits[0].args[2].consts == ("up", "down")


# -- the shapes of ACE's Bongard and Mutagenesis sets ---------------------------------------------------

@pytest.mark.slow
def test_bongard_stand_in_both_layouts(tmp_path):
    """392 pictures, as many as ACE's Bongard set: both layouts, the same tree, 392/392."""
    trees = {}
    for layout in ("keys", "models"):
        ds, m = _fit(synth.write_dataset(tmp_path, f"bongard_{layout}",
                                         synth.ace_bongard(392, 0, layout)))
        assert ds.n == 392 and ds.layout == layout
        s = m.summary()
        assert (s["training_correct"], s["training_total"]) == (392, 392)
        trees[layout] = (s["nodes"], [l.counts.tolist() for l in _leaves(m.tree_)])
    assert trees["keys"] == trees["models"]


def _leaves(t):
    from relnav.tilde.tree import leaves
    return list(leaves(t))


@pytest.mark.slow
def test_mutagenesis_stand_in(tmp_path):
    """230 molecules in the shape of ACE's Mutagenesis files load unedited and learn."""
    path = synth.write_dataset(tmp_path, "muta", synth.ace_mutagenesis_keys(230, 0))
    ds, m = _fit(path)
    s = ds.settings
    assert ds.n == 230 and ds.layout == "keys" and s.classes is None
    assert ds.n_facts >= 13_000 and not s.warnings
    assert s.types[("eq", 2)] == ("any", "any")
    consts = sorted(len(a.consts) for mode in s.modes for l in mode.lits for a in l.args if a.consts)
    assert 9 in consts and 37 in consts
    assert len(s.lookaheads) == 3
    assert not any(str(k).startswith("e") for k in ds.names)   # bg-only molecules
    assert m.score(ds) >= 0.7826
