"""Pictures of buildings and paths: PNG and SVG, floors, step numbers, errors, the plot command."""

import argparse

import pytest

from relnav.buildings.families import generate_family
from relnav.errors import InputError
from relnav.loading import read_world
from relnav.viz.draw import draw_world, plot_world, save_figure
from relnav.viz.runs import run_methods
from relnav.world import World


def test_png_and_svg(tmp_path):
    w = generate_family("stair_core", places=24, seed=2)
    runs = run_methods(w, ["optimal", "lrta"], w.start, seed=0)
    paths = {m: r.path for m, r in runs.items()}
    fig = draw_world(w, paths)
    floors = sorted({f for fl in w.floors.values() for f in fl})
    assert [ax.get_title() for ax in fig.axes] == [f"floor {f}" for f in floors]
    png = plot_world(w, tmp_path / "a.png", paths)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    svg = save_figure(fig, tmp_path / "a.svg")
    text = svg.read_text(encoding="utf-8")
    assert text.lstrip().startswith("<?xml") and "<svg" in text
    # one step-number label per place a path entered, per floor it is on
    texts = [t.get_text() for ax in fig.axes for t in ax.texts]
    last = str(len(paths["lrta"]) - 1)
    assert any(last in t.split(",") for t in texts)
    legend = [t.get_text() for t in fig.legends[0].get_texts()]
    assert f"optimal: {runs['optimal'].steps} steps" in legend
    assert f"lrta: {runs['lrta'].steps} steps" in legend


def test_same_picture_twice(tmp_path):
    w = generate_family("atrium", places=20, seed=0)
    a = plot_world(w, tmp_path / "a.svg", {"p": [w.start]}).read_bytes()
    b = plot_world(w, tmp_path / "b.svg", {"p": [w.start]}).read_bytes()
    assert a == b


def test_world_without_geometry(tmp_path):
    w = World(name="tiny", labels={"a": "ro", "b": "hPass", "c": "main"}, edges=(("a", "b"), ("b", "c")),
              start="a")
    out = plot_world(w, tmp_path / "t.png", {"optimal": ["a", "b", "c"]})
    assert out.stat().st_size > 1000
    fig = draw_world(read_world("hotel_h"))
    assert fig.axes


def test_errors(tmp_path):
    w = generate_family("foyer", places=20, seed=0)
    with pytest.raises(InputError, match="not a place"):
        draw_world(w, {"x": ["nowhere"]})
    with pytest.raises(InputError, match=r"\.png or \.svg"):
        plot_world(w, tmp_path / "a.pdf")
    with pytest.raises(InputError, match="does not exist"):
        plot_world(w, tmp_path / "no" / "a.png")
    with pytest.raises(InputError, match="needs a policy"):
        run_methods(w, ["policy"], w.start)
    with pytest.raises(InputError, match="unknown method"):
        run_methods(w, ["dijkstra"], w.start)


def _plot(argv):
    from relnav.viz.cli import add_parsers

    ap = argparse.ArgumentParser(prog="relnav")
    add_parsers(ap.add_subparsers(dest="command", required=True))
    args = ap.parse_args(argv)
    return args.func(args)


def test_plot_command(tmp_path, capsys):
    wf = tmp_path / "w.pl"
    w = generate_family("l_corridor", places=22, seed=4)
    wf.write_text(w.to_prolog(), encoding="utf-8")
    out = tmp_path / "p.png"
    assert _plot(["plot", str(wf), "--policy", "builtin:label-preference", "--method", "optimal",
                  "--method", "policy", "--method", "lrta", "--seed", "3", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert out.exists() and "optimal:" in printed and "policy:" in printed and "lrta:" in printed
    assert _plot(["plot", "hotel_h", "--method", "none", "--out", str(tmp_path / "h.svg")]) == 0
    with pytest.raises(InputError):
        _plot(["plot", "hotel_h", "--out", str(tmp_path / "h.jpg")])
    assert _plot(["plot", "hotel_h", "--out", str(tmp_path / "d.png")]) == 0     # the default policy
    printed = capsys.readouterr().out
    assert "default policy" in printed and "policy:" in printed and (tmp_path / "d.png").exists()


def test_plot_of_an_imported_building_without_a_start(tmp_path, capsys):
    """An import declares no start/1: without --start the building is drawn without paths;
    --start draws them; an explicit --method still needs a start."""
    from dataclasses import replace

    w = replace(generate_family("office_ring", places=20, seed=1), start=None)
    wf = tmp_path / "w.pl"
    wf.write_text(w.to_prolog(), encoding="utf-8")
    assert read_world(wf).start is None
    assert _plot(["plot", str(wf), "--out", str(tmp_path / "a.png")]) == 0
    printed = capsys.readouterr().out
    assert "the building only" in printed and "--start PLACE" in printed and "steps" not in printed
    room = next(p for p, lab in sorted(w.labels.items()) if lab == "ro")
    assert _plot(["plot", str(wf), "--start", room, "--out", str(tmp_path / "b.png")]) == 0
    assert "optimal:" in capsys.readouterr().out
    with pytest.raises(InputError, match="start"):
        _plot(["plot", str(wf), "--method", "optimal", "--out", str(tmp_path / "c.png")])
