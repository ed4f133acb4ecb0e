"""The simulated RGB-D camera: geometry consistent with its intrinsics and pose, labels per object."""

from __future__ import annotations

import asyncio

import numpy as np
import pytest

from agent.clock import SimClock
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
