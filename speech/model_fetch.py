"""Downloading a vosk model zip, checking it, and unpacking it into the model cache atomically.

Why here and why so careful: ``clarify-bt fetch-model`` is the one step of a fresh install that
touches the network, and a half-written model folder would later fail inside Kaldi with an
unreadable message. So the zip is streamed to a temporary file beside the destination (its size and
SHA-256 checked while it arrives, when they are known), opened and tested (CRC of every member,
no path escaping the folder, the model's files all present: ``am/final.mdl``, ``conf/model.conf``,
``graph/…``, ``ivector/…``), unpacked into a temporary folder, and only then renamed into place.
An existing model is kept unless ``force``; with ``force`` the new one replaces it by rename, so a
reader sees the old model or the new one, never a mixture.

Every failure is a :class:`speech.errors.ModelFetchError` with one line saying what and where.
This is plain blocking code: the CLI calls it outside any event loop.
"""

from __future__ import annotations

import hashlib
import logging
import os
import re
import shutil
import stat
import tempfile
import urllib.error
import urllib.request
import zipfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from speech.errors import ModelFetchError
from speech.recognizers.factory import VOSK_MODEL_NAME, is_vosk_model, vosk_cache_dir

log = logging.getLogger(__name__)

#: Environment variable that overrides the download URL (tests and mirrors).
MODEL_URL_ENV = "CLARIFY_BT_VOSK_MODEL_URL"
#: Where alphacephei publishes its models.
MODELS_BASE_URL = "https://alphacephei.com/vosk/models"
#: Files every vosk model has; a zip without them is not a model (folders need some file inside).
REQUIRED_FILES = ("am/final.mdl", "conf/model.conf")
REQUIRED_FOLDERS = ("graph", "ivector")
#: Seconds without a byte from the server before we give up.
DOWNLOAD_TIMEOUT_S = 60.0
#: Refuse zips that unpack to more than this (a zip bomb, or a wrong URL).
MAX_UNPACKED_BYTES = 4 * 1024**3

_NAME_RE = re.compile(r"^vosk-model-[a-z0-9][a-z0-9.-]*$")
_CHUNK_BYTES = 1 << 20


@dataclass(frozen=True)
class ModelSpec:
    """What we know of a published model zip; ``None`` where nothing is known."""

    name: str
    url: str
    size_bytes: int | None = None  #: length of the zip
    sha256: str | None = None  #: hex digest of the zip


#: Models whose official zip we know byte for byte (size and SHA-256 as downloaded from
#: alphacephei.com; no checksum is published upstream, these are the archive's own).
KNOWN_MODELS: dict[str, ModelSpec] = {
    VOSK_MODEL_NAME: ModelSpec(
        VOSK_MODEL_NAME, f"{MODELS_BASE_URL}/{VOSK_MODEL_NAME}.zip", size_bytes=41_205_931,
        sha256="30f26242c4eb449f948e42cb302dd7a686cb29a3423a8367f99ff41780942498"),
}


@dataclass(frozen=True)
class FetchResult:
    """Where the model is and whether this call put it there."""

    path: Path
    downloaded: bool  #: False when an existing model was kept
    size_bytes: int = 0  #: bytes downloaded
    sha256: str = ""  #: digest of what was downloaded


def model_spec(name: str = VOSK_MODEL_NAME, url: str | None = None, sha256: str | None = None) -> ModelSpec:
    """The spec for ``name``: a known model, or any ``vosk-model-…`` at the official address.

    ``url`` (else ``$CLARIFY_BT_VOSK_MODEL_URL``) replaces the address; a replaced address drops
    the known size and digest (a mirror may repack), unless ``sha256`` gives one.
    """
    if not _NAME_RE.match(name):
        raise ModelFetchError(f"{name!r} is not a vosk model name (like {VOSK_MODEL_NAME})")
    known = KNOWN_MODELS.get(name, ModelSpec(name, f"{MODELS_BASE_URL}/{name}.zip"))
    url = url or os.environ.get(MODEL_URL_ENV) or None
    if sha256 is not None and not re.fullmatch(r"[0-9a-fA-F]{64}", sha256):
        raise ModelFetchError(f"--sha256 must be 64 hex digits, got {sha256!r}")
    if url and url != known.url:
        known = ModelSpec(name, url)
    if sha256:
        known = ModelSpec(known.name, known.url, known.size_bytes, sha256.lower())
    return known


def _download(spec: ModelSpec, into: Path, progress: Callable[[int, int | None], None] | None) -> tuple[int, str]:
    """Stream ``spec.url`` to ``into``; returns (bytes, sha256). Checks length and digest."""
    digest = hashlib.sha256()
    received = 0
    try:
        request = urllib.request.Request(spec.url, headers={"User-Agent": "clarify-bt fetch-model"})
        with urllib.request.urlopen(request, timeout=DOWNLOAD_TIMEOUT_S) as response, open(into, "wb") as out:
            header = response.headers.get("Content-Length")
            announced = int(header) if header and header.isdigit() else None
            expected = spec.size_bytes if spec.size_bytes is not None else announced
            while True:
                chunk = response.read(_CHUNK_BYTES)
                if not chunk:
                    break
                received += len(chunk)
                if expected is not None and received > expected:
                    raise ModelFetchError(f"download of {spec.url} is larger than the expected {expected} bytes")
                digest.update(chunk)
                out.write(chunk)
                if progress is not None:
                    progress(received, expected)
    except ModelFetchError:
        raise
    except urllib.error.HTTPError as exc:
        raise ModelFetchError(f"download of {spec.url} failed: HTTP {exc.code} {exc.reason}") from exc
    except urllib.error.URLError as exc:
        raise ModelFetchError(f"cannot reach {spec.url}: {exc.reason}") from exc
    except (OSError, ValueError) as exc:  # timeouts, connection resets, bad URLs, a full disk
        raise ModelFetchError(f"download of {spec.url} failed: {exc}") from exc
    if announced is not None and received != announced:
        raise ModelFetchError(f"download of {spec.url} was cut short: {received} of {announced} bytes")
    if spec.size_bytes is not None and received != spec.size_bytes:
        raise ModelFetchError(f"download of {spec.url} has {received} bytes, expected {spec.size_bytes}")
    hexdigest = digest.hexdigest()
    if spec.sha256 is not None and hexdigest != spec.sha256:
        raise ModelFetchError(f"download of {spec.url} has SHA-256 {hexdigest}, expected {spec.sha256}")
    return received, hexdigest


_DRIVE_RE = re.compile(r"^[A-Za-z]:")
#: The most members a model zip may have (the small English model has about 30).
MAX_MEMBERS = 10_000


def check_members(infos: list[zipfile.ZipInfo], source: str) -> None:
    """Refuse any member that could write outside the destination, or write twice.

    Checked on the name as written and as a path: an absolute name, a drive letter, a backslash,
    a NUL, an empty component (``model//etc/passwd``, which ``Path`` joins as absolute on some
    systems and which once wrote outside the folder), ``.`` or ``..``; a member that is a symlink,
    a hard link or any other non-regular entry (zip stores the Unix mode in ``external_attr``); and
    a name given twice (the second would silently replace the first).
    """
    if len(infos) > MAX_MEMBERS:
        raise ModelFetchError(f"{source} has {len(infos)} members, more than {MAX_MEMBERS}; refusing it")
    seen: set[str] = set()
    for info in infos:
        name = info.filename
        shown = name[:80]
        body = name[:-1] if name.endswith("/") else name
        parts = body.split("/")
        if (not body or name.startswith("/") or _DRIVE_RE.match(name) or "\\" in name or "\x00" in name
                or any(part in ("", ".", "..") for part in parts)):
            raise ModelFetchError(f"{source} holds an unsafe path {shown!r}; refusing to unpack it")
        mode = (info.external_attr >> 16) & 0xFFFF
        kind = stat.S_IFMT(mode)
        if kind and kind not in (stat.S_IFREG, stat.S_IFDIR):
            what = "a symlink" if kind == stat.S_IFLNK else "not a regular file (a link or a device)"
            raise ModelFetchError(f"{source} member {shown!r} is {what}; refusing to unpack it")
        key = body.lower()
        if key in seen:
            raise ModelFetchError(f"{source} holds {shown!r} twice; refusing to unpack it")
        seen.add(key)


def _model_root(names: list[str], source: str) -> str:
    """The folder inside the zip that holds the model ("" when the zip's top level is the model)."""
    files = {n for n in names if not n.endswith("/")}
    for marker in sorted(f for f in files if f.endswith(REQUIRED_FILES[0])):
        root = marker[: -len(REQUIRED_FILES[0])]
        if root and not root.endswith("/"):
            continue
        if root.count("/") > 1:
            continue
        missing = [f for f in REQUIRED_FILES if root + f not in files]
        missing += [d + "/…" for d in REQUIRED_FOLDERS if not any(f.startswith(f"{root}{d}/") for f in files)]
        if missing:
            raise ModelFetchError(f"{source} is not a complete vosk model: no {', '.join(missing)} under "
                                  f"{root or 'its top level'}")
        return root
    raise ModelFetchError(f"{source} is not a vosk model: no {REQUIRED_FILES[0]} in it")


def _unpack(zip_path: Path, into: Path, source: str) -> None:
    """Check ``zip_path`` and unpack its model folder's contents into ``into`` (which exists)."""
    try:
        with zipfile.ZipFile(zip_path) as archive:
            infos = archive.infolist()
            check_members(infos, source)
            root = _model_root([i.filename for i in infos], source)
            if sum(i.file_size for i in infos) > MAX_UNPACKED_BYTES:
                raise ModelFetchError(f"{source} would unpack to more than {MAX_UNPACKED_BYTES >> 30} GiB")
            bad = archive.testzip()
            if bad is not None:
                raise ModelFetchError(f"{source} is damaged: member {bad} fails its CRC check")
            for info in infos:
                if not info.filename.startswith(root) or info.is_dir():
                    continue
                target = into / info.filename[len(root):]
                if not target.resolve().is_relative_to(into.resolve()):  # after check_members: a last guard
                    raise ModelFetchError(f"{source} member {info.filename[:80]!r} would land outside {into}")
                target.parent.mkdir(parents=True, exist_ok=True)
                with archive.open(info) as src, open(target, "wb") as dst:
                    shutil.copyfileobj(src, dst, _CHUNK_BYTES)
    except zipfile.BadZipFile as exc:
        raise ModelFetchError(f"{source} is not a valid zip file: {exc}") from exc
    except (OSError, EOFError) as exc:  # truncated members, a full disk
        raise ModelFetchError(f"cannot unpack {source}: {exc}") from exc


def fetch_model(name: str = VOSK_MODEL_NAME, dest: str | os.PathLike[str] | None = None, url: str | None = None,
                force: bool = False, sha256: str | None = None,
                progress: Callable[[int, int | None], None] | None = None) -> FetchResult:
    """Make sure model ``name`` is unpacked under ``dest`` (default ``~/.cache/vosk``).

    Downloads and checks the zip, unpacks it beside its final place and renames it in. An existing
    model is kept (``downloaded`` False) unless ``force``; a folder there that is not a model is an
    error unless ``force``.
    """
    spec = model_spec(name, url, sha256)
    dest_dir = Path(dest).expanduser() if dest is not None else vosk_cache_dir()
    final = dest_dir / spec.name
    if final.exists() and not force:
        if is_vosk_model(final):
            log.info("vosk model already at %s; kept (use --force to download again)", final)
            return FetchResult(final, downloaded=False)
        raise ModelFetchError(f"{final} exists but is not a vosk model; remove it or use --force")
    try:
        dest_dir.mkdir(parents=True, exist_ok=True)
        work = Path(tempfile.mkdtemp(prefix=f".{spec.name}.", suffix=".part", dir=dest_dir))
    except OSError as exc:
        raise ModelFetchError(f"cannot write to {dest_dir}: {exc}") from exc
    try:
        zip_path = work / f"{spec.name}.zip"
        log.info("downloading %s", spec.url)
        size, digest = _download(spec, zip_path, progress)
        unpacked = work / spec.name
        unpacked.mkdir()
        _unpack(zip_path, unpacked, f"the zip from {spec.url}")
        zip_path.unlink()
        if not is_vosk_model(unpacked):
            raise ModelFetchError(f"the zip from {spec.url} did not unpack to a usable vosk model")
        old = None
        if final.exists():
            old = work / f"{spec.name}.old"
            os.replace(final, old)  # force: moved aside first, so the rename below cannot fail on it
        try:
            os.replace(unpacked, final)
        except OSError:
            if old is not None:
                os.replace(old, final)  # put the previous model back
            raise
        log.info("vosk model unpacked to %s", final)
        return FetchResult(final, downloaded=True, size_bytes=size, sha256=digest)
    except OSError as exc:
        raise ModelFetchError(f"cannot install the model into {final}: {exc}") from exc
    finally:
        shutil.rmtree(work, ignore_errors=True)
