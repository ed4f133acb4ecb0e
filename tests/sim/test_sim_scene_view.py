"""Scenes the robot cannot see are refused, and every reachable placement is seen.

Why: with the meant banana where an arm reaches it but the robot does not see it, the robot sees
one banana, asks nothing, and grasps the other. So validation renders the first camera frame
(the run's world, camera and detector) and refuses an object it would not detect. The walk below
places each kind of object over the table; wherever an arm reaches it, the camera must see it, so
no placement passes validation unseen (a finer walk runs in the slow job).
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from sim.camera import CameraMount
from sim.objects import CATEGORIES, footprint_in_table
from sim.reach import ReachChecker
from core.workspace import TABLE_X_RANGE_M, TABLE_Y_RANGE_M
from sim.scene import (Scene, SceneError, PlacedObject, check_in_view,
                       default_scene)
from sim.visibility import ViewChecker, ViewSettings


def _one(category: str, x: float, y: float, yaw: float) -> Scene:
    """One object, not validated (the walk asks the table, reach and view questions itself)."""
    return Scene((PlacedObject("obj0", category, x, y, yaw),), source="<walk>")


def _on_table(scene: Scene) -> bool:
    obj = scene.objects[0]
    return all(TABLE_X_RANGE_M[0] <= px - r and px + r <= TABLE_X_RANGE_M[1]
               and TABLE_Y_RANGE_M[0] <= py - r and py + r <= TABLE_Y_RANGE_M[1]
               for px, py, r in footprint_in_table(CATEGORIES[obj.category], obj.x_m, obj.y_m, obj.yaw_rad))


def test_an_object_the_camera_does_not_see_is_refused_with_one_line() -> None:
    aside = CameraMount(x_m=0.45, y_m=0.9, height_m=0.45)  # looking at the floor beside the table
    with pytest.raises(SceneError) as info:
        check_in_view(default_scene(), ViewSettings(mount=aside))
    message = str(info.value)
    assert "obj0 (banana)" in message and "camera's view" in message and "\n" not in message


def test_the_default_scene_is_seen_whole() -> None:
    checker = ViewChecker(default_scene())
    try:
        assert checker.unseen() == []
        assert min(checker.pixels()) >= checker.min_pixels
    finally:
        checker.close()


#: Placements rendered together in one walk frame stand at least this far apart (centre to centre): the
#: longest object (a banana, about 20 cm) cannot touch another.
BATCH_SPACING_M = 0.35
#: At most this many placements in one frame: rendering is most of a walk's time (about 55 ms a frame).
BATCH_SIZE = 6
#: Where a frame's unused objects wait: far behind the robot, out of the camera's view.
PARKED_X_M = -5.0


def _batches(placements: list[tuple[float, float, float]]) -> list[list[tuple[float, float, float]]]:
    """Greedy groups of placements far apart from each other, each group one frame of the walk."""
    left, out = list(placements), []
    while left:
        batch: list[tuple[float, float, float]] = []
        rest = []
        for p in left:
            if len(batch) < BATCH_SIZE and all(np.hypot(p[0] - q[0], p[1] - q[1]) >= BATCH_SPACING_M for q in batch):
                batch.append(p)
            else:
                rest.append(p)
        out.append(batch)
        left = rest
    return out


def _frame_scene(category: str, placements: list[tuple[float, float, float]]) -> Scene:
    """One walk frame: ``placements`` as obj0, obj1, ..., the rest of :data:`BATCH_SIZE` parked far off the table
    (out of the camera's view), so one world serves every frame of a category."""
    parked = [(PARKED_X_M, 2.0 * k, 0.0) for k in range(len(placements), BATCH_SIZE)]
    return Scene(tuple(PlacedObject(f"obj{k}", category, x, y, yaw) for k, (x, y, yaw) in enumerate([*placements, *parked])),
                 source="<walk>")


def _touches_another(segmentation: np.ndarray, k: int) -> bool:
    """Whether object ``k``'s image borders another object's: one may hide part of the other."""
    mask = segmentation == k
    grown = mask.copy()
    grown[1:, :] |= mask[:-1, :]
    grown[:-1, :] |= mask[1:, :]
    grown[:, 1:] |= mask[:, :-1]
    grown[:, :-1] |= mask[:, 1:]
    others = (segmentation >= 0) & (segmentation != k)  # -1: the table, the robot, nothing
    return bool((grown & others).any())


def _walk(step_m: float, yaws: tuple[float, ...], categories: tuple[str, ...],
          mount: CameraMount | None = None) -> tuple[int, int, list[str]]:
    """Walk the table: (placements on it, placements seen, reachable placements not seen).

    The claim is "reachable implies seen", checked as "seen, or else out of reach": rendering a frame
    costs ~55 ms, while an IK search that fails (both arms, both yaws, restarts) costs ~600 ms, so reach is
    asked only about the few placements the camera misses, not about every one. Placements far apart share
    one frame; a placement counts as seen there only if no other object's image borders its own (nothing
    in the frame can have hidden part of it), and anything else is judged again alone, so the verdicts are
    those of one object at a time.
    """
    reach = ReachChecker()
    walked, seen, unseen = 0, 0, []
    try:
        for category in categories:
            xs = np.arange(TABLE_X_RANGE_M[0], TABLE_X_RANGE_M[1] + 1e-9, step_m)
            ys = np.arange(TABLE_Y_RANGE_M[0], TABLE_Y_RANGE_M[1] + 1e-9, step_m)
            placements = [(float(x), float(y), yaw) for x, y, yaw in itertools.product(xs, ys, yaws)
                          if _on_table(_one(category, float(x), float(y), yaw))]
            walked += len(placements)
            checker = ViewChecker(_frame_scene(category, []), ViewSettings(mount=mount))
            try:
                for batch in _batches(placements):
                    frame = checker.frame(_frame_scene(category, batch))
                    missed = {m.obj.id for m in checker.unseen_in(frame)}
                    for k, (x, y, yaw) in enumerate(batch):
                        if f"obj{k}" not in missed and not _touches_another(frame.segmentation, k):
                            seen += 1
                            continue
                        alone = checker.frame(_frame_scene(category, [(x, y, yaw)]))
                        misses = [m for m in checker.unseen_in(alone) if m.obj.id == "obj0"]
                        if not misses:
                            seen += 1
                        elif reach.object_reachable(_one(category, x, y, yaw).objects[0]):
                            unseen += [f"{category} at ({x:.2f}, {y:.2f}) yaw {yaw}: {m.reason}" for m in misses]
            finally:
                checker.close()
    finally:
        reach.close()
    return walked, seen, unseen


def test_a_shared_frame_judges_each_placement_as_a_frame_of_its_own() -> None:
    """With the camera turned half off the table, the walk's seen count is the one-at-a-time count."""
    aside = CameraMount(x_m=0.45, y_m=0.3, height_m=0.45)
    walked, seen, _ = _walk(0.2, (0.0, 90.0), ("banana",), mount=aside)
    checker = ViewChecker(_one("banana", 0.4, 0.0, 0.0), ViewSettings(mount=aside))
    try:
        alone = sum(not checker.unseen(_one("banana", float(x), float(y), yaw))
                    for x, y, yaw in itertools.product(np.arange(TABLE_X_RANGE_M[0], TABLE_X_RANGE_M[1] + 1e-9, 0.2),
                                                       np.arange(TABLE_Y_RANGE_M[0], TABLE_Y_RANGE_M[1] + 1e-9, 0.2),
                                                       (0.0, 90.0))
                    if _on_table(_one("banana", float(x), float(y), yaw)))
    finally:
        checker.close()
    assert 0 < seen == alone < walked, (walked, seen, alone)


def test_every_reachable_placement_is_seen() -> None:
    """A coarse walk (20 cm, the banana at two yaws)."""
    walked, seen, unseen = _walk(0.2, (0.0, 90.0), ("banana",))
    assert seen > 10 and unseen == [], unseen[:5]


@pytest.mark.slow
def test_every_reachable_placement_is_seen_on_a_fine_walk() -> None:
    """5 cm for the banana at three yaws, 10 cm for every other category: every placement on the table is seen
    or out of both arms' reach (the walk before this one counted 841 reachable placements, all seen)."""
    banana = _walk(0.05, (0.0, 60.0, 120.0), ("banana",))
    others = _walk(0.1, (0.0,), tuple(sorted(c for c in CATEGORIES if c != "banana")))
    walked, seen, unseen = banana[0] + others[0], banana[1] + others[1], banana[2] + others[2]
    print(f"\n{walked} placements on the table walked, {seen} seen, {len(unseen)} reachable but unseen")
    assert seen > 800 and unseen == [], unseen[:5]


def test_the_check_sees_the_scene_with_the_runs_robot_model() -> None:
    """A banana the YuMi's camera sees is hidden by the primitive robot's arm: refused for that model only."""
    scene = Scene.from_dict({"objects": [
        {"category": "banana", "position": [0.30, -0.47]},
        {"category": "banana", "position": [0.48, -0.47], "intended": True},
        {"category": "bowl", "position": [0.52, 0.0]}]}, check_reach=False, check_view=False)
    check_in_view(scene, ViewSettings(robot_model="yumi"))
    with pytest.raises(SceneError, match=r"obj0 \(banana\) at \(0.300, -0.470\) is barely in the camera's view"):
        check_in_view(scene, ViewSettings(robot_model="primitive"))
