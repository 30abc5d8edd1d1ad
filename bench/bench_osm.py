"""Benchmark: OpenStreetMap indoor import (relnav import osm).

Synthetic Simple Indoor Tagging buildings (F floors of a comb corridor with R rooms,
one door per room, a stairwell on every floor) are written as OSM XML and imported.
The baseline is reading the same XML into OSM objects (expat, no geometry) in the
same process; the import's cost is printed as a ratio to it, since absolute times
on this shared machine are noisy.

Run:  .venv/bin/python bench/bench_osm.py [--quick]
"""
from __future__ import annotations

import argparse
import math
import time
import warnings


def building_xml(floors: int, rooms: int) -> str:
    lat0, lon0 = 48.0, 7.8
    mlat = 111194.93
    mlon = mlat * math.cos(math.radians(lat0))
    parts: list[str] = []
    ids = {"n": 0, "w": 0}

    def node(x, y, tags=""):
        ids["n"] += 1
        parts.append(f"<node id='{ids['n']}' lat='{lat0 + y / mlat:.8f}' lon='{lon0 + x / mlon:.8f}'>{tags}</node>")
        return ids["n"]

    def way(pts, tags):
        refs = [node(x, y) for x, y in pts]
        ids["w"] += 1
        parts.append(f"<way id='{ids['w']}'>" + "".join(f"<nd ref='{r}'/>" for r in refs + refs[:1])
                     + "".join(f"<tag k='{k}' v='{v}'/>" for k, v in tags.items()) + "</way>")

    for f in range(floors):
        way([(0, 5), (rooms * 4, 5), (rooms * 4, 8), (0, 8)], {"indoor": "corridor", "level": str(f)})
        for r in range(rooms):
            way([(r * 4, 0), (r * 4 + 4, 0), (r * 4 + 4, 5), (r * 4, 5)], {"indoor": "room", "level": str(f)})
            node(r * 4 + 2, 5, f"<tag k='door' v='yes'/><tag k='level' v='{f}'/>")
        node(0, 6.5, f"<tag k='door' v='yes'/><tag k='level' v='{f}'/>")
    way([(-4, 5), (0, 5), (0, 8), (-4, 8)], {"indoor": "room", "stairs": "yes", "level": f"0-{floors - 1}"})
    node(-4, 6.5, "<tag k='entrance' v='main'/><tag k='level' v='0'/>")
    return "<?xml version='1.0'?>\n<osm version='0.6'>\n" + "\n".join(parts) + "\n</osm>\n"


def main() -> None:
    from relnav.buildings.osm import parse_osm, read_osm_xml

    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    sizes = [(4, 50), (10, 200)] + ([] if args.quick else [(20, 500)])
    print(f"{'floors x rooms':>15} {'places':>7} {'doors':>6} {'XML MB':>7} {'read s':>7} {'import s':>9} "
          f"{'import/read':>11}")
    for floors, rooms in sizes:
        text = building_xml(floors, rooms).encode()
        t0 = time.perf_counter()
        read_osm_xml(text)
        t1 = time.perf_counter()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            w = parse_osm(text)
        t2 = time.perf_counter()
        print(f"{floors:>6} x {rooms:<6} {len(w.labels):>7} {len(w.edges):>6} {len(text) / 1e6:>7.1f} "
              f"{t1 - t0:>7.2f} {t2 - t1:>9.2f} {(t2 - t1) / (t1 - t0):>11.1f}")


if __name__ == "__main__":
    main()
