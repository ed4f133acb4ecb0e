"""Teaching by demonstration: recorded demos cluster in the frames of the demonstrated task."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from agent.cli import main
from core.demonstrations import load_demonstrations
from sim.demonstrator import record_demonstrations
from sim.scene import SceneError, default_scene, demonstration_scene


def test_three_demos_agree_in_object_and_bowl_frames(tmp_path: Path) -> None:
    demo_set = record_demonstrations(demonstration_scene(), 3, tmp_path / "demos", seed=3)
    assert demo_set.frames == ("banana", "bowl", "apple", "abb_yumi_base_link")
    loaded = load_demonstrations(tmp_path / "demos")
    picks = np.array([d.actions[0].position("banana") for d in loaded.demonstrations])
    drops = np.array([d.actions[1].position("bowl") for d in loaded.demonstrations])
    picks_base = np.array([d.actions[0].position("abb_yumi_base_link") for d in loaded.demonstrations])
    assert [a.type for a in loaded.demonstrations[0].actions] == ["pick", "drop"]
    assert np.ptp(picks, axis=0).max() < 0.02  # the pick agrees in the banana frame ...
    assert np.ptp(picks_base, axis=0)[:2].max() > 0.02  # ... not in the base frame (objects moved)
    assert np.ptp(drops, axis=0).max() < 0.03
    assert abs(picks[:, 2].mean() + 0.01) < 0.005  # about 1 cm below the banana's top, like the paper
    quat = loaded.demonstrations[0].actions[0].pose_in_frame["abb_yumi_base_link"].orientation
    assert abs(quat[0]) > 0.9  # gripper pointing down: [1, 0, 0, 0] up to yaw


def test_learning_finds_the_demonstrated_frames(tmp_path: Path) -> None:
    import bt.learning as learning
    demo_set = record_demonstrations(demonstration_scene(), 3, None, seed=5)
    task = learning.learn_tree(demo_set)
    text = task.describe()
    assert "pick  banana     in banana" in text and "in bowl" in text


def test_ambiguous_scene_is_refused() -> None:
    with pytest.raises(SceneError, match="exactly one banana"):
        record_demonstrations(default_scene(), 1, None)


def test_record_demos_command_writes_paper_format(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["record-demos", "-n", "3", "-o", str(tmp_path / "d"), "--seed", "1"]) == 0
    assert (tmp_path / "d" / "info.yaml").is_file() and (tmp_path / "d" / "demo3" / "data_2.yaml").is_file()


def test_record_demos_gui_without_display_is_bad_input(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                       capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert main(["record-demos", "-o", str(tmp_path / "d"), "--gui"]) == 2
    err = capsys.readouterr().err.strip()
    assert "needs a display" in err and len(err.splitlines()) == 1
