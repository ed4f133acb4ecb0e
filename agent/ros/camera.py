"""RosCamera: a :class:`vision.camera.Camera` assembled from the camera topics of docs/ros2.md.

Why wait for a *new* frame: ``capture`` means "what the camera sees now". A frame that was on
the wire before the request may show the arm over the table at the end of a skill, so
:meth:`RosCamera.capture` waits (on the run's Clock, at most ``max_wait_s``) for a frame
completed after the call. One frame is colour, depth, CameraInfo, the camera pose and, from a
simulator, the segmentation image with its labels, all with the same stamp; a real camera sends
no segmentation (``expect_segmentation=False``) and a learned detector reads the colour image.

Freshness is judged by when frames *arrived* on this clock, not by their stamps, so a camera on
another machine with another clock is judged the same way.

Trust: the labels are our JSON and come signed (:mod:`ros.auth`); the images, camera info and pose
are standard messages that carry no signature — on a ROS installation built with DDS Security,
SROS2 protects them (docs/ros2.md, "Authentication"). Each part is checked (sizes, encodings,
finite intrinsics and a unit quaternion) and a bad one dropped with one line.
"""

from __future__ import annotations

import asyncio
import logging
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from agent.runtime import CameraPerception
from core.clock import Clock
from core.errors import TaskFailedError
from ros import contract as c
from ros.bridge import RosBridge
from vision.camera import CameraFrame
from vision.detectors import Detector
from vision.registry import Detection

log = logging.getLogger(__name__)

_PARTS = ("color", "depth", "info", "pose", "segmentation", "labels")


class CameraSilentError(TaskFailedError, TimeoutError):
    """No new camera frame arrived within the wait."""


@dataclass
class CameraStats:
    """What came over the wire, for the closing measurements."""

    frames: int = 0
    bytes: int = 0
    first_s: float | None = None  # wall seconds of the first and the latest complete frame
    last_s: float | None = None

    def rate_hz(self) -> float:
        if self.frames < 2 or self.first_s is None or self.last_s is None or self.last_s <= self.first_s:
            return 0.0
        return (self.frames - 1) / (self.last_s - self.first_s)


@dataclass
class _Parts:
    items: dict[str, Any] = field(default_factory=dict)
    size: int = 0


def _key(stamp_s: float) -> int:
    return int(round(stamp_s * 1e6))  # microseconds: the stamp of every part of one frame


class RosCamera:
    """The newest complete frame from the camera topics; see the module docstring."""

    def __init__(self, bridge: RosBridge, clock: Clock, wall: Clock, max_wait_s: float = 2.0,
                 expect_segmentation: bool = True) -> None:
        from geometry_msgs.msg import PoseStamped
        from sensor_msgs.msg import CameraInfo, Image
        self.clock = clock
        self.wall = wall
        self.max_wait_s = max_wait_s
        self._needed = _PARTS if expect_segmentation else _PARTS[:4]
        self._partial: dict[int, _Parts] = {}
        self.latest: CameraFrame | None = None
        self.latest_received_s: float | None = None  # on ``clock``
        self._count = 0
        self._new = asyncio.Event()
        self.stats = CameraStats()
        sub = bridge.subscribe
        sub(Image, c.COLOR_IMAGE, lambda m: self._part("color", m, m.header.stamp, len(m.data)), depth=2)
        sub(Image, c.DEPTH_IMAGE, lambda m: self._part("depth", m, m.header.stamp, len(m.data)), depth=2)
        sub(CameraInfo, c.CAMERA_INFO, lambda m: self._part("info", m, m.header.stamp, 0), depth=2)
        sub(PoseStamped, c.CAMERA_POSE, lambda m: self._part("pose", m, m.header.stamp, 0), depth=2)
        if expect_segmentation:
            sub(Image, c.SEGMENTATION_IMAGE, lambda m: self._part("segmentation", m, m.header.stamp, len(m.data)),
                depth=2)
            bridge.subscribe_signed(c.SEGMENTATION_LABELS, self._labels, depth=2)

    def _labels(self, text: str, sender: str) -> None:
        try:
            labels = c.SegmentationLabels.from_json(text)
        except c.ContractError as exc:
            log.warning("ignored segmentation labels: %s", exc)
            return
        self._add("labels", labels, _key(labels.stamp_s), len(text))

    def _part(self, name: str, msg: Any, stamp: Any, size: int) -> None:
        from ros.messages import from_time

        self._add(name, msg, _key(from_time(stamp)), size)

    def _add(self, name: str, item: Any, key: int, size: int) -> None:
        parts = self._partial.setdefault(key, _Parts())
        parts.items[name] = item
        parts.size += size
        if all(p in parts.items for p in self._needed):
            del self._partial[key]
            for old in [k for k in self._partial if k < key]:
                del self._partial[old]  # older frames that will never complete
            try:
                self._complete(key, parts)
            except c.ContractError as exc:
                log.warning("ignored a camera frame: %s", exc)
        elif len(self._partial) > 8:
            del self._partial[min(self._partial)]

    def _complete(self, key: int, parts: _Parts) -> None:
        from ros.messages import image_array, intrinsics_of, pose_of

        items = parts.items
        seg = image_array(items["segmentation"]) if "segmentation" in items else None
        rgb = image_array(items["color"])
        frame = CameraFrame(
            rgb=rgb,
            depth_m=image_array(items["depth"]).astype(np.float32, copy=False),
            segmentation=seg if seg is not None else np.full(rgb.shape[:2], -1, dtype=np.int32),
            intrinsics=intrinsics_of(items["info"]),
            camera_in_base=pose_of(items["pose"].pose),
            stamp_s=key / 1e6,
            labels=dict(items["labels"].labels) if "labels" in items else {},
        )
        self.latest = frame
        self.latest_received_s = self.clock.now()
        self._count += 1
        wall_now = self.wall.now()
        self.stats.frames += 1
        self.stats.bytes += parts.size
        self.stats.first_s = wall_now if self.stats.first_s is None else self.stats.first_s
        self.stats.last_s = wall_now
        self._new.set()
        self._new = asyncio.Event()

    def frame_age_s(self) -> float:
        """How long ago (this clock) the newest frame arrived; infinite before the first."""
        if self.latest_received_s is None:
            return float("inf")
        return self.clock.now() - self.latest_received_s

    async def capture(self) -> CameraFrame:
        """The first frame completed after this call (:class:`CameraSilentError` after ``max_wait_s``)."""
        seen = self._count
        while self._count == seen:
            try:
                await self.clock.wait_for(self._new.wait(), self.max_wait_s)
            except TimeoutError as exc:
                raise CameraSilentError(f"no camera frame for {self.max_wait_s:.1f} s") from exc
        assert self.latest is not None
        return self.latest


class RosPerception(CameraPerception):
    """Camera and detector as one Perception; a silent camera is "no new observation" (None)."""

    def __init__(self, camera: RosCamera, detector: Detector) -> None:
        super().__init__(camera, detector)
        self.ros_camera = camera

    async def observe(self) -> Sequence[Detection] | None:  # type: ignore[override]
        try:
            return await super().observe()
        except CameraSilentError:
            log.info("the camera is silent (newest frame %.1f s old)", self.ros_camera.frame_age_s())
            return None
