"""Rigid-body poses in metres, quaternions in ROS order (x, y, z, w).

Why here: vision names frames and bt/ acts in them; both need the same small, dependency-free
pose algebra, and neither may import PyBullet.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

Vector = NDArray[np.float64]


def quat_multiply(a: Vector, b: Vector) -> Vector:
    """Hamilton product a*b of (x, y, z, w) quaternions."""
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return np.array(
        [
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz,
        ]
    )


def quat_conjugate(q: Vector) -> Vector:
    return np.array([-q[0], -q[1], -q[2], q[3]])


def quat_from_yaw(yaw_rad: float) -> Vector:
    return np.array([0.0, 0.0, math.sin(yaw_rad / 2), math.cos(yaw_rad / 2)])


def quat_from_rpy(roll: float, pitch: float, yaw: float) -> Vector:
    """Fixed-axis X, then Y, then Z rotation (the ROS/PyBullet convention)."""
    qx = np.array([math.sin(roll / 2), 0.0, 0.0, math.cos(roll / 2)])
    qy = np.array([0.0, math.sin(pitch / 2), 0.0, math.cos(pitch / 2)])
    qz = quat_from_yaw(yaw)
    return quat_multiply(qz, quat_multiply(qy, qx))


def yaw_of(q: Vector) -> float:
    x, y, z, w = q
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def rotate(q: Vector, v: Vector) -> Vector:
    """Rotate vector v by unit quaternion q."""
    qv = np.array([v[0], v[1], v[2], 0.0])
    return quat_multiply(quat_multiply(q, qv), quat_conjugate(q))[:3]


def rotation_matrix(q: Sequence[float]) -> tuple[float, float, float, float, float, float, float, float, float]:
    """The rotation matrix of a unit quaternion (x, y, z, w), its nine entries row by row, in plain floats
    (for loops where numpy's per-call cost is most of the work: the IK solver, the physics snapshot)."""
    x, y, z, w = q
    return (1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),
            2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
            2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y))


def _normalised(q: Vector) -> Vector:
    n = float(np.linalg.norm(q))
    if n < 1e-12:
        raise ValueError("quaternion of zero length")
    return q / n


@dataclass(frozen=True)
class Pose:
    """A frame: ``position`` in metres and ``orientation`` (x, y, z, w) in its parent frame."""

    position: Vector = field(default_factory=lambda: np.zeros(3))
    orientation: Vector = field(default_factory=lambda: np.array([0.0, 0.0, 0.0, 1.0]))

    def __post_init__(self) -> None:
        object.__setattr__(self, "position", np.asarray(self.position, dtype=float).reshape(3))
        object.__setattr__(self, "orientation", _normalised(np.asarray(self.orientation, dtype=float).reshape(4)))

    @staticmethod
    def from_xyz_yaw(x: float, y: float, z: float, yaw_rad: float = 0.0) -> Pose:
        return Pose(np.array([x, y, z]), quat_from_yaw(yaw_rad))

    def compose(self, child: Pose) -> Pose:
        """The pose of ``child`` (given in this frame) in this frame's parent."""
        return Pose(
            self.position + rotate(self.orientation, child.position),
            quat_multiply(self.orientation, child.orientation),
        )

    def inverse(self) -> Pose:
        q_inv = quat_conjugate(self.orientation)
        return Pose(-rotate(q_inv, self.position), q_inv)

    def transform_point(self, point: Vector) -> Vector:
        return self.position + rotate(self.orientation, np.asarray(point, dtype=float))

    def relative_to(self, frame: Pose) -> Pose:
        """This pose expressed in ``frame`` (both given in the same parent)."""
        return frame.inverse().compose(self)

    @property
    def yaw_rad(self) -> float:
        return yaw_of(self.orientation)

    def as_lists(self) -> tuple[list[float], list[float]]:
        return [float(v) for v in self.position], [float(v) for v in self.orientation]
