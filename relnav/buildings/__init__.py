"""Buildings: random generation, hand-drawn paths, IndoorGML, OpenStreetMap and graph-file import,
geometry checks."""
from .diagnostics import BuildingImportWarning, RelnavWarning
from .generator import generate_building
from .geometry import geometry_problems
from .graphio import import_graphml, import_node_link, with_goals, world_from_nx
from .indoorgml import DEFAULT_LABELS, LabelMatcher, import_indoorgml, norm_text, parse_indoorgml
from .osm import OSM_LABELS, import_osm, parse_osm
from .sketch import epsilon_greedy_path, human_sketch, read_sketches, validate_sketch

__all__ = [
    "BuildingImportWarning", "DEFAULT_LABELS", "LabelMatcher", "OSM_LABELS", "RelnavWarning",
    "epsilon_greedy_path", "generate_building", "geometry_problems", "human_sketch", "import_graphml",
    "import_indoorgml", "import_node_link", "import_osm", "norm_text", "parse_indoorgml", "parse_osm",
    "read_sketches", "validate_sketch", "with_goals", "world_from_nx",
]
