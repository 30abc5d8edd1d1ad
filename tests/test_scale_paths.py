"""``relnav show`` and the optimal traces of ``relnav learn`` do linear work (issue 12, items 9 and 10).

No timing here (benchmarks live in bench/bench_learn.py and bench/bench_world.py): the tests
count the passes over the doors and the interpretations built.
"""
from __future__ import annotations

import contextlib
import io

from relnav import catalog
from relnav.cli import main


class CountingEdges(list):
    """A list of doors that counts the passes made over it."""

    passes = 0

    def __iter__(self):
        CountingEdges.passes += 1
        return super().__iter__()


def test_show_passes_over_the_doors_once_however_many_places(monkeypatch):
    n = 3000
    labels = {"hub": "hPass", "exit": "main", **{f"r{i}": "ro" for i in range(n - 2)}}
    edges = CountingEdges([["hub", p] for p in labels if p != "hub"])
    data = {"name": "star", "source": "star.pl", "labels": labels, "edges": edges, "floors": {},
            "start": None, "goal_label": "main"}
    monkeypatch.setattr(catalog, "world_data", lambda spec: data)
    CountingEdges.passes = 0
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main(["show", "star"]) == 0
    assert CountingEdges.passes <= 2                       # was one pass per place
    lines = out.getvalue().splitlines()
    assert any(ln.split()[:3] == ["r7", "ro", "->"] and ln.split()[3] == "hub" for ln in lines)
    assert catalog.neighbour_map(data)["hub"] == sorted(p for p in labels if p != "hub")


def test_optimal_traces_build_each_interpretation_once(monkeypatch):
    from relnav.loading import read_world
    from relnav.mdp import traces as tr
    from relnav.mdp.solve import solve_world

    w = read_world("hotel_h")
    sol = solve_world(w)
    calls = []
    real = tr.local_interpretation
    monkeypatch.setattr(tr, "local_interpretation", lambda world, p: calls.append(p) or real(world, p))
    got = tr.optimal_traces(w, sol, seed=3)
    steps = [st for t in got for st in t.steps]
    assert len(calls) == len({(st.place, st.action) for st in steps}) < len(steps)
    for st in steps:                                       # the same steps as building each anew
        assert st.facts == real(w, st.place)
