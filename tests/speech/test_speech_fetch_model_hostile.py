"""``fetch-model`` against hostile archives served from 127.0.0.1: it writes inside ``--dest`` only.

An archive may name a member ``vosk-model-small-en-us-0.15//some/absolute/path``: a check that
catches only ``../`` and a leading ``/`` writes it at ``/some/absolute/path``. Every archive here is built to escape (double slash, drive letter, backslash, ``..``, symlink, hard
link or device entry, a name given twice) and must be refused with exit 2 and one line, leaving
nothing outside the destination and the previous model exactly as it was.
"""

from __future__ import annotations

import io
import stat
import warnings
import zipfile
from pathlib import Path

import pytest

from speech.recognizers.factory import is_vosk_model
from tests.speech.test_speech_fetch_model import MODEL_FILES, NAME, Server, _fails, dest, fake_home, fetch, make_zip, server

__all__ = ["dest", "fake_home", "server"]  # fixtures, used by name


def _zip(members: list[tuple[str, bytes, int | None]]) -> bytes:
    """A zip of (name, data, unix mode or None) members, the model's files first."""
    buf = io.BytesIO()
    with warnings.catch_warnings(), zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as archive:
        warnings.simplefilter("ignore")  # zipfile warns when a name is given twice: that is the point
        for name, data in MODEL_FILES.items():
            archive.writestr(f"{NAME}/{name}", data)
        for name, data, mode in members:
            info = zipfile.ZipInfo(name)
            if mode is not None:
                info.external_attr = mode << 16
            archive.writestr(info, data)
    return buf.getvalue()


def _hostile(outside: Path) -> list[tuple[str, bytes, str]]:
    target = str(outside).lstrip("/")
    return [
        (_zip([(f"{NAME}//{target}", b"pwned", None)]), "double slash", "unsafe path"),
        (_zip([(f"{NAME}/./x", b"x", None)]), "dot component", "unsafe path"),
        (_zip([("C:/Windows/evil.dll", b"x", None)]), "drive letter", "unsafe path"),
        (_zip([(f"{NAME}\\..\\..\\evil", b"x", None)]), "backslash", "unsafe path"),
        (_zip([(f"{NAME}/../../evil", b"x", None)]), "dot-dot", "unsafe path"),
        (_zip([(f"/{target}", b"pwned", None)]), "absolute", "unsafe path"),
        (_zip([(f"{NAME}/link", str(outside).encode(), stat.S_IFLNK | 0o777)]), "symlink", "is a symlink"),
        (_zip([(f"{NAME}/dev", b"", stat.S_IFCHR | 0o666)]), "device entry", "not a regular file"),
        (_zip([(f"{NAME}/fifo", b"", stat.S_IFIFO | 0o666)]), "fifo entry", "not a regular file"),
        (_zip([(f"{NAME}/am/final.mdl", b"second copy", None)]), "duplicate", "twice"),
        (_zip([(f"{NAME}/AM/FINAL.MDL", b"case twin", None)]), "case duplicate", "twice"),
    ]


@pytest.mark.parametrize("index", range(11), ids=lambda i: ["double-slash", "dot", "drive", "backslash", "dotdot",
                                                             "absolute", "symlink", "device", "fifo", "duplicate",
                                                             "case-duplicate"][i])
def test_a_hostile_archive_is_refused_and_the_old_model_kept(server: Server, dest: Path, tmp_path: Path,
                                                             capsys: pytest.CaptureFixture[str], index: int) -> None:
    outside = tmp_path / "outside" / "victim.txt"
    outside.parent.mkdir()
    outside.write_text("untouched")
    server.routes["/good.zip"] = make_zip(MODEL_FILES)
    assert fetch("--url", server.url("/good.zip"), "--dest", str(dest)) == 0
    (dest / NAME / "mine.txt").write_text("the previous model")
    capsys.readouterr()
    body, label, words = _hostile(outside)[index]
    server.routes["/hostile.zip"] = body
    err = _fails(capsys, "--url", server.url("/hostile.zip"), "--dest", str(dest), "--force")
    assert words in err, (label, err)
    assert outside.read_text() == "untouched"
    assert sorted(p.name for p in outside.parent.iterdir()) == ["victim.txt"]
    assert (dest / NAME / "mine.txt").read_text() == "the previous model" and is_vosk_model(dest / NAME)
    assert sorted(p.name for p in dest.iterdir()) == [NAME]  # no temporary folder left behind


def test_the_server_is_loopback_only(server: Server) -> None:
    assert server.httpd.server_address[0] == "127.0.0.1"
