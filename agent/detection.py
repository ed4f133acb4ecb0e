"""Which detector a run looks with (``--detector``), checked before anything starts, and building it.

Why apart from :mod:`agent.simulation`: the simulated run and the ROS 2 agent choose their detector
the same way, and the command line needs the choices while it parses, before the simulator or a
detector's libraries are imported (both are imported only when a detector is built).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from core.errors import BadInputError

if TYPE_CHECKING:
    from vision.detectors import Detector
    from vision.noise import DetectionNoise

#: The detectors a run can use: the simulator's segmentation, or DETR from a local checkpoint.
DETECTOR_KINDS = ("sim", "detr")


@dataclass(frozen=True)
class DetectorChoice:
    """A detector as the command line names it; :meth:`make` builds it."""

    #: One of :data:`DETECTOR_KINDS`.
    kind: str = "sim"
    #: The folder of a local transformers checkpoint (``detr`` only).
    checkpoint: str | None = None
    #: Noise on the detections (missed, jittered, mislabelled); None: clean.
    noise: DetectionNoise | None = None
    #: The noise's random generator is seeded from this (``seed + 1``, apart from the run's other draws).
    seed: int = 0

    def check(self) -> None:
        """Refuse a choice that cannot work, before anything starts (exit 2)."""
        if self.kind not in DETECTOR_KINDS:
            raise BadInputError(f"unknown --detector {self.kind!r} (choose from {', '.join(DETECTOR_KINDS)})")
        if self.kind == "detr":
            if self.checkpoint is None:
                raise BadInputError("--detector detr needs --detector-checkpoint DIR (a local transformers checkpoint)")
            if not Path(self.checkpoint).is_dir():
                raise BadInputError(f"--detector-checkpoint {self.checkpoint}: no such folder")

    def make(self) -> Detector:
        """The detector this choice names; a DETR checkpoint loads from disk only."""
        import numpy as np

        from vision.detectors import SegmentationDetector

        self.check()
        rng = np.random.default_rng(self.seed + 1)
        if self.kind == "sim":
            return SegmentationDetector(noise=self.noise, rng=rng)
        from vision.detr import DetrDetector

        detector: Detector = DetrDetector(self.checkpoint or "")
        if self.noise is not None and self.noise.enabled:
            from vision.noise import NoisyDetector

            detector = NoisyDetector(detector, self.noise, rng)
        return detector
