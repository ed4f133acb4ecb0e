"""Can the camera see every object of a scene from the robot's home pose?

Why: reach is not enough. A scene once passed validation with the meant banana where the robot
could reach it but the perception did not report it: the robot saw one banana, asked nothing and
grasped the other. The robot acts only on what it detects, so a scene is refused unless every
object is seen the way the run will see it: the same world (table, robot at its home pose, all
objects), the same camera (mount, intrinsics, image size of the run) and the same detector.

An object passes when its mask has at least :data:`MIN_VISIBLE_PIXELS` (twice the detector's own
threshold, so a little jitter cannot drop it), does not touch the image border (partly outside
the view) and yields a grasp frame. Each refusal names the object and why.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core.clock import SimClock
from sim.camera import CameraMount, SimCamera
from sim.scene import Scene, PlacedObject
from vision.detectors import SegmentationDetector, detection_from_mask, mask_bbox

#: The run's camera image (agent.runtime.RunSettings.camera_size).
DEFAULT_CAMERA_SIZE = (320, 240)
#: Twice SegmentationDetector's default ``min_pixels``.
MIN_VISIBLE_PIXELS = 2 * SegmentationDetector().min_pixels


@dataclass(frozen=True)
class Unseen:
    """An object the camera does not see well enough, and why (for the one-line error)."""

    obj: PlacedObject
    reason: str


def unseen_objects(scene: Scene, robot_model: str = "yumi", camera_size: tuple[int, int] = DEFAULT_CAMERA_SIZE,
                   mount: CameraMount | None = None, min_pixels: int = MIN_VISIBLE_PIXELS) -> list[Unseen]:
    """The objects of ``scene`` the camera would not detect at the start of a run (blocking, ~1 s)."""
    from sim.world import SimWorld

    world = SimWorld.create(scene, robot_model=robot_model, camera_size=camera_size)
    try:
        frame = SimCamera(world, SimClock(), size=camera_size, mount=mount).capture_sync()
    finally:
        world.close()
    detector = SegmentationDetector()
    height, width = frame.segmentation.shape
    unseen = []
    for k, obj in enumerate(scene.objects):
        mask = frame.segmentation == k
        pixels = int(mask.sum())
        if pixels < min_pixels:
            where = "outside the camera's view" if pixels == 0 else "barely in the camera's view"
            unseen.append(Unseen(obj, f"{where} from the robot's home pose ({pixels} pixels, needs {min_pixels})"))
            continue
        u0, v0, u1, v1 = mask_bbox(mask)
        if u0 == 0 or v0 == 0 or u1 == width - 1 or v1 == height - 1:
            unseen.append(Unseen(obj, "partly outside the camera's view (its image touches the border)"))
            continue
        if detection_from_mask(frame, obj.category, mask, 1.0, (u0, v0, u1, v1), detector.grasp) is None:
            unseen.append(Unseen(obj, "seen, but the camera's view of it gives no grasp frame"))
    return unseen


def visible_pixels(scene: Scene, robot_model: str = "yumi",
                   camera_size: tuple[int, int] = DEFAULT_CAMERA_SIZE) -> np.ndarray:
    """Pixels of each object in the first camera frame (for tests and benchmarks)."""
    from sim.world import SimWorld

    world = SimWorld.create(scene, robot_model=robot_model, camera_size=camera_size)
    try:
        frame = SimCamera(world, SimClock(), size=camera_size).capture_sync()
    finally:
        world.close()
    return np.array([int((frame.segmentation == k).sum()) for k in range(len(scene.objects))])
