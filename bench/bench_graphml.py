"""Benchmark: GraphML import (relnav import graph FILE.graphml) against networkx's reader.

Synthetic buildings of N nodes in a file declaring K node keys, as writers produce them
for graphs whose nodes carry different properties: every node has its label, floor, x
and y, plus one property of its own among the K (so the file has N x 5 <data>, however
large K is), and one key in 50 has a <default>.  Timed: relnav's reader
(:func:`relnav.buildings.graphml.read_graphml`, graph only) and the whole import to a
World, against ``networkx.read_graphml`` of the same bytes in the same process.  The
machine is shared, so the figures to compare are the ratios, not the seconds: they stay
flat as K grows when a node's cost is its own <data> and the keys with a default.

Run:  .venv/bin/python bench/bench_graphml.py [--quick]
"""
from __future__ import annotations

import argparse
import io
import tempfile
import time
import warnings
from pathlib import Path

LABELS = ("ro", "hPass", "vPass", "main")


def building_graphml(nodes: int, keys: int) -> bytes:
    """N nodes (a chain of rooms), K extra node keys, each node with data for one of them."""
    out = ['<?xml version="1.0" encoding="UTF-8"?>\n<graphml xmlns="http://graphml.graphdrawing.org/xmlns">',
           '<key id="l" for="node" attr.name="label" attr.type="string"/>',
           '<key id="f" for="node" attr.name="floor" attr.type="int"/>',
           '<key id="x" for="node" attr.name="x" attr.type="double"/>',
           '<key id="y" for="node" attr.name="y" attr.type="double"/>']
    for k in range(keys):
        dflt = f"<default>{k}</default>" if k % 50 == 0 else ""
        out.append(f'<key id="e{k}" for="node" attr.name="extra{k}" attr.type="long">{dflt}</key>')
    out.append('<graph edgedefault="undirected">')
    for i in range(nodes):
        out.append(f'<node id="n{i}"><data key="l">{LABELS[i % 4]}</data><data key="f">{i % 5}</data>'
                   f'<data key="x">{float(i)}</data><data key="y">{float(i % 977)}</data>'
                   f'<data key="e{i % keys}">{i}</data></node>')
    for i in range(1, nodes):
        out.append(f'<edge source="n{i - 1}" target="n{i}"/>')
    out.append("</graph>\n</graphml>\n")
    return "\n".join(out).encode()


def _timed(fn):
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def main() -> None:
    import networkx as nx

    from relnav.buildings.graphio import import_graphml
    from relnav.buildings.graphml import read_graphml

    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    sizes = [(5000, 10), (5000, 1000), (20000, 1000)]
    if not args.quick:
        sizes += [(50000, 1000), (20000, 20000)]
    print(f"{'nodes':>6} {'keys':>6} {'MB':>5} {'networkx s':>10} {'read s':>7} {'import s':>8} "
          f"{'read/nx':>7} {'import/nx':>9}")
    with tempfile.TemporaryDirectory() as tmp:
        for n, k in sizes:
            raw = building_graphml(n, k)
            f = Path(tmp) / f"b{n}_{k}.graphml"
            f.write_bytes(raw)
            t_nx = _timed(lambda: nx.read_graphml(io.BytesIO(raw)))
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                t_read = _timed(lambda: read_graphml(f))
                t_imp = _timed(lambda: import_graphml(f))
            print(f"{n:>6} {k:>6} {len(raw) / 1e6:>5.1f} {t_nx:>10.2f} {t_read:>7.2f} {t_imp:>8.2f} "
                  f"{t_read / t_nx:>7.2f} {t_imp / t_nx:>9.2f}")


if __name__ == "__main__":
    main()
