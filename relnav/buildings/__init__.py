"""Buildings: random generation, hand-drawn paths, IndoorGML, OpenStreetMap and graph-file import,
geometry checks.

The names below are imported from their submodules on first use
(:func:`relnav.facade.lazy_facade`).
"""
from ..facade import lazy_facade

__getattr__, __dir__, __all__ = lazy_facade(__name__, {
    "diagnostics": ("BuildingImportWarning", "RelnavWarning"),
    "families": ("FAMILIES", "default_training_worlds", "generate_family"),
    "generator": ("generate_building",),
    "geometry": ("geometry_problems",),
    "graphio": ("import_graphml", "import_node_link", "with_goals", "world_from_nx"),
    "indoorgml": ("DEFAULT_LABELS", "LabelMatcher", "import_indoorgml", "norm_text", "parse_indoorgml"),
    "osm": ("OSM_LABELS", "import_osm", "parse_osm"),
    "sketch": ("epsilon_greedy_path", "human_sketch", "read_sketches", "validate_sketch"),
})
