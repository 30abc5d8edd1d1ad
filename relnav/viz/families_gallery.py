"""A picture of every building family: ``python -m relnav.viz.families_gallery OUT_DIR``.

Writes ``OUT_DIR/<family>.png`` for every family of
:data:`relnav.buildings.families.FAMILIES`: a building of
:data:`GALLERY_PLACES` places (seed :data:`GALLERY_SEED`, the family's
default floors) with the optimal path and uninformed LRTA*'s path from the
building's start, and, with ``--policy FILE``, the policy's path too.
The pictures in ``docs/families/`` are made by
``python -m relnav.viz.families_gallery docs/families --policy default``.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

GALLERY_PLACES = 30
GALLERY_SEED = 1


def gallery(out_dir: str | Path, *, policy=None, places: int = GALLERY_PLACES, seed: int = GALLERY_SEED,
            fmt: str = ".png") -> list[Path]:
    """Draw every family into ``out_dir``; returns the written files."""
    from relnav.buildings.families import FAMILIES, generate_family

    from .draw import plot_world
    from .runs import run_methods

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    methods = ["optimal", "policy", "lrta"] if policy is not None else ["optimal", "lrta"]
    written = []
    for name, fam in FAMILIES.items():
        w = generate_family(name, places=places, seed=seed)
        runs = run_methods(w, methods, w.start, policy=policy, seed=0)
        paths = {m: r.path for m, r in runs.items()}
        written.append(plot_world(w, out_dir / f"{name}{fmt}", paths, title=fam.doc))
    return written


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m relnav.viz.families_gallery", description=__doc__.splitlines()[0])
    ap.add_argument("out_dir")
    ap.add_argument("--policy", default=None,
                    help="policy file whose path is drawn too ('default': the shipped default policy)")
    args = ap.parse_args(argv)
    policy = None
    if args.policy is not None:
        from relnav.navigation.runs import load_policy_file

        spec = args.policy
        if spec == "default":
            from relnav.policies import default_policy_path

            spec = str(default_policy_path())
        policy = load_policy_file(spec)
    for p in gallery(args.out_dir, policy=policy):
        print(f"wrote {p}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
