"""Our images, intrinsics and poses survive the trip through the standard ROS 2 messages."""

from __future__ import annotations

import numpy as np

from ros.env import require_rclpy

require_rclpy()

from core.pose import Pose
from ros.messages import (
    camera_info_msg,
    from_time,
    image_array,
    image_msg,
    intrinsics_of,
    pose_of,
    pose_stamped,
    to_time,
)
from vision.camera import CameraIntrinsics


def test_colour_depth_and_segmentation_images_round_trip_exactly():
    rng = np.random.default_rng(0)
    rgb = rng.integers(0, 255, (24, 32, 3), dtype=np.uint8)
    depth = rng.uniform(0.3, 1.2, (24, 32)).astype(np.float32)
    seg = rng.integers(-1, 4, (24, 32)).astype(np.int32)
    for array, encoding in ((rgb, "rgb8"), (depth, "32FC1"), (seg, "32SC1")):
        msg = image_msg(array, encoding, 3.25)
        assert msg.encoding == encoding and msg.height == 24 and msg.width == 32
        back = image_array(msg)
        assert back.dtype == array.dtype and np.array_equal(back, array)
        assert from_time(msg.header.stamp) == 3.25


def test_camera_info_carries_the_pinhole_model():
    intrinsics = CameraIntrinsics(320, 240, 153.6, 153.6, 159.5, 119.5)
    assert intrinsics_of(camera_info_msg(intrinsics, 0.0)) == intrinsics


def test_poses_and_stamps_round_trip():
    pose = Pose(np.array([0.45, 0.0, 0.9]), np.array([0.7071068, -0.7071068, 0.0, 0.0]))
    back = pose_of(pose_stamped(pose, 1.0).pose)
    assert np.allclose(back.position, pose.position) and np.allclose(back.orientation, pose.orientation)
    assert abs(from_time(to_time(12.999999999)) - 12.999999999) < 1e-8
