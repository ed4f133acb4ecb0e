"""``run --gui``/``demo --gui``: the task runs in PyBullet's window (on a virtual display), paced to the wall clock."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


@pytest.mark.slow
def test_demo_in_the_window_finishes_the_task(xvfb: str) -> None:
    proc = subprocess.run([sys.executable, "-m", "agent.cli", "demo", "--gui", "--experiment", "c",
                           "--robot-model", "primitive", "--no-save-audio"], cwd=REPO, capture_output=True, text=True, timeout=400)
    assert proc.returncode == 0, proc.stderr[-2000:]
    outcome = [line for line in proc.stdout.splitlines() if line.startswith(("success", "task failed"))]
    assert outcome and outcome[-1].startswith("success: picked objects[1] (banana), put in objects[2] (bowl)")
    # paced to the wall clock: the simulated seconds took at least as long on the wall
    words = outcome[-1].split()
    simulated = float(words[words.index("simulated,") - 2])
    wall = float(words[words.index("wall") - 2])
    assert wall >= simulated * 0.95


def test_run_gui_without_a_display_is_bad_input(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    from agent.cli import main

    monkeypatch.delenv("DISPLAY", raising=False)
    assert main(["demo", "--gui", "--experiment", "a"]) == 2
    err = capsys.readouterr().err.strip()
    assert err == ("clarify-bt demo: --gui needs a display (DISPLAY is not set); run without --gui for headless, "
                   "or start one with xvfb-run")
