"""The fingers on the simulated YuMi: they close at a bounded speed (bench miss of issue 13: b round 14)."""

from __future__ import annotations

from core.clock import SimClock
from sim.motion import command_close
from sim.robot import SimRobot
from sim.scene import Scene
from sim.world import FINGER_SPEED_M_S, SimWorld
from tests.sim.harness import run_skills


def _world(body: dict, robot_model: str = "primitive", seed: int = 0) -> SimWorld:
    return SimWorld.create(Scene.from_dict(body, check_reach=False, check_view=False), robot_model=robot_model,
                           camera_size=(320, 240), seed=seed)


def test_the_fingers_close_at_a_bounded_speed() -> None:
    """Unlimited, the fingers slammed shut: the first to touch a banana pushed it 9 mm aside and the other
    went into it (bench b round 14: closed on nothing, the banana tipped over and was no longer seen)."""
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
