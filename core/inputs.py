"""Reading what the user gave, safely: regular files only, a size cap, output paths checked first.

Why one place: unchecked, a FIFO given as a scene hangs the command, ``/dev/zero`` fills the memory,
and ``--report DIR`` fails only after a whole run. Every parser reads through
:func:`read_input_bytes` / :func:`read_input_text`, and every command checks its output paths with
:func:`check_output_file` / :func:`check_output_dir`, and that none replaces an input or another output
with :func:`check_outputs_apart`, before it starts any work.

The rules:

- only a regular file is read (a symlink to one is fine): a folder, a FIFO, a socket or a device
  is refused at once, without opening it (a FIFO ``open`` blocks until a writer comes);
- the file is opened non-blocking and checked again after opening (it may have been swapped);
- each format has a size cap (:data:`MAX_BYTES`); a larger file is refused before it is read;
- a bad value is quoted by :func:`excerpt`, never whole (a 2 GB "one-line" error helps nobody).

Every refusal is a :class:`core.errors.BadInputError` (exit 2), or the subclass the caller passes.
"""

from __future__ import annotations

import os
import stat
from collections.abc import Iterable
from pathlib import Path

from core.errors import BadInputError

#: Size caps per format, bytes. Generous for real files (a scene is under 2 KB, a tree under 20 KB,
#: a demonstration action under 1 KB, a spoken answer under 1 MB) and small enough to read at once.
MAX_BYTES: dict[str, int] = {
    "scene": 1 << 20,
    "tree": 4 << 20,
    "demonstration": 1 << 20,
    "answers": 1 << 20,
    "wav": 64 << 20,
    "report": 64 << 20,
}

#: The longest excerpt of a bad value an error message quotes (characters).
EXCERPT_CHARS = 40


def excerpt(value: object, limit: int = EXCERPT_CHARS) -> str:
    """``repr(value)`` cut to ``limit`` characters, so an error stays one short line."""
    if isinstance(value, int) and not isinstance(value, bool) and abs(value) > 10**30:
        # str() of an int over 4300 digits raises: count the digits without writing them out
        digits = len(str(abs(value))) if value.bit_length() < 14000 else int(value.bit_length() * 0.30103) + 1
        return f"an integer of {digits} digits"
    try:
        text = repr(value)
    except Exception:  # noqa: BLE001 - a repr that fails must not hide the real error
        text = f"<{type(value).__name__}>"
    text = text.replace("\n", "\\n").replace("\r", "\\r")
    return text if len(text) <= limit else text[: limit - 1] + "…"


def _a(what: str) -> str:
    """``"a scene"``, ``"an answers"``: the article for a file kind."""
    return f"an {what}" if what[:1].lower() in "aeiou" else f"a {what}"


def _kind(mode: int) -> str:
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISFIFO(mode):
        return "a FIFO (named pipe)"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def check_regular_file(path: str | os.PathLike[str], what: str,
                       error: type[BadInputError] = BadInputError) -> os.stat_result:
    """The file's stat when ``path`` is an existing regular file; else ``error`` at once."""
    name = os.fspath(path)
    if not name:
        raise error(f"no {what} file given (an empty path)")
    try:
        info = os.stat(name)
    except FileNotFoundError as exc:
        raise error(f"{name}: no such file (expected {_a(what)} file)") from exc
    except NotADirectoryError as exc:
        raise error(f"{name}: no such file (a part of the path is not a folder)") from exc
    except PermissionError as exc:
        raise error(f"{name}: cannot read the {what} file (permission denied)") from exc
    except (OSError, ValueError) as exc:  # ENAMETOOLONG, ELOOP, an embedded NUL
        raise error(f"{name}: cannot read the {what} file ({exc.__class__.__name__})") from exc
    if not stat.S_ISREG(info.st_mode):
        raise error(f"{name}: is {_kind(info.st_mode)}, not {_a(what)} file")
    return info


def read_input_bytes(path: str | os.PathLike[str], what: str, max_bytes: int | None = None,
                     error: type[BadInputError] = BadInputError) -> bytes:
    """The bytes of a regular file of at most ``max_bytes`` (default: the cap for ``what``)."""
    name = os.fspath(path)
    cap = max_bytes if max_bytes is not None else MAX_BYTES.get(what, 1 << 20)
    info = check_regular_file(name, what, error)
    if info.st_size > cap:
        raise error(f"{name}: {info.st_size} bytes, more than {_a(what)} file may have ({cap} bytes)")
    try:
        fd = os.open(name, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0))
    except OSError as exc:
        raise error(f"{name}: cannot open the {what} file ({exc.strerror or exc.__class__.__name__})") from exc
    try:
        opened = os.fstat(fd)
        if not stat.S_ISREG(opened.st_mode):  # swapped between stat and open
            raise error(f"{name}: is {_kind(opened.st_mode)}, not {_a(what)} file")
        chunks, total = [], 0
        while True:
            chunk = os.read(fd, min(1 << 20, cap + 1 - total))
            if not chunk:
                break
            chunks.append(chunk)
            total += len(chunk)
            if total > cap:
                raise error(f"{name}: more than {_a(what)} file may have ({cap} bytes)")
        return b"".join(chunks)
    except OSError as exc:
        raise error(f"{name}: cannot read the {what} file ({exc.strerror or exc.__class__.__name__})") from exc
    finally:
        os.close(fd)


def read_input_text(path: str | os.PathLike[str], what: str, max_bytes: int | None = None,
                    error: type[BadInputError] = BadInputError) -> str:
    """A regular UTF-8 text file (see :func:`read_input_bytes`); a NUL byte is refused as binary."""
    data = read_input_bytes(path, what, max_bytes, error)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise error(f"{os.fspath(path)}: not UTF-8 text (byte {exc.start}); {_a(what)} file is text") from exc
    if "\x00" in text:
        raise error(f"{os.fspath(path)}: holds a NUL byte; {_a(what)} file is text")
    return text


def _nearest_existing(path: Path) -> Path:
    probe = path
    while not probe.exists() and probe != probe.parent:
        probe = probe.parent
    return probe


def check_output_file(path: str | os.PathLike[str], what: str,
                      error: type[BadInputError] = BadInputError) -> None:
    """Refuse, before any work, an output path that cannot take a file written atomically.

    Atomic writes (:mod:`core.atomic_io`) make the missing parent folders and rename a temporary
    file over the target, so: the target is a regular file or absent, and the nearest existing
    ancestor is a folder we may write in.
    """
    name = os.fspath(path)
    if not name:
        raise error(f"no {what} file given (an empty path)")
    target = Path(name)
    try:
        if target.is_symlink() or target.exists():
            mode = os.stat(target).st_mode if target.exists() else 0
            if target.exists() and not stat.S_ISREG(mode):
                raise error(f"{name}: is {_kind(mode)}; give the {what} a file name")
        ancestor = _nearest_existing(target.parent if str(target.parent) else Path("."))
    except OSError as exc:
        raise error(f"{name}: cannot write the {what} there ({exc.__class__.__name__})") from exc
    _require_writable_folder(name, ancestor, what, error)


def _require_writable_folder(name: str, ancestor: Path, what: str, error: type[BadInputError]) -> None:
    """The nearest existing ancestor of an output path must be a folder we may write in."""
    if not ancestor.is_dir():
        raise error(f"{name}: {ancestor} is not a folder, so the {what} cannot be written there")
    if not os.access(ancestor, os.W_OK | os.X_OK):
        raise error(f"{name}: cannot write in {ancestor} (permission denied)")


def check_output_dir(path: str | os.PathLike[str], what: str, force: bool = False,
                     error: type[BadInputError] = BadInputError) -> None:
    """Refuse an output folder that is a file, or (without ``force``) a folder with something in it."""
    name = os.fspath(path)
    if not name:
        raise error(f"no {what} folder given (an empty path)")
    target = Path(name)
    try:
        if target.exists():
            if not target.is_dir():
                raise error(f"{name}: is not a folder; give the {what} a folder name")
            if any(target.iterdir()) and not force:
                raise error(f"{name}: is not empty; choose a new folder, or --force to replace it whole")
        ancestor = _nearest_existing(target.parent if str(target.parent) else Path("."))
    except OSError as exc:
        raise error(f"{name}: cannot write the {what} there ({exc.__class__.__name__})") from exc
    _require_writable_folder(name, ancestor, what, error)


#: A place a command reads or writes, as it names it on the command line: (``"--report"``, path).
NamedPath = tuple[str, str | None]


def _resolved(path: str) -> Path:
    try:
        return Path(path).resolve()
    except (OSError, RuntimeError):  # a symlink loop: compare as written
        return Path(os.path.abspath(path))


def _same_place(a: str, b: str) -> bool:
    """Two paths that name one file: the same resolved path, or (hard links, bind mounts) the same inode."""
    if _resolved(a) == _resolved(b):
        return True
    try:
        return os.path.exists(a) and os.path.exists(b) and os.path.samefile(a, b)
    except OSError:
        return False


def _inside(path: str, folder: str) -> bool:
    inner, outer = _resolved(path), _resolved(folder)
    return inner == outer or outer in inner.parents


def check_outputs_apart(outputs: Iterable[NamedPath], inputs: Iterable[NamedPath] = (),
                        input_folders: Iterable[NamedPath] = (), output_folders: Iterable[NamedPath] = (),
                        error: type[BadInputError] = BadInputError) -> None:
    """Refuse, before any work, an output that would replace an input or another output.

    Why: unchecked, ``run --report tree.yaml`` overwrites the tree it has just run, and ``--render``
    onto the ``--report`` path keeps only one of them. An output file may not be an input file, lie
    in an input folder (``learn -o DEMOS/info.yaml``), or be another output; an output folder
    (replaced whole) may not hold an input. Paths are compared resolved, and as files (samefile).
    """
    files = [(name, os.fspath(p)) for name, p in outputs if p is not None and os.fspath(p)]
    read = [(name, os.fspath(p)) for name, p in inputs if p is not None and os.fspath(p)]
    read_folders = [(name, os.fspath(p)) for name, p in input_folders if p is not None and os.fspath(p)]
    folders = [(name, os.fspath(p)) for name, p in output_folders if p is not None and os.fspath(p)]
    for k, (name, path) in enumerate(files):
        for in_name, in_path in read:
            if _same_place(path, in_path):
                raise error(f"{name} {path}: is the {in_name} file this command reads; an output never "
                            "replaces an input (choose another name)")
        for in_name, folder in read_folders:
            if _inside(path, folder):
                raise error(f"{name} {path}: lies in {folder}, the {in_name} folder this command reads; "
                            "write it elsewhere")
        for other_name, other in files[:k]:
            if _same_place(path, other):
                raise error(f"{name} {path}: is also the {other_name} output; give each output its own name")
    for name, folder in folders:
        for in_name, in_path in [*read, *read_folders]:
            if _inside(in_path, folder):
                raise error(f"{name} {folder}: holds {in_path}, the {in_name} this command reads, and would "
                            "be replaced; choose another folder")
        for out_name, path in files:
            if _inside(path, folder):
                raise error(f"{out_name} {path}: lies in {folder}, the {name} folder this command replaces; "
                            "write it elsewhere")
