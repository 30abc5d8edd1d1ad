"""The foundation commands of the relnav CLI (JSON shapes, exit codes)."""
import json

from relnav.cli import main


def run(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_show_json(capsys):
    code, out, _ = run(capsys, "show", "hotel_h", "--json")
    data = json.loads(out)
    assert code == 0
    assert data["places"]["r5"] == "ro" and ["r4", "r5"] in data["edges"]
    assert data["floors"]["r2"] == [0, 1]


def test_show_says_when_a_place_has_no_doors(capsys, tmp_path):
    w = tmp_path / "iso.pl"
    w.write_text("ro(a).\nmain(b).\nro(c).\ncon(a, b).\n")
    code, out, _ = run(capsys, "show", str(w))
    assert code == 0 and "  c          ro     -> (no doors)\n" in out and "-> b\n" in out


def test_solve_json(capsys):
    code, out, _ = run(capsys, "solve", "hotel_h", "--json")
    data = json.loads(out)
    assert code == 0 and len(data["states"]) == 6
    assert set(data["value"]) == {f"r{i}" for i in range(1, 7)}
    assert sorted(data["optimal"]["r4"]) == ["gotoHPVP(r4, r2)", "gotoHPVP(r4, r6)"]
    # the layout of --json: indented by two, non-ASCII kept, one newline at the end
    assert out == json.dumps(data, indent=2, ensure_ascii=False) + "\n"


def test_traces_round_trip(capsys, tmp_path):
    from relnav.mdp.traces import read_traces
    out = tmp_path / "t.pl"
    code, _, _ = run(capsys, "traces", "hotel_h", "--out", str(out))
    assert code == 0
    traces = read_traces(out)
    assert {t.start for t in traces} == {"r2", "r3", "r4", "r5", "r6"}
    r5 = [t for t in traces if t.start == "r5"]
    assert sorted(t.places for t in r5) == [["r5", "r4", "r2"], ["r5", "r4", "r6"]]


def test_bad_world_is_exit_code_2(capsys, tmp_path):
    f = tmp_path / "bad.pl"
    f.write_text("ro(a).\ncon(a, b).\n")
    code, _, err = run(capsys, "show", str(f))
    assert code == 2 and f"{f}:2" in err


def test_unknown_world(capsys):
    code, _, err = run(capsys, "show", "no_such_world")
    assert code == 2 and "built-in worlds" in err
