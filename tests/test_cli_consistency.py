"""One command line: every parser and option follows the same conventions, and the commands
a user meets first behave as documented (run as subprocesses, as a user would)."""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from relnav.cli import EXIT_ONE, MOVED, _Moved, build_parser

PY = sys.executable
#: Commands about one building: the world is their first argument.
WORLD_FIRST = ("show", "ground", "solve", "traces", "sketch", "navigate", "compare", "drive", "plot",
               "policy")
OLD_COUNT_NAMES = ("--n", "--count", "--episodes", "--teacher-episodes", "--eval")
DEVELOPER_TEXT = ("``", ":mod:", ":func:", "(issue", "Only this module", "returns the exit code")


def parsers(parser=None, path=()):
    """(path, parser) for the top-level parser and every subcommand parser."""
    parser = parser or build_parser()
    yield path, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                yield from parsers(sub, path + (name,))


ALL = list(parsers())
IDS = [" ".join(p) or "relnav" for p, _ in ALL]


def options(parser):
    return [a for a in parser._actions
            if not isinstance(a, (argparse._HelpAction, argparse._SubParsersAction, _Moved))]


def rendered_help(parser, action) -> str:
    fmt = parser._get_formatter()
    text = fmt._get_help_string(action)
    return fmt._expand_help(action) if text else ""


def relnav(*argv, cwd=None, env=None, **kw):
    e = {**os.environ, **(env or {})}
    return subprocess.run([PY, "-m", "relnav.cli", *argv], capture_output=True, text=True,
                          cwd=cwd, env=e, **kw)


@pytest.mark.parametrize("path,parser", ALL, ids=IDS)
def test_every_parser_rejects_abbreviations_and_documents_its_exit_codes(path, parser):
    assert parser.allow_abbrev is False
    assert "exit status:" in (parser.epilog or "")
    has_sub = any(isinstance(a, argparse._SubParsersAction) for a in parser._actions)
    if not has_sub:
        assert "2 bad input" in parser.epilog
        assert ("; 1 " in parser.epilog) == (path in EXIT_ONE)


@pytest.mark.parametrize("path,parser", ALL, ids=IDS)
def test_every_option_has_help_and_shows_its_default(path, parser):
    for a in options(parser):
        name = "/".join(a.option_strings) or a.dest
        assert a.help and a.help is not argparse.SUPPRESS, f"{' '.join(path)} {name}: no help"
        takes_value = a.nargs != 0
        if a.option_strings and takes_value and not a.required:
            assert "default" in rendered_help(parser, a), f"{' '.join(path)} {name}: no default shown"


@pytest.mark.parametrize("path,parser", ALL, ids=IDS)
def test_help_texts_are_for_users(path, parser):
    texts = [parser.description or "", parser.epilog or ""] + [a.help or "" for a in options(parser)]
    for t in texts:
        for bad in DEVELOPER_TEXT:
            assert bad not in t, f"{' '.join(path)}: {t!r}"
    parser.format_help()  # every help string formats (no stray %)


def test_one_name_per_concept():
    seen = {}
    for path, parser in ALL:
        for a in options(parser):
            for o in a.option_strings:
                seen.setdefault(o, []).append(" ".join(path))
    for old in OLD_COUNT_NAMES:
        assert old not in seen, f"{old} still in {seen[old]}"
    # --world (visible) is left to the command that takes several buildings, and to the T-R
    # commands, where it is another name of --env (the simulated world)
    assert sorted(seen["--world"]) == ["tr convert", "tr demos", "tr rl", "tr run"]
    for path, parser in ALL:
        for a in options(parser):
            if "--env" in a.option_strings:
                assert set(a.choices) == {"botworld", "corner"}
            if "--json" in a.option_strings or "--quiet" in a.option_strings:
                assert a.nargs == 0


@pytest.mark.parametrize("command", WORLD_FIRST)
def test_commands_about_one_world_take_it_first(command):
    parser = dict(ALL)[(command,)]
    positionals = [a for a in parser._actions if not a.option_strings]
    assert positionals[0].dest == "world" and positionals[0].metavar == "WORLD"


def test_tables_name_existing_commands():
    paths = {p for p, _ in ALL}
    assert set(EXIT_ONE) <= paths and set(MOVED) <= paths


def test_literal_choices_agree_with_the_library():
    from relnav.rl.cli import EXPORTS
    from relnav.rl.sessions import EXPORTS as LIB

    assert EXPORTS == LIB


# -- as a user meets it ---------------------------------------------------------------------------
def test_help_and_exit_codes_from_the_shell():
    r = relnav("--help")
    assert r.returncode == 0 and "exit status" in r.stdout and "WORLD" in r.stdout
    r = relnav("tr", "check", "--help")
    assert r.returncode == 0 and "1 a check failed" in r.stdout
    r = relnav("compare", "hotel_h", "--policy", "builtin:label-preference", "--run", "2")
    assert r.returncode == 2 and "unrecognized arguments: --run" in r.stderr


def test_old_spellings_stop_with_the_new_one():
    r = relnav("navigate", "--world", "hotel_h")
    assert r.returncode == 2 and "relnav navigate WORLD" in r.stderr
    r = relnav("tr", "run", "botworld_tr", "--world", "botworld", cwd="/")
    assert r.returncode == 0 and r.stdout.startswith("goal after"), r.stderr
    r = relnav("tr", "run", "botworld_tr", "--world", "corner", cwd="/")
    assert r.returncode == 2 and "is not an action of world 'corner'" in r.stderr


def test_builtin_tr_programs_by_name_from_any_folder():
    r = relnav("tr", "programs", cwd="/")
    assert r.returncode == 0 and "botworld_tr" in r.stdout and "corner_tr" in r.stdout
    r = relnav("tr", "programs", "--json", cwd="/")
    assert {p["name"] for p in json.loads(r.stdout)["programs"]} >= {"botworld_tr", "corner_tr"}
    r = relnav("tr", "run", "botworld_tr", "--env", "botworld", "--seed", "1", cwd="/")
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("goal after")
    r = relnav("tr", "run", "botworld_tr", cwd="/")   # the built-in program's own world
    assert r.returncode == 0, r.stderr


def test_a_program_in_the_wrong_world_exits_2_before_running():
    r = relnav("tr", "run", "botworld_tr", "--env", "corner", cwd="/")
    assert r.returncode == 2
    assert "botworld_tr.pl:" in r.stderr and "is not an action of world 'corner'" in r.stderr
    r = relnav("tr", "run", "nosuch_program", "--env", "botworld", cwd="/")
    assert r.returncode == 2 and "built-in: botworld_tr, corner_tr" in r.stderr


def test_a_program_file_needs_its_world(tmp_path):
    from relnav.tr.builtin import program_path

    f = tmp_path / "mine.pl"
    f.write_text(program_path("botworld_tr").read_text())
    r = relnav("tr", "run", str(f))
    assert r.returncode == 2 and "give --env" in r.stderr
    assert relnav("tr", "run", str(f), "--env", "botworld").returncode == 0


def test_tr_check_exit_1_and_builtin_names(tmp_path):
    assert relnav("tr", "check", "botworld_tr", "--model", "botworld", cwd="/").returncode == 0
    bad = tmp_path / "bad.pl"
    bad.write_text("tr_program(bad).\ntr_rule(bad, 1, grabbing, nil).\n"
                   "tr_rule(bad, 2, facing_bar, durative(turn_cw)).\n")
    r = relnav("tr", "check", str(bad), "--model", "botworld")
    assert r.returncode == 1 and "VIOLATED" in r.stdout and "uncovered" in r.stdout
    r = relnav("tr", "check", "botworld_tr", "--model", "nosuch_model")
    assert r.returncode == 2 and "built-in: botworld" in r.stderr


def test_compare_summary_rows_and_p_value():
    from relnav.navigation.cli import PER_START_ROWS, format_p

    assert format_p(0.0) == "< 1e-300" and format_p(None) == "n/a" and format_p(3.2e-7) == "3.2e-07"
    argv = ("compare", "e2_train_1", "--policy", "builtin:label-preference", "--runs", "2")
    r = relnav(*argv, env={"PYTHONWARNINGS": "always"})
    assert r.returncode == 0, r.stderr
    assert "Warning" not in r.stderr and "p = 0;" not in r.stdout
    starts = int(r.stdout.split(":")[1].split("starts")[0])
    assert starts > PER_START_ROWS
    assert "--per-start prints a row for each" in r.stdout and "  start " not in r.stdout
    r = relnav(*argv, "--per-start")
    rows = [ln for ln in r.stdout.splitlines() if ln.startswith("  ") and ln.split()[0] != "method"]
    assert r.returncode == 0 and len(rows) >= starts


def _under_a_terminal(argv, timeout=600):
    """Run relnav with stderr on a pseudo-terminal; (exit status, stdout, what the terminal got)."""
    import fcntl
    import pty
    import struct
    import termios

    master, slave = pty.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 40, 120, 0, 0))  # a real size
    try:
        proc = subprocess.Popen([PY, "-m", "relnav.cli", *argv], stdout=subprocess.PIPE,
                                stderr=slave, text=True)
        os.close(slave)
        chunks = []
        while True:
            try:
                data = os.read(master, 4096)
            except OSError:
                break
            if not data:
                break
            chunks.append(data)
        out = proc.stdout.read()
        proc.wait(timeout=timeout)
    finally:
        os.close(master)
    return proc.returncode, out, b"".join(chunks).decode("utf-8", "replace")


def test_compare_shows_a_progress_bar_on_a_terminal_only():
    argv = ["compare", "e2_test", "--policy", "builtin:label-preference", "--runs", "3"]
    rc, out, tty = _under_a_terminal(argv)
    assert rc == 0 and "compare:" in tty and ("run/s" in tty or "s/run" in tty)
    assert "<" in tty  # tqdm's elapsed<remaining: the time left
    rc, out_q, tty_q = _under_a_terminal(argv + ["--quiet"])
    assert rc == 0 and tty_q.strip() == "" and out_q == out
    r = relnav(*argv)   # stderr a pipe: no bar
    assert r.returncode == 0 and r.stderr == "" and r.stdout == out


@pytest.mark.parametrize("argv,desc", [
    (["traces", "e2_train_1", "--out", "{tmp}/t.pl"], "traces:"),
    (["learn", "hotel_h", "e2_test", "--out", "{tmp}/p.pl"], "traces:"),
    (["tr", "demos", "--env", "botworld", "--runs", "3", "--out", "{tmp}/d"], "teacher runs:"),
    (["tr", "rl", "--method", "trnet", "--runs", "3", "--eval-runs", "2"], "learning:"),
], ids=["traces", "learn", "tr-demos", "tr-rl"])
def test_long_commands_show_progress_on_a_terminal(argv, desc, tmp_path):
    argv = [a.format(tmp=tmp_path) for a in argv]
    rc, out, tty = _under_a_terminal(argv)
    assert rc == 0 and desc in tty, tty
    rc, out, tty = _under_a_terminal(argv + ["--quiet"])
    assert rc == 0 and desc not in tty


@pytest.mark.slow
def test_reproduce_e2_shows_progress_and_ends_with_its_headline_table(tmp_path):
    rc, out, tty = _under_a_terminal(["reproduce", "e2", "--quick", "--jobs", "1", "--out", str(tmp_path)])
    assert rc == 0
    assert "== e2: running" in tty and "e2 runs" in tty
    assert "== e2 (" in out and "uninformed LRTA*" in out and "published (steps)" in out
    rc, out_q, tty_q = _under_a_terminal(["reproduce", "e2", "--quick", "--jobs", "1", "--quiet",
                                          "--out", str(tmp_path / "q")])
    assert rc == 0 and tty_q.strip() == "" and "published (steps)" in out_q


def test_first_table_skips_code_and_rules():
    from relnav.experiments.reproduce import first_table

    md = "# t\n\n```\n| not | a table |\n```\n\n| a | b |\n|---|:-:|\n| 1 | 2 |\n\ntext\n| x | y |\n"
    assert first_table(md) == [["a", "b"], ["1", "2"]]
    assert first_table("no tables") == []


def test_sketch_and_demos_count_runs(tmp_path):
    r = relnav("sketch", "hotel_h", "--start", "r5", "--runs", "3", "--seed", "1")
    assert r.returncode == 0 and r.stdout.count("\n") >= 3
    r = relnav("tr", "demos", "--env", "botworld", "--runs", "2", "--out", str(tmp_path / "d"))
    assert r.returncode == 0 and len(list((tmp_path / "d").glob("*.csv"))) == 2


# -- listing and showing worlds without Prolog ----------------------------------------------------
def test_catalog_agrees_with_the_reader_and_uses_its_cache(tmp_path, monkeypatch):
    from relnav import catalog
    from relnav.loading import builtin_worlds, read_world

    monkeypatch.setenv("RELNAV_CACHE_DIR", str(tmp_path))
    assert catalog.builtin_names() == builtin_worlds()
    for name in builtin_worlds():
        want = catalog.to_data(read_world(name))
        assert catalog.world_data(name) == want          # read through Prolog, cached
        assert catalog.world_data(name) == want          # from the cache
    files = sorted(tmp_path.glob("world-hotel_h-*.json"))
    assert len(files) == 1
    files[0].write_text("{ not json")                    # a broken cache entry is read again
    assert catalog.world_data("hotel_h") == catalog.to_data(read_world("hotel_h"))
    monkeypatch.setenv("RELNAV_CACHE_DIR", "")            # off
    assert catalog.cache_dir() is None and catalog.world_data("hotel_h")["name"] == "hotel_h"


def test_worlds_and_show_start_no_prolog_once_cached(tmp_path):
    env = {"RELNAV_CACHE_DIR": str(tmp_path)}
    code = ("import sys, relnav.cli as c; c.main(['show', 'hotel_h', '--json']); c.main(['worlds']); "
            "print('pyswip' in sys.modules, file=sys.stderr)")

    def run():
        r = subprocess.run([PY, "-c", code], capture_output=True, text=True, env={**os.environ, **env})
        assert r.returncode == 0, r.stderr
        return r.stdout, r.stderr.strip().splitlines()[-1]
    cold_out, cold_prolog = run()
    warm_out, warm_prolog = run()
    # a plain world file is read without Prolog even when not cached
    assert (cold_prolog, warm_prolog) == ("False", "False") and warm_out == cold_out
    assert json.loads(warm_out.split("\n}\n")[0] + "\n}")["places"]["r1"] == "main"


def test_show_of_a_world_file_is_read_through_prolog(tmp_path):
    w = tmp_path / "w.pl"
    w.write_text("world(w).\nro(a).\nmain(b).\ncon(a, b).\n")
    r = relnav("show", str(w), env={"RELNAV_CACHE_DIR": str(tmp_path / "c")})
    assert r.returncode == 0 and "a          ro     -> b" in r.stdout
    assert not list((tmp_path / "c").glob("world-*"))   # only built-in worlds are cached
    w.write_text("world(w).\nro(a).\ncon(a, b).\n")
    r = relnav("show", str(w))
    assert r.returncode == 2 and "w.pl" in r.stderr


# -- tr rl --export -----------------------------------------------------------------------------------
def _rl(*argv):
    r = relnav("tr", "rl", "--method", "trnet", "--runs", "4", "--eval-runs", "3", "--seed", "2", *argv)
    return r, (json.JSONDecoder().raw_decode(r.stdout)[0] if r.returncode == 0 else None)


def test_tr_rl_exports_the_calibrated_reading_by_default():
    r, res = _rl()
    assert r.returncode == 0, r.stderr
    assert res["export"] == "calibrated" and "--export calibrated" in r.stdout
    assert "threshold" in r.stdout        # calibrate_rules' comment on every rule
    r2, res2 = _rl("--export", "argmax")
    assert r2.returncode == 0 and res2["export"] == "argmax" and "threshold" not in r2.stdout
    assert res2["curve"] == res["curve"]  # the same net, read another way


def test_tr_rl_export_is_refused_where_it_has_no_meaning():
    r = relnav("tr", "rl", "--method", "prototypes", "--export", "argmax")
    assert r.returncode == 2 and "--method trnet" in r.stderr
    r = relnav("tr", "rl", "--method", "trnet", "--env", "corner", "--export", "calibrated")
    assert r.returncode == 2 and "only the argmax reading" in r.stderr


def test_an_unknown_option_shows_the_subcommand_usage(capsys):
    from relnav.cli import main

    with pytest.raises(SystemExit) as exc:
        main(["import", "graph", "g.json", "--labels", "m.json", "--out", "g.pl"])
    err = capsys.readouterr().err
    assert exc.value.code == 2
    assert "usage: relnav import graph" in err and "unrecognized arguments: --labels m.json" in err
