"""Buildings: random generation, hand-drawn paths, IndoorGML and graph-file import, geometry checks."""
from .diagnostics import BuildingImportWarning, RelnavWarning
from .generator import generate_building
from .geometry import geometry_problems
from .graphio import import_graphml, import_node_link, world_from_nx
from .indoorgml import DEFAULT_LABELS, import_indoorgml, parse_indoorgml
from .sketch import epsilon_greedy_path, human_sketch, read_sketches, validate_sketch

__all__ = [
    "BuildingImportWarning", "DEFAULT_LABELS", "RelnavWarning", "epsilon_greedy_path",
    "generate_building", "geometry_problems", "human_sketch", "import_graphml", "import_indoorgml",
    "import_node_link", "parse_indoorgml", "read_sketches", "validate_sketch", "world_from_nx",
]
