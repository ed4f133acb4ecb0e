"""The simulated RGB-D camera: geometry consistent with its intrinsics and pose, labels per object."""

from __future__ import annotations

import asyncio

import numpy as np
import pytest

from core.clock import SimClock
from sim.camera import SimCamera
from sim.scene import default_scene
from sim.world import SimWorld


@pytest.fixture(scope="module")
def world():
    w = SimWorld.create(default_scene(), robot_model="primitive", camera_size=(320, 240))
    yield w
    w.close()


def test_capture_sees_each_object_where_its_frame_projects(world: SimWorld) -> None:
    camera = SimCamera(world, SimClock())
    frame = asyncio.run(camera.capture())
    assert frame.rgb.shape == (240, 320, 3) and frame.depth_m.shape == (240, 320)
    assert frame.labels == {0: "banana", 1: "banana", 2: "bowl", 3: "apple"}
    to_camera = frame.camera_in_base.inverse()
    k = frame.intrinsics
    for index, obj_id in enumerate(["obj0", "obj1", "obj2", "obj3"]):
        point = to_camera.transform_point(world.object_frames()[obj_id].position)
        u, v = k.fx * point[0] / point[2] + k.cx, k.fy * point[1] / point[2] + k.cy
        ys, xs = np.nonzero(frame.segmentation == index)
        assert len(xs) > 20
        assert abs(xs.mean() - u) < 6 and abs(ys.mean() - v) < 6
        # metric depth at the grasp point equals its distance along the optical axis
        assert abs(float(frame.depth_m[int(round(v)), int(round(u))]) - point[2]) < 0.01
        # back-projecting the pixel lands on the object's frame within a centimetre
        back = frame.camera_in_base.transform_point(k.backproject(u, v, point[2]))
        assert np.linalg.norm(back - world.object_frames()[obj_id].position) < 0.01


def test_image_right_is_the_robots_minus_y(world: SimWorld) -> None:
    frame = SimCamera(world, SimClock()).capture_sync()
    xs_right_banana = np.nonzero(frame.segmentation == 0)[1].mean()  # obj0 at y = -0.10
    xs_left_banana = np.nonzero(frame.segmentation == 1)[1].mean()  # obj1 at y = +0.12
    assert xs_right_banana > xs_left_banana
    z_axis = frame.camera_in_base.orientation
    down = frame.camera_in_base.transform_point(np.array([0, 0, 1.0])) - frame.camera_in_base.position
    assert down[2] < -0.99 and z_axis.shape == (4,)


def test_coarse_yumi_looks_like_its_collision_meshes() -> None:
    """The cheap look is the description's own coarse meshes, the ones the physics collides with."""
    import xml.etree.ElementTree as ET

    from sim.robot_model import prepared_urdf

    robot = ET.parse(prepared_urdf("yumi", "coarse")).getroot()
    links = [link for link in robot.findall("link") if link.find("visual/geometry/mesh") is not None]
    assert len(links) >= 15
    for link in links:
        visual = link.find("visual/geometry/mesh").get("filename")  # type: ignore[union-attr]
        collision = link.find("collision/geometry/mesh").get("filename")  # type: ignore[union-attr]
        assert visual == collision and "/coarse/" in visual


@pytest.mark.slow
def test_coarse_yumi_occludes_like_the_full_meshes() -> None:
    """The camera sees the arm where it is: the coarse look covers the same pixels, within 5 %."""
    counts = {}
    for visual in ("full", "coarse"):
        w = SimWorld.create(default_scene(), robot_model="yumi", camera_size=(320, 240), robot_visual=visual)
        try:
            frame = SimCamera(w, SimClock()).capture_sync()
        finally:
            w.close()
        robot = (frame.segmentation == -1) & (frame.depth_m < 0.85)  # nearer than the table: the arms
        counts[visual] = (int(robot.sum()), {k: int((frame.segmentation == k).sum()) for k in range(4)})
    assert abs(counts["coarse"][0] - counts["full"][0]) <= 0.05 * counts["full"][0]
    for k, n in counts["full"][1].items():
        assert abs(counts["coarse"][1][k] - n) <= max(3, 0.02 * n)
