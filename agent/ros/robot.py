"""RosRobot: the :class:`core.robot.Robot` protocol over the skill topics of docs/ros2.md.

Why a watchdog on the wall clock: in simulated time the robot node also *is* the clock, so when it
dies time stops and no clock timeout would ever fire. The robot node publishes its state at a
steady wall-clock rate; after ``link_timeout_s`` of wall time without it, the link is lost: every
pending skill fails with :class:`RobotLinkLostError`, no further goal is sent (a skill called
later fails at once, without publishing), and :attr:`lost` is set so the agent stops the run.

State queries read the newest state heard; a result carries the state right after its skill, and
heartbeats older than that are ignored, so a tick never sees the gripper as it was before a skill.
"""

from __future__ import annotations

import asyncio
import itertools
import logging
import uuid

from core.clock import Clock
from core.pose import Pose
from core.robot import (
    GraspMissedError,
    ObjectSlippedError,
    SkillError,
    UnreachableError,
)
from ros import contract as c
from ros.bridge import RosBridge

log = logging.getLogger(__name__)

_ERRORS: dict[str, type[SkillError]] = {"unreachable": UnreachableError, "grasp_missed": GraspMissedError,
                                         "slipped": ObjectSlippedError}


class RobotLinkLostError(SkillError):
    """The robot node stopped answering (no state for longer than the link timeout)."""


class RosRobot:
    """A robot node reached over ROS 2 (goals, results, cancels, state)."""

    def __init__(self, bridge: RosBridge, wall: Clock, link_timeout_s: float = 5.0) -> None:
        from std_msgs.msg import String

        if link_timeout_s <= 0:
            raise ValueError(f"link_timeout_s must be positive, got {link_timeout_s}")
        self._bridge = bridge
        self._wall = wall
        self.link_timeout_s = link_timeout_s
        self._goal_pub = bridge.publisher(String, c.SKILL_GOAL, "latched")
        self._cancel_pub = bridge.publisher(String, c.SKILL_CANCEL, "latched")
        bridge.subscribe(String, c.ROBOT_STATE, lambda m: self._on_state(m.data))
        bridge.subscribe(String, c.SKILL_RESULT, lambda m: self._on_result(m.data), "latched")
        self._state: c.RobotState | None = None
        self._result_stamp = float("-inf")
        self._last_heard_s: float | None = None
        self._pending: dict[str, asyncio.Future[c.SkillResult]] = {}
        self._ids = itertools.count(1)
        self._session = uuid.uuid4().hex[:8]
        self.lost = asyncio.Event()
        self.lost_reason: str | None = None
        #: (goal id, skill, wall s from goal to result, wall s the skill took on the robot node) per goal.
        self.round_trips: list[tuple[str, str, float, float]] = []
        self.goals_sent: list[c.SkillGoal] = []

    # -- the link ------------------------------------------------------------------------------

    def _heard(self) -> None:
        self._last_heard_s = self._wall.now()

    def _on_state(self, text: str) -> None:
        try:
            state = c.RobotState.from_json(text)
        except c.ContractError as exc:
            log.warning("ignored robot state: %s", exc)
            return
        self._heard()
        if state.stamp_s > self._result_stamp:
            self._state = state

    def _on_result(self, text: str) -> None:
        try:
            result = c.SkillResult.from_json(text)
        except c.ContractError as exc:
            log.warning("ignored a skill result: %s", exc)
            return
        self._heard()
        if result.state is not None:
            self._state = result.state
            self._result_stamp = result.state.stamp_s
        fut = self._pending.pop(result.goal_id, None)
        if fut is not None and not fut.done():
            fut.set_result(result)

    @property
    def connected(self) -> bool:
        return self._state is not None and self._goal_pub.get_subscription_count() > 0

    async def wait_connected(self, timeout_s: float) -> bool:
        """Wait (wall clock) until the robot node's state arrived and it listens to goals."""
        deadline = self._wall.now() + timeout_s
        while not self.connected:
            if self._wall.now() >= deadline:
                return False
            await self._wall.sleep(0.05)
        return True

    def _lose(self, reason: str) -> None:
        if self.lost.is_set():
            return
        self.lost_reason = reason
        log.error("%s", reason)
        self.lost.set()
        for fut in self._pending.values():
            if not fut.done():
                fut.set_exception(RobotLinkLostError(reason))
        self._pending.clear()

    async def watch(self, stop: asyncio.Event) -> None:
        """The watchdog (a plain task on the wall clock): loses the link when the node goes silent."""
        while not stop.is_set() and not self.lost.is_set():
            if self._last_heard_s is not None:
                silent_s = self._wall.now() - self._last_heard_s
                if silent_s > self.link_timeout_s:
                    busy = [g.skill for g in self.goals_sent if g.goal_id in self._pending]
                    during = f" during {busy[0]}" if busy else ""
                    self._lose(f"the robot node went silent{during}: no state for {silent_s:.1f} s "
                               f"(link timeout {self.link_timeout_s:.1f} s); stopped, no further motion requested")
            await self._wall.sleep(0.1)

    # -- state ----------------------------------------------------------------------------------

    def _require_state(self) -> c.RobotState:
        if self._state is None:
            raise RobotLinkLostError("no state from the robot node yet")
        return self._state

    def gripper_is_open(self) -> bool:
        return self._require_state().gripper_open

    def is_holding(self) -> bool:
        return self._require_state().holding

    def occludes_camera(self) -> bool:
        return self._state is not None and self._state.occludes_camera

    # -- skills ---------------------------------------------------------------------------------

    async def _run(self, skill: str, pose: Pose | None = None, hint: Pose | None = None) -> None:
        from std_msgs.msg import String

        if self.lost.is_set():
            raise RobotLinkLostError(self.lost_reason or "the robot node is gone")
        goal = c.SkillGoal(f"{self._session}-{next(self._ids)}", skill, pose, hint)
        fut: asyncio.Future[c.SkillResult] = asyncio.get_running_loop().create_future()
        self._pending[goal.goal_id] = fut
        self.goals_sent.append(goal)
        sent_s = self._wall.now()
        self._goal_pub.publish(String(data=goal.to_json()))
        log.info("goal %s sent: %s", goal.goal_id, skill)
        try:
            result = await fut
        except asyncio.CancelledError:
            self._pending.pop(goal.goal_id, None)
            if not self.lost.is_set():
                self._cancel_pub.publish(String(data=c.cancel_json(goal.goal_id)))
            raise
        self.round_trips.append((goal.goal_id, skill, self._wall.now() - sent_s, result.wall_s))
        if result.status == c.SUCCEEDED:
            return
        reason = result.reason or f"{skill} {result.status}"
        raise _ERRORS.get(result.error or "", SkillError)(reason)

    async def open_gripper(self) -> None:
        await self._run("open_gripper")

    async def close_gripper(self) -> None:
        await self._run("close_gripper")

    async def pick(self, grasp_in_base: Pose, release_hint: Pose | None = None) -> None:
        await self._run("pick", grasp_in_base, release_hint)

    async def place(self, place_in_base: Pose) -> None:
        await self._run("place", place_in_base)

    async def drop(self, release_in_base: Pose) -> None:
        await self._run("drop", release_in_base)


__all__ = ["RobotLinkLostError", "RosRobot"]
