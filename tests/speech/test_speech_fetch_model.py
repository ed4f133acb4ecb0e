"""``clarify-bt fetch-model`` against a local HTTP server: unpacks atomically, keeps, rejects bad zips.

No real download: a server on 127.0.0.1 (``http.server`` in a thread) serves zips built here, and
every run unpacks under a temporary ``--dest`` with ``HOME`` pointed at a temporary folder, so the
real ``~/.cache`` is never touched.
"""

from __future__ import annotations

import hashlib
import http.server
import io
import threading
import zipfile
from collections.abc import Iterator
from pathlib import Path

import pytest

from agent.cli import main
from speech.model_fetch import MODEL_URL_ENV, model_spec
from speech.recognizers.factory import VOSK_MODEL_NAME, is_vosk_model

NAME = VOSK_MODEL_NAME
MODEL_FILES = {
    "am/final.mdl": b"acoustic model",
    "conf/model.conf": b"--min-active=200\n",
    "conf/mfcc.conf": b"--use-energy=false\n",
    "graph/HCLr.fst": b"hclr",
    "graph/Gr.fst": b"gr",
    "graph/phones/word_boundary.int": b"1 nonword\n",
    "ivector/final.ie": b"ie",
    "README": b"a tiny stand-in model",
}


def make_zip(files: dict[str, bytes], root: str = f"{NAME}/") -> bytes:
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as archive:
        for name, data in files.items():
            archive.writestr(root + name, data)
    return buf.getvalue()


class Server:
    """Serves ``routes`` (path → body); a route may lie about its length to cut a download short."""

    def __init__(self) -> None:
        self.routes: dict[str, bytes] = {}
        self.claimed_length: dict[str, int] = {}
        self.hits: list[str] = []
        routes, claimed, hits = self.routes, self.claimed_length, self.hits

        class Handler(http.server.BaseHTTPRequestHandler):
            def do_GET(self) -> None:  # noqa: N802 - http.server's name
                hits.append(self.path)
                body = routes.get(self.path)
                if body is None:
                    self.send_error(404, "Not Found")
                    return
                self.send_response(200)
                self.send_header("Content-Type", "application/zip")
                self.send_header("Content-Length", str(claimed.get(self.path, len(body))))
                self.end_headers()
                self.wfile.write(body)

            def log_message(self, *args: object) -> None:
                pass

        self.httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.thread = threading.Thread(target=self.httpd.serve_forever, args=(0.02,), name="model-server", daemon=True)

    def url(self, path: str) -> str:
        return f"http://127.0.0.1:{self.httpd.server_address[1]}{path}"


@pytest.fixture
def server() -> Iterator[Server]:
    s = Server()
    s.thread.start()
    try:
        yield s
    finally:
        s.httpd.shutdown()
        s.httpd.server_close()


@pytest.fixture(autouse=True)
def fake_home(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    home = tmp_path / "home"
    home.mkdir()
    monkeypatch.setenv("HOME", str(home))
    monkeypatch.delenv(MODEL_URL_ENV, raising=False)
    return home


@pytest.fixture
def dest(tmp_path: Path) -> Path:
    """An empty --dest folder (beside the fake HOME, not inside it)."""
    d = tmp_path / "cache"
    d.mkdir()
    return d


def fetch(*args: str) -> int:
    return main(["fetch-model", *args])


def test_downloads_checks_and_unpacks_into_dest(server: Server, dest: Path, capsys: pytest.CaptureFixture[str]) -> None:
    body = make_zip(MODEL_FILES)
    server.routes["/m.zip"] = body
    assert fetch("--url", server.url("/m.zip"), "--dest", str(dest)) == 0
    model = dest / NAME
    assert is_vosk_model(model)
    assert (model / "conf" / "model.conf").read_bytes() == MODEL_FILES["conf/model.conf"]
    assert sorted(p.name for p in dest.iterdir()) == [NAME]  # no temp folder or zip left behind
    assert hashlib.sha256(body).hexdigest() in capsys.readouterr().out


def test_default_dest_is_the_vosk_cache_under_home(server: Server, fake_home: Path,
                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    server.routes["/m.zip"] = make_zip(MODEL_FILES)
    monkeypatch.setenv(MODEL_URL_ENV, server.url("/m.zip"))  # the URL from the environment
    assert fetch() == 0
    assert is_vosk_model(fake_home / ".cache" / "vosk" / NAME)


def test_a_zip_whose_top_level_is_the_model_also_unpacks(server: Server, dest: Path) -> None:
    server.routes["/flat.zip"] = make_zip(MODEL_FILES, root="")
    assert fetch("--url", server.url("/flat.zip"), "--dest", str(dest)) == 0
    assert is_vosk_model(dest / NAME)


def test_an_existing_model_is_kept_unless_forced(server: Server, dest: Path) -> None:
    server.routes["/m.zip"] = make_zip(MODEL_FILES)
    assert fetch("--url", server.url("/m.zip"), "--dest", str(dest)) == 0
    marker = dest / NAME / "mine.txt"
    marker.write_text("kept")
    server.hits.clear()
    assert fetch("--url", server.url("/m.zip"), "--dest", str(dest)) == 0
    assert marker.exists() and server.hits == []  # kept, not even downloaded
    assert fetch("--url", server.url("/m.zip"), "--dest", str(dest), "--force") == 0
    assert not marker.exists() and is_vosk_model(dest / NAME)
    assert sorted(p.name for p in dest.iterdir()) == [NAME]


def _fails(capsys: pytest.CaptureFixture[str], *args: str) -> str:
    assert fetch(*args) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err
    return err


@pytest.mark.parametrize("body, words", [
    (b"<html>not a zip</html>", "not a valid zip"),
    (make_zip({"README": b"x", "conf/model.conf": b"x"}), "not a vosk model"),
    (make_zip({k: v for k, v in MODEL_FILES.items() if not k.startswith("ivector/")}), "no ivector/"),
    (make_zip({k: v for k, v in MODEL_FILES.items() if k != "conf/model.conf"}), "no conf/model.conf"),
    (make_zip({**MODEL_FILES, "../../evil": b"x"}, root=""), "unsafe path"),
])
def test_bad_zips_exit_2_with_one_line_and_leave_nothing(server: Server, dest: Path,
                                                        capsys: pytest.CaptureFixture[str], body: bytes,
                                                        words: str) -> None:
    server.routes["/bad.zip"] = body
    err = _fails(capsys, "--url", server.url("/bad.zip"), "--dest", str(dest))
    assert words in err
    assert list(dest.iterdir()) == []


def test_missing_url_and_refused_connection_exit_2(server: Server, dest: Path,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    assert "HTTP 404" in _fails(capsys, "--url", server.url("/nothing.zip"), "--dest", str(dest))
    closed = server.url("/m.zip")
    server.httpd.shutdown()
    server.httpd.server_close()
    assert "cannot reach" in _fails(capsys, "--url", closed, "--dest", str(dest))
    assert list(dest.iterdir()) == []


def test_a_download_cut_short_exits_2(server: Server, dest: Path, capsys: pytest.CaptureFixture[str]) -> None:
    body = make_zip(MODEL_FILES)
    server.routes["/short.zip"] = body
    server.claimed_length["/short.zip"] = len(body) + 1000
    assert "cut short" in _fails(capsys, "--url", server.url("/short.zip"), "--dest", str(dest))
    assert list(dest.iterdir()) == []


def test_a_wrong_checksum_exits_2_and_keeps_the_old_model(server: Server, dest: Path,
                                                          capsys: pytest.CaptureFixture[str]) -> None:
    server.routes["/m.zip"] = make_zip(MODEL_FILES)
    assert fetch("--url", server.url("/m.zip"), "--dest", str(dest)) == 0
    (dest / NAME / "mine.txt").write_text("old")
    err = _fails(capsys, "--url", server.url("/m.zip"), "--dest", str(dest), "--force", "--sha256", "0" * 64)
    assert "SHA-256" in err
    assert (dest / NAME / "mine.txt").read_text() == "old"  # a failed --force changes nothing


def test_a_folder_in_the_way_that_is_no_model_is_refused(server: Server, dest: Path,
                                                        capsys: pytest.CaptureFixture[str]) -> None:
    (dest / NAME).mkdir()
    server.routes["/m.zip"] = make_zip(MODEL_FILES)
    assert "not a vosk model" in _fails(capsys, "--url", server.url("/m.zip"), "--dest", str(dest))
    assert fetch("--url", server.url("/m.zip"), "--dest", str(dest), "--force") == 0


def test_bad_names_and_checksums_exit_2(capsys: pytest.CaptureFixture[str], dest: Path) -> None:
    assert "not a vosk model name" in _fails(capsys, "../etc", "--dest", str(dest))
    assert "64 hex digits" in _fails(capsys, "--sha256", "abc", "--dest", str(dest))


def test_the_official_model_is_pinned_by_size_and_digest(monkeypatch: pytest.MonkeyPatch) -> None:
    spec = model_spec(NAME)
    assert spec.url == f"https://alphacephei.com/vosk/models/{NAME}.zip"
    assert spec.size_bytes == 41_205_931 and spec.sha256 and len(spec.sha256) == 64
    monkeypatch.setenv(MODEL_URL_ENV, "http://mirror.invalid/m.zip")
    mirrored = model_spec(NAME)
    assert mirrored.url == "http://mirror.invalid/m.zip" and mirrored.sha256 is None
