"""Bad ACE input: every error names the file and the line."""
from pathlib import Path

import pytest
from hypothesis import given, settings as hsettings, strategies as st

from relnav.errors import InputError, UnsafeInputError
from relnav.tilde.data import Dataset
from relnav.tilde.learner import TreeLearner
from relnav.tilde.settings import read_settings

S = """classes([fix, sendback, ok]).
typed_language(yes).
type(worn(comp)).
type(not_replaceable(comp)).
rmode(not_replaceable(+X)).
rmode(worn(+-X)).
"""
KB = """begin(model(1)).
sendback.
worn(engine).
end(model(1)).
begin(model(2)).
fix.
worn(gear).
end(model(2)).
"""
BG = "not_replaceable(engine).\n"


def write(tmp_path, s=S, kb=KB, bg=BG):
    (tmp_path / "d.s").write_text(s)
    (tmp_path / "d.kb").write_text(kb)
    (tmp_path / "d.bg").write_text(bg)
    return tmp_path / "d.s"


def err(tmp_path, **kw):
    with pytest.raises(InputError) as e:
        Dataset.from_ace(write(tmp_path, **kw))
    return e.value


def test_good_files_load(tmp_path):
    assert Dataset.from_ace(write(tmp_path)).n == 2


def test_rmode_undeclared_predicate_type(tmp_path):
    e = err(tmp_path, s=S + "rmode(broken(+X)).\n")
    assert e.path.endswith("d.s") and e.line == 7 and "broken/1" in str(e)


def test_rmode_undeclared_named_type(tmp_path):
    e = err(tmp_path, s=S + "rmode(worn(+part)).\n")
    assert e.line == 7 and "part" in str(e)


def test_rmode_predicate_not_in_data(tmp_path):
    e = err(tmp_path, s=S.replace("yes", "no") + "rmode(broken(+X)).\n")
    assert e.path.endswith("d.s") and e.line == 7 and "neither" in str(e)
    ds = Dataset.from_ace(write(tmp_path, s=S + "type(broken(comp)).\nrmode(broken(+X)).\n"))
    assert any("broken/1" in w for w in ds.settings.warnings)


def test_class_not_in_classes(tmp_path):
    e = err(tmp_path, kb=KB.replace("fix.", "mend."))
    assert e.path.endswith("d.kb") and e.line == 6 and "mend" in str(e)


def test_unterminated_model(tmp_path):
    e = err(tmp_path, kb=KB + "begin(model(3)).\nok.\n")
    assert e.line == 9 and "unterminated" in str(e)


def test_nested_model(tmp_path):
    e = err(tmp_path, kb=KB.replace("end(model(1)).\n", "", 1))
    assert e.line == 4 and "inside model 1" in str(e)


def test_key_fact_missing_key(tmp_path):
    s = S + "predict(machine(+M, -C)).\n"
    kb = "machine(m1, fix).\nworn(m1, gear).\nworn(gear).\n"
    e = err(tmp_path, s=s.replace("type(worn(comp))", "type(worn(m, comp))")
            .replace("rmode(worn(+-X))", "rmode(worn(+M, +-X))"), kb=kb)
    assert e.path.endswith("d.kb") and e.line == 3 and "key" in str(e)


@pytest.mark.parametrize("lines, line, what", [
    (["worn(m9, gear).", "worn."], 3, "not the key of any machine/2 example"),
    (["worn.", "worn(m9, gear)."], 3, "an atom"),
    (["worn(m1, X).", "worn(m9, gear).", "worn."], 4, "first argument m9"),
])
def test_key_layout_first_stray_fact_is_the_error(tmp_path, lines, line, what):
    """Among facts with no key and facts whose key is no example's, the first in the file is
    named, whatever its kind; a fact with a variable is a fact like any other."""
    s = (S + "predict(machine(+M, -C)).\n").replace("type(worn(comp))", "type(worn(m, comp))") \
        .replace("rmode(worn(+-X))", "rmode(worn(+M, +-X))")
    kb = "machine(m1, fix).\nworn(m1, gear).\n" + "\n".join(lines) + "\nmachine(m2, ok).\n"
    e = err(tmp_path, s=s, kb=kb)
    assert e.path.endswith("d.kb") and e.line == line and what in str(e), str(e)


def test_empty_example_set(tmp_path):
    e = err(tmp_path, kb="% nothing here\n\n% still nothing\n")
    assert e.path.endswith("d.kb") and e.line == 3 and "no examples" in str(e)
    assert "d.kb:3:" in str(e)
    # models layout: only facts outside any model
    e = err(tmp_path, kb="worn(gear).\n")
    assert e.path.endswith("d.kb") and e.line == 1 and "no examples" in str(e)
    # key layout: facts, but no target fact
    e = err(tmp_path, s=S + "predict(machine(+M, -C)).\n", kb="worn(m1, gear).\nworn(m2, chain).\n")
    assert e.path.endswith("d.kb") and e.line == 2 and "no examples" in str(e)
    assert "machine/2" in str(e)


def test_key_layout_class_not_in_classes(tmp_path):
    s = (S + "predict(machine(+M, -C)).\n").replace("type(worn(comp))", "type(worn(m, comp))") \
        .replace("rmode(worn(+-X))", "rmode(worn(+M, +-X))")
    e = err(tmp_path, s=s, kb="machine(m1, fix).\nworn(m1, gear).\nmachine(m2, mend).\n")
    assert e.path.endswith("d.kb") and e.line == 3 and "mend" in str(e)


def test_two_classes_in_one_model(tmp_path):
    e = err(tmp_path, kb=KB.replace("worn(gear).", "ok."))
    assert e.path.endswith("d.kb") and e.line == 7 and "second class" in str(e)


def test_errors_name_file_and_line_in_text(tmp_path):
    """The message itself (what the CLI prints) carries file:line."""
    e = err(tmp_path, kb=KB + "begin(model(3)).\nok.\n")
    assert "d.kb:9:" in str(e)
    e = err(tmp_path, s=S + "rmode(broken(+X)).\n")
    assert "d.s:7:" in str(e)


@pytest.mark.parametrize("which", ["s", "kb", "bg"])
def test_directive_rejected(tmp_path, which):
    files = {"s": S, "kb": KB, "bg": BG}
    files[which] = files[which] + ":- shell('echo pwned').\n"
    with pytest.raises(UnsafeInputError) as e:
        Dataset.from_ace(write(tmp_path, **files))
    assert e.value.path.endswith("d." + which) and e.value.line == files[which].count("\n")
    assert "directive" in str(e.value)


def test_bg_declarations_of_plain_prolog_accepted_not_run(tmp_path):
    """ACE consults the .bg as a Prolog program, so background files carry the declarations of
    one: dynamic, discontiguous, use_module/ensure_loaded of a library.  They are read, not run;
    a predicate declared dynamic without clauses fails when called."""
    _mach_with_bg(tmp_path, "", tail="unfixable(X) :- not_replaceable(X).\n")
    bg = (MACH / "mach.bg").read_text()
    plain = Dataset.from_ace(tmp_path / "mach.s")
    a = TreeLearner().fit(plain)
    (tmp_path / "mach.bg").write_text(
        ":- use_module(library(lists)).\n:- use_module(library(apply), [maplist/3]).\n"
        ":- ensure_loaded(library(ordsets)).\n:- dynamic broken/1, mark/2.\n"
        ":- discontiguous replaceable/1.\n" + bg
        + "unfixable(X) :- maplist(not_replaceable, [X]), \\+ broken(X).\n")
    ds = Dataset.from_ace(tmp_path / "mach.s")
    b = TreeLearner().fit(ds)
    assert ds.n == plain.n == 15
    assert "unfixable(" in a.program() and b.program() == a.program()
    assert b.predict(ds) == a.predict(plain)
    # not run: the file was never loaded as a source file, and its declarations (run in any
    # module, e.g. user, by consulting it) defined nothing outside the data set's module
    from relnav.bridge import get_engine
    engine = get_engine()
    bg_path = str((tmp_path / "mach.bg").resolve())
    assert engine.value("(source_file(F) -> R = yes ; R = no)", "R", F=bg_path) == "no"
    leaked = engine.value("findall(M, ( current_module(M), M \\== D, member(P, [broken/1, mark/2]),"
                          " current_predicate(M:P) ), Ms)", "Ms", D=ds.module)
    assert leaked == []
    # read: in the data set's module the declared predicates exist without clauses
    assert engine.value("aggregate_all(count, ( member(N/A, [broken/1, mark/2]), functor(H, N, A),"
                        " predicate_property(D:H, dynamic), \\+ clause(D:H, _) ), C)", "C",
                        D=ds.module) == 2


@pytest.mark.parametrize("directive, why", [
    (":- use_module(library(process)).", "only the libraries"),
    (":- use_module(library(lists)), shell(ls).", "directive rejected"),
    (":- initialization(main).", "directive rejected"),
    (":- dynamic(foo).", "needs Name/Arity"),
    (":- discontiguous 3.", "needs Name/Arity"),
    (":- ensure_loaded('/etc/passwd').", "only the libraries"),
    (":- dynamic format/2.", "format/2 is a built-in or reserved predicate and cannot be declared dynamic"),
    (":- dynamic term_expansion/2.", "term_expansion/2 is a built-in or reserved predicate"),
    (":- discontiguous shell/1.", "shell/1 is a built-in or reserved predicate and cannot be declared discontiguous"),
    (":- use_module(library(lists), [shell/1]).", "shell/1 is not exported by library(lists)"),
    (":- use_module(library(lists), [append/3, shell//0]).", "shell//0 is not exported by library(lists)"),
    (":- use_module(library(apply), [maplist]).", "import list of library(apply) must be a list of Name/Arity"),
    (":- use_module(library(lists), except([append/3])).", "must be a list of Name/Arity"),
])
def test_bg_other_directives_still_rejected(tmp_path, directive, why):
    with pytest.raises(InputError) as e:
        Dataset.from_ace(write(tmp_path, bg=BG + directive + "\n"))
    assert e.value.path.endswith("d.bg") and e.value.line == 2 and why in str(e.value)
    assert directive.rstrip(".").replace(":- ", ":-").split("(")[0] in str(e.value)   # the term


def test_bg_undefined_predicate_named_like_a_builtin(tmp_path):
    """A user predicate that merely starts like an I/O built-in (seen/1, opens/2) is reported
    as undeclared, not as a predicate that blocks."""
    for call in ("seen(X)", "opens(X, Y)", "closed(X)"):
        with pytest.raises(UnsafeInputError) as e:
            Dataset.from_ace(write(tmp_path, bg=BG + f"p(X) :- worn(X), {call}.\n"))
        assert "neither a declared predicate" in str(e.value), call
    with pytest.raises(UnsafeInputError, match="blocks, waits"):
        Dataset.from_ace(write(tmp_path, bg=BG + "p(X) :- worn(X), see(X).\n"))


def test_bg_body_calling_unsafe(tmp_path):
    with pytest.raises(UnsafeInputError) as e:
        Dataset.from_ace(write(tmp_path, bg=BG + "p(X) :- worn(X), shell(ls).\n"))
    assert e.value.line == 2


def test_malformed_setting(tmp_path):
    with pytest.raises(InputError) as e:
        read_settings(write(tmp_path, s=S + "minimal_cases(two).\n"))
    assert e.value.line == 7


def test_fit_empty_ids(tmp_path):
    ds = Dataset.from_ace(write(tmp_path))
    with pytest.raises(InputError):
        TreeLearner().fit(ds, ids=[])


@hsettings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(st.sampled_from(["fix", "sendback", "ok"]),
                          st.lists(st.sampled_from(["gear", "engine", "chain", "it's", "Big Wheel"]),
                                   max_size=4)),
                min_size=1, max_size=8))
def test_kb_loader_round_trip(tmp_path_factory, models):
    """Whatever the models, the loader numbers them in order and keeps every fact."""
    from relnav.prolog_text import Compound, term
    d = tmp_path_factory.mktemp("kb")
    lines = []
    for i, (c, parts) in enumerate(models, 1):
        lines += [f"begin(model({i})).", f"{c}."] + [f"worn({term(p)})." for p in parts]
        lines.append(f"end(model({i})).")
    (d / "d.s").write_text(S)
    (d / "d.kb").write_text("\n".join(lines) + "\n")
    (d / "d.bg").write_text(BG)
    ds = Dataset.from_ace(d / "d.s", d / "d.kb", d / "d.bg")
    assert ds.n == len(models)
    assert [ds.classes[k] for k in ds.y] == [c for c, _ in models]
    facts = ds.example_facts()
    assert [sorted(f.args[0] for f in fs) for fs in facts] == [sorted(p) for _, p in models]


KS = """classes([pos, neg]).
predict(pic(+P, -C)).
typed_language(yes).
type(pic(key, class)).
type(shape(key, obj, kind)).
rmode(shape(+P, -O, #)).
"""


@hsettings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(st.sampled_from(["pos", "neg"]),
                          st.lists(st.sampled_from(["circle", "square", "it's"]), max_size=4)),
                min_size=1, max_size=8),
       st.randoms(use_true_random=False))
def test_key_layout_loader_groups_facts(tmp_path_factory, pics, rnd):
    """Key layout: whatever the order of the lines, each example gets exactly its own facts."""
    from relnav.prolog_text import term
    d = tmp_path_factory.mktemp("keys")
    lines = []
    for i, (c, kinds) in enumerate(pics, 1):
        key = term(f"p{i}") if i % 2 else str(i)
        lines.append(f"pic({key}, {c}).")
        lines += [f"shape({key}, o{j}, {term(k)})." for j, k in enumerate(kinds)]
    rnd.shuffle(lines)
    (d / "k.s").write_text(KS)
    (d / "k.kb").write_text("\n".join(lines) + "\n")
    ds = Dataset.from_ace(d / "k.s")
    assert ds.layout == "keys" and ds.n == len(pics)
    by_key = {str(n): (ds.classes[y], fs) for n, y, fs in zip(ds.names, ds.y, ds.example_facts())}
    for i, (c, kinds) in enumerate(pics, 1):
        cls, facts = by_key[f"p{i}" if i % 2 else str(i)]
        assert cls == c and sorted(f.args[2] for f in facts) == sorted(kinds)


MACH = Path(__file__).parent / "data" / "ace" / "mach"


def _mach_with_bg(tmp_path, bg_extra, tail=""):
    """The mach example with ``unfixable/1`` in the language, ``bg_extra`` put before its
    background and ``tail`` after it; returns the settings path."""
    import shutil

    for f in MACH.glob("mach.*"):
        shutil.copy(f, tmp_path / f.name)
    bg = (tmp_path / "mach.bg").read_text()
    (tmp_path / "mach.s").write_text((tmp_path / "mach.s").read_text().replace(
        "rmode(not_replaceable(+X)).", "rmode(unfixable(+X)).").replace(
        "type(worn(comp)).", "type(worn(comp)).\ntype(unfixable(comp))."))
    (tmp_path / "mach.bg").write_text(bg_extra + bg + tail)
    return tmp_path / "mach.s"


@pytest.mark.parametrize("decl", [":- dynamic broken/1.\n", ":- use_module(library(lists)).\n",
                                  ":- discontiguous replaceable/1.\n"])
def test_bg_declarations_predict_on_python_examples(tmp_path, decl):
    """Predicting raw Examples re-uses the background as learning read it, declarations too."""
    from relnav.prolog_text import Compound
    from relnav.tilde.data import Example

    body = ", \\+ broken(X)" if "broken" in decl else ""
    s = _mach_with_bg(tmp_path, decl + f"unfixable(X) :- not_replaceable(X){body}.\n")
    m = TreeLearner().fit(Dataset.from_ace(s))
    exs = [Example((Compound("worn", ("engine",)),), "ok"), Example((Compound("worn", ("gear",)),), "ok"),
           Example((), "ok")]
    assert m.predict(exs) == ["sendback", "fix", "ok"]


@pytest.mark.skipif(__import__("shutil").which("swipl") is None, reason="swipl not installed")
def test_saved_program_keeps_declared_dynamic_predicates(tmp_path):
    """A predicate the .bg declares dynamic and gives no clauses is declared in the saved
    program, so that plain SWI-Prolog consults it and the call fails instead of raising."""
    import subprocess
    from relnav.prolog_text import term
    from relnav.tilde.export import load_program, program_predict, save_model

    s = _mach_with_bg(tmp_path, ":- dynamic broken/1.\n"
                      "unfixable(X) :- not_replaceable(X), \\+ broken(X).\n")
    ds = Dataset.from_ace(s)
    m = TreeLearner().fit(ds)
    path = save_model(m, tmp_path / "m.pl")
    assert ":- dynamic broken/1.\n" in path.read_text()
    from relnav.prolog_text import Compound
    assert program_predict(load_program(path), [[Compound("worn", ("engine",))]]) == ["sendback"]
    goal = (f"consult({term(str(path))}), class([worn(engine)], C), writeq(C), nl, "
            "(catch(broken(x), E, (print_message(error, E), fail)) -> true ; true)")
    out = subprocess.run(["swipl", "-q", "-g", goal, "-t", "halt"], capture_output=True,
                         text=True, timeout=60)
    assert out.returncode == 0 and out.stderr == "", out.stderr
    assert out.stdout.strip() == "sendback"


@pytest.mark.parametrize("decl", [":- dynamic unused/1.\n", ":- use_module(library(lists)).\n"])
def test_key_layout_bg_declarations_saved(tmp_path, decl):
    """Key layout: a .bg with declarations learns, saves (--out), loads back and consults
    (its clauses in the file's order, so the discontiguous declaration is kept)."""
    import shutil
    import subprocess
    from pathlib import Path
    from relnav.prolog_text import term
    from relnav.tilde.export import load_program, program_predict_keys, save_model

    src = Path(__file__).parent / "data" / "ace" / "conformance" / "keys_no_classes"
    for f in src.glob("bongard.*"):
        shutil.copy(f, tmp_path / f.name)
    (tmp_path / "bongard.bg").write_text(":- discontiguous helper/1.\n" + decl
                                         + "helper(a).\nother(b).\nhelper(X) :- X = X.\n")
    ds = Dataset.from_ace(tmp_path / "bongard.s")
    m = TreeLearner().fit(ds)
    path = save_model(m, tmp_path / "k1.pl")
    got = program_predict_keys(load_program(path), m._key_target(), ds.names, ds.example_facts())
    assert got == m.predict(ds)
    if shutil.which("swipl"):
        out = subprocess.run(["swipl", "-q", "-g", f"consult({term(str(path))}), helper(a)",
                              "-t", "halt"], capture_output=True, text=True, timeout=60)
        assert out.returncode == 0 and "Warning" not in out.stderr, out.stderr


def test_bg_calls_apply_meta_predicates(tmp_path):
    """library(apply)'s maplist/include/exclude/partition/foldl may be called with a closure that
    is a declared or safe predicate (an example predicate too: the key is threaded into it)."""
    import shutil
    import subprocess
    from relnav.prolog_text import term
    from relnav.tilde.export import load_program, program_predict, save_model

    s = _mach_with_bg(tmp_path, "unfixable(X) :- not_replaceable(X), worn(X).\n")
    plain = TreeLearner().fit(Dataset.from_ace(s))
    s = _mach_with_bg(tmp_path, (
        ":- use_module(library(apply), [maplist/2, include/3, foldl/4]).\n"
        "unfixable(X) :- maplist(not_replaceable, [X]), include(worn, [X], [_]),\n"
        "    exclude(replaceable, [X], [X]), partition(atom, [X], [X], []),\n"
        "    foldl(plus1, [X], 0, 1), maplist(atom, [X]), maplist(=(X), [X]).\n"
        "plus1(_, A, B) :- B is A + 1.\n"))
    ds = Dataset.from_ace(s)
    m = TreeLearner().fit(ds)
    assert "unfixable(" in m.program() and m.program() == plain.program()
    path = save_model(m, tmp_path / "m.pl")
    from relnav.prolog_text import Compound
    exs = [[Compound("worn", ("engine",))], [Compound("worn", ("gear",))]]
    assert program_predict(load_program(path), exs) == ["sendback", "fix"]
    if shutil.which("swipl"):
        goal = (f"consult({term(str(path))}), class([worn(engine)], C), writeq(C), nl")
        out = subprocess.run(["swipl", "-q", "-g", goal, "-t", "halt"], capture_output=True,
                             text=True, timeout=60)
        assert out.returncode == 0 and out.stderr == "" and out.stdout.strip() == "sendback", out


@pytest.mark.parametrize("call", ["maplist(shell, [X])", "maplist(G, [X])", "include(nope, [X], _)",
                                  "foldl(3, [X], 0, _)", "maplist(call, [X])",
                                  "maplist([Y]>>shell(Y), [X])"])
def test_bg_apply_closure_unsafe_rejected(tmp_path, call):
    with pytest.raises(UnsafeInputError) as e:
        Dataset.from_ace(write(tmp_path, bg=BG + f"p(X) :- worn(X), {call}.\n"))
    assert e.value.path.endswith("d.bg") and e.value.line == 2


@pytest.mark.parametrize("body", [
    "maplist(triangle(P), [_])",
    "maplist(maplist(triangle(P)), [[_]])",
    "maplist(maplist(maplist(triangle(P))), [[[_]]])",
    "include(maplist(triangle(P)), [[_]], [_])",
    "exclude(maplist(triangle(P)), [[_]], [])",
])
def test_key_layout_nested_apply_closures_reach_the_examples(tmp_path, body):
    """A closure inside a closure that calls an example predicate reaches the example's facts
    as the predicate called directly does (the key is threaded through every level)."""
    import shutil
    from pathlib import Path

    src = Path(__file__).parent / "data" / "ace" / "conformance" / "keys_no_classes"
    for f in src.glob("bongard.*"):
        shutil.copy(f, tmp_path / f.name)
    s = tmp_path / "bongard.s"
    s.write_text(s.read_text() + "type(has_tri(pic)).\nrmode(has_tri(+P)).\n")
    bg = tmp_path / "bongard.bg"

    def holds(text):
        bg.write_text(":- use_module(library(apply)).\n" + f"has_tri(P) :- {text}.\n")
        ds = Dataset.from_ace(s)
        return ds.engine.value(
            "findall(N, (relnav_tilde_data:tilde_example(D, K, _, N), "
            "relnav_tilde_data:tilde_stored(D, K, has_tri(N), G), once(D:G)), Ns)", "Ns", D=ds.module)

    direct = holds("triangle(P, _)")
    assert direct[:5] == [2, 3, 4, 5, 6] and 1 not in direct
    assert holds(body) == direct
