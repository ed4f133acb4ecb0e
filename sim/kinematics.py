"""Inverse kinematics in a separate kinematic PyBullet client.

Why separate: solving IK means setting joint states; doing that in the physics client would teleport
the arm. The kinematic client holds the ``primitive`` model (the same kinematics as the mesh model,
loaded in milliseconds) and is only ever touched by its own worker thread.

Why our own solver: PyBullet's ``calculateInverseKinematics`` ignores joint limits unless the
null-space variant is used, and that one stalls millimetres short on the YuMi. A damped
least-squares iteration on the geometric Jacobian (sim.serial_chain: the client's own chain, in plain
floats), its step kept within the joint limits, with a few restarts from random seeds (as dm_control
does), converges to 0.5 mm reliably.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from sim.objects import CategorySpec, build
from sim.serial_chain import SerialChain, quaternion_of
from sim.robot_model import FINGER_TRAVEL_M, ArmParts, RobotParts, prepared_urdf, resolve_parts
from core.pose import Pose

log = logging.getLogger(__name__)

#: Home per arm (radians, kinematic order 1, 2, 7, 3, 4, 5, 6): the tool at (0.25, -/+0.35, 0.30) m
#: pointing down, out of the camera's view of the middle of the table; the arms mirror each other.
HOME_Q: dict[str, tuple[float, ...]] = {
    "right": (-0.63, -0.835, -0.932, 0.873, 0.08, 0.361, 0.337),
    "left": (0.63, -0.835, 0.932, 0.873, -0.08, 0.361, -0.337),
}
POSITION_TOLERANCE_M = 1e-3
#: The looser tolerance of via points between key poses (a few millimetres off is fine there).
VIA_POSITION_TOLERANCE_M = 0.004
VIA_ANGLE_TOLERANCE_RAD = 0.05
#: Null-space pull toward the rest posture per iteration, and the most iterations spent on it.
POSTURE_GAIN = 0.1
POSTURE_ITERATIONS = 30
ANGLE_TOLERANCE_RAD = 0.02
#: Damping of the least-squares step (J J^T + this) in the solver's iteration.
_DAMPING = 1e-3 * np.eye(6)
#: A start is given up when, over the last ``STALL_WINDOW_ITERATIONS``, its error fell by less than
#: ``STALL_GAIN`` while still well beyond even a via point's tolerance (``STALL_FAR_FACTOR`` times it).
#: Why: a start that converges does so within a few dozen iterations; one stuck against a joint limit
#: creeps by about a percent every ten, which over the whole budget cannot bring it within the via
#: tolerance, and such starts were most of the solver's iterations. Near a tolerance it keeps going,
#: so every start that the full budget would have brought within one still gets there.
STALL_WINDOW_ITERATIONS = 10
STALL_GAIN = 0.02
STALL_FAR_FACTOR = 2.5
#: A start is also given up, near a tolerance or not, once its error has stopped moving: less than this
#: fraction gained over the window. Why: such a start sits against a joint limit where the target is
#: out of its reach; its steps have shrunk to nothing and the rest of the budget would not change it.
FIXED_POINT_GAIN = 1e-3


@dataclass(frozen=True)
class IkSolution:
    arm: str
    q: tuple[float, ...]
    position_error_m: float
    angle_error_rad: float


def _pinv(a: np.ndarray, rcond: float = 1e-3) -> np.ndarray:
    """``np.linalg.pinv(a, rcond)``, the same operations without its checks (a third of its cost here)."""
    u, s, vt = np.linalg.svd(a, full_matrices=False)
    large = s > rcond * s.max()
    inv = np.divide(1.0, s, where=large, out=np.zeros_like(s))
    return vt.T @ (inv[:, np.newaxis] * u.T)


class KinematicModel:
    """The robot in its own DIRECT client; call only from the worker thread that owns it."""

    def __init__(self) -> None:
        from sim.bullet import load_pybullet

        pb = load_pybullet()

        self._pb = pb
        self.client = pb.connect(pb.DIRECT)
        self.body = pb.loadURDF(str(prepared_urdf("primitive")), useFixedBase=True, physicsClientId=self.client)
        self.parts: RobotParts = resolve_parts(self.client, self.body)
        # The fingers stand open, as they are whenever an arm moves toward a grasp: checked closed,
        # an open finger landing on a neighbour (a banana's tip 2 cm from the grasp) went unseen.
        for arm in self.parts.arms.values():
            for finger in arm.fingers:
                pb.resetJointState(self.body, finger, FINGER_TRAVEL_M, physicsClientId=self.client)
        self._obstacles: dict[str, int] = {}
        self._limits = {name: (np.array(arm.lower), np.array(arm.upper)) for name, arm in self.parts.arms.items()}
        self._chains = {name: SerialChain.measured(pb, self.client, self.body, arm.joints, arm.tool_link)
                        for name, arm in self.parts.arms.items()}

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

    def finger_floor_m(self, arm_name: str, q: tuple[float, ...]) -> float:
        """Height of the lowest point of the arm's open fingers at ``q`` (their bounding boxes), metres.

        Why: a gripper rolled off the vertical brings its lower fingertip toward the table, which the
        object checks do not see; the boxes round up by PyBullet's margin, about 2 mm.
        """
        arm = self.parts.arms[arm_name]
        self._set(arm, np.asarray(q, dtype=float))
        return min(float(self._pb.getAABB(self.body, link, physicsClientId=self.client)[0][2])
                   for link in arm.finger_links)

    def close(self) -> None:
        try:
            self._pb.disconnect(self.client)
        except Exception:  # noqa: BLE001 - already gone
            pass

    def _set(self, arm: ArmParts, q: np.ndarray) -> None:
        """Set the arm's seven joints in one call."""
        self._pb.resetJointStatesMultiDof(self.body, list(arm.joints), [[float(v)] for v in q],
                                          physicsClientId=self.client)

    def forward(self, arm_name: str, q: tuple[float, ...] | np.ndarray) -> Pose:
        """Tool pose in the base frame for the arm's joint values ``q``."""
        arm = self.parts.arms[arm_name]
        self._set(arm, np.asarray(q, dtype=float))
        state = self._pb.getLinkState(
            self.body, arm.tool_link, computeForwardKinematics=True, physicsClientId=self.client
        )
        return Pose(np.array(state[4]), np.array(state[5]))

    def jacobian(self, arm_name: str, q: tuple[float, ...] | np.ndarray) -> np.ndarray:
        """The tool's 6 x 7 Jacobian at ``q``: linear velocity (m/rad), then angular velocity x 0.3."""
        return self._chains[arm_name].tool_frame_and_jacobian([float(v) for v in q])[2]

    @staticmethod
    def _tool_error(position: Sequence[float], orientation: Sequence[float],
                    target: tuple[float, ...]) -> tuple[np.ndarray, float, float]:
        """The error of a tool at ``position``, ``orientation`` to ``target`` (x, y, z, qx, qy, qz, qw).

        Returns the 6-vector the solver steps on (position, then 0.3 x the rotation vector that
        takes the tool's orientation to the target's, in the world frame), the position error (m)
        and the angle error (rad).
        Plain float arithmetic: a handful of numbers, where numpy's per-call overhead was most of
        the cost of an iteration.
        """
        px, py, pz = position
        bx, by, bz, bw = orientation
        tx, ty, tz, ax, ay, az, aw = target
        ex, ey, ez = tx - px, ty - py, tz - pz
        # target * conjugate(now), as core.pose.quat_multiply writes it
        bx, by, bz = -bx, -by, -bz
        dx = aw * bx + ax * bw + ay * bz - az * by
        dy = aw * by - ax * bz + ay * bw + az * bx
        dz = aw * bz + ax * by - ay * bx + az * bw
        dw = aw * bw - ax * bx - ay * by - az * bz
        if dw < 0:
            dx, dy, dz, dw = -dx, -dy, -dz, -dw
        s = math.sqrt(dx * dx + dy * dy + dz * dz)
        if s < 1e-12:
            rx = ry = rz = 0.0
        else:
            k = 2 * math.atan2(s, dw) / s
            rx, ry, rz = dx * k, dy * k, dz * k
        err = np.array([ex, ey, ez, 0.3 * rx, 0.3 * ry, 0.3 * rz])
        return err, math.sqrt(ex * ex + ey * ey + ez * ez), math.sqrt(rx * rx + ry * ry + rz * rz)

    def _iterate(self, arm: ArmParts, target: Pose, q0: np.ndarray, iterations: int) -> IkSolution:
        lower, upper = self._limits[arm.arm]
        goal = (*target.position.tolist(), *target.orientation.tolist())
        q = np.clip(q0, lower, upper)
        pos_err = ang_err = float("inf")
        costs: list[float] = []
        chain = self._chains[arm.arm]
        evaluated = q
        for _ in range(iterations):
            evaluated = q
            position, rotation, jac = chain.tool_frame_and_jacobian(q.tolist())
            err, pos_err, ang_err = self._tool_error(position, quaternion_of(rotation), goal)
            if pos_err < POSITION_TOLERANCE_M * 0.5 and ang_err < ANGLE_TOLERANCE_RAD * 0.5:
                break
            costs.append(pos_err + 0.05 * ang_err)
            if _stalled(costs, pos_err, ang_err):
                break
            dq = _step_within_limits(jac, err, q, lower, upper)
            step = float(np.max(np.abs(dq)))
            if step > 0.3:
                dq *= 0.3 / step
            q = np.clip(q + dq, lower, upper)
        self._set(arm, evaluated)  # the client holds the arm as the solver left it, for the checks that follow
        return IkSolution(arm.arm, tuple(q.tolist()), pos_err, ang_err)

    def _polish(self, arm: ArmParts, target: Pose, sol: IkSolution, rest: np.ndarray,
                iterations: int = POSTURE_ITERATIONS) -> IkSolution:
        """Move a reached solution toward ``rest`` in the null space while the tool stays on target."""
        lower, upper = self._limits[arm.arm]
        goal = (*target.position.tolist(), *target.orientation.tolist())
        eye = np.eye(len(arm.joints))
        q = np.array(sol.q)
        best = sol
        chain = self._chains[arm.arm]
        evaluated = q
        for _ in range(iterations):
            evaluated = q
            position, rotation, jac = chain.tool_frame_and_jacobian(q.tolist())
            err, pos_err, ang_err = self._tool_error(position, quaternion_of(rotation), goal)
            if pos_err <= POSITION_TOLERANCE_M and ang_err <= ANGLE_TOLERANCE_RAD:  # reached()
                best = IkSolution(arm.arm, tuple(q.tolist()), pos_err, ang_err)
            pinv = _pinv(jac)
            pull = (eye - pinv @ jac) @ (POSTURE_GAIN * (rest - q))
            if float(np.max(np.abs(pull))) < 1e-3:
                break
            q = np.clip(q + pinv @ err + pull, lower, upper)
        self._set(arm, evaluated)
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


def _damped_step(jac: np.ndarray, err: np.ndarray) -> np.ndarray:
    """The damped least-squares step ``J^T (J J^T + D)^-1 err``."""
    return jac.T @ np.linalg.solve(jac @ jac.T + _DAMPING, err)


def _step_within_limits(jac: np.ndarray, err: np.ndarray, q: np.ndarray, lower: np.ndarray,
                        upper: np.ndarray) -> np.ndarray:
    """The damped step, with each joint the step would carry past a limit stopped at it and the others
    solved again for what that joint no longer does.

    Why: clamping the plain step throws away part of the motion the other joints were balanced against,
    so the tool moved off target (a start 1 mm away ended several mm away) and crept back over the
    whole iteration budget; most of the solver's iterations went there.
    """
    dq = _damped_step(jac, err)
    fixed = np.zeros(len(q), dtype=bool)
    for _ in range(3):
        over = ((q + dq < lower) | (q + dq > upper)) & ~fixed
        if not over.any():
            break
        fixed |= over
        to_limit = np.clip(q + dq, lower, upper) - q
        dq = np.where(fixed, to_limit, 0.0)
        free = ~fixed
        if free.any():
            dq[free] = _damped_step(jac[:, free], err - jac[:, fixed] @ to_limit[fixed])
    return dq


def _stalled(costs: list[float], pos_err_m: float, ang_err_rad: float) -> bool:
    """True when a start creeps (see ``STALL_GAIN``) far from every tolerance, or has stopped moving
    (``FIXED_POINT_GAIN``); ``costs`` per iteration so far."""
    window = STALL_WINDOW_ITERATIONS
    if len(costs) <= 2 * window or costs[-1] <= (1.0 - STALL_GAIN) * costs[-1 - window]:
        return False
    if costs[-1] > (1.0 - FIXED_POINT_GAIN) * costs[-1 - window]:
        return True
    return (pos_err_m > STALL_FAR_FACTOR * VIA_POSITION_TOLERANCE_M
            or ang_err_rad > STALL_FAR_FACTOR * VIA_ANGLE_TOLERANCE_RAD)


def reached(sol: IkSolution) -> bool:
    """True when the solution puts the tool within the tolerances."""
    return sol.position_error_m <= POSITION_TOLERANCE_M and sol.angle_error_rad <= ANGLE_TOLERANCE_RAD


def via_reached(sol: IkSolution) -> bool:
    """True when the solution is good enough for a via point between key poses (:func:`reached` for key poses)."""
    return sol.position_error_m <= VIA_POSITION_TOLERANCE_M and sol.angle_error_rad <= VIA_ANGLE_TOLERANCE_RAD
