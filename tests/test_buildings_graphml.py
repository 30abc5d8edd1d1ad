"""GraphML conformance of ``relnav import graph`` (relnav.buildings.graphml), construct by
construct from the GraphML primer and schema and yEd's GraphML extension."""
import subprocess
import sys
import textwrap
import warnings
from pathlib import Path

import pytest

from relnav.buildings import BuildingImportWarning
from relnav.buildings.graphio import import_graphml
from relnav.errors import InputError

DATA = Path(__file__).parent / "data" / "graphml"
HEAD = ('<?xml version="1.0" encoding="UTF-8"?>\n<graphml xmlns="http://graphml.graphdrawing.org/xmlns" '
        'xmlns:y="http://www.yworks.com/xml/graphml">\n')


def _file(tmp_path, body, name="g.graphml"):
    f = tmp_path / name
    f.write_text(HEAD + textwrap.dedent(body) + "</graphml>\n")
    return f


def _read(path):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", BuildingImportWarning)
        return import_graphml(path)


def test_the_cli_prints_foreign_warnings_once_and_ends():
    """A non-relnav warning raised during an import is shown once; showing it while the
    warnings are still recorded would record it again, without end."""
    code = ("import warnings, sys\n"
            "from relnav.buildings.cli import _report_warnings\n"
            "with _report_warnings():\n"
            "    warnings.warn('from a library', UserWarning)\n"
            "print('done')\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and r.stdout == "done\n"
    assert r.stderr.count("UserWarning: from a library") == 1
def test_a_key_without_attr_type_is_a_string_key(tmp_path):
    """GraphML schema: attr.type is optional, default string."""
    src = DATA / "key_without_type.graphml"
    out = tmp_path / "w.pl"
    r = subprocess.run([sys.executable, "-m", "relnav.cli", "import", "graph", str(src), "--out", str(out)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert "warning" not in r.stderr.lower()
    assert "ro(a)." in out.read_text() and "main(b)." in out.read_text()


@pytest.mark.parametrize("key", ['<key id="d0" for="all" attr.name="label" attr.type="string">',
                                 '<key id="d0" attr.name="label" attr.type="string">'])
def test_a_default_of_a_key_for_all_elements_holds_for_nodes(tmp_path, key):
    """GraphML schema: ``for`` defaults to ``all``; a key for all elements is one for nodes too."""
    f = _file(tmp_path, f"""\
        {key}<default>ro</default></key>
        <graph edgedefault="undirected">
          <node id="a"/>
          <node id="b"><data key="d0">main</data></node>
          <edge source="a" target="b"/>
        </graph>
        """)
    w = _read(f)
    assert w.labels == {"a": "ro", "b": "main"} and w.edges == (("a", "b"),)


def test_a_key_for_edges_gives_nodes_nothing(tmp_path):
    f = _file(tmp_path, """\
        <key id="d0" for="edge" attr.name="label" attr.type="string"><default>ro</default></key>
        <graph edgedefault="undirected">
          <node id="a"/>
        </graph>
        """)
    with pytest.raises(InputError, match="node 'a' has no label") as ei:
        _read(f)
    assert ei.value.line == 5                       # the <node> element's line


YED_BOX = ('<data key="g"><y:ShapeNode><y:Geometry height="40.0" width="60.0" x="{x}" y="0.0"/>'
           '<y:NodeLabel>Room</y:NodeLabel></y:ShapeNode></data>')


def _positions(tmp_path, *nodes):
    body = ['<key id="l" for="node" attr.name="label" attr.type="string"><default>ro</default></key>',
            '<key id="x" for="node" attr.name="x" attr.type="double"/>',
            '<key id="y" for="node" attr.name="y" attr.type="double"/>',
            '<key id="p" for="node" attr.name="pos" attr.type="string"/>',
            '<key id="g" for="node" yfiles.type="nodegraphics"/>', '<graph edgedefault="undirected">']
    for i, data in enumerate(nodes):
        own = "".join(f'<data key="{k}">{v}</data>' for k, v in data.items())
        body.append(f'<node id="n{i}">{own}{YED_BOX.format(x=70 * i)}</node>')
    return _file(tmp_path, "\n".join(body + ["</graph>", ""]))


def test_a_declared_position_beats_the_drawn_box(tmp_path):
    """yEd's box is the position only of a node with none of x, y, pos."""
    f = _positions(tmp_path, {"p": "3 4"}, {"x": "1.5", "y": "2.5"}, {}, {"l": "main", "p": "10,4"})
    assert _read(f).coords == {"n0": (3.0, 4.0), "n1": (1.5, 2.5), "n2": (170.0, -20.0), "n3": (10.0, 4.0)}


@pytest.mark.parametrize("own, missing", [({"x": "5"}, "an x attribute but no y"),
                                          ({"y": "5"}, "a y attribute but no x")])
def test_half_a_position_is_an_error_not_mixed_with_the_drawn_box(tmp_path, own, missing):
    f = _positions(tmp_path, {"l": "main"}, own)
    with pytest.raises(InputError, match=f"node 'n1' has {missing} \\(give both, or pos") as ei:
        _read(f)
    assert ei.value.line == 10
    # with pos, the node has a position of its own
    assert _read(_positions(tmp_path, {"l": "main"}, {**own, "p": "1,2"})).coords["n1"] == (1.0, 2.0)


def test_node_link_half_a_position_is_an_error(tmp_path):
    from relnav.buildings.graphio import import_node_link
    f = tmp_path / "g.json"
    f.write_text('{"nodes": [{"id": "a", "label": "main", "x": 1}], "links": []}')
    with pytest.raises(InputError, match="node 'a' has x but no y"):
        import_node_link(f)


def test_the_first_non_empty_yed_label_is_the_label(tmp_path):
    f = _file(tmp_path, """\
        <key id="g" for="node" yfiles.type="nodegraphics"/>
        <graph edgedefault="undirected">
          <node id="a"><data key="g"><y:ShapeNode><y:NodeLabel hasText="false"/><y:NodeLabel> </y:NodeLabel>
            <y:NodeLabel>main</y:NodeLabel><y:NodeLabel>ro</y:NodeLabel></y:ShapeNode></data></node>
        </graph>
        """)
    assert _read(f).labels == {"a": "main"}


def test_yed_group_and_folder_nodes_are_containers_not_places():
    """tests/data/graphml/yed_groups.graphml, as yEd 3.x writes groups: an open group
    (``yfiles.foldertype="group"``) and a closed one (``"folder"``), each a
    ``y:ProxyAutoBoundsNode`` with two ``y:GroupNode`` realizers and the members in a nested
    ``<graph id="n0:">``; edges within a group inside it, the others at the top; one edge drawn
    to the folder itself."""
    with pytest.warns(BuildingImportWarning) as rec:
        w = import_graphml(DATA / "yed_groups.graphml")
    assert w.labels == {"n0::n0": "ro", "n0::n1": "hPass", "n0::n2": "main", "n1::n0": "ro", "n2": "vPass"}
    assert w.floors == {"n0::n0": (0,), "n0::n1": (0,), "n0::n2": (0,), "n1::n0": (1,), "n2": (0,)}
    assert sorted(w.edges) == [("n0::n0", "n0::n1"), ("n0::n1", "n0::n2"), ("n0::n1", "n2"), ("n1::n0", "n2")]
    assert w.coords["n0::n0"] == (30.0, -20.0) and w.coords["n1::n0"] == (345.0, -20.0)
    msgs = "\n".join(str(r.message) for r in rec)
    assert "group nodes skipped (containers: the nodes inside them are the places): 2: n0 (line 20); n1 (line" in msgs
    assert "edges to group nodes dropped (a group is not a place): 1: n0::n2-n1 (line 179)" in msgs


def test_a_plain_graphml_nested_graph_makes_its_node_a_container(tmp_path):
    """GraphML primer 3.3: a node holding a <graph> is a hierarchy level, its nodes the places."""
    f = _file(tmp_path, """\
        <key id="d0" for="node" attr.name="label"/>
        <graph edgedefault="undirected">
          <node id="floor0">
            <graph edgedefault="undirected">
              <node id="a"><data key="d0">ro</data></node>
              <node id="b"><data key="d0">main</data></node>
              <edge source="a" target="b"/>
            </graph>
          </node>
        </graph>
        """)
    with pytest.warns(BuildingImportWarning, match="group nodes skipped .*: 1: floor0 \\(line 5\\)"):
        w = import_graphml(f)
    assert w.labels == {"a": "ro", "b": "main"} and w.edges == (("a", "b"),)


#: (body, line, message): each structure error names the element and its line
STRUCTURE = [
    ('<key id="d0" for="node" attr.name="label"/>\n<graph edgedefault="undirected">\n'
     '<node id="a"><data key="d0">ro</data></node>\n<node>\n<data key="d0">ro</data></node>\n</graph>\n',
     6, "a <node> without an id (GraphML requires one: edges name nodes by it)"),
    ('<key id="d0" for="node" attr.name="label"/>\n<graph edgedefault="undirected">\n'
     '<node id="a">\n<data>ro</data></node>\n</graph>\n',
     6, "node 'a': a <data> without a key attribute (GraphML requires one)"),
    ('<key for="node" attr.name="label"/>\n<graph edgedefault="undirected">\n</graph>\n',
     3, "a <key> without an id (GraphML requires one: <data key=...> names it)"),
    ('<key id="d1" for="node" attr.name="label"/>\n<graph edgedefault="undirected">\n'
     '<node id="a">\n<data key="d0">ro</data></node>\n</graph>\n',
     6, "node 'a': <data key='d0'> names no declared <key> (declared: d1)"),
    ('<key id="d0" for="node" attr.name="label"/>\n<graph edgedefault="undirected">\n'
     '<node id="a"><data key="d0">ro</data></node>\n<edge source="a" target="zz"/>\n</graph>\n',
     6, "edge a-zz names node 'zz', which the file does not declare (no <node id='zz'>)"),
    ('<key id="d0" for="node" attr.name="label"/>\n<graph edgedefault="undirected">\n'
     '<node id="a"><data key="d0">ro</data></node>\n<node id="a"/>\n</graph>\n',
     6, "node 'a' is declared twice (first at line 5)"),
    ('<key id="d0" for="node" attr.name="label"/>\n<key id="d1" for="node" attr.name="floor" attr.type="int"/>\n'
     '<graph edgedefault="undirected">\n<node id="a"><data key="d0">ro</data>\n<data key="d1">x</data></node>\n</graph>\n',
     7, "node 'a': 'floor' is 'x', not an integer (key 'd1' has attr.type int)"),
    ('<key id="d1" for="node" attr.name="floor" attr.type="int"><default>G</default></key>\n'
     '<graph edgedefault="undirected">\n</graph>\n',
     3, "the <default> of key 'd1' is 'G', not an integer (key 'd1' has attr.type int)"),
    ('<key id="d0" for="node" attr.name="label" attr.type="quaternion"/>\n<graph edgedefault="undirected">\n</graph>\n',
     3, "key 'd0': attr.type='quaternion' is not a GraphML type (string, int, long, float, double, boolean)"),
    ('<key id="d0" for="node" attr.name="label"/>\n<key id="d1" for="node" attr.name="label"/>\n'
     '<graph edgedefault="undirected">\n<node id="a"><data key="d1">main</data>\n<data key="d0">ro</data></node>\n</graph>\n',
     6, "node 'a' has several values for 'label': 'ro' (key 'd0'), 'main' (key 'd1')"),
    ('<key id="d0" for="node" attr.name="label"/>\n<graph edgedefault="undirected">\n'
     '<node id="a"><data key="d0">ro</data></node>\n</graph>\n<graph edgedefault="undirected">\n</graph>\n',
     7, "a second top-level <graph> (the first at line 4): relnav imports one building, one graph, per file"),
    ('<graph edgedefault="undirected">\n<node id="a"/>\n<hyperedge>\n<endpoint node="a"/></hyperedge>\n</graph>\n',
     5, "a <hyperedge>: relnav reads edges of two ends (<edge source=... target=...>)"),
    ('<graph edgedefault="undirected">\n<node id="a"/>\n<edge target="a"/>\n</graph>\n',
     5, "an <edge> without a source (GraphML requires both)"),
    ('<key id="d0" for="node" attr.name="label"/>\n<graph edgedefault="undirected">\n'
     '<node id="a"><data key="d0">ro</data></node>\n<node id="b">\n<data key="d0">kitchen</data></node>\n</graph>\n',
     6, "node 'b' has label 'kitchen', not one of"),
]


@pytest.mark.parametrize("body, line, message", STRUCTURE, ids=[m[:30] for _b, _l, m in STRUCTURE])
def test_structure_errors_name_the_element_and_its_line(tmp_path, body, line, message):
    f = _file(tmp_path, body)
    with pytest.raises(InputError) as ei:
        _read(f)
    assert ei.value.path == str(f) and ei.value.line == line
    assert str(ei.value).startswith(f"{f}:{line}: {message}")


def test_a_file_without_a_graph_says_so(tmp_path):
    f = _file(tmp_path, '<key id="d0" for="node" attr.name="label"/>\n')
    with pytest.raises(InputError, match="no <graph> in the file"):
        _read(f)


def test_types_and_whitespace_as_the_schema_defines_them(tmp_path):
    """int, long, float, double, boolean and string values; CDATA, comments and blanks
    around a label."""
    f = _file(tmp_path, """\
        <key id="l" for="node" attr.name="label"/>
        <key id="f" for="node" attr.name="floor" attr.type="long"/>
        <key id="x" for="node" attr.name="x" attr.type="float"/>
        <key id="y" for="node" attr.name="y" attr.type="double"/>
        <key id="s" for="graph" attr.name="start" attr.type="string"/>
        <key id="o" for="node" attr.name="open" attr.type="boolean"><default>TRUE</default></key>
        <graph edgedefault="undirected">
          <data key="s">b</data>
          <node id="a"><data key="l"> main </data><data key="f"> 2 </data><data key="x">1e1</data><data key="y">-0.5</data></node>
          <node id="b"><data key="l"><![CDATA[ro]]></data></node>
          <node id="c"><data key="l">r<!-- a comment -->o</data><data key="o">0</data></node>
        </graph>
        """)
    w = _read(f)
    assert w.labels == {"a": "main", "b": "ro", "c": "ro"} and w.start == "b"
    assert w.floors == {"a": (2,)} and w.coords == {"a": (10.0, -0.5)}
