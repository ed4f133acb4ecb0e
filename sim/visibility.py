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

from core.clock import SimClock
from sim.camera import CameraMount, SimCamera
from sim.scene import Scene, PlacedObject
from sim.world import DEFAULT_ROBOT_VISUAL
from vision.camera import CameraFrame
from vision.detectors import SegmentationDetector, detection_from_mask, mask_bbox

#: The run's camera image (agent.runtime.RunSettings.camera_size).
DEFAULT_CAMERA_SIZE = (320, 240)
#: Twice SegmentationDetector's default ``min_pixels``.
MIN_VISIBLE_PIXELS = 2 * SegmentationDetector().min_pixels


@dataclass(frozen=True)
class ViewSettings:
    """How a run sees its scene: the robot whose arms may hide an object, the camera's mount and image.

    Why a type of its own: the check must use the run's configuration, not a default one. The
    primitive robot's arms stand where the YuMi's meshes leave a gap, so a banana the YuMi's camera
    sees can be hidden in a primitive run, and the robot then acts on the one it sees.
    """

    robot_model: str = "yumi"
    camera_size: tuple[int, int] = DEFAULT_CAMERA_SIZE
    #: None: the run's default mount (:class:`sim.camera.CameraMount`).
    mount: CameraMount | None = None
    min_pixels: int = MIN_VISIBLE_PIXELS
    #: How the YuMi looks to the camera ("coarse" headless, "full" in the window: sim.world).
    robot_visual: str = DEFAULT_ROBOT_VISUAL


@dataclass(frozen=True)
class Unseen:
    """An object the camera does not see well enough, and why (for the one-line error)."""

    obj: PlacedObject
    reason: str


class ViewChecker:
    """One world, kept for several checks of scenes with the same objects (a test walks the table with it)."""

    def __init__(self, scene: Scene, view: ViewSettings | None = None) -> None:
        from sim.world import SimWorld

        view = view if view is not None else ViewSettings()
        self.scene = scene
        self.view = view
        self.min_pixels = view.min_pixels
        self.world = SimWorld.create(scene, robot_model=view.robot_model, camera_size=view.camera_size,
                                     robot_visual=view.robot_visual)
        try:
            self.camera = SimCamera(self.world, SimClock(), size=view.camera_size, mount=view.mount)
        except BaseException:
            self.world.close()
            raise
        self._detector = SegmentationDetector()

    def close(self) -> None:
        self.world.close()

    def pixels(self, scene: Scene | None = None) -> list[int]:
        """Pixels of each object in the first frame of ``scene`` (default: the one it was built with)."""
        frame = self.frame(scene)
        return [int((frame.segmentation == k).sum()) for k in range(len(self.scene.objects))]

    def unseen(self, scene: Scene | None = None) -> list[Unseen]:
        """The objects of ``scene`` the camera would not detect at the start of a run (blocking)."""
        return self.unseen_in(self.frame(scene))

    def frame(self, scene: Scene | None = None) -> CameraFrame:
        """The first camera frame of ``scene`` (default: the one it was built with; blocking)."""
        if scene is not None and scene is not self.scene:
            self.world.physics.call_sync(self.world.reset_scene, scene)
            self.scene = scene
        return self.camera.capture_sync()

    def unseen_in(self, frame: CameraFrame) -> list[Unseen]:
        """The objects of the current scene that ``frame`` (its first frame) does not show well enough."""
        height, width = frame.segmentation.shape
        unseen = []
        for k, obj in enumerate(self.scene.objects):
            mask = frame.segmentation == k
            pixels = int(mask.sum())
            if pixels < self.min_pixels:
                where = "outside the camera's view" if pixels == 0 else "barely in the camera's view"
                unseen.append(Unseen(obj, f"{where} from the robot's home pose ({pixels} pixels, needs "
                                          f"{self.min_pixels})"))
                continue
            u0, v0, u1, v1 = mask_bbox(mask)
            if u0 == 0 or v0 == 0 or u1 == width - 1 or v1 == height - 1:
                unseen.append(Unseen(obj, "partly outside the camera's view (its image touches the border)"))
                continue
            if detection_from_mask(frame, obj.category, mask, 1.0, (u0, v0, u1, v1), self._detector.grasp) is None:
                unseen.append(Unseen(obj, "seen, but the camera's view of it gives no grasp frame"))
        return unseen


def unseen_objects(scene: Scene, view: ViewSettings | None = None) -> list[Unseen]:
    """The objects of ``scene`` the camera would not detect at the start of a run (blocking, about 1 s)."""
    checker = ViewChecker(scene, view)
    try:
        return checker.unseen()
    finally:
        checker.close()
