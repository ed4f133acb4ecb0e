"""SimCamera: an RGB-D camera above the table looking down, rendered by PyBullet's TinyRenderer.

Why these numbers: Azure-Kinect-like colour intrinsics (about 90 degrees horizontal field of view,
fx = fy, principal point at the centre) mounted ``height_m`` above the table over the workspace
centre. The TinyRenderer runs headless in DIRECT mode. Rendering blocks, so :meth:`capture` runs
it on the physics worker; the loop keeps running.

The optical frame follows the vision convention: x right, y down, z forward (into the table). The
image's top edge faces away from the robot (+x of the base), so image right is the base's -y.
Segmentation ids are the scene objects' indices (``obj<k>`` -> ``k``); robot, table and background
are -1; ``labels`` maps each id to its category.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from core.clock import Clock
from sim.world import SimWorld
from vision.camera import CameraFrame, CameraIntrinsics
from core.pose import Pose

#: Azure Kinect colour camera, 4:3 modes: about 90 x 74 degrees; fx is about 0.48 x width.
FX_PER_WIDTH = 0.48
NEAR_M = 0.05
FAR_M = 3.0


@dataclass(frozen=True)
class CameraMount:
    """Where the camera is: above (x_m, y_m) of the base frame, ``height_m`` above the table."""

    x_m: float = 0.45
    y_m: float = 0.0
    height_m: float = 0.9


def intrinsics_for(width: int, height: int) -> CameraIntrinsics:
    fx = FX_PER_WIDTH * width
    return CameraIntrinsics(width, height, fx, fx, (width - 1) / 2.0, (height - 1) / 2.0)


def camera_pose(mount: CameraMount) -> Pose:
    """Optical frame in the base frame: z down, y (image down) = -x base, x (image right) = -y base."""
    rot = np.array([[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])  # columns: x, y, z axes
    # rotation matrix -> quaternion (x, y, z, w); this one is a half turn about (1, -1, 0)/sqrt 2
    w = math.sqrt(max(0.0, 1 + rot[0, 0] + rot[1, 1] + rot[2, 2])) / 2
    if w > 1e-6:
        q = np.array([(rot[2, 1] - rot[1, 2]) / (4 * w), (rot[0, 2] - rot[2, 0]) / (4 * w),
                      (rot[1, 0] - rot[0, 1]) / (4 * w), w])
    else:
        q = np.array([math.sqrt(0.5), -math.sqrt(0.5), 0.0, 0.0])
    return Pose(np.array([mount.x_m, mount.y_m, mount.height_m]), q)


class SimCamera:
    """Implements :class:`vision.camera.Camera` on a :class:`SimWorld`."""

    def __init__(self, world: SimWorld, clock: Clock, size: tuple[int, int] | None = None,
                 mount: CameraMount | None = None) -> None:
        self.world = world
        self.clock = clock
        width, height = size if size is not None else world.camera_size
        if width < 16 or height < 16:
            raise ValueError(f"camera size must be at least 16 x 16 pixels, got {width} x {height}")
        self.intrinsics = intrinsics_for(int(width), int(height))
        self.mount = mount or CameraMount()
        self.pose_in_base = camera_pose(self.mount)
        from sim.bullet import load_pybullet

        pb = load_pybullet()

        self._pb = pb
        eye = self.pose_in_base.position
        target = eye + np.array([0.0, 0.0, -1.0])
        self._view = pb.computeViewMatrix(list(eye), list(target), [1.0, 0.0, 0.0])
        fov_y = math.degrees(2 * math.atan(self.intrinsics.height / 2 / self.intrinsics.fy))
        self._proj = pb.computeProjectionMatrixFOV(fov_y, self.intrinsics.width / self.intrinsics.height,
                                                   NEAR_M, FAR_M)

    def _render(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        pb = self._pb
        w, h = self.intrinsics.width, self.intrinsics.height
        _, _, rgba, depth_buf, seg = pb.getCameraImage(
            w, h, self._view, self._proj, renderer=pb.ER_TINY_RENDERER,
            flags=pb.ER_NO_SEGMENTATION_MASK * 0, physicsClientId=self.world.client,
        )
        rgb = np.asarray(rgba, dtype=np.uint8).reshape(h, w, 4)[:, :, :3].copy()
        z_buf = np.asarray(depth_buf, dtype=np.float32).reshape(h, w)
        depth = (FAR_M * NEAR_M / (FAR_M - (FAR_M - NEAR_M) * z_buf)).astype(np.float32)
        body_ids = np.asarray(seg, dtype=np.int32).reshape(h, w)
        instance = np.full((h, w), -1, dtype=np.int32)
        for k, obj in enumerate(self.world.scene.objects):
            instance[body_ids == self.world.bodies[obj.id]] = k
        return rgb, depth, instance

    async def capture(self) -> CameraFrame:
        """Render RGB, metric depth and instance segmentation (on the physics worker)."""
        stamp = self.clock.now()
        rgb, depth, instance = await self.world.physics.call(self._render)
        labels = {k: obj.category for k, obj in enumerate(self.world.scene.objects)}
        return CameraFrame(rgb, depth, instance, self.intrinsics, self.pose_in_base, stamp, labels)

    def capture_sync(self) -> CameraFrame:
        """:meth:`capture` for scripts and benchmarks outside an event loop."""
        rgb, depth, instance = self.world.physics.call_sync(self._render)
        labels = {k: obj.category for k, obj in enumerate(self.world.scene.objects)}
        return CameraFrame(rgb, depth, instance, self.intrinsics, self.pose_in_base, self.clock.now(), labels)
