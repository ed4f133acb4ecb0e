"""Choosing a grasp: the open fingers come down around the banana (not on it), and the grasp slides
along it when a neighbour blocks its middle."""

from __future__ import annotations

import math
import time

import numpy as np
import pytest

from core.clock import SimClock
from core.robot import UnreachableError
from sim.motion import MotionSettings
from sim.objects import footprint_in_table
from sim.arm_planner import tilt_of
from sim.skill_planner import PICK_SLIDES_M, GraspCandidate, SkillPlanner
from sim.robot import SimRobot
from sim.scene import Scene
from sim.world import SimWorld
from tests.sim.harness import grasp_of, release_over, run_skills

#: The second banana's tip lies by the first one's middle: an open finger of the grasp across the
#: middle would land on it (either arm, either half turn), 1 cm along the first banana it is clear.
#: (At x 0.43 the tip would block only the fingers' bounding boxes, not the fingers' own shape, which
#: the kinematic client uses.)
BLOCKED_MIDDLE = {"objects": [
    {"category": "banana", "position": [0.42, -0.05], "yaw": 0.0},
    {"category": "banana", "position": [0.424, -0.168], "yaw": 90.0},
    {"category": "bowl", "position": [0.45, 0.20]},
]}


def _world(body: dict, robot_model: str = "primitive", seed: int = 0) -> SimWorld:
    return SimWorld.create(Scene.from_dict(body, check_reach=False, check_view=False), robot_model=robot_model,
                           camera_size=(320, 240), seed=seed)


def _plans(world: SimWorld, obj_id: str, arm: str) -> list[tuple[GraspCandidate, str | None]]:
    """Every grasp candidate of ``obj_id``'s ground-truth grasp, with the plan's refusal (None: planned)."""
    planner = SkillPlanner(world, MotionSettings(), 0)
    frame = world.object_frames()[obj_id]
    target = frame.position + np.array([0.0, 0.0, -0.01])

    def plan() -> list[tuple[GraspCandidate, str | None]]:
        touching = planner.touching_at(target)
        out: list[tuple[GraspCandidate, str | None]] = []
        for grasp in planner.grasp_candidates(target, frame.yaw_rad):
            try:
                planner.plan_pick(arm, grasp.position_m, grasp.yaw_rad, touching)
                out.append((grasp, None))
            except UnreachableError as exc:
                out.append((grasp, str(exc)))
        return out

    return world.kinematics.call_sync(plan)


@pytest.mark.parametrize("arm", ["right", "left"])
def test_a_grasp_blocked_at_the_middle_slides_along_the_banana(arm: str) -> None:
    world = _world(BLOCKED_MIDDLE)
    try:
        plans = _plans(world, "obj0", arm)
        spec, pose = world.specs["obj0"], world.object_poses()["obj0"]
        line = np.array([(x, y) for x, y, _ in footprint_in_table(spec, float(pose.position[0]), float(pose.position[1]),
                                                                  0.0)])
    finally:
        world.close()
    middle, refusal = plans[0]
    assert middle.slide_m == 0.0 and refusal is not None
    assert [g.slide_m for g, _ in plans[1:]] == list(PICK_SLIDES_M)  # nearest the middle first
    clear = [g for g, err in plans if err is None]
    assert clear, [err for _, err in plans]
    # the clear grasp nearest the middle: on the banana's centre line, 1 cm from the middle, still across it
    grasp = clear[0]
    assert abs(grasp.slide_m) == pytest.approx(0.010)
    assert min(float(np.linalg.norm(grasp.position_m[:2] - p)) for p in np.linspace(line[2], line[4], 50)) < 0.002
    assert float(np.linalg.norm(grasp.position_m[:2] - middle.position_m[:2])) == pytest.approx(0.010, abs=0.002)
    assert abs(math.degrees(grasp.yaw_rad - middle.yaw_rad)) < 12.0


def test_open_fingers_may_not_land_on_the_banana_they_close_on() -> None:
    """Turned 0.4 rad off its axis, the open fingers come down on the banana itself: refused."""
    world = _world({"objects": [{"category": "banana", "position": [0.42, -0.05], "yaw": 0.0}]})
    try:
        planner = SkillPlanner(world, MotionSettings(), 0)
        frame = world.object_frames()["obj0"]
        target = frame.position + np.array([0.0, 0.0, -0.01])
        grasped = frozenset({"obj0"})

        def descend(yaw: float) -> object:
            return planner.plan_descent("right", target, [yaw, yaw + math.pi], planner.travel_z(),
                                        touching=grasped, grasped=grasped)

        assert world.kinematics.call_sync(descend, frame.yaw_rad)  # across it: planned
        with pytest.raises(UnreachableError, match="open fingers would land on the banana"):
            world.kinematics.call_sync(descend, frame.yaw_rad + 0.4)
    finally:
        world.close()


@pytest.mark.slow
def test_a_banana_blocked_at_the_middle_is_picked_further_along_and_dropped_in_the_bowl() -> None:
    world = _world(BLOCKED_MIDDLE)
    try:
        start = world.object_poses()["obj1"].position.copy()
        held: dict[str, object] = {}

        async def body(robot: SimRobot, clock: SimClock) -> None:
            await robot.pick(grasp_of(world, "obj0"), release_over(world, "obj2"))
            held["object"] = robot.held_object()
            tool = world.snapshot.tools[robot.last_arm or "right"].position
            held["offset_m"] = float(np.linalg.norm(world.object_frames()["obj0"].position[:2] - tool[:2]))
            await robot.drop(release_over(world, "obj2"))
            await clock.sleep(1.0)

        run_skills(world, body)
        assert held["object"] == "obj0"
        assert 0.005 < float(held["offset_m"]) < 0.020  # held 1 cm along it, not at its blocked middle
        banana, bowl = world.object_frames()["obj0"], world.object_frames()["obj2"]
        assert np.linalg.norm(banana.position[:2] - bowl.position[:2]) < 0.08
        assert np.linalg.norm(world.object_poses()["obj1"].position[:2] - start[:2]) < 0.003  # the neighbour stays
    finally:
        world.close()


#: Bench scenes (experiment e, seed 0, keyed by their index in the run) with a neighbour's tip by the
#: meant banana's middle (obj "meant"): with the fingers' own shape the grasp clears it 12.5 mm along
#: the banana (with their bounding boxes it would take 2 cm or more). e2: banana obj2 under the tip of
#: obj3; e5: obj4, by the tip of obj2.
BENCH_BLOCKED = {
    "e2": ({"objects": [
        {"category": "bowl", "position": [0.4278, -0.0691]},
        {"category": "bowl", "position": [0.5454, -0.2263]},
        {"category": "banana", "position": [0.4714, 0.1299], "yaw": 62.95},
        {"category": "banana", "position": [0.4122, 0.2125], "yaw": -64.62}]}, "obj2", "obj1"),
    "e5": ({"objects": [
        {"category": "bowl", "position": [0.5120, 0.1165]},
        {"category": "bowl", "position": [0.5230, -0.1457]},
        {"category": "banana", "position": [0.3487, -0.1290], "yaw": -35.59},
        {"category": "banana", "position": [0.3435, -0.0169], "yaw": 81.28},
        {"category": "banana", "position": [0.3755, -0.2279], "yaw": 0.82}]}, "obj4", "obj0"),
}


def _first_clear(world: SimWorld, obj_id: str) -> tuple[list[str], GraspCandidate | None]:
    """As the pick searches: the refusals of either arm at the middle, and the first clear grasp."""
    planner = SkillPlanner(world, MotionSettings(), 0)
    frame = world.object_frames()[obj_id]
    target = frame.position + np.array([0.0, 0.0, -0.01])

    def search() -> tuple[list[str], GraspCandidate | None]:
        touching = planner.touching_at(target)
        refusals: list[str] = []
        for grasp in planner.grasp_candidates(target, frame.yaw_rad):
            for arm in ("right", "left"):
                try:
                    planner.plan_pick(arm, grasp.position_m, grasp.yaw_rad, touching, quick=bool(grasp.slide_m))
                    return refusals, grasp
                except UnreachableError as exc:
                    if not grasp.slide_m:
                        refusals.append(str(exc))
        return refusals, None

    return world.kinematics.call_sync(search)


@pytest.mark.parametrize("name", ["e2", "e5"])  # about 8 s each
def test_a_bench_banana_blocked_at_the_middle_is_grasped_further_along(name: str) -> None:
    body, meant, _ = BENCH_BLOCKED[name]
    world = _world(body)
    try:
        refusals, grasp = _first_clear(world, meant)
    finally:
        world.close()
    assert len(refusals) == 2 and all("would hit the banana obj" in r for r in refusals), refusals
    assert grasp is not None
    assert abs(grasp.slide_m) == pytest.approx(0.0125) and not grasp.roll_rad  # the nearest clear one, pointing down


@pytest.mark.slow
def test_a_bench_banana_grasped_2_cm_along_lands_in_the_bowl_and_the_neighbours_stay() -> None:
    body, meant, bowl = BENCH_BLOCKED["e5"]
    world = _world(body, robot_model="yumi")
    try:
        start = {o: p.position.copy() for o, p in world.object_poses().items()}
        held: dict[str, object] = {}

        async def run(robot: SimRobot, clock: SimClock) -> None:
            await robot.pick(grasp_of(world, meant), release_over(world, bowl))
            held["object"] = robot.held_object()
            await robot.drop(release_over(world, bowl))
            await clock.sleep(1.0)

        run_skills(world, run)
        assert held["object"] == meant
        banana, target = world.object_frames()[meant], world.object_frames()[bowl]
        assert np.linalg.norm(banana.position[:2] - target.position[:2]) < 0.08
        for obj_id, p in world.object_poses().items():
            if obj_id != meant:
                assert np.linalg.norm(p.position[:2] - start[obj_id][:2]) < 0.005, obj_id
    finally:
        world.close()


def test_the_bench_c_round_2_banana_the_scene_check_accepts_is_reached_by_the_left_arm_when_nothing_blocks_it() -> None:
    """In bench scene c/2 (seed 0) the right arm cannot reach the meant banana (0.368, 0.144, 0.076),
    on the left arm's side of the table. The scene check (either arm reaches the grasp) and the
    pick agree: alone on the table, the left arm plans the descent; in the bench scene only obj6's tip
    blocks it."""
    banana = {"category": "banana", "position": [0.3666, 0.1454], "yaw": -20.43}
    neighbour = {"category": "banana", "position": [0.3746, 0.0438], "yaw": -80.29}
    Scene.from_dict({"objects": [banana]}, check_reach=True, check_view=False)  # the scene check accepts it
    for body, refusal in (({"objects": [banana]}, None), ({"objects": [banana, neighbour]}, "would hit the banana obj1")):
        world = _world(body)
        try:
            planner = SkillPlanner(world, MotionSettings(), 0)
            frame = world.object_frames()["obj0"]
            target = frame.position + np.array([0.0, 0.0, -0.01])

            def plan(planner: SkillPlanner = planner, target: np.ndarray = target, yaw: float = frame.yaw_rad) -> str:
                try:
                    planner.plan_pick("left", target, yaw)
                except UnreachableError as exc:
                    return str(exc)
                return "planned"

            result = world.kinematics.call_sync(plan)
        finally:
            world.close()
        if refusal is None:
            assert result == "planned"
        else:
            assert refusal in result, result


#: Two bench scenes (experiment c, seed 0, YuMi; keyed by their index in the run) where every grasp
#: pointing down is refused: a neighbour's tip under an open finger at every slide and yaw. In 2 the
#: meant banana obj2 lies by the tip of obj6; in 9 obj2 by the tip of obj1. The bowl is obj0 in both.
BENCH_ROLLED = {
    2: {"objects": [
        {"category": "bowl", "position": [0.5163, 0.2606]},
        {"category": "banana", "position": [0.4707, -0.1306], "yaw": 53.85},
        {"category": "banana", "position": [0.3666, 0.1454], "yaw": -20.43},
        {"category": "banana", "position": [0.3643, -0.1024], "yaw": 34.80},
        {"category": "banana", "position": [0.4785, 0.0743], "yaw": 64.46},
        {"category": "banana", "position": [0.4537, -0.2421], "yaw": -16.19},
        {"category": "banana", "position": [0.3746, 0.0438], "yaw": -80.29},
        {"category": "cell phone", "position": [0.2952, 0.3136], "yaw": -35.74}]},
    9: {"objects": [
        {"category": "bowl", "position": [0.5204, 0.2699]},
        {"category": "banana", "position": [0.4082, -0.1961], "yaw": 74.91},
        {"category": "banana", "position": [0.4379, -0.0917], "yaw": -3.00},
        {"category": "banana", "position": [0.3968, 0.1248], "yaw": 8.25},
        {"category": "orange", "position": [0.3498, -0.3324], "yaw": -31.50}]},
}


def _bench_world(round_index: int, robot_model: str = "primitive") -> SimWorld:
    return _world(BENCH_ROLLED[round_index], robot_model=robot_model)


def _first_rolled(world: SimWorld, obj_id: str) -> tuple[GraspCandidate, str, float] | None:
    """As the pick searches once nothing pointing down is clear: the first rolled grasp planned, its
    arm, and the tilt of the route's last pose (degrees)."""
    planner = SkillPlanner(world, MotionSettings(), 0)
    frame = world.object_frames()[obj_id]
    target = frame.position + np.array([0.0, 0.0, -0.01])

    def search() -> tuple[GraspCandidate, str, float] | None:
        touching = planner.touching_at(target)
        for grasp in planner.rolled_candidates(target, planner.grasp_candidates(target, frame.yaw_rad)):
            for arm in ("right", "left"):
                try:
                    route = planner.plan_pick(arm, grasp.position_m, grasp.yaw_rad, touching, quick=True,
                                              roll_rad=grasp.roll_rad, roll_axis_below_m=grasp.roll_axis_below_m)
                except UnreachableError:
                    continue
                last = planner._arm_planner().model.forward(arm, route[-1].waypoints[-1])
                return grasp, arm, math.degrees(tilt_of(last))
        return None

    return world.kinematics.call_sync(search)


@pytest.mark.slow  # 13 to 18 s each, most of it refusing every grasp pointing down
@pytest.mark.parametrize("round_index", [2, 9])
def test_a_bench_banana_no_grasp_pointing_down_clears_is_grasped_with_the_gripper_rolled(round_index: int) -> None:
    world = _bench_world(round_index)
    try:
        refusals, down = _first_clear(world, "obj2")
        rolled = _first_rolled(world, "obj2")
    finally:
        world.close()
    assert down is None and refusals, refusals  # every grasp pointing down is refused, by a neighbour
    assert all("would hit the banana obj" in r or "cannot reach" in r for r in refusals), refusals
    assert rolled is not None
    grasp, _, tilt_deg = rolled
    assert abs(math.degrees(grasp.roll_rad)) == pytest.approx(20.0) and tilt_deg == pytest.approx(20.0, abs=1.0)
    assert abs(grasp.slide_m) <= 0.03 and grasp.roll_axis_below_m == pytest.approx(0.008, abs=0.001)


@pytest.mark.slow
@pytest.mark.parametrize("round_index", [2, 9])
def test_a_bench_banana_picked_with_the_gripper_rolled_lands_in_the_bowl_and_the_neighbours_stay(
        round_index: int) -> None:
    world = _bench_world(round_index, robot_model="yumi")
    try:
        start = {o: p.position.copy() for o, p in world.object_poses().items()}
        held: dict[str, object] = {}

        async def run(robot: SimRobot, clock: SimClock) -> None:
            await robot.pick(grasp_of(world, "obj2"), release_over(world, "obj0"))
            held["object"] = robot.held_object()
            held["tilt_deg"] = math.degrees(tilt_of(world.snapshot.tools[robot.last_arm or "right"]))
            await robot.drop(release_over(world, "obj0"))
            await clock.sleep(1.0)

        run_skills(world, run)
        assert held["object"] == "obj2"
        assert float(held["tilt_deg"]) == pytest.approx(20.0, abs=2.0)  # lifted as it was grasped, rolled
        banana, bowl = world.object_frames()["obj2"], world.object_frames()["obj0"]
        assert np.linalg.norm(banana.position[:2] - bowl.position[:2]) < 0.08
        for obj_id, p in world.object_poses().items():
            if obj_id != "obj2":
                assert np.linalg.norm(p.position[:2] - start[obj_id][:2]) < 0.005, obj_id
    finally:
        world.close()


#: A banana between two others, 4.4 and 5 cm centre to centre: the one on its outer side bends the
#: other way (the two middles closest), the one on its inner side bends with it (as close all along).
#: No finger fits beside it anywhere along it, pointing down or rolled either way.
BOXED_IN = {"objects": [
    {"category": "banana", "position": [0.42, -0.10], "yaw": 0.0},
    {"category": "banana", "position": [0.42, -0.056], "yaw": 180.0},
    {"category": "banana", "position": [0.42, -0.15], "yaw": 0.0},
    {"category": "bowl", "position": [0.45, 0.20]},
]}


@pytest.mark.slow  # about 10 s: every grasp, pointing down and rolled, is screened and refused
def test_a_banana_boxed_in_by_neighbours_is_refused_in_seconds_with_one_line() -> None:
    world = _world(BOXED_IN)
    failure: dict[str, object] = {}
    try:
        start = {o: p.position.copy() for o, p in world.object_poses().items()}

        async def run(robot: SimRobot, clock: SimClock) -> None:
            started = time.perf_counter()
            with pytest.raises(UnreachableError) as info:
                await robot.pick(grasp_of(world, "obj0"), release_over(world, "obj3"))
            failure["wall_s"] = time.perf_counter() - started
            failure["message"] = str(info.value)
            assert not robot.is_holding()

        run_skills(world, run)
        moved = {o: float(np.linalg.norm(p.position[:2] - start[o][:2])) for o, p in world.object_poses().items()}
    finally:
        world.close()
    message = str(failure["message"])
    assert "\n" not in message and message.startswith("pick: no arm reaches"), message
    assert "the banana obj1" in message and "rolled up to 20 degrees: no clear grasp" in message, message
    assert float(failure["wall_s"]) < 60.0  # about 10 s alone; a loaded machine doubles or triples it
    assert max(moved.values()) < 0.003  # nothing moved: refused before the arm went anywhere
