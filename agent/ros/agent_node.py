"""The agent node (``clarify-bt ros agent``): the learned tree, acting on a robot node over ROS 2.

Why so little here: the node builds a :class:`agent.runtime.World` out of topics — a
:class:`~agent.ros.robot.RosRobot`, a :class:`~agent.ros.camera.RosPerception` with the same
detector as the simulator's run, a Clock and the person's channel — and calls
:func:`agent.runtime.run_tree`, the runtime every other world uses. What it adds:

* **the Clock**: once the robot node is found, its signed clock (``/clarify/robot/clock``, the
  copy of ``/clock`` an agent can trust) heard within ``clock_probe_s`` means simulated time
  (:class:`ros.clock.FollowedClock`, from the bound robot only; a jump ends the run); otherwise
  the wall clock;
* **trust**: every JSON payload is signed with the installation's key (:mod:`ros.auth`); what is
  dropped, and why, is counted in :attr:`AgentRun.dropped` (``--stats``) and logged at the end;
* **safety**: the robot link's watchdog (wall clock) ends the run when the robot node goes silent,
  hangs or keeps failing — cancelled at once, no further goal sent, the reason in the error (exit 1);
* **a stop**: ``stop`` (the CLI sets it on SIGINT/SIGTERM) cancels the run and its skill the same way;
* **freshness**: questions go through :class:`~agent.ros.channel.FreshSceneChannel`;
* **what it shows**: the tree's status after each tick (JSON on ``/clarify/tree/status``) and the
  named frames (``banana``, ``banana_1``, …) as a ``visualization_msgs/MarkerArray`` and as a
  ``geometry_msgs/PoseArray`` with the names, in the same order, on ``/clarify/frames/names``:
  latched and sent when the naming changes, so a display that joins late (or whose discovery was
  slow) still gets the namings before its first tick (the last ``NAMINGS_KEPT``).
"""

from __future__ import annotations

import asyncio
import json
import logging
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from agent.disambiguation.channel import Transcript, UserChannel
from agent.ros.camera import CameraStats, RosCamera, RosPerception
from agent.report import RunReport, failed_before_running, report_from_outcome, report_in_scene
from agent.ros.channel import FreshSceneChannel, RosChannel
from agent.ros.robot import RosRobot
from agent.runtime import RunOutcome, RuntimeSettings, World, run_tree
from agent.users import UserSettings, channel_factory
from agent.users.oracle import is_intended_in
from bt.tree_spec import NodeSpec
from core.clock import Clock, RealtimeClock
from core.errors import TaskFailedError
from core.workspace import DEFAULT_USER_POSITION_M, TABLE_CENTRE_M
from ros import contract as c
from ros.auth import Authenticator
from ros.bridge import RosBridge
from ros.clock import ClockJumpError, FollowedClock
from vision.detectors import Detector, SegmentationDetector
from vision.registry import FrameRegistry

if TYPE_CHECKING:
    from sim.scene import Scene

log = logging.getLogger(__name__)


class RobotNodeNotFoundError(TaskFailedError):
    """No robot node answered within the connect timeout."""


@dataclass(frozen=True)
class AgentNodeSettings:
    """How the agent node connects and guards its run; built by the CLI. Wall-clock seconds
    unless the name says otherwise."""

    runtime: RuntimeSettings = RuntimeSettings()
    user_position_m: tuple[float, float] = DEFAULT_USER_POSITION_M
    table_centre_m: tuple[float, float] = TABLE_CENTRE_M
    connect_timeout_s: float = 60.0
    link_timeout_s: float = 5.0
    #: the robot's clock standing still this long while it beats ends the run
    stall_timeout_s: float = 30.0
    #: a skill without a result after this long ends the run (the goal is cancelled)
    skill_timeout_s: float = 120.0
    #: skills failed in a row without a pick, place or drop succeeding, before the run ends
    max_failures: int = 5
    clock_probe_s: float = 1.0
    #: the run's clock: the longest wait for a new camera frame, and the oldest frame a question may be about
    camera_wait_s: float = 2.0
    camera_max_age_s: float = 2.0
    #: the run's clock: a camera silent this long ends the run, asked about or not
    camera_silent_s: float = 10.0
    expect_segmentation: bool = True
    node_name: str = "clarify_agent"


#: Builds the person's channel once the node is up: (bridge, clock, registry) -> channel.
ChannelMaker = Callable[[RosBridge, Clock, FrameRegistry], UserChannel]


def person_channel_maker(user: str, settings: UserSettings, scene: Scene | None = None) -> ChannelMaker:
    """The channel of ``--user``: ``ros`` the dialogue topics (a voice node answers), else a channel of
    :mod:`agent.users` (``sim``: a simulated person who means the objects ``scene`` marks ``intended``,
    where the file places them)."""
    if user == "ros":
        return lambda bridge, clock, registry: RosChannel(bridge, clock)
    factory = channel_factory(settings)

    def make(bridge: RosBridge, clock: Clock, registry: FrameRegistry) -> UserChannel:
        if scene is None:
            return factory(lambda name: False, clock)
        positions_m = scene.placed_positions_m()
        return factory(lambda name: is_intended_in(scene, registry, positions_m, name), clock)

    return make


@dataclass
class AgentRun:
    """The run as the agent saw it, with what the closing note measures."""

    outcome: RunOutcome | None
    error: str | None
    wall_s: float
    clock: str  # "ros" (the robot's clock followed) or "wall"
    camera: CameraStats = field(default_factory=CameraStats)
    #: (goal id, skill, wall seconds goal -> result, wall seconds the skill took on the robot node)
    round_trips: list[tuple[str, str, float, float]] = field(default_factory=list)
    goals_sent: int = 0
    goals_after_link_lost: int = 0
    transcript: list[tuple[float, str, str]] = field(default_factory=list)
    #: messages dropped, by reason (ros.auth.DROP_REASONS)
    dropped: dict[str, int] = field(default_factory=dict)
    #: stopped by ``interrupt`` (a signal: the CLI exits 130), after the skill under way was cancelled
    interrupted: bool = False

    def report(self, scene: Scene | None = None) -> RunReport:
        """The run report; with the scene file, which of its objects were picked and placed in (judged
        from where the file places them: no ground truth crosses ROS)."""
        if self.outcome is None:
            return failed_before_running(self.error, self.wall_s, self.transcript)
        if scene is None:
            return report_from_outcome(self.outcome, self.wall_s)
        return report_in_scene(self.outcome, self.wall_s, scene, scene.placed_positions_m())

    def stats(self) -> dict[str, Any]:
        """The link's measurements (``--stats``): the clock, the camera's rate and size, each skill's round
        trip and the part of it the robot node spent, the goals sent, and the messages dropped."""
        camera = self.camera
        trips = [{"goal_id": g, "skill": s, "round_trip_s": round(rt, 4), "robot_wall_s": round(d, 4),
                  "overhead_s": round(rt - d, 4)} for g, s, rt, d in self.round_trips]
        return {
            "clock": self.clock, "wall_s": round(self.wall_s, 3),
            "camera": {"frames": camera.frames, "bytes": camera.bytes, "rate_hz": round(camera.rate_hz(), 3),
                       "bytes_per_frame": camera.bytes // max(1, camera.frames)},
            "skills": trips, "goals_sent": self.goals_sent, "goals_after_link_lost": self.goals_after_link_lost,
            "dropped": self.dropped,
        }


#: How many namings ``/clarify/frames/names`` keeps for a subscriber that joins late.
NAMINGS_KEPT = 20


class _Display:
    """Publishes the tree status and the named frames after every tick (the names when they change)."""

    def __init__(self, bridge: RosBridge, registry: FrameRegistry, clock: Clock) -> None:
        from geometry_msgs.msg import PoseArray
        from std_msgs.msg import String
        from visualization_msgs.msg import MarkerArray

        self.registry = registry
        self.clock = clock
        self._status = bridge.publisher(String, c.TREE_STATUS)
        self._markers = bridge.publisher(MarkerArray, c.FRAME_MARKERS)
        self._poses = bridge.publisher(PoseArray, c.FRAME_POSES)
        self._names = bridge.publisher(String, c.FRAME_NAMES, "latched", depth=NAMINGS_KEPT)
        self._last_names: list[str] | None = None

    def __call__(self, ticks: int, nodes: dict[str, Any]) -> None:
        from geometry_msgs.msg import PoseArray
        from std_msgs.msg import String
        from visualization_msgs.msg import Marker, MarkerArray

        from ros.messages import pose_msg, to_time

        now = self.clock.now()
        self._status.publish(String(data=json.dumps({
            "tick": ticks, "t_s": round(now, 3),
            "nodes": [{"path": path, "name": node.name, "status": node.status.name} for path, node in nodes.items()],
        })))
        stamp = to_time(now)
        named = [(self.registry.name_of(o), o) for o in self.registry.objects()]
        markers = MarkerArray()
        clear = Marker(action=Marker.DELETEALL)
        clear.header.frame_id = c.BASE_FRAME
        markers.markers.append(clear)
        poses = PoseArray()
        poses.header.frame_id, poses.header.stamp = c.BASE_FRAME, stamp
        for k, (name, obj) in enumerate(named):
            for kind, offset in ((Marker.SPHERE, 0.0), (Marker.TEXT_VIEW_FACING, 0.08)):
                m = Marker(ns=name, id=2 * k + (kind == Marker.TEXT_VIEW_FACING), type=kind, action=Marker.ADD)
                m.header.frame_id, m.header.stamp = c.BASE_FRAME, stamp
                m.pose = pose_msg(obj.pose_in_base)
                m.pose.position.z += offset
                m.scale.x = m.scale.y = m.scale.z = 0.04
                m.color.r, m.color.g, m.color.b, m.color.a = (1.0, 0.8, 0.1, 0.8) if name == obj.category else (0.3, 0.6, 1.0, 0.8)
                if kind == Marker.TEXT_VIEW_FACING:
                    m.text = name
                markers.markers.append(m)
            poses.poses.append(pose_msg(obj.pose_in_base))
        self._markers.publish(markers)
        self._poses.publish(poses)
        names = [name for name, _ in named]
        if names != self._last_names:
            self._names.publish(String(data=json.dumps(names)))
            self._last_names = names


def _retrieve(task: asyncio.Task[Any]) -> None:
    """Read a finished task's exception, so none is reported as "never retrieved" at exit."""
    if not task.cancelled():
        task.exception()


async def _camera_silence(camera: RosCamera, wall: Clock, limit_s: float, poll_s: float = 0.25) -> str:
    """Returns, with the reason, once the camera has sent nothing for ``limit_s`` of the run's clock.

    Why: a silent camera is otherwise only "no new observation"; a tree that asks nothing more (or
    waits for a scene to be confirmed) would wait for frames until the run's time ran out.
    """
    while camera.frame_age_s() <= limit_s:
        await wall.sleep(poll_s)
    age = camera.frame_age_s()
    silent = "has sent no frame" if age == float("inf") else f"has sent nothing for {age:.1f} s (more than {limit_s:.1f} s)"
    return f"the camera {silent}: stopped, no question or motion about a scene the robot cannot see"


async def run_agent(tree: NodeSpec, settings: AgentNodeSettings, make_channel: ChannelMaker, key: bytes,
                    detector: Detector | None = None, interrupt: asyncio.Event | None = None) -> AgentRun:
    """Connect to the robot node, run the tree to its end, and say what happened.

    ``interrupt`` set (a signal) stops the run as a lost link does; the run says it was interrupted.
    """
    wall = RealtimeClock()
    wall_start = time.perf_counter()
    loop = asyncio.get_running_loop()
    auth = Authenticator(key, settings.node_name)
    bridge = RosBridge(settings.node_name, loop, auth)
    channel: UserChannel | None = None
    stop = asyncio.Event()
    interrupt = interrupt or asyncio.Event()
    try:
        followed = FollowedClock()
        robot = RosRobot(bridge, wall, settings.link_timeout_s, stall_timeout_s=settings.stall_timeout_s,
                         skill_timeout_s=settings.skill_timeout_s, max_failures=settings.max_failures)

        def on_clock(text: str, sender: str) -> None:
            if robot.robot_sender is None or not robot.is_robot(sender, c.ROBOT_CLOCK):
                return  # before the robot is bound, no time is followed
            try:
                followed.advance_to(c.RobotClock.from_json(text).stamp_s)
            except c.ContractError as exc:
                auth.drop("malformed", c.ROBOT_CLOCK, str(exc))
            except ClockJumpError as exc:
                robot.halt(f"{exc}: stopped, no further motion requested")

        bridge.subscribe_signed(c.ROBOT_CLOCK, on_clock)
        # Subscribed before the run starts: the camera's topics are discovered while we connect.
        camera = RosCamera(bridge, followed, wall, settings.camera_wait_s, settings.expect_segmentation)
        connecting = loop.create_task(robot.wait_connected(settings.connect_timeout_s), name="connect")
        interrupting = loop.create_task(interrupt.wait(), name="interrupt")
        await asyncio.wait({connecting, interrupting}, return_when=asyncio.FIRST_COMPLETED)
        if interrupt.is_set():
            connecting.cancel()
            interrupting.cancel()
            return AgentRun(None, "interrupted while connecting", time.perf_counter() - wall_start, "wall",
                            dropped=auth.drop_counts(), interrupted=True)
        interrupting.cancel()
        if not connecting.result():
            forged = auth.drops["forged"]
            hint = (f"; {forged} message(s) signed with another key were heard: do the nodes share one key file?"
                    if forged else "")
            raise RobotNodeNotFoundError(
                f"no robot node within {settings.connect_timeout_s:.0f} s (is 'clarify-bt ros sim' running with the "
                f"same ROS_DOMAIN_ID and ROS_AUTOMATIC_DISCOVERY_RANGE?){hint}")
        probe_end = wall.now() + settings.clock_probe_s
        while not followed.started and wall.now() < probe_end and not interrupt.is_set():
            await wall.sleep(0.02)
        clock: Clock = followed if followed.started else RealtimeClock()
        if clock is not followed:
            camera.clock = clock
            camera.latest_received_s = None if camera.latest is None else clock.now()
        log.info("robot node found; the run's clock is %s",
                 "the robot's (/clarify/robot/clock)" if followed.started else "the wall clock")
        first_frame_end = wall.now() + settings.connect_timeout_s
        while (camera.latest is None and wall.now() < first_frame_end and not robot.lost.is_set()
               and not interrupt.is_set()):
            await wall.sleep(0.05)  # the first look needs frames; a camera that never comes fails it
        registry = FrameRegistry()
        transcript = Transcript()
        channel = FreshSceneChannel(make_channel(bridge, clock, registry), camera.frame_age_s,
                                    settings.camera_max_age_s, camera.capture)
        world = World(robot=robot, perception=RosPerception(camera, detector or SegmentationDetector()), clock=clock,
                      channel=channel, user_position_m=settings.user_position_m,
                      table_centre_m=settings.table_centre_m)
        watchdog = loop.create_task(robot.watch(stop), name="robot-watchdog")
        lost = loop.create_task(robot.lost.wait(), name="robot-lost")
        blind = loop.create_task(_camera_silence(camera, wall, settings.camera_silent_s), name="camera-silence")
        running = loop.create_task(run_tree(tree, world, settings.runtime, registry=registry, transcript=transcript,
                                            on_tick=_Display(bridge, registry, clock)), name="run")
        interrupted = loop.create_task(interrupt.wait(), name="interrupt")
        for task in (watchdog, lost, blind, running, interrupted):
            task.add_done_callback(_retrieve)
        await asyncio.wait({running, lost, blind, interrupted}, return_when=asyncio.FIRST_COMPLETED)
        outcome: RunOutcome | None = None
        error: str | None
        goals_at_loss = len(robot.goals_sent)
        if running.done():
            outcome = running.result()
            error = outcome.error
        else:
            running.cancel()  # cancels the tick task, which interrupts the tree (and cancels its skill)
            await asyncio.wait({running}, timeout=5.0)
            error = blind.result() if blind.done() and not robot.lost.is_set() else robot.lost_reason
        stop.set()
        for task in (lost, blind, interrupted):
            task.cancel()
        await asyncio.gather(watchdog, lost, blind, interrupted, return_exceptions=True)
        stopped = interrupt.is_set() and outcome is None
        if stopped:
            await asyncio.sleep(0.2)  # the cancel goes out before the node closes
            error = "interrupted: the skill under way was cancelled"
        dropped = auth.drop_counts()
        if any(dropped.values()):
            log.warning("dropped messages: %s", ", ".join(f"{n} {why}" for why, n in dropped.items() if n))
        return AgentRun(outcome, error, time.perf_counter() - wall_start, "ros" if followed.started else "wall",
                        camera.stats, list(robot.round_trips), len(robot.goals_sent),
                        len(robot.goals_sent) - goals_at_loss if robot.lost.is_set() else 0,
                        list(transcript.lines), dropped, stopped)
    finally:
        stop.set()
        if channel is not None:
            await channel.close()
        bridge.close()
