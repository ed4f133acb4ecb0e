"""Detectors: camera frames in, categorised objects with grasp frames (in the base frame) out.

All detectors share one interface (:class:`Detector`) and one ending: a mask per object, turned
into a grasp frame by the per-category heuristics of :mod:`vision.grasp`. This module holds the
simulation default, :class:`SegmentationDetector` (instance masks and categories from the
simulator's segmentation); :mod:`vision.detr` holds the learned one. Either can be wrapped in
:class:`vision.noise.NoisyDetector`, or given a ``noise`` model directly.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from typing import Protocol

import numpy as np

from vision.camera import CameraFrame
from vision.grasp import ELONGATED, GraspError, GraspSettings, grasp_frame, mask_points_in_base
from vision.noise import DetectionNoise, apply_noise
from vision.registry import Detection

__all__ = ["Detector", "SegmentationDetector", "ELONGATED", "grasp_frame", "mask_points_in_base"]

log = logging.getLogger(__name__)


class Detector(Protocol):
    """Camera frames in, the objects seen in them out: the perception the robot acts on.

    Why an interface: the runtime and the frame registry must not know how objects are found (the
    simulator's segmentation, a learned network, either with noise), so a real camera's detector
    takes the simulated one's place without a change elsewhere. An implementation must:

    * return one :class:`~vision.tracking.Detection` per object it sees: its COCO category, its
      grasp frame in the robot base frame (metres; from the object's own points in ``frame``, by
      :mod:`vision.grasp`), a score 0..1, and its mask and box when it has them;
    * leave out what it cannot ground (no grasp frame fits, too few pixels) rather than guess a
      pose: the robot acts only on what it sees;
    * be pure computation on the frame, safe to run in a worker thread (the runtime calls it through
      ``asyncio.to_thread``), with any randomness from a seeded generator it was given.

    Identity across frames, names and ambiguity are not its business: :mod:`vision.tracking` and
    :mod:`vision.naming` keep them, so a detector that blinks or mislabels now and then is expected.
    """

    def detect(self, frame: CameraFrame) -> list[Detection]:
        """Objects seen in ``frame``; pure computation (call it from a worker thread)."""
        ...


def mask_bbox(mask: np.ndarray) -> tuple[int, int, int, int]:
    """(u_min, v_min, u_max, v_max) pixel box of a non-empty mask, inclusive."""
    vs, us = np.nonzero(mask)
    return int(us.min()), int(vs.min()), int(us.max()), int(vs.max())


def detection_from_mask(frame: CameraFrame, category: str, mask: np.ndarray, score: float,
                        box: tuple[int, int, int, int], grasp: GraspSettings) -> Detection | None:
    """One detector output turned into a Detection with its grasp frame; None when no grasp fits."""
    points, _ = mask_points_in_base(frame, mask)
    try:
        pose = grasp_frame(category, points, grasp)
    except GraspError as exc:
        log.debug("%s at %s skipped: %s", category, box, exc)
        return None
    return Detection(category, pose, score=score, mask=mask, box=box)


class SegmentationDetector:
    """Categories and masks from the simulator's segmentation; positions from depth, as a real detector would.

    ``min_pixels`` drops slivers (an object mostly hidden by the arm); ``categories`` keeps only
    those; ``noise`` (with its seeded ``rng``) makes it blink like a real detector.
    """

    def __init__(self, min_pixels: int = 40, categories: Sequence[str] | None = None,
                 noise: DetectionNoise | None = None, rng: np.random.Generator | None = None,
                 grasp: GraspSettings | None = None) -> None:
        if min_pixels < 1:
            raise ValueError(f"min_pixels must be at least 1, got {min_pixels}")
        if noise is not None and noise.enabled and rng is None:
            raise ValueError("a noise model needs a seeded numpy Generator (rng=np.random.default_rng(seed))")
        self.min_pixels = min_pixels
        self.categories = set(categories) if categories is not None else None
        self.noise = noise
        self.rng = rng
        self.grasp = grasp or GraspSettings()

    def detect(self, frame: CameraFrame) -> list[Detection]:
        detections = []
        for seg_id, category in sorted(frame.labels.items()):
            if self.categories is not None and category not in self.categories:
                continue
            mask = frame.segmentation == seg_id
            if int(mask.sum()) < self.min_pixels:
                continue
            detection = detection_from_mask(frame, category, mask, 1.0, mask_bbox(mask), self.grasp)
            if detection is not None:
                detections.append(detection)
        if self.noise is not None and self.noise.enabled:
            assert self.rng is not None  # checked in __init__
            detections = apply_noise(detections, self.noise, self.rng)
        return detections
