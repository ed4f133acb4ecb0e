"""The learned grasp orientation treats a parallel gripper turned half a turn as the same grasp."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bt.learning.frame_inference import mean_gripper_orientation
from core.pose import quat_from_yaw, quat_multiply, rotate


def down(yaw_deg: float) -> np.ndarray:
    return quat_multiply(quat_from_yaw(math.radians(yaw_deg)), np.array([1.0, 0.0, 0.0, 0.0]))


def tool_yaw_deg(q: np.ndarray) -> float:
    x = rotate(q, np.array([1.0, 0.0, 0.0]))
    return math.degrees(math.atan2(x[1], x[0]))


@pytest.mark.parametrize("yaws, expected", [([10, 190], 10), ([-80, 100, 95], 98.3), ([30, 30, 30], 30)])
def test_half_turned_grasps_average_to_one_grasp_pointing_down(yaws, expected):
    mean = mean_gripper_orientation(np.array([down(y) for y in yaws]))
    assert rotate(mean, np.array([0.0, 0.0, 1.0]))[2] == pytest.approx(-1.0)
    assert (tool_yaw_deg(mean) - expected + 90) % 180 - 90 == pytest.approx(0.0, abs=0.5)


def test_the_real_banana_grasp_closes_across_the_banana(paper_demos):
    from core.demonstrations import load_demonstrations
    from bt.learning import learn_tree

    learned = learn_tree(load_demonstrations(paper_demos / "banana_in_bowl_hri"))
    pick = next(n for n in learned.tree.walk() if n.kind == "pick")
    yaw = tool_yaw_deg(np.array(pick.params["orientation"]))
    # Tool x along the banana (its frame's x), so the fingers (tool y) close across it.
    assert abs((yaw + 90) % 180 - 90) < 30
