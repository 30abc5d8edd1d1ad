"""Buildings: random generation, hand-drawn paths, IndoorGML and graph-file import, geometry checks.

The names below are imported from their submodules on first use
(:func:`relnav.facade.lazy_facade`).
"""
from ..facade import lazy_facade

__getattr__, __dir__, __all__ = lazy_facade(__name__, {
    "diagnostics": ("BuildingImportWarning", "RelnavWarning"),
    "generator": ("generate_building",),
    "geometry": ("geometry_problems",),
    "graphio": ("import_graphml", "import_node_link", "world_from_nx"),
    "indoorgml": ("DEFAULT_LABELS", "import_indoorgml", "parse_indoorgml"),
    "sketch": ("epsilon_greedy_path", "human_sketch", "read_sketches", "validate_sketch"),
})
