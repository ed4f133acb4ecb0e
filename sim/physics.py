"""The physics task: steps PyBullet at 240 Hz in small chunks, paced by the injected Clock.

Why chunks: one worker call per 1/240 s step would cost more in thread hand-offs than the step
itself; four steps per chunk (1/60 s) keep motor targets fresh enough for the skills, which
update them at the same rate. Under :class:`~core.clock.SimClock` simulated time advances by
``chunk_dt`` per chunk no matter how long the step takes on the CPU; under
:class:`~core.clock.RealtimeClock` the task keeps to the wall clock (and logs when it falls behind).
"""

from __future__ import annotations

import asyncio
import logging

from core.clock import Clock
from sim.world import PHYSICS_HZ, SimWorld

log = logging.getLogger(__name__)

STEPS_PER_CHUNK = 4


async def run_physics(world: SimWorld, clock: Clock, stop: asyncio.Event,
                      steps_per_chunk: int = STEPS_PER_CHUNK) -> None:
    """Step ``world`` until ``stop`` is set; start it with ``clock.create_task(..., "sim")``."""
    chunk_dt = steps_per_chunk / PHYSICS_HZ
    world.physics_running = True
    next_s = clock.now()
    behind_logged = False
    try:
        while not stop.is_set():
            await world.physics.call(world.step, steps_per_chunk)
            next_s += chunk_dt
            wait_s = next_s - clock.now()
            if wait_s < -0.5 and not behind_logged:
                log.warning("physics runs %.2f s behind the clock", -wait_s)
                behind_logged = True
            await clock.sleep(max(0.0, wait_s))
    finally:
        world.physics_running = False
