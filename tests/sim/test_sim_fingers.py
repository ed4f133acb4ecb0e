"""The fingers on the simulated YuMi: they close at a bounded speed, and while they hold an object
they stay at the width they closed to, so what they let go of over a bowl falls into it."""

from __future__ import annotations

import numpy as np
import pytest

from core.clock import SimClock
from sim.motion import command_close
from sim.robot import SimRobot
from sim.scene import Scene
from sim.world import FINGER_SPEED_M_S, SimWorld
from tests.sim.harness import grasp_of, release_over, run_skills


def _world(body: dict, robot_model: str = "primitive", seed: int = 0) -> SimWorld:
    return SimWorld.create(Scene.from_dict(body, check_reach=False, check_view=False), robot_model=robot_model,
                           camera_size=(320, 240), seed=seed)


def test_the_fingers_close_at_a_bounded_speed() -> None:
    """Unlimited, the fingers slam shut: the first to touch a banana pushes it 9 mm aside and the other
    goes into it (they close on nothing, and the banana tips over where it is no longer seen)."""
    world = _world({"objects": [{"category": "bowl", "position": [0.45, 0.20]}]})
    travelled: list[float] = []
    try:
        async def body(robot: SimRobot, clock: SimClock) -> None:
            before = world.physics.call_sync(world.finger_positions, "right")
            await command_close(world, "right")
            await clock.sleep(0.1)
            after = world.physics.call_sync(world.finger_positions, "right")
            travelled.extend(b - a for a, b in zip(after, before))

        run_skills(world, body)
    finally:
        world.close()
    assert all(0.0 < t <= FINGER_SPEED_M_S * 0.1 + 0.001 for t in travelled), travelled


@pytest.mark.slow
def test_a_dropped_banana_falls_into_the_bowl_not_out_of_it() -> None:
    """Held by fingers still driven toward closed, the banana would be tunnelled into over the transport
    and flung out of the bowl when they open (a bench scene of experiment c)."""
    world = _world({"objects": [{"category": "banana", "position": [0.45684546659846353, -0.05805201377632174],
                                 "yaw": 78.86217686015772},
                                {"category": "bowl", "position": [0.4068797338212372, 0.26444085289360647]}]},
                   robot_model="yumi")
    try:
        async def body(robot: SimRobot, clock: SimClock) -> None:
            await robot.pick(grasp_of(world, "obj0"))
            await robot.drop(release_over(world, "obj1"))
            await clock.sleep(2.0)

        run_skills(world, body)
        banana, bowl = world.object_frames()["obj0"], world.object_frames()["obj1"]
        assert np.linalg.norm(banana.position[:2] - bowl.position[:2]) < 0.08
    finally:
        world.close()
