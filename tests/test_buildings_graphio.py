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


# Files as real writers produce them (networkx written here; rustworkx and igraph files in
# tests/data/graphml/, saved by those libraries).
from relnav.buildings.graphml import read_graphml  # noqa: E402

DATA = Path(__file__).parent / "data" / "graphml"


def _hotel() -> nx.Graph:
    g = nx.Graph(name="hotel", start="r1", goal_label="main")
    g.add_node("r1", label="ro", floor=0, x=0, y=1.5, name="Room 1")
    g.add_node("c", label="hPass", floor=0.0, x=2.0, y=1, name="Corridor")     # int and float values
    g.add_node("m", label="main", floor=1, x=5.25, y=-1.0, name="Hall")
    g.add_edges_from([("r1", "c"), ("c", "m")])
    return g


def _written(tmp_path, g, **kw) -> Path:
    f = tmp_path / "nx.graphml"
    nx.write_graphml(g, f, **kw)
    return f


def test_networkx_named_key_ids_repeat_an_id_per_kind_and_per_type(tmp_path):
    """networkx, named_key_ids=True: <key id="name"> for the graph and for nodes; a node
    attribute of int and float values declared twice, id "floor" (long, then double)."""
    f = _written(tmp_path, _hotel(), named_key_ids=True, infer_numeric_types=False)
    text = f.read_text()
    assert text.count('<key id="name"') == 2 and text.count('<key id="floor"') == 2
    assert 'attr.type="long"' in text and 'attr.type="double"' in text
    w = import_graphml(f)
    assert w.name == "hotel" and w.start == "r1"
    assert w.labels == {"r1": "ro", "c": "hPass", "m": "main"}
    assert w.floors == {"r1": (0,), "c": (0,), "m": (1,)}
    assert w.coords == {"r1": (0.0, 1.5), "c": (2.0, 1.0), "m": (5.25, -1.0)}
    g = read_graphml(f)
    assert g.nodes["c"]["name"] == "Corridor" and g.graph["name"] == "hotel"
    assert g.nodes["r1"]["floor"] == 0.0 and isinstance(g.nodes["r1"]["floor"], float)   # the wider type


def test_numpy_and_python_numbers_repeat_a_named_key_per_type(tmp_path):
    """networkx declares one key per type of an attribute's values (numpy floats: float,
    numpy int64: int, Python int: long), all with the attribute's name as id."""
    np = pytest.importorskip("numpy")
    g = nx.Graph()
    g.add_node("a", label="ro", x=np.float64(1.5), y=np.float32(2.25), floor=np.int64(1))
    g.add_node("b", label="main", x=3, y=-1, floor=0)
    g.add_edge("a", "b")
    f = _written(tmp_path, g, named_key_ids=True, infer_numeric_types=False)
    text = f.read_text()
    for a, types in (("x", ("long", "float")), ("y", ("long", "float")), ("floor", ("long", "int"))):
        assert text.count(f'<key id="{a}"') == 2
        assert all(f'attr.name="{a}" attr.type="{t}"' in text for t in types)
    w = import_graphml(f)
    assert w.coords == {"a": (1.5, 2.25), "b": (3.0, -1.0)} and w.floors == {"a": (1,), "b": (0,)}


def test_rustworkx_reuses_an_id_for_a_node_key_and_an_edge_key():
    """rustworkx.write_graphml: d1 is the node key label and the edge key w."""
    f = DATA / "rustworkx_reused_id.graphml"
    w = import_graphml(f)
    assert w.labels == {"r1": "ro", "n0": "hPass", "n1": "main"}
    assert w.edges == (("n0", "n1"), ("n0", "r1"))
    g = read_graphml(f)
    assert g.edges["r1", "n0"] == {"w": "1"} and g.nodes["r1"]["label"] == "ro"


_KEYS = """<?xml version="1.0" encoding="UTF-8"?>
<graphml xmlns="http://graphml.graphdrawing.org/xmlns">
{keys}
<graph edgedefault="undirected">
<node id="a"><data key="l">ro</data>{data}</node>
<node id="b"><data key="l">main</data></node>
<edge source="a" target="b"/>
</graph>
</graphml>
"""


def _keys_file(tmp_path, keys, data=""):
    f = tmp_path / "k.graphml"
    f.write_text(_KEYS.format(keys='<key id="l" for="node" attr.name="label" attr.type="string"/>\n' + keys,
                              data=data))
    return f


def test_one_id_for_one_kind_with_two_names_is_an_error_naming_both_lines(tmp_path):
    f = _keys_file(tmp_path, '<key id="k" for="node" attr.name="floor" attr.type="int"/>\n'
                             '<key id="k" for="node" attr.name="level" attr.type="int"/>')
    with pytest.raises(InputError, match="key 'k' for 'node' is declared twice with different attr.name: "
                                         "'floor' at line 4, 'level' at line 5") as ei:
        import_graphml(f)
    assert ei.value.line == 5


def test_attr_type_integer_is_int_and_unknown_types_are_strings_on_unused_keys(tmp_path):
    f = _keys_file(tmp_path, '<key id="f" for="node" attr.name="floor" attr.type="integer"/>\n'
                             '<key id="g" for="node" attr.name="nodegraphics2" attr.type="yfiles"/>',
                   '<data key="f">2</data><data key="g">drawn</data>')
    with pytest.warns(BuildingImportWarning, match=r"attr.type outside GraphML read as strings: 1: "
                                                   r"'g' attr.type='yfiles' \(line 5\)"):
        w = import_graphml(f)
    assert w.floors == {"a": (2,)}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", BuildingImportWarning)
        g = read_graphml(f)
    assert g.nodes["a"]["floor"] == 2 and g.nodes["a"]["nodegraphics2"] == "drawn"
    f = _keys_file(tmp_path, '<key id="f" for="node" attr.name="floor" attr.type="yfiles"/>')
    with pytest.raises(InputError, match="key 'f': attr.type='yfiles' is not a GraphML type .* and relnav "
                                         "reads its attribute 'floor'") as ei:
        import_graphml(f)
    assert ei.value.line == 4


_NAMES = (st.sampled_from(["node_for_adding", "u_of_edge", "v_of_edge", "key", "attr", "self", "n", "u", "v"])
          | st.text(st.characters(categories=["L", "N"], max_codepoint=0x24F) | st.sampled_from("_-."),
                    min_size=1, max_size=10))


@settings(max_examples=40, deadline=None)
@given(node_attrs=st.dictionaries(_NAMES.filter(lambda n: n not in ("x", "y")), st.text(st.characters(
           categories=["L", "N"]), min_size=1, max_size=5), max_size=4),
       edge_attrs=st.dictionaries(_NAMES, st.integers(-10, 10), max_size=4))
def test_attribute_names_are_data(node_attrs, edge_attrs):
    """Any attribute name networkx writes is read back as an attribute, including the names
    of networkx's own parameters (add_node(node_for_adding, **attr), add_edge(u_of_edge, ...))."""
    import tempfile

    g = nx.Graph()
    g.add_node("a")
    g.nodes["a"].update(node_attrs)
    g.add_node("b")
    g.add_edge("a", "b")
    g.edges["a", "b"].update(edge_attrs)
    with tempfile.TemporaryDirectory() as d:
        f = Path(d) / "n.graphml"
        nx.write_graphml(g, f)
        back = read_graphml(f)
    assert back.nodes["a"] == node_attrs and back.edges["a", "b"] == edge_attrs


def test_node_data_for_an_edge_key_is_kept_with_a_warning_as_networkx_reads_it(tmp_path):
    """Not valid GraphML (the key is for edges), but networkx reads it as the node's."""
    f = _keys_file(tmp_path, '<key id="w" for="edge" attr.name="floor" attr.type="int"/>',
                   '<data key="w">3</data>')
    assert nx.read_graphml(f).nodes["a"]["floor"] == 3
    with pytest.warns(BuildingImportWarning, match=r"<data> for a key declared for another kind of element "
                                                   r"kept: 1: node 'a' key 'w' \(for='edge', line 6\)"):
        w = import_graphml(f)
    assert w.floors == {"a": (3,)}


def test_half_a_position_from_igraph_is_worded_for_any_writer():
    """igraph leaves a NaN coordinate out: node n1 (c) has y and no x."""
    with pytest.raises(InputError, match=r"node 'n1' has a y attribute but no x \(give both, or pos") as ei:
        import_graphml(DATA / "igraph_nan.graphml")
    assert ei.value.line == 29 and "yEd" not in str(ei.value)


@pytest.mark.parametrize("attrs, message", [({"start": "nowhere"}, "start='nowhere' is not a node"),
                                            ({"goal_label": "kitchen"}, "goal_label='kitchen' is not one of")])
def test_graph_attribute_errors_name_the_graph_line(tmp_path, attrs, message):
    g = _hotel()
    g.graph.update(attrs)
    f = _written(tmp_path, g)
    line = next(i for i, t in enumerate(f.read_text().splitlines(), 1) if t.lstrip().startswith("<graph "))
    with pytest.raises(InputError, match=f"graph attribute {message}") as ei:
        import_graphml(f)
    assert ei.value.line == line


def test_directed_edges_in_an_undirected_graph_are_used_both_ways_with_a_warning(tmp_path):
    f = _keys_file(tmp_path, "")
    f.write_text(f.read_text().replace('<edge source="a" target="b"/>',
                                       '<edge source="a" target="b" directed="true"/>'))
    with pytest.warns(BuildingImportWarning, match=r"one-way edges used both ways: 1: a->b \(line 8\)"):
        w = import_graphml(f)
    assert w.edges == (("a", "b"),)
