"""The IK solver's Jacobian against the arm's own forward kinematics, and its solutions on target."""

from __future__ import annotations

import numpy as np
import pytest

from core.pose import Pose, quat_multiply
from sim.kinematics import HOME_Q, KinematicModel, reached


@pytest.fixture(scope="module")
def model():
    kinematic = KinematicModel()
    yield kinematic
    kinematic.close()


def _rotation_vector(q: np.ndarray) -> np.ndarray:
    """The rotation vector of a unit quaternion (x, y, z, w)."""
    if q[3] < 0:
        q = -q
    s = float(np.linalg.norm(q[:3]))
    return np.zeros(3) if s < 1e-12 else q[:3] * (2.0 * np.arctan2(s, q[3]) / s)


@pytest.mark.parametrize("arm", ["right", "left"])
def test_the_jacobian_is_the_derivative_of_the_tool_pose(model: KinematicModel, arm: str) -> None:
    rng = np.random.default_rng(3)
    for _ in range(5):
        q = np.array(HOME_Q[arm]) + rng.normal(0.0, 0.4, size=7)
        jac = model.jacobian(arm, q)
        # Central differences over a milliradian: PyBullet's link poses carry single precision.
        h = 1e-3
        for joint in range(7):
            dq = np.zeros(7)
            dq[joint] = h
            ahead, behind = model.forward(arm, q + dq), model.forward(arm, q - dq)
            linear = (ahead.position - behind.position) / (2 * h)
            conjugate = behind.orientation * np.array([-1.0, -1.0, -1.0, 1.0])
            angular = _rotation_vector(quat_multiply(ahead.orientation, conjugate)) / (2 * h)
            assert np.allclose(jac[:3, joint], linear, atol=1e-3), (joint, jac[:3, joint], linear)
            assert np.allclose(jac[3:, joint], 0.3 * angular, atol=1e-3), (joint, jac[3:, joint], angular)

@pytest.mark.parametrize(("arm", "xyz"), [("right", (0.40, -0.20, 0.15)), ("left", (0.35, 0.25, 0.20)),
                                          ("right", (0.50, 0.10, 0.12))])
def test_a_reachable_pose_is_solved_within_tolerance(model: KinematicModel, arm: str, xyz) -> None:
    target = Pose(np.array(xyz), np.array([1.0, 0.0, 0.0, 0.0]))  # pointing down
    sol = model.solve(arm, target)
    assert reached(sol), (sol.position_error_m, sol.angle_error_rad)
    tool = model.forward(arm, sol.q)
    assert float(np.linalg.norm(tool.position - target.position)) <= 1e-3
