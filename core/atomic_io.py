"""Atomic file writes: a reader (or a crash) sees the old file or the new one, never half of it.

Why: trees, demonstrations and reports are what the user recorded or learned; losing one to an
interrupted write is not acceptable. A write that fails (a full or read-only disk, a quota) leaves
the earlier file as it was and raises :class:`OutputWriteError`, one line naming the file and the
reason (exit 2: the place the user chose cannot take the file).
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterable
from pathlib import Path

from core.errors import BadInputError


class OutputWriteError(BadInputError, OSError):
    """An output file could not be written (ENOSPC, EROFS, EACCES, …); the earlier file is kept.

    Also an ``OSError`` (with the cause's ``errno`` and ``strerror``), so a caller that handles the
    operating system's errors handles it too.
    """

    def __str__(self) -> str:  # the one line, not OSError's "[Errno N] strerror"
        return str(self.args[0]) if self.args else ""


def _read_umask() -> int:
    umask = os.umask(0)
    os.umask(umask)
    return umask


#: The mode a plain ``open(path, "w")`` gives (mkstemp alone would make files private to the owner).
#: Read once at import: the umask is process-wide, so toggling it later could race other threads.
_FILE_MODE = 0o666 & ~_read_umask()


def atomic_write_bytes(path: str | os.PathLike[str], data: bytes, mode: int | None = None) -> None:
    atomic_write_chunks(path, (data,), mode)


def atomic_write_chunks(path: str | os.PathLike[str], chunks: Iterable[bytes], mode: int | None = None) -> None:
    """``path`` made of ``chunks`` in order, atomically (a large file need not be in memory at once).

    ``mode`` (e.g. ``0o600`` for a secret) is set before any byte is written, so the file is never
    readable by others, not even while it is being written; by default, what ``open`` would give.
    """
    target = Path(path)
    try:
        _write(target, chunks, mode)
    except OSError as exc:
        error = OutputWriteError(f"cannot write {target}: {exc.strerror or exc}; the earlier file, if any, is kept")
        error.errno, error.strerror = exc.errno, exc.strerror
        raise error from exc


def _write(target: Path, chunks: Iterable[bytes], mode: int | None) -> None:
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        os.fchmod(fd, _FILE_MODE if mode is None else mode)
        with os.fdopen(fd, "wb") as handle:
            for chunk in chunks:
                handle.write(chunk)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def atomic_write_text(path: str | os.PathLike[str], text: str, mode: int | None = None) -> None:
    atomic_write_bytes(path, text.encode("utf-8"), mode)
