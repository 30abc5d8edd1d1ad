"""Writing output files so that nothing is ever half-written.

Every file relnav writes goes through :func:`write_atomic` (or :func:`atomic_open` for
writers that want a file object): the data goes to a temporary file in the target's
directory, which is then renamed over the target, so readers see the old file or the
whole new one, never a part.

* A symbolic link as the target is followed: the link's target is replaced and the
  link stays a link.
* Any failure (a full disk, an exception of the writer) removes the temporary file.
* Problems with the path itself are :class:`~relnav.errors.InputError` naming the path
  the user gave: a directory, a missing folder, a folder that is a file, a place where
  files cannot be created (``/proc``), or an existing target that is not a regular file
  (a device or a FIFO, which a rename would replace).

:func:`check_output` runs the same path checks up front, so that a command can refuse a
bad ``--out`` before it spends minutes computing what it would write there.
"""
from __future__ import annotations

import errno
import os
import stat
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import IO, Iterator

from .errors import InputError


def read_text(path: str | os.PathLike, what: str = "the file") -> str:
    """The text of the UTF-8 file ``path``, a leading byte-order mark dropped.

    :class:`InputError` naming the file when it cannot be read (``cannot read WHAT:
    REASON``), and the line of the first byte that is not UTF-8 (``not UTF-8 text (byte
    0xff at offset N)``)."""
    p = str(path)
    try:
        raw = Path(p).read_bytes()
    except OSError as exc:
        raise InputError(f"cannot read {what}: {exc.strerror}", path=p) from None
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise InputError(f"not UTF-8 text (byte {raw[exc.start]:#04x} at offset {exc.start}): {what} "
                         "must be UTF-8", path=p, line=raw.count(b"\n", 0, exc.start) + 1) from None


def _target(path: Path) -> Path:
    """The file a write to ``path`` must replace: symlinks followed (also dangling ones)."""
    if path.is_symlink():
        return Path(os.path.realpath(path))
    return path


def check_output(path: str | os.PathLike, *, what: str = "output file") -> Path:
    """``path`` as a :class:`Path` if a file can be written there, else :class:`InputError`
    naming ``path`` (see the module docstring for the checks)."""
    given = Path(path)
    if str(path) == "":
        raise InputError(f"empty {what} name")
    target = _target(given)
    link = f" (a link to {target})" if target != given else ""
    try:
        st = os.stat(target)
    except FileNotFoundError:
        st = None
    except OSError as exc:
        raise InputError(f"cannot write the {what}{link}: {exc.strerror}", path=str(given)) from None
    if st is not None:
        if stat.S_ISDIR(st.st_mode):
            raise InputError(f"is a directory{link}; give the name of the {what}", path=str(given))
        if not stat.S_ISREG(st.st_mode):
            raise InputError(f"is not a regular file{link}; relnav replaces files, not devices, "
                             f"FIFOs or sockets", path=str(given))
    parent = target.parent if str(target.parent) else Path(".")
    if not parent.exists():
        raise InputError(f"the folder {parent} of the {what}{link} does not exist", path=str(given))
    if not parent.is_dir():
        raise InputError(f"{parent} is not a folder, so the {what}{link} cannot be created in it",
                         path=str(given))
    if not os.access(parent, os.W_OK | os.X_OK):
        raise InputError(f"no permission to create files in {parent}{link}", path=str(given))
    try:  # the only sure test (permissions say nothing for root, or on /proc)
        fd, probe = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=str(parent))
    except OSError as exc:
        raise InputError(f"cannot create files in {parent}{link}: {exc.strerror}", path=str(given)) from None
    os.close(fd)
    os.unlink(probe)
    return given


def write_atomic(path: str | os.PathLike, data: str | bytes) -> Path:
    """Write ``data`` (text as UTF-8) to ``path`` atomically; returns ``path``.

    The file gets the permissions a plain ``open(path, "w")`` would give it (0666 less
    the umask) when it is new, and keeps its permissions when it is replaced.
    """
    raw = data.encode("utf-8") if isinstance(data, str) else data
    with atomic_open(path, "wb") as fh:
        fh.write(raw)
    return Path(path)


@contextmanager
def atomic_open(path: str | os.PathLike, mode: str = "w", *, encoding: str | None = "utf-8",
                newline: str | None = None) -> Iterator[IO]:
    """A file object whose contents replace ``path`` when the block ends without an error.

    ``mode`` is ``"w"`` (text) or ``"wb"``.  An exception in the block, or a failure to
    write or rename, removes the temporary file and leaves ``path`` as it was.
    """
    if mode not in ("w", "wb"):
        raise ValueError(f"atomic_open mode must be 'w' or 'wb', not {mode!r}")
    given = check_output(path)
    target = _target(given)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=str(target.parent))
    except OSError as exc:
        raise InputError(f"cannot create a file in {target.parent}: {exc.strerror}",
                         path=str(given)) from None
    try:
        kw = {} if mode == "wb" else {"encoding": encoding, "newline": newline}
        with os.fdopen(fd, mode, **kw) as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        try:
            os.chmod(tmp, stat.S_IMODE(os.stat(target).st_mode))
        except FileNotFoundError:
            os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, target)
    except BaseException as exc:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        if isinstance(exc, OSError) and exc.errno in (errno.ENOSPC, errno.EDQUOT, errno.EROFS,
                                                      errno.EACCES, errno.EPERM, errno.EISDIR,
                                                      errno.EXDEV, errno.EIO):
            raise InputError(f"cannot write: {exc.strerror}", path=str(given)) from None
        raise


def make_output_dir(path: str | os.PathLike, *, what: str = "output folder") -> Path:
    """Create the folder ``path`` (its parent must exist); an existing folder is fine."""
    given = Path(path)
    target = _target(given)
    if target.exists() and not target.is_dir():
        raise InputError(f"exists and is not a folder; the {what} must be one", path=str(given))
    parent = target.parent if str(target.parent) else Path(".")
    if not parent.is_dir():
        raise InputError(f"the folder {parent} of the {what} does not exist", path=str(given))
    try:
        target.mkdir(exist_ok=True)
    except OSError as exc:
        raise InputError(f"cannot create the {what}: {exc.strerror}", path=str(given)) from None
    if not os.access(target, os.W_OK | os.X_OK):
        raise InputError(f"no permission to create files in the {what}", path=str(given))
    return given


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
