"""The simulated YuMi as a ROS 2 node (``clarify-bt ros sim``): camera, joints, clock and skills.

Why: with this node the agent acts on the simulator through the same topics it would use on a real
YuMi (docs/ros2.md): whatever replaces this node — a robot driver, a camera driver — needs to offer
the same topics and nothing else. It opens the simulated robot as ``run`` and ``demo`` do
(:class:`sim.rig.SimRig`: the world, its physics task, the robot and the camera) and adds, on its
own Clock:

* ``/clock`` after every physics chunk when it runs in simulated time (SimClock: as fast as the
  CPU allows; the agent's clock follows it) — none with ``--realtime``;
* the RGB-D camera at ``camera_hz`` of that time: colour, depth, CameraInfo, its pose, and the
  simulator's instance segmentation with its labels (the sim detector reads them);
* ``/joint_states`` and the robot state (gripper, holding, occluding, busy) at ``state_hz`` of the
  *wall* clock: a heartbeat, so an agent can tell a slow simulator from a dead one;
* skill goals (open/close gripper, pick, place, drop) as tasks, one at a time, with a result, an
  error kind and reason, and cancel.

Every JSON payload it sends is signed and every one it obeys must be (:mod:`ros.auth`: goals and
cancels from a node holding the key, nobody else); ``/clock`` goes out signed as well, on
``/clarify/robot/clock``. A goal id heard before is refused without a result (a result under it
would answer the goal that first used it), and a malformed goal is one log line, with a
``rejected``/``invalid`` result when its id can be read.

On exit it returns every object's start and end position (scene order) for the report.
"""

from __future__ import annotations

import asyncio
import json
import logging
from dataclasses import dataclass
from typing import Any

import numpy as np

from core.clock import Clock, RealtimeClock, SimClock
from core.robot import SkillError
from ros import contract as c
from ros.auth import Authenticator
from ros.bridge import RosBridge
from sim.camera import SimCamera
from sim.rig import RigSettings, SimRig
from sim.robot import SimRobot
from sim.scene import Scene
from sim.world import SimWorld

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class SimNodeSettings:
    """How the sim node runs; built by the CLI."""

    realtime: bool = False
    camera_size: tuple[int, int] = (320, 240)
    camera_hz: float = 2.0  # of the node's clock
    state_hz: float = 10.0  # of the wall clock (heartbeat)
    robot_model: str = "yumi"
    seed: int = 0
    slip_probability: float = 0.0
    #: Fault injection: publish only this many camera frames once a subscriber is there (None: all).
    camera_frames: int | None = None
    node_name: str = "clarify_sim"


@dataclass
class SimNodeResult:
    """Ground truth at the start and the end, by scene index (metres, base frame)."""

    start: dict[int, np.ndarray]
    end: dict[int, np.ndarray]
    sim_time_s: float
    goals: int


def _readable_goal_id(text: str) -> str | None:
    """The goal id of a malformed goal, when it is one usable id (so the sender hears why)."""
    try:
        data = json.loads(text)
    except (ValueError, RecursionError):
        return None
    goal_id = data.get("goal_id") if isinstance(data, dict) else None
    return goal_id if isinstance(goal_id, str) and 0 < len(goal_id) <= c.MAX_ID_CHARS else None


class SimNode:
    """One simulated scene published and driven over ROS 2; :meth:`run` until ``stop`` is set."""

    def __init__(self, scene: Scene, settings: SimNodeSettings, key: bytes) -> None:
        if settings.camera_hz <= 0 or settings.state_hz <= 0:
            raise ValueError("camera_hz and state_hz must be positive")
        self.scene = scene
        self.settings = settings
        self.clock: Clock = RealtimeClock() if settings.realtime else SimClock()
        self.wall = RealtimeClock()
        self.world: SimWorld | None = None
        self.robot: SimRobot | None = None
        self._bridge: RosBridge | None = None
        self._pub: dict[str, Any] = {}
        self._goal: tuple[str, asyncio.Task[None]] | None = None
        self._goals = 0
        self._seen_goals: set[str] = set()
        self._auth = Authenticator(key, settings.node_name)
        self._frames_sent = 0
        self._joint_names: list[str] = []
        #: Set once the world is open and every topic is advertised.
        self.ready = asyncio.Event()

    # -- ground truth --------------------------------------------------------------------------

    async def _positions(self) -> dict[int, np.ndarray]:
        assert self.world is not None
        poses = await self.world.physics.call(self.world.object_poses)
        return {i: poses[o.id].position.copy() for i, o in enumerate(self.scene.objects)}

    # -- publishing ----------------------------------------------------------------------------

    def _open_topics(self) -> None:
        from geometry_msgs.msg import PoseStamped
        from rosgraph_msgs.msg import Clock as ClockMsg
        from sensor_msgs.msg import CameraInfo, Image, JointState
        b = self._bridge
        assert b is not None
        self._pub = {
            c.CLOCK: b.publisher(ClockMsg, c.CLOCK, "clock"),
            c.JOINT_STATES: b.publisher(JointState, c.JOINT_STATES),
            c.COLOR_IMAGE: b.publisher(Image, c.COLOR_IMAGE, depth=2),
            c.DEPTH_IMAGE: b.publisher(Image, c.DEPTH_IMAGE, depth=2),
            c.SEGMENTATION_IMAGE: b.publisher(Image, c.SEGMENTATION_IMAGE, depth=2),
            c.CAMERA_INFO: b.publisher(CameraInfo, c.CAMERA_INFO, depth=2),
            c.CAMERA_POSE: b.publisher(PoseStamped, c.CAMERA_POSE, depth=2),
        }
        self._signed = {topic: b.signed_publisher(topic, qos) for topic, qos in (
            (c.ROBOT_STATE, "reliable"), (c.SKILL_RESULT, "latched"), (c.SEGMENTATION_LABELS, "reliable"),
            (c.ROBOT_CLOCK, "reliable"))}
        b.subscribe_signed(c.SKILL_GOAL, lambda text, sender: self._on_goal(text), "latched")
        b.subscribe_signed(c.SKILL_CANCEL, lambda text, sender: self._on_cancel(text), "latched")

    def _string(self, topic: str, text: str) -> None:
        self._signed[topic].publish(text)

    def state(self) -> c.RobotState:
        assert self.robot is not None
        return c.RobotState(round(self.clock.now(), 4), self.robot.gripper_is_open(), self.robot.is_holding(),
                            self.robot.occludes_camera(), self._goal[0] if self._goal else None)

    async def _clock_loop(self, stop: asyncio.Event) -> None:
        """/clock every physics chunk of simulated time (a participant of the SimClock)."""
        from rosgraph_msgs.msg import Clock as ClockMsg

        from ros.messages import to_time

        while not stop.is_set():
            now = self.clock.now()
            self._pub[c.CLOCK].publish(ClockMsg(clock=to_time(now)))
            self._string(c.ROBOT_CLOCK, c.RobotClock(round(now, 6)).to_json())
            await self.clock.sleep(1.0 / 60.0)

    async def _camera_loop(self, camera: SimCamera, stop: asyncio.Event) -> None:
        from ros.messages import camera_info_msg, image_msg, pose_stamped

        period = 1.0 / self.settings.camera_hz
        limit = self.settings.camera_frames
        while not stop.is_set():
            subscribed = self._pub[c.COLOR_IMAGE].get_subscription_count() > 0
            if limit is None or self._frames_sent < limit or not subscribed:
                frame = await camera.capture()
                t = frame.stamp_s
                self._pub[c.COLOR_IMAGE].publish(image_msg(frame.rgb, "rgb8", t))
                self._pub[c.DEPTH_IMAGE].publish(image_msg(frame.depth_m, "32FC1", t))
                self._pub[c.SEGMENTATION_IMAGE].publish(image_msg(frame.segmentation, "32SC1", t))
                self._string(c.SEGMENTATION_LABELS, c.SegmentationLabels(t, dict(frame.labels)).to_json())
                self._pub[c.CAMERA_INFO].publish(camera_info_msg(frame.intrinsics, t))
                self._pub[c.CAMERA_POSE].publish(pose_stamped(frame.camera_in_base, t))
                if subscribed:
                    self._frames_sent += 1
                    if limit is not None and self._frames_sent == limit:
                        log.warning("fault injection: the camera stops after %d frames", limit)
            await self.clock.sleep(period)

    def _read_joints(self) -> list[float]:
        assert self.world is not None and self.world.parts is not None
        values: list[float] = []
        for arm in self.world.parts.arms:
            values.extend(self.world.joint_positions(arm))
            values.extend(self.world.finger_positions(arm))
        return values

    def _joint_names_now(self) -> list[str]:
        assert self.world is not None and self.world.parts is not None
        pb, names = self.world.pb, []
        for arm in self.world.parts.arms.values():
            for j in (*arm.joints, *arm.fingers):
                names.append(pb.getJointInfo(self.world.robot, j, physicsClientId=self.world.client)[1].decode())
        return names

    async def _heartbeat(self, stop: asyncio.Event) -> None:
        """Robot state on the wall clock (not a SimClock participant): never waits on the physics
        worker, so a long planning call there does not look like a dead robot."""
        while not stop.is_set():
            self._string(c.ROBOT_STATE, self.state().to_json())
            await self.wall.sleep(1.0 / self.settings.state_hz)

    async def _joint_loop(self, stop: asyncio.Event) -> None:
        """Joint states at ``state_hz`` of the wall clock, read on the physics worker."""
        from sensor_msgs.msg import JointState

        from ros.messages import to_time

        assert self.world is not None
        self._joint_names = await self.world.physics.call(self._joint_names_now)
        while not stop.is_set():
            positions = await self.world.physics.call(self._read_joints)
            msg = JointState(name=list(self._joint_names), position=positions)
            msg.header.stamp = to_time(self.clock.now())
            self._pub[c.JOINT_STATES].publish(msg)
            await self.wall.sleep(1.0 / self.settings.state_hz)

    # -- skills --------------------------------------------------------------------------------

    def _result(self, goal_id: str, status: str, error: str | None = None, reason: str = "",
                duration_s: float = 0.0, wall_s: float = 0.0) -> None:
        result = c.SkillResult(goal_id, status, error, reason, self.state(), round(duration_s, 4), round(wall_s, 4))
        self._string(c.SKILL_RESULT, result.to_json())
        log.info("goal %s %s%s", goal_id, status, f": {reason}" if reason else "")

    def _on_goal(self, text: str) -> None:
        try:
            goal = c.SkillGoal.from_json(text)
        except c.ContractError as exc:
            self._auth.drop("malformed", c.SKILL_GOAL, str(exc))
            goal_id = _readable_goal_id(text)
            if goal_id is not None and goal_id not in self._seen_goals:
                self._seen_goals.add(goal_id)
                self._result(goal_id, c.REJECTED, "invalid", str(exc)[: c.MAX_REASON_CHARS])
            return
        if goal.goal_id in self._seen_goals:
            log.warning("refused goal %s: its id was used before (no result, so the first goal's stands)", goal.goal_id)
            return
        self._seen_goals.add(goal.goal_id)
        if self._goal is not None:
            self._result(goal.goal_id, c.REJECTED, "busy", f"goal {self._goal[0]} is still running")
            return
        self._goals += 1
        task = self.clock.create_task(self._execute(goal), name=f"skill-{goal.skill}")
        self._goal = (goal.goal_id, task)

    def _on_cancel(self, text: str) -> None:
        try:
            goal_id = c.cancelled_goal_id(text)
        except c.ContractError as exc:
            self._auth.drop("malformed", c.SKILL_CANCEL, str(exc))
            return
        if self._goal is not None and self._goal[0] == goal_id:
            self._goal[1].cancel()

    async def _close_gripper(self) -> None:
        """Close every empty gripper (a sim-only helper: the Robot protocol has no close)."""
        assert self.world is not None and self.robot is not None
        arms = [a for a, s in self.world.arms.items() if s.held is None and s.gripper_open]
        for arm in arms:
            await self.world.physics.call(self.world.hold_arm, arm, self.world.arms[arm].q, 0.0)
        if arms:
            await self.clock.sleep(self.robot.settings.gripper_time_s)
        for arm in arms:
            self.world.arms[arm].gripper_open = False

    async def _execute(self, goal: c.SkillGoal) -> None:
        assert self.robot is not None
        started, wall_started = self.clock.now(), self.wall.now()
        status, error, reason = c.SUCCEEDED, None, ""
        try:
            if goal.skill == "open_gripper":
                await self.robot.open_gripper()
            elif goal.skill == "close_gripper":
                await self._close_gripper()
            elif goal.skill == "pick":
                assert goal.pose is not None
                await self.robot.pick(goal.pose, goal.release_hint)
            elif goal.skill == "place":
                assert goal.pose is not None
                await self.robot.place(goal.pose)
            else:
                assert goal.pose is not None
                await self.robot.drop(goal.pose)
        except asyncio.CancelledError:
            status, reason = c.CANCELED, "canceled on request"
        except SkillError as exc:
            status, error, reason = c.ABORTED, c.error_kind(exc), str(exc)
        except Exception as exc:  # noqa: BLE001 - a goal's failure is its result, never the node's end
            log.error("skill %s crashed: %s: %s", goal.skill, exc.__class__.__name__, exc)
            status, error, reason = c.ABORTED, "skill", f"{exc.__class__.__name__}: {exc}"[: c.MAX_REASON_CHARS]
        finally:
            self._goal = None
        self._result(goal.goal_id, status, error, reason, self.clock.now() - started, self.wall.now() - wall_started)

    # -- the node ------------------------------------------------------------------------------

    async def run(self, stop: asyncio.Event) -> SimNodeResult:
        """Open the world, publish and serve until ``stop``; the start and end of every object."""
        s = self.settings
        rig = await SimRig.open(self.scene, self.clock, RigSettings(robot_model=s.robot_model, camera_size=s.camera_size,
                                                                    seed=s.seed, slip_probability=s.slip_probability))
        self.world, self.robot = rig.world, rig.robot
        try:
            start = await self._positions()
            camera = rig.camera
            self._bridge = RosBridge(s.node_name, asyncio.get_running_loop(), self._auth)
            self._open_topics()
            inner = asyncio.Event()
            tasks = [self.clock.create_task(rig.physics(inner), name="sim"),
                     self.clock.create_task(self._camera_loop(camera, inner), name="camera")]
            if not s.realtime:
                tasks.append(self.clock.create_task(self._clock_loop(inner), name="clock"))
            loop = asyncio.get_running_loop()
            wall_tasks = [loop.create_task(self._heartbeat(inner), name="heartbeat"),
                          loop.create_task(self._joint_loop(inner), name="joints")]
            self.ready.set()
            log.info("sim node up: %d objects, %s time", len(self.scene.objects), "wall" if s.realtime else "simulated")
            try:
                await stop.wait()
            finally:
                inner.set()
                if self._goal is not None:
                    self._goal[1].cancel()
                for task in (*tasks, *wall_tasks):
                    try:
                        await asyncio.wait_for(task, 10.0)
                    except (TimeoutError, asyncio.CancelledError):
                        task.cancel()
                    except Exception as exc:  # noqa: BLE001 - one line at the end, not a traceback
                        log.error("task %s failed: %s: %s", task.get_name(), exc.__class__.__name__, exc)
            end = await self._positions()
            return SimNodeResult(start, end, self.clock.now(), self._goals)
        finally:
            if self._bridge is not None:
                self._bridge.close()
            await rig.close()
