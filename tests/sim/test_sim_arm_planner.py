"""Arm planning on the kinematic client alone: corridors kept, straight lines straight, no flips."""

from __future__ import annotations

import math

import numpy as np
import pytest

from core.robot import UnreachableError
from sim.kinematics import HOME_Q, KinematicModel
from sim.arm_planner import JOINT_STEP_RAD, JUMP_PER_STEP_RAD, TOOL_STEP_M, ArmPlanner, Corridor, tilt_of
from sim.reach import down_pose


@pytest.fixture(scope="module")
def planner():
    model = KinematicModel()
    yield ArmPlanner(model, np.random.default_rng(0))
    model.close()


def _key(planner: ArmPlanner, arm: str, xyz: tuple[float, float, float], yaw: float = 0.0) -> tuple[float, ...]:
    found = planner.solve_down(arm, np.array(xyz), [yaw, yaw + math.pi / 2, yaw - math.pi / 2], tuple(HOME_Q[arm]))
    assert found, f"{arm} arm does not reach {xyz}"
    return found[0][1].q


@pytest.mark.parametrize(("arm", "start", "end"), [
    ("right", (0.40, -0.18, 0.20), (0.55, 0.25, 0.20)),   # experiment b: across to the bowl
    ("left", (0.45, 0.20, 0.20), (0.40, -0.25, 0.20)),
])
def test_transport_across_the_table_stays_in_its_corridor(planner: ArmPlanner, arm: str, start, end) -> None:
    qa, qb = _key(planner, arm, start), _key(planner, arm, end)
    corridor = Corridor(min_tool_z_m=0.15)
    path = planner.joint_path(arm, qa, qb, corridor)
    assert np.allclose(path[-1], qb)
    previous_q, previous_p = np.array(qa), planner.model.forward(arm, qa).position
    for q in path:
        pose = planner.model.forward(arm, q)
        assert corridor.allows(pose), (pose.position, tilt_of(pose))
        assert float(np.max(np.abs(np.array(q) - previous_q))) <= JOINT_STEP_RAD * 1.01
        assert float(np.linalg.norm(pose.position - previous_p)) <= TOOL_STEP_M * 1.1
        previous_q, previous_p = np.array(q), pose.position


def test_straight_descent_is_straight_and_smooth(planner: ArmPlanner) -> None:
    top = _key(planner, "right", (0.49, 0.165, 0.20))  # the right arm reaching over to the left side
    path = planner.line("right", top, [np.array([0.49, 0.165, 0.117])])
    previous = np.array(top)
    for q in path:
        pose = planner.model.forward("right", q)
        assert np.linalg.norm(pose.position[:2] - np.array([0.49, 0.165])) < 0.004
        assert tilt_of(pose) < 0.05
        assert float(np.max(np.abs(np.array(q) - previous))) <= JUMP_PER_STEP_RAD
        previous = np.array(q)
    assert abs(planner.model.forward("right", path[-1]).position[2] - 0.117) < 0.002


def test_key_poses_prefer_the_home_branch(planner: ArmPlanner) -> None:
    """A grasp near the robot's side is solved near home, not on a folded branch at a joint limit."""
    q = _key(planner, "right", (0.36, -0.26, 0.20), math.radians(43.5))
    parts = planner.model.parts.arms["right"]
    margin = min(min(v - lo, hi - v) for v, lo, hi in zip(q, parts.lower, parts.upper))
    assert margin > 0.1
    assert float(np.max(np.abs(np.array(q) - np.array(HOME_Q["right"])))) < 1.5


def test_line_out_of_reach_raises_unreachable(planner: ArmPlanner) -> None:
    top = _key(planner, "right", (0.45, -0.20, 0.20))
    with pytest.raises(UnreachableError, match="cannot reach"):
        planner.line("right", top, [np.array([1.10, -0.20, 0.20])])


def test_down_pose_is_pointing_down() -> None:
    assert tilt_of(down_pose(np.zeros(3), 1.0)) < 1e-6
