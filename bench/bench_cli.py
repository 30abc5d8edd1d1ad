"""Benchmark: wall time of ``relnav --help``, ``relnav worlds`` and ``relnav show hotel_h``
against ``python -c pass``.

    python bench/bench_cli.py [--runs 9]

All are started as fresh processes with the same interpreter, interleaved, and the
median of ``--runs`` is printed with the ratio; the machine may be shared, so only
the ratios mean much (targets: ``--help`` at most 5x; ``worlds`` and ``show`` under
0.3 s on an idle machine).  ``worlds`` and ``show`` are timed with a warm world cache
(:mod:`relnav.catalog`, in a temporary folder) and once cold (Prolog started).  Also printed: the heavy libraries (numpy, scipy, matplotlib,
networkx, pyswip) that building the parser imports, and the three relnav modules
whose import took longest (``python -X importtime``).
"""
from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time

HEAVY = ("numpy", "scipy", "matplotlib", "networkx", "pyswip")


def _wall(cmd: list[str]) -> float:
    t = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - t


def main() -> None:
    import os
    import tempfile

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0], allow_abbrev=False)
    ap.add_argument("--runs", type=int, default=9, help="runs of each command (median)")
    a = ap.parse_args()
    py = sys.executable
    rel = [py, "-m", "relnav.cli"]
    cmds = {"python -c pass": [py, "-c", "pass"], "relnav --help": rel + ["--help"],
            "relnav worlds": rel + ["worlds"], "relnav show hotel_h": rel + ["show", "hotel_h"]}
    cold = {}
    for k in ("relnav worlds", "relnav show hotel_h"):
        with tempfile.TemporaryDirectory() as cache:
            os.environ["RELNAV_CACHE_DIR"] = cache
            cold[k] = _wall(cmds[k])
    with tempfile.TemporaryDirectory() as cache:
        os.environ["RELNAV_CACHE_DIR"] = cache
        times: dict[str, list[float]] = {k: [] for k in cmds}
        for _ in range(a.runs):
            for k, c in cmds.items():
                times[k].append(_wall(c))
    med = {k: statistics.median(v) for k, v in times.items()}
    b, h = med["python -c pass"], med["relnav --help"]
    code = ("import sys, relnav.cli as c; c.build_parser(); "
            f"print(','.join(m for m in {HEAVY!r} if m in sys.modules))")
    heavy = subprocess.run([py, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    prof = subprocess.run([py, "-X", "importtime", "-c", "import relnav.cli as c; c.build_parser()"],
                          capture_output=True, text=True, check=True).stderr.splitlines()
    rows = []
    for line in prof:
        parts = line.split("|")
        if len(parts) == 3 and parts[2].strip().startswith("relnav") and parts[1].strip().isdigit():
            rows.append((int(parts[1]), parts[2].strip()))
    top = ", ".join(f"{m} {us / 1000:.0f} ms" for us, m in sorted(rows, reverse=True)[1:4])
    print(f"median of {a.runs}: python -c pass {b * 1000:.0f} ms, relnav --help {h * 1000:.0f} ms, "
          f"ratio {h / b:.1f}x")
    for k in ("relnav worlds", "relnav show hotel_h"):
        print(f"{k}: {med[k] * 1000:.0f} ms with the world cache warm ({med[k] / b:.1f}x python), "
              f"{cold[k] * 1000:.0f} ms cold (Prolog started)")
    print(f"heavy libraries imported by building the parser: {heavy or 'none'}")
    print(f"slowest relnav imports (cumulative): {top}")


if __name__ == "__main__":
    main()
