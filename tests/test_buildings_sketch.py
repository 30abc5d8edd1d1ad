"""Sketch files, their validation, and the human-like / epsilon-greedy path generators."""
import numpy as np
import pytest

from relnav.buildings.generator import generate_building
from relnav.buildings.sketch import (epsilon_greedy_path, human_sketch, parse_sketches, read_sketches,
                                     validate_sketch, write_sketches)
from relnav.errors import InputError
from relnav.navigation import optimal_steps
from relnav.world import World

H = World(name="hotel_h",
          labels={"r1": "main", "r2": "vPass", "r3": "eExit", "r4": "hPass", "r5": "ro", "r6": "vPass"},
          edges=(("r1", "r2"), ("r1", "r6"), ("r2", "r3"), ("r2", "r4"), ("r4", "r5"), ("r4", "r6")))

GOOD = """# sketches
world: hotel_h
r5 r4 r2 r1
r3, r2, r1

% another comment
r5 -> r4 -> r6 -> r1
r1
"""


def test_parse_and_validate(tmp_path):
    f = tmp_path / "h.sketch"
    f.write_text(GOOD)
    sks = read_sketches(f, H)
    assert [s.places for s in sks] == [("r5", "r4", "r2", "r1"), ("r3", "r2", "r1"),
                                       ("r5", "r4", "r6", "r1"), ("r1",)]
    assert [s.line for s in sks] == [3, 4, 7, 8]
    name, again = parse_sketches(write_sketches([s.places for s in sks], "hotel_h"), world=H)
    assert name == "hotel_h" and [s.places for s in again] == [s.places for s in sks]


@pytest.mark.parametrize("text,line,msg", [
    ("world: hotel_h\nr5 r4 r1\n", 2, "no door between 'r4' and 'r1'"),
    ("r5 r4 r2\n", 1, "not at a main place"),
    ("# c\nr5 r9 r1\n", 2, "'r9' is not a place"),
    ("world: other\nr1\n", 1, "for world 'other'"),
    ("r1\nworld: hotel_h\n", 2, "once, before"),
])
def test_errors_name_file_and_line(tmp_path, text, line, msg):
    f = tmp_path / "bad.sketch"
    f.write_text(text)
    with pytest.raises(InputError) as ei:
        read_sketches(f, H)
    assert ei.value.line == line and ei.value.path == str(f)
    assert str(ei.value).startswith(f"{f}:{line}: ") and msg in str(ei.value)


def test_read_missing_file(tmp_path):
    with pytest.raises(InputError, match="cannot read"):
        read_sketches(tmp_path / "nope.sketch")


def test_validate_sketch_direct():
    validate_sketch(H, ["r5", "r4", "r2", "r1"])
    with pytest.raises(InputError):
        validate_sketch(H, [])


def test_human_sketches_are_about_1_8_times_optimal():
    ratios = []
    for seed in range(8):
        w = generate_building(20, floors=2, seed=seed)
        d = optimal_steps(w)
        for i, s in enumerate(w.places):
            if d[s] == 0:
                continue
            p = human_sketch(w, s, seed=1000 * seed + i)
            validate_sketch(w, p)
            assert p[0] == s
            ratios.append((len(p) - 1) / d[s])
    assert 1.55 <= np.mean(ratios) <= 2.05
    assert min(ratios) >= 1.0


def test_human_sketch_determinism_and_errors():
    w = generate_building(30, seed=1)
    assert human_sketch(w, w.start, seed=3) == human_sketch(w, w.start, seed=3)
    assert human_sketch(w, "entrance", seed=3) == ["entrance"]
    assert len(human_sketch(w, w.start, seed=3, mean_ratio=1.0)) - 1 == optimal_steps(w)[w.start]
    with pytest.raises(InputError):
        human_sketch(w, "nowhere", seed=0)
    iso = World(name="i", labels={"a": "ro", "g": "main"}, edges=())
    with pytest.raises(InputError, match="reachable"):
        human_sketch(iso, "a", seed=0)


def test_epsilon_greedy():
    w = generate_building(60, seed=4)
    d = optimal_steps(w)
    assert len(epsilon_greedy_path(w, w.start, eps=0.0, seed=0)) - 1 == d[w.start]
    lens = []
    for s in range(30):
        p = epsilon_greedy_path(w, w.start, eps=0.3, seed=s)
        validate_sketch(w, p)
        lens.append(len(p) - 1)
    assert np.mean(lens) > d[w.start]
    p = epsilon_greedy_path(w, w.start, eps=1.0, seed=0, max_steps=5)
    validate_sketch(w, p)
    with pytest.raises(InputError):
        epsilon_greedy_path(w, w.start, eps=2, seed=0)
