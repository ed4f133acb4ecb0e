"""Skills on the simulated YuMi: pick-and-drop works, and each failure has its own error."""

from __future__ import annotations

import asyncio
import math

import numpy as np
import pytest

from core.clock import SimClock
from core.robot import GraspMissedError, ObjectSlippedError, UnreachableError
from sim.arm_planner import tilt_of
from sim.robot import PhysicsNotRunningError, SimRobot
from sim.scene import Scene, default_scene
from tests.sim.placements import designed_single_banana
from sim.world import SimWorld
from tests.sim.harness import grasp_of, release_over, run_skills, world_factory_closing_all
from core.pose import Pose, quat_from_rpy


@pytest.fixture(scope="module")
def world_factory():
    yield from world_factory_closing_all(
        lambda scene=None, **kw: SimWorld.create(scene or default_scene(), robot_model="primitive", **kw))


def test_pick_banana_and_drop_it_in_the_bowl(world_factory) -> None:
    world = world_factory()
    log: dict[str, object] = {}

    async def body(robot: SimRobot, clock: SimClock) -> None:
        assert robot.gripper_is_open() and not robot.is_holding()
        await robot.pick(grasp_of(world, "obj1"))
        log["held"] = robot.held_object()
        log["holding"] = robot.is_holding()
        log["open_while_holding"] = robot.gripper_is_open()
        await robot.drop(release_over(world, "obj2"))
        await clock.sleep(0.5)
        log["sim_s"] = clock.now()

    run_skills(world, body)
    assert log["held"] == "obj1" and log["holding"] is True and log["open_while_holding"] is False
    banana, bowl = world.object_frames()["obj1"], world.object_frames()["obj2"]
    assert np.linalg.norm(banana.position[:2] - bowl.position[:2]) < 0.10  # the paper's drop cylinder
    others = world.object_poses()
    assert np.linalg.norm(others["obj0"].position[:2] - np.array([0.40, -0.10])) < 0.005  # untouched
    assert 3.0 < float(log["sim_s"]) < 20.0  # simulated seconds, not wall time


def test_unreachable_target_raises_unreachable(world_factory) -> None:
    world = world_factory()

    async def body(robot: SimRobot, clock: SimClock) -> None:
        with pytest.raises(UnreachableError, match="no arm reaches"):
            await robot.pick(Pose(np.array([0.95, 0.0, 0.03]), quat_from_rpy(math.pi, 0.0, 0.0)))
        assert not robot.is_holding() and robot.gripper_is_open()

    run_skills(world, body)


def test_closing_on_empty_table_raises_grasp_missed(world_factory) -> None:
    world = world_factory()

    async def body(robot: SimRobot, clock: SimClock) -> None:
        with pytest.raises(GraspMissedError):
            await robot.pick(Pose(np.array([0.30, -0.25, 0.03]), quat_from_rpy(math.pi, 0.0, 0.0)))
        assert not robot.is_holding() and not robot.gripper_is_open()
        await robot.open_gripper()
        assert robot.gripper_is_open()

    run_skills(world, body)


def test_injected_slip_raises_object_slipped_and_the_object_falls(world_factory) -> None:
    world = world_factory()

    async def body(robot: SimRobot, clock: SimClock) -> None:
        robot.force_slip()
        with pytest.raises(ObjectSlippedError, match="obj0"):
            await robot.pick(grasp_of(world, "obj0"))
        assert not robot.is_holding()
        await clock.sleep(1.0)

    run_skills(world, body)
    assert world.object_frames()["obj0"].position[2] < 0.06  # back on the table


def test_skill_without_physics_task_fails_clearly(world_factory) -> None:
    world = world_factory()

    async def main() -> None:
        robot = SimRobot(world, SimClock())
        with pytest.raises(PhysicsNotRunningError, match="run_physics"):
            await robot.pick(grasp_of(world, "obj0"))

    asyncio.run(main())


@pytest.mark.slow
@pytest.mark.parametrize(("side", "arm"), [(-1.0, "right"), (1.0, "left")])
def test_pick_and_drop_succeeds_across_the_workspace(world_factory, side: float, arm: str) -> None:
    """Every placement of the designed set (corners and edges at both yaw extremes, the centre, 3 seeded random
    draws; tests/sim/placements.py) picked and dropped in the bowl by the arm on its side.

    The success rate over 50 random placements per side (>= 98 %) is measured by
    ``bench/bench_sim.py --sweeps``, which prints it; 50 draws per side are too slow for every CI run.
    """
    scenes = designed_single_banana(side, seed=7 if arm == "right" else 8)
    world = world_factory(scenes[0])
    successes, arms_used, failures = 0, set(), []
    for scene in scenes:
        world.physics.call_sync(world.reset_scene, scene)
        outcome: dict[str, object] = {}

        async def body(robot: SimRobot, clock: SimClock) -> None:
            try:
                await robot.pick(grasp_of(world, "obj0"))
                outcome["arm"] = robot.last_arm
                await robot.drop(release_over(world, "obj1"))
                await clock.sleep(0.5)
            except Exception as exc:  # noqa: BLE001 - counted as a failure
                outcome["error"] = repr(exc)

        run_skills(world, body)
        banana, bowl = world.object_frames()["obj0"], world.object_frames()["obj1"]
        if "error" not in outcome and np.linalg.norm(banana.position[:2] - bowl.position[:2]) < 0.10:
            successes += 1
        else:
            failures.append(f"{scene.to_dict()['objects']}: {outcome.get('error', 'missed the bowl')}")
        arms_used.add(outcome.get("arm"))
    print(f"\n{arm} side: {successes}/{len(scenes)} pick-and-drops into the bowl")
    assert arm in arms_used
    assert failures == [], f"{successes}/{len(scenes)} pick-and-drops succeeded; failures: {failures[:3]}"


def test_banana_against_the_bowl_rim_is_picked_with_the_gripper_rolled_not_shoved(world_factory) -> None:
    """Pointing down, the gripper's housing would land on the rim (refused, naming the bowl, before
    rolled grasps); rolled 10 or 20 degrees away from it, it clears: the bowl does not move."""
    scene = Scene.from_dict({"objects": [
        {"category": "banana", "position": [0.3441, -0.1161], "yaw": -89.33},
        {"category": "bowl", "position": [0.4694, -0.1309]},
    ]}, check_reach=False)
    world = world_factory(scene)
    seen: dict[str, object] = {}

    async def body(robot: SimRobot, clock: SimClock) -> None:
        await robot.pick(grasp_of(world, "obj0"))
        seen["held"] = robot.held_object()
        seen["tilt_deg"] = math.degrees(tilt_of(world.snapshot.tools[robot.last_arm or "right"]))
        seen["bowl_m"] = world.object_poses()["obj1"].position.copy()

    run_skills(world, body)
    assert seen["held"] == "obj0"
    assert float(seen["tilt_deg"]) > 5.0  # not pointing down: that is where the housing meets the rim
    assert np.linalg.norm(np.asarray(seen["bowl_m"])[:2] - np.array([0.4694, -0.1309])) < 0.002


@pytest.mark.parametrize(("taken", "at_s", "error"), [("obj0", 1.0, None), ("obj1", None, ObjectSlippedError)])
def test_a_person_taking_an_object_away_from_another_task_during_a_pick_hangs_nothing(
        world_factory, taken: str, at_s: float | None, error: type[Exception] | None) -> None:
    """A suspected SimClock deadlock (world.physics.call(take_away) from a second task while a
    pick runs): the take-away is one more call queued on the physics worker between chunks; the
    pick goes on (another banana, taken at ``at_s``) or reports the banana it lost (``at_s`` None:
    taken out of the gripper as soon as it holds it, during the lift)."""
    world = world_factory()
    seen: dict[str, object] = {}

    async def body(robot: SimRobot, clock: SimClock) -> None:
        async def person() -> None:
            if at_s is None:
                while world.held_object() != taken:
                    await clock.sleep(0.05)
            else:
                await clock.sleep(at_s)
            seen["asked_at_s"] = clock.now()
            await world.physics.call(world.take_away, taken)
            seen["taken_at_s"] = clock.now()

        taker = clock.create_task(person(), "person")
        async with asyncio.timeout(60):  # wall clock: a hang fails here instead of stalling the suite
            try:
                await robot.pick(grasp_of(world, "obj1"))
            except ObjectSlippedError as exc:
                seen["error"] = exc
            await taker

    run_skills(world, body)
    assert seen["taken_at_s"] == pytest.approx(seen["asked_at_s"])  # queued between chunks, not held up
    if at_s is not None:
        assert seen["taken_at_s"] == pytest.approx(at_s)
    if error is None:
        assert "error" not in seen
    else:
        assert isinstance(seen.get("error"), error)
    assert world.object_poses()[taken].position[0] > 2.0  # parked off the table


def test_a_place_below_where_the_object_can_rest_stops_on_contact_and_leaves_the_bowl_in_place(world_factory) -> None:
    """Asked to put the tool at the bowl's bottom, which the banana cannot reach through the base, the
    place comes down until the banana rests, there lets go, and the bowl has not been shoved."""
    world = world_factory()
    bowl_before = world.object_poses()["obj2"].position.copy()
    asked = Pose(world.object_frames()["obj2"].transform_point(np.array([0.0, 0.0, -0.02])), quat_from_rpy(math.pi, 0.0, 0.0))
    seen: dict[str, object] = {}

    async def body(robot: SimRobot, clock: SimClock) -> None:
        await robot.pick(grasp_of(world, "obj1"))
        await robot.place(asked)
        seen["release"] = robot.last_release_m
        await clock.sleep(0.5)

    run_skills(world, body)
    release = seen["release"]
    assert isinstance(release, np.ndarray) and release[2] > asked.position[2] + 0.01, "stopped above the pose asked for"
    assert np.linalg.norm(world.object_poses()["obj2"].position[:2] - bowl_before[:2]) < 0.005
    banana, bowl = world.object_frames()["obj1"], world.object_frames()["obj2"]
    assert np.linalg.norm(banana.position[:2] - bowl.position[:2]) < 0.09
