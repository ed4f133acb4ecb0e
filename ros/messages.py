"""Conversions between our types and standard ROS 2 messages (import only after require_rclpy).

Images: colour ``rgb8``, depth ``32FC1`` in metres, instance segmentation ``32SC1`` (-1: none),
all the same size and stamp. Stamps are the publishing node's clock in seconds.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from builtin_interfaces.msg import Time
from geometry_msgs.msg import Pose as PoseMsg
from geometry_msgs.msg import PoseStamped
from sensor_msgs.msg import CameraInfo, Image

from core.pose import Pose
from ros.contract import BASE_FRAME, CAMERA_FRAME, ContractError, pose_from_dict
from vision.camera import CameraIntrinsics

#: The largest image side accepted (pixels).
MAX_IMAGE_SIDE = 4096

_ENCODINGS: dict[str, tuple[Any, int]] = {"rgb8": (np.uint8, 3), "32FC1": (np.float32, 1), "32SC1": (np.int32, 1)}


def to_time(stamp_s: float) -> Time:
    sec = math.floor(stamp_s)
    return Time(sec=int(sec), nanosec=min(999_999_999, int(round((stamp_s - sec) * 1e9))))


def from_time(stamp: Any) -> float:
    return float(stamp.sec) + float(stamp.nanosec) * 1e-9


def image_msg(array: np.ndarray, encoding: str, stamp_s: float, frame_id: str = CAMERA_FRAME) -> Image:
    """An array (h, w[, 3]) as a ``sensor_msgs/Image`` of ``encoding``."""
    dtype, channels = _ENCODINGS[encoding]
    data = np.ascontiguousarray(array, dtype=dtype)
    msg = Image()
    msg.header.stamp = to_time(stamp_s)
    msg.header.frame_id = frame_id
    msg.height, msg.width = int(data.shape[0]), int(data.shape[1])
    msg.encoding = encoding
    msg.is_bigendian = 0
    msg.step = msg.width * channels * data.itemsize
    msg.data = data.tobytes()
    return msg


def image_array(msg: Image) -> np.ndarray:
    """A ``sensor_msgs/Image`` of a known encoding as an array (a copy, safe to keep)."""
    if msg.encoding not in _ENCODINGS:
        raise ContractError(f"image encoding {msg.encoding!r} not supported (use {', '.join(_ENCODINGS)})")
    dtype, channels = _ENCODINGS[msg.encoding]
    itemsize = np.dtype(dtype).itemsize
    if not (0 < msg.width <= MAX_IMAGE_SIDE and 0 < msg.height <= MAX_IMAGE_SIDE
            and msg.step >= msg.width * channels * itemsize and len(msg.data) == msg.height * msg.step):
        raise ContractError(f"image {msg.width} x {msg.height} (step {msg.step}, {len(msg.data)} bytes) does not "
                            f"add up for {msg.encoding}, or is over {MAX_IMAGE_SIDE} pixels a side")
    rows = np.frombuffer(bytes(msg.data), dtype=np.uint8).reshape(msg.height, msg.step)
    flat = rows[:, : msg.width * channels * itemsize].copy().view(dtype)
    if msg.is_bigendian:
        flat = flat.byteswap()
    return flat.reshape(msg.height, msg.width, channels) if channels > 1 else flat.reshape(msg.height, msg.width)


def camera_info_msg(intrinsics: CameraIntrinsics, stamp_s: float, frame_id: str = CAMERA_FRAME) -> CameraInfo:
    msg = CameraInfo()
    msg.header.stamp = to_time(stamp_s)
    msg.header.frame_id = frame_id
    msg.width, msg.height = intrinsics.width, intrinsics.height
    msg.distortion_model = "plumb_bob"
    msg.d = [0.0] * 5
    msg.k = [intrinsics.fx, 0.0, intrinsics.cx, 0.0, intrinsics.fy, intrinsics.cy, 0.0, 0.0, 1.0]
    msg.r = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    msg.p = [intrinsics.fx, 0.0, intrinsics.cx, 0.0, 0.0, intrinsics.fy, intrinsics.cy, 0.0, 0.0, 0.0, 1.0, 0.0]
    return msg


def intrinsics_of(msg: CameraInfo) -> CameraIntrinsics:
    k = [float(v) for v in msg.k]
    if not (len(k) == 9 and all(math.isfinite(v) for v in k) and k[0] > 0 and k[4] > 0
            and 0 < msg.width <= MAX_IMAGE_SIDE and 0 < msg.height <= MAX_IMAGE_SIDE):
        raise ContractError("camera info: needs a finite pinhole k with positive focal lengths and a size")
    return CameraIntrinsics(int(msg.width), int(msg.height), float(k[0]), float(k[4]), float(k[2]), float(k[5]))


def pose_msg(pose: Pose) -> PoseMsg:
    msg = PoseMsg()
    msg.position.x, msg.position.y, msg.position.z = (float(v) for v in pose.position)
    o = msg.orientation
    o.x, o.y, o.z, o.w = (float(v) for v in pose.orientation)
    return msg


def pose_stamped(pose: Pose, stamp_s: float, frame_id: str = BASE_FRAME) -> PoseStamped:
    msg = PoseStamped()
    msg.header.stamp = to_time(stamp_s)
    msg.header.frame_id = frame_id
    msg.pose = pose_msg(pose)
    return msg


def pose_of(msg: PoseMsg) -> Pose:
    """A ``geometry_msgs/Pose`` checked as the JSON poses are (:func:`ros.contract.pose_from_dict`)."""
    p, o = msg.position, msg.orientation
    return pose_from_dict({"position": [p.x, p.y, p.z], "orientation": [o.x, o.y, o.z, o.w]}, "pose")
