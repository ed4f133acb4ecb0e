"""Shared test fixtures: where ../shared is, offline switches for model hubs."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("TRANSFORMERS_OFFLINE", "1")

REPO = Path(__file__).resolve().parents[1]
SHARED = REPO.parent / "shared"
PAPER_DEMOS = SHARED / "datasets" / "paper-demonstrations"
VOSK_MODEL = SHARED / "models" / "vosk-model-small-en-us-0.15"
SPEECH_COMMANDS = SHARED / "datasets" / "speech-commands-sample"


def require(path: Path) -> Path:
    """Skip the test (with the reason) when a ../shared resource is absent."""
    if not path.exists():
        pytest.skip(f"{path} is not available (it lives in ../shared beside the checkout)")
    return path


@pytest.fixture
def paper_demos() -> Path:
    return require(PAPER_DEMOS)
