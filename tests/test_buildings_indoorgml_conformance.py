"""IndoorGML conformance, construct by construct, from the documented structure of the standard.

``tests/data/indoorgml/navi_jaxb.gml`` is IndoorGML 1.0 core + navigation in the form JAXB-based
converters write (prefixes ``ns2`` gml, ``ns3`` xlink, ``ns4`` core, ``ns5`` navigation): an
``AnchorSpace`` with no label text (the passage to the outside: the goal), ``TransitionSpace``
corridors without texts, ``GeneralSpace`` rooms labelled only by CityGML room ``class`` codes
(1010 administration, 1000 habitation, 1160 traffic), a ``ConnectionSpace`` door state, a
``NonNavigableSpace`` shaft, ``ConnectionBoundary`` and ``CellSpaceBoundary`` boundaries
(``partialboundedBy``, a transition's ``duality``), a state whose duality is given only on its
cell's side, ``State/connects`` to its transitions, ``weight``, a bare ``xlink:href`` without
``#``, one ``SpaceLayer`` per storey and an ``InterLayerConnection`` (``interConnects``,
``ConnectedLayers``) joining the stair core's two states.

``tests/data/indoorgml/l_corridor.gml`` is IndoorGML 1.0 with an L-shaped corridor (a 3-D solid:
its floor face is its plan) and rooms in its notch, the spaces separated by 0.2 m walls as IFC
spaces are.

``tests/data/indoorgml/indoorgml2.gml`` has IndoorGML 2.0's structure: the 2.0 namespace as the
default one, ``ThematicLayer`` with ``PrimalSpaceLayer`` (``CellSpace``, ``CellBoundary``) and
``DualSpaceLayer`` (``Node``, ``Edge``), a second, virtual (WiFi) thematic layer whose nodes have no
cells, and an ``InterLayerConnection`` with ``connectedNodes``/``connectedLayers``.
"""
import re
import warnings
from pathlib import Path

import pytest

from relnav.buildings import BuildingImportWarning
from relnav.buildings.indoorgml import (CITYGML_ROOM_CLASS, LabelMatcher, import_indoorgml, label_mapping,
                                        parse_indoorgml)
from relnav.errors import InputError
from relnav.navigation import LabelPreferencePolicy, navigate

# the report of the room class codes' labels is asserted where it matters; elsewhere it is expected
pytestmark = pytest.mark.filterwarnings("ignore:.*states labelled by a CityGML Room class code")

DATA = Path(__file__).parent / "data" / "indoorgml"
JAXB = DATA / "navi_jaxb.gml"
V2 = DATA / "indoorgml2.gml"


#: the warning every import of a file labelled by CityGML room class codes gives
ROOM_CODES = "states labelled by a CityGML Room class code"


def _clean(path, **kw):
    """Import with no warning but the room class codes' one."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        warnings.filterwarnings("ignore", message=f".*{ROOM_CODES}")
        return import_indoorgml(path, **kw)


def test_navi_classes_as_converters_write_them():
    w = _clean(JAXB)
    with pytest.warns(BuildingImportWarning, match=rf"{ROOM_CODES} .*: 3: S_R1 class=1010 -> ro; "
                                                  r"S_R2 class=1160 -> hPass; S_R3 class=1000 -> ro"):
        import_indoorgml(JAXB)
    assert w.name == "navi_jaxb"
    assert w.labels == {
        "S_A0": "main",        # AnchorSpace, no text: the passage to the outside is the goal
        "S_C0": "hPass", "S_C1": "hPass",      # TransitionSpace, no text
        "S_R1": "ro",          # GeneralSpace class 1010 (administration)
        "S_R2": "hPass",       # class 1160 (traffic), duality only on the cell's side
        "S_R3": "ro",          # class 1000 (habitation)
        "S_ST0": "vPass",      # TransitionSpace function Stairs, on both storeys (S_ST1 is its upper state)
    }                          # the ConnectionSpace state S_D1 is a door; the shaft is not a place
    assert set(w.edges) == {("S_A0", "S_C0"), ("S_C0", "S_R1"), ("S_C0", "S_R2"), ("S_C0", "S_ST0"),
                            ("S_C1", "S_R3"), ("S_C1", "S_ST0")}
    # T5 names S_ST0 by a bare id; the InterLayerConnection joins the two storeys' stair states
    assert w.floors["S_R3"] == (1,) and w.floors["S_C0"] == (0,) and w.floors["S_ST0"] == (0, 1)
    assert w.rects["S_R2"] == (5.0, 7.0, 9.0, 11.0)
    assert import_indoorgml(JAXB, start="S_ST1", goal="C_ST1").start == "S_ST0"       # the upper state's ids
    assert import_indoorgml(JAXB, goal="S_ST1").labels["S_ST0"] == "main"
    res = navigate(w, LabelPreferencePolicy(), "S_R3", seed=0)
    assert res.reached and res.path == ["S_R3", "S_C1", "S_ST0", "S_C0", "S_A0"]


def test_every_citygml_room_class_code_is_known():
    m = LabelMatcher(label_mapping(None))
    for code, name in CITYGML_ROOM_CLASS.items():
        assert m.match([], "GeneralSpace", [("class", code)], use_kind=False) == \
            ("hPass" if name == "traffic" else "ro"), code
    # an unknown code is reported with the state, and the cell kind labels it
    text = JAXB.read_text().replace("<ns5:class>1010</ns5:class>", "<ns5:class>4711</ns5:class>")
    with pytest.warns(BuildingImportWarning, match=r"unknown class/function/usage codes.*S_R1 class=4711"):
        w = parse_indoorgml(text, source="x.gml")
    assert w.labels["S_R1"] == "ro"


# gml:CodeType (GML basicTypes.xsd): a text with an optional codeSpace naming its dictionary.
# The CityGML room class table is for codes of its own list, or of none named.
SIG3D = "http://www.sig3d.org/codelists/standard/building/2.0/Room_class.xml"


@pytest.mark.parametrize("space,label", [
    (SIG3D, "hPass"),                                                  # the room class list: 1160 traffic
    ("http://www.sig3d.org/codelists/citygml/1.0/building/RoomClassType.xml", "hPass"),   # CityGML 1.0's
    ("urn:example:omniclass:table13", None),                           # another list: unknown, reported
    ("", "hPass"),                                                     # an empty codeSpace names none
])
def test_code_space_decides_whether_the_room_class_table_applies(space, label):
    text = JAXB.read_text().replace("<ns5:class>1160</ns5:class>",
                                    f'<ns5:class codeSpace="{space}">1160</ns5:class>')
    with pytest.warns(BuildingImportWarning) as rec:
        w = parse_indoorgml(text, source="x.gml")
    msgs = "\n".join(str(r.message) for r in rec)
    if label is None:
        assert w.labels["S_R2"] == "ro"                    # the GeneralSpace kind
        assert f"unknown class/function/usage codes" in msgs and \
            f"S_R2 class=1160 (codeSpace {space}) (line " in msgs
        assert "S_R2 class=1160 -> hPass" not in msgs
    else:
        assert w.labels["S_R2"] == label and "S_R2 class=1160 -> hPass" in msgs
    # a code mapped with labels= is used whatever its code space, and is not reported
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        w2 = parse_indoorgml(text, {"class 1160": "vPass", "generalspace class 1010": "ro",
                                    "generalspace class 1000": "ro"})
    assert w2.labels["S_R2"] == "vPass"


def test_labels_override_the_built_in_room_class_codes_in_either_key_form():
    m = LabelMatcher(label_mapping({"class 1000": "hPass"}))
    assert m.code_label([("class", "1000")], "GeneralSpace") == ("hPass", "class 1000")
    assert LabelMatcher(label_mapping(None)).code_label([("class", "1000", "urn:other")]) is None
    assert LabelMatcher(label_mapping(None)).code_label([("class", "1000", SIG3D)]) == \
        ("ro", "generalspace class 1000")


def test_other_namespace_uris_and_prefixes():
    text = JAXB.read_text()
    for core, navi in [("http://www.opengis.net/indoorgml/1.0/core", "http://www.opengis.net/indoorgml/1.0/navigation"),
                       ("http://www.opengis.net/indoorgml/1.1/core", "http://www.opengis.net/indoorgml/1.1/navigation")]:
        t = text.replace("http://www.opengis.net/indoorgml/1.0/core", core).replace(
            "http://www.opengis.net/indoorgml/1.0/navigation", navi)
        t = t.replace("ns4:", "core:").replace("xmlns:ns4=", "xmlns:core=").replace("ns5:", "navi:").replace(
            "xmlns:ns5=", "xmlns:navi=")
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            warnings.filterwarnings("ignore", message=f".*{ROOM_CODES}")
            w = parse_indoorgml(t)
        assert w.labels == _clean(JAXB).labels


def test_indoorgml_2_thematic_layers_nodes_and_edges():
    with pytest.warns(BuildingImportWarning, match=r"several space layers .*using DL_topo, ignoring \['DL_wifi'\]"):
        w = import_indoorgml(V2)
    assert w.name == "indoorgml2"
    assert w.labels == {"N_entr": "main", "N_corr": "hPass", "N_off": "ro", "N_st0": "vPass",
                        "N_corr1": "hPass", "N_lab": "ro"}      # N_st1: the stairs' upper node
    assert set(w.edges) == {("N_corr", "N_entr"), ("N_corr", "N_off"), ("N_corr", "N_st0"),
                            ("N_corr1", "N_st0"), ("N_corr1", "N_lab")}
    assert w.floors["N_lab"] == (1,) and w.rects["N_off"] == (0.0, 7.0, 5.0, 11.0)
    # layer= may name the ThematicLayer (its dual layer is read) or the DualSpaceLayer
    assert _clean(V2, layer="TL_topo").labels == w.labels
    assert _clean(V2, layer="DL_topo").labels == w.labels
    with pytest.raises(InputError, match="no SpaceLayer with gml:id 'TL_none'"):
        import_indoorgml(V2, layer="TL_none")


def test_l_shaped_cell_is_split_and_walls_are_closed():
    from relnav.buildings import geometry_problems

    with pytest.warns(BuildingImportWarning, match=r"cell split into rectangles .*: 1: S_corr -> S_corr, S_corr_2"):
        w = import_indoorgml(DATA / "l_corridor.gml")
    assert w.labels["S_corr"] == w.labels["S_corr_2"] == "hPass"
    assert w.rects["S_corr"] == (-0.2, 0.0, 20.0, 3.0) and w.rects["S_corr_2"] == (-0.2, 3.0, 3.0, 12.0)
    # the rooms' edges 0.2 m from the corridor's (a wall) are snapped onto them
    assert w.rects["S_r1"] == (3.0, 3.0, 10.0, 8.0) and w.rects["S_r3"][2] == -0.2
    # each transition goes to the piece it shares the longest wall with; the door state S_d1 is a door
    assert set(w.edges) == {("S_corr", "S_corr_2"), ("S_corr", "S_entr"), ("S_corr", "S_r1"),
                            ("S_corr", "S_r2"), ("S_corr_2", "S_r3")}
    assert "S_corr" not in w.coords                     # its state's point lies in the arm: no pos/3
    assert geometry_problems(w, overlaps=True) == []
    # without the split, the corridor's bounding box covers the rooms in its notch
    from relnav.buildings.geometry import overlap
    assert overlap((-0.2, 0.0, 20.0, 12.0), w.rects["S_r1"])


def test_a_real_citygml_file_is_named_as_such(tmp_path, capsys):
    """``citygml_lod0.gml``: an excerpt of a CityGML 2.0 file nobody here wrote (see its header)."""
    from relnav.cli import main

    with pytest.raises(InputError, match=r"citygml_lod0.gml: a CityGML file \(CityModel, 0 Room elements\), "
                                         r"not IndoorGML: .*State and Transition, or Node and Edge"):
        import_indoorgml(DATA / "citygml_lod0.gml")
    assert main(["import", "indoorgml", str(DATA / "citygml_lod0.gml"), "--out", str(tmp_path / "x.pl")]) != 0
    assert "a CityGML file" in capsys.readouterr().err and not (tmp_path / "x.pl").exists()


def test_gml_topology_nodes_are_not_states():
    """``gml:Node``/``gml:Edge`` (GML topology) are not IndoorGML 2.0's Node/Edge."""
    text = V2.read_text().replace("</IndoorFeatures>", '<gml:Node gml:id="G1"/><gml:Edge gml:id="G2"/></IndoorFeatures>')
    with pytest.warns(BuildingImportWarning):
        w = parse_indoorgml(text)
    assert "G1" not in w.labels


def test_broken_references_name_file_and_id():
    text = JAXB.read_text().replace('<ns4:connects ns3:href="#S_R1"/>', '<ns4:connects ns3:href="#S_R9"/>')
    with pytest.warns(BuildingImportWarning) as rec:
        w = parse_indoorgml(text, source="b.gml")
    msgs = "\n".join(str(r.message) for r in rec)
    assert "b.gml: transition repaired from its geometry: 1: T3 (line " in msgs
    assert "references missing state(s) ['S_R9'] -> S_D1-S_R1" in msgs
    assert ("S_C0", "S_R1") in w.edges


@pytest.mark.parametrize("name,start", [("navi_jaxb", "S_R3"), ("indoorgml2", "N_lab"),
                                        ("converter", "ST_F1_201"), ("clean", "S_r3"), ("l_corridor", "S_r3")])
def test_import_then_navigate_and_drive(tmp_path, capsys, name, start):
    """Multi-storey files, a stair cell per storey: the import is one that relnav drive runs."""
    from relnav.cli import main

    out = tmp_path / f"{name}.pl"
    assert main(["import", "indoorgml", str(DATA / f"{name}.gml"), "--out", str(out)]) == 0
    assert main(["navigate", str(out), "--policy", "builtin:label-preference", "--start", start]) == 0
    assert "reached the goal" in capsys.readouterr().out
    assert main(["drive", str(out), "--policy", "builtin:label-preference", "--start", start,
                 "--backend", "kinematic"]) == 0
    assert "reached the goal" in capsys.readouterr().out


def _recoded(text: str, how) -> str:
    """``text`` with every ``<gml:posList srsDimension="D">`` replaced by ``how(D, numbers)``."""
    return re.sub(r'<gml:posList srsDimension="(\d)">([^<]*)</gml:posList>',
                  lambda m: how(int(m.group(1)), m.group(2).split()), text)


@pytest.mark.parametrize("how", [
    # one gml:pos per point (GML 3.2: LinearRing = pos+ | posList)
    lambda d, v: "".join(f"<gml:pos>{' '.join(v[i:i + d])}</gml:pos>" for i in range(0, len(v), d)),
    # gml:pointProperty around a gml:Point
    lambda d, v: "".join(f"<gml:pointProperty><gml:Point><gml:pos>{' '.join(v[i:i + d])}</gml:pos>"
                         "</gml:Point></gml:pointProperty>" for i in range(0, len(v), d)),
    # the deprecated gml:coordinates, with its defaults (cs ",", ts " ") and with its attributes
    lambda d, v: "<gml:coordinates>" + " ".join(",".join(v[i:i + d]) for i in range(0, len(v), d))
                 + "</gml:coordinates>",
    lambda d, v: '<gml:coordinates decimal="," cs=";" ts="|">'
                 + "|".join(";".join(x.replace(".", ",") for x in v[i:i + d]) for i in range(0, len(v), d))
                 + "</gml:coordinates>",
    # both separators blanks: a point a line (cs=" " ts="&#10;"), or tab within, blank between
    lambda d, v: '<gml:coordinates cs=" " ts="&#10;">\n'
                 + "\n".join("  " + " ".join(v[i:i + d]) for i in range(0, len(v), d)) + "\n</gml:coordinates>",
    lambda d, v: '<gml:coordinates cs="&#9;" ts=" ">'
                 + " ".join("\t".join(v[i:i + d]) for i in range(0, len(v), d)) + "</gml:coordinates>",
    # posList without srsDimension (it may be on an enclosing geometry, or come from the CRS)
    lambda d, v: f"<gml:posList>{' '.join(v)}</gml:posList>",
], ids=["pos", "pointProperty", "coordinates", "coordinates-cs-ts-decimal", "coordinates-cs-blank-ts-newline",
        "coordinates-cs-tab-ts-blank", "posList-no-dimension"])
def test_gml_point_encodings_give_the_same_plan(how):
    text = (DATA / "clean.gml").read_text()
    a = import_indoorgml(DATA / "clean.gml")
    b = parse_indoorgml(_recoded(text, how))
    assert (b.rects, b.edges, b.floors, b.coords) == (a.rects, a.edges, a.floors, a.coords)


def test_srs_dimension_on_an_enclosing_geometry():
    """A 2-D ring of 9 points (18 numbers, also a multiple of 3) read in the dimension that the
    enclosing ``gml:Polygon`` declares, or when nothing declares one, the one that closes it."""
    u = [(0, 0), (9, 0), (9, 6), (6, 6), (6, 3), (3, 3), (3, 6), (0, 6), (0, 0)]    # a U-shaped room
    nums = " ".join(f"{x} {y}" for x, y in u)
    text = (DATA / "clean.gml").read_text()
    ring = re.search(r'<gml:Polygon gml:id="G_C_r1">.*?</gml:Polygon>', text).group(0)
    for poly in (f'<gml:Polygon gml:id="G_C_r1" srsDimension="2"><gml:exterior><gml:LinearRing>'
                 f'<gml:posList>{nums}</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon>',
                 f'<gml:Polygon gml:id="G_C_r1"><gml:exterior><gml:LinearRing>'
                 f'<gml:posList>{nums}</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon>'):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", BuildingImportWarning)
            w = parse_indoorgml(text.replace(ring, poly))
        pieces = sorted(w.rects[p] for p in w.labels if p.startswith("S_r1"))
        assert min(r[0] for r in pieces) == 0.0 and max(r[2] for r in pieces) == 9.0
        assert max(r[3] for r in pieces) == 6.0 and len(pieces) == 3     # the U: a base and two arms


# CityGML 2.0's RoomType (building.xsd) has any number of function and usage values, each a
# gml:CodeType; files converted from CityGML rooms carry them all on the cell, in schema order
# (class, function, usage).  Every value is read; the first one a label names decides.
ROOM_FUNCTION = "http://www.sig3d.org/codelists/standard/building/2.0/Room_function.xml"


def test_every_function_and_usage_value_of_a_cell_is_read():
    funcs = "".join(f'<ns5:function codeSpace="{ROOM_FUNCTION}">{c}</ns5:function>' for c in ("1000", "1020"))
    text = JAXB.read_text().replace("<ns5:class>1010</ns5:class>", f"<ns5:class>1010</ns5:class>{funcs}", 1)
    # the second function code is the one the mapping names
    with pytest.warns(BuildingImportWarning, match="S_R1: main .function=1020., not ro .class=1010."):
        w = parse_indoorgml(text, {"function 1020": "main"}, source="x.gml")
    assert w.labels["S_R1"] == "main"
    # texts: the first usage names nothing, the second does
    usages = "<ns5:usage>Lager</ns5:usage><ns5:usage>Lobby</ns5:usage>"
    text = JAXB.read_text().replace("<ns5:class>1000</ns5:class>", f"<ns5:class>1000</ns5:class>{usages}", 1)
    with pytest.warns(BuildingImportWarning, match=r"S_R3: main \(usage=Lobby\), not ro \(class=1000\)"):
        assert parse_indoorgml(text, source="x.gml").labels["S_R3"] == "main"


def test_values_naming_different_labels_are_reported_and_the_first_decides():
    usages = "<ns5:usage>Office</ns5:usage><ns5:usage>Corridor</ns5:usage>"
    text = JAXB.read_text().replace("<ns5:class>1000</ns5:class>", f"<ns5:class>1000</ns5:class>{usages}", 1)
    with pytest.warns(BuildingImportWarning) as rec:
        w = parse_indoorgml(text, source="x.gml")
    assert w.labels["S_R3"] == "ro"
    msgs = "\n".join(str(r.message) for r in rec)
    assert ("class/function/usage values naming different labels (the first by priority is used: usage, "
            "function, class; texts before codes): 1: S_R3: ro (usage=Office, class=1000), "
            "not hPass (usage=Corridor) (line ") in msgs


@pytest.mark.parametrize("name, later", [("priority_usage_function.gml", "function=Corridor"),
                                         ("priority_two_usages.gml", "usage=Corridor")])
def test_value_order_decides_before_exact_over_contained(name, later):
    """Value order first: a first usage that contains a label word ("Office space") decides
    before a later value that is an exact match ("Corridor"), as the docs say."""
    with pytest.warns(BuildingImportWarning) as rec:
        w = import_indoorgml(DATA / name)
    assert w.labels == {"S_a": "ro", "S_b": "main"}
    msgs = "\n".join(str(r.message) for r in rec)
    assert f"S_a: ro (usage=Office space), not hPass ({later})" in msgs


def test_within_one_value_an_exact_match_beats_a_contained_word():
    m = LabelMatcher(label_mapping({"office corridor": "hPass"}))
    assert m.match(["Office corridor"]) == "hPass"          # exact, though it contains "office"
    assert m.match(["big office corridor"]) == "hPass"      # the longest key contained
    assert m.match(["Nothing", "Office space", "Corridor"]) == "ro"
