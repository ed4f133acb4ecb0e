"""SIGTERM and SIGHUP end a command as Ctrl-C does: exit 128 + N, one line, nothing left behind.

The real command line runs in a subprocess (as ``kill`` and a closed terminal meet it), started in
the background, where SIGINT is ignored: the command must end on the signal all the same. Each test
waits for the work to be under way (a staging folder, a speech synthesiser's temporary folder)
before it sends the signal, then checks what is left on disk.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
CORPUS = REPO / "tests" / "bad_inputs" / "files"
#: The longest wait for a command to reach the point the test interrupts (a bound, not a timing).
START_LIMIT_S = 120.0


def _start(argv: list[str], cwd: Path, tmpdir: Path) -> subprocess.Popen[str]:
    env = {**os.environ, "PYTHONPATH": str(REPO), "TMPDIR": str(tmpdir), "HF_HUB_OFFLINE": "1"}
    return subprocess.Popen([sys.executable, "-m", "agent.cli", *argv], cwd=cwd, env=env, text=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN))


def _wait_for(condition: Callable[[], bool], proc: subprocess.Popen[str]) -> None:
    deadline = time.monotonic() + START_LIMIT_S
    while not condition():
        if proc.poll() is not None:
            pytest.fail(f"the command ended before the test could signal it: {proc.stderr.read() if proc.stderr else ''}")
        if time.monotonic() > deadline:
            proc.kill()
            pytest.fail("the command never reached the point to interrupt")
        time.sleep(0.2)


def _end(proc: subprocess.Popen[str], signum: int) -> tuple[int, list[str]]:
    proc.send_signal(signum)
    try:
        _, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        pytest.fail(f"the command did not end on {signal.Signals(signum).name}")
    return proc.returncode, [line for line in err.splitlines() if line.strip()]


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGHUP], ids=["SIGTERM", "SIGHUP"])
def test_record_demos_ends_on_the_signal_and_keeps_the_earlier_set(tmp_path: Path, signum: int) -> None:
    earlier = tmp_path / "D"
    earlier.mkdir()
    (earlier / "info.yaml").write_text("frames: [banana]\n")
    proc = _start(["record-demos", "-n", "100", "-o", "D", "--force"], tmp_path, tmp_path)
    _wait_for(lambda: any(tmp_path.glob(".D.*.part")), proc)
    status, err = _end(proc, signum)
    assert status == 128 + signum, err
    assert err == [f"clarify-bt record-demos: ended by {signal.Signals(signum).name}"]
    assert not list(tmp_path.glob(".D.*")), "a staging folder was left behind"
    assert [p.name for p in earlier.iterdir()] == ["info.yaml"]
    assert (earlier / "info.yaml").read_text() == "frames: [banana]\n"


def test_a_spoken_run_ends_on_sigterm_and_removes_its_temporary_folders(tmp_path: Path) -> None:
    tmpdir = tmp_path / "tmp"
    tmpdir.mkdir()
    proc = _start(["run", "--tree", str(CORPUS / "tree.yaml"), "--scene", str(CORPUS / "scene_ok.yaml"),
                   "--user", "sim-voice", "--robot-model", "primitive", "--report", "report.json"], tmp_path, tmpdir)
    _wait_for(lambda: any(tmpdir.glob("clarify-bt-tts-*")), proc)
    status, err = _end(proc, signal.SIGTERM)
    assert status == 143, err
    assert err == ["clarify-bt run: ended by SIGTERM"]
    assert not list(tmpdir.glob("clarify-bt-tts-*")), "the speech synthesiser's folders were left behind"
    assert not (tmp_path / "report.json").exists()
