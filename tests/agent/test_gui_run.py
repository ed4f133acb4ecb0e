"""``run --gui``/``demo --gui``: the task runs in PyBullet's window (on a virtual display), paced to the wall clock."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def _demo(*extra: str) -> tuple[str, float, float]:
    """Run experiment c's demo; its outcome line, simulated seconds and wall seconds."""
    proc = subprocess.run([sys.executable, "-m", "agent.cli", "demo", "--experiment", "c", "--user", "sim",
                           "--robot-model", "primitive", *extra], cwd=REPO, capture_output=True, text=True, timeout=400)
    assert proc.returncode == 0, proc.stderr[-2000:]
    outcome = [line for line in proc.stdout.splitlines() if line.startswith(("success", "task failed"))]
    assert outcome, proc.stdout[-2000:]
    words = outcome[-1].split()
    return outcome[-1], float(words[words.index("simulated,") - 2]), float(words[words.index("wall") - 2])


@pytest.mark.slow
def test_demo_in_the_window_finishes_the_task(xvfb: str) -> None:
    # A small window and the text person: software OpenGL draws 320x240 in a quarter of the time of 640x480
    # (the spoken demo has its own test, tests/agent/test_demo_voice.py).
    watched, simulated, wall = _demo("--gui", "--window-size", "320x240")
    assert watched.startswith("success: picked objects[1] (banana), put in objects[2] (bowl)"), watched
    # Paced to the wall clock: the simulated seconds took at least as long on the wall ...
    assert wall >= simulated * 0.95
    # ... and it is the headless run, however slowly the window draws (core.clock.PacedClock): the same
    # questions, ticks and simulated time (on the wall clock, slow physics made skills time out and retry).
    headless, _, _ = _demo()
    assert watched.split(";")[1].split(",")[:3] == headless.split(";")[1].split(",")[:3], (watched, headless)


def test_run_gui_without_a_display_is_bad_input(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    from agent.cli import main

    monkeypatch.delenv("DISPLAY", raising=False)
    assert main(["demo", "--gui", "--experiment", "a"]) == 2
    err = capsys.readouterr().err.strip()
    assert err == ("clarify-bt demo: --gui needs a display (DISPLAY is not set); run without --gui for headless, "
                   "or start one with xvfb-run")
