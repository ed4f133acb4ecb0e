"""Detectors: camera frames in, categorised objects with grasp frames (in the base frame) out.

Why per-category grasp heuristics: the frame an object is known by is its grasp frame, estimated
from its mask and depth as in the paper — an elongated object (banana) by the midpoint of a
segment cut through the middle of its mask, with x along its main axis; a container (bowl, cup)
by the depth at the mask's centre (its inner bottom); anything else by the top of its centre.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from vision.camera import CameraFrame
from vision.geometry import Pose
from vision.registry import Detection

ELONGATED = frozenset({"banana", "bottle", "carrot", "knife", "spoon", "fork", "toothbrush"})
CONTAINERS = frozenset({"bowl", "cup"})
CENTRE_RADIUS_M = 0.012  # the patch around a mask's centre whose depth gives a round object's frame


class Detector(Protocol):
    def detect(self, frame: CameraFrame) -> list[Detection]:
        """Objects seen in ``frame``; pure computation (call it from a worker thread)."""


def mask_points_in_base(frame: CameraFrame, mask: NDArray[np.bool_]) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """3-D points (N, 3) in the base frame of the mask's pixels, and their (v, u) pixel coordinates."""
    vs, us = np.nonzero(mask)
    depth = frame.depth_m[vs, us].astype(float)
    k = frame.intrinsics
    optical = np.stack([(us - k.cx) * depth / k.fx, (vs - k.cy) * depth / k.fy, depth], axis=1)
    pose = frame.camera_in_base
    rot = _rotation_matrix(pose.orientation)
    return optical @ rot.T + pose.position, np.stack([vs, us], axis=1)


def _rotation_matrix(q: NDArray[np.float64]) -> NDArray[np.float64]:
    x, y, z, w = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def grasp_frame(category: str, points: NDArray[np.float64]) -> Pose:
    """The grasp frame of an object from its visible surface points in the base frame."""
    xy = points[:, :2]
    centre = xy.mean(axis=0)
    centred = xy - centre
    cov = centred.T @ centred / max(len(points) - 1, 1)
    eigvals, eigvecs = np.linalg.eigh(cov)
    axis = eigvecs[:, int(np.argmax(eigvals))]
    yaw = float(np.arctan2(axis[1], axis[0]))
    if yaw > np.pi / 2:  # x and -x are the same grasp; keep yaw in (-90°, 90°]
        yaw -= np.pi
    elif yaw <= -np.pi / 2:
        yaw += np.pi
    if category in ELONGATED:
        along = centred @ axis
        length = float(along.max() - along.min())
        cut = np.abs(along - np.median(along)) <= max(0.1 * length, 0.004)
        section = points[cut]
        position = np.array([*section[:, :2].mean(axis=0), np.percentile(section[:, 2], 90)])
        return Pose.from_xyz_yaw(*position, yaw_rad=yaw)
    near_centre = np.linalg.norm(centred, axis=1) <= CENTRE_RADIUS_M
    core = points[near_centre] if near_centre.any() else points
    if category in CONTAINERS:
        z = float(np.median(core[:, 2]))
        return Pose.from_xyz_yaw(centre[0], centre[1], z, 0.0)
    z = float(np.percentile(core[:, 2], 90))
    return Pose.from_xyz_yaw(centre[0], centre[1], z, 0.0)


class SegmentationDetector:
    """Categories and masks from the simulator's segmentation; positions from depth, as a real detector would.

    ``min_pixels`` drops slivers (an object mostly hidden by the arm).
    """

    def __init__(self, min_pixels: int = 40, categories: Sequence[str] | None = None) -> None:
        self.min_pixels = min_pixels
        self.categories = set(categories) if categories is not None else None

    def detect(self, frame: CameraFrame) -> list[Detection]:
        detections = []
        for seg_id, category in sorted(frame.labels.items()):
            if self.categories is not None and category not in self.categories:
                continue
            mask = frame.segmentation == seg_id
            if int(mask.sum()) < self.min_pixels:
                continue
            points, _ = mask_points_in_base(frame, mask)
            detections.append(Detection(category, grasp_frame(category, points), score=1.0))
        return detections
