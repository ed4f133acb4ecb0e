"""Carrying across the table: object on one side, bowl on the other; drops end inside the bowl."""

from __future__ import annotations

import asyncio
import math

import numpy as np
import pytest

from core.clock import SimClock
from core.robot import UnreachableError
from sim.robot import SimRobot
from sim.scene import Scene
from sim.world import SimWorld
from tests.sim.harness import grasp_of, release_over, run_skills, world_factory_closing_all
from tests.sim.placements import designed_across, inside_bowl
from core.pose import Pose, quat_from_rpy


@pytest.fixture(scope="module")
def world_factory():
    yield from world_factory_closing_all(lambda scene, model="primitive": SimWorld.create(scene, robot_model=model))


def test_experiment_b_drop_lands_in_the_bowl_and_leaves_it_in_place(world_factory) -> None:
    """Experiment b's drop, across the table: the banana lands in the bowl, which stays where it was."""
    scene = Scene.from_dict({"objects": [
        {"category": "banana", "position": [0.40, -0.18], "yaw": 30},
        {"category": "bowl", "position": [0.52, 0.25]},
    ]}, check_reach=False)
    world = world_factory(scene, "yumi")
    seen: dict[str, object] = {}

    async def body(robot: SimRobot, clock: SimClock) -> None:
        await robot.pick(grasp_of(world, "obj0"))
        seen["arm"] = robot.last_arm
        await robot.drop(release_over(world, "obj1", (0.026, 0.007)))
        seen["release"] = robot.last_release_m
        await clock.sleep(1.0)

    run_skills(world, body)
    assert inside_bowl(world, "obj0", "obj1"), world.object_poses()["obj0"]
    assert np.linalg.norm(world.object_poses()["obj1"].position[:2] - np.array([0.52, 0.25])) < 0.005  # not knocked
    assert seen["release"] is not None and float(seen["release"][2]) >= 0.10  # the banana cleared the rim


def test_release_hint_nobody_reaches_fails_before_moving(world_factory) -> None:
    scene = Scene.from_dict({"objects": [
        {"category": "banana", "position": [0.40, -0.18], "yaw": 30},
        {"category": "bowl", "position": [0.52, 0.25]},
    ]}, check_reach=False)
    world = world_factory(scene)

    async def body(robot: SimRobot, clock: SimClock) -> None:
        start = {a: s.q for a, s in world.arms.items()}
        with pytest.raises(UnreachableError, match="both the grasp"):
            await robot.pick(grasp_of(world, "obj0"),
                             release_hint=Pose(np.array([1.20, 0.9, 0.10]), quat_from_rpy(math.pi, 0.0, 0.0)))
        assert {a: s.q for a, s in world.arms.items()} == start and not robot.is_holding()

    run_skills(world, body)


@pytest.mark.slow
@pytest.mark.parametrize("model", ["primitive", "yumi"])
def test_carrying_across_the_table_lands_in_the_bowl(world_factory, model: str) -> None:
    """Every placement of the designed across-the-table set (banana at the corners and edges of one side at both
    yaw extremes, the bowl at the other side's, the centre, 2 seeded random draws; tests/sim/placements.py),
    from both sides, carried into the bowl.

    The success rate over 50 random placements per model (>= 98 %) is measured by
    ``bench/bench_sim.py --sweeps``, which prints it; 50 draws per model are too slow for every CI run.
    """
    scenes = designed_across(seed=11)
    world = world_factory(scenes[0], model)
    successes, arms_used, failures = 0, set(), []
    for scene in scenes:
        world.physics.call_sync(world.reset_scene, scene)
        outcome: dict[str, object] = {}

        async def body(robot: SimRobot, clock: SimClock) -> None:
            try:
                await robot.pick(grasp_of(world, "obj0"), release_hint=release_over(world, "obj1"))
                outcome["arm"] = robot.last_arm
                await robot.drop(release_over(world, "obj1"))
                await clock.sleep(1.0)
            except Exception as exc:  # noqa: BLE001 - counted as a failure
                outcome["error"] = repr(exc)

        run_skills(world, body)
        if "error" not in outcome and inside_bowl(world, "obj0", "obj1"):
            successes += 1
        else:
            failures.append(f"{scene.to_dict()['objects']}: {outcome.get('error', 'not in the bowl')}")
        arms_used.add(outcome.get("arm"))
    print(f"\n{model}: {successes}/{len(scenes)} carried across into the bowl; arms used: {sorted(map(str, arms_used))}")
    assert {"right", "left"} <= arms_used
    assert failures == [], f"{successes}/{len(scenes)} carried into the bowl; failures: {failures[:3]}"


def test_cancelled_pick_parks_the_arm_and_the_next_pick_works(world_factory) -> None:
    """A tree that preempts a pick (to ask about the bowl) must not leave the arm over the table."""
    scene = Scene.from_dict({"objects": [
        {"category": "banana", "position": [0.42, 0.0], "yaw": 90},
        {"category": "bowl", "position": [0.55, -0.20]},
    ]}, check_reach=False)
    world = world_factory(scene)
    seen: dict[str, object] = {}

    async def body(robot: SimRobot, clock: SimClock) -> None:
        task = clock.create_task(robot.pick(grasp_of(world, "obj0")), "pick")
        await clock.sleep(2.5)  # on the way down
        task.cancel()
        with pytest.raises(asyncio.CancelledError):
            await task
        seen["parking"] = robot.is_parking()
        await robot.wait_parked()
        seen["tools_z"] = {arm: float(t.position[2]) for arm, t in world.snapshot.tools.items()}
        await robot.pick(grasp_of(world, "obj0"))
        await robot.drop(release_over(world, "obj1"))
        await clock.sleep(1.0)

    run_skills(world, body)
    assert seen["parking"] is True
    assert min(seen["tools_z"].values()) > 0.28  # both hands back up at home
    assert inside_bowl(world, "obj0", "obj1")


def test_a_pick_takes_the_arm_that_can_come_down_to_the_place_with_its_yaw(world_factory) -> None:
    """A carrot on the right, the bowl far on the left, the place keeping the carrot's learned yaw:
    the right arm reaches that point only on another branch of its joints, so picking with it (the
    arm on the carrot's side) left the carrot in a gripper that could not place it."""
    scene = Scene.from_dict({"objects": [
        {"category": "bowl", "position": [0.506, 0.299]},
        {"category": "carrot", "position": [0.3935, -0.2325], "yaw": 31.4},
    ]}, check_reach=False)
    world = world_factory(scene)
    grasp = Pose(np.array([0.3934, -0.2367, 0.0204]), np.array([0.96631, 0.25738, 0.0, 0.0]))
    place = Pose(np.array([0.5297, 0.2963, 0.0894]), np.array([0.99997, 0.00830, 0.0, 0.0]))
    seen: dict[str, object] = {}

    async def body(robot: SimRobot, clock: SimClock) -> None:
        await robot.pick(grasp, release_hint=place)
        seen["arm"] = robot.last_arm
        await robot.place(place)
        await clock.sleep(1.0)

    run_skills(world, body)
    assert seen["arm"] == "left"
    assert inside_bowl(world, "obj1", "obj0"), world.object_poses()["obj1"]


#: How far off the cup's middle an apple inside it rests, at most (it fits with 5 mm to spare), metres.
SNUG_M = 0.01


@pytest.mark.parametrize("cup_m", [(0.55, 0.17), (0.47, -0.10)])
def test_an_apple_let_go_where_the_demonstrator_lets_it_go_lands_in_the_cup(world_factory, cup_m) -> None:
    """An apple (7.4 cm) fits a cup's mouth (8.4 cm) with millimetres to spare: released 2 cm off
    the middle, as over a bowl, it landed on the rim and bounced off the table."""
    from sim.demonstrator import DemonstrationTask

    task = DemonstrationTask("apple", "cup")
    scene = Scene.from_dict({"objects": [
        {"category": "cup", "position": list(cup_m)},
        {"category": "apple", "position": [0.38, 0.0]},
    ]}, check_reach=False)
    world = world_factory(scene)
    frame = world.object_frames()["obj1"]
    grasp = Pose(frame.position - np.array([0.0, 0.0, task.grasp_depth_for("apple")]), quat_from_rpy(math.pi, 0.0, 0.0))
    cup = world.object_frames()["obj0"]
    release = Pose(cup.transform_point(task.release_offset_for("apple", "cup")), quat_from_rpy(math.pi, 0.0, 0.0))

    async def body(robot: SimRobot, clock: SimClock) -> None:
        await robot.pick(grasp, release_hint=release)
        await robot.drop(release)
        await clock.sleep(1.5)

    run_skills(world, body)
    apple, cup_now = world.object_poses()["obj1"].position, world.object_poses()["obj0"].position
    # In the cup it sits snug in the middle; on the rim it rests 2 cm or more off it, astride the wall.
    assert float(np.linalg.norm(apple[:2] - cup_now[:2])) < SNUG_M, (apple, cup_now)
    assert float(np.linalg.norm(cup_now[:2] - np.asarray(cup_m))) < 0.005, "the cup was not knocked"


def test_carried_far_across_the_table_it_goes_with_the_arm_on_the_release_side(world_factory) -> None:
    """A banana at y 0.22 m, the bowl far out at y -0.29 m: both arms reach both ends, and the left
    arm (the banana's side) could not take it across (its wrist would turn over on the way)."""
    scene = Scene.from_dict({"objects": [
        {"category": "bowl", "position": [0.3823, -0.2912]},
        {"category": "cup", "position": [0.5398, -0.2831]},
        {"category": "banana", "position": [0.3595, 0.2209], "yaw": 3.04},
    ]}, check_reach=False)
    world = world_factory(scene)
    release = Pose(np.array([0.4066, -0.2920, 0.1098]), quat_from_rpy(math.pi, 0.0, -0.067))
    seen: dict[str, object] = {}

    async def body(robot: SimRobot, clock: SimClock) -> None:
        await robot.pick(grasp_of(world, "obj2"), release_hint=release)
        seen["arm"] = robot.last_arm
        await robot.drop(release)
        await clock.sleep(1.0)

    run_skills(world, body)
    assert seen["arm"] == "right"
    assert inside_bowl(world, "obj2", "obj0"), world.object_poses()["obj2"]
