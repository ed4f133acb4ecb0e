"""RosRobot: the :class:`core.robot.Robot` protocol over the skill topics of docs/ros2.md.

Why a watchdog on the wall clock: in simulated time the robot node also *is* the clock, so when it
dies time stops and no clock timeout would ever fire. The robot node publishes its state at a
steady wall-clock rate; after ``link_timeout_s`` of wall time without it, the link is lost: every
pending skill fails with :class:`RobotLinkLostError`, no further goal is sent (a skill called
later fails at once, without publishing), and :attr:`lost` is set so the agent stops the run.

State queries read the newest state heard; a result carries the state right after its skill, and
heartbeats older than that are ignored, so a tick never sees the gripper as it was before a skill.

Whom it listens to: every payload is signed (:mod:`ros.auth`), and the first authentic state binds
the robot — from then on states, results and the robot's clock count only from that sender, and a
result only for a goal this robot sent and has not yet heard the end of; anything else is dropped
and counted as ``foreign``. Every wait has a bound, on the wall clock, and each ends the run
(:attr:`lost`, exit 1, the reason in one line):

* no state for ``link_timeout_s`` (the node died, or hangs);
* states, but the robot's clock in them stood still for ``stall_timeout_s`` (its physics hangs);
* a goal without a result for ``skill_timeout_s`` (the goal is cancelled first);
* ``max_failures`` skills failed in a row without a pick, place or drop succeeding in between
  (a tree retrying a skill that cannot succeed would otherwise retry for ever);
* the robot's clock jumped or ran backwards (:meth:`halt`, called by the agent node).
"""

from __future__ import annotations

import asyncio
import itertools
import logging
import uuid

from core.clock import Clock
from core.pose import Pose
from core.robot import SkillError
from ros import contract as c
from ros.bridge import RosBridge

log = logging.getLogger(__name__)


class RobotLinkLostError(SkillError):
    """The robot node stopped answering, or the run was halted on its account (see the module docstring)."""


#: The skills whose success counts as progress (the gripper alone moves nothing).
PROGRESS_SKILLS = ("pick", "place", "drop")


class RosRobot:
    """A robot node reached over ROS 2 (goals, results, cancels, state)."""

    def __init__(self, bridge: RosBridge, wall: Clock, link_timeout_s: float = 5.0, *,
                 stall_timeout_s: float = 30.0, skill_timeout_s: float = 120.0, max_failures: int = 5) -> None:
        for name, value in (("link_timeout_s", link_timeout_s), ("stall_timeout_s", stall_timeout_s),
                            ("skill_timeout_s", skill_timeout_s), ("max_failures", max_failures)):
            if not value > 0:
                raise ValueError(f"{name} must be positive, got {value}")
        self._bridge = bridge
        self._wall = wall
        self.link_timeout_s = link_timeout_s
        self.stall_timeout_s = stall_timeout_s
        self.skill_timeout_s = skill_timeout_s
        self.max_failures = max_failures
        self._goal_pub = bridge.signed_publisher(c.SKILL_GOAL, "latched")
        self._cancel_pub = bridge.signed_publisher(c.SKILL_CANCEL, "latched")
        bridge.subscribe_signed(c.ROBOT_STATE, self._on_state)
        bridge.subscribe_signed(c.SKILL_RESULT, self._on_result, "latched")
        #: The robot node's sender id, bound by its first authentic state.
        self.robot_sender: str | None = None
        self._state: c.RobotState | None = None
        self._newest_stamp_s = float("-inf")
        self._stamp_moved_s: float | None = None  # wall time the robot's clock last moved
        self._failures = 0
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

    def _heard(self, stamp_s: float) -> None:
        now = self._wall.now()
        self._last_heard_s = now
        if stamp_s > self._newest_stamp_s:
            self._newest_stamp_s = stamp_s
            self._stamp_moved_s = now

    def is_robot(self, sender: str, topic: str) -> bool:
        """Whether ``sender`` is the robot this agent connected to (else the message is counted foreign)."""
        if sender == self.robot_sender:
            return True
        self._bridge.auth.drop("foreign", topic, f"from {sender}, not the robot {self.robot_sender}")
        return False

    def _on_state(self, text: str, sender: str) -> None:
        if self.robot_sender is None:
            self.robot_sender = sender
            log.info("bound to the robot node %s", sender)
        if not self.is_robot(sender, c.ROBOT_STATE):
            return
        try:
            state = c.RobotState.from_json(text)
        except c.ContractError as exc:
            self._bridge.auth.drop("malformed", c.ROBOT_STATE, str(exc))
            return
        self._heard(state.stamp_s)
        if state.stamp_s > self._result_stamp:
            self._state = state

    def _on_result(self, text: str, sender: str) -> None:
        if not self.is_robot(sender, c.SKILL_RESULT):
            return
        try:
            result = c.SkillResult.from_json(text)
        except c.ContractError as exc:
            self._bridge.auth.drop("malformed", c.SKILL_RESULT, str(exc))
            return
        fut = self._pending.pop(result.goal_id, None)
        if fut is None or fut.done():
            self._bridge.auth.drop("foreign", c.SKILL_RESULT, f"a result for {result.goal_id}, no goal of ours waiting")
            return
        if result.state is not None:
            self._heard(result.state.stamp_s)
            self._state = result.state
            self._result_stamp = result.state.stamp_s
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

    def halt(self, reason: str) -> None:
        """End the run on the robot's account: pending skills fail, no goal is sent again."""
        self._lose(reason)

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
            now = self._wall.now()
            busy = [g.skill for g in self.goals_sent if g.goal_id in self._pending]
            during = f" during {busy[0]}" if busy else ""
            if self._last_heard_s is not None and now - self._last_heard_s > self.link_timeout_s:
                self._lose(f"the robot node went silent{during}: no state for {now - self._last_heard_s:.1f} s "
                           f"(link timeout {self.link_timeout_s:.1f} s); stopped, no further motion requested")
            elif self._stamp_moved_s is not None and now - self._stamp_moved_s > self.stall_timeout_s:
                self._lose(f"the robot node's clock stood still{during} for {now - self._stamp_moved_s:.1f} s "
                           f"(at most {self.stall_timeout_s:.0f} s); stopped, no further motion requested")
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
        if self.lost.is_set():
            raise RobotLinkLostError(self.lost_reason or "the robot node is gone")
        goal = c.SkillGoal(f"{self._session}-{next(self._ids)}", skill, pose, hint)
        fut: asyncio.Future[c.SkillResult] = asyncio.get_running_loop().create_future()
        self._pending[goal.goal_id] = fut
        self.goals_sent.append(goal)
        sent_s = self._wall.now()
        self._goal_pub.publish(goal.to_json())
        log.info("goal %s sent: %s", goal.goal_id, skill)
        try:
            result = await self._wall.wait_for(fut, self.skill_timeout_s)
        except asyncio.CancelledError:
            self._cancel(goal.goal_id)
            raise
        except TimeoutError:
            self._cancel(goal.goal_id)
            self._lose(f"the robot node did not finish {skill} within {self.skill_timeout_s:.0f} s; "
                       "cancelled, no further motion requested")
            raise RobotLinkLostError(self.lost_reason or "the robot node is gone") from None
        self.round_trips.append((goal.goal_id, skill, self._wall.now() - sent_s, result.wall_s))
        if result.status == c.SUCCEEDED:
            if skill in PROGRESS_SKILLS:
                self._failures = 0
            return
        reason = result.reason or f"{skill} {result.status}"
        self._failures += 1
        if self._failures >= self.max_failures:
            self._lose(f"{self._failures} skills failed in a row without progress (last: {skill}: {reason}); "
                       "stopped, no further motion requested")
        raise c.skill_error(result.error, reason)

    def _cancel(self, goal_id: str) -> None:
        self._pending.pop(goal_id, None)
        if not self.lost.is_set():
            self._cancel_pub.publish(c.cancel_json(goal_id))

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
