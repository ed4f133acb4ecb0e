"""Frame registry: names, tracking, hysteresis, category voting, resolution, pause and resume."""

from __future__ import annotations

import pytest

from core.pose import Pose
from vision.registry import (AmbiguousFrameError, Detection, FrameRegistry, LostFrameError, NameChange, PendingFrameError,
                             UnknownFrameError)

BANANAS = [("banana", 0.40, -0.10), ("banana", 0.45, 0.12)]
BOWL = ("bowl", 0.50, 0.25)


def det(category: str, x: float, y: float, yaw: float = 0.0) -> Detection:
    return Detection(category, Pose.from_xyz_yaw(x, y, 0.02, yaw))


def see(reg: FrameRegistry, objects: list[tuple[str, float, float]], start_s: float = 0.0, frames: int = 5) -> float:
    """The same scene for ``frames`` frames at 1 Hz (enough to settle a plain name); returns the next stamp."""
    for k in range(frames):
        reg.update([det(*o) for o in objects], start_s + k)
    return start_s + frames


def test_single_instance_takes_the_plain_category_name():
    reg = FrameRegistry()
    see(reg, [BANANAS[0], BOWL])
    assert set(reg.name_map()) == {"banana", "bowl"}
    assert reg.lookup("banana").category == "banana"


def test_a_new_object_gets_a_name_only_after_confirm_frames_consecutive_frames():
    reg = FrameRegistry(confirm_frames=2)
    reg.update([det(*BOWL)], 0.0)
    assert reg.name_map() == {}
    with pytest.raises(UnknownFrameError):
        reg.lookup("bowl")
    reg.update([det(*BOWL)], 1.0)
    assert set(reg.name_map()) == {"bowl"}
    reg3 = FrameRegistry(confirm_frames=3)
    see(reg3, [BOWL], frames=2)
    assert reg3.name_map() == {}
    reg3.update([det(*BOWL)], 2.0)
    assert set(reg3.name_map()) == {"bowl"}


def test_two_instances_are_numbered_and_plain_lookup_is_ambiguous():
    reg = FrameRegistry()
    see(reg, [*BANANAS, BOWL])
    assert set(reg.name_map()) == {"banana_1", "banana_2", "bowl"}
    with pytest.raises(AmbiguousFrameError) as err:
        reg.lookup("banana")
    assert err.value.category == "banana"
    assert err.value.candidates == ["banana_1", "banana_2"]
    assert "banana_1" in str(err.value)


def test_names_are_stable_when_detections_come_in_another_order_and_jitter():
    reg = FrameRegistry()
    see(reg, BANANAS, frames=2)
    first = reg.lookup("banana_1").instance_id
    reg.update([det("banana", 0.452, 0.118), det("banana", 0.401, -0.102)], 2.0)
    assert reg.lookup("banana_1").instance_id == first
    # the pose is the mean of the agreeing observations: the jitter averages out
    assert reg.lookup("banana_1").position[1] == pytest.approx((-0.10 - 0.10 - 0.102) / 3)


def test_an_object_that_moved_follows_at_once_instead_of_being_averaged():
    reg = FrameRegistry()
    see(reg, [BANANAS[0]])
    reg.update([det("banana", 0.43, -0.10)], 2.0)  # 3 cm: moved, not jitter
    assert reg.lookup("banana").position[0] == pytest.approx(0.43)


def test_resolved_instance_takes_plain_name_others_keep_theirs():
    reg = FrameRegistry()
    see(reg, BANANAS)
    chosen = reg.lookup("banana_2").instance_id
    changes: list[NameChange] = []
    reg.subscribe(changes.append)
    reg.resolve("banana", chosen)
    assert reg.lookup("banana").instance_id == chosen
    assert set(reg.name_map()) == {"banana", "banana_1"}
    assert not reg.is_ambiguous("banana")
    assert changes and changes[-1].removed == {"banana_2"} and changes[-1].added == {"banana"}


def test_a_missed_frame_does_not_rename_but_two_missed_frames_make_the_object_absent():
    reg = FrameRegistry(miss_limit=4)
    t = see(reg, BANANAS)
    second = reg.lookup("banana_2").instance_id
    reg.update([det(*BANANAS[0])], t)
    assert set(reg.name_map()) == {"banana_1", "banana_2"}  # one blink: still there
    reg.update([det(*BANANAS[0])], t + 1)
    assert set(reg.name_map()) == {"banana"}  # two: absent, no candidate any more
    assert [n for n, _ in reg.candidates("banana")] == ["banana"] and not reg.is_ambiguous("banana")
    reg.update([det(*b) for b in BANANAS], t + 2)  # seen again before miss_limit: the same name
    assert reg.name_map()["banana_2"] == second


def test_a_miss_in_between_keeps_the_object_alive():
    reg = FrameRegistry(miss_limit=1)
    t = see(reg, BANANAS)
    for k in range(6):  # banana_2 blinks every other frame: never two misses in a row
        reg.update([det(*b) for b in (BANANAS if k % 2 else BANANAS[:1])], t + k)
        assert set(reg.name_map()) == {"banana_1", "banana_2"}


def test_a_wrong_label_now_and_then_neither_renames_nor_adds_a_phantom():
    reg = FrameRegistry()
    t = see(reg, [*BANANAS, BOWL])
    ids = reg.name_map()
    for k in range(10):
        wrong = [("apple", 0.40, -0.10) if k % 3 == 0 else BANANAS[0], BANANAS[1], BOWL]
        reg.update([det(*o) for o in wrong], t + k)
        assert reg.name_map() == ids
    assert reg.lookup("banana_1").position[0] == pytest.approx(0.40)
    assert reg.lookup("banana_1").misses == 0  # the mislabelled sighting counted as seen


def test_a_label_that_stays_wrong_wins_the_vote_in_the_end():
    reg = FrameRegistry(history_len=6)
    t = see(reg, [BANANAS[0]])
    for k in range(4):
        reg.update([det("apple", 0.40, -0.10)], t + k)
    assert set(reg.name_map()) == {"apple"}


def test_a_spurious_detection_in_one_frame_never_gets_a_name():
    reg = FrameRegistry()
    t = see(reg, [BANANAS[0], BOWL])
    changes: list[NameChange] = []
    reg.subscribe(changes.append)
    reg.update([det(*BANANAS[0]), det(*BOWL), det("banana", 0.70, -0.40)], t)
    reg.update([det(*BANANAS[0]), det(*BOWL)], t + 1)
    reg.update([det(*BANANAS[0]), det(*BOWL), det("banana", 0.30, 0.40)], t + 2)
    assert set(reg.name_map()) == {"banana", "bowl"} and changes == []
    assert not reg.is_ambiguous("banana")


def test_an_object_added_mid_run_is_numbered_and_the_others_keep_their_names():
    reg = FrameRegistry()
    t = see(reg, BANANAS)
    first, second = reg.lookup("banana_1").instance_id, reg.lookup("banana_2").instance_id
    see(reg, [*BANANAS, ("banana", 0.60, -0.30)], t)
    assert reg.name_map() == {"banana_1": first, "banana_2": second, "banana_3": reg.lookup("banana_3").instance_id}


def test_removing_a_candidate_during_a_dialogue_clears_the_scene_and_tells_listeners():
    reg = FrameRegistry(miss_limit=2)
    t = see(reg, [*BANANAS, BOWL])
    assert reg.is_ambiguous("banana")
    changes: list[NameChange] = []
    reg.subscribe(changes.append)
    for k in range(3):
        reg.update([det(*BANANAS[1]), det(*BOWL)], t + k)
    assert not reg.is_ambiguous("banana")
    assert len(changes) == 1 and changes[0].removed == {"banana_1", "banana_2"} and changes[0].added == {"banana"}
    # The vanished one may only be hiding: the plain name waits settle_frames frames without it.
    with pytest.raises(PendingFrameError):
        reg.lookup("banana")
    see(reg, [BANANAS[1], BOWL], t + 3, frames=reg.settle_frames)
    assert reg.lookup("banana").position[1] == pytest.approx(0.12)


def test_paused_registry_ignores_detections_and_resume_rematches_the_moved_object():
    reg = FrameRegistry()
    t = see(reg, [*BANANAS, BOWL])
    moved = reg.lookup("banana_2").instance_id
    reg.resolve("banana", moved)
    reg.pause()
    count = reg.update_count
    assert reg.update([det(*BOWL)], t) is False
    assert reg.update_count == count and set(reg.name_map()) == {"banana", "banana_1", "bowl"}
    reg.resume(moved_instance=moved)
    reg.update([det(*BANANAS[0]), det("banana", 0.50, 0.25), det(*BOWL)], t + 1)
    assert reg.lookup("banana").instance_id == moved  # still the resolved one, now in the bowl
    assert reg.lookup("banana").position[0] == pytest.approx(0.50)
    assert set(reg.name_map()) == {"banana", "banana_1", "bowl"}


def test_the_moved_object_missed_right_after_resume_is_found_in_a_later_frame():
    reg = FrameRegistry()
    t = see(reg, [*BANANAS, BOWL])
    moved = reg.lookup("banana_1").instance_id
    reg.resolve("banana", moved)
    reg.pause()
    reg.resume(moved_instance=moved)
    reg.update([det(*BANANAS[1]), det(*BOWL)], t)  # the moved banana is not seen
    reg.update([det(*BANANAS[1]), det("banana", 0.50, 0.24), det(*BOWL)], t + 1)
    assert reg.lookup("banana").instance_id == moved
    assert reg.lookup("banana").position[1] == pytest.approx(0.24)
    assert len(reg.candidates("banana")) == 2


def test_resolving_a_tentative_or_foreign_instance_is_refused():
    reg = FrameRegistry()
    see(reg, [BANANAS[0], BOWL])
    bowl = reg.lookup("bowl").instance_id
    with pytest.raises(UnknownFrameError):
        reg.resolve("banana", bowl)


def test_unknown_name_lists_what_is_known():
    reg = FrameRegistry()
    see(reg, [BOWL])
    with pytest.raises(UnknownFrameError, match="known: bowl"):
        reg.lookup("cup")


def test_bad_settings_are_refused():
    with pytest.raises(ValueError, match="confirm_frames"):
        FrameRegistry(confirm_frames=0)


def test_the_plain_name_waits_settle_frames_after_the_start():
    reg = FrameRegistry(settle_frames=4)
    see(reg, [BANANAS[0]], frames=3)
    assert set(reg.name_map()) == {"banana"}  # named after confirm_frames
    with pytest.raises(PendingFrameError, match="not settled"):
        reg.lookup("banana")  # but a second banana might not have been seen yet
    reg.update([det(*BANANAS[0])], 3.0)
    assert reg.lookup("banana").position[0] == pytest.approx(0.40)


def test_a_second_banana_seen_missed_and_seen_again_is_named_and_never_hands_out_the_plain_name():
    # The start-up of seed 1009 of the never-wrong harness: banana 2 is seen, missed once, seen again.
    reg = FrameRegistry()
    frames = [BANANAS, [BANANAS[0]], BANANAS, [BANANAS[0]], [BANANAS[0]], BANANAS]
    for t, objects in enumerate(frames):
        reg.update([det(*o) for o in objects], float(t))
        with pytest.raises((PendingFrameError, AmbiguousFrameError, UnknownFrameError)):
            reg.lookup("banana")
    assert set(reg.name_map()) == {"banana_1", "banana_2"}


def test_a_tentative_track_survives_tentative_miss_limit_misses_then_is_dropped_and_rechecked():
    reg = FrameRegistry(tentative_miss_limit=2, recheck_frames=3)
    t = see(reg, [BANANAS[0]])
    reg.update([det(*BANANAS[0]), det(*BANANAS[1])], t)  # a second banana, once
    for k in range(1, 3):
        reg.update([det(*BANANAS[0])], t + k)
        assert reg.pending("banana")
    reg.update([det(*BANANAS[0])], t + 3)
    assert not reg.pending("banana")  # dropped after three misses in a row ...
    for k in range(4, 7):
        with pytest.raises(PendingFrameError):  # ... but looked for recheck_frames frames more
            reg.lookup("banana")
        reg.update([det(*BANANAS[0])], t + k)
    assert reg.lookup("banana").position[1] == pytest.approx(-0.10)


def test_a_mislabelled_sighting_of_a_named_object_never_feeds_a_tentative_track():
    reg = FrameRegistry()
    t = see(reg, [BANANAS[0], ("apple", 0.30, 0.30)])
    for k in range(4):  # the apple is called a banana every frame: it stays the apple, no second banana
        reg.update([det(*BANANAS[0]), det("banana", 0.30, 0.30)], t + k)
        assert not reg.pending("banana")
    assert set(reg.name_map()) == {"banana", "apple"}


def test_the_resolved_instance_never_jumps_to_another_object():
    reg = FrameRegistry()
    t = see(reg, [*BANANAS, ("apple", 0.42, -0.06)])
    chosen = reg.lookup("banana_1").instance_id
    reg.resolve("banana", chosen)
    # The chosen banana is missed; the apple next to it (4.5 cm) is called a banana.
    reg.update([det(*BANANAS[1]), det("banana", 0.42, -0.06)], t)
    assert reg.lookup("banana").instance_id == chosen
    assert reg.lookup("banana").position[0] == pytest.approx(0.40)
    assert reg.lookup("banana").position[1] == pytest.approx(-0.10)


def test_the_moved_object_only_takes_a_detection_near_where_it_was_released():
    reg = FrameRegistry()
    t = see(reg, [*BANANAS, BOWL])
    moved = reg.lookup("banana_1").instance_id
    reg.resolve("banana", moved)
    reg.pause()
    reg.resume(moved_instance=moved, moved_to=[0.52, 0.25, 0.08])  # released over the bowl
    with pytest.raises(PendingFrameError, match="moved"):
        reg.locate("banana")  # who it is is known, where it is is not
    assert reg.lookup("banana").instance_id == moved
    # A banana appears elsewhere (a phantom, or another banana nobody had seen): not the moved one.
    reg.update([det(*BANANAS[1]), det("banana", 0.30, -0.35), det(*BOWL)], t)
    with pytest.raises(PendingFrameError):
        reg.locate("banana")
    reg.update([det(*BANANAS[1]), det("banana", 0.51, 0.24), det(*BOWL)], t + 1)
    assert reg.locate("banana").instance_id == moved
    assert reg.locate("banana").position[0] == pytest.approx(0.51)


def test_the_moved_object_is_found_in_a_frame_that_also_shows_an_unknown_banana():
    # Found by the never-wrong runs: the frame's other leftover banana was compared with the
    # moved one by value (numpy poses), and the perception task crashed.
    reg = FrameRegistry()
    t = see(reg, [*BANANAS, BOWL])
    moved = reg.lookup("banana_1").instance_id
    reg.resolve("banana", moved)
    reg.pause()
    reg.resume(moved_instance=moved, moved_to=[0.52, 0.25, 0.08])
    frame = [det("banana", 0.30, -0.35), det(*BANANAS[1]), det("banana", 0.51, 0.24), det(*BOWL)]
    reg.update(frame, t)
    reg.update(frame, t + 1)
    assert reg.locate("banana").instance_id == moved
    assert reg.locate("banana").position[0] == pytest.approx(0.51)
    assert len(reg.tracks()) == 4  # the unknown banana is a track of its own


def test_a_second_resume_before_the_object_was_seen_keeps_both_places():
    reg = FrameRegistry()
    t = see(reg, [BANANAS[0], BOWL])
    moved = reg.lookup("banana").instance_id
    reg.pause()
    reg.resume(moved_instance=moved, moved_to=[0.40, -0.10])  # a pick that failed: maybe still there
    reg.pause()
    reg.resume(moved_instance=moved, moved_to=[0.52, 0.25])  # then a drop
    reg.update([det("banana", 0.41, -0.09), det(*BOWL)], t)
    assert reg.locate("banana").position[0] == pytest.approx(0.40, abs=0.01)


def test_new_settings_are_checked():
    with pytest.raises(ValueError, match="settle_frames"):
        FrameRegistry(settle_frames=-1)
    with pytest.raises(ValueError, match="moved_radius_m"):
        FrameRegistry(moved_radius_m=0.0)


def test_when_the_chosen_instance_vanishes_the_other_never_takes_its_name_until_it_is_seen_again():
    # Seed 1099 of the never-wrong harness: the chosen banana dropped in a bowl the camera cannot see
    # into is forgotten; the other banana must not become "banana".
    reg = FrameRegistry(miss_limit=2)
    t = see(reg, [*BANANAS, BOWL])
    chosen = reg.lookup("banana_1").instance_id
    reg.resolve("banana", chosen)
    reg.pause()
    reg.resume(moved_instance=chosen, moved_to=[0.50, 0.25])
    t = see(reg, [BANANAS[1], BOWL], t, frames=8)
    with pytest.raises(LostFrameError, match="chosen earlier"):
        reg.lookup("banana")
    assert "banana" not in reg.name_map() and not reg.is_ambiguous("banana")
    see(reg, [BANANAS[1], BOWL, ("banana", 0.51, 0.24)], t)  # seen again in the bowl
    assert reg.lookup("banana").position[0] == pytest.approx(0.51)
    assert reg.lookup("banana").instance_id != reg.lookup("banana_2").instance_id


def test_last_known_finds_a_blinking_object_by_the_name_it_had_until_it_is_forgotten():
    """A question's name stands for the object it described, even while the detector misses it."""
    reg = FrameRegistry(miss_limit=4)
    t = see(reg, BANANAS)
    second = reg.lookup("banana_2").instance_id
    for k in range(2):
        reg.update([det(*BANANAS[0])], t + k)
    assert "banana_2" not in reg.name_map()  # absent: no name, no candidate
    with pytest.raises(UnknownFrameError):
        reg.lookup("banana_2")
    assert reg.last_known("banana_2").instance_id == second
    assert reg.last_known("banana").instance_id == reg.name_map()["banana"]  # present: by its name now
    for k in range(2, 5):
        reg.update([det(*BANANAS[0])], t + k)
    with pytest.raises(UnknownFrameError):  # forgotten after miss_limit misses
        reg.last_known("banana_2")
    with pytest.raises(UnknownFrameError):
        reg.last_known("banana_7")
