"""``ros sim`` checks its scene as its own robot model and camera see it, before any node starts."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import yaml

from tests.conftest import REPO

#: The primitive robot's arm hides the first banana from the camera; the YuMi's meshes leave it in view.
HIDDEN_FOR_PRIMITIVE = {"objects": [
    {"category": "banana", "position": [0.30, -0.47]},
    {"category": "banana", "position": [0.48, -0.47], "intended": True},
    {"category": "bowl", "position": [0.52, 0.0]}]}


def test_ros_sim_refuses_a_scene_its_robot_model_does_not_see(tmp_path: Path, ros_env: dict[str, str]) -> None:
    scene = tmp_path / "scene.yaml"
    scene.write_text(yaml.safe_dump(HIDDEN_FOR_PRIMITIVE))
    result = subprocess.run([sys.executable, "-m", "agent", "ros", "sim", "--scene", str(scene), "--robot-model",
                             "primitive"], cwd=REPO, env=ros_env, text=True, capture_output=True, timeout=120)
    assert result.returncode == 2, result.stdout + result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "obj0 (banana)" in lines[0] and "camera's view" in lines[0], result.stderr
