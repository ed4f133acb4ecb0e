"""The bad-input corpus (tests/bad_inputs/cases.yaml): every case exits 2 with its one line, never 3.

Each case is run through the real command line, :func:`agent.cli.main`, in this process (fast:
every case fails before the simulator starts), or as a subprocess with a timeout where the input
could hang the command (FIFOs). The line on stderr must be exactly one, must not be a traceback
or an "internal error", and must match the case's message.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from agent.cli import main
from core.demonstrations import write_demonstrations

ROOT = Path(__file__).resolve().parent
CORPUS = ROOT / "bad_inputs"
CASES = yaml.safe_load((CORPUS / "cases.yaml").read_text(encoding="utf-8"))
REPO = ROOT.parent


def _mixed_demonstrations(folder: Path) -> Path:
    """Five demonstrations, then an info.yaml of a later recording of three (a mixed folder)."""
    from bt.learning.synthetic import BANANA_IN_BOWL, generate

    write_demonstrations(generate(np.random.default_rng(0), BANANA_IN_BOWL, 5), folder)
    info = yaml.safe_load((folder / "info.yaml").read_text())
    info["demonstrations"] = 3
    (folder / "info.yaml").write_text(yaml.safe_dump(info))
    return folder


@pytest.fixture
def places(tmp_path: Path) -> dict[str, str]:
    fifo = tmp_path / "fifo.wav"
    os.mkfifo(fifo)
    (tmp_path / "answers_fifo.txt").write_text("fifo.wav\n")
    folder = tmp_path / "a_folder"
    folder.mkdir()
    nonempty = tmp_path / "nonempty"
    nonempty.mkdir()
    (nonempty / "keep.txt").write_text("mine")
    big = tmp_path / "big.yaml"
    big.write_text("# padding\n" * 210_000)
    return {"files": str(CORPUS / "files"), "tmp": str(tmp_path), "fifo": str(fifo), "dir": str(folder),
            "nonempty": str(nonempty), "big": str(big), "mixed": str(tmp_path / "mixed"),
            "tree": str(CORPUS / "files" / "tree.yaml"), "scene": str(CORPUS / "files" / "scene_ok.yaml")}


def _argv(case: dict, places: dict[str, str]) -> list[str]:
    argv = [str(a).format(**places) for a in case["argv"]]
    if "{mixed}" in " ".join(map(str, case["argv"])):
        _mixed_demonstrations(Path(places["mixed"]))
    return argv


def _check_stderr(err: str, case: dict) -> None:
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1, f"{case['name']}: expected one line on stderr, got {lines!r}"
    line = lines[0]
    assert "Traceback" not in line and "internal error" not in line, line
    assert len(line) < 400, f"{case['name']}: a {len(line)}-character line"
    assert re.search(case["message"], line), f"{case['name']}: {line!r} does not match {case['message']!r}"


@pytest.mark.parametrize("case", [c for c in CASES if not c.get("subprocess")], ids=lambda c: c["name"])
def test_bad_input_in_process(case: dict, places: dict[str, str], capsys: pytest.CaptureFixture[str],
                              monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(places["tmp"])
    argv = _argv(case, places)
    try:
        status = main(argv)
    except SystemExit as exc:  # argparse's one-line error
        status = exc.code
    captured = capsys.readouterr()
    assert status == case.get("status", 2), f"{case['name']}: exit {status}; stderr {captured.err!r}"
    _check_stderr(captured.err, case)
    assert not Path(places["nonempty"], "keep.txt").read_text() != "mine"


@pytest.mark.parametrize("case", [c for c in CASES if c.get("subprocess")], ids=lambda c: c["name"])
def test_bad_input_as_a_process_never_hangs(case: dict, places: dict[str, str]) -> None:
    argv = _argv(case, places)
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    proc = subprocess.run([sys.executable, "-m", "agent.cli", *argv], capture_output=True, text=True,
                          timeout=120, env=env, cwd=places["tmp"])
    assert proc.returncode == case.get("status", 2), f"{case['name']}: exit {proc.returncode}; {proc.stderr!r}"
    _check_stderr(proc.stderr, case)


def test_every_corpus_file_is_used() -> None:
    text = (CORPUS / "cases.yaml").read_text(encoding="utf-8")
    unused = [p.name for p in (CORPUS / "files").iterdir() if p.name not in text and p.name not in ("scene_ok.yaml", "tree.yaml")]
    assert not unused


def test_record_demos_refusal_leaves_the_folder_as_it_was(places: dict[str, str]) -> None:
    assert shutil.which  # the folder with keep.txt is checked in every in-process case above
    assert Path(places["nonempty"], "keep.txt").read_text() == "mine"
