"""``run --gui``/``demo --gui``: the task runs in PyBullet's window (on a virtual display), paced to the wall clock."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def _start_demo(cwd: Path, *extra: str) -> subprocess.Popen[str]:
    """Experiment c's demo, started in ``cwd``: every file it writes stays there, its output too."""
    with open(cwd / "stdout.txt", "w") as out, open(cwd / "stderr.txt", "w") as err:
        return subprocess.Popen([sys.executable, "-m", "agent.cli", "demo", "--experiment", "c", "--user", "sim",
                                 "--robot-model", "primitive", *extra], cwd=cwd,
                                env={**os.environ, "PYTHONPATH": str(REPO)}, stdout=out, stderr=err, text=True)


def _outcome(proc: subprocess.Popen[str], cwd: Path) -> tuple[str, float, float]:
    """The demo's outcome line, simulated seconds and wall seconds, once it ended."""
    proc.wait(timeout=400)
    stdout, stderr = (cwd / "stdout.txt").read_text(), (cwd / "stderr.txt").read_text()
    assert proc.returncode == 0, stderr[-2000:]
    outcome = [line for line in stdout.splitlines() if line.startswith(("success", "task failed"))]
    assert outcome, stdout[-2000:]
    words = outcome[-1].split()
    return outcome[-1], float(words[words.index("simulated,") - 2]), float(words[words.index("wall") - 2])


@pytest.mark.slow
@pytest.mark.window_on_simulated_time  # paced simulated time: a slow window slows it down, the run stays the same
def test_demo_in_the_window_finishes_the_task(xvfb: str, tmp_path: Path) -> None:
    # The headless run to compare with goes at the same time, on the core the window leaves idle.
    headless_dir, watched_dir = tmp_path / "headless", tmp_path / "watched"
    headless_dir.mkdir()
    watched_dir.mkdir()
    headless_run = _start_demo(headless_dir)
    try:
        # A small window and the text person: software OpenGL draws 320x240 in a quarter of the time of 640x480
        # (the spoken demo has its own test, tests/agent/test_demo_voice.py).
        watched, simulated, wall = _outcome(_start_demo(watched_dir, "--gui", "--window-size", "320x240"), watched_dir)
        headless, _, _ = _outcome(headless_run, headless_dir)
    finally:
        if headless_run.poll() is None:
            headless_run.kill()
            headless_run.wait()
    assert watched.startswith("success: picked objects[1] (banana), put in objects[2] (bowl)"), watched
    # Paced to the wall clock: the simulated seconds took at least as long on the wall ...
    assert wall >= simulated * 0.95
    # ... and it is the headless run, however slowly the window draws (core.clock.PacedClock): the same
    # questions, ticks and simulated time (on the wall clock, slow physics made skills time out and retry).
    assert watched.split(";")[1].split(",")[:3] == headless.split(";")[1].split(",")[:3], (watched, headless)


def test_run_gui_without_a_display_is_bad_input(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    from agent.cli import main

    monkeypatch.delenv("DISPLAY", raising=False)
    assert main(["demo", "--gui", "--experiment", "a"]) == 2
    err = capsys.readouterr().err.strip()
    assert err == ("clarify-bt demo: --gui needs a display (DISPLAY is not set); run without --gui for headless, "
                   "or start one with xvfb-run")
