"""Benchmark: ``relnav tilde`` on a 400-example set, start-up against its floor.

    python bench/bench_startup.py [--examples 400] [--runs 5]

Issue 15's row: ``relnav tilde`` on ACE's Bongard set took 1.40 s of wall time for
0.20 s of induction; the target is <= 0.5 s wall, "start-up paid once; induction
as now".  The set here is the synthetic Bongard set in ACE's key layout
(``relnav.tilde.synth.ace_bongard``) with ``--examples`` examples.  Every
figure is the best of ``--runs`` fresh processes, as wall time and as CPU time
(user + system of the child): the machine is shared (2 cores, several users), so
wall times are inflated by load and the CPU times are the ones to compare.  The
baselines, measured in the same run, are the floor any relnav command stands
on: a bare Python (``python -c pass``) and a bare embedded SWI-Prolog
(``import pyswip``, which boots Prolog).

Where the start-up went (``python -X importtime`` and CPU time per phase, the
phase table below), at 1.4 s: the command line imported every subcommand's module
to register its options, and with them numpy and networkx, about 0.2 s CPU (the
command line now registers lazily: row "import relnav.cli + register
subcommands"); the engine consulted all of relnav's Prolog modules, about 0.1 s
CPU: loading library(http/json) (now gone from the bridge, which writes its JSON
itself), library(sandbox) (the safe reader's, about 0.035 s) and
library(readutil) (relnav_world's, about 0.015 s), and compiling relnav's clauses
(a third of the rest).  Now the engine loads only the core modules at start, the
others when a call first names them, and loads them compiled (``.qlf``, cached
per source and SWI-Prolog version).  The tilde modules import numpy (about
0.08 s); reading the knowledge base and writing the answer are the rest.

At 0.49 s (profiled again with ``profile/1`` on ``tilde_load_kb/5`` and
``python -X importtime``): reading the 11,338-fact knowledge base took 0.15 s
CPU.  A fifth of it formatted every fact's text, used only when an error names
a fact (now formatted for that fact only); another tenth turned every fact's
'$VAR' names back into variables, when almost every fact has none (a fact of
atomic arguments is now kept as read); the grouping of facts by example key
went through an AVL tree per fact (now one stable keysort).  That read is now
0.07-0.10 s.  The core modules loaded library(sandbox) (0.020 s) and
library(readutil) (0.018 s) at every start: the reader now reads files with
built-ins and loads sandbox on the first rule body it checks.  And where
``PYTHONDONTWRITEBYTECODE`` is set, the editable install compiled relnav's
modules from source in every process (0.01-0.05 s); ``make`` byte-compiles
them.  A thread importing numpy while Prolog reads was tried and gave nothing
(the import holds the interpreter lock).
"""
from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ISSUE_WALL_S = 1.40
TARGET_WALL_S = 0.5

#: ``relnav tilde`` through a parser that registers only the tilde commands: what the
#: command costs once the command line stops importing every other subcommand's module.
TILDE_ONLY = r"""
import argparse, sys
from relnav.tilde import cli
ap = argparse.ArgumentParser(prog="relnav")
sub = ap.add_subparsers(dest="command", required=True)
cli.add_parsers(sub)
args = ap.parse_args(sys.argv[1:])
sys.exit(int(args.func(args) or 0))
"""

PHASES = r"""
import json, sys, time
t = [time.process_time()]
import relnav.cli
relnav.cli.build_parser()
t.append(time.process_time())
from relnav.bridge.engine import boot_prolog
boot_prolog()
t.append(time.process_time())
from relnav.bridge import get_engine
get_engine()
t.append(time.process_time())
import relnav.tilde.cli, relnav.tilde.data, relnav.tilde.learner
t.append(time.process_time())
heavy = sorted({m.split('.')[0] for m in sys.modules} & {'numpy', 'scipy', 'networkx', 'matplotlib'})
print(json.dumps({"d": [b - a for a, b in zip(t, t[1:])], "heavy": heavy}))
"""


def _run(cmd: list[str], cwd: str | None = None) -> tuple[float, float, str]:
    """(wall s, CPU s of the child, stdout) of one fresh process."""
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    out = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, check=True).stdout
    wall = time.perf_counter() - t
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    return wall, cpu, out


def _best(cmd: list[str], runs: int, cwd: str | None = None) -> tuple[float, float, str]:
    res = [_run(cmd, cwd) for _ in range(runs)]
    return min(r[0] for r in res), min(r[1] for r in res), res[-1][2]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--examples", type=int, default=400)
    ap.add_argument("--runs", type=int, default=5)
    a = ap.parse_args(argv)

    from relnav.tilde import synth

    py = sys.executable
    relnav = str(Path(py).with_name("relnav"))
    cmd = [relnav] if os.path.exists(relnav) else [py, "-m", "relnav.cli"]
    with tempfile.TemporaryDirectory() as d:
        s = synth.write_dataset(d, f"bongard{a.examples}", synth.ace_bongard(a.examples, 0))
        rows = [("python -c pass", *_best([py, "-c", "pass"], a.runs)[:2]),
                ("SWI-Prolog booted by pyswip, no relnav module (the floor)",
                 *_best([py, "-c", "from relnav.bridge.engine import boot_prolog; boot_prolog()"],
                        a.runs)[:2]),
                ("relnav's engine: get_engine()",
                 *_best([py, "-c", "from relnav.bridge import get_engine; get_engine()"], a.runs)[:2])]
        wall, cpu, out = _best(cmd + ["tilde", str(s), "--json"], a.runs, cwd=d)
        info = json.loads(out)
        rows.append((f"relnav tilde ({info['examples']} examples, {info['facts']} facts)", wall, cpu))
        rows.append(("the same, registering only the tilde subcommands",
                     *_best([py, "-c", TILDE_ONLY, "tilde", str(s), "--json"], a.runs, cwd=d)[:2]))
        phases = [json.loads(_run([py, "-c", PHASES])[2]) for _ in range(a.runs)]
    floor_wall, floor_cpu = rows[1][1], rows[1][2]
    print(f"relnav tilde start-up, best of {a.runs} fresh processes each")
    print("| process | wall | x floor (wall) | CPU | x floor (CPU) |")
    print("|---|---:|---:|---:|---:|")
    for name, w, c in rows:
        print(f"| {name} | {w:.3f} s | {w / floor_wall:.1f} | {c:.3f} s | {c / floor_cpu:.1f} |")
    ind = float(info["induction_seconds"])
    wall, cpu = rows[3][1], rows[3][2]
    print(f"\nrelnav tilde: {wall:.2f} s wall (issue: {ISSUE_WALL_S:.2f} s; target <= {TARGET_WALL_S} s), "
          f"{cpu:.2f} s CPU; induction {ind:.3f} s, so start-up and output {wall - ind:.2f} s wall")
    names = ("import relnav.cli + register subcommands", "import pyswip (SWI-Prolog boot)",
             "consult relnav's Prolog modules", "tilde modules")
    best = [min(p["d"][i] for p in phases) for i in range(len(names))]
    print("\nCPU per start-up phase (in one process, best of runs)")
    print("| phase | CPU |")
    print("|---|---:|")
    for n, v in zip(names, best):
        print(f"| {n} | {v:.3f} s |")
    print(f"\nheavy libraries imported at start-up: {', '.join(phases[-1]['heavy']) or 'none'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
