"""``run --detector sim|detr``: the detector is the caller's choice, as the rest of the world is."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.agent.test_end_to_end import DATA, clarify, real_tree  # noqa: F401  (real_tree is a fixture)


def test_detr_without_a_checkpoint_is_refused_in_one_line(real_tree: Path) -> None:
    result = clarify("run", "--tree", str(real_tree), "--scene", str(DATA / "two_bananas_left.yaml"),
                     "--detector", "detr", timeout=120)
    assert result.returncode == 2
    assert result.stderr.strip().splitlines() == [
        "clarify-bt run: --detector detr needs --detector-checkpoint DIR (a local transformers checkpoint)"]


def test_a_missing_checkpoint_folder_is_refused_in_one_line(real_tree: Path, tmp_path: Path) -> None:
    result = clarify("run", "--tree", str(real_tree), "--scene", str(DATA / "two_bananas_left.yaml"),
                     "--detector", "detr", "--detector-checkpoint", str(tmp_path / "nowhere"), timeout=120)
    assert result.returncode == 2
    assert len(result.stderr.strip().splitlines()) == 1 and "no such folder" in result.stderr


@pytest.mark.slow
def test_a_local_detr_checkpoint_drives_the_run_and_a_blind_one_fails_safely(real_tree: Path, tmp_path: Path) -> None:
    """A tiny random DETR (saved as a checkpoint would be) is what the run sees with: it finds no banana,
    so the robot never moves and the run ends with exit 1 and the reason."""
    from vision.detr import tiny_detr

    checkpoint = tmp_path / "detr"
    tiny_detr(num_queries=3).save_pretrained(checkpoint)
    report = tmp_path / "report.json"
    result = clarify("run", "--tree", str(real_tree), "--scene", str(DATA / "two_bananas_left.yaml"),
                     "--detector", "detr", "--detector-checkpoint", str(checkpoint), "--robot-model", "primitive",
                     "--report", str(report), timeout=400)
    assert result.returncode == 1, result.stdout + result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    body = json.loads(report.read_text())
    assert body["success"] is False and body["picked"] is None
    assert not any(e["kind"] == "pick_started" for e in body["events"])
    for obj in body["objects"]:  # nothing moved
        assert obj["start"] == pytest.approx(obj["end"], abs=0.01)
