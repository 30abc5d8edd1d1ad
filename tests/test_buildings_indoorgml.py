"""IndoorGML import (clean, broken, unrepairable files); graph files: test_buildings_graphio.py."""
import json
import re
import warnings
from pathlib import Path

import networkx as nx
import pytest

from relnav.buildings import BuildingImportWarning, RelnavWarning
from relnav.buildings.indoorgml import DEFAULT_LABELS, import_indoorgml, norm_text, parse_indoorgml
from relnav.errors import InputError
from relnav.navigation import LabelPreferencePolicy, navigate

# the report of the room class codes' labels is asserted where it matters; elsewhere it is expected
pytestmark = pytest.mark.filterwarnings("ignore:.*states labelled by a CityGML Room class code")

DATA = Path(__file__).parent / "data" / "indoorgml"


def test_clean_file_imports_without_warnings():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        w = import_indoorgml(DATA / "clean.gml")
    assert w.name == "clean"
    assert w.labels == {"S_corridor0": "hPass", "S_corridor1": "hPass", "S_exit": "eExit", "S_lobby": "main",
                        "S_r1": "ro", "S_r2": "ro", "S_r3": "ro", "S_r4": "ro", "S_stairs": "vPass"}
    # the door states d1, d2 became doors between the rooms and the corridor
    assert set(w.edges) == {("S_corridor0", "S_lobby"), ("S_corridor0", "S_r1"), ("S_corridor0", "S_r2"),
                            ("S_corridor0", "S_stairs"), ("S_corridor1", "S_exit"), ("S_corridor1", "S_r3"),
                            ("S_corridor1", "S_r4"), ("S_corridor1", "S_stairs")}
    assert w.floors["S_stairs"] == (0, 1) and w.floors["S_r3"] == (1,) and w.floors["S_lobby"] == (0,)
    assert w.coords["S_r1"] == (2.0, 9.0)
    assert w.rects["S_lobby"] == (0.0, 0.0, 10.0, 4.0)
    res = navigate(w, LabelPreferencePolicy(), "S_r3", seed=0)
    assert res.reached and res.steps == 4


def test_broken_file_is_repaired_with_warnings():
    with pytest.warns(BuildingImportWarning) as rec:
        w = import_indoorgml(DATA / "broken.gml")
    msgs = "\n".join(str(r.message) for r in rec)
    for expected in ["transition repaired from its geometry: 1: T_missing_geo",
                     "transition dropped (bad references, no usable geometry): 2: T_missing_nogeo",
                     "T_three (line",
                     "transition geometry disagrees with its states (repaired by geometry): 1: T_wrong",
                     "self-loop transition dropped: 1: T_self",
                     "duplicated transitions merged: 1: S_lobby->S_corridor0 x2",
                     "one-way transitions used both ways: 1: S_corridor1->S_exit",
                     "place without any transition: 1: S_r5",
                     "places that cannot reach a main place: 1: S_r5",
                     "State duality names no cell: 1: S_r6 -> C_missing",
                     "no label for state (using ro): 1: S_r6",
                     "door state joining fewer than two places dropped: 1: S_d2"]:
        assert expected in msgs, expected
    assert all(str(DATA / "broken.gml") in str(r.message) for r in rec)
    assert all(issubclass(r.category, RelnavWarning) for r in rec)
    e = set(w.edges)
    assert ("S_corridor1", "S_r3") in e                 # repaired from geometry
    assert ("S_corridor0", "S_r2") in e                 # T_wrong repaired to its geometry...
    assert ("S_corridor1", "S_r2") not in e             # ...not the wrong references
    assert ("S_corridor1", "S_exit") in e               # one-way used both ways
    assert not any("S_ghost" in x or "S_nowhere" in x for x in w.labels)
    assert w.labels["S_r5"] == "ro" and w.neighbours("S_r5") == []
    assert w.labels["S_r6"] == "ro" and ("S_corridor1", "S_r6") in e
    assert "S_d1" not in w.labels and "S_d2" not in w.labels


def test_broken_file_strict_mode_names_line():
    with pytest.raises(InputError) as ei, warnings.catch_warnings():
        warnings.simplefilter("ignore")
        import_indoorgml(DATA / "broken.gml", on_mismatch="error")
    assert "T_wrong" in str(ei.value) and ei.value.line is not None
    assert str(ei.value).startswith(f"{DATA / 'broken.gml'}:{ei.value.line}:")
    text = (DATA / "broken.gml").read_text().splitlines()
    assert 'gml:id="T_wrong"' in text[ei.value.line - 1]


def test_cli_strict_stops_at_the_first_defect(tmp_path, capsys):
    """import indoorgml --strict stops at broken.gml's first repair, naming its line."""
    from relnav.cli import main

    out = tmp_path / "w.pl"
    assert main(["import", "indoorgml", str(DATA / "broken.gml"), "--strict", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert ("broken.gml:295: transition T_missing_geo names the missing state S_nowhere (no State has "
            "that gml:id); its geometry runs between the states S_r3 and S_corridor1") in err
    assert err.count("295") == 1 and "(line" not in err and "['" not in err   # one file:line, in words
    assert not out.exists()
    assert main(["import", "indoorgml", str(DATA / "broken.gml"), "--out", str(out)]) == 0
    assert out.exists()


def test_cli_strict_makes_repairs_and_drops_errors(tmp_path, capsys):
    """--strict turns a transition repaired from its geometry into an error naming its line."""
    from relnav.cli import main

    text = (DATA / "clean.gml").read_text().splitlines(keepends=True)
    assert 'xlink:href="#S_lobby"' in text[164]
    text[164] = text[164].replace("#S_lobby", "#S_nosuch")
    miss = tmp_path / "miss.gml"
    miss.write_text("".join(text))
    out = tmp_path / "w.pl"
    assert main(["import", "indoorgml", str(miss), "--strict", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert f"{miss}:163: transition T_lobby_corridor0 names the missing state S_nosuch" in err
    assert "(line" not in err and not out.exists()
    assert main(["import", "indoorgml", str(miss), "--out", str(out)]) == 0
    assert "transition repaired from its geometry" in capsys.readouterr().err


@pytest.mark.parametrize("edit, kind, error", [
    (lambda t: t.replace('<core:connects xlink:href="#S_corridor0"/>', "", 1).replace(
        '<gml:posList srsDimension="3">5 2 0 5 5.5 0</gml:posList>', "<gml:posList/>", 1),
     "transition dropped", "transition T_lobby_corridor0 connects 1 state, not two, and no geometry ends "
                           "at two states (without --strict it is dropped)"),
    (lambda t: t.replace('<core:connects xlink:href="#S_corridor0"/>',
                         '<core:connects xlink:href="#S_lobby"/>', 1).replace(
         "5 2 0 5 5.5 0", "5 2 0 5 2 0", 1), "self-loop transition dropped",
     "transition T_lobby_corridor0 joins the state S_lobby to itself (without --strict it is dropped)"),
])
def test_strict_drops_are_errors(edit, kind, error):
    from relnav.buildings.indoorgml import parse_indoorgml

    text = edit((DATA / "clean.gml").read_text())
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always")
        parse_indoorgml(text, source="x.gml")
    assert any(kind in str(r.message) for r in rec)
    with pytest.raises(InputError) as ei:
        parse_indoorgml(text, source="x.gml", strict=True)
    assert str(ei.value) == f"x.gml:{ei.value.line}: {error}"


@pytest.mark.parametrize("old, new, line, warning, error", [
    ('<navi:GeneralSpace gml:id="C_r2">', '<navi:GeneralSpace gml:id="C_r1">', 33,
     "duplicated gml:id (first kept): 1: C_r1 (line 33)",
     "gml:id 'C_r1' is used twice: this GeneralSpace repeats the id of the GeneralSpace at line 25 "
     "(an id names one element)"),
    ('<core:State gml:id="S_r2">', '<core:State gml:id="S_r1">', 113,
     "duplicated State gml:id (first kept): 1: S_r1 (line 113)",
     "State gml:id 'S_r1' is used twice: this State repeats the id of the State at line 107 "
     "(an id names one element)"),
    ('<core:State gml:id="S_r1">', '<core:State>', 107, "State without gml:id (dropped): 1: a State (line 107)",
     "a State without a gml:id (the id names the place; without --strict the State is dropped)"),
])
def test_strict_id_errors_name_the_offending_element_once(old, new, line, warning, error):
    """Duplicated and missing ids: the warning and the --strict error name the line of the
    element at fault (the repeat, not the first use), the error once, as ``file:line:``."""
    text = (DATA / "clean.gml").read_text()
    assert text.splitlines()[line - 1].strip().startswith(old)
    text = text.replace(old, new, 1)
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always")
        parse_indoorgml(text, source="x.gml")
    assert any(warning in str(r.message) for r in rec), [str(r.message) for r in rec]
    with pytest.raises(InputError) as ei:
        parse_indoorgml(text, source="x.gml", strict=True)
    assert str(ei.value) == f"x.gml:{line}: {error}"


def test_unrepairable_geometry_is_rejected():
    with pytest.raises(InputError, match="cannot repair") as ei:
        import_indoorgml(DATA / "reject.gml")
    assert 'gml:id="T_far"' in (DATA / "reject.gml").read_text().splitlines()[ei.value.line - 1]
    # with a huge tolerance the geometry counts as lying at its states
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        w = import_indoorgml(DATA / "reject.gml", tolerance=100.0)
    assert ("S_corridor0", "S_r1") in w.edges


def test_label_mapping_and_overrides():
    assert norm_text("Meeting_Room") == "meeting room"
    assert DEFAULT_LABELS["elevator"] == "vPass" and DEFAULT_LABELS["lobby"] == "main"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", BuildingImportWarning)
        w = import_indoorgml(DATA / "broken.gml", {"office": "hPass"})
    assert w.labels["S_r1"] == "hPass"   # user mapping overrides the default
    with pytest.raises(InputError, match="value must be"):
        import_indoorgml(DATA / "clean.gml", {"office": "kitchen"})


def _minimal(extra=""):
    return f"""<?xml version="1.0"?>{extra}
<IndoorFeatures xmlns:gml="http://www.opengis.net/gml/3.2" xmlns:xlink="http://www.w3.org/1999/xlink">
 <State gml:id="a"><gml:name>lift</gml:name></State>
 <State gml:id="b"><gml:name>Lobby</gml:name></State>
 <Transition gml:id="t"><connects xlink:href="#a"/><connects xlink:href="#b"/></Transition>
</IndoorFeatures>"""


def test_minimal_text_and_security():
    w = parse_indoorgml(_minimal())
    assert w.labels == {"a": "vPass", "b": "main"} and w.edges == (("a", "b"),)
    with pytest.raises(InputError, match="DTD"):
        parse_indoorgml(_minimal('<!DOCTYPE x [<!ENTITY e "lol">]>'))
    with pytest.raises(InputError, match="well-formed") as ei:
        parse_indoorgml("<a>\n<b></a>", source="x.gml")
    assert ei.value.line == 2
    with pytest.raises(InputError, match="no State"):
        parse_indoorgml("<a/>")
    with pytest.raises(InputError):
        import_indoorgml(DATA / "missing.gml")


@pytest.mark.parametrize("pos", ["-1", "1 2 3 4"])
def test_a_point_that_is_not_2d_or_3d_names_its_state_line(pos):
    text = _minimal().replace('<gml:name>Lobby</gml:name>',
                              '<gml:name>Lobby</gml:name>\n <geometry><gml:Point><gml:pos>'
                              + pos + '</gml:pos></gml:Point></geometry>')
    with pytest.raises(InputError, match="not a 2-D or 3-D point") as ei:
        parse_indoorgml(text, source="x.gml")
    assert ei.value.path == "x.gml" and ei.value.line == 4      # the State's line


def test_several_space_layers():
    text = (DATA / "clean.gml").read_text()
    # add a second (sensor) layer with one state that must not become a place
    extra = """        <core:spaceLayerMember>
          <core:SpaceLayer gml:id="SL2">
            <core:nodes gml:id="N2"><core:stateMember><core:State gml:id="S_wifi">
              <gml:name>corridor beacon</gml:name></core:State></core:stateMember></core:nodes>
          </core:SpaceLayer>
        </core:spaceLayerMember>
      </core:spaceLayers>"""
    text2 = text.replace("      </core:spaceLayers>", extra, 1)
    with pytest.warns(BuildingImportWarning, match="several space layers"):
        w = parse_indoorgml(text2)
    assert "S_wifi" not in w.labels and len(w.labels) == 9
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always")
        w2 = parse_indoorgml(text2, layer="SL2")
    assert any("no place labelled main" in str(r.message) for r in rec)
    assert list(w2.labels) == ["S_wifi"]
    with pytest.raises(InputError, match="no SpaceLayer"):
        parse_indoorgml(text2, layer="SL9")


# -- IndoorGML as converters write it (issue 10, part 2) -----------------------------------------

from relnav.buildings.indoorgml import LabelMatcher, label_mapping  # noqa: E402


@pytest.mark.parametrize("text", ["verticalpassage", "VerticalPassage", "vertical_passage", "Vertical Passage",
                                  "VERTICAL-PASSAGE", "vertical__passage", "verticalPassage",
                                  "VerticalPassage_North", "north verticalpassage 2"])
def test_label_spellings_normalise_to_a_vertical_passage(text):
    assert LabelMatcher(label_mapping(None)).match([text]) == "vPass"


@pytest.mark.parametrize("text,label", [("EmergencyExit", "eExit"), ("Guest-Room", "ro"), ("Toilets", "ro"),
                                        ("CORRIDOR", "hPass"), ("horizontal_passage", "hPass"),
                                        ("EntranceHall", "main"), ("Hall", "hPass"), ("hallway", "hPass"),
                                        ("LectureHall", "ro"), ("Lifts", "vPass"), ("Room2.04", "ro")])
def test_label_texts_and_hall_default(text, label):
    assert LabelMatcher(label_mapping(None)).match([text]) == label


def test_codes_are_looked_up_by_kind_and_attribute():
    m = LabelMatcher(label_mapping({"transitionspace function 1120": "vPass", "usage 7": "eExit"}))
    assert m.match([], "GeneralSpace", [("class", "1000")]) == "ro"
    assert m.match([], None, [("class", "1000")]) == "ro"          # a state without a cell
    assert m.match([], "TransitionSpace", [("class", "1000")], use_kind=False) is None
    assert m.match([], "TransitionSpace", [("function", "1120")]) == "vPass"
    assert m.match([], "AnchorSpace", [("usage", "7")]) == "eExit"
    assert m.match(["Stairs"], "GeneralSpace", [("class", "1000")]) == "vPass"   # texts come first
    m2 = LabelMatcher(label_mapping({"TransitionSpace function 1120": "vPass"}))
    assert m2.match([], "TransitionSpace", [("function", "1120")]) == "vPass"


def test_converter_file_state_usage_codes_spellings_and_storey_layers():
    with pytest.warns(BuildingImportWarning) as rec:
        w = import_indoorgml(DATA / "converter.gml")
    msgs = "\n".join(str(r.message) for r in rec)
    assert "several space layers (pass layer= to choose): 1: using SL_F0, SL_F1, ignoring ['SL_WIFI']" in msgs
    assert "unknown class/function/usage codes" in msgs and "ST_F1_link function=1120 (line" in msgs
    assert "states labelled by a CityGML Room class code" in msgs and "ST_F0_101 class=1000 -> ro" in msgs
    assert w.name == "converter"
    assert w.labels == {
        "ST_F0_hall": "main",    # State usage "Entrance Hall"
        "ST_F0_corr": "hPass",   # cell class "CORRIDOR"
        "ST_F0_101": "ro",       # cell class code 1000 (Room)
        "ST_F0_wc": "ro",        # State usage "Toilets"
        "ST_F0_stair": "vPass",  # State function "VerticalPassage"
        "ST_F0_lift": "vPass",   # State class "verticalpassage"
        "ST_F1_corr": "hPass",   # State function "horizontal_passage"
        "ST_F1_201": "ro",       # State usage "Guest-Room"
        "ST_F1_202": "ro",       # State usage code 1010, cell name "Room 202"
        "ST_F1_link": "hPass",   # unknown function code: the TransitionSpace kind
        "ST_F1_exit": "eExit",   # State usage "EmergencyExit"
    }
    assert "ST_F0_d101" not in w.labels and ("ST_F0_101", "ST_F0_corr") in w.edges   # the door state
    # the storeys' layers are joined by the InterLayerConnections of the stairs and the lift; each
    # of them, a state per storey (ST_F1_stair: cell function "vertical_passage", ST_F1_lift: State
    # class "VERTICAL-PASSAGE"), is one place on both floors
    assert w.floors["ST_F0_stair"] == w.floors["ST_F0_lift"] == (0, 1)
    assert ("ST_F0_stair", "ST_F1_corr") in w.edges and ("ST_F0_lift", "ST_F1_202") in w.edges
    assert not any("ST_AP1" in e for e in w.edges)
    assert {p for p, f in w.floors.items() if f == (1,)} == {p for p in w.labels if p.startswith("ST_F1")}
    with pytest.warns(BuildingImportWarning):
        assert import_indoorgml(DATA / "converter.gml", start="ST_F1_lift").start == "ST_F0_lift"
    assert w.rects["ST_F1_201"] == (0.0, 7.0, 5.0, 11.0)        # bounding box of the 3-D solid
    assert nx.shortest_path_length(w.graph(), "ST_F1_201", "ST_F0_hall") == 4     # the stairs: one place
    res = navigate(w, LabelPreferencePolicy(), "ST_F1_201", seed=0)
    assert res.reached and res.path[-1] == "ST_F0_hall"
    with warnings.catch_warnings():
        warnings.simplefilter("error")                 # mapping the code and choosing the layers: no warning
        w2 = import_indoorgml(DATA / "converter.gml", {"transitionspace function 1120": "hPass",
                                                       "generalspace class 1000": "ro"},
                              layer="SL_F0,SL_F1")
    assert w2.labels == w.labels and w2.edges == w.edges
    with pytest.warns(BuildingImportWarning) as rec:
        w3 = import_indoorgml(DATA / "converter.gml", layer="SL_F1")
    assert any("no place labelled main" in str(r.message) for r in rec)
    assert all(p.startswith("ST_F1") for p in w3.labels)


def test_storey_layers_without_distinct_heights_read_the_first():
    text = re.sub(r"(?<=\s)3\.5(?=[\s<])", "0", (DATA / "converter.gml").read_text())   # storey 1 at z = 0
    with pytest.warns(BuildingImportWarning, match="not storeys of one building"):
        w = parse_indoorgml(text)
    assert all(p.startswith("ST_F0") for p in w.labels)
    with pytest.warns(BuildingImportWarning) as rec:
        w_all = parse_indoorgml(text, layer="all")
    assert any("unknown class/function/usage codes" in str(r.message) for r in rec)
    assert "ST_AP1" in w_all.labels and ("ST_F0_stair", "ST_F1_stair") in w_all.edges   # one level: not merged


def test_hall_is_a_corridor_and_goal_or_labels_name_the_goal():
    with pytest.warns(BuildingImportWarning, match="--goal ID") as rec:
        w = import_indoorgml(DATA / "hall.gml")
    assert any("--goal ID" in str(r.message) and "--labels" in str(r.message) for r in rec)
    assert w.labels == {"N-HALL": "hPass", "N-CORR": "hPass", "N-1": "ro", "N-2": "ro", "N-ST": "vPass"}
    with pytest.raises(InputError, match="--goal ID.*--labels"):
        navigate(w, LabelPreferencePolicy(), "N-1", seed=0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        warnings.filterwarnings("ignore", message=".*states labelled by a CityGML Room class code")  # N-2
        by_goal = import_indoorgml(DATA / "hall.gml", goal="N-HALL")
        by_cell = import_indoorgml(DATA / "hall.gml", goal=["R-HALL"])       # a cell id names its state
        by_map = import_indoorgml(DATA / "hall.gml", {"hall": "main"})
    for v in (by_goal, by_cell, by_map):
        assert v.goals() == ["N-HALL"] and v.labels["N-CORR"] == "hPass"
        assert navigate(v, LabelPreferencePolicy(), "N-1", seed=0).steps == 2
    two = import_indoorgml(DATA / "hall.gml", goal="N-HALL, N-ST")
    assert two.goals() == ["N-HALL", "N-ST"]
    with pytest.raises(InputError, match="goal 'nowhere' is not a place"):
        import_indoorgml(DATA / "hall.gml", goal="nowhere")


def test_goal_cannot_be_a_door_state():
    with pytest.raises(InputError, match="goal 'ST_F0_d101' is a door state"), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        import_indoorgml(DATA / "converter.gml", goal="ST_F0_d101")


def test_cli_import_goal_and_the_no_goal_message(tmp_path, capsys):
    from relnav.cli import main

    out = tmp_path / "hall.pl"
    assert main(["import", "indoorgml", str(DATA / "hall.gml"), "--out", str(out)]) == 0
    assert "--goal ID" in capsys.readouterr().err
    for cmd in (["navigate", str(out), "--policy", "builtin:label-preference", "--start", "N-1"],
                ["compare", str(out), "--policy", "builtin:label-preference", "--runs", "1"]):
        assert main(cmd) == 2
        err = capsys.readouterr().err
        assert "no place labelled 'main'" in err and "--goal" in err and "--labels" in err
    assert main(["import", "indoorgml", str(DATA / "hall.gml"), "--goal", "N-HALL", "--out", str(out)]) == 0
    assert "main('N-HALL')." in out.read_text()
    assert main(["navigate", str(out), "--policy", "builtin:label-preference", "--start", "N-1"]) == 0
    m = tmp_path / "map.json"
    m.write_text('{"hall": "main"}')
    assert main(["import", "indoorgml", str(DATA / "hall.gml"), "--labels", str(m), "--out", str(out)]) == 0
    assert "main('N-HALL')." in out.read_text()


def test_state_with_its_cell_inline():
    text = """<?xml version="1.0"?>
<core:IndoorFeatures xmlns:core="http://www.opengis.net/indoorgml/1.0/core"
  xmlns:navi="http://www.opengis.net/indoorgml/1.0/navigation" xmlns:gml="http://www.opengis.net/gml/3.2"
  xmlns:xlink="http://www.w3.org/1999/xlink">
 <core:State gml:id="s1"><core:duality><navi:GeneralSpace gml:id="c1"><navi:usage>Lobby</navi:usage>
   </navi:GeneralSpace></core:duality></core:State>
 <core:State gml:id="s2"><core:duality><navi:TransitionSpace gml:id="c2"/></core:duality></core:State>
 <core:Transition gml:id="t"><core:connects xlink:href="#s1"/><core:connects xlink:href="#s2"/></core:Transition>
</core:IndoorFeatures>"""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        w = parse_indoorgml(text)
    assert w.labels == {"s1": "main", "s2": "hPass"}
