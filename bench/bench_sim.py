"""Simulator speed: wall time per pick-and-drop, physics steps per second, camera frame time.

Run from the checkout: ``.venv/bin/python -m bench.bench_sim [--rounds N]`` (it borrows the sim tests' harness,
``tests.sim``, so the checkout must be on the path); prints a table per robot model and look.
``--sweeps`` instead runs the success-rate statistics, too long for every CI run (the slow tests run a designed
set of placements instead, tests/sim/placements.py): 50 random pick-and-drops per arm's side and 50 random
carries across the table per robot model, and prints each success rate (goal: >= 98 %).

Rows: ``primitive`` (boxes; the IK client's model), ``yumi/full`` (the fine visual meshes) and
``yumi/coarse`` (the description's coarse collision meshes as the look too: what the runtime uses).
Pick-and-drop columns: ``same side`` (the default scene: banana and bowl on the left) and
``across`` (experiment b: banana on the right, bowl on the left, carried across the table); wall
seconds per pick-and-drop, and the simulated seconds it takes.
"""

from __future__ import annotations

import argparse
import asyncio
import math
import time

import numpy as np


from core.clock import SimClock
from sim.camera import SimCamera
from sim.physics import run_physics
from sim.robot import SimRobot
from sim.scene import Scene, default_scene
from sim.world import SimWorld
from core.pose import Pose, quat_from_rpy
from tests.sim.harness import grasp_of, release_over, run_skills
from tests.sim.placements import inside_bowl, opposite_sides, random_single_banana

ACROSS = {"objects": [{"category": "banana", "position": [0.40, -0.18], "yaw": 30},
                      {"category": "banana", "position": [0.45, 0.05], "yaw": -20},
                      {"category": "bowl", "position": [0.52, 0.25]},
                      {"category": "apple", "position": [0.30, 0.30]}]}


def pick_and_drop(world: SimWorld, obj_id: str) -> tuple[float, float, bool]:
    """Pick ``obj_id`` and drop it in the bowl (obj2); (wall s, simulated s, landed in the bowl)."""

    async def main() -> float:
        clock = SimClock()
        stop = asyncio.Event()
        robot = SimRobot(world, clock)
        physics = clock.create_task(run_physics(world, clock, stop), "sim")

        async def skill() -> None:
            banana = world.object_frames()[obj_id]
            await robot.pick(Pose(banana.position + np.array([0, 0, -0.01]), quat_from_rpy(math.pi, 0, banana.yaw_rad)))
            bowl = world.object_frames()["obj2"]
            await robot.drop(Pose(bowl.transform_point(np.array([0.02, 0, 0.10])), quat_from_rpy(math.pi, 0, 0)))
            await clock.sleep(0.5)

        try:
            await clock.create_task(skill(), "skill")
        finally:
            stop.set()
            await physics
        return clock.now()

    start = time.perf_counter()
    sim_s = asyncio.run(main())
    wall = time.perf_counter() - start
    ended = world.object_frames()
    landed = float(np.linalg.norm(ended[obj_id].position[:2] - ended["obj2"].position[:2])) < 0.08
    return wall, sim_s, landed


def _sweep(world: SimWorld, scenes: list[Scene], across: bool) -> tuple[int, list[str]]:
    """Pick-and-drop each scene's banana (obj0) into its bowl (obj1); (successes, failure lines)."""
    successes, failures = 0, []
    for scene in scenes:
        world.physics.call_sync(world.reset_scene, scene)
        outcome: dict[str, str] = {}

        async def body(robot: SimRobot, clock: SimClock, outcome: dict[str, str] = outcome) -> None:
            try:
                await robot.pick(grasp_of(world, "obj0"), release_hint=release_over(world, "obj1") if across else None)
                await robot.drop(release_over(world, "obj1"))
                await clock.sleep(1.0 if across else 0.5)
            except Exception as exc:  # noqa: BLE001 - counted as a failure
                outcome["error"] = repr(exc)

        run_skills(world, body)
        if across:
            landed = inside_bowl(world, "obj0", "obj1")
        else:
            frames = world.object_frames()
            landed = float(np.linalg.norm(frames["obj0"].position[:2] - frames["obj1"].position[:2])) < 0.10
        if "error" not in outcome and landed:
            successes += 1
        else:
            failures.append(f"{scene.to_dict()['objects']}: {outcome.get('error', 'not in the bowl')}")
    return successes, failures


def sweeps(draws: int) -> None:
    """The success rates over ``draws`` random placements per sweep, with fixed seeds."""
    for arm, side, seed in (("right", -1.0, 7), ("left", 1.0, 8)):
        rng = np.random.default_rng(seed)
        base = random_single_banana(rng, side)
        world = SimWorld.create(base, robot_model="primitive")
        try:
            t0 = time.perf_counter()
            ok, failures = _sweep(world, [random_single_banana(rng, side) for _ in range(draws)], across=False)
        finally:
            world.close()
        print(f"same side, {arm} arm: {ok}/{draws} into the bowl ({100 * ok / draws:.0f} %), "
              f"{time.perf_counter() - t0:.0f} s; failures: {failures[:3]}", flush=True)
    for model in ("primitive", "yumi"):
        rng = np.random.default_rng(11)
        world = SimWorld.create(opposite_sides(rng, 1.0), robot_model=model)
        try:
            t0 = time.perf_counter()
            scenes = [opposite_sides(rng, 1.0 if k % 2 == 0 else -1.0) for k in range(draws)]
            ok, failures = _sweep(world, scenes, across=True)
        finally:
            world.close()
        print(f"across the table, {model}: {ok}/{draws} into the bowl ({100 * ok / draws:.0f} %), "
              f"{time.perf_counter() - t0:.0f} s; failures: {failures[:3]}", flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--sweeps", action="store_true", help="the success-rate sweeps instead of the speed table")
    parser.add_argument("--draws", type=int, default=50, help="random placements per sweep (with --sweeps)")
    args = parser.parse_args()
    if args.sweeps:
        sweeps(args.draws)
        return
    rows = []
    across = Scene.from_dict(ACROSS, check_reach=False)
    for model, visual in (("primitive", "full"), ("yumi", "full"), ("yumi", "coarse")):
        t0 = time.perf_counter()
        world = SimWorld.create(default_scene(), robot_model=model, robot_visual=visual)
        create_s = time.perf_counter() - t0
        try:
            results: dict[str, list[tuple[float, float, bool]]] = {"same": [], "across": []}
            for _ in range(args.rounds):
                world.physics.call_sync(world.reset_scene, default_scene())
                results["same"].append(pick_and_drop(world, "obj1"))
                world.physics.call_sync(world.reset_scene, across)
                results["across"].append(pick_and_drop(world, "obj0"))
            world.physics.call_sync(world.reset_scene, default_scene())
            t0 = time.perf_counter()
            world.physics.call_sync(world.step, 2400)
            steps_per_s = 2400 / (time.perf_counter() - t0)
            frame_ms = {}
            for size in ((640, 480), (320, 240)):
                camera = SimCamera(world, SimClock(), size)
                camera.capture_sync()
                t0 = time.perf_counter()
                for _ in range(args.rounds):
                    camera.capture_sync()
                frame_ms[size] = (time.perf_counter() - t0) / args.rounds * 1000
        finally:
            world.close()
        stats = {k: (float(np.median([r[0] for r in v])), float(np.median([r[1] for r in v])),
                     sum(r[2] for r in v)) for k, v in results.items()}
        rows.append((f"{model}/{visual}" if model == "yumi" else model, create_s, stats, steps_per_s,
                     frame_ms[(640, 480)], frame_ms[(320, 240)]))
    n = args.rounds
    print(f"{'model':<12} {'create s':>8} {'same side wall s':>16} {'sim s':>6} {'in bowl':>7} "
          f"{'across wall s':>13} {'sim s':>6} {'in bowl':>7} {'steps/s':>8} {'640x480 ms':>10} {'320x240 ms':>10}")
    for name, create_s, stats, sps, f640, f320 in rows:
        (sw, ss, sk), (aw, as_, ak) = stats["same"], stats["across"]
        print(f"{name:<12} {create_s:>8.2f} {sw:>16.2f} {ss:>6.1f} {f'{sk}/{n}':>7} "
              f"{aw:>13.2f} {as_:>6.1f} {f'{ak}/{n}':>7} {sps:>8.0f} {f640:>10.1f} {f320:>10.1f}")


if __name__ == "__main__":
    main()
