"""Grasp points on simulator renders: within 1 cm of the true grasp frame for every category."""

from __future__ import annotations

import math

import numpy as np
import pytest

from core.clock import SimClock
from sim.camera import SimCamera
from sim.scene import Scene
from sim.world import SimWorld
from vision.detectors import SegmentationDetector
from vision.grasp import GraspError, GraspSettings, fit_circle, grasp_frame, mask_points_in_base

#: One of each category the simulator builds (the book stays out: the right arm hides part of it there).
OBJECTS = [
    {"category": "banana", "position": [0.40, -0.20], "yaw": 30},
    {"category": "bottle", "position": [0.45, 0.10], "yaw": 55},
    {"category": "bowl", "position": [0.55, 0.30], "yaw": 40},
    {"category": "apple", "position": [0.30, 0.05]},
    {"category": "cup", "position": [0.60, -0.05], "yaw": 70},
    {"category": "carrot", "position": [0.30, -0.35], "yaw": -60},
    {"category": "banana", "position": [0.30, 0.30], "yaw": 150},
    {"category": "orange", "position": [0.62, 0.12]},
    {"category": "cell phone", "position": [0.22, -0.12], "yaw": 80},
    {"category": "sports ball", "position": [0.70, 0.35]},
]


@pytest.fixture(scope="module")
def world():
    w = SimWorld.create(Scene.from_dict({"objects": OBJECTS}, check_reach=False), robot_model="primitive",
                        camera_size=(320, 240))
    yield w
    w.close()


def _yaw_error_deg(a: float, b: float, period: float) -> float:
    d = (a - b) % period
    return math.degrees(min(d, period - d))


@pytest.mark.parametrize("size", [(320, 240), (640, 480)])
def test_grasp_points_are_within_a_centimetre_of_the_true_grasp_frames(world: SimWorld, size) -> None:
    frame = SimCamera(world, SimClock(), size=size).capture_sync()
    truth = world.object_frames()
    detections = SegmentationDetector().detect(frame)
    assert [d.category for d in detections] == [o["category"] for o in OBJECTS]
    for k, det in enumerate(detections):
        true = truth[f"obj{k}"]
        error_m = float(np.linalg.norm(det.pose_in_base.position - true.position))
        assert error_m < 0.01, f"{det.category} #{k}: {1000 * error_m:.1f} mm off"
        if det.category == "banana":  # the bend tells the direction: the full circle
            assert _yaw_error_deg(det.pose_in_base.yaw_rad, true.yaw_rad, 2 * math.pi) < 5
        elif det.category in ("carrot", "cell phone"):  # symmetric: up to a half turn
            assert _yaw_error_deg(det.pose_in_base.yaw_rad, true.yaw_rad, math.pi) < 5
        else:  # round (bowl turned 40°, cup 70°, bottle 55°): no yaw of its own, truth and vision say 0
            assert abs(true.yaw_rad) < 1e-9 and abs(det.pose_in_base.yaw_rad) < 1e-9, det.category
        assert det.mask is not None and det.mask.shape == frame.depth_m.shape and det.box is not None


def test_the_grasp_of_a_banana_is_across_it_at_the_middle(world: SimWorld) -> None:
    frame = SimCamera(world, SimClock(), size=(640, 480)).capture_sync()
    points, _ = mask_points_in_base(frame, frame.segmentation == 0)
    pose = grasp_frame("banana", points)
    across = np.array([-math.sin(pose.yaw_rad), math.cos(pose.yaw_rad)])  # the fingers close along y
    along = np.array([math.cos(pose.yaw_rad), math.sin(pose.yaw_rad)])
    rel = points[:, :2] - pose.position[:2]
    near_cut = np.abs(rel @ along) < 0.003
    widths = rel[near_cut] @ across
    # the cut segment is about the banana's 3.6 cm thickness, and the grasp point at its middle
    assert 0.025 < widths.max() - widths.min() < 0.045
    assert abs((widths.max() + widths.min()) / 2) < 0.004
    # a straight cut: the mask's length runs along x
    assert np.ptp(rel @ along) > 0.12


def test_a_bottle_can_be_grasped_lower_on_its_body(world: SimWorld) -> None:
    frame = SimCamera(world, SimClock(), size=(320, 240)).capture_sync()
    points, _ = mask_points_in_base(frame, frame.segmentation == 1)
    top = grasp_frame("bottle", points)
    low = grasp_frame("bottle", points, GraspSettings(bottle_height_fraction=0.3))
    assert low.position[2] == pytest.approx(0.3 * top.position[2])
    assert np.allclose(low.position[:2], top.position[:2])


def test_too_few_points_is_a_grasp_error() -> None:
    with pytest.raises(GraspError, match="too few"):
        grasp_frame("apple", np.zeros((3, 3)))


def test_circle_fit_finds_the_centre_of_a_partly_hidden_rim() -> None:
    angles = np.linspace(0, 1.2 * math.pi, 40)  # only 216 degrees of the rim are seen
    xy = np.stack([0.5 + 0.09 * np.cos(angles), 0.2 + 0.09 * np.sin(angles)], axis=1)
    centre, radius = fit_circle(xy)
    assert np.allclose(centre, [0.5, 0.2], atol=1e-6) and radius == pytest.approx(0.09)


def test_an_elongated_mask_with_its_middle_hidden_is_a_grasp_error() -> None:
    ends = np.array([[x, 0.0, 0.03] for x in np.r_[np.linspace(-0.08, -0.03, 10), np.linspace(0.03, 0.08, 10)]])
    with pytest.raises(GraspError, match="middle"):
        grasp_frame("carrot", ends)
