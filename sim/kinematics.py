"""Inverse kinematics in a separate kinematic PyBullet client.

Why separate: solving IK means setting joint states; doing that in the physics client would teleport
the arm. The kinematic client holds the ``primitive`` model (the same kinematics as the mesh model,
loaded in milliseconds) and is only ever touched by its own worker thread.

Why our own solver: PyBullet's ``calculateInverseKinematics`` ignores joint limits unless the
null-space variant is used, and that one stalls millimetres short on the YuMi. A damped
least-squares iteration on PyBullet's Jacobian, clamped to the limits, with a few restarts from
random seeds (as dm_control does), converges to 0.5 mm reliably.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np

from sim.objects import CategorySpec, build
from sim.robot_model import ArmParts, RobotParts, prepared_urdf, resolve_parts
from core.pose import Pose, quat_conjugate, quat_multiply

log = logging.getLogger(__name__)

#: Home per arm (radians, kinematic order 1, 2, 7, 3, 4, 5, 6): the tool at (0.25, -/+0.35, 0.30) m
#: pointing down, out of the camera's view of the middle of the table; the arms mirror each other.
HOME_Q: dict[str, tuple[float, ...]] = {
    "right": (-0.63, -0.835, -0.932, 0.873, 0.08, 0.361, 0.337),
    "left": (0.63, -0.835, 0.932, 0.873, -0.08, 0.361, -0.337),
}
POSITION_TOLERANCE_M = 1e-3
#: Null-space pull toward the rest posture per iteration, and the most iterations spent on it.
POSTURE_GAIN = 0.1
POSTURE_ITERATIONS = 30
ANGLE_TOLERANCE_RAD = 0.02


@dataclass(frozen=True)
class IkSolution:
    arm: str
    q: tuple[float, ...]
    position_error_m: float
    angle_error_rad: float


def _orientation_error(q_target: np.ndarray, q_now: np.ndarray) -> np.ndarray:
    """Rotation vector taking q_now to q_target, in the world frame."""
    dq = quat_multiply(q_target, quat_conjugate(q_now))
    if dq[3] < 0:
        dq = -dq
    s = float(np.linalg.norm(dq[:3]))
    if s < 1e-12:
        return np.zeros(3)
    angle = 2 * math.atan2(s, dq[3])
    return dq[:3] / s * angle


class KinematicModel:
    """The robot in its own DIRECT client; call only from the worker thread that owns it."""

    def __init__(self) -> None:
        from sim.bullet import load_pybullet

        pb = load_pybullet()

        self._pb = pb
        self.client = pb.connect(pb.DIRECT)
        self.body = pb.loadURDF(str(prepared_urdf("primitive")), useFixedBase=True, physicsClientId=self.client)
        self.parts: RobotParts = resolve_parts(self.client, self.body)
        self._n = len(self.parts.movable_joints)
        self._obstacles: dict[str, int] = {}

    def set_scene(self, objects: dict[str, tuple[CategorySpec, Pose]], arms_q: dict[str, tuple[float, ...]]) -> None:
        """Mirror the objects (spec, body-frame pose) and the arms' joints, for collision checks.

        The first call builds a static copy of each object; later calls only move them.
        """
        pb = self._pb
        for obj_id, (spec, pose) in objects.items():
            if obj_id not in self._obstacles:
                self._obstacles[obj_id] = build(pb, self.client, spec, 0.0, 0.0, 0.0)
            com = pose.transform_point(np.array(spec.com_offset_m))
            pb.resetBasePositionAndOrientation(self._obstacles[obj_id], list(com), list(pose.orientation),
                                               physicsClientId=self.client)
        for arm_name, q in arms_q.items():
            self._set(self.parts.arms[arm_name], np.asarray(q, dtype=float))

    def collisions(self, arm_name: str, q: tuple[float, ...], ignore: frozenset[str] = frozenset(),
                   margin_m: float = 0.003) -> list[str]:
        """Objects the robot comes within ``margin_m`` of with ``arm_name`` at ``q`` (the other arm as set)."""
        self._set(self.parts.arms[arm_name], np.asarray(q, dtype=float))
        hits = []
        for obj_id, body in self._obstacles.items():
            if obj_id in ignore:
                continue
            if self._pb.getClosestPoints(self.body, body, margin_m, physicsClientId=self.client):
                hits.append(obj_id)
        return hits

    def close(self) -> None:
        try:
            self._pb.disconnect(self.client)
        except Exception:  # noqa: BLE001 - already gone
            pass

    def _set(self, arm: ArmParts, q: np.ndarray) -> None:
        for j, v in zip(arm.joints, q):
            self._pb.resetJointState(self.body, j, float(v), physicsClientId=self.client)

    def forward(self, arm_name: str, q: tuple[float, ...] | np.ndarray) -> Pose:
        """Tool pose in the base frame for the arm's joint values ``q``."""
        arm = self.parts.arms[arm_name]
        self._set(arm, np.asarray(q, dtype=float))
        state = self._pb.getLinkState(
            self.body, arm.tool_link, computeForwardKinematics=True, physicsClientId=self.client
        )
        return Pose(np.array(state[4]), np.array(state[5]))

    def _iterate(self, arm: ArmParts, target: Pose, q0: np.ndarray, iterations: int) -> IkSolution:
        pb = self._pb
        lower, upper = np.array(arm.lower), np.array(arm.upper)
        q = np.clip(q0, lower, upper)
        cols = [self.parts.ik_index(j) for j in arm.joints]
        zeros = [0.0] * self._n
        pos_err = ang_err = float("inf")
        for _ in range(iterations):
            self._set(arm, q)
            state = pb.getLinkState(self.body, arm.tool_link, computeForwardKinematics=True,
                                    physicsClientId=self.client)
            e_pos = target.position - np.array(state[4])
            e_rot = _orientation_error(target.orientation, np.array(state[5]))
            pos_err, ang_err = float(np.linalg.norm(e_pos)), float(np.linalg.norm(e_rot))
            if pos_err < POSITION_TOLERANCE_M * 0.5 and ang_err < ANGLE_TOLERANCE_RAD * 0.5:
                break
            all_q = [pb.getJointState(self.body, j, physicsClientId=self.client)[0] for j in self.parts.movable_joints]
            jac_t, jac_r = pb.calculateJacobian(self.body, arm.tool_link, [0.0, 0.0, 0.0], all_q, zeros, zeros,
                                                physicsClientId=self.client)
            jac = np.vstack([np.array(jac_t)[:, cols], np.array(jac_r)[:, cols]])
            err = np.concatenate([e_pos, 0.3 * e_rot])
            jac[3:] *= 0.3
            damping = 1e-3
            dq = jac.T @ np.linalg.solve(jac @ jac.T + damping * np.eye(6), err)
            step = float(np.max(np.abs(dq)))
            if step > 0.3:
                dq *= 0.3 / step
            q = np.clip(q + dq, lower, upper)
        return IkSolution(arm.arm, tuple(float(v) for v in q), pos_err, ang_err)

    def _polish(self, arm: ArmParts, target: Pose, sol: IkSolution, rest: np.ndarray,
                iterations: int = POSTURE_ITERATIONS) -> IkSolution:
        """Move a reached solution toward ``rest`` in the null space while the tool stays on target."""
        pb = self._pb
        lower, upper = np.array(arm.lower), np.array(arm.upper)
        cols = [self.parts.ik_index(j) for j in arm.joints]
        zeros = [0.0] * self._n
        q = np.array(sol.q)
        best = sol
        for _ in range(iterations):
            self._set(arm, q)
            state = pb.getLinkState(self.body, arm.tool_link, computeForwardKinematics=True,
                                    physicsClientId=self.client)
            e_pos = target.position - np.array(state[4])
            e_rot = _orientation_error(target.orientation, np.array(state[5]))
            candidate = IkSolution(arm.arm, tuple(float(v) for v in q), float(np.linalg.norm(e_pos)),
                                   float(np.linalg.norm(e_rot)))
            if reached(candidate):
                best = candidate
            all_q = [pb.getJointState(self.body, j, physicsClientId=self.client)[0] for j in self.parts.movable_joints]
            jac_t, jac_r = pb.calculateJacobian(self.body, arm.tool_link, [0.0, 0.0, 0.0], all_q, zeros, zeros,
                                                physicsClientId=self.client)
            jac = np.vstack([np.array(jac_t)[:, cols], np.array(jac_r)[:, cols]])
            jac[3:] *= 0.3
            pinv = np.linalg.pinv(jac, rcond=1e-3)
            pull = (np.eye(len(cols)) - pinv @ jac) @ (POSTURE_GAIN * (rest - q))
            if float(np.max(np.abs(pull))) < 1e-3:
                break
            q = np.clip(q + pinv @ np.concatenate([e_pos, 0.3 * e_rot]) + pull, lower, upper)
        return best

    def solve(self, arm_name: str, target: Pose, seed: tuple[float, ...] | None = None,
              rng: np.random.Generator | None = None, restarts: int = 4,
              rest: tuple[float, ...] | None = None,
              rest_iterations: int = POSTURE_ITERATIONS) -> IkSolution:
        """Best joint solution for the tool at ``target``; check ``reached`` on the result.

        ``rest``: a posture a reached solution is then moved toward in the arm's null space (the
        seventh joint's freedom), so solutions across the workspace stay on one branch, away from
        the joint limits, and joint-space moves between them stay short. ``rest_iterations``: how
        far toward it in one call; a few per call drift the posture gently when a caller solves
        at a high rate along a path (the lead-through), instead of swinging the elbow at once.
        """
        arm = self.parts.arms[arm_name]
        rng = rng if rng is not None else np.random.default_rng(0)
        starts = [np.array(seed if seed is not None else HOME_Q[arm_name], dtype=float)]
        if seed is not None:
            starts.append(np.array(HOME_Q[arm_name]))
        lower, upper = np.array(arm.lower), np.array(arm.upper)
        for _ in range(restarts):
            starts.append(np.array(HOME_Q[arm_name]) + rng.normal(0.0, 0.6, size=7))
        best: IkSolution | None = None
        for start in starts:
            sol = self._iterate(arm, target, np.clip(start, lower, upper), 150)
            if best is None or (sol.position_error_m + 0.05 * sol.angle_error_rad) < (
                best.position_error_m + 0.05 * best.angle_error_rad
            ):
                best = sol
            if reached(best):
                break
        assert best is not None
        if rest is not None and reached(best):
            best = self._polish(arm, target, best, np.array(rest, dtype=float), rest_iterations)
        return best


def reached(sol: IkSolution) -> bool:
    """True when the solution puts the tool within the tolerances."""
    return sol.position_error_m <= POSITION_TOLERANCE_M and sol.angle_error_rad <= ANGLE_TOLERANCE_RAD
