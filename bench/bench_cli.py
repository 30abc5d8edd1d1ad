"""Benchmark: wall time of ``relnav --help`` against ``python -c pass``.

    python bench/bench_cli.py [--runs 9]

Both are started as fresh processes with the same interpreter, interleaved, and the
median of ``--runs`` is printed with the ratio; the machine may be shared, so only
the ratio means much.  Also printed: the heavy libraries (numpy, scipy, matplotlib,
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
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=9)
    a = ap.parse_args()
    py = sys.executable
    base, helps = [], []
    for _ in range(a.runs):
        base.append(_wall([py, "-c", "pass"]))
        helps.append(_wall([py, "-m", "relnav.cli", "--help"]))
    b, h = statistics.median(base), statistics.median(helps)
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
    print(f"heavy libraries imported by building the parser: {heavy or 'none'}")
    print(f"slowest relnav imports (cumulative): {top}")


if __name__ == "__main__":
    main()
