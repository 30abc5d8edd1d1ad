"""Progress of long work: one switch and two helpers, so that library code never prints.

Library code reports progress by wrapping what it loops over::

    for start in progress.track(starts, desc="traces", unit="start"):
        ...

or, when the loop is not one iterable, with a bar it advances itself::

    with progress.bar(total=n, desc="compare", unit="run") as advance:
        ...; advance(1)

Nothing is shown unless the command line switched progress on with
:func:`configure` -- and then only on stderr, only when stderr is a terminal,
with the time left (tqdm).  Off is the default, so library users and worker
processes (which start with a fresh interpreter) stay silent.
"""
from __future__ import annotations

import sys
from contextlib import contextmanager
from typing import Callable, Iterable, Iterator, TypeVar

T = TypeVar("T")

_enabled = False


def configure(*, quiet: bool = False, force: bool | None = None) -> bool:
    """Switch progress bars on (unless ``quiet``) when stderr is a terminal; ``force``
    overrides the terminal test.  Returns whether bars are now shown."""
    global _enabled
    if quiet:
        _enabled = False
    else:
        _enabled = bool(sys.stderr.isatty() if force is None else force)
    return _enabled


def enabled() -> bool:
    """Whether progress bars are shown."""
    return _enabled


def _tqdm(total, desc: str, unit: str, leave: bool):
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, unit=unit, leave=leave, dynamic_ncols=True,
                file=sys.stderr, disable=not _enabled)


def track(items: Iterable[T], *, desc: str = "", total: int | None = None, unit: str = "it",
          leave: bool = False) -> Iterator[T]:
    """``items``, advancing a progress bar (when shown) by one per item."""
    if not _enabled:
        yield from items
        return
    if total is None:
        try:
            total = len(items)  # type: ignore[arg-type]
        except TypeError:
            total = None
    bar = _tqdm(total, desc, unit, leave)
    try:
        for x in items:
            yield x
            bar.update(1)
    finally:
        bar.close()


@contextmanager
def bar(*, total: int | None, desc: str = "", unit: str = "it",
        leave: bool = False) -> Iterator[Callable[[int], None]]:
    """A progress bar of ``total`` steps; yields ``advance(n=1)``."""
    if not _enabled:
        yield lambda n=1: None
        return
    b = _tqdm(total, desc, unit, leave)
    try:
        yield lambda n=1: b.update(n)
    finally:
        b.close()
