"""Benchmark: reading and checking world files, ``relnav show`` and ``relnav solve`` (issues 12, 15).

Rows, each with its baseline measured in the same run (the machine is shared
with other work, so absolute times are rough and the ratios are what holds):

1. read and check a generated world file of 10^4 and 10^5 places
   (``relnav.loading.read_world``: every world check, the
   :class:`~relnav.world.World`; a plain file takes the bulk path of
   ``relnav.world_lines``) against generating the same building and writing
   its file (``generate_building`` + ``World.to_prolog`` + write), and the
   safe Prolog reader on the same file (``read_world(plain=False)``, the path
   of every file that is not plain), in this process.  Target (issue 15):
   read <= 2 s for 10^5 places.
2. ``relnav show`` of a 10^5-place building and of a 10^5-place star (one hub,
   every other place a room on it), in this process, against reading the file.
   ``World.neighbours`` used to scan every door (quadratic in places); it is
   indexed now.
3. whole commands in subprocesses: ``relnav generate --places 10^5``, then
   ``relnav show`` and ``relnav solve --json`` of its file; wall and CPU
   seconds (the children's user + system time) and their ratios against the
   generate command.  Target (issue 15): solve <= 3x generate.  The in-process
   split of the solve command (read, ground, value iteration, answer) shows
   where the rest goes.

What the profiles showed (cProfile and line_profiler on the Python side,
SWI-Prolog's ``profile/1`` on the reader), for the 10^5-place file of 404,620
facts.  The safe Prolog reader (``relnav_world:read_world_file/4``, which
every file that is not plain still takes) costs 5.5-5.8 s of CPU: bare
read_term/3 0.6 s; the reader's own work per clause (windows, positions, the
bounds walk, the clause checks) 1.1 s; the world checks 0.6 s plus 0.35 s
sorting and joining the columns; the bridge answer and Python 1.0 s; what is
left is spread over some 25 small calls per clause.  No single cost
dominates, so the plain path (``relnav.world_lines``) avoids the per-clause
machinery instead: the lines are sorted (30 ms), so the lines of each fact
name are one slice; one regular expression per fact name splits its slice
into argument columns (0.2 s for all 404,620 lines); the world checks run on
the columns with set and dict operations (0.15 s); building the World's
dicts and tuples is the rest (0.4 s).  Python's cyclic garbage collector,
walking the growing heap while 10^6 small objects are made, cost another
third; the reader turns it off while it builds the columns.  Result: about
1 s of CPU, 0.7-0.9x generating the same building.

``relnav solve --json`` on the same file spends, besides reading: start-up
(interpreter, numpy/scipy, Prolog and its modules, about 1 s), ``load_world``
(the world into a Prolog module, 0.75 s), grounding and value iteration (see
bench_mdp.py), the report (0.2 s) and ``json.dump`` with ``indent=2``
(0.3 s timed plainly; cProfile's figure of 4 s is its own overhead on the
pure-Python indenting encoder).

``relnav show`` lists each place's neighbours from one pass over the doors
(``relnav.catalog.neighbour_map``); a scan of every door per place makes it
quadratic, 565 s on 10^5 places here.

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
    print("\n== read and check a world file vs generate + write it, and vs the Prolog reader "
          "(in-process)   [wall s / CPU s]")
    print(f"{'places':>8} {'facts':>8} {'generate+write':>15} {'read':>12} {'Prolog reader':>14}"
          f" {'read/generate':>14} {'read/Prolog':>12}  (CPU ratios)")
    files = {}
    for n in sizes:
        path = tmp / f"building_{n}.pl"

        def make():
            w = generate_building(n, seed=1)
            write_atomic(path, w.to_prolog())
            return w

        w, tg, cg = _timed_cpu(make)
        r, tr, cr = _timed_cpu(read_world, path)
        p, tp, cp = _timed_cpu(read_world, path, plain=False)
        assert r == p and r.labels == w.labels and set(r.edges) == set(w.edges) and r.floors == w.floors
        facts = sum(1 for line in path.read_text().splitlines() if line.endswith(")."))
        target = "   (target: read <= 2 s)" if n == 100_000 else ""
        print(f"{n:>8} {facts:>8} {tg:>7.2f}/{cg:<7.2f} {tr:>5.2f}/{cr:<6.2f} {tp:>6.2f}/{cp:<7.2f}"
              f" {cr / cg:>14.2f} {cr / cp:>12.2f}{target}")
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


def _command(args: list[str]) -> tuple[float, float]:
    """Wall and CPU seconds (user + system of the child) of one relnav command."""
    import resource

    exe = Path(sys.executable).with_name("relnav")
    cmd = [str(exe)] if exe.exists() else [sys.executable, "-m", "relnav.cli"]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    subprocess.run(cmd + args, check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def bench_commands(n: int, tmp: Path) -> None:
    import json

    from relnav.loading import read_world
    from relnav.mdp.report import solution_data
    from relnav.mdp.solve import solve_world

    path = tmp / f"cmd_{n}.pl"
    print(f"\n== whole commands on a {n:,}-place building (subprocesses)")
    tg = _command(["generate", "--places", str(n), "--seed", "1", "--out", str(path)])
    tshow = _command(["show", str(path)])
    tsolve = _command(["solve", str(path), "--json"])
    print(f"{'command':>22} {'wall s':>8} {'CPU s':>8} {'/generate wall':>15} {'CPU':>6}")
    for name, (t, c) in (("generate", tg), ("show", tshow), ("solve --json", tsolve)):
        target = "   (target <= 3)" if name == "solve --json" else ""
        print(f"{name:>22} {t:>8.2f} {c:>8.2f} {t / tg[0]:>15.2f} {c / tg[1]:>6.2f}{target}")
    print("  solve split in this process [CPU s]:")
    w, _, cr = _timed_cpu(read_world, path)
    sol, _, cs = _timed_cpu(solve_world, w)
    data, _, cd = _timed_cpu(solution_data, w.name, sol)
    _, _, cj = _timed_cpu(json.dumps, data, indent=2, ensure_ascii=False)
    print(f"    read {cr:.2f}, ground + solve {cs:.2f}, report {cd:.2f}, JSON {cj:.2f}; the rest of "
          f"the command (about {tsolve[1] - cr - cs - cd - cj:.1f}) is start-up")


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
