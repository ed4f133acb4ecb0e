"""The DETR adapter on a tiny randomly initialised model (no weights can be downloaded here)."""

from __future__ import annotations

import numpy as np
import pytest

from core.clock import SimClock
from sim.camera import SimCamera
from sim.scene import Scene
from sim.world import SimWorld
from vision.coco import COCO_NAMES
from vision.detr import DetectorError, DetrDetector, boxes_to_pixels, mask_from_box_and_depth, rig_tiny_detr, tiny_detr

BANANA_ID = COCO_NAMES.index("banana")


@pytest.fixture(scope="module")
def frame():
    scene = Scene.from_dict({"objects": [{"category": "banana", "position": [0.40, -0.10], "yaw": 30},
                                         {"category": "bowl", "position": [0.50, 0.25]}]}, check_reach=False)
    world = SimWorld.create(scene, robot_model="primitive", camera_size=(320, 240))
    try:
        yield SimCamera(world, SimClock()).capture_sync(), world.object_frames()
    finally:
        world.close()


def _box_of(mask: np.ndarray) -> tuple[float, float, float, float]:
    """Normalised (cx, cy, w, h) of a mask's box, as DETR predicts it."""
    h, w = mask.shape
    vs, us = np.nonzero(mask)
    u0, u1, v0, v1 = us.min(), us.max(), vs.min(), vs.max()
    return ((u0 + u1) / 2 / w, (v0 + v1) / 2 / h, (u1 - u0 + 1) / w, (v1 - v0 + 1) / h)


def test_a_tiny_detr_builds_offline_and_predicts_coco_labels_over_the_threshold() -> None:
    model = tiny_detr(num_queries=5)
    rgb = np.random.default_rng(0).integers(0, 255, (240, 320, 3), dtype=np.uint8)
    everything = DetrDetector(model=model, threshold=0.0, shortest_edge=240).predict(rgb)
    assert len(everything) <= 5 and everything  # one per query, minus "N/A" classes
    assert all(name in COCO_NAMES and name != "N/A" for name, *_ in everything)
    assert DetrDetector(model=model, threshold=1.0, shortest_edge=240).predict(rgb) == []
    scores = [s for _, s, _, _ in everything]
    middle = sorted(scores)[len(scores) // 2]
    kept = DetrDetector(model=model, threshold=middle, shortest_edge=240).predict(rgb)
    assert all(s >= middle for _, s, _, _ in kept) and len(kept) == sum(s >= middle for s in scores)


def test_boxes_are_converted_from_normalised_centre_size_to_clipped_pixels() -> None:
    boxes = boxes_to_pixels(np.array([[0.5, 0.25, 0.1, 0.2], [0.98, 0.5, 0.1, 0.1]]), 640, 480)
    assert boxes[0].tolist() == pytest.approx([288, 72, 352, 168])
    assert boxes[1][2] == 639  # clipped at the right edge


def test_labels_are_mapped_renamed_dropped_and_filtered() -> None:
    rgb = np.zeros((120, 160, 3), dtype=np.uint8)
    model = rig_tiny_detr(tiny_detr(num_queries=3), [0.5, 0.5, 0.2, 0.2], BANANA_ID)
    assert {n for n, *_ in DetrDetector(model=model, threshold=0.9, shortest_edge=120).predict(rgb)} == {"banana"}
    renamed = DetrDetector(model=model, threshold=0.9, shortest_edge=120, label_map={"banana": "plantain"})
    assert {n for n, *_ in renamed.predict(rgb)} == {"plantain"}
    assert DetrDetector(model=model, threshold=0.9, shortest_edge=120, label_map={"banana": None}).predict(rgb) == []
    assert DetrDetector(model=model, threshold=0.9, shortest_edge=120, categories=["bowl"]).predict(rgb) == []


def test_a_box_on_a_rendered_banana_gives_its_grasp_point_from_depth(frame) -> None:
    capture, truth = frame
    model = rig_tiny_detr(tiny_detr(num_queries=2), _box_of(capture.segmentation == 0), BANANA_ID)
    detections = DetrDetector(model=model, threshold=0.9, shortest_edge=240).detect(capture)
    assert len(detections) == 2 and {d.category for d in detections} == {"banana"}
    det = detections[0]
    assert det.score > 0.99 and det.mask is not None
    # the box-and-depth mask is the banana's own segment, near enough
    true_mask = capture.segmentation == 0
    iou = (det.mask & true_mask).sum() / (det.mask | true_mask).sum()
    assert iou > 0.8
    assert np.linalg.norm(det.pose_in_base.position - truth["obj0"].position) < 0.01


def test_a_segmentation_model_brings_its_own_masks(frame) -> None:
    capture, _ = frame
    model = rig_tiny_detr(tiny_detr(num_queries=2, segmentation=True), _box_of(capture.segmentation == 0), BANANA_ID)
    found = DetrDetector(model=model, threshold=0.9, shortest_edge=240).predict(capture.rgb)
    assert found and all(mask is not None and mask.shape == (240, 320) for *_, mask in found)


def test_mask_from_an_empty_box_is_empty(frame) -> None:
    capture, _ = frame
    assert not mask_from_box_and_depth(capture, (10, 10, 5, 5)).any()


def test_a_missing_checkpoint_is_a_clear_error(tmp_path) -> None:
    with pytest.raises(DetectorError, match="cannot load a detector from .*nothing is downloaded"):
        DetrDetector(tmp_path / "no-such-model")


def test_a_bad_threshold_is_refused() -> None:
    with pytest.raises(ValueError, match="threshold"):
        DetrDetector(model=tiny_detr(), threshold=1.5)
