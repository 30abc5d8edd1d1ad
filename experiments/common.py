"""Shared helpers of the experiment drivers: seeding, a process pool with a
progress bar, statistics, the learned-policy factory, and result writing.

Seeding.  Every random quantity of an experiment is drawn from a numpy
``Generator`` built by :func:`rng` / :func:`derive_seed` from the experiment
seed and a tuple of integers naming the quantity (e.g. ``(fold, restart)``),
so results do not depend on the order in which tasks run or on ``jobs``.

Processes.  :func:`pool_map` runs tasks in worker processes started with the
``spawn`` context (each worker imports relnav afresh and builds its own
embedded Prolog on first use; pyswip embeds one Prolog per process and an
engine must never cross a ``fork``), or on a Dask distributed cluster (a
``scheduler`` argument, or :func:`use_scheduler` around the experiment).
With ``jobs <= 1`` and no scheduler tasks run in the calling process.
Results come back in task order.

Policies.  A *policy reference* is what crosses process boundaries: a path
(``str``) of a saved learned policy file, or a picklable policy object (a
hand-written policy).  :func:`learn_policy` learns one and returns
``(policy, info)``; :func:`policy_ref` saves it; :func:`load_policy` turns a
reference back into a policy, cached per process.

Statistics.  :func:`mean_sd` and :func:`welch` are :mod:`relnav.stats`'.

Writing.  :func:`write_text`, :func:`write_json` and :func:`save_figure`
write atomically (a temporary file in the same directory is renamed).
"""
from __future__ import annotations

import contextlib
import json
import math
import os
import sys
import threading
import time
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor, as_completed
from pathlib import Path
from typing import Any, Callable, Iterable, Sequence

import numpy as np

from relnav.stats import mean_sd, welch  # noqa: F401  (the drivers' statistics)

# -- seeding ---------------------------------------------------------------------------------


def derive_seed(seed: int, *key: int) -> int:
    """A 63-bit integer seed derived from ``seed`` and the integers ``key``."""
    ss = np.random.SeedSequence([int(seed) & 0xFFFFFFFF, *[int(k) & 0xFFFFFFFF for k in key]])
    return int(ss.generate_state(1, dtype=np.uint64)[0]) >> 1


def rng(seed: int, *key: int) -> np.random.Generator:
    """A numpy Generator for the quantity named ``key`` of an experiment seeded ``seed``."""
    return np.random.default_rng(derive_seed(seed, *key))


# -- processes -------------------------------------------------------------------------------


#: The scheduler :func:`pool_map` uses when none is passed (see :func:`use_scheduler`).
_SCHEDULER: list = [None]


@contextlib.contextmanager
def use_scheduler(scheduler):
    """``with use_scheduler("tcp://host:8786"): ...`` -- every :func:`pool_map` inside runs its
    tasks on that Dask distributed scheduler (an address, a ``distributed.Client`` or a
    cluster object such as ``LocalCluster``); ``None`` means local processes."""
    old = _SCHEDULER[0]
    _SCHEDULER[0] = scheduler
    try:
        yield scheduler
    finally:
        _SCHEDULER[0] = old


def pool_map(fn: Callable[[Any], Any], tasks: Sequence[Any], *, jobs: int = 1, desc: str = "",
             progress: bool | None = None, scheduler: Any = None) -> list[Any]:
    """``[fn(t) for t in tasks]``, spread over ``jobs`` spawned processes or a Dask cluster.

    The one interface of experiment jobs.  ``fn`` must be a module-level
    function (picklable by name) and tasks and results picklable; results come
    back in task order, so (every random choice being drawn from the task)
    they are the same whatever runs them.  ``scheduler`` (default: the one set
    by :func:`use_scheduler`, else none) is a Dask distributed scheduler
    address, a ``distributed.Client`` or a cluster object: the tasks then run
    on its workers (``jobs`` is ignored; each worker process runs relnav
    tasks one at a time on one thread of its own, since an embedded Prolog
    must stay on one thread); relnav must be installed on the workers.
    ``progress=None``: the bar (stderr) is shown when :mod:`relnav.progress` is on
    (the command line switches it on for a terminal, off with ``--quiet``).
    """
    from tqdm import tqdm

    from relnav import progress as _progress

    tasks = list(tasks)
    if scheduler is None:
        scheduler = _SCHEDULER[0]
    disable = not (_progress.enabled() if progress is None else progress)
    bar = tqdm(total=len(tasks), desc=desc, unit="task", disable=disable, leave=False,
               dynamic_ncols=True)
    try:
        if scheduler is not None and tasks:
            return _dask_map(fn, tasks, scheduler, bar)
        if jobs <= 1 or len(tasks) <= 1:
            out = []
            for t in tasks:
                out.append(fn(t))
                bar.update(1)
            return out
        import multiprocessing as mp

        results: list[Any] = [None] * len(tasks)
        with ProcessPoolExecutor(max_workers=min(jobs, len(tasks)),
                                 mp_context=mp.get_context("spawn")) as ex:
            futs = {ex.submit(fn, t): i for i, t in enumerate(tasks)}
            for f in as_completed(futs):
                results[futs[f]] = f.result()
                bar.update(1)
        return results
    finally:
        bar.close()


def _dask_map(fn, tasks: list, scheduler, bar) -> list:
    try:
        import distributed
    except ImportError:
        from relnav.errors import InputError

        raise InputError("running jobs on a Dask cluster needs the 'dask' extra: "
                         "pip install 'relnav[dask]'") from None
    own = not isinstance(scheduler, distributed.Client)
    client = distributed.Client(scheduler, set_as_default=False) if own else scheduler
    try:
        futs = client.map(_on_worker, [fn] * len(tasks), tasks, pure=False)
        index = {f.key: i for i, f in enumerate(futs)}
        results: list[Any] = [None] * len(tasks)
        for f in distributed.as_completed(futs, loop=client.loop):
            results[index[f.key]] = f.result()
            bar.update(1)
        return results
    finally:
        if own:
            client.close()


_WORKER_THREAD: list = []
_WORKER_LOCK = threading.Lock()


def _on_worker(fn, task):
    """Run ``fn(task)`` on this process's one relnav thread (Prolog must not change threads)."""
    with _WORKER_LOCK:
        if not _WORKER_THREAD or _WORKER_THREAD[0][0] != os.getpid():
            _WORKER_THREAD[:] = [(os.getpid(), ThreadPoolExecutor(1, thread_name_prefix="relnav"))]
        ex = _WORKER_THREAD[0][1]
    return ex.submit(fn, task).result()


def default_jobs() -> int:
    """The number of usable cores (at least 1)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - non-Linux
        return max(1, os.cpu_count() or 1)


class Timer:
    """``with Timer() as t: ...``; ``t.seconds`` afterwards."""

    def __enter__(self) -> "Timer":
        self.t0 = time.perf_counter()
        self.seconds = 0.0
        return self

    def __exit__(self, *exc) -> None:
        self.seconds = time.perf_counter() - self.t0


# -- statistics ----------------------------------------------------------------------------
# (mean_sd and welch come from relnav.stats, imported above)


def fmt_ms(mean: float | None, sd: float | None, digits: int = 2) -> str:
    """``"m ± s"`` or ``"-"``."""
    if mean is None:
        return "-"
    return f"{mean:.{digits}f} ± {sd:.{digits}f}"


def normalised_success(opt: Sequence[float], steps: Sequence[float], reached: Sequence[bool],
                       budgets: Sequence[int]) -> list[float]:
    """The paper's normalised success rate ``(1/N) Σ (l*/l_i)·r_i^j`` for every budget ``j``.

    ``r_i^j`` is 1 when run ``i`` reached the goal within ``j`` steps.  A run
    with ``l_i = 0`` (start at the goal) counts ``1``.
    """
    opt = np.asarray(opt, dtype=float)
    steps = np.asarray(steps, dtype=float)
    reached = np.asarray(reached, dtype=bool)
    if opt.size == 0:
        return [0.0 for _ in budgets]
    ratio = np.where(steps > 0, opt / np.maximum(steps, 1), 1.0)
    return [float(np.mean(ratio * (reached & (steps <= j)))) for j in budgets]


# -- policies --------------------------------------------------------------------------------

def learn_policy(worlds, traces=None, **params) -> tuple[Any, dict]:
    """Learn a navigation policy from ``worlds`` (their optimal traces) or from ``traces``
    (:func:`relnav.navigation.treepolicy.learn_policy`).

    Returns ``(policy, info)``: ``info["kind"]`` is ``"learned"``, ``info["seconds"]``
    the learning time and ``info["examples"]`` the number of decisions learned from
    (``None`` when learning from ``worlds``).
    """
    from relnav.navigation.treepolicy import learn_policy as learn

    t0 = time.perf_counter()
    n_examples = sum(len(t.steps) for t in traces) if traces is not None else None
    pol = learn(list(worlds), traces=traces, **params)
    return pol, {"kind": "learned", "seconds": time.perf_counter() - t0, "examples": n_examples}


def policy_ref(policy, path: Path) -> Any:
    """A reference to ``policy`` that can cross processes: the saved file's path
    (learned policies) or the object itself (hand-written policies, which pickle)."""
    save = getattr(policy, "save", None)
    if callable(save):
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        save(path)
        return str(path)
    return policy


_POLICY_CACHE: dict[str, Any] = {}


def load_policy(ref) -> Any:
    """The policy behind a reference from :func:`policy_ref` (files cached per process)."""
    if not isinstance(ref, (str, Path)):
        return ref
    from relnav.navigation.runs import load_policy_file

    key = str(ref)
    if key not in _POLICY_CACHE:
        _POLICY_CACHE[key] = load_policy_file(key)
    return _POLICY_CACHE[key]


def policy_text(policy) -> str | None:
    """The program text of a learned policy (its ``text``); ``None`` for hand-written policies."""
    text = getattr(policy, "text", None)
    return text if isinstance(text, str) else None


# -- writing ---------------------------------------------------------------------------------


def _atomic_write(path: Path, data: bytes) -> None:
    from relnav.files import write_atomic

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(path, data)


def write_text(path: Path, text: str) -> Path:
    """Write ``text`` (UTF-8) atomically."""
    _atomic_write(Path(path), text.encode("utf-8"))
    return Path(path)


def _jsonable(x: Any) -> Any:
    if isinstance(x, dict):
        return {str(k): _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, (np.floating, float)):
        x = float(x)
        return x if math.isfinite(x) else None
    if isinstance(x, np.bool_):
        return bool(x)
    if isinstance(x, np.ndarray):
        return _jsonable(x.tolist())
    if isinstance(x, Path):
        return str(x)
    return x


def write_json(path: Path, obj: Any) -> Path:
    """Write ``obj`` as indented JSON atomically (numpy values converted, NaN -> null)."""
    return write_text(path, json.dumps(_jsonable(obj), indent=2, ensure_ascii=False) + "\n")


def save_figure(fig, path: Path, dpi: int = 120) -> Path:
    """Save a matplotlib figure as PNG atomically and close it."""
    import io

    import matplotlib.pyplot as plt

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, bbox_inches="tight")
    plt.close(fig)
    _atomic_write(Path(path), buf.getvalue())
    return Path(path)


def pyplot():
    """matplotlib.pyplot with the headless Agg backend."""
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    return plt


def md_table(header: Sequence[str], rows: Iterable[Sequence[Any]]) -> str:
    """A GitHub-Markdown table."""
    lines = ["| " + " | ".join(map(str, header)) + " |",
             "|" + "|".join("---" for _ in header) + "|"]
    for r in rows:
        lines.append("| " + " | ".join(str(c) for c in r) + " |")
    return "\n".join(lines)


def strip_timing(obj: Any) -> Any:
    """``obj`` without its ``"timing"`` entries (for determinism checks)."""
    if isinstance(obj, dict):
        return {k: strip_timing(v) for k, v in obj.items() if k != "timing"}
    if isinstance(obj, list):
        return [strip_timing(v) for v in obj]
    return obj
