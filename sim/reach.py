"""Reachability of table positions: can either arm put its tool there, pointing down?

Why: a scene that puts an object where no arm reaches should be refused when it is loaded, with
a clear message, not discovered as a failed pick minutes into a run. The check is the real IK of
:mod:`sim.kinematics`, so it agrees with what the skills will do.
"""

from __future__ import annotations

import math

import numpy as np

from sim.kinematics import KinematicModel, reached
from sim.objects import CATEGORIES
from sim.robot_model import ARMS
from sim.scene import PlacedObject
from core.pose import Pose, quat_from_rpy

#: Containers are reached when the tool gets this high above their grasp frame (where it drops).
CONTAINER_DROP_HEIGHT_M = 0.10


def down_pose(position: np.ndarray, yaw_rad: float) -> Pose:
    """Tool at ``position`` pointing down, its x axis at ``yaw_rad``."""
    return Pose(position, quat_from_rpy(math.pi, 0.0, yaw_rad))


class ReachChecker:
    """Owns a kinematic client; use from one thread, close when done."""

    def __init__(self) -> None:
        self._model = KinematicModel()

    def close(self) -> None:
        self._model.close()

    def reachable(self, position: np.ndarray, yaw_rad: float) -> str | None:
        """The first arm that reaches ``position`` pointing down at ``yaw`` or ``yaw + pi``; None if neither."""
        for arm in _arms_by_side(float(position[1])):
            for yaw in (yaw_rad, yaw_rad + math.pi):
                if reached(self._model.solve(arm, down_pose(position, yaw), restarts=2)):
                    return arm
        return None

    def object_reachable(self, obj: PlacedObject) -> bool:
        spec = CATEGORIES[obj.category]
        gx, gy, gz = spec.grasp_offset_m
        c, s = math.cos(obj.yaw_rad), math.sin(obj.yaw_rad)
        point = np.array([obj.x_m + c * gx - s * gy, obj.y_m + s * gx + c * gy, gz])
        if spec.opening_radius_m > 0:
            point[2] += CONTAINER_DROP_HEIGHT_M
        return self.reachable(point, obj.yaw_rad) is not None


def _arms_by_side(y_m: float) -> tuple[str, ...]:
    """The arm on the object's side first (the right arm is at -y)."""
    return ARMS if y_m < 0 else tuple(reversed(ARMS))
