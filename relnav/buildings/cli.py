"""``relnav import``, ``relnav generate`` and ``relnav sketch``: buildings in and out.

* ``relnav import indoorgml FILE [--labels MAP.json] --out world.pl`` -- an IndoorGML file
  as a world file (``MAP.json``: an object from normalised usage/function/class/name
  texts to relnav labels, ``"door"`` or ``"ignore"``; added to the default mapping).
* ``relnav import osm FILE.osm [--goal ID,...] [--labels MAP.json] [--tolerance M] --out world.pl``
  -- an OpenStreetMap indoor map (IndoorOSM or Simple Indoor Tagging; ``.osm.pbf`` with the
  ``osm`` extra).
* ``relnav import graph FILE --out world.pl`` -- networkx node-link JSON or GraphML
  (chosen by the file's extension, else by its first character).

``--goal ID[,ID...]`` (every ``import``) marks the goal places when no label names them.
* ``relnav generate --places N [--floors F] --seed S --out world.pl`` -- a random building;
  ``--family NAME`` one of a building family (:mod:`relnav.buildings.families`).
* ``relnav sketch WORLD --start PLACE --seed S [--runs K]`` -- ``K`` human-like hand-drawn
  paths (one per teacher run) in the sketch-file format (``--kind epsilon --eps E`` for an epsilon-greedy
  teacher instead); ``--out FILE`` writes them.

Files are written atomically (a temporary file in the target directory is renamed),
so an interrupted or failed command never leaves a half-written world.  Repairs made
by an importer are printed as ``relnav: warning: ...`` on stderr.
"""
from __future__ import annotations

import sys
import warnings
from contextlib import contextmanager
from pathlib import Path

from .. import files
from ..cliargs import int_at_least, nonneg_float, nonneg_int, positive_int, probability
from ..errors import InputError, RelnavWarning
from .diagnostics import NO_GOAL_HINT

#: ``--corridors`` choices: relnav.buildings.generator.CORRIDORS, literal here so that building
#: the parser imports no numpy (a test checks they agree).
CORRIDORS = ("segments", "junctions", "corridors")

#: ``--places`` of generate: the generator's smallest building has 4 places.
BUILDING_PLACES = int_at_least(4, 1_000_000)

NAME_HELP = "world name (default: from the file)"
START_HELP = "default start place of the world (default: none)"
GOAL_HELP = ("comma-separated {ids} of the goal places (labelled with the goal label), for files "
             "whose labels name no goal (default: the places whose label is the goal label)")


def write_atomic(path: str | Path, text: str) -> Path:
    """Write ``text`` to ``path`` atomically (:func:`relnav.files.write_atomic`)."""
    return files.write_atomic(path, text)


@contextmanager
def _report_warnings():
    """Run the block recording warnings, then print them: relnav's as ``relnav: warning: ...``,
    others as Python shows them.  They are printed after the recording ends, since a warning
    shown while recording would be recorded again (and the list printed would grow forever)."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", RelnavWarning)
        try:
            yield
        finally:
            recorded = list(caught)
    for w in recorded:
        if issubclass(w.category, RelnavWarning):
            if NO_GOAL_HINT in str(w.message):
                continue            # _write_world says it once, in the CLI's words
            print(f"relnav: warning: {w.message}", file=sys.stderr)
        else:
            warnings.showwarning(w.message, w.category, w.filename, w.lineno)


def _write_world(world, out: str) -> int:
    write_atomic(out, world.to_prolog())
    floors = sorted({f for fl in world.floors.values() for f in fl})
    fl = f", floors {floors[0]}..{floors[-1]}" if floors else ""
    print(f"wrote world {world.name}: {len(world.labels)} places, {len(world.edges)} doors{fl} -> {out}")
    if not world.goals():
        print(f"relnav: warning: {out}: no place is labelled {world.goal_label!r} (the goal): re-import "
              f"with --goal ID[,ID...] naming the goal places, or with --labels MAP.json mapping a "
              f"label text to {world.goal_label!r}", file=sys.stderr)
    return 0


def _read_labels(path: str | None) -> dict[str, str] | None:
    if path is None:
        return None
    from .graphio import read_label_mapping

    return read_label_mapping(path)


def cmd_import_indoorgml(args) -> int:
    from .indoorgml import import_indoorgml

    files.check_output(args.out)
    labels = _read_labels(args.labels)
    with _report_warnings():
        w = import_indoorgml(args.file, labels, tolerance=args.tolerance, on_mismatch=args.on_mismatch,
                             goal_label=args.goal_label, name=args.name, start=args.start,
                             layer=args.layer, goal=args.goal, strict=args.strict)
    return _write_world(w, args.out)


def cmd_import_osm(args) -> int:
    from .osm import import_osm

    files.check_output(args.out)
    labels = _read_labels(args.labels)
    with _report_warnings():
        w = import_osm(args.file, labels, goal=args.goal, goal_label=args.goal_label,
                       tolerance=args.tolerance, open_wall=args.open_wall, align=not args.no_align,
                       strict=args.strict, name=args.name, start=args.start)
    return _write_world(w, args.out)


def _graph_format(path: Path, fmt: str) -> str:
    if fmt != "auto":
        return fmt
    ext = path.suffix.lower()
    if ext == ".json":
        return "node-link"
    if ext in (".graphml", ".xml"):
        return "graphml"
    try:
        with path.open("rb") as fh:
            head = fh.read(256).lstrip()
    except OSError as exc:
        raise InputError(f"cannot read graph file: {exc.strerror}", path=str(path)) from None
    return "node-link" if head[:1] in (b"{", b"[") else "graphml"


def cmd_import_graph(args) -> int:
    from dataclasses import replace

    from .graphio import import_graphml, import_node_link

    files.check_output(args.out)
    path = Path(args.file)
    if not path.exists():
        raise InputError("graph file does not exist", path=str(path))
    fmt = _graph_format(path, args.format)
    with _report_warnings():
        imp = import_node_link if fmt == "node-link" else import_graphml
        w = imp(path, name=args.name, goal=args.goal)
    if args.start is not None:
        if args.start not in w.labels:
            raise InputError(f"--start {args.start!r} is not a place of the imported graph", path=str(path))
        w = replace(w, start=args.start)
    return _write_world(w, args.out)


def cmd_generate(args) -> int:
    if args.family is not None:
        from .families import generate_family

        w = generate_family(args.family, places=args.places, floors=args.floors, seed=args.seed,
                            world_name=args.name,
                            corridors=args.corridors if args.family == "hotel" else None)
        return _write_world(w, args.out)
    from .generator import generate_building

    if args.places is None:
        raise InputError("give --places N (or --family NAME)")
    w = generate_building(args.places, floors=args.floors, seed=args.seed, name=args.name,
                          corridors=args.corridors)
    return _write_world(w, args.out)


def cmd_sketch(args) -> int:
    from ..loading import read_world
    from ..seeding import make_rngs
    from .sketch import epsilon_greedy_path, human_sketch, write_sketches

    world = read_world(args.world)
    start = args.start or world.start
    if start is None:
        raise InputError(f"world {world.name!r} declares no start/1; give --start", path=world.source)
    if args.runs < 1:
        raise InputError("--runs must be at least 1")
    rngs = make_rngs(args.seed, args.runs)
    paths = []
    for r in rngs:
        if args.kind == "human":
            paths.append(human_sketch(world, start, seed=r, mean_ratio=args.mean_ratio))
        else:
            paths.append(epsilon_greedy_path(world, start, eps=args.eps, seed=r))
    text = write_sketches(paths, world.name)
    if args.out:
        write_atomic(args.out, text)
        print(f"wrote {len(paths)} sketch(es) of {world.name} to {args.out}")
    else:
        sys.stdout.write(text)
    return 0


def add_parsers(sub) -> None:
    """Register ``import``, ``generate`` and ``sketch`` on an argparse subparsers object."""
    p = sub.add_parser("import", help="import a building (IndoorGML, OpenStreetMap, node-link JSON, GraphML)")
    isub = p.add_subparsers(dest="format_kind", required=True, metavar="KIND")

    q = isub.add_parser("indoorgml", help="an IndoorGML 1.0 file")
    q.add_argument("file", help="IndoorGML file (.gml, .xml)")
    q.add_argument("--labels", help="JSON object: usage/function/class text -> label (added to the defaults)")
    q.add_argument("--out", required=True, help="world file to write")
    q.add_argument("--goal-label", default="main", help="the label of goal places")
    q.add_argument("--tolerance", type=nonneg_float, default=0.5,
                   help="metres a transition end may lie from its state, and the wall thickness below which "
                        "the edges of two cells' rectangles are joined (default 0.5)")
    q.add_argument("--on-mismatch", choices=("repair", "error"), default="repair",
                   help="a transition whose ends do not touch its states: repair it (with a "
                        "warning) or stop with an error")
    q.add_argument("--strict", action="store_true",
                   help="repairs and drops (of transitions, self-loops, door states, duplicated or "
                        "missing ids) are errors, not warnings (implies --on-mismatch error)")
    q.add_argument("--layer", help="gml:id(s) of the SpaceLayer(s) to read, comma-separated, or 'all' "
                   "(default: the topographic layers when they are storeys, else the first)")
    q.add_argument("--goal", metavar="ID[,ID...]", help=GOAL_HELP.format(ids="State or cell gml:ids"))
    q.add_argument("--name", help=NAME_HELP)
    q.add_argument("--start", help=START_HELP)
    q.set_defaults(func=cmd_import_indoorgml)

    q = isub.add_parser("osm", help="an OpenStreetMap indoor map (.osm XML or OSM JSON; .osm.pbf with relnav[osm])",
                        description="IndoorOSM (buildingpart=*) and Simple Indoor Tagging (indoor=*) outlines "
                                    "become places, door nodes become doors, entrance=* nodes mark the goal.")
    q.add_argument("file", help=".osm, .osm.gz, .osm.bz2, OSM JSON (Overpass [out:json]) or .osm.pbf "
                                "(pbf needs: pip install 'relnav[osm]')")
    q.add_argument("--out", required=True, help="world file to write")
    q.add_argument("--goal", metavar="ID[,ID...]",
                   help="the goal outlines (w123, way/123, r5, relation/5, or a bare id) instead of the "
                        "outlines entrance=* nodes touch (default: those outlines)")
    q.add_argument("--labels", help="JSON object: tag value text -> label (added to the defaults), "
                                    "e.g. {\"hall\": \"main\"}")
    q.add_argument("--goal-label", default="main", help="the label of goal places (default main)")
    q.add_argument("--tolerance", type=nonneg_float, default=0.5,
                   help="metres a door may lie from an outline's boundary to open into it (default 0.5)")
    q.add_argument("--open-wall", type=nonneg_float, default=1.0,
                   help="metres of shared boundary that join two corridors/areas without a door (default 1.0)")
    q.add_argument("--no-align", action="store_true",
                   help="keep north up (default: rotate so the building's walls run along x and y)")
    q.add_argument("--strict", action="store_true",
                   help="repairs and drops are errors, not warnings: door reports (a door touching "
                        "no, one, or three and more outlines), duplicated element ids, elevator nodes "
                        "outside the outlines, unreadable level values")
    q.add_argument("--name", help="world name (default: the building's name tag, else the file name)")
    q.add_argument("--start", help="default start place of the world")
    q.set_defaults(func=cmd_import_osm)

    q = isub.add_parser("graph", help="networkx node-link JSON or GraphML (node attribute 'label')")
    q.add_argument("file", help="node-link JSON (.json) or GraphML (.graphml, .xml) file")
    q.add_argument("--out", required=True, help="world file to write")
    q.add_argument("--format", choices=("auto", "node-link", "graphml"), default="auto",
                   help="file format (auto: by the extension, else by the first character)")
    q.add_argument("--goal", metavar="ID[,ID...]", help=GOAL_HELP.format(ids="node ids"))
    q.add_argument("--name", help=NAME_HELP)
    q.add_argument("--start", help=START_HELP)
    q.set_defaults(func=cmd_import_graph)

    p = sub.add_parser("generate", help="generate a random plausible building")
    p.add_argument("--places", type=BUILDING_PLACES, default=None,
                   help="number of places (required without --family; default with it: 20)")
    p.add_argument("--family", default=None, metavar="NAME",
                   help="a building family: hotel, office_ring, foyer, atrium, entrances, l_corridor, "
                        "t_corridor, stair_core, campus (default: the comb hotel generator)")
    p.add_argument("--floors", type=positive_int, default=None,
                   help="number of floors (default: chosen from the number of places)")
    p.add_argument("--seed", type=nonneg_int, required=True, help="seed of the building")
    p.add_argument("--name", help="world name (default: building_N for N places)")
    p.add_argument("--corridors", choices=CORRIDORS, default="segments",
                   help="corridors as 6 m segments, cut at junctions only, or whole")
    p.add_argument("--out", required=True, help="world file to write")
    p.set_defaults(func=cmd_generate)

    p = sub.add_parser("sketch", help="print human-like hand-drawn paths of a world")
    p.add_argument("world", metavar="WORLD",
                   help="built-in world name (relnav worlds lists them) or world file")
    p.add_argument("--start", help="start place (default: the world's start/1)")
    p.add_argument("--seed", type=nonneg_int, default=0, help="seed of the sketches")
    p.add_argument("--runs", type=positive_int, default=1, help="number of paths (one per teacher run)")
    p.add_argument("--kind", choices=("human", "epsilon"), default="human",
                   help="a human-like sketch, or an epsilon-greedy teacher")
    p.add_argument("--mean-ratio", type=nonneg_float, default=1.8,
                   help="human: mean length of a sketch over the optimal path's")
    p.add_argument("--eps", type=probability, default=0.3, help="epsilon: probability of a random door")
    p.add_argument("--out", help="file to write (default: print to stdout)")
    p.set_defaults(func=cmd_sketch)
