"""Benchmark: reading and checking world files, ``relnav show`` and ``relnav solve`` (issues 12, 15).

Rows, each with its baseline measured in the same run (the machine is shared
with other work, so absolute times are rough and the ratios are what holds):

1. read and check a generated world file of 10^4 and 10^5 places
   (``relnav.loading.read_world``: the safe reader, every world check, the
   :class:`~relnav.world.World`) against generating the same building and
   writing its file (``generate_building`` + ``World.to_prolog`` + write), in
   this process.  Target (issue 15): read <= 2 s for 10^5 places.
2. ``relnav show`` of a 10^5-place building and of a 10^5-place star (one hub,
   every other place a room on it), in this process, against reading the file.
   ``World.neighbours`` used to scan every door (quadratic in places); it is
   indexed now.
3. whole commands in subprocesses: ``relnav generate --places 10^5``, then
   ``relnav show`` and ``relnav solve --json`` of its file; ratios against the
   generate command.  Target (issue 15): solve <= 3x generate.  The in-process
   split of the solve command (read, ground, value iteration, answer) shows
   where the rest goes.

What the profiles showed (cProfile on the Python side, SWI-Prolog's
``profile/1`` on the reader), for the 10^5-place file of 404,620 facts, before
the bulk path: 17 s of CPU, of which reading in Prolog 2.9 s (read_term/3 with
term positions 55 %, writing every clause's text with format/3 12 %), encoding
all 404,620 terms and texts as one 39 MB JSON answer 4.9 s, decoding it in
Python 8.7 s (1.2 M ``json_term_hook`` calls building ``Compound`` tuples),
then per-fact type checks and ``World.from_facts`` 4.4 s.  Bare ``read_term/3``
over the file costs 0.4 s.  The bulk path (``relnav_world:read_world_file/4``)
checks the facts in Prolog as they are read, formats a term only to report it,
and hands back 14 tab-joined columns (one JSON string each); Python splits them
and builds the World.  Its profile on the same file (CPU, on the shared
machine): bare read_term/3 0.6 s; the reader's own work per clause (windows,
positions, the bounds walk, the clause checks) 1.1 s; the world checks 0.6 s
per fact plus 0.35 s sorting and joining the columns; Python 1.0 s (splitting,
dicts, the World's own checks 0.35 s).  What is left is spread over some 25
small calls per clause; none dominates.  ``relnav solve --json`` on the same
file spends, besides reading: ``load_world`` (the world into a Prolog module,
0.9 s), grounding and value iteration (the mdp part, the largest share), and
writing the JSON answer with ``indent=2`` (about 1 s).

Run:  .venv/bin/python bench/bench_world.py [--quick]
"""
from __future__ import annotations

import argparse
import contextlib
import io
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def _timed(fn, *args, **kw):
    t = time.perf_counter()
    out = fn(*args, **kw)
    return out, time.perf_counter() - t


def _timed_cpu(fn, *args, **kw):
    """Result, wall seconds and CPU seconds of this process (Prolog runs in it too)."""
    t, c = time.perf_counter(), time.process_time()
    out = fn(*args, **kw)
    return out, time.perf_counter() - t, time.process_time() - c


def bench_read(sizes, tmp: Path) -> dict[int, Path]:
    from relnav.bridge import get_engine
    from relnav.buildings.generator import generate_building
    from relnav.files import write_atomic
    from relnav.loading import read_world

    get_engine()
    print("\n== read and check a world file vs generate + write it (in-process)")
    print(f"{'places':>8} {'facts':>8} {'generate+write s':>17} {'read s':>8} {'read/generate':>14}"
          f" {'cpu: generate':>14} {'read':>6} {'ratio':>6}")
    files = {}
    for n in sizes:
        path = tmp / f"building_{n}.pl"

        def make():
            w = generate_building(n, seed=1)
            write_atomic(path, w.to_prolog())
            return w

        w, tg, cg = _timed_cpu(make)
        r, tr, cr = _timed_cpu(read_world, path)
        assert r.labels == w.labels and set(r.edges) == set(w.edges) and r.floors == w.floors
        facts = sum(1 for line in path.read_text().splitlines() if line.endswith(")."))
        print(f"{n:>8} {facts:>8} {tg:>17.2f} {tr:>8.2f} {tr / tg:>14.2f}"
              f" {cg:>14.2f} {cr:>6.2f} {cr / cg:>6.2f}")
        files[n] = path
    return files


def _star(n: int, tmp: Path) -> Path:
    from relnav.files import write_atomic
    from relnav.world import World

    labels = {"hub": "hPass", "exit": "main"}
    labels.update({f"r{i}": "ro" for i in range(n - 2)})
    edges = tuple(("hub", p) for p in labels if p != "hub")
    return write_atomic(tmp / f"star_{n}.pl", World(f"star_{n}", labels, edges).to_prolog())


def bench_show(files: dict[str, Path]) -> None:
    from relnav.cli import build_parser
    from relnav.loading import read_world

    print("\n== relnav show (in-process, output discarded) vs reading the same file")
    print(f"{'world':>22} {'read s':>8} {'show s':>8} {'show/read':>10}")
    for label, path in files.items():
        _, tr = _timed(read_world, path)
        args = build_parser().parse_args(["show", str(path)])
        with contextlib.redirect_stdout(io.StringIO()):
            _, ts = _timed(args.func, args)
        print(f"{label:>22} {tr:>8.2f} {ts:>8.2f} {ts / tr:>10.2f}")


def _command(args: list[str]) -> float:
    exe = Path(sys.executable).with_name("relnav")
    cmd = [str(exe)] if exe.exists() else [sys.executable, "-m", "relnav.cli"]
    t = time.perf_counter()
    subprocess.run(cmd + args, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - t


def bench_commands(n: int, tmp: Path) -> None:
    from relnav.loading import read_world
    from relnav.mdp.solve import solve_world

    path = tmp / f"cmd_{n}.pl"
    print(f"\n== whole commands on a {n:,}-place building (subprocesses)")
    tg = _command(["generate", "--places", str(n), "--seed", "1", "--out", str(path)])
    tshow = _command(["show", str(path)])
    tsolve = _command(["solve", str(path), "--json"])
    print(f"{'command':>22} {'s':>8} {'/generate':>10}")
    for name, t in (("generate", tg), ("show", tshow), ("solve --json", tsolve)):
        print(f"{name:>22} {t:>8.2f} {t / tg:>10.2f}")
    print("  solve split in this process:")
    w, tr = _timed(read_world, path)
    sol, ts = _timed(solve_world, w)
    def answer():
        import json
        data = {"value": sol.place_values(), "optimal": sol.place_optimal()}
        return json.dumps(data)
    _, ta = _timed(answer)
    print(f"    read {tr:.2f} s, ground + value iteration {ts:.2f} s, answer {ta:.2f} s")


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="10^4 places only")
    a = ap.parse_args(argv)
    sizes = [10_000] if a.quick else [10_000, 100_000]
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        files = bench_read(sizes, tmp)
        n = sizes[-1]
        bench_show({f"building {n:,}": files[n], f"star {n:,}": _star(n, tmp)})
        bench_commands(n, tmp)


if __name__ == "__main__":
    main()
