"""The built-in world files: they load, are consistent, and tell the paper's stories."""
import re
from pathlib import Path

import networkx as nx
import pytest

from relnav.buildings.geometry import geometry_problems
from relnav.navigation import LabelPreferencePolicy, lrta_star, navigate, optimal_path
from relnav.world import World

WORLDS = Path(__file__).resolve().parents[1] / "relnav" / "worlds"
MINE = ["office_fig3", "hotel_tall", "office_a", "e2_train_1", "e2_train_2", "e2_test"]

_FACT = re.compile(r"^([a-z][A-Za-z0-9_]*)\(([^()]*)\)\.\s*(?:%.*)?$")


def read_world(path):
    """Test-only reader of simple ground world facts (the project's safe loader is the real one)."""
    facts = []
    for n, line in enumerate(Path(path).read_text().splitlines(), 1):
        line = line.strip()
        if not line or line.startswith("%"):
            continue
        m = _FACT.match(line)
        assert m, f"{path}:{n}: not a simple ground fact: {line}"
        args = []
        for a in (x.strip() for x in m.group(2).split(",")):
            if re.fullmatch(r"-?\d+", a):
                args.append(int(a))
            elif re.fullmatch(r"-?\d+\.\d+(e-?\d+)?", a):
                args.append(float(a))
            else:
                assert re.fullmatch(r"[a-z][A-Za-z0-9_]*", a), f"{path}:{n}: unexpected argument {a}"
                args.append(a)
        facts.append((m.group(1), tuple(args)))
    return World.from_facts(facts, source=str(path))


@pytest.mark.parametrize("name", MINE)
def test_world_loads_and_is_consistent(name):
    w = read_world(WORLDS / f"{name}.pl")
    assert w.name == name
    assert 12 <= len(w.labels) <= 30
    assert w.start is not None and w.labels[w.start] == "ro"
    g = w.graph()
    assert nx.is_connected(g)
    assert len(w.goals()) == 1 and w.lowest_floor(w.goals()[0]) == 0
    assert len(w.rects) == len(w.labels)
    assert geometry_problems(w, overlaps=True) == []
    for p, lab in w.labels.items():
        if lab == "vPass" and w.floors:
            assert len(w.floors[p]) >= 2
    assert read_world_roundtrip(w) == w


def read_world_roundtrip(w, tmp_path=None):
    import dataclasses
    import tempfile
    with tempfile.TemporaryDirectory() as d:
        f = Path(d) / "w.pl"
        f.write_text(w.to_prolog())
        return dataclasses.replace(read_world(f), source=w.source)


def test_office_fig3_story():
    w = read_world(WORLDS / "office_fig3.pl")
    assert w.start == "s"
    assert {w.labels[p] for p in "sfchoe"} == {"ro", "hPass", "main"}
    assert w.neighbours("c") == ["f", "o"]
    assert "e" in w.neighbours("h")
    assert optimal_path(w).path == ["s", "f", "h", "e"]
    paths = {tuple(navigate(w, LabelPreferencePolicy(), seed=s).path) for s in range(30)}
    # Fig. 4: either H directly, or C first, back to F (O is no corridor), then H, E
    assert paths == {("s", "f", "h", "e"), ("s", "f", "c", "f", "h", "e")}
    res = next(navigate(w, LabelPreferencePolicy(), seed=s) for s in range(30)
               if navigate(w, LabelPreferencePolicy(), seed=s).path[2] == "c")
    assert res.trace[1].alternatives == ("c", "h")
    assert [d.reason for d in res.trace] == ["policy", "policy", "backtrack", "policy"]


@pytest.mark.parametrize("name", MINE)
def test_policy_beats_lrta_on_builtin_worlds(name):
    w = read_world(WORLDS / f"{name}.pl")
    starts = [p for p in w.places if w.labels[p] == "ro"]
    pol = sum(navigate(w, LabelPreferencePolicy(), s, seed=i).steps for i, s in enumerate(starts))
    lrta = sum(lrta_star(w, s, seed=i).steps for i, s in enumerate(starts))
    opt = sum(optimal_path(w, s).steps for s in starts)
    assert opt <= pol < lrta


@pytest.mark.parametrize("name", MINE)
def test_official_safe_loader_agrees(name):
    try:
        from relnav.loading import read_world as official
        w = official(name)
    except ImportError as exc:  # pragma: no cover - no SWI-Prolog here
        pytest.skip(f"safe loader unavailable: {exc}")
    assert w == read_world(WORLDS / f"{name}.pl")


def test_large_world_file_reads_back(tmp_path):
    """A generated 3000-place world written to a file reads back unchanged (reading is linear:
    the reader's term list is not copied into every answer)."""
    from relnav.buildings.generator import generate_building
    from relnav.files import write_atomic
    from relnav.loading import read_world

    w = generate_building(3000, seed=2)
    r = read_world(write_atomic(tmp_path / "big.pl", w.to_prolog()))
    assert r.labels == w.labels and set(r.edges) == set(w.edges) and r.floors == w.floors
