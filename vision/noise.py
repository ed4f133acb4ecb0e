"""Detection noise: what a real detector gets wrong now and then, applied to any detector's output.

Why a separate model: the simulator's segmentation is perfect, and a robot that is only ever tested
on perfect perception will pick the wrong banana the first time a real detector blinks. The model
has the failure kinds that matter for frame naming: missed detections, position (and yaw) jitter,
a wrong category now and then, and spurious detections. Randomness comes from an injected numpy
``Generator``, so a run is reproducible from its seed.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from vision.camera import CameraFrame
from core.pose import Pose, quat_from_yaw, quat_multiply
from vision.registry import Detection

#: Categories a wrong label is drawn from (table-top COCO classes the simulator knows).
CONFUSABLE = ("banana", "bowl", "cup", "apple", "orange", "sports ball", "bottle", "carrot", "cell phone", "book")


@dataclass(frozen=True)
class DetectionNoise:
    """Per-detection error rates and spreads; all zero means no noise."""

    miss_p: float = 0.0  #: probability an object is not detected in a frame
    position_sigma_m: float = 0.0  #: standard deviation of the grasp point's jitter, per axis in x, y (z: half)
    yaw_sigma_deg: float = 0.0  #: standard deviation of the yaw's jitter
    wrong_category_p: float = 0.0  #: probability a detection carries another category
    spurious_per_frame: float = 0.0  #: mean number of detections of nothing (Poisson), anywhere on the table
    confusable: tuple[str, ...] = CONFUSABLE
    #: where spurious detections appear: x and y ranges in the base frame, metres
    table_x_m: tuple[float, float] = (0.15, 0.80)
    table_y_m: tuple[float, float] = (-0.60, 0.60)

    def __post_init__(self) -> None:
        for name in ("miss_p", "wrong_category_p"):
            value = getattr(self, name)
            if not 0.0 <= value <= 1.0:
                raise ValueError(f"{name} must be a probability in [0, 1], got {value}")
        for name in ("position_sigma_m", "yaw_sigma_deg", "spurious_per_frame"):
            if getattr(self, name) < 0:
                raise ValueError(f"{name} must not be negative, got {getattr(self, name)}")

    @property
    def enabled(self) -> bool:
        return any((self.miss_p, self.position_sigma_m, self.yaw_sigma_deg, self.wrong_category_p,
                    self.spurious_per_frame))

    @staticmethod
    def typical() -> DetectionNoise:
        """A detector that blinks: 10 % misses, 5 mm jitter, 5 % wrong labels, a phantom every 20 frames."""
        return DetectionNoise(miss_p=0.10, position_sigma_m=0.005, yaw_sigma_deg=4.0, wrong_category_p=0.05,
                              spurious_per_frame=0.05)


def apply_noise(detections: Sequence[Detection], noise: DetectionNoise, rng: np.random.Generator) -> list[Detection]:
    """``detections`` as a noisy detector would have reported them (draws from ``rng``)."""
    out: list[Detection] = []
    for det in detections:
        if rng.random() < noise.miss_p:
            continue
        category = det.category
        if noise.wrong_category_p and rng.random() < noise.wrong_category_p:
            others = [c for c in noise.confusable if c != det.category]
            if others:
                category = others[int(rng.integers(len(others)))]
        out.append(replace(det, category=category, pose_in_base=_jitter(det.pose_in_base, noise, rng)))
    for _ in range(int(rng.poisson(noise.spurious_per_frame)) if noise.spurious_per_frame else 0):
        x = rng.uniform(*noise.table_x_m)
        y = rng.uniform(*noise.table_y_m)
        category = noise.confusable[int(rng.integers(len(noise.confusable)))]
        out.append(Detection(category, Pose.from_xyz_yaw(x, y, 0.03, rng.uniform(-math.pi, math.pi)),
                             score=float(rng.uniform(0.3, 0.9))))
    return out


def _jitter(pose: Pose, noise: DetectionNoise, rng: np.random.Generator) -> Pose:
    if not noise.position_sigma_m and not noise.yaw_sigma_deg:
        return pose
    sigma = noise.position_sigma_m
    shift = rng.normal(0.0, 1.0, 3) * np.array([sigma, sigma, sigma / 2])
    turn = quat_from_yaw(math.radians(float(rng.normal(0.0, noise.yaw_sigma_deg)))) if noise.yaw_sigma_deg else None
    orientation = quat_multiply(turn, pose.orientation) if turn is not None else pose.orientation
    return Pose(pose.position + shift, orientation)


class NoisyDetector:
    """Wraps any detector and applies :class:`DetectionNoise` to what it reports."""

    def __init__(self, inner: object, noise: DetectionNoise, rng: np.random.Generator) -> None:
        self.inner = inner
        self.noise = noise
        self.rng = rng

    def detect(self, frame: CameraFrame) -> list[Detection]:
        return apply_noise(self.inner.detect(frame), self.noise, self.rng)  # type: ignore[attr-defined]
