"""The slow sweeps' designed placements (tests/sim/placements.py) are valid, reachable and span the workspace.

Checked here in seconds, before the slow sweeps spend minutes on them. Reach here is the scene validation's
check (sim.reach); it is more lenient than the pick itself: it passes a banana at (0.55, -0.30), yaw -90, which
the pick refuses as 5 mm out of reach, so the designed far corner is (0.52, 0.28).
"""

from __future__ import annotations

import pytest

from sim.demonstrator import gripper_fits
from sim.reach import ReachChecker
from sim.scene import Scene
from tests.sim.placements import designed_across, designed_single_banana


@pytest.fixture(scope="module")
def reach():
    checker = ReachChecker()
    yield checker
    checker.close()


def _bananas(scenes: list[Scene]) -> list[tuple[float, float, float]]:
    return [(o.x_m, o.y_m, o.yaw_rad) for s in scenes for o in s.objects if o.category == "banana"]


@pytest.mark.parametrize("side", [-1.0, 1.0])
def test_the_same_side_set_spans_its_half_and_every_banana_is_reachable(reach: ReachChecker, side: float) -> None:
    scenes = designed_single_banana(side, seed=7)
    assert len(scenes) == 13 and all(gripper_fits(s, "banana") for s in scenes)
    bananas = _bananas(scenes)
    assert all(y * side > 0 for _, y, _ in bananas)
    xs, ys, yaws = ({round(b[k], 2) for b in bananas} for k in range(3))
    assert {0.30, 0.52} <= xs and {0.02 * side, 0.28 * side} <= ys and {-1.57, 1.57} <= yaws
    assert all(reach.object_reachable(s.objects[0]) and reach.object_reachable(s.objects[1]) for s in scenes)


def test_the_across_set_goes_both_ways_and_every_object_is_reachable(reach: ReachChecker) -> None:
    scenes = designed_across(seed=11)
    assert len(scenes) == 10
    assert all(s.objects[0].y_m * s.objects[1].y_m < 0 for s in scenes)  # banana and bowl on opposite sides
    assert {s.objects[0].y_m > 0 for s in scenes} == {True, False}
    assert all(reach.object_reachable(s.objects[0]) and reach.object_reachable(s.objects[1]) for s in scenes)
