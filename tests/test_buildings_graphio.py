"""Graph-file import: networkx node-link JSON and GraphML (relnav.buildings.graphio)."""
import json

import networkx as nx
import pytest

from relnav.buildings import BuildingImportWarning
from relnav.buildings.generator import generate_building
from relnav.buildings.graphio import (import_graphml, import_node_link, to_node_link, world_from_nx,
                                      write_graphml, write_node_link)
from relnav.errors import InputError


def test_node_link_and_graphml_roundtrip(tmp_path):
    w = generate_building(40, floors=2, seed=3)
    nl = to_node_link(w)
    assert len(nl["links"]) == len(w.edges) and len(nl["nodes"]) == len(w.labels)
    write_node_link(w, tmp_path / "b.json")
    write_graphml(w, tmp_path / "b.graphml")
    for imp, f in ((import_node_link, "b.json"), (import_graphml, "b.graphml")):
        v = imp(tmp_path / f)
        assert v.labels == w.labels and v.edges == w.edges and v.floors == w.floors
        assert v.rects == w.rects and v.start == w.start and v.name == w.name


def test_node_link_messy(tmp_path):
    data = {"directed": True, "graph": {"name": "m"},
            "nodes": [{"id": 1, "label": "ro", "floor": "0"}, {"id": 2, "label": "main", "pos": [1, 2]},
                      {"id": 3, "label": "hPass", "floor": [0, 1]}],
            "edges": [{"source": 1, "target": 3}, {"source": 3, "target": 1}, {"source": 3, "target": 2},
                      {"source": 2, "target": 2}]}
    f = tmp_path / "m.json"
    f.write_text(json.dumps(data))
    with pytest.warns(BuildingImportWarning) as rec:
        w = import_node_link(f)
    msgs = " ".join(str(r.message) for r in rec)
    assert "one-way edges used both ways: 1: 3->2" in msgs and "self-loop dropped" in msgs
    assert w.labels == {"1": "ro", "2": "main", "3": "hPass"}
    assert w.edges == (("1", "3"), ("2", "3")) and w.floors["3"] == (0, 1) and w.coords["2"] == (1.0, 2.0)
    bad = dict(data, nodes=[{"id": 1, "label": "kitchen"}], edges=[])
    f.write_text(json.dumps(bad))
    with pytest.raises(InputError, match="label 'kitchen'"):
        import_node_link(f)
    f.write_text("{not json")
    with pytest.raises(InputError, match="not JSON") as ei:
        import_node_link(f)
    assert ei.value.line == 1
    f.write_text(json.dumps({"nodes": [{"id": 1, "label": "ro"}], "links": [{"source": 1, "target": 9}]}))
    with pytest.raises(InputError, match="unknown node 9"):
        import_node_link(f)


def test_world_from_nx_directly():
    g = nx.Graph(start="a")
    g.add_node("a", label="ro", x=0, y=1, rect="0,0,1,1")
    g.add_node("b", label="main")
    g.add_edge("a", "b")
    w = world_from_nx(g)
    assert w.start == "a" and w.rects["a"] == (0.0, 0.0, 1.0, 1.0) and w.coords["a"] == (0.0, 1.0)


def test_graph_import_goal(tmp_path):
    g = nx.Graph()
    g.add_node("a", label="ro")
    g.add_node("b", label="hPass")
    g.add_edge("a", "b")
    with pytest.warns(BuildingImportWarning, match="--goal"):
        world_from_nx(g)
    w = world_from_nx(g, goal="b")
    assert w.goals() == ["b"]
    f = tmp_path / "g.json"
    f.write_text(json.dumps({"nodes": [{"id": 1, "label": "ro"}, {"id": 2, "label": "hPass"}],
                             "links": [{"source": 1, "target": 2}]}))
    assert import_node_link(f, goal="2").goals() == ["2"]
    with pytest.raises(InputError, match="goal '9'"):
        import_node_link(f, goal="9")


def test_graphml_key_defaults_apply_to_nodes_without_data(tmp_path):
    """GraphML: a <key>'s <default> is the value of every element without <data> for it."""
    f = tmp_path / "d.graphml"
    f.write_text("""<?xml version="1.0" encoding="UTF-8"?>
<graphml xmlns="http://graphml.graphdrawing.org/xmlns">
  <key attr.name="label" attr.type="string" for="node" id="d0"><default>ro</default></key>
  <key attr.name="floor" attr.type="int" for="node" id="d1"><default>0</default></key>
  <key attr.name="weight" attr.type="double" for="edge" id="d2"><default>1.0</default></key>
  <graph edgedefault="undirected" id="G">
    <node id="r1"/>
    <node id="r2"/>
    <node id="c"><data key="d0">hPass</data></node>
    <node id="h"><data key="d0">main</data><data key="d1">1</data></node>
    <edge source="r1" target="c"/><edge source="r2" target="c"/><edge source="c" target="h"/>
  </graph>
</graphml>
""")
    w = import_graphml(f)
    assert w.labels == {"r1": "ro", "r2": "ro", "c": "hPass", "h": "main"}
    assert w.floors == {"r1": (0,), "r2": (0,), "c": (0,), "h": (1,)}
    assert w.name == "graph"                      # node_default/edge_default are not graph attributes
