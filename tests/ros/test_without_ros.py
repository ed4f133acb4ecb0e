"""Without the ROS 2 wheels: ``clarify-bt ros`` says in one line how to install them (exit 2), and
every other command still works."""

from __future__ import annotations

import subprocess
import sys

import pytest

from tests.conftest import PAPER_DEMOS, REPO, require

#: Runs the CLI in a Python where ``import rclpy`` fails, as it does without the extra.
NO_ROS = "import sys; sys.modules['rclpy'] = None; from agent.cli import main; sys.exit(main(sys.argv[1:]))"


def _clarify_without_ros(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-c", NO_ROS, *args], cwd=REPO, text=True, capture_output=True,
                          timeout=120)


@pytest.mark.parametrize("args", [("ros",), ("ros", "sim", "--scene", "tests/data/two_bananas_left.yaml"),
                                  ("ros", "agent", "--tree", "t.yaml"), ("ros", "voice")])
def test_ros_without_the_wheels_is_one_line_and_exit_2(args):
    result = _clarify_without_ros(*args)
    assert result.returncode == 2, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "pip install 'clarify-bt[ros]'" in lines[0], result.stderr


def test_other_commands_work_without_the_wheels(tmp_path):
    demos = require(PAPER_DEMOS / "banana_in_bowl_hri")
    result = _clarify_without_ros("learn", str(demos), "-o", str(tmp_path / "tree.yaml"))
    assert result.returncode == 0, result.stderr
    assert (tmp_path / "tree.yaml").exists()
