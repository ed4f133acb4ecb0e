"""Simulator speed: wall time per pick-and-drop, physics steps per second, camera frame time.

Run: ``.venv/bin/python bench/bench_sim.py [--rounds N]``; prints a table per robot model.
"""

from __future__ import annotations

import argparse
import asyncio
import math
import time

import numpy as np

from agent.clock import SimClock
from sim.camera import SimCamera
from sim.physics import run_physics
from sim.robot import SimRobot
from sim.scene import default_scene
from sim.world import SimWorld
from vision.geometry import Pose, quat_from_rpy


def pick_and_drop(world: SimWorld) -> tuple[float, float]:
    """One pick of the intended banana and drop in the bowl; (wall s, simulated s)."""

    async def main() -> float:
        clock = SimClock()
        stop = asyncio.Event()
        robot = SimRobot(world, clock)
        physics = clock.create_task(run_physics(world, clock, stop), "sim")

        async def skill() -> None:
            banana = world.object_frames()["obj1"]
            await robot.pick(Pose(banana.position + np.array([0, 0, -0.01]), quat_from_rpy(math.pi, 0, banana.yaw_rad)))
            bowl = world.object_frames()["obj2"]
            await robot.drop(Pose(bowl.transform_point(np.array([0.02, 0, 0.10])), quat_from_rpy(math.pi, 0, 0)))

        try:
            await clock.create_task(skill(), "skill")
        finally:
            stop.set()
            await physics
        return clock.now()

    start = time.perf_counter()
    sim_s = asyncio.run(main())
    return time.perf_counter() - start, sim_s


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    rows = []
    for model in ("primitive", "yumi"):
        t0 = time.perf_counter()
        world = SimWorld.create(default_scene(), robot_model=model)
        create_s = time.perf_counter() - t0
        try:
            walls, sims = [], []
            for _ in range(args.rounds):
                world.physics.call_sync(world.reset_scene, default_scene())
                wall, sim = pick_and_drop(world)
                walls.append(wall)
                sims.append(sim)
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
        rows.append((model, create_s, float(np.median(walls)), float(np.median(sims)), steps_per_s,
                     frame_ms[(640, 480)], frame_ms[(320, 240)]))
    print(f"{'model':<10} {'create s':>9} {'pick+drop wall s':>17} {'sim s':>7} {'steps/s':>9} "
          f"{'frame 640x480 ms':>17} {'frame 320x240 ms':>17}")
    for model, create_s, wall, sim, sps, f640, f320 in rows:
        print(f"{model:<10} {create_s:>9.2f} {wall:>17.2f} {sim:>7.2f} {sps:>9.0f} {f640:>17.1f} {f320:>17.1f}")


if __name__ == "__main__":
    main()
