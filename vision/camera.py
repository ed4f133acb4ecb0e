"""The camera interface that perception consumes and sim/ (or a real RGB-D driver) implements."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from core.pose import Pose


@dataclass(frozen=True)
class CameraIntrinsics:
    """Pinhole model; ``fx``/``fy``/``cx``/``cy`` in pixels."""

    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float

    def matrix(self) -> NDArray[np.float64]:
        return np.array([[self.fx, 0, self.cx], [0, self.fy, self.cy], [0, 0, 1.0]])

    def backproject(self, u: float, v: float, depth_m: float) -> NDArray[np.float64]:
        """Pixel (u right, v down) at metric depth -> point in the optical frame (z forward)."""
        return np.array([(u - self.cx) * depth_m / self.fx, (v - self.cy) * depth_m / self.fy, depth_m])


@dataclass(frozen=True)
class CameraFrame:
    """One RGB-D capture.

    ``camera_in_base`` is the optical frame (x right, y down, z forward) in the robot base frame.
    ``segmentation`` holds an instance id per pixel (-1 for none); ``labels`` maps those ids to a
    category where the source knows it (a simulator does; a real camera leaves it empty).
    """

    rgb: NDArray[np.uint8]
    depth_m: NDArray[np.float32]
    segmentation: NDArray[np.int32]
    intrinsics: CameraIntrinsics
    camera_in_base: Pose
    stamp_s: float
    labels: dict[int, str] = field(default_factory=dict)


class Camera(Protocol):
    """Anything that can capture an RGB-D frame without blocking the event loop."""

    async def capture(self) -> CameraFrame: ...
