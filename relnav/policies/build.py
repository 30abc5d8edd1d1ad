"""Regenerate the shipped default policy: ``python -m relnav.policies.build [OUT]``.

Learns a navigation policy from the optimal traces of
:func:`relnav.buildings.families.default_training_worlds` (seed 0) with the
default learner settings and writes it to ``relnav/policies/default.pl``
(or ``OUT``).  The same learner gives the same file.
"""
from __future__ import annotations

import sys
from pathlib import Path

from . import default_policy_path


def learn_default(seed: int = 0):
    """The default policy, learned afresh (a ``TreePolicy``)."""
    from relnav.buildings.families import default_training_worlds
    from relnav.navigation.treepolicy import learn_policy

    return learn_policy(default_training_worlds(seed=seed))


def build(out: str | Path | None = None, seed: int = 0) -> Path:
    """Learn the default policy and write it to ``out`` (default: the shipped file)."""
    out = Path(out) if out is not None else default_policy_path()
    return learn_default(seed).save(out)


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    path = build(argv[0] if argv else None)
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
