"""Messages a new user meets with files of their own: they name the offending term (also
when a line holds several facts), say what to write instead, and speak in the CLI's words."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from relnav.errors import InputError
from relnav.loading import read_world

REPO = Path(__file__).resolve().parent.parent


def relnav(*argv, cwd):
    return subprocess.run([sys.executable, "-m", "relnav.cli", *argv], capture_output=True,
                          text=True, cwd=cwd, env={**os.environ})


def world_error(tmp_path, text) -> InputError:
    f = tmp_path / "w.pl"
    f.write_text(text, encoding="utf-8")
    with pytest.raises(InputError) as ei:
        read_world(f)
    return ei.value


@pytest.mark.parametrize("text,line,term", [
    ("ro(a). main(b). con(a,b).\nro(c). con(c, d).\n", 2, "con(c,d)"),
    ("ro(a). main(b). con(a,b). start(zz).\n", 1, "start(zz)"),
    ("ro(a). main(b). con(a,b). floor(zz, 1).\n", 1, "floor(zz,1)"),
    ("ro(a). main(b). con(a,b). pos(a, 1, 2).\nro(c). con(c,b). pos(a, 3, 4).\n", 2, "pos(a,3,4)"),
])
def test_cross_checks_name_the_offending_fact_of_a_line(tmp_path, text, line, term):
    e = world_error(tmp_path, text)
    assert e.line == line, str(e)
    assert f"(term: {term})" in str(e), str(e)


@pytest.mark.parametrize("text,hint", [
    ("ro(7). main(b). con('7', b).\n", "write '7' for a place named 7"),
    ("ro(12). main(b).\n", "write '12' for a place named 12"),
    ('main("b"). ro(a).\n', "write 'b' for a place named b"),
    ("ro(f(x)). main(b).\n", "an atom such as r1 or 'Room 3'"),
])
def test_a_bad_place_name_gets_a_hint_about_that_name(tmp_path, text, hint):
    assert hint in str(world_error(tmp_path, text))


def test_navigate_without_a_start_names_the_option(tmp_path):
    (tmp_path / "w.pl").write_text("ro(a). main(b). con(a, b).\n", encoding="utf-8")
    r = relnav("navigate", "w.pl", cwd=tmp_path)
    assert r.returncode == 2 and "--start PLACE" in r.stderr, r.stderr


def test_navigate_under_noise_reports_inconsistencies_and_wrong_goal_sightings(tmp_path):
    argv = ("navigate", "e2_test", "--start", "r6", "--noise", "0.2", "--strategy", "0")
    for seed in range(20):      # the first seed whose run heads for a place wrongly seen as the goal
        r = relnav(*argv, "--seed", str(seed), "--json", cwd=tmp_path)
        data = json.loads(r.stdout)
        wrong = [d["place"] for d in data["trace"] if d["reason"] == "goal-seen" and d["choice"] != "lobby"]
        if wrong:
            break
    else:
        pytest.skip("no run of 20 seeds saw a wrong goal")
    r = relnav(*argv, "--seed", str(seed), cwd=tmp_path)
    assert f"label inconsistencies noticed: {data['inconsistencies']})" in r.stdout.splitlines()[0]
    marked = [l for l in r.stdout.splitlines() if "(a wrong label: it is not the goal)" in l]
    assert [l.split()[1].rstrip(":") for l in marked] == wrong, r.stdout
    r = relnav("navigate", "e2_test", "--start", "r6", cwd=tmp_path)
    assert "inconsistencies" not in r.stdout and "wrong label" not in r.stdout


def test_import_without_a_goal_warns_once_in_the_cli_words(tmp_path):
    r = relnav("import", "indoorgml", str(REPO / "tests/data/indoorgml/hall.gml"), "--out", "h.pl",
               cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    lines = [l for l in r.stderr.splitlines() if "(the goal)" in l]
    assert len(lines) == 1, r.stderr
    assert "--goal ID[,ID...]" in lines[0] and "--labels MAP.json" in lines[0]
    assert "goal=)" not in lines[0] and "labels=)" not in lines[0]


def test_learn_reads_sketch_files_in_the_world_they_name(tmp_path):
    """Sketch paths become traces: the policy is the one learned from the trace file that
    traces_from_paths writes for the same paths (docs/formats.md, sketch files)."""
    from relnav.buildings.sketch import read_sketches
    from relnav.loading import read_world
    from relnav.mdp.traces import traces_from_paths, write_traces

    r = relnav("sketch", "e2_test", "--start", "r6", "--runs", "3", "--out", "s.txt", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    r = relnav("learn", "s.txt", "--out", "p.pl", "--quiet", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    world = read_world("e2_test")
    paths = [s.places for s in read_sketches(tmp_path / "s.txt", world)]
    write_traces(tmp_path / "t.pl", traces_from_paths(world, paths))
    r = relnav("learn", "t.pl", "--out", "q.pl", "--quiet", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    body = lambda f: [l for l in (tmp_path / f).read_text().splitlines()
                      if not l.startswith(("%", ":- module("))]
    assert body("p.pl") == body("q.pl") and any("policy_leaf" in l for l in body("p.pl"))
    # a world that is not built in is given with --sketch-world; a header that names another world,
    # or none, is an error naming the file
    r = relnav("generate", "--places", "30", "--seed", "2", "--out", "b.pl", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    r = relnav("sketch", "b.pl", "--runs", "2", "--out", "b.txt", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    r = relnav("learn", "b.txt", "--out", "x.pl", cwd=tmp_path)
    assert r.returncode == 2 and "b.txt:2: " in r.stderr and "--sketch-world FILE" in r.stderr, r.stderr
    r = relnav("learn", "b.txt", "--sketch-world", "b.pl", "--out", "x.pl", "--quiet", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    r = relnav("learn", "b.txt", "--sketch-world", "hotel_h", "--out", "y.pl", cwd=tmp_path)
    assert r.returncode == 2 and "b.txt:2: sketch file is for world" in r.stderr, r.stderr
    (tmp_path / "n.txt").write_text("# no header\nr6 n_c w_c s_c lobby\n")
    r = relnav("learn", "n.txt", "--out", "z.pl", cwd=tmp_path)
    assert r.returncode == 2 and "n.txt:2: a sketch file without a 'world:' header" in r.stderr, r.stderr
    assert not (tmp_path / "y.pl").exists() and not (tmp_path / "z.pl").exists()
    r = relnav("learn", "n.txt", "--sketch-world", "e2_test", "--out", "z.pl", "--quiet", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    r = relnav("learn", "hotel_h", "--sketch-world", "e2_test", "--out", "q1.pl", cwd=tmp_path)
    assert r.returncode == 2 and "--sketch-world" in r.stderr and not (tmp_path / "q1.pl").exists()


def test_plot_executor_choices_are_checked_by_the_parser(tmp_path):
    r = relnav("plot", "hotel_h", "--executor", "foo", "--out", "x.png", cwd=tmp_path)
    assert r.returncode == 2 and "invalid choice: 'foo'" in r.stderr, r.stderr


def test_a_graph_label_text_says_graph_files_carry_relnav_labels(tmp_path):
    (tmp_path / "g.json").write_text(
        '{"nodes": [{"id": "a", "label": "office"}, {"id": "b", "label": "main"}],'
        ' "links": [{"source": "a", "target": "b"}]}', encoding="utf-8")
    r = relnav("import", "graph", "g.json", "--out", "g.pl", cwd=tmp_path)
    assert r.returncode == 2 and "'office'" in r.stderr and "texts are not mapped" in r.stderr, r.stderr


def test_tr_check_against_another_world_model_is_an_error_not_a_pass(tmp_path):
    # Nilsson's Botworld program against a building's model: no rule could ever be checked
    r = relnav("tr", "check", "botworld_tr", "--model", "hotel_h", cwd=tmp_path)
    assert r.returncode == 2, r.stdout + r.stderr
    assert "none of the program's actions" in r.stderr and "'hotel_h'" in r.stderr
    assert "regression property" not in r.stdout
    r = relnav("tr", "check", "botworld_tr", "--model", "botworld", cwd=tmp_path)
    assert r.returncode == 0 and "regression property: holds" in r.stdout, r.stdout + r.stderr


def test_generate_too_few_places_is_a_usage_error_in_option_words(tmp_path):
    r = relnav("generate", "--places", "2", "--seed", "1", "--out", "t.pl", cwd=tmp_path)
    assert r.returncode == 2 and "argument --places: must be an integer >= 4" in r.stderr, r.stderr
    assert "n_places" not in r.stderr


def test_show_and_solve_align_long_place_names(tmp_path):
    (tmp_path / "w.pl").write_text("main('Eingang (Haupt)').\nro(r1).\nhPass(flur).\n"
                                   "con(r1, flur).\ncon(flur, 'Eingang (Haupt)').\n")
    r = relnav("show", "w.pl", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    rows = r.stdout.splitlines()[1:]
    assert len({row.index(" -> ") for row in rows}) == 1, r.stdout    # one column for the labels
    r = relnav("solve", "w.pl", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert len({row.index(" V=") for row in r.stdout.splitlines()[1:4]}) == 1, r.stdout
