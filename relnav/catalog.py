"""What a world contains, for listing and showing it, without starting Prolog for a
built-in world that was read before.

A world is read and validated by :func:`relnav.loading.read_world` (in bulk for a
plain file, one fact a line, else by the safe Prolog reader; starting the embedded
Prolog costs about half a second).  ``relnav worlds`` and ``relnav show`` need only the world's places, labels,
doors, floors and start, so for the built-in worlds the result of that read is kept
in a cache file keyed by a hash of the world file and of the reader's own sources:
any change to either is read again.  The cache lives in
``$RELNAV_CACHE_DIR``, else ``$XDG_CACHE_HOME/relnav``, else ``~/.cache/relnav``;
``RELNAV_CACHE_DIR=""`` turns it off, and a folder that cannot be written is skipped
silently.  Other world files are read every time.

:func:`world_data` returns a plain dict (JSON-able): ``name``, ``source``, ``labels``
{place: label}, ``edges`` [[a, b], ...] (each door once, sorted), ``floors``
{place: [floor, ...]}, ``start`` and ``goal_label``.
"""
from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent
WORLDS_DIR = _PACKAGE / "worlds"
#: Sources whose change invalidates the cache: the reader, the world type, the Prolog reader.
_READER_SOURCES = (_PACKAGE / "loading.py", _PACKAGE / "world.py", _PACKAGE / "world_lines.py",
                   _PACKAGE / "catalog.py")


def builtin_names() -> list[str]:
    """Names of the built-in worlds (as :func:`relnav.loading.builtin_worlds`)."""
    return sorted(p.stem for p in WORLDS_DIR.glob("*.pl"))


def _builtin_file(spec: str) -> Path | None:
    p = Path(spec)
    if p.suffix == ".pl" and p.exists():
        return None                       # a file named like a world is that file
    f = WORLDS_DIR / f"{spec}.pl"
    return f if "/" not in spec and os.sep not in spec and f.exists() else None


def cache_dir() -> Path | None:
    """The cache folder, or ``None`` when caching is off."""
    env = os.environ.get("RELNAV_CACHE_DIR")
    if env is not None:
        return Path(env) if env else None
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "relnav"


def _reader_fingerprint() -> bytes:
    from . import __version__

    h = hashlib.sha256(__version__.encode())
    prolog_dir = _PACKAGE.parent / "prolog"
    try:
        import relnav.prolog as _p  # the installed location of the Prolog sources
        prolog_dir = Path(_p.__file__).resolve().parent
    except ImportError:  # pragma: no cover
        pass
    for f in (*_READER_SOURCES, prolog_dir / "relnav_read.pl", prolog_dir / "relnav_world.pl"):
        try:
            h.update(f.read_bytes())
        except OSError:
            h.update(b"?")
    return h.digest()


def to_data(world) -> dict:
    """The dict form of a :class:`~relnav.world.World` (see the module docstring)."""
    return {"name": world.name, "source": world.source, "labels": dict(sorted(world.labels.items())),
            "edges": [list(e) for e in world.edges],
            "floors": {p: list(f) for p, f in sorted(world.floors.items())},
            "start": world.start, "goal_label": world.goal_label}


def world_data(spec: str) -> dict:
    """The contents of world ``spec`` (a built-in name or a world file) as a dict."""
    builtin = _builtin_file(str(spec))
    folder = cache_dir() if builtin is not None else None
    if folder is None:
        return _read(spec)
    key = hashlib.sha256(_reader_fingerprint() + builtin.read_bytes()).hexdigest()[:24]
    cached = folder / f"world-{builtin.stem}-{key}.json"
    try:
        data = json.loads(cached.read_text(encoding="utf-8"))
        if data.get("name") is not None and "labels" in data:
            return {**data, "source": str(builtin)}
    except (OSError, ValueError):
        pass
    data = _read(spec)
    try:
        from .files import write_atomic

        folder.mkdir(parents=True, exist_ok=True)
        write_atomic(cached, json.dumps(data, sort_keys=True))
    except OSError:
        pass
    return data


def _read(spec: str) -> dict:
    from .loading import read_world

    return to_data(read_world(spec))


def neighbour_map(data: dict) -> dict[str, list[str]]:
    """Every place's neighbours (places one door away), sorted, from one pass over the doors."""
    out: dict[str, list[str]] = {p: [] for p in data["labels"]}
    for a, b in data["edges"]:
        out.setdefault(a, []).append(b)
        out.setdefault(b, []).append(a)
    for v in out.values():
        v.sort()
    return out

