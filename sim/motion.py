"""Moving the simulated arms and fingers: joint paths streamed at the control rate, gripper sequences.

Why its own module: the skills (:mod:`sim.skills`) and the lead-through (:mod:`sim.leadthrough`)
move the same arms and fingers. How a gripper opens (command the fingers open, give them time,
record it open) and closes on an object (softly, :data:`sim.robot_model.GRASP_FORCE_N`) is written
once here, so a change in how the YuMi's fingers behave cannot reach one and miss the other.

Streaming: a plan (:class:`Segment` list, from :mod:`sim.skill_planner`) is interpolated into joint
targets at ``control_hz`` so that neither the tool's speed nor any joint's exceeds its limit, and
each target is sent to the physics client, sleeping on the injected Clock between steps; the
physics task steps the world in between. Every PyBullet call runs on the world's workers.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from core.clock import Clock
from sim.robot_model import FINGER_TRAVEL_M, GRASP_FORCE_N, finger_force_n
from sim.world import SimWorld

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class MotionSettings:
    """How skills move; speeds in m/s and rad/s, rates in hertz, heights and distances in metres."""

    control_hz: float = 60.0
    tool_speed_m_s: float = 0.35
    approach_speed_m_s: float = 0.15  # the last centimetres down to a grasp or release, and back up
    waypoint_spacing_m: float = 0.02
    approach_height_m: float = 0.08  # above a grasp / release point the slow approach starts
    clearance_m: float = 0.10  # travel height of the tool above the tallest object
    corridor_clearance_m: float = 0.04  # between transports' via points: lowest point over the tallest object
    drop_clearance_m: float = 0.02  # a dropped object's lowest point above the rims under it
    settle_timeout_s: float = 1.0
    gripper_time_s: float = 0.5
    release_timeout_s: float = 2.0  # waiting for a released object to leave the fingers
    max_joint_speed_rad_s: float = 1.5


@dataclass(frozen=True)
class Segment:
    """Joint waypoints, the tool position at each (for timing), and the tool speed, m/s."""

    waypoints: list[tuple[float, ...]]
    tool_m: list[np.ndarray]
    speed_m_s: float


# -- gripper sequences (the skills and the lead-through) ------------------------------------------


async def command_open(world: SimWorld, arm: str) -> None:
    """Send the arm's fingers open where the arm is; they take a while to get there."""
    await world.physics.call(world.hold_arm, arm, world.arms[arm].q, FINGER_TRAVEL_M)


async def command_close(world: SimWorld, arm: str) -> None:
    """Close the arm's fingers where the arm is, with the grasp force, until they stop on something."""
    await world.physics.call(world.hold_arm, arm, world.arms[arm].q, 0.0, GRASP_FORCE_N)


async def open_grippers(world: SimWorld, clock: Clock, arms: Sequence[str], gripper_time_s: float) -> None:
    """Open the fingers of ``arms`` together, give them ``gripper_time_s``, then record them open."""
    if not arms:
        return
    for arm in arms:
        await command_open(world, arm)
    await clock.sleep(gripper_time_s)
    for arm in arms:
        world.set_gripper_open(arm, True)


# -- streaming joint paths (the skills) -----------------------------------------------------------


class ArmMotion:
    """Streams planned segments to one world's arms and waits for what the skills wait for."""

    def __init__(self, world: SimWorld, clock: Clock, settings: MotionSettings) -> None:
        self.world = world
        self.clock = clock
        self.settings = settings

    def control_steps(self, arm: str, segments: list[Segment]) -> list[tuple[float, ...]]:
        """The joint targets, one per control step, that follow ``segments`` from where the arm is."""
        s = self.settings
        steps: list[tuple[float, ...]] = []
        q_prev = np.array(self.world.arms[arm].q)
        p_prev: np.ndarray | None = self.world.snapshot.tools[arm].position.copy()
        joint_step = s.max_joint_speed_rad_s / s.control_hz
        for segment in segments:
            tool_step = segment.speed_m_s / s.control_hz
            for q, p in zip(segment.waypoints, segment.tool_m):
                q_arr = np.array(q)
                travel = float(np.linalg.norm(p - p_prev)) if p_prev is not None else s.waypoint_spacing_m
                n = max(1, int(math.ceil(max(travel / tool_step, float(np.max(np.abs(q_arr - q_prev))) / joint_step))))
                for k in range(1, n + 1):
                    steps.append(tuple(q_prev + (q_arr - q_prev) * (k / n)))
                q_prev, p_prev = q_arr, p
        return steps

    async def stream(self, arm: str, steps: list[tuple[float, ...]], finger_m: float | None,
                     slip_at: int = -1, stop_on_touch_from: int = -1) -> bool:
        """Send ``steps`` at the control rate, then wait (up to the settle timeout) for the arm to get there.

        ``finger_m``: the fingers' target (None: as they are); ``slip_at``: the step at which the
        held object is let go (fault injection; -1: never); ``stop_on_touch_from``: from this step on
        (-1: never), stop where the held object touches anything but the robot (a guarded descent:
        a place comes to rest on what is under it, it does not press on into it). Returns whether
        it stopped so.
        """
        dt = 1.0 / self.settings.control_hz
        world = self.world
        state = world.arms[arm]
        if finger_m is None and state.held is not None and state.grip_m is not None:
            finger, force = state.grip_m, GRASP_FORCE_N  # what it holds, as it closed on it
        else:
            finger = finger_m if finger_m is not None else (FINGER_TRAVEL_M if state.gripper_open else 0.0)
            force = finger_force_n(finger)
        goal = steps[-1] if steps else None
        touched = False
        for k, q in enumerate(steps):
            if k == slip_at:
                log.info("fault injection: %s slips from the %s gripper", state.held, arm)
                await world.physics.call(world.release, arm)
                finger, force = FINGER_TRAVEL_M, finger_force_n(FINGER_TRAVEL_M)  # nothing holds it any more
                world.set_gripper_open(arm, True)
            if 0 <= stop_on_touch_from <= k and await world.physics.call(world.held_touches, arm):
                goal = tuple(await world.physics.call(world.joint_positions, arm))
                await world.physics.call(world.hold_arm, arm, goal, finger, force)
                touched = True
                break
            await world.physics.call(world.hold_arm, arm, q, finger, force)
            await self.clock.sleep(dt)
        if goal is not None:
            deadline = self.clock.now() + self.settings.settle_timeout_s
            while self.clock.now() < deadline:
                actual = await world.physics.call(world.joint_positions, arm)
                if float(np.max(np.abs(np.array(actual) - np.array(goal)))) < 0.01:
                    break
                await self.clock.sleep(dt)
        return touched

    async def settle_tool(self, arm: str) -> None:
        """Wait until the tool has stopped (under 0.5 mm per control step) before letting go."""
        dt = 1.0 / self.settings.control_hz
        deadline = self.clock.now() + self.settings.settle_timeout_s
        previous = self.world.snapshot.tools[arm].position.copy()
        still = 0
        while self.clock.now() < deadline and still < 3:
            await self.clock.sleep(dt)
            now = self.world.snapshot.tools[arm].position.copy()
            still = still + 1 if float(np.linalg.norm(now - previous)) < 5e-4 else 0
            previous = now

    async def wait_fingers(self, arm: str) -> None:
        """Wait until the fingers have stopped moving (closed on something or on each other)."""
        dt = 1.0 / self.settings.control_hz
        previous = None
        deadline = self.clock.now() + self.settings.gripper_time_s
        while self.clock.now() < deadline:
            await self.clock.sleep(dt)
            fingers = await self.world.physics.call(self.world.finger_positions, arm)
            if previous is not None and max(abs(a - b) for a, b in zip(fingers, previous)) < 1e-4:
                break
            previous = fingers

    async def wait_released(self, arm: str, obj_id: str) -> None:
        """Wait until the fingers are open, nothing of the object touches them and it has come to rest."""
        dt = 1.0 / self.settings.control_hz
        world = self.world
        deadline = self.clock.now() + max(self.settings.release_timeout_s, self.settings.gripper_time_s)
        earliest = self.clock.now() + self.settings.gripper_time_s / 2
        previous = world.object_poses()[obj_id].position.copy()
        while self.clock.now() < deadline:
            await self.clock.sleep(dt)
            now = world.object_poses()[obj_id].position.copy()
            speed = float(np.linalg.norm(now - previous)) / dt
            previous = now
            if self.clock.now() < earliest:
                continue
            fingers = await world.physics.call(world.finger_positions, arm)
            contacts = await world.physics.call(world.finger_contacts, arm)
            if min(fingers) > 0.8 * FINGER_TRAVEL_M and obj_id not in contacts and speed < 0.05:
                return
        log.warning("the released %s did not leave the %s gripper cleanly within %.1f s",
                    obj_id, arm, self.settings.release_timeout_s)


__all__ = ["MotionSettings", "Segment", "ArmMotion", "open_grippers", "command_open", "command_close"]
