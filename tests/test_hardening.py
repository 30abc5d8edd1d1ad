"""Regression tests of issue 12 for the input paths of T-R programs, demo CSVs, trace files,
graph files, label mappings, option values and output files (items 1, 4, 5, 6 and 7).

Each test runs the real command (``relnav.cli.main``) or the reading function and checks
the error the user sees: exit 2, the file (and the line where the fault has one), no
Prolog or Python internals.  The reader's, the bridge's and the ACE reader's items are
tested on their own branches; tests/test_fuzz.py runs every reproducer of the issue.
"""
from __future__ import annotations

import json
import os
import re
from pathlib import Path

import pytest

from relnav.cli import main
from relnav.errors import InputError
from relnav.prolog_text import Compound

ROOT = Path(__file__).resolve().parents[1]
BOT_TR = ROOT / "relnav/domains/botworld_tr.pl"
BOT_MODEL = ROOT / "relnav/domains/botworld_model.pl"
BOT = ("grabbing", "at_bar", "facing_bar", "on_midline", "facing_midline", "ccwb", "ccwg")
INTERNALS = ("Traceback", "nb_getval", "StopIteration", "world vocabulary", "n_places",
             "without an answer", "Domain error")


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out = capsys.readouterr()
    return code, out.out, out.err


def clear_error(capsys, argv, path, line=None):
    """Run ``argv``; assert exit 2 with an error naming ``path`` (and ``path:line`` when
    ``line`` is an int, some line when ``line`` is True); return the message."""
    code, _, err = run(capsys, *argv)
    assert code == 2, err
    msg = next(ln for ln in err.splitlines() if ": error: " in ln)
    assert str(path) in msg, msg
    if line is True:
        assert re.search(re.escape(str(path)) + r":\d+:", msg), msg
    elif line is not None:
        assert f"{path}:{line}:" in msg, msg
    assert not any(x in err for x in INTERNALS), err
    return msg


def csv_text(names, rows, goal):
    lines = [",".join(list(names) + ["action"])]
    lines += [",".join([str(v) for v in r] + [a]) for r, a in rows]
    lines.append(",".join([str(v) for v in goal] + ["goal"]))
    return "\n".join(lines) + "\n"


def demos(tmp_path, text, name="d.csv"):
    d = tmp_path / "demos"
    d.mkdir(exist_ok=True)
    p = d / name
    (p.write_bytes if isinstance(text, bytes) else p.write_text)(text)
    return d, p


# -- item 4/5/6: T-R programs ------------------------------------------------------------------
@pytest.mark.parametrize("text", ["", "% only a comment\n/* and a block */\n"])
def test_empty_or_comment_only_program_is_a_clear_error(capsys, tmp_path, text):
    p = tmp_path / "p.pl"
    p.write_text(text)
    for argv in (["tr", "run", p, "--env", "botworld"], ["tr", "check", p, "--model", "botworld"]):
        msg = clear_error(capsys, argv, p)
        assert "no T-R program" in msg


def test_unknown_action_is_named_with_its_rule_line(capsys, tmp_path):
    p = tmp_path / "p.pl"
    p.write_text(BOT_TR.read_text() + "tr_rule(grab_bar, 9, true, durative(fly_away)).\n")
    line = len(p.read_text().splitlines())
    msg = clear_error(capsys, ["tr", "run", p, "--env", "botworld", "--max-ticks", "5"], p, line)
    assert "fly_away" in msg


def test_program_of_another_world_is_a_clear_error(capsys):
    msg = clear_error(capsys, ["tr", "run", BOT_TR, "--env", "corner", "--sim", "own",
                               "--max-ticks", "5"], BOT_TR, True)
    assert "not an action of world" in msg


def test_nn_without_features_is_rejected_at_its_line(capsys, tmp_path):
    p = tmp_path / "p.pl"
    p.write_text(BOT_TR.read_text() + "tr_rule(grab_bar, 9, nn(missing, 1), nil).\n")
    line = len(p.read_text().splitlines())
    msg = clear_error(capsys, ["tr", "check", p, "--model", "botworld"], p, line)
    assert "tr_features(missing" in msg


def test_nn_conditions_work_in_tr_check(capsys, tmp_path):
    """A learned nearest-neighbour program is checkable: no memo variable is assumed."""
    p = tmp_path / "p.pl"
    p.write_text("tr_program(p).\ntr_features(p, [at_bar]).\ntr_proto(p, 1, [1.0]).\n"
                 "tr_proto(p, 2, [0.0]).\ntr_rule(p, 1, nn(p, 1), nil).\n"
                 "tr_rule(p, 2, nn(p, 2), durative(move)).\n")
    code, out, err = run(capsys, "tr", "check", p, "--model", "botworld")
    assert code in (0, 1) and "regression property" in out, err


def test_always_false_constraint_is_rejected_not_reported_as_holding(capsys, tmp_path):
    m = tmp_path / "m.pl"
    m.write_text(BOT_MODEL.read_text() + "constraint(fail).\n")
    line = len(m.read_text().splitlines())
    msg = clear_error(capsys, ["tr", "check", BOT_TR, "--model", m], m, line)
    assert "no state" in msg


def test_root_naming_no_program_is_a_clear_error(capsys):
    msg = clear_error(capsys, ["tr", "run", BOT_TR, "--env", "botworld", "--root", "nosuch"], BOT_TR)
    assert "--root" in msg


def test_condition_walks_are_iterative():
    """20,000 conjuncts and 100,000 nested negations: no RecursionError in Python."""
    from relnav.tr.program import check_condition, normalize, parse_terms

    conj = "at_bar"
    for _ in range(20_000):
        conj = Compound(",", ("at_bar", conj))
    neg = "at_bar"
    for _ in range(100_000):
        neg = Compound("\\+", (neg,))
    for cond in (conj, neg):
        check_condition(cond)
        assert same(normalize(cond), cond)
        ps = parse_terms([(Compound("tr_program", ("p",)), 1, None),
                          (Compound("tr_rule", ("p", 1, cond, "nil")), 2, None)], path="p.pl")
        assert same(ps["p"].rules[0].condition, cond)


def same(a, b) -> bool:
    """Equality of terms without recursion (dataclass == recurses)."""
    stack = [(a, b)]
    while stack:
        x, y = stack.pop()
        if isinstance(x, Compound) and isinstance(y, Compound):
            if x.name != y.name or len(x.args) != len(y.args):
                return False
            stack.extend(zip(x.args, y.args))
        elif type(x) is not type(y) or x != y:
            return False
    return True


def test_wide_squish_conditions_are_written_shallow():
    from relnav.tr.squish import _conjunction

    parts = [f"p{i}" for i in range(100_000)]
    text = _conjunction(parts)
    depth, best = 0, 0
    for ch in text:
        depth += ch == "("
        depth -= ch == ")"
        best = max(best, depth)
    assert best <= 6 and re.findall(r"p\d+", text) == parts       # same parts, same order
    assert _conjunction([f"p{i}" for i in range(17)]) == ", ".join(f"p{i}" for i in range(17))


def test_600_column_csv_learns_a_program_that_reads_back(capsys, tmp_path):
    names = [f"s{i}" for i in range(600)]
    d, _ = demos(tmp_path, csv_text(names, [([0.0] * 600, "move"), ([0.5] * 600, "move")], [1.0] * 600))
    out = tmp_path / "o.pl"
    for gen in ("box", "classifier", "nn"):
        code, _, err = run(capsys, "tr", "learn", "--demos", d, "--generalizer", gen, "--out", out)
        assert code == 0, err
        code, o, err = run(capsys, "tr", "check", out, "--model", "botworld")
        assert code in (0, 1) and "regression property" in o, err


# -- item 4: demo CSVs ---------------------------------------------------------------------------
@pytest.mark.parametrize("row,what", [("nan", "finite"), ("inf", "finite"), ("x", "numbers"),
                                      ('"' + "1" * 140_000 + '"', "field")])
def test_bad_csv_values_name_file_and_line(capsys, tmp_path, row, what):
    d, p = demos(tmp_path, ",".join(BOT + ("action",)) + "\n" + ",".join([row] + ["0"] * 6 + ["move"])
                 + "\n" + ",".join(["1"] * 7 + ["goal"]) + "\n")
    msg = clear_error(capsys, ["tr", "learn", "--demos", d, "--out", tmp_path / "o.pl"], p, 2)
    assert what in msg


def test_csv_not_utf8_names_file_and_line(capsys, tmp_path):
    d, p = demos(tmp_path, b"a,action\n0,move\n\xff\xfe,move\n1,goal\n")
    msg = clear_error(capsys, ["tr", "learn", "--demos", d, "--out", tmp_path / "o.pl"], p, 3)
    assert "UTF-8" in msg


def test_directory_named_csv_is_a_clear_error(capsys, tmp_path):
    d, _ = demos(tmp_path, csv_text(["a"], [([0.0], "move")], [1.0]), "y.csv")
    (d / "x.csv").mkdir()
    msg = clear_error(capsys, ["tr", "learn", "--demos", d, "--out", tmp_path / "o.pl"], d / "x.csv")
    assert "directory" in msg


def test_100000_columns_are_refused_at_the_header(capsys, tmp_path):
    n = 100_000
    d, p = demos(tmp_path, csv_text([f"s{i}" for i in range(n)], [([0] * n, "move")], [1] * n))
    msg = clear_error(capsys, ["tr", "learn", "--demos", d, "--out", tmp_path / "o.pl"], p, 1)
    assert "at most" in msg


@pytest.mark.parametrize("how", ["missing", "file"])
def test_demo_folder_that_is_not_one(capsys, tmp_path, how):
    d = tmp_path / "demos"
    if how == "file":
        d.write_text("x")
    clear_error(capsys, ["tr", "learn", "--demos", d, "--out", tmp_path / "o.pl"], d)


# -- items 4/5: trace files ------------------------------------------------------------------------
@pytest.fixture(scope="module")
def trace_text(tmp_path_factory):
    p = tmp_path_factory.mktemp("tr") / "t.pl"
    assert main(["traces", "hotel_h", "--out", str(p)]) == 0
    return p.read_text()


@pytest.mark.parametrize("step,what", [
    ("step(9, x, [in(r5)], gotoRHP(r5, r4)).", "index"),
    ("step(1, 0, [in(r5)], shell(ls)).", "not an action of the domain"),
    ("step(1, 0, notalist, gotoRHP(r5, r4)).", "list"),
    ("step(1, 0, [], gotoRHP(r5, r4)).", "in(Place)"),
    ("step(1, 0, [in(r5)], 42).", "ground compound"),
    ("step(x, 0, [in(r5)], gotoRHP(r5, r4)).", "positive integer"),
    ("step(1, 0, [in(X)], gotoRHP(r5, r4)).", "ground"),
    ("step(1, 0, [in(r5)], gotoRHP(r5, r4)).\nstep(1, 0, [in(r5)], gotoRHP(r5, r4)).", "two steps"),
    ("trace(1, hotel_h, r9).", "declared twice"),
    ("ro(r1).", "expected trace"),
])
def test_bad_trace_steps_name_the_trace_file_and_line(capsys, tmp_path, trace_text, step, what):
    head, _, rest = trace_text.partition("\n")
    p = tmp_path / "t.pl"
    p.write_text(head + "\n" + step + "\n" + rest)
    msg = clear_error(capsys, ["learn", p, "--out", tmp_path / "p.pl"], p, True)
    assert what in msg
    assert not list(tmp_path.glob("*.tmp")) and not (tmp_path / "p.pl").exists()


def test_a_trace_file_without_traces(capsys, tmp_path):
    p = tmp_path / "t.pl"
    p.write_text("% relnav traces\nstep(1, 0, [in(r5)], gotoRHP(r5, r4)).\n")
    clear_error(capsys, ["learn", p, "--out", tmp_path / "p.pl"], p, 2)


def test_learn_names_a_missing_file(capsys, tmp_path):
    msg = clear_error(capsys, ["learn", tmp_path / "nosuch.pl", "--out", tmp_path / "p.pl"],
                      tmp_path / "nosuch.pl")
    assert "file does not exist" in msg


def test_learn_names_a_world_without_traces(capsys, tmp_path):
    w = tmp_path / "w.pl"
    w.write_text("world(w).\nro(a).\nro(b).\ncon(a, b).\n")
    clear_error(capsys, ["learn", w, "--out", tmp_path / "p.pl"], w)


# -- item 4: graph JSON, GraphML, label mappings --------------------------------------------
def node_link(tmp_path, doc):
    p = tmp_path / "g.json"
    p.write_text(doc if isinstance(doc, str) else json.dumps(doc))
    return p


@pytest.mark.parametrize("first_id", [[1, 2], {"a": 1}, None, True, 1.5])
def test_node_ids_that_are_not_texts_or_integers(capsys, tmp_path, first_id):
    p = node_link(tmp_path, {"nodes": [{"id": first_id, "label": "ro"}, {"id": "b", "label": "main"}],
                             "links": [{"source": first_id, "target": "b"}]})
    msg = clear_error(capsys, ["import", "graph", p, "--out", tmp_path / "w.pl"], p)
    assert "id" in msg


@pytest.mark.parametrize("attrs,what", [({"x": "abc", "y": 1}, "x"), ({"x": 1, "y": float("nan")}, "y"),
                                        ({"floor": "1e400"}, "floor"), ({"pos": [1]}, "pos"),
                                        ({"label": [1]}, "label"), ({"rect": "1,2,3,x"}, "rect")])
def test_bad_node_attributes(capsys, tmp_path, attrs, what):
    node = {"id": "a", "label": "ro", **attrs}
    p = node_link(tmp_path, {"nodes": [node, {"id": "b", "label": "main"}],
                             "links": [{"source": "a", "target": "b"}]})
    msg = clear_error(capsys, ["import", "graph", p, "--out", tmp_path / "w.pl"], p)
    assert what in msg


@pytest.mark.parametrize("doc", ["[" * 100_000 + "]" * 100_000,
                                 '{"nodes": [], "graph": ' + "[" * 50_000 + "]" * 50_000 + "}"])
def test_deeply_nested_graph_json(capsys, tmp_path, doc):
    p = node_link(tmp_path, doc)
    clear_error(capsys, ["import", "graph", p, "--out", tmp_path / "w.pl"], p)


def test_graph_attributes_are_checked(capsys, tmp_path):
    p = node_link(tmp_path, {"graph": {"start": "nowhere"}, "nodes": [{"id": "a", "label": "main"}],
                             "links": []})
    assert "start" in clear_error(capsys, ["import", "graph", p, "--out", tmp_path / "w.pl"], p)
    p = node_link(tmp_path, {"graph": [1], "nodes": [{"id": "a", "label": "main"}], "links": []})
    clear_error(capsys, ["import", "graph", p, "--out", tmp_path / "w.pl"], p)


def test_graphml_floor_overflow(capsys, tmp_path):
    p = tmp_path / "g.graphml"
    p.write_text('<?xml version="1.0"?><graphml xmlns="http://graphml.graphdrawing.org/xmlns">'
                 '<key id="label" for="node" attr.name="label" attr.type="string"/>'
                 '<key id="floor" for="node" attr.name="floor" attr.type="string"/>'
                 '<graph edgedefault="undirected"><node id="a"><data key="label">main</data>'
                 f'<data key="floor">{"9" * 400}</data></node></graph></graphml>')
    assert "floor" in clear_error(capsys, ["import", "graph", p, "--out", tmp_path / "w.pl"], p)


@pytest.mark.parametrize("raw,line", [(b'{"office":\n "\xff"}', 2),
                                      (("{\"a\": " + "[" * 100_000 + "]" * 100_000 + "}").encode(), None),
                                      (b'{"office": "flying"}', None), (b'["ro"]', None)])
def test_bad_label_mappings(capsys, tmp_path, raw, line):
    p = tmp_path / "l.json"
    p.write_bytes(raw)
    clear_error(capsys, ["import", "indoorgml", ROOT / "tests/data/indoorgml/clean.gml", "--labels", p,
                         "--out", tmp_path / "w.pl"], p, line)


# -- item 5: option values -------------------------------------------------------------------
@pytest.mark.parametrize("argv,option", [
    (["generate", "--places", "-5", "--seed", "1", "--out", "{t}/w.pl"], "--places"),
    (["generate", "--places", "10000000000", "--seed", "1", "--out", "{t}/w.pl"], "--places"),
    (["traces", "hotel_h", "--max-per-start", "0", "--out", "{t}/t.pl"], "--max-per-start"),
    (["solve", "hotel_h", "--gamma", "nan"], "--gamma"),
    (["navigate", "hotel_h", "--method", "lrta", "--noise", "2"], "--noise"),
    (["tr", "learn", "--demos", "{t}", "--margin", "-1", "--out", "{t}/o.pl"], "--margin"),
])
def test_bad_option_values_name_the_option(capsys, tmp_path, argv, option):
    with pytest.raises(SystemExit) as exc:
        main([a.replace("{t}", str(tmp_path)) for a in argv])
    err = capsys.readouterr().err
    assert exc.value.code == 2 and f"argument {option}" in err and "n_places" not in err, err


# -- item 4/7: --out ---------------------------------------------------------------------------------
OUT_COMMANDS = {
    "learn": ["learn", "hotel_h", "--out"],
    "traces": ["traces", "hotel_h", "--out"],
    "tilde": ["tilde", ROOT / "tests/data/ace/mach/mach.s", "--out"],
    "demo": ["demo", "--runs", "1", "--out"],
    "tr learn": ["tr", "learn", "--demos", "{t}/demos", "--out"],
    "tr convert": ["tr", "convert", "{t}/p.pl", "--world", "hotel_h", "--out"],
    "import graph": ["import", "graph", "{t}/g.json", "--out"],
}


@pytest.fixture
def out_inputs(tmp_path):
    demos(tmp_path, csv_text(BOT, [([0.0] * 7, "move")], [1.0] * 7))
    (tmp_path / "p.pl").write_text("not used: the output is refused first\n")
    node_link(tmp_path, {"nodes": [{"id": "a", "label": "ro"}, {"id": "b", "label": "main"}],
                         "links": [{"source": "a", "target": "b"}]})
    (tmp_path / "adir").mkdir()
    (tmp_path / "afile").write_text("x")
    return tmp_path


@pytest.mark.parametrize("cmd", sorted(OUT_COMMANDS))
@pytest.mark.parametrize("target,named", [("{t}/adir", "{t}/adir"), ("{t}/nope/x.pl", "{t}/nope"),
                                          ("{t}/afile/x.pl", "{t}/afile"), ("/proc/x.pl", "/proc"),
                                          ("/proc", "/proc")])
def test_bad_out_is_a_clear_error_before_any_work(capsys, out_inputs, cmd, target, named):
    t = str(out_inputs)
    argv = [str(a).replace("{t}", t) for a in OUT_COMMANDS[cmd]] + [target.replace("{t}", t)]
    before = sorted(os.listdir(t))
    clear_error(capsys, argv, named.replace("{t}", t))
    assert sorted(os.listdir(t)) == before                   # nothing written, no temporary file


@pytest.mark.parametrize("cmd", ["traces", "learn", "tr learn", "import graph"])
def test_out_through_a_symlink_writes_the_target_and_keeps_the_link(capsys, out_inputs, cmd):
    t = out_inputs
    (t / "real.pl").write_text("old\n")
    (t / "link.pl").symlink_to(t / "real.pl")
    argv = [str(a).replace("{t}", str(t)) for a in OUT_COMMANDS[cmd]] + [t / "link.pl"]
    code, _, err = run(capsys, *argv)
    assert code == 0, err
    assert (t / "link.pl").is_symlink() and (t / "real.pl").read_text() != "old\n"


def test_failed_traces_leaves_no_tmp(capsys, tmp_path, monkeypatch):
    """Neither a refused --out nor a failure while the file is written leaves NAME.tmp."""
    (tmp_path / "t.pl").mkdir()
    code, _, _ = run(capsys, "traces", "hotel_h", "--out", tmp_path / "t.pl")
    assert code == 2 and sorted(p.name for p in tmp_path.iterdir()) == ["t.pl"]

    def full_disk(src, dst):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", full_disk)
    msg = clear_error(capsys, ["traces", "hotel_h", "--out", tmp_path / "u.pl"], tmp_path / "u.pl")
    assert "No space left" in msg and sorted(p.name for p in tmp_path.iterdir()) == ["t.pl"]


def test_tr_demos_writes_its_folder_and_refuses_a_file(capsys, tmp_path):
    code, _, err = run(capsys, "tr", "demos", "--env", "botworld", "--runs", "1", "--out", tmp_path / "d")
    assert code == 0, err
    assert [p.name for p in (tmp_path / "d").iterdir()] == ["demo_000.csv"]
    (tmp_path / "f").write_text("x")
    clear_error(capsys, ["tr", "demos", "--env", "botworld", "--runs", "1", "--out", tmp_path / "f"],
                tmp_path / "f")


# -- item 7: the atomic writer ---------------------------------------------------------------------
def test_atomic_writer_cleans_up_on_any_failure(tmp_path):
    from relnav.files import atomic_open

    p = tmp_path / "x.txt"
    p.write_text("old")
    with pytest.raises(RuntimeError):
        with atomic_open(p) as fh:
            fh.write("half")
            raise RuntimeError("the writer failed")
    assert p.read_text() == "old" and sorted(q.name for q in tmp_path.iterdir()) == ["x.txt"]


def test_atomic_writer_refuses_devices_and_keeps_permissions(tmp_path):
    from relnav.files import write_atomic

    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    with pytest.raises(InputError, match="not a regular file"):
        write_atomic(fifo, "x")
    p = tmp_path / "x.txt"
    p.write_text("old")
    os.chmod(p, 0o600)
    write_atomic(p, "new")
    assert p.read_text() == "new" and (p.stat().st_mode & 0o777) == 0o600


def test_graph_export_is_atomic_and_follows_links(tmp_path):
    from relnav.buildings.graphio import import_graphml, import_node_link, write_graphml, write_node_link
    from relnav.loading import read_world

    w = read_world("hotel_h")
    for write, read, name in ((write_node_link, import_node_link, "g.json"),
                              (write_graphml, import_graphml, "g.graphml")):
        real, link = tmp_path / ("real-" + name), tmp_path / name
        real.write_text("old")
        link.symlink_to(real)
        write(w, link)
        assert link.is_symlink() and read(link).labels == w.labels
    with pytest.raises(InputError):
        write_node_link(w, tmp_path / "nope" / "g.json")
    assert not list(tmp_path.glob(".*.tmp"))


# -- item 6: a DCG rule in .bg --------------------------------------------------------------------
def test_dcg_rule_in_background_is_rejected_with_its_line(capsys, tmp_path):
    for ext in ("s", "kb", "bg"):
        (tmp_path / f"m.{ext}").write_text((ROOT / f"tests/data/ace/mach/mach.{ext}").read_text())
    bg = tmp_path / "m.bg"
    bg.write_text(bg.read_text() + "x --> [a].\n")
    line = len(bg.read_text().splitlines())
    msg = clear_error(capsys, ["tilde", tmp_path / "m.s"], bg, line)
    assert "DCG" in msg


def test_recursive_definition_is_rejected_at_its_line(capsys, tmp_path):
    """A tr_define that calls itself would never end (found by the fuzz suite)."""
    p = tmp_path / "p.pl"
    p.write_text(BOT_TR.read_text() + "tr_define(grabbing, grabbing).\n")
    line = len(p.read_text().splitlines())
    assert "recursive" in clear_error(capsys, ["tr", "check", p, "--model", "botworld"], p, line)


def test_different_headers_name_both_demo_files(capsys, tmp_path):
    d, first = demos(tmp_path, csv_text(["a"], [([0.0], "move")], [1.0]), "a.csv")
    _, second = demos(tmp_path, csv_text(["b"], [([0.0], "move")], [1.0]), "b.csv")
    msg = clear_error(capsys, ["tr", "learn", "--demos", d, "--out", tmp_path / "o.pl"], second, 1)
    assert str(first) in msg


def test_unknown_xml_encoding_and_non_utf8_policy_are_clear_errors(tmp_path, capsys):
    from relnav.cli import main

    osm = tmp_path / "bad.osm"
    osm.write_text('<?xml version="1.0" encoding="nan"?>\n<osm version="0.6"></osm>\n')
    gml = tmp_path / "bad.gml"
    gml.write_text('<?xml version="1.0" encoding="nan"?>\n<IndoorFeatures/>\n')
    for kind, f in (("osm", osm), ("indoorgml", gml)):
        assert main(["import", kind, str(f), "--out", str(tmp_path / "w.pl")]) == 2
        assert f"{f}:1: unreadable XML: unknown encoding: nan" in capsys.readouterr().err
    pol = tmp_path / "bad_pol.pl"
    pol.write_bytes(b"\xff\xfe policy_leaf(_, 1).\n")
    assert main(["navigate", "hotel_h", "--policy", str(pol)]) == 2
    assert f"{pol}:1: not UTF-8 text" in capsys.readouterr().err
