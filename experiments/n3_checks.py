"""N3's checks of an exported Botworld T-R program: run by the T-R interpreter, and its
regression property checked in Prolog against an empirical action model."""
from __future__ import annotations

import re
from pathlib import Path
from typing import Callable

from relnav.errors import RelnavError
from relnav.rl import botworld_rl as br

EVAL_SEED_BASE = 1_000_000


def botworld():
    """A fresh Botworld."""
    from relnav.sim.botworld import Botworld
    return Botworld()


def run_in_interpreter(program: str, seeds, max_steps: int, policy) -> dict:
    """Run the exported program with :mod:`relnav.tr.interpreter` from ``seeds``.

    A program the T-R loader or Prolog rejects (a :class:`~relnav.errors.RelnavError`: a
    malformed rule, a resource limit) is a result of the experiment and is reported
    (``available: False`` and the reason); any other exception is a bug and propagates."""
    try:
        return run_program_on_botworld(program, seeds, max_steps, policy=policy)
    except RelnavError as e:
        return {"available": False, "reason": f"{type(e).__name__}: {e}"}


def prolog_regression(program: str, model: str, workdir: Path) -> dict:
    """:func:`relnav.rl.regression.prolog_check` of ``program`` against ``model`` (text); a
    :class:`~relnav.errors.RelnavError` is reported as for :func:`run_in_interpreter`."""
    from relnav.rl.regression import prolog_check
    try:
        return prolog_check(program, model, workdir)
    except RelnavError as e:
        return {"available": False, "reason": f"{type(e).__name__}: {e}"}


def run_program_on_botworld(text: str, seeds, max_ticks: int = 1000, workdir=None,
                            policy: Callable | None = None) -> dict:
    """The N3 check: an exported nine-input program run by the interpreter on Botworld."""
    from relnav.rl.tr_run import run_program

    m = re.search(r"tr_program\(([^)]+)\)", text)
    if m is None:
        raise ValueError("the exported program declares no tr_program/1")
    return run_program(text, m.group(1), botworld(), br.nilsson_features, br.FEATURE_NAMES, seeds,
                       policy=policy, max_ticks=max_ticks, binary=True)
