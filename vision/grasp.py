"""Grasp frames from a mask and depth: per-category heuristics, as in the paper.

Why here, apart from the detectors: every detector (the simulator's segmentation, DETR, a real
one) ends with a mask and a depth image, and the frame an object is known by is its *grasp frame*
(sim/objects.py states the convention): z up, x along the object's main axis, the origin at

* **elongated** objects (banana, carrot, …): the midpoint of a segment cut across the mask at the
  middle of its main axis, on the top surface; the gripper closes along that segment (the frame's
  y axis), so the grasp yaw is across the object. A banana's bend tells its +y (the outer side of
  the arc), so its yaw is known over the full circle, not only up to a half turn;
* **bottle**: on its axis (found from the cap, which a top-down camera always sees) at
  ``bottle_height_fraction`` of its height: the paper grasps low on the body; the simulated YuMi
  grasps the neck, since its 50 mm stroke cannot close on a 66 mm body, hence the default 1.0;
* **containers**: bowl: the centre of the rim circle, at the inner bottom; cup: the rim centre;
* anything else: the centre of its top surface (the mask's centre seen from above).

Points come from :func:`mask_points_in_base`: each mask pixel back-projected with the camera
matrix at its metric depth, then moved to the base frame with the camera's pose.
"""

from __future__ import annotations

from core.errors import TaskFailedError
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from vision.camera import CameraFrame
from core.pose import Pose

ELONGATED = frozenset({"banana", "carrot", "knife", "spoon", "fork", "toothbrush", "hot dog"})
BENT = frozenset({"banana"})
RIMMED = frozenset({"cup", "wine glass", "vase"})
BOWLS = frozenset({"bowl"})
BOTTLES = frozenset({"bottle"})


class GraspError(TaskFailedError, ValueError):
    """Too few points to place a grasp frame (an object almost hidden)."""


@dataclass(frozen=True)
class GraspSettings:
    """Tuning of the heuristics; lengths in metres."""

    #: depth of the band below the highest point taken as the top surface
    top_band_m: float = 0.006
    #: half width of the cut across an elongated object, as a fraction of its length
    cut_fraction: float = 0.06
    #: where a bottle is grasped along its height (0 = table, 1 = cap); see the module docstring
    bottle_height_fraction: float = 1.0
    #: a top outline this much longer than wide gets a yaw along its long side; rounder ones yaw 0
    elongation_ratio: float = 1.6
    min_points: int = 12


def mask_points_in_base(frame: CameraFrame, mask: NDArray[np.bool_]) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """3-D points (N, 3) in the base frame of the mask's pixels with valid depth, and their (v, u) pixels."""
    vs, us = np.nonzero(mask)
    depth = frame.depth_m[vs, us].astype(float)
    valid = np.isfinite(depth) & (depth > 0)
    vs, us, depth = vs[valid], us[valid], depth[valid]
    k = frame.intrinsics
    optical = np.stack([(us - k.cx) * depth / k.fx, (vs - k.cy) * depth / k.fy, depth], axis=1)
    pose = frame.camera_in_base
    return optical @ rotation_matrix(pose.orientation).T + pose.position, np.stack([vs, us], axis=1)


def rotation_matrix(q: NDArray[np.float64]) -> NDArray[np.float64]:
    """3x3 rotation of the unit quaternion (x, y, z, w)."""
    x, y, z, w = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def _principal_axis(xy: NDArray[np.float64]) -> tuple[NDArray[np.float64], float]:
    """Unit main axis of 2-D points and the ratio of its spread to the other axis' spread."""
    centred = xy - xy.mean(axis=0)
    cov = centred.T @ centred / max(len(xy) - 1, 1)
    eigvals, eigvecs = np.linalg.eigh(cov)
    ratio = math.sqrt(max(eigvals[1], 1e-12) / max(eigvals[0], 1e-12))
    return eigvecs[:, 1], ratio


def _half_turn_yaw(axis: NDArray[np.float64]) -> float:
    """Yaw of an axis without a direction, in (-90°, 90°]."""
    yaw = math.atan2(axis[1], axis[0])
    if yaw > math.pi / 2:
        yaw -= math.pi
    elif yaw <= -math.pi / 2:
        yaw += math.pi
    return yaw


def _top(points: NDArray[np.float64], band_m: float) -> tuple[NDArray[np.float64], float]:
    """The points of the top surface (within ``band_m`` of the highest), and its height."""
    z_top = float(np.percentile(points[:, 2], 98))
    return points[points[:, 2] >= z_top - band_m], z_top


def fit_circle(xy: NDArray[np.float64]) -> tuple[NDArray[np.float64], float]:
    """Least-squares circle (Kåsa) through 2-D points: centre and radius; robust to a partly hidden rim."""
    a = np.column_stack([2 * xy[:, 0], 2 * xy[:, 1], np.ones(len(xy))])
    b = (xy**2).sum(axis=1)
    (cx, cy, c), *_ = np.linalg.lstsq(a, b, rcond=None)
    return np.array([cx, cy]), math.sqrt(max(c + cx * cx + cy * cy, 0.0))


def grasp_frame(category: str, points: NDArray[np.float64], settings: GraspSettings | None = None) -> Pose:
    """The grasp frame (base frame) of a ``category`` object from its visible surface points."""
    s = settings or GraspSettings()
    if len(points) < s.min_points:
        raise GraspError(f"{category}: {len(points)} points are too few for a grasp frame (need {s.min_points})")
    if category in ELONGATED:
        return _elongated(category, points, s)
    top, z_top = _top(points, s.top_band_m)
    if category in BOWLS or category in RIMMED:
        centre, radius = fit_circle(top[:, :2])
        if not np.all(np.isfinite(centre)) or np.linalg.norm(centre - top[:, :2].mean(axis=0)) > radius:
            centre = top[:, :2].mean(axis=0)  # a degenerate rim: fall back on its mean
        if category in BOWLS:
            inside = points[np.linalg.norm(points[:, :2] - centre, axis=1) <= 0.5 * radius]
            floor = inside if len(inside) else points
            return Pose.from_xyz_yaw(centre[0], centre[1], float(np.percentile(floor[:, 2], 20)), 0.0)
        return Pose.from_xyz_yaw(centre[0], centre[1], z_top, 0.0)
    centre = top[:, :2].mean(axis=0)
    if category in BOTTLES:
        return Pose.from_xyz_yaw(centre[0], centre[1], s.bottle_height_fraction * z_top, 0.0)
    axis, ratio = _principal_axis(top[:, :2])
    yaw = _half_turn_yaw(axis) if ratio >= s.elongation_ratio else 0.0
    return Pose.from_xyz_yaw(centre[0], centre[1], z_top, yaw)


def _elongated(category: str, points: NDArray[np.float64], s: GraspSettings) -> Pose:
    xy = points[:, :2]
    axis, _ = _principal_axis(xy)
    across = np.array([-axis[1], axis[0]])
    along = xy @ axis
    lo, hi = float(along.min()), float(along.max())
    middle = (lo + hi) / 2
    cut = np.abs(along - middle) <= max(s.cut_fraction * (hi - lo), 0.004)
    section = points[cut]
    if len(section) < 3:
        raise GraspError(f"{category}: nothing seen at the middle of its mask (hidden there?)")
    top, z_top = _top(section, s.top_band_m)
    # The cut segment across the top surface; its midpoint is the grasp point.
    offsets = top[:, :2] @ across
    mid_across = (float(offsets.min()) + float(offsets.max())) / 2
    mid_along = float((top[:, :2] @ axis).mean())
    position_xy = axis * mid_along + across * mid_across
    yaw = _half_turn_yaw(axis)
    if category in BENT:
        # The ends of an arc lie behind its middle: +y of the frame points from the ends to the middle.
        ends = np.abs(along - middle) >= 0.35 * (hi - lo)
        if ends.any():
            bulge = mid_across - float((xy[ends] @ across).mean())
            y_axis = across if bulge >= 0 else -across
            yaw = math.atan2(-y_axis[0], y_axis[1])  # x = y rotated by -90°
    return Pose.from_xyz_yaw(position_xy[0], position_xy[1], z_top, yaw)
