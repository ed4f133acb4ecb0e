"""Frame registry: names for one and several instances, tracking, ambiguity, resolution."""

from __future__ import annotations

import pytest

from vision.geometry import Pose
from vision.registry import AmbiguousFrameError, Detection, FrameRegistry, UnknownFrameError


def det(category: str, x: float, y: float) -> Detection:
    return Detection(category, Pose.from_xyz_yaw(x, y, 0.02))


def test_single_instance_takes_the_plain_category_name():
    reg = FrameRegistry()
    reg.update([det("banana", 0.4, -0.1), det("bowl", 0.5, 0.25)], 0.0)
    assert set(reg.name_map()) == {"banana", "bowl"}
    assert reg.lookup("banana").category == "banana"


def test_two_instances_are_numbered_and_plain_lookup_is_ambiguous():
    reg = FrameRegistry()
    reg.update([det("banana", 0.4, -0.1), det("banana", 0.45, 0.12), det("bowl", 0.5, 0.25)], 0.0)
    assert set(reg.name_map()) == {"banana_1", "banana_2", "bowl"}
    with pytest.raises(AmbiguousFrameError) as err:
        reg.lookup("banana")
    assert err.value.category == "banana"
    assert err.value.candidates == ["banana_1", "banana_2"]
    assert "banana_1" in str(err.value)


def test_names_are_stable_when_detections_come_in_another_order_and_jitter():
    reg = FrameRegistry()
    reg.update([det("banana", 0.40, -0.10), det("banana", 0.45, 0.12)], 0.0)
    first = reg.lookup("banana_1").instance_id
    reg.update([det("banana", 0.452, 0.118), det("banana", 0.401, -0.102)], 1.0)
    assert reg.lookup("banana_1").instance_id == first
    assert reg.lookup("banana_1").position[1] == pytest.approx(-0.102)


def test_resolved_instance_takes_plain_name_others_keep_theirs():
    reg = FrameRegistry()
    reg.update([det("banana", 0.40, -0.10), det("banana", 0.45, 0.12)], 0.0)
    chosen = reg.lookup("banana_2").instance_id
    reg.resolve("banana", chosen)
    assert reg.lookup("banana").instance_id == chosen
    assert set(reg.name_map()) == {"banana", "banana_1"}
    assert not reg.is_ambiguous("banana")


def test_a_single_missed_frame_does_not_rename_but_a_vanished_object_does():
    reg = FrameRegistry(miss_limit=2)
    reg.update([det("banana", 0.40, -0.10), det("banana", 0.45, 0.12)], 0.0)
    reg.update([det("banana", 0.40, -0.10)], 1.0)
    assert set(reg.name_map()) == {"banana_1", "banana_2"}
    reg.update([det("banana", 0.40, -0.10)], 2.0)
    reg.update([det("banana", 0.40, -0.10)], 3.0)
    assert set(reg.name_map()) == {"banana"}


def test_paused_registry_ignores_detections_and_resume_rematches_the_moved_object():
    reg = FrameRegistry()
    reg.update([det("banana", 0.40, -0.10), det("banana", 0.45, 0.12), det("bowl", 0.5, 0.25)], 0.0)
    moved = reg.lookup("banana_2").instance_id
    reg.resolve("banana", moved)
    reg.pause()
    assert reg.update([det("bowl", 0.5, 0.25)], 1.0) is False
    reg.resume(moved_instance=moved)
    reg.update([det("banana", 0.40, -0.10), det("banana", 0.50, 0.25), det("bowl", 0.5, 0.25)], 2.0)
    assert reg.lookup("banana").instance_id == moved  # still the resolved one, now in the bowl
    assert reg.lookup("banana").position[0] == pytest.approx(0.50)


def test_unknown_name_lists_what_is_known():
    reg = FrameRegistry()
    reg.update([det("bowl", 0.5, 0.25)], 0.0)
    with pytest.raises(UnknownFrameError, match="known: bowl"):
        reg.lookup("cup")
