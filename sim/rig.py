"""The simulated robot as a whole: the world, its physics task, the robot and the camera on one clock.

Why one place: ``run`` and ``demo`` (:mod:`agent.simulation`) and the ROS 2 sim node
(:mod:`sim.sim_node`) drive the same simulated YuMi; they differ in who ticks the tree and who
answers, not in how the simulator is put together. Opening a rig opens the world on a worker
thread (the event loop never blocks); the caller runs :meth:`SimRig.physics` as a task of its
clock and closes the rig when done.
"""

from __future__ import annotations

import asyncio
from collections.abc import Coroutine
from dataclasses import dataclass
from typing import Any

from core.clock import Clock
from sim.camera import SimCamera
from sim.physics import run_physics
from sim.robot import SimRobot
from sim.scene import Scene
from sim.world import DEFAULT_ROBOT_VISUAL, SimWorld


@dataclass(frozen=True)
class RigSettings:
    """How the simulated robot is built; the caller's settings name these once."""

    robot_model: str = "yumi"
    #: The camera's image, width and height in pixels.
    camera_size: tuple[int, int] = (320, 240)
    seed: int = 0
    #: Fault injection: the chance that a carried object slips out of the gripper on the way.
    slip_probability: float = 0.0
    #: How the robot looks to the camera: "coarse" (fast to render) or "full" (for a person watching).
    robot_visual: str = DEFAULT_ROBOT_VISUAL


@dataclass
class SimRig:
    """An open simulated world with the robot and the camera that act and look in it."""

    world: SimWorld
    robot: SimRobot
    camera: SimCamera
    clock: Clock

    @classmethod
    async def open(cls, scene: Scene, clock: Clock, settings: RigSettings,
                   world_type: type[SimWorld] = SimWorld) -> SimRig:
        """Build the world (``world_type``: a windowed one for ``--gui``), its robot and camera."""
        world = await world_type.open(scene, robot_model=settings.robot_model, camera_size=settings.camera_size,
                                      seed=settings.seed, slip_probability=settings.slip_probability,
                                      robot_visual=settings.robot_visual)
        return cls(world, SimRobot(world, clock), SimCamera(world, clock, size=settings.camera_size), clock)

    def physics(self, stop: asyncio.Event) -> Coroutine[Any, Any, None]:
        """The physics task: steps the world on the rig's clock until ``stop``."""
        return run_physics(self.world, self.clock, stop)

    async def close(self) -> None:
        await asyncio.to_thread(self.world.close)
