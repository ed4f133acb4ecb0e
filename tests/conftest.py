"""Shared test fixtures: where ../shared is, offline switches for model hubs."""

from __future__ import annotations

import os
import shutil
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("TRANSFORMERS_OFFLINE", "1")

REPO = Path(__file__).resolve().parents[1]
SHARED = REPO.parent / "shared"
#: The paper's real YuMi demonstrations, shipped with the project (data/paper-demonstrations/README.md).
PAPER_DEMOS = REPO / "data" / "paper-demonstrations"
VOSK_MODEL = SHARED / "models" / "vosk-model-small-en-us-0.15"
SPEECH_COMMANDS = SHARED / "datasets" / "speech-commands-sample"


def require(path: Path) -> Path:
    """Skip the test (with the reason) when a ../shared resource is absent."""
    if not path.exists():
        pytest.skip(f"{path} is not available (it lives in ../shared beside the checkout)")
    return path


@pytest.fixture
def paper_demos() -> Path:
    return PAPER_DEMOS  # shipped: never skipped


def _free_display() -> int:
    for number in range(90, 140):
        if not Path(f"/tmp/.X11-unix/X{number}").exists() and not Path(f"/tmp/.X{number}-lock").exists():
            return number
    raise RuntimeError("no free X display number")


@pytest.fixture
def xvfb(monkeypatch: pytest.MonkeyPatch) -> Iterator[str]:
    """A virtual X display (Xvfb) for PyBullet's window; DISPLAY points at it for the test."""
    if shutil.which("Xvfb") is None:
        pytest.skip("Xvfb is not installed (apt-get install xvfb): PyBullet's window needs a display")
    number = _free_display()
    proc = subprocess.Popen(["Xvfb", f":{number}", "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        for _ in range(100):
            if Path(f"/tmp/.X11-unix/X{number}").exists():
                break
            if proc.poll() is not None:
                pytest.skip(f"Xvfb :{number} did not start")
            time.sleep(0.05)
        monkeypatch.setenv("DISPLAY", f":{number}")
        yield f":{number}"
    finally:
        proc.terminate()
        proc.wait(timeout=10)
