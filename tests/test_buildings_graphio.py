"""Graph-file import: networkx node-link JSON and GraphML (relnav.buildings.graphio)."""
import json
import warnings
from pathlib import Path

import networkx as nx
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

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


# yEd (tests/data/graphml/yed_*.graphml are written as yEd 3.x saves a file): the visible node
# text and box are data of yEd's own key (yfiles.type="nodegraphics"), the properties a user
# declares in yEd's properties manager are GraphML attributes (attr.name, <default>).
YED = Path(__file__).parent / "data" / "graphml"


def _yed(path_or_text, tmp_path=None):
    path = path_or_text
    if tmp_path is not None:
        path = tmp_path / "y.graphml"
        path.write_text(path_or_text)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", BuildingImportWarning)      # yEd's edges are directed
        return import_graphml(path)


def test_a_yed_node_label_does_not_override_the_label_attribute():
    """GraphML primer: a node's value is its own <data> for the key, else the key's <default>.
    A yEd y:NodeLabel is <data> of the nodegraphics key, not of the label key."""
    w = _yed(YED / "yed_properties.graphml")
    # "Office 0.01" / "Office 0.02" drawn, no data for label: the default ro
    # "Corridor", "Entrance hall", "Stairs" drawn, data for label: hPass, main, vPass
    assert w.labels == {"n0": "ro", "n1": "ro", "n2": "hPass", "n3": "main", "n4": "vPass"}
    assert w.floors == {"n0": (0,), "n1": (0,), "n2": (0,), "n3": (0,), "n4": (1,)}
    # no x/y attributes: the centres of yEd's boxes, y up (yEd's y axis points down)
    assert w.coords == {"n0": (30.0, -20.0), "n1": (100.0, -20.0), "n2": (65.0, -65.0),
                        "n3": (65.0, -110.0), "n4": (155.0, -65.0)}
    assert sorted(w.edges) == [("n0", "n2"), ("n1", "n2"), ("n2", "n3"), ("n2", "n4")]


def test_yed_drawings_without_a_label_attribute_use_the_visible_text():
    w = _yed(YED / "yed_drawing.graphml")
    assert w.labels == {"n0": "ro", "n1": "hPass", "n2": "main"} and w.goals() == ["n2"]


def test_x_and_y_attributes_override_yed_geometry(tmp_path):
    text = (YED / "yed_properties.graphml").read_text()
    text = text.replace('  <key for="port" id="d2"',
                        '  <key attr.name="x" attr.type="double" for="node" id="dx"/>\n'
                        '  <key attr.name="y" attr.type="double" for="node" id="dy"/>\n  <key for="port" id="d2"', 1)
    text = text.replace('    <node id="n0">\n', '    <node id="n0">\n      <data key="dx">1.5</data>\n'
                                                 '      <data key="dy">2.5</data>\n', 1)
    w = _yed(text, tmp_path)
    assert w.coords["n0"] == (1.5, 2.5) and w.coords["n1"] == (100.0, -20.0)


def test_graphml_dtds_and_entities_are_refused(tmp_path):
    f = tmp_path / "e.graphml"
    f.write_text('<?xml version="1.0"?>\n<!DOCTYPE graphml [<!ENTITY r "ro">]>\n'
                 '<graphml xmlns="http://graphml.graphdrawing.org/xmlns"><graph edgedefault="undirected">'
                 '<key attr.name="label" attr.type="string" for="node" id="d0"/>'
                 '<node id="a"><data key="d0">&r;</data></node></graph></graphml>\n')
    with pytest.raises(InputError, match="DTDs and entity declarations are not accepted in GraphML") as ei:
        import_graphml(f)
    assert ei.value.path == str(f) and ei.value.line == 2


_LAB = st.sampled_from(["ro", "hPass", "vPass", "eExit", "main"])


@settings(max_examples=40, deadline=None)
@given(default=st.none() | _LAB,
       nodes=st.lists(st.tuples(st.none() | _LAB, st.none() | _LAB), min_size=1, max_size=6))
def test_label_precedence_data_then_default_then_the_drawn_text(default, nodes):
    """Each node: its <data> for the label key, else the key's <default>, else yEd's drawn text
    (else the import refuses the node, naming it)."""
    import tempfile

    dflt = "" if default is None else f"<default>{default}</default>"
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           '<graphml xmlns="http://graphml.graphdrawing.org/xmlns" xmlns:y="http://www.yworks.com/xml/graphml">',
           f'<key attr.name="label" attr.type="string" for="node" id="d0">{dflt}</key>',
           '<key for="node" id="d6" yfiles.type="nodegraphics"/>', '<graph edgedefault="undirected" id="G">']
    for i, (own, drawn) in enumerate(nodes):
        data = "" if own is None else f'<data key="d0">{own}</data>'
        if drawn is not None:
            data += (f'<data key="d6"><y:ShapeNode><y:Geometry height="30.0" width="30.0" x="{40 * i}.0" y="0.0"/>'
                     f'<y:NodeLabel>{drawn}<y:LabelModel><y:SmartNodeLabelModel distance="4.0"/></y:LabelModel>'
                     f'</y:NodeLabel></y:ShapeNode></data>')
        out.append(f'<node id="n{i}">{data}</node>')
    out += ["</graph>", "</graphml>"]
    expected = {f"n{i}": own or default or drawn for i, (own, drawn) in enumerate(nodes)}
    with tempfile.TemporaryDirectory() as d:
        f = Path(d) / "p.graphml"
        f.write_text("\n".join(out))
        if None in expected.values():
            with pytest.raises(InputError, match=r"node 'n\d' has no label \(give every node"):
                _yed(f)
        else:
            assert _yed(f).labels == expected
