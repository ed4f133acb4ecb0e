"""Shared helpers for tests that drive the simulated YuMi's skills directly (no tree)."""

from __future__ import annotations

import asyncio
import math
from collections.abc import Awaitable, Callable, Iterator

import numpy as np

from core.clock import SimClock
from sim.physics import run_physics
from sim.robot import SimRobot
from sim.world import SimWorld
from core.pose import Pose, quat_from_rpy


def run_skills(world: SimWorld, body: Callable[[SimRobot, SimClock], Awaitable[None]]) -> None:
    """Run ``body`` with a robot on ``world`` while the physics task steps it, in simulated time."""

    async def main() -> None:
        clock = SimClock()
        stop = asyncio.Event()
        robot = SimRobot(world, clock)
        physics = clock.create_task(run_physics(world, clock, stop), "sim")
        try:
            await clock.create_task(body(robot, clock), "skill")
        finally:
            stop.set()
            await physics

    asyncio.run(main())


def grasp_of(world: SimWorld, obj_id: str) -> Pose:
    """The ground-truth grasp: 1 cm below the object's frame, gripper down, along its yaw."""
    frame = world.object_frames()[obj_id]
    return Pose(frame.position + np.array([0.0, 0.0, -0.01]), quat_from_rpy(math.pi, 0.0, frame.yaw_rad))


def release_over(world: SimWorld, obj_id: str, offset_m: tuple[float, float] = (0.02, 0.0)) -> Pose:
    """The demonstrations' drop: 10 cm above the container's frame, a little off its centre."""
    frame = world.object_frames()[obj_id]
    return Pose(frame.transform_point(np.array([offset_m[0], offset_m[1], 0.10])), quat_from_rpy(math.pi, 0.0, 0.0))


def world_factory_closing_all(create: Callable[..., SimWorld]) -> Iterator[Callable[..., SimWorld]]:
    """A fixture body: hands out worlds made by ``create`` and closes them all at the end."""
    worlds: list[SimWorld] = []

    def make(*args: object, **kw: object) -> SimWorld:
        world = create(*args, **kw)
        worlds.append(world)
        return world

    yield make
    for world in worlds:
        world.close()
