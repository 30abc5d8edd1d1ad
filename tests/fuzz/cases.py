"""Hypothesis strategies of fuzz cases, one per input kind the CLI reads.

Every strategy draws a :class:`~.runner.Case`: the files, the ``relnav`` command,
and what a clear error must name.  Each kind mixes (a) valid inputs, (b) a valid
base with one known-bad construct inserted at a random line (the reproducers of
issue 12 are among them), and (c) byte-level mutations of a valid base.  Bases
come from the repository (``relnav/worlds``, ``relnav/domains``, ``tests/data``)
or from :func:`bases` (files the CLI itself writes, so they follow its format).
"""
from __future__ import annotations

import json
import os
import random
import subprocess
import sys
from functools import lru_cache
from pathlib import Path

from hypothesis import strategies as st

from .runner import MARK, Case, Link

REPO = Path(__file__).resolve().parents[2]
LABELS = ("ro", "hPass", "vPass", "eExit", "main")
BOT_INPUTS = ("grabbing", "at_bar", "facing_bar", "on_midline", "facing_midline", "ccwb", "ccwg")
DEPTHS = (30, 600, 5000, 15000, 60000)


def _read(rel: str) -> str:
    return (REPO / rel).read_text(encoding="utf-8")


@lru_cache(maxsize=None)
def bases() -> dict[str, str]:
    """Valid inputs written by the CLI itself: traces and a policy of hotel h."""
    import tempfile

    with tempfile.TemporaryDirectory() as d:
        env = dict(os.environ)
        run = lambda *a: subprocess.run([sys.executable, "-m", "relnav.cli", *a], cwd=d, env=env,
                                        check=True, capture_output=True, timeout=300)
        run("traces", "hotel_h", "--out", "t.pl")
        run("learn", "t.pl", "--out", "p.pl")
        return {"traces": Path(d, "t.pl").read_text(), "policy": Path(d, "p.pl").read_text()}


# -- generic mutations -------------------------------------------------------------------
def deep(depth: int, inner: str = "x", f: str = "f") -> str:
    return f"{f}(" * depth + inner + ")" * depth


@st.composite
def insert_line(draw, base: str, bad: st.SearchStrategy) -> tuple[str, str]:
    """``base`` with a drawn line inserted at a drawn position; (text, what)."""
    lines = base.splitlines()
    at = draw(st.integers(0, len(lines)))
    text = draw(bad)
    return "\n".join(lines[:at] + [text] + lines[at:]) + "\n", text[:60]


@st.composite
def byte_mutation(draw, base: bytes) -> tuple[bytes, str]:
    """``base`` with 1-4 random edits: delete, insert random bytes, duplicate, truncate, swap."""
    data = bytearray(base)
    ops = []
    for _ in range(draw(st.integers(1, 4))):
        op = draw(st.sampled_from(("delete", "insert", "dup", "truncate", "flip", "punct")))
        n = len(data)
        i = draw(st.integers(0, max(0, n - 1)))
        if op == "delete":
            del data[i:i + draw(st.integers(1, 40))]
        elif op == "insert":
            data[i:i] = draw(st.binary(min_size=1, max_size=12))
        elif op == "dup":
            j = min(n, i + draw(st.integers(1, 200)))
            data[i:i] = data[i:j]
        elif op == "truncate":
            del data[i:]
        elif op == "flip" and n:
            data[i] = draw(st.integers(0, 255))
        else:
            data[i:i] = draw(st.sampled_from([b"(", b")", b".", b",", b"'", b'"', b"\\", b"%", b"/*",
                                              b"<", b">", b"&", b"]]>", b"{", b"}", b"[", b"]", b"\x00"]))
        ops.append(op)
    return bytes(data), "bytes:" + ",".join(ops)


WHOLE_FILES = {  # content, fault-has-line
    "empty": (b"", False),
    "comment": (b"% nothing here\n/* nor here */\n", False),
    "nonutf8": (b"ro(r1).\n\xff\xfe\xc3(\n", True),
    "nul": (b"\x00\x00\x00", True),
    "bom": ("\ufeffro(r1).\n".encode(), False),
    "crlf_junk": (b"\r\n\r\n)))\r\n", True),
}


@st.composite
def whole_file(draw):
    return draw(st.sampled_from(sorted(WHOLE_FILES)))


# -- worlds --------------------------------------------------------------------------------
@st.composite
def random_world(draw) -> str:
    n = draw(st.integers(1, 12))
    labels = [draw(st.sampled_from(LABELS)) for _ in range(n)]
    if "main" not in labels and draw(st.booleans()):
        labels[-1] = "main"
    lines = [f"world(w{draw(st.integers(0, 99))})."]
    lines += [f"{lab}(p{i})." for i, lab in enumerate(labels)]
    for i in range(1, n):
        lines.append(f"con(p{draw(st.integers(0, i - 1))}, p{i}).")
    for i in range(n):
        if draw(st.booleans()):
            lines.append(f"floor(p{i}, {draw(st.integers(-3, 5))}).")
    if draw(st.booleans()):
        lines.append(f"start(p{draw(st.integers(0, n - 1))}).")
    return "\n".join(lines) + "\n"


BAD_WORLD_LINES = st.one_of(
    st.sampled_from([
        "X.", "'$VAR'('X').", "ro('$VAR'('X')).", "floor(r1, x).", "floor(a, x).",
        "floor(r1, 1.0Inf).", "floor(r1, nan).", "floor(r1, 1.5NaN).", "success_probability(x).",
        "success_probability(0).", "success_probability(2).", "success_probability(-1).",
        "goal_label(foo).", "goal_label(ro).", "world(a). world(b).", "world(1).",
        "ro(7). ro('7').", "ro(_{a:1}).", "ro(\"str\").", "ro([a]).", "ro(r1, r2).",
        "con(r1).", "con(r1, nowhere).", "con(r1, r1).", "con(X, Y).", "in(r5).",
        ":- initialization(writeln('" + MARK + "')).", ":- writeln('" + MARK + "').",
        "?- writeln('" + MARK + "').", "ro(x) :- writeln('" + MARK + "').",
        "term_expansion(_, _) :- writeln('" + MARK + "').", "sleep(100000).",
        "ro(x) :- sleep(100000).", "rect(r1, 0, 0, a, 1).", "rect(r1, 1, 1, 0, 0).",
        "pos(r1, 1.0Inf, 0).", "start(nowhere).", "start(r1). start(r2).", "ro(", "ro(r1)",
        "ro(r1) ro(r2).", "'\\x80\\'.", "0'", "ro(0'a).", "ro(- 1).", "ro(1.0e400).",
        "floor(r1, 1e400).", "ro(r1). % comment\n/* unclosed", "ro(f(" + "a," * 20000 + "a)).",
    ]),
    st.builds(lambda k: f"floor(r1, {'9' * k}).", st.sampled_from([20, 4300, 5000, 100000])),
    st.builds(lambda k: f"ro({deep(k)}).", st.sampled_from(DEPTHS)),
    st.builds(lambda k: "ro(" + "[" * k + "]" * k + ").", st.sampled_from(DEPTHS)),
    st.builds(lambda k: "ro(" + "- " * k + "1).", st.sampled_from(DEPTHS)),
    st.builds(lambda k: "ro(a" + ",b" * k + ").", st.sampled_from([10, 5000, 100000])),
    st.builds(lambda k: "ro(" + "x" * k + ").", st.sampled_from([10, 131_073, 2_000_000])),
    st.text(min_size=1, max_size=30).map(lambda t: t.replace("\n", " ")),
)


@st.composite
def world_case(draw) -> Case:
    how = draw(st.sampled_from(("valid", "insert", "insert", "bytes", "whole", "missing")))
    base = draw(st.one_of(st.just(_read("relnav/worlds/hotel_h.pl")), random_world()))
    line = False
    files: dict = {}
    path = "w.pl"
    if how == "valid":
        files[path], note = base, "valid"
    elif how == "insert":
        files[path], note = draw(insert_line(base, BAD_WORLD_LINES))
        line = True
    elif how == "bytes":
        files[path], note = draw(byte_mutation(base.encode()))
    elif how == "whole":
        w = draw(whole_file())
        files[path], line = WHOLE_FILES[w]
        note = "whole:" + w
    else:
        note = draw(st.sampled_from(("missing", "directory", "dangling-link")))
        if note == "directory":
            files[path] = None
        elif note == "dangling-link":
            files[path] = Link("{d}/nowhere.pl")
    cmd = draw(st.sampled_from((["show"], ["show"], ["show", "--json"], ["solve", "--json"],
                                ["ground"], ["traces", "--out", "{d}/t.pl"])))
    return Case("world", cmd[:1] + ["{d}/" + path] + cmd[1:], files, "{d}/" + path, line,
                note=note)


# -- traces --------------------------------------------------------------------------------
BAD_TRACE_LINES = st.sampled_from([
    "step(9, x, [in(r5)], gotoRHP(r5, r4)).", "step(1, x, [in(r5)], gotoRHP(r5, r4)).",
    "step(1, 0, [], gotoRHP(r5, r4)).", "step(1, 0, [in(r5)], shell(ls)).",
    "step(1, 0, [in(r5)], shell('echo " + MARK + "')).", "step(1, 0, [in(r5)], 42).",
    "step(1, 0, notalist, gotoRHP(r5, r4)).", "step(1, 0, [in(r5)|_], gotoRHP(r5, r4)).",
    "step(1, 0, [in(X)], gotoRHP(X, r4)).", "step(1, -1, [in(r5)], gotoRHP(r5, r4)).",
    "step(1, 99999999999999999999999, [in(r5)], gotoRHP(r5, r4)).", "step(1, 0).",
    "trace(1, hotel_h, r5).", "trace(x, hotel_h, r5).", "trace(1, hotel_h).",
    "trace(1, hotel_h, f(x)).", "trace(99, hotel_h, r5).", "ro(r1).", "X.",
    ":- initialization(writeln('" + MARK + "')).", "step(1, 0, [in(r5)], " + deep(15000) + ").",
    "step(1, 0, [in(r5), " + deep(5000) + "], gotoRHP(r5, r4)).",
    "step(1, 0, [" + ",".join(["in(r5)"] * 20000) + "], gotoRHP(r5, r4)).",
    "step(1, 0, [in(r5)], gotoRHP(r5, r4))", "step(1, 0, [in(1.0Inf)], gotoRHP(r5, r4)).",
    "step(1, 0, [in('$VAR'('X'))], gotoRHP(r5, r4)).", "step(1, 0, [in(r5)], '$VAR'(1)).",
])


@st.composite
def trace_case(draw) -> Case:
    base = bases()["traces"]
    how = draw(st.sampled_from(("valid", "insert", "insert", "insert", "bytes", "whole")))
    line = False
    if how == "valid":
        text, note = base, "valid"
    elif how == "insert":
        text, note = draw(insert_line(base, BAD_TRACE_LINES))
        line = True
    elif how == "bytes":
        text, note = draw(byte_mutation(base.encode()))
    else:
        w = draw(whole_file())
        (text, line), note = WHOLE_FILES[w], "whole:" + w
    return Case("trace", ["learn", "{d}/t.pl", "--out", "{d}/p.pl"], {"t.pl": text}, "{d}/t.pl",
                line, forbid=("world vocabulary",), note=note)


# -- policies --------------------------------------------------------------------------------
POLICY_BODIES = st.sampled_from([
    "sleep(100000), fail", "writeln('" + MARK + "'), fail", "format(\"" + MARK + "~n\"), fail",
    "print_message(error, format(\"" + MARK + "\", [])), fail",
    "format(user_error, \"ERROR: " + MARK + "~n\", []), fail",
    "throw(relnav_error(input, '/etc/passwd', 1, \"spoofed " + MARK + "\", \"\"))",
    "throw(error(type_error(x, y), _))", "throw(" + MARK + ")", "abort", "halt", "halt(3)",
    "loop_forever(Ex)", "length(L, L)", "numlist(1, 100000000, L), length(L, _)",
    "atom_length(X, Y)", "shell('echo " + MARK + "')", "open('/etc/passwd', read, _)",
    "assertz(policy_leaf(_, 9)), fail", "X is 1/0", "nb_getval(nowhere, _)",
    "atom_codes(A, L), length(L, 100000000)", "call(" + deep(20000, "true", "call") + ")",
])


@st.composite
def policy_case(draw) -> Case:
    base = bases()["policy"]
    how = draw(st.sampled_from(("valid", "body", "body", "body", "insert", "bytes", "whole")))
    line = False
    if how == "valid":
        text, note = base, "valid"
    elif how == "body":
        body = draw(POLICY_BODIES)
        clause = f"policy_leaf(_, 1) :- {body}."
        extra = "\nloop_forever(X) :- loop_forever(X).\n" if "loop_forever" in body else ""
        # first clause, so that it fires
        text = base.replace("policy_leaf(Ex, 1)", clause + extra + "\npolicy_leaf(Ex, 1)", 1)
        note = "body:" + body[:50]
    elif how == "insert":
        text, note = draw(insert_line(base, BAD_WORLD_LINES))
        line = True
    elif how == "bytes":
        text, note = draw(byte_mutation(base.encode()))
    else:
        w = draw(whole_file())
        (text, line), note = WHOLE_FILES[w], "whole:" + w
    cmd = draw(st.sampled_from((
        ["policy", "hotel_h", "--policy", "{d}/p.pl", "--at", "r5"],
        ["policy", "hotel_h", "--policy", "{d}/p.pl", "--at", "r4"],
        ["navigate", "hotel_h", "--policy", "{d}/p.pl", "--json"],
    )))
    return Case("policy", cmd, {"p.pl": text}, "{d}/p.pl", line, note=note)


# -- ACE .s / .kb / .bg -------------------------------------------------------------------
BAD_S = st.one_of(st.sampled_from([
    "max_lookahead(1000000).", "max_lookahead(-1).", "max_lookahead(x).", "lookahead(x).",
    "minimal_cases(0).", "minimal_cases(-3).", "minimal_cases(a).", "heuristic(foo).",
    "rmode(worn(+X, +Y)).", "rmode(1000000: worn(+X)).", "rmode(X).", "rmode(worn(#)).",
    "rmode(worn(#[])).", "rmode(nosuch(+X)).", "classes([]).", "classes(x).", "classes([a,a]).",
    "type(worn(comp, comp)).", "X.", "'$VAR'('X').", "sleep(100000).",
    ":- initialization(writeln('" + MARK + "')).", "typed_language(maybe).",
    "rmode(" + deep(15000, "worn(+X)", "g") + ").", "rmode((" + ", ".join(["worn(+X)"] * 20000) + ")).",
    "warmode(worn(+X)).", "predict(x).", "tilde_mode(regression).", "output_options(x).",
]), st.text(max_size=20).map(lambda t: t.replace("\n", " ")))

BAD_KB = st.sampled_from([
    "testnr().", "begin(model(1)).", "end(model(1)).", "end(model(99)).", "begin(model(X)).",
    "fix. ok.", "worn(" + deep(15000) + ").", "X.", "sleep(100000).", "nosuchclass.",
    ":- initialization(writeln('" + MARK + "')).", "worn(1.0Inf).", "worn(" + "9" * 5000 + ").",
    "begin(model(1)).\ntestnr(1).\nok.\nend(model(1)).",
])

BAD_BG_READ = [  # faults the reader sees: the error names file:line
    "X.", "x --> [a].", ":- initialization(writeln('" + MARK + "')).", ":- dynamic foo/1.",
    "replaceable(" + deep(15000) + ").", "'$VAR'('X').", "p :- " + ", ".join(["true"] * 20000) + ".",
    "{a}.", "a :- b :- c.",
]
BAD_BG_RUN = [  # faults of the code when it runs: the error names the file (no line is known)
    "worn(X) :- sleep(100000).", "worn(X) :- writeln('" + MARK + "').", "worn(X) :- worn(X).",
    "replaceable(X) :- throw(" + MARK + ").",
    "replaceable(X) :- throw(relnav_error(input, '/etc/passwd', 1, \"spoofed " + MARK + "\", \"\")).",
    "worn(X) :- halt.", "worn(X) :- abort.", "worn(X) :- shell('echo " + MARK + "').",
    "worn(X) :- print_message(error, format(\"" + MARK + "\", [])).",
    # a forged error that is not the clause's last call, and one from a predicate the
    # background calls (the frames differ from the plain case above)
    "replaceable(X) :- X == gear, throw(relnav_error(input, '/etc/passwd', 1, \"spoofed " + MARK + "\", \"\")), true.",
    "replaceable(X) :- forge(X).\nforge(_) :- throw(relnav_error(syntax, '/etc/passwd', 7, \"spoofed " + MARK + "\", \"\")).",
    "worn(X) :- length(L, L).",
]
BAD_BG = st.sampled_from(BAD_BG_READ + BAD_BG_RUN)


@st.composite
def ace_case(draw) -> Case:
    which = draw(st.sampled_from(("s", "kb", "bg", "bg", "s")))
    s, kb, bg = (_read(f"tests/data/ace/mach/mach.{e}") for e in ("s", "kb", "bg"))
    files = {"m.s": s, "m.kb": kb, "m.bg": bg}
    how = draw(st.sampled_from(("valid", "insert", "insert", "insert", "bytes", "whole")))
    line = False
    target = f"m.{which}"
    if how == "valid":
        note = "valid"
    elif how == "insert":
        files[target], note = draw(insert_line(files[target], {"s": BAD_S, "kb": BAD_KB, "bg": BAD_BG}[which]))
        line = not any(note == b[:60] for b in BAD_BG_RUN)
    elif how == "bytes":
        files[target], note = draw(byte_mutation(files[target].encode()))
    else:
        w = draw(whole_file())
        (files[target], line), note = WHOLE_FILES[w], "whole:" + w
    return Case("ace", ["tilde", "{d}/m.s", "--kb", "{d}/m.kb", "--bg", "{d}/m.bg"], files,
                "{d}/" + target, line, note=f"{target} {note}")


# -- T-R programs --------------------------------------------------------------------------
BAD_TR = st.one_of(st.sampled_from([
    "tr_rule(grab_bar, 0, true, durative(fly_away)).", "tr_rule(grab_bar, 0, true, fly_away).",
    "tr_rule(grab_bar, 0, nn(missing, 1), durative(move)).",
    "tr_rule(grab_bar, 0, true, call(nowhere)).", "tr_rule(grab_bar, 0, true, call(grab_bar)).",
    "tr_rule(grab_bar, x, true, nil).", "tr_rule(grab_bar, 1, true, nil).",
    "tr_rule(nosuch, 1, true, nil).", "tr_rule(grab_bar, 0, X, nil).",
    "tr_rule(grab_bar, 0, (a :- b), nil).", "tr_rule(grab_bar, 0, shell(ls), nil).",
    "tr_rule(grab_bar, 0, writeln('" + MARK + "'), nil).", "tr_rule(grab_bar, 0, sleep(100000), nil).",
    "tr_rule(grab_bar, 0, between(1, inf, X), nil).", "tr_rule(grab_bar, 0, (X is 1/0), nil).",
    "tr_program(grab_bar).", "tr_program(X).", "tr_program(f(x)).", "tr_program(1).",
    "tr_define(grabbing, grabbing).", "tr_define(p, p).", "tr_define(X, true).",
    "tr_features(learned, notalist).", "tr_proto(learned, 1, [a, b]).", "X.",
    ":- initialization(writeln('" + MARK + "')).", "tr_doc(grab_bar, 42).",
    "tr_rule(grab_bar, 0, " + deep(15000, "true", "\\+ ") .replace("\\+ (", "\\+(") + ", nil).",
    "tr_rule(grab_bar, 0, (" + ", ".join(["true"] * 20000) + "), nil).",
    "tr_rule(grab_bar, 0, (" + "; ".join(["fail"] * 5000) + "), nil).",
    "tr_rule(grab_bar, 0, aggregate_all(count, between(1, 100000000, _), N), nil).",
    "tr_rule(grab_bar, 0, val(at_bar, 1.0Inf), nil).",
    "tr_rule(grab_bar, 0, true, durative(" + "m" * 200000 + ")).",
]), st.builds(lambda k: f"tr_rule(grab_bar, 0, {deep(k, 'true', 'g')}, nil).", st.sampled_from(DEPTHS)))

BAD_MODEL = st.sampled_from([
    "constraint(fail).", "constraint(false).", "constraint(X).", "constraint(sleep(100000)).",
    "init(x).", "init([nosuch]).", "action(move, true, notalist, []).", "fluent(X).",
    "action(fly, true, [grabbing], []).", "X.", "constraint(writeln('" + MARK + "')).",
    "init([" + ",".join(BOT_INPUTS) + "]).", "fluent(" + deep(15000) + ").",
])


@st.composite
def tr_case(draw) -> Case:
    base = _read("relnav/domains/botworld_tr.pl")
    model = _read("relnav/domains/botworld_model.pl")
    files = {"p.pl": base, "m.pl": model}
    how = draw(st.sampled_from(("valid", "insert", "insert", "insert", "model", "bytes", "whole")))
    line, target = False, "p.pl"
    if how == "valid":
        note = "valid"
    elif how == "insert":
        files["p.pl"], note = draw(insert_line(base, BAD_TR))
        line = True
    elif how == "model":
        target = "m.pl"
        files["m.pl"], note = draw(insert_line(model, BAD_MODEL))
        line = True
    elif how == "bytes":
        files["p.pl"], note = draw(byte_mutation(base.encode()))
    else:
        w = draw(whole_file())
        (files["p.pl"], line), note = WHOLE_FILES[w], "whole:" + w
    if target == "m.pl":
        cmd = ["tr", "check", "{d}/p.pl", "--model", "{d}/m.pl"]
    else:
        cmd = draw(st.sampled_from((["tr", "check", "{d}/p.pl", "--model", "{d}/m.pl"],
                                    ["tr", "check", "{d}/p.pl", "--model", "botworld"],
                                    ["tr", "run", "{d}/p.pl", "--env", "botworld", "--max-ticks", "40"],
                                    ["tr", "run", "{d}/p.pl", "--env", "corner", "--sim", "own",
                                     "--max-ticks", "5"])))
    return Case("tr", cmd, files, "{d}/" + target, line, note=note)


# -- demo CSV ------------------------------------------------------------------------------
def _csv(names, rows, goal) -> str:
    out = [",".join(list(names) + ["action"])]
    out += [",".join(list(map(str, r)) + [a]) for r, a in rows]
    out.append(",".join(list(map(str, goal)) + ["goal"]))
    return "\n".join(out) + "\n"


@st.composite
def valid_demo(draw, names) -> str:
    n = draw(st.integers(1, 6))
    val = st.sampled_from([0.0, 1.0, 0.5, 2.25, -1.0])
    rows = [([draw(val) for _ in names], draw(st.sampled_from(("move", "turn_cw", "grab"))))
            for _ in range(n)]
    return _csv(names, rows, [draw(val) for _ in names])


BAD_CSV_ROWS = st.sampled_from([
    "nan,{r}move", "inf,{r}move", "-inf,{r}move", "1e400,{r}move", "x,{r}move", ",{r}move",
    "1,2", "{r}", "1,{r}goal", "\"1\",{r}move", "1,{r}" + "m" * 140_000, "1,{r}shell(ls)",
    "1,{r}move,extra", "1,{r}'" + MARK + "'", "1,{r}durative(fly)", "1,{r}",
    "\"" + "1" * 140_000 + "\",{r}move", "1,{r}mo\"ve", "\"unterminated,{r}move",
])


@st.composite
def csv_case(draw) -> Case:
    ncol = draw(st.sampled_from((1, 3, 7, 7, 7, 600, 2000, 100_000)))
    names = list(BOT_INPUTS) if ncol == 7 else [f"s{i}" for i in range(ncol)]
    ndemo = draw(st.integers(1, 3))
    files: dict = {"demos": None}
    if ncol > 600:
        docs = [_csv(names, [([0.0] * ncol, "move")], [1.0] * ncol)]
    else:
        docs = [draw(valid_demo(names)) for _ in range(ndemo)]
    how = draw(st.sampled_from(("valid", "valid", "row", "row", "bytes", "whole", "special")))
    line, target = False, "demos/demo_000.csv"
    note = f"{ncol} columns"
    if how == "row":
        filler = "0," * (len(names) - 1)
        bad = draw(BAD_CSV_ROWS).replace("{r}", filler)
        lines = docs[0].splitlines()
        at = draw(st.integers(1, len(lines) - 1))
        docs[0] = "\n".join(lines[:at] + [bad] + lines[at:]) + "\n"
        note += " row:" + bad[:40]
        line = True
    elif how == "bytes":
        docs[0], op = draw(byte_mutation(docs[0].encode()))
        note += " " + op
    elif how == "whole":
        w = draw(st.sampled_from(sorted(WHOLE_FILES)))
        docs[0] = WHOLE_FILES[w][0]
        note += " whole:" + w
        line = WHOLE_FILES[w][1]
    elif how == "special":
        if ncol > 600:  # one fault per case: the special one, not also the width
            names = list(BOT_INPUTS)
            docs = [draw(valid_demo(names))]
            note = f"{len(names)} columns"
        what = draw(st.sampled_from(("dir-named-csv", "no-csv", "headers-differ", "header-only",
                                     "missing-dir", "demos-is-file", "long-header", "dup-header")))
        note += " " + what
        if what == "dir-named-csv":
            files["demos/x.csv"] = None
            target = "demos/x.csv"
        elif what == "no-csv":
            docs = []
            target = "demos"
        elif what == "headers-differ":
            docs.append(_csv(["other"], [([1.0], "move")], [0.0]))
            target = "demos/demo_%03d.csv" % (len(docs) - 1)
            line = True
        elif what == "header-only":
            docs[0] = ",".join(names + ["action"]) + "\n"
        elif what == "missing-dir":
            files.pop("demos")
            docs, target = [], "demos"
        elif what == "demos-is-file":
            files["demos"] = b"not a directory"
            docs, target = [], "demos"
        elif what == "long-header":
            docs[0] = "a" * 200_000 + ",action\n1,move\n1,goal\n"
        else:
            docs[0] = "a,a,action\n1,2,move\n1,2,goal\n"
    for i, doc in enumerate(docs):
        files[f"demos/demo_{i:03d}.csv"] = doc
    gen = draw(st.sampled_from(("box", "classifier", "nn")))
    cmd = ["tr", "learn", "--demos", "{d}/demos", "--generalizer", gen, "--out", "{d}/o.pl"]
    case = Case("csv", cmd, files, "{d}/" + target, line, note=note)
    if how == "valid" and names == list(BOT_INPUTS):
        # read the learned program back and run it
        case.argv = [cmd, ["tr", "run", "{d}/o.pl", "--env", "botworld", "--max-ticks", "20"]]
        case.subject = None
    elif how == "valid":
        case.argv = [cmd, ["tr", "check", "{d}/o.pl", "--model", "botworld"]]
        case.subject = None
    return case


# -- XML inputs: IndoorGML, GraphML, OSM ------------------------------------------------------
XML_TRICKS = [
    ('<!DOCTYPE x [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">'
     '<!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;"><!ENTITY d "&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;">'
     '<!ENTITY e "&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;"><!ENTITY f "&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;">'
     '<!ENTITY g "&f;&f;&f;&f;&f;&f;&f;&f;&f;&f;">]>', "&g;"),
    ('<!DOCTYPE x [<!ENTITY xxe SYSTEM "file:///etc/passwd">]>', "&xxe;"),
    ("", "&undefined;"),
    ("", "<a>" * 100_000 + "</a>" * 100_000),
    ("", "<x y='" + "z" * 200_000 + "'/>"),
    ("", "\xff"),
]


@st.composite
def xml_mutation(draw, base: str) -> tuple[bytes, str]:
    how = draw(st.sampled_from(("bytes", "bytes", "trick", "attr")))
    if how == "bytes":
        return draw(byte_mutation(base.encode()))
    if how == "trick":
        i = draw(st.integers(0, len(XML_TRICKS) - 1))
        decl, body = XML_TRICKS[i]
        head, sep, rest = base.partition("?>")
        if not sep:
            head, rest = "", base
        else:
            head += sep
        # the body goes inside the root element
        j = rest.find(">", rest.find("<", rest.find("<") + 1) if rest.startswith("<!") else rest.find("<"))
        text = head + decl + rest[:j + 1] + body + rest[j + 1:]
        return text.encode("utf-8", "surrogateescape").replace("\xff".encode(), b"\xff"), f"trick{i}"
    # replace the value of a random attribute or text node with a drawn one
    import re
    spans = [m.span(1) for m in re.finditer(r"""=['"]([^'"]*)['"]""", base)] + \
            [m.span(1) for m in re.finditer(r">([^<>\s][^<>]*)<", base)]
    if not spans:
        return base.encode(), "attr:none"
    a, b = spans[draw(st.integers(0, len(spans) - 1))]
    val = draw(st.sampled_from(["", "nan", "inf", "-1", "1e400", "abc", "0;1;x", "9" * 5000, "'", "<",
                                "&amp;", "1,2", " ", "\u202e", "level", "yes", "room", "corridor"]))
    return (base[:a] + val.replace("<", "&lt;").replace("'", "&apos;") + base[b:]).encode(), f"attr:{val[:10]}"


@st.composite
def indoorgml_case(draw) -> Case:
    name = draw(st.sampled_from(("clean", "converter", "hall", "broken", "reject")))
    base = _read(f"tests/data/indoorgml/{name}.gml")
    how = draw(st.sampled_from(("valid", "mut", "mut", "mut", "whole")))
    if how == "valid":
        data, note = base.encode(), "valid"
    elif how == "whole":
        w = draw(whole_file())
        data, note = WHOLE_FILES[w][0], "whole:" + w
    else:
        data, note = draw(xml_mutation(base))
    return Case("indoorgml", ["import", "indoorgml", "{d}/f.gml", "--out", "{d}/w.pl"],
                {"f.gml": data}, "{d}/f.gml", note=f"{name} {note}")


@st.composite
def osm_case(draw) -> Case:
    name = draw(st.sampled_from(("sit_office", "indoorosm_hotel", "broken_missing_node",
                                 "broken_unclosed_way", "broken_three_outlines")))
    base = _read(f"tests/data/osm/{name}.osm")
    how = draw(st.sampled_from(("valid", "mut", "mut", "mut", "whole")))
    if how == "valid":
        data, note = base.encode(), "valid"
    elif how == "whole":
        w = draw(whole_file())
        data, note = WHOLE_FILES[w][0], "whole:" + w
    else:
        data, note = draw(xml_mutation(base))
    return Case("osm", ["import", "osm", "{d}/f.osm", "--out", "{d}/w.pl"], {"f.osm": data},
                "{d}/f.osm", note=f"{name} {note}")


def _graphml(nodes, edges, directed=False) -> str:
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           '<graphml xmlns="http://graphml.graphdrawing.org/xmlns">',
           '<key id="label" for="node" attr.name="label" attr.type="string"/>',
           '<key id="floor" for="node" attr.name="floor" attr.type="string"/>',
           '<key id="x" for="node" attr.name="x" attr.type="double"/>',
           '<key id="y" for="node" attr.name="y" attr.type="double"/>',
           f'<graph edgedefault="{"directed" if directed else "undirected"}">']
    for nid, attrs in nodes:
        out.append(f'<node id="{nid}">' + "".join(f'<data key="{k}">{v}</data>' for k, v in attrs.items())
                   + "</node>")
    out += [f'<edge source="{a}" target="{b}"/>' for a, b in edges]
    out += ["</graph>", "</graphml>"]
    return "\n".join(out) + "\n"


@st.composite
def graph_parts(draw):
    n = draw(st.integers(1, 8))
    nodes = []
    for i in range(n):
        attrs = {"label": draw(st.sampled_from(LABELS + ("main",)))}
        if draw(st.booleans()):
            attrs["floor"] = draw(st.sampled_from(["0", "1", "0,1", "-2"]))
        if draw(st.booleans()):
            attrs["x"], attrs["y"] = draw(st.integers(-5, 5)), draw(st.integers(-5, 5))
        nodes.append((f"n{i}", attrs))
    edges = [(f"n{draw(st.integers(0, i - 1))}", f"n{i}") for i in range(1, n)]
    return nodes, edges


GRAPH_ATTR_VALUES = st.sampled_from(["abc", "nan", "inf", "1e400", "", "0,x", "1.5", "[]", "9" * 5000,
                                     "room", "ro", "null", "-0"])


@st.composite
def graphml_case(draw) -> Case:
    nodes, edges = draw(graph_parts())
    how = draw(st.sampled_from(("valid", "attr", "attr", "struct", "mut", "whole")))
    note = how
    if how == "attr":
        i = draw(st.integers(0, len(nodes) - 1))
        k = draw(st.sampled_from(("label", "floor", "x", "y")))
        nodes[i][1][k] = draw(GRAPH_ATTR_VALUES)
        note = f"attr {k}={nodes[i][1][k][:10]}"
    text = _graphml(nodes, edges, directed=draw(st.booleans()))
    if how == "struct":
        what = draw(st.sampled_from(("dangling-edge", "dup-node", "no-graph", "bad-key-type", "deep",
                                     "hyperedge", "nested-graph", "no-id")))
        note = what
        if what == "dangling-edge":
            text = text.replace("</graph>", '<edge source="n0" target="ghost"/></graph>')
        elif what == "dup-node":
            text = text.replace("</graph>", '<node id="n0"><data key="label">ro</data></node></graph>')
        elif what == "no-graph":
            text = '<?xml version="1.0"?><graphml xmlns="http://graphml.graphdrawing.org/xmlns"/>'
        elif what == "bad-key-type":
            text = text.replace('attr.type="double"', 'attr.type="quaternion"', 1)
        elif what == "deep":
            text = text.replace("</graph>", "<data>" * 50_000 + "</data>" * 50_000 + "</graph>")
        elif what == "hyperedge":
            text = text.replace("</graph>", '<hyperedge><endpoint node="n0"/></hyperedge></graph>')
        elif what == "nested-graph":
            text = text.replace("</node>", '<graph id="g2"><node id="m"/></graph></node>', 1)
        else:
            text = text.replace('<node id="n0">', "<node>")
    if how == "mut":
        data, note = draw(xml_mutation(text))
    elif how == "whole":
        w = draw(whole_file())
        data, note = WHOLE_FILES[w][0], "whole:" + w
    else:
        data = text.encode()
    return Case("graphml", ["import", "graph", "{d}/g.graphml", "--out", "{d}/w.pl"],
                {"g.graphml": data}, "{d}/g.graphml", note=note)


JSON_IDS = st.one_of(st.integers(-5, 5), st.text(max_size=5), st.none(), st.booleans(),
                     st.floats(allow_nan=True), st.lists(st.integers(), max_size=2),
                     st.dictionaries(st.text(max_size=2), st.integers(), max_size=2),
                     st.just(10 ** 40))
JSON_VALUES = st.one_of(st.none(), st.booleans(), st.integers(), st.floats(), st.text(max_size=6),
                        st.lists(st.integers(), max_size=5), st.just("abc"), st.just([1, "x"]),
                        st.dictionaries(st.text(max_size=2), st.integers(), max_size=2))


@st.composite
def json_graph_case(draw) -> Case:
    nodes, edges = draw(graph_parts())
    doc: dict = {"directed": draw(st.booleans()), "multigraph": draw(st.booleans()), "graph": {},
                 "nodes": [{"id": nid, **attrs} for nid, attrs in nodes],
                 "links": [{"source": a, "target": b} for a, b in edges]}
    how = draw(st.sampled_from(("valid", "ids", "attr", "attr", "struct", "bytes", "deep", "whole")))
    note = how
    text: str | bytes
    if how == "ids":
        i = draw(st.integers(0, len(nodes) - 1))
        new = draw(JSON_IDS)
        old = doc["nodes"][i]["id"]
        doc["nodes"][i]["id"] = new
        for ln in doc["links"]:
            for k in ("source", "target"):
                if ln[k] == old and draw(st.booleans()):
                    ln[k] = new
        note = f"id {new!r}"[:40]
    elif how == "attr":
        i = draw(st.integers(0, len(nodes) - 1))
        k = draw(st.sampled_from(("label", "floor", "x", "y", "pos", "rect")))
        doc["nodes"][i][k] = draw(JSON_VALUES)
        note = f"attr {k}={doc['nodes'][i][k]!r}"[:40]
    elif how == "struct":
        k = draw(st.sampled_from(("nodes", "links", "graph", "directed", "edges", "start", "goal_label",
                                  "name", "root")))
        v = draw(JSON_VALUES)
        if k in ("start", "goal_label", "name"):
            doc["graph"][k] = v
        elif k == "root":
            doc = v  # type: ignore[assignment]
        else:
            doc[k] = v
        note = f"struct {k}={v!r}"[:40]
    if how == "deep":
        k = draw(st.sampled_from((100, 2000, 100_000)))
        where = draw(st.sampled_from(("root", "attr")))
        nest = "[" * k + "]" * k
        text = nest if where == "root" else json.dumps(doc).replace('"label": ', f'"extra": {nest}, "label": ', 1)
        note = f"deep {where} {k}"
    elif how == "bytes":
        text, note = draw(byte_mutation(json.dumps(doc).encode()))
    elif how == "whole":
        w = draw(whole_file())
        text, note = WHOLE_FILES[w][0], "whole:" + w
    else:
        text = json.dumps(doc)
    return Case("graph-json", ["import", "graph", "{d}/g.json", "--out", "{d}/w.pl"],
                {"g.json": text}, "{d}/g.json", note=note)


@st.composite
def labels_case(draw) -> Case:
    how = draw(st.sampled_from(("valid", "values", "deep", "bytes", "whole", "missing")))
    doc = {"office": "ro", "corridor": "hPass", "stairs": "vPass"}
    note = how
    files: dict = {"f.gml": _read("tests/data/indoorgml/clean.gml")}
    if how == "values":
        k = draw(st.text(max_size=8))
        doc[k] = draw(JSON_VALUES | st.sampled_from(["door", "ignore", "flying", "main", ""]))
        text: str | bytes = json.dumps(doc)
        note = f"{k!r}: {doc[k]!r}"[:40]
    elif how == "deep":
        k = draw(st.sampled_from((100, 5000, 100_000)))
        text = '{"a": ' + "[" * k + "]" * k + "}"
        note = f"deep {k}"
    elif how == "bytes":
        text, note = draw(byte_mutation(json.dumps(doc).encode()))
    elif how == "whole":
        w = draw(whole_file())
        text, note = WHOLE_FILES[w][0], "whole:" + w
    else:
        text = json.dumps(doc)
    if how == "missing":
        note = "missing"
    else:
        files["l.json"] = text
    return Case("labels-json", ["import", "indoorgml", "{d}/f.gml", "--labels", "{d}/l.json", "--out",
                                "{d}/w.pl"], files, "{d}/l.json", note=note)


# -- outputs and options ------------------------------------------------------------------------
OUT_COMMANDS = {
    "learn": ["learn", "hotel_h", "--out"],
    "traces": ["traces", "hotel_h", "--out"],
    "tilde": ["tilde", str(REPO / "tests/data/ace/mach/mach.s"), "--out"],
    "demo": ["demo", "--runs", "1", "--out"],
    "tr learn": ["tr", "learn", "--demos", "{d}/demos", "--out"],
    "tr convert": ["tr", "convert", "{d}/p.pl", "--world", "hotel_h", "--out"],
    "tr demos": ["tr", "demos", "--env", "botworld", "--runs", "1", "--out"],
    "import graph": ["import", "graph", "{d}/g.json", "--out"],
    "generate": ["generate", "--places", "6", "--seed", "1", "--out"],
    "sketch": ["sketch", "hotel_h", "--out"],
}
OUT_TARGETS = {  # target, files, the path a clear error names (None: success expected)
    "directory": ("{d}/adir", {"adir": None}, "{d}/adir"),
    "missing-folder": ("{d}/nope/x.pl", {}, "{d}/nope"),
    "proc": ("/proc/x.pl", {}, "/proc"),
    "proc-itself": ("/proc", {}, "/proc"),
    "symlink": ("{d}/link.pl", {"real.pl": b"old\n", "link.pl": Link("{d}/real.pl")}, None),
    "dangling-symlink": ("{d}/link.pl", {"link.pl": Link("{d}/gone/real.pl")}, "{d}/link.pl"),
    "plain": ("{d}/out.pl", {}, None),
    "in-file": ("{d}/afile/x.pl", {"afile": b"x"}, "{d}/afile"),
}


@st.composite
def out_case(draw) -> Case:
    cmd = draw(st.sampled_from(sorted(OUT_COMMANDS)))
    target = draw(st.sampled_from(sorted(OUT_TARGETS)))
    out, files, subject = OUT_TARGETS[target]
    files = dict(files)
    if cmd == "tr demos" and target in ("plain", "symlink", "dangling-symlink"):
        target = "plain-dir"
        out, subject = "{d}/newdir", None
    files["demos/demo_000.csv"] = _csv(BOT_INPUTS, [([0.0] * 7, "move")], [1.0] * 7)
    files["p.pl"] = bases()["policy"]
    files["g.json"] = json.dumps({"nodes": [{"id": "a", "label": "ro"}, {"id": "b", "label": "main"}],
                                  "links": [{"source": "a", "target": "b"}]})
    argv = [a for a in OUT_COMMANDS[cmd]] + [out]
    if cmd == "sketch":
        argv += ["--start", "r5"]
    case = Case("out", argv, files, subject, note=f"{cmd} --out {target}")
    if target == "symlink":
        case.note += " (link kept)"
        case.post = "symlink"
    return case


OPTION_CASES = [
    (["generate", "--places", "-5", "--seed", "1", "--out", "{d}/w.pl"], "--places"),
    (["generate", "--places", "0", "--seed", "1", "--out", "{d}/w.pl"], "--places"),
    (["generate", "--places", "5", "--floors", "-1", "--seed", "1", "--out", "{d}/w.pl"], "--floors"),
    (["generate", "--places", "5", "--floors", "0", "--seed", "1", "--out", "{d}/w.pl"], "--floors"),
    (["generate", "--places", "100000000000", "--seed", "1", "--out", "{d}/w.pl"], "--places"),
    (["traces", "hotel_h", "--max-per-start", "0", "--out", "{d}/t.pl"], "--max-per-start"),
    (["traces", "hotel_h", "--gamma", "2", "--out", "{d}/t.pl"], "--gamma"),
    (["traces", "hotel_h", "--gamma", "nan", "--out", "{d}/t.pl"], "--gamma"),
    (["solve", "hotel_h", "--gamma", "0"], "--gamma"),
    (["solve", "hotel_h", "--gamma", "-1"], "--gamma"),
    (["navigate", "hotel_h", "--method", "lrta", "--max-steps", "-3"], "--max-steps"),
    (["navigate", "hotel_h", "--method", "lrta", "--noise", "2"], "--noise"),
    (["navigate", "hotel_h", "--method", "lrta", "--noise", "nan"], "--noise"),
    (["navigate", "hotel_h", "--method", "lrta", "--start", "nowhere"], "nowhere"),
    (["compare", "hotel_h", "--policy", "builtin:label-preference", "--runs", "0"], "--runs"),
    (["compare", "hotel_h", "--policy", "builtin:label-preference", "--runs", "-2"], "--runs"),
    (["sketch", "hotel_h", "--start", "r5", "--runs", "0"], "--runs"),
    (["tr", "demos", "--env", "botworld", "--runs", "-1", "--out", "{d}/dd"], "--runs"),
    (["tr", "run", str(REPO / "relnav/domains/botworld_tr.pl"), "--env", "botworld", "--max-ticks", "-1"],
     "--max-ticks"),
    (["tr", "run", str(REPO / "relnav/domains/botworld_tr.pl"), "--env", "botworld", "--root", "nosuch"],
     "nosuch"),
    (["tr", "learn", "--demos", "{d}/demos", "--margin", "-1", "--out", "{d}/o.pl"], "--margin"),
    (["tr", "learn", "--demos", "{d}/demos", "--margin", "nan", "--out", "{d}/o.pl"], "--margin"),
    (["tilde", str(REPO / "tests/data/ace/mach/mach.s"), "--cv", "0"], "--cv"),
    (["tilde", str(REPO / "tests/data/ace/mach/mach.s"), "--cv", "-3"], "--cv"),
    (["tilde", str(REPO / "tests/data/ace/mach/mach.s"), "--min-cases", "-1"], "--min-cases"),
    (["learn", "{d}/nosuch.pl", "--out", "{d}/p.pl"], "{d}/nosuch.pl"),
    (["show", "{d}/nosuch.pl"], "{d}/nosuch.pl"),
    (["show", "nosuchworld"], "nosuchworld"),
]


@st.composite
def option_case(draw) -> Case:
    argv, subject = draw(st.sampled_from(OPTION_CASES))
    files = {"demos/demo_000.csv": _csv(BOT_INPUTS, [([0.0] * 7, "move")], [1.0] * 7)}
    return Case("options", list(argv), files, subject, note=" ".join(argv[:3]))


KINDS = {
    "world": world_case, "trace": trace_case, "policy": policy_case, "ace": ace_case, "tr": tr_case,
    "csv": csv_case, "indoorgml": indoorgml_case, "graphml": graphml_case,
    "graph-json": json_graph_case, "labels-json": labels_case, "osm": osm_case, "out": out_case,
    "options": option_case,
}


# -- the named reproducers of issue 12 (always run, in CI and in make fuzz) ------------------
def _insert_after_first_line(text: str, line: str) -> str:
    head, _, rest = text.partition("\n")
    return head + "\n" + line + "\n" + rest


def reproducers() -> list[Case]:
    """One case per reproducer the issue names, in the order it names them."""
    hotel = _read("relnav/worlds/hotel_h.pl")
    tr = _read("relnav/domains/botworld_tr.pl")
    model = _read("relnav/domains/botworld_model.pl")
    s, kb, bg = (_read(f"tests/data/ace/mach/mach.{e}") for e in ("s", "kb", "bg"))
    pol, trc = bases()["policy"], bases()["traces"]
    show = lambda line, note: Case("world", ["show", "{d}/w.pl"], {"w.pl": hotel + line + "\n"},
                                   "{d}/w.pl", True, note=note)
    body = lambda b, note, cmd=("policy", "hotel_h", "--policy", "{d}/p.pl", "--at", "r5"): Case(
        "policy", list(cmd), {"p.pl": pol.replace("policy_leaf(Ex, 1)", f"policy_leaf(_, 1) :- {b}.\npolicy_leaf(Ex, 1)", 1)},
        "{d}/p.pl", note=note)
    ace = lambda which, line, note: Case(
        "ace", ["tilde", "{d}/m.s", "--kb", "{d}/m.kb", "--bg", "{d}/m.bg"],
        {"m.s": s + (line + "\n" if which == "s" else ""), "m.kb": kb + (line + "\n" if which == "kb" else ""),
         "m.bg": bg + (line + "\n" if which == "bg" else "")}, f"{{d}}/m.{which}", True, note=note)
    trc_case = lambda text, note, cmd=("tr", "check", "{d}/p.pl", "--model", "botworld"), line=True: Case(
        "tr", list(cmd), {"p.pl": text, "m.pl": model}, "{d}/p.pl", line, note=note)
    bot7 = list(BOT_INPUTS)
    wide = lambda n: _csv([f"s{i}" for i in range(n)], [([0.0] * n, "move"), ([0.5] * n, "move")], [1.0] * n)
    learn = lambda files, note, subject=None, line=False: Case(
        "csv", ["tr", "learn", "--demos", "{d}/demos", "--out", "{d}/o.pl"], {"demos": None, **files},
        subject, line, note=note)
    trace = lambda line, note: Case("trace", ["learn", "{d}/t.pl", "--out", "{d}/p.pl"],
                                    {"t.pl": _insert_after_first_line(trc, line)}, "{d}/t.pl", True,
                                    forbid=("world vocabulary",), note=note)
    node_link = lambda doc, note: Case("graph-json", ["import", "graph", "{d}/g.json", "--out", "{d}/w.pl"],
                                       {"g.json": doc}, "{d}/g.json", note=note)
    nodes = lambda first_id: json.dumps({"nodes": [{"id": first_id, "label": "ro"}, {"id": "b", "label": "main"}],
                                         "links": [{"source": "b", "target": "b"}]})
    labels = lambda text, note: Case("labels-json", ["import", "indoorgml", "{d}/f.gml", "--labels", "{d}/l.json",
                                                     "--out", "{d}/w.pl"],
                                     {"f.gml": _read("tests/data/indoorgml/clean.gml"), "l.json": text},
                                     "{d}/l.json", note=note)
    out = []
    # 1. deep terms
    out.append(show(f"ro({deep(15000)}).", "world ro(f(f(...))) 15,000 deep"))
    out.append(trc_case(tr + "tr_rule(grab_bar, 9, (" + ", ".join(["at_bar"] * 20000) + "), nil).\n",
                        "T-R rule with 20,000 conjuncts"))
    out.append(Case("csv", [["tr", "learn", "--demos", "{d}/demos", "--out", "{d}/o.pl"],
                            ["tr", "check", "{d}/o.pl", "--model", "botworld"]],
                    {"demos": None, "demos/d.csv": wide(600)}, None, note="600-column CSV, learned and read back"))
    out.append(learn({"demos/d.csv": wide(100_000)}, "100,000-column CSV", "{d}/demos/d.csv", True))
    # 2. hangs
    out.append(body("sleep(100000), fail", "policy body sleep(100000)"))
    out.append(ace("bg", "worn(X) :- sleep(100000).", "sleep/1 in an ACE .bg"))
    out[-1].line = False
    # 3. user output
    out.append(body("writeln('{\"garbage\": 1}'), writeln('" + MARK + "'), fail", "writeln in a policy body",
                    ("navigate", "hotel_h", "--policy", "{d}/p.pl", "--json")))
    out.append(body("print_message(error, format(\"" + MARK + "\", [])), fail", "print_message/2 in a policy"))
    out.append(body("throw(relnav_error(input, '/etc/passwd', 1, \"spoofed error\", \"\"))",
                    "spoofed relnav_error from a policy"))
    out.append(body("abort", "abort in a policy"))
    out.append(body("halt", "halt in a policy"))
    # 4. tracebacks
    for line in ("X.", "'$VAR'('X').", "floor(a, x).", "floor(a, 1.0Inf).", "success_probability(x).",
                 f"floor(r1, {'9' * 4400}).", "success_probability(0).", "goal_label(foo).", "world(two).",
                 "ro(7). ro('7').", "ro(_{a:1}).", "sleep(1)."):
        out.append(show(line, f"world {line[:30]}"))
    out.append(Case("world", ["show", "{d}/w.pl"], {"w.pl": ""}, "{d}/w.pl", note="empty world"))
    out.append(Case("world", ["show", "{d}/w.pl"], {"w.pl": "world(empty).\n"}, "{d}/w.pl",
                    note="0-place world"))
    out.append(trc_case("", "empty T-R program", line=False))
    out.append(trc_case("% only a comment\n", "comment-only T-R program", line=False))
    out.append(trc_case(tr + "tr_rule(grab_bar, 9, true, durative(fly_away)).\n", "unknown action durative(fly_away)",
                        ("tr", "run", "{d}/p.pl", "--env", "botworld", "--max-ticks", "20")))
    out.append(Case("tr", ["tr", "run", str(REPO / "relnav/domains/botworld_tr.pl"), "--env", "corner",
                           "--sim", "own", "--max-ticks", "5"], {},
                    str(REPO / "relnav/domains/botworld_tr.pl"), note="T-R program run in the wrong world", expect="error"))
    out.append(trace("step(9, x, [in(r5)], gotoRHP(r5, r4)).", "trace step(9, x, ...)"))
    out.append(trace("step(1, 0, [in(r5)], shell(ls)).", "trace step with shell(...)"))
    out.append(trace("step(1, 0, notalist, gotoRHP(r5, r4)).", "bad trace step"))
    out.append(node_link(nodes([1, 2]), "node id a list"))
    out.append(node_link(nodes({"a": 1}), "node id a dict"))
    out.append(node_link(nodes(None), "node id null"))
    out.append(node_link(json.dumps({"nodes": [{"id": "a", "label": "ro", "x": "abc", "y": 1}], "links": []}),
                         '"x": "abc"'))
    out.append(node_link("[" * 100_000 + "]" * 100_000, "deeply nested graph JSON"))
    for what, row in (("nan", "nan"), ("field over 131,072 characters", "\"" + "1" * 140_000 + "\"")):
        out.append(learn({"demos/d.csv": ",".join(bot7 + ["action"]) + "\n" + ",".join([row] + ["0"] * 6 + ["move"])
                          + "\n" + ",".join(["1"] * 7 + ["goal"]) + "\n"}, f"CSV {what}", "{d}/demos/d.csv", True))
    out.append(learn({"demos/d.csv": b"a,action\n\xff\xfe,move\n1,goal\n"}, "CSV not UTF-8", "{d}/demos/d.csv", True))
    out.append(learn({"demos/x.csv": None, "demos/y.csv": _csv(["a"], [([0.0], "move")], [1.0])},
                     "a directory named x.csv", "{d}/demos/x.csv"))
    out.append(ace("s", "max_lookahead(1000000).", "max_lookahead(1000000)"))
    out.append(labels(b'{"office": "\xff"}', "labels JSON not UTF-8"))
    out.append(labels('{"a": ' + "[" * 100_000 + "]" * 100_000 + "}", "labels JSON deeply nested"))
    for cmd, args in (("learn", ["learn", "hotel_h", "--out"]), ("traces", ["traces", "hotel_h", "--out"]),
                      ("tilde", ["tilde", str(REPO / "tests/data/ace/mach/mach.s"), "--out"]),
                      ("demo", ["demo", "--runs", "1", "--out"]),
                      ("tr learn", ["tr", "learn", "--demos", "{d}/demos", "--out"]),
                      ("tr convert", ["tr", "convert", "{d}/p.pl", "--world", "hotel_h", "--out"])):
        for target, (path, files, subject) in (("a directory", OUT_TARGETS["directory"]),
                                               ("a missing folder", OUT_TARGETS["missing-folder"]),
                                               ("/proc", OUT_TARGETS["proc"])):
            files = {**files, "demos/d.csv": _csv(bot7, [([0.0] * 7, "move")], [1.0] * 7), "p.pl": pol}
            out.append(Case("out", args + [path], files, subject, note=f"{cmd} --out {target}"))
    # 5. unclear messages
    out.append(ace("kb", "testnr().", ".kb testnr()."))
    out.append(ace("bg", "X.", ".bg X."))
    out.append(trc_case(tr + "tr_rule(grab_bar, 9, nn(missing, 1), nil).\n", "nn(missing,1) in tr check"))
    out[-1].expect = "error"
    out.append(Case("options", ["learn", "{d}/nosuch.pl", "--out", "{d}/p.pl"], {}, "{d}/nosuch.pl",
                    note="learn nosuch.pl"))
    out.append(Case("options", ["generate", "--places", "-5", "--seed", "1", "--out", "{d}/w.pl"], {}, "--places",
                    note="--places -5"))
    # 6. silently accepted
    out.append(ace("bg", "x --> [a].", "DCG rule in .bg"))
    out[-1].expect = "error"
    out.append(Case("tr", ["tr", "check", str(REPO / "relnav/domains/botworld_tr.pl"), "--model", "{d}/m.pl"],
                    {"m.pl": model + "constraint(fail).\n"}, "{d}/m.pl", True, note="always-false constraint/1", expect="error"))
    # 7. outputs
    out.append(Case("out", ["traces", "{d}/w.pl", "--out", "{d}/t.pl"], {"w.pl": "ro(r1).\n"}, "{d}/w.pl",
                    note="failed traces leaves no .tmp"))
    for cmd, args in (("traces", ["traces", "hotel_h", "--out"]), ("tr learn", ["tr", "learn", "--demos", "{d}/demos", "--out"]),
                      ("learn", ["learn", "hotel_h", "--out"])):
        c = Case("out", args + ["{d}/link.pl"], {"real.pl": b"old\n", "link.pl": Link("{d}/real.pl"),
                                                   "demos/d.csv": _csv(bot7, [([0.0] * 7, "move")], [1.0] * 7)},
                 None, note=f"{cmd} --out a symlink", post="symlink")
        out.append(c)
    return out
