"""The frame registry fed by the detector on simulator renders: names as objects come, go and move."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from core.clock import SimClock
from sim.camera import SimCamera
from sim.scene import Scene
from sim.world import SimWorld
from vision.camera import CameraFrame
from vision.detectors import SegmentationDetector
from vision.registry import AmbiguousFrameError, FrameRegistry, NameChange

BANANAS = [{"category": "banana", "position": [0.40, -0.10], "yaw": 30},
           {"category": "banana", "position": [0.45, 0.12], "yaw": -20},
           {"category": "banana", "position": [0.62, -0.25], "yaw": 80}]
BOWL = {"category": "bowl", "position": [0.50, 0.30]}


def _world(objects: list[dict]) -> SimWorld:
    return SimWorld.create(Scene.from_dict({"objects": objects}, check_reach=False), robot_model="primitive",
                           camera_size=(320, 240))


def _hide(frame: CameraFrame, *indices: int) -> CameraFrame:
    """The frame as if objects ``indices`` were not on the table yet (a person is about to put them there)."""
    return dataclasses.replace(frame, labels={k: c for k, c in frame.labels.items() if k not in indices})


def _move(world: SimWorld, obj_id: str, x: float, y: float, z: float = 0.0) -> None:
    """Put an object somewhere else (what a manipulation does), through the physics worker."""
    body = world.bodies[obj_id]

    def place() -> None:
        pos, orn = world.pb.getBasePositionAndOrientation(body, physicsClientId=world.client)
        world.pb.resetBasePositionAndOrientation(body, (x, y, pos[2] + z), orn, physicsClientId=world.client)

    world.physics.call_sync(place)
    world.step(60)


def _run(registry: FrameRegistry, detector: SegmentationDetector, frame: CameraFrame, start_s: float,
         frames: int = 2) -> float:
    for k in range(frames):
        registry.update(detector.detect(frame), start_s + k)
    return start_s + frames


@pytest.mark.parametrize("count", [1, 2, 3])
def test_names_for_one_two_and_three_instances(count: int) -> None:
    world = _world([*BANANAS[:count], BOWL])
    try:
        camera = SimCamera(world, SimClock())
        reg = FrameRegistry()
        _run(reg, SegmentationDetector(), camera.capture_sync(), 0.0)
        expected = {"banana"} if count == 1 else {f"banana_{k}" for k in range(1, count + 1)}
        assert set(reg.name_map()) == expected | {"bowl"}
        assert reg.is_ambiguous("banana") == (count > 1)
        if count > 1:
            with pytest.raises(AmbiguousFrameError) as err:
                reg.lookup("banana")
            assert err.value.candidates == sorted(expected)
        truth = world.object_frames()
        for _name, obj in reg.candidates("banana"):  # each name stands for one real banana, 1 cm close
            nearest = min(range(count), key=lambda k: float(np.linalg.norm(truth[f"obj{k}"].position - obj.position)))
            assert np.linalg.norm(truth[f"obj{nearest}"].position - obj.position) < 0.01
        assert len({id(o) for _, o in reg.candidates("banana")}) == count
    finally:
        world.close()


def test_one_removed_and_one_added_mid_run_keep_the_other_names() -> None:
    world = _world([*BANANAS, BOWL])
    try:
        camera = SimCamera(world, SimClock())
        reg = FrameRegistry(miss_limit=2)
        det = SegmentationDetector()
        full = camera.capture_sync()
        t = _run(reg, det, _hide(full, 2), 0.0)  # the third banana is not there yet
        before = reg.name_map()
        assert set(before) == {"banana_1", "banana_2", "bowl"}
        t = _run(reg, det, full, t)  # it is put down
        assert reg.name_map() == {**before, "banana_3": reg.lookup("banana_3").instance_id}
        changes: list[NameChange] = []
        reg.subscribe(changes.append)
        world.physics.call_sync(world.take_away, "obj0")
        gone = camera.capture_sync()
        t = _run(reg, det, gone, t, frames=1)
        assert "banana_1" in reg.name_map() and not changes  # missed once: still there (a blink)
        _run(reg, det, gone, t, frames=1)
        assert set(reg.name_map()) == {"banana_2", "banana_3", "bowl"}  # twice: taken away
        assert reg.name_map()["banana_2"] == before["banana_2"]
        assert changes and changes[-1].removed == {"banana_1"}
    finally:
        world.close()


def test_renaming_after_disambiguation_survives_further_detections() -> None:
    world = _world([*BANANAS[:2], BOWL])
    try:
        camera = SimCamera(world, SimClock())
        reg = FrameRegistry()
        det = SegmentationDetector()
        frame = camera.capture_sync()
        t = _run(reg, det, frame, 0.0)
        chosen = reg.lookup("banana_2")
        reg.resolve("banana", chosen.instance_id)
        _run(reg, det, frame, t, frames=5)
        assert reg.lookup("banana").instance_id == chosen.instance_id
        assert set(reg.name_map()) == {"banana", "banana_1", "bowl"}
    finally:
        world.close()


def test_detection_paused_while_the_banana_moves_then_reassociated_in_the_bowl() -> None:
    world = _world([*BANANAS[:2], BOWL])
    try:
        camera = SimCamera(world, SimClock())
        reg = FrameRegistry()
        det = SegmentationDetector()
        t = _run(reg, det, camera.capture_sync(), 0.0)
        chosen = reg.lookup("banana_1").instance_id
        reg.resolve("banana", chosen)
        other = reg.lookup("banana_2").instance_id
        reg.pause()
        world.physics.call_sync(world.take_away, "obj0")  # in the gripper, out of sight
        for k in range(10):  # the arm is busy: whatever the camera sees changes nothing
            assert reg.update(det.detect(camera.capture_sync()), t + k) is False
        assert set(reg.name_map()) == {"banana", "banana_2", "bowl"}
        _move(world, "obj0", 0.50, 0.30, z=0.01)  # dropped into the bowl
        reg.resume(moved_instance=chosen)
        _run(reg, det, camera.capture_sync(), t + 10, frames=3)
        assert reg.lookup("banana").instance_id == chosen
        assert reg.lookup("banana_2").instance_id == other
        assert np.linalg.norm(reg.lookup("banana").position[:2] - np.array([0.50, 0.30])) < 0.04
    finally:
        world.close()
