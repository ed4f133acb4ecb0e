"""One run of a learned tree in the simulated world: every part in one asyncio event loop.

Tasks (all participants of the injected Clock):

* ``physics``    steps PyBullet through the world's worker thread;
* ``perception`` renders the camera, detects, updates the frame registry (about 1 Hz), and stays
                 quiet while a manipulation runs (the registry is paused then);
* ``tick``       ticks the py_trees tree at ``tick_hz`` (0.4 Hz, the paper's) and decides when the
                 run is over;
* ``dialogue``   and the skills are started by behaviours as they need them.

With :class:`~core.clock.SimClock` a run of minutes of simulated time takes seconds; with
:class:`~core.clock.RealtimeClock` it paces to the wall clock (``--realtime``, ``--gui``).
"""

from __future__ import annotations

import asyncio
import logging
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from py_trees.common import Status

from agent.disambiguation.channel import Transcript, UserChannel
from core.clock import Clock, RealtimeClock, SimClock
from agent.disambiguation.dialogue import DialogueManager, SceneObject
from agent.disambiguation.questions import QuestionGenerator
from agent.report import ObjectEntry, QuestionEntry, RunReport
from agent.scenario import ScriptedPerson, parse_events
from bt.behaviours.context import ExecutionContext
from bt.builder import build_tree
from bt.tree_spec import NodeSpec
from sim.camera import SimCamera
from sim.physics import run_physics
from sim.robot import SimRobot
from sim.scene import TABLE_X_RANGE_M, TABLE_Y_RANGE_M, Scene
from sim.world import SimWorld
from vision.detectors import SegmentationDetector
from vision.noise import DetectionNoise
from vision.registry import FrameRegistry

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class RunSettings:
    """Everything a run needs besides the tree and the scene; built by the CLI."""

    tick_hz: float = 0.4
    realtime: bool = False
    gui: bool = False
    policy: str = "paper"
    perception_hz: float = 1.0
    camera_size: tuple[int, int] = (320, 240)
    robot_model: str = "yumi"
    listen_timeout_s: float = 8.0
    max_unclear: int = 2
    #: How often the dialogue assumes an answer is wrong (0 trusts every answer, as the paper did).
    answer_error_rate: float = 0.0
    #: Noise on the simulated detector (missed detections, jitter, wrong labels); None: clean.
    detection_noise: DetectionNoise | None = None
    #: Fault injection: the chance that a carried object slips out of the gripper on the way.
    slip_probability: float = 0.0
    max_sim_time_s: float = 900.0
    max_failed_ticks: int = 4  # ticks that fail for a reason other than ambiguity before giving up
    seed: int = 0


#: Builds the person's channel once the world exists; gets ``is_intended(instance_name) -> bool``.
ChannelFactory = Callable[[Callable[[str], bool], Clock], UserChannel]


@dataclass
class _RunState:
    ticks: int = 0
    outcome: str | None = None  # None while running; "success" or a failure reason
    failed_ticks: int = 0
    statuses: dict[str, str] = field(default_factory=dict)


class TaskRun:
    """Owns the world, the registry, the tree and the tasks of one run."""

    def __init__(self, tree: NodeSpec, scene: Scene, settings: RunSettings, channel_factory: ChannelFactory) -> None:
        self.tree_spec = tree
        self.scene = scene
        self.settings = settings
        self.channel_factory = channel_factory
        self.clock: Clock = RealtimeClock() if settings.realtime else SimClock()
        self.registry = FrameRegistry()
        self.detector = SegmentationDetector(noise=settings.detection_noise,
                                             rng=np.random.default_rng(settings.seed + 1))
        self.transcript = Transcript()
        self.state = _RunState()
        self.world: SimWorld | None = None
        self.robot: SimRobot | None = None
        self.camera: SimCamera | None = None
        self.dialogue: DialogueManager | None = None
        self.context: ExecutionContext | None = None
        self.node_index: dict[str, Any] = {}
        self.events = parse_events(scene.extra.get("events"), len(scene.objects), scene.source)

    # -- the sim user's oracle ---------------------------------------------------------------------

    def _scene_index_at(self, position: np.ndarray, category: str | None = None,
                        poses: dict[int, np.ndarray] | None = None) -> int | None:
        """The scene object (index) nearest to a base-frame position, from ground truth."""
        poses = poses if poses is not None else self._object_positions()
        best, best_d = None, float("inf")
        for i, obj in enumerate(self.scene.objects):
            if (category is not None and obj.category != category) or i not in poses:
                continue
            d = float(np.linalg.norm(poses[i][:2] - np.asarray(position)[:2]))
            if d < best_d:
                best, best_d = i, d
        return best

    def _object_positions(self) -> dict[int, np.ndarray]:
        """Ground-truth body positions by scene index (the report and the simulated user use them)."""
        assert self.world is not None
        poses = self.world.object_poses()
        return {i: poses[o.id].position.copy() for i, o in enumerate(self.scene.objects)}

    #: How far a registry instance may be from a scene object to stand for it (the sim user's oracle).
    SAME_OBJECT_RADIUS_M = 0.10

    def is_intended(self, instance_name: str) -> bool:
        """Does the registry instance ``instance_name`` stand for the scene object marked ``intended``?"""
        obj = self.registry.lookup(instance_name)
        positions = self._object_positions()
        index = self._scene_index_at(obj.position, obj.category, poses=positions)
        if index is None or np.linalg.norm(positions[index][:2] - obj.position[:2]) > self.SAME_OBJECT_RADIUS_M:
            return False  # e.g. the object was taken away: nobody means what is no longer there
        return bool(self.scene.objects[index].intended)

    async def _take_away(self, index: int) -> None:
        assert self.world is not None
        obj = self.scene.objects[index]
        self.transcript.add(self.clock.now(), "user", f"(takes the {obj.category} objects[{index}] away)")
        await self.world.physics.call(self.world.take_away, obj.id)

    # -- dialogue ---------------------------------------------------------------------------------

    async def _disambiguate(self, category: str) -> str:
        assert self.dialogue is not None
        candidates = [SceneObject(name, o.category, o.position.copy()) for name, o in self.registry.candidates(category)]
        others = [SceneObject(self.registry.name_of(o), o.category, o.position.copy())
                  for o in self.registry.objects() if o.category != category]
        return await self.dialogue.disambiguate(category, candidates, others, self.scene.user_position_m)

    # -- tasks ------------------------------------------------------------------------------------

    async def _perceive_once(self) -> None:
        assert self.camera is not None
        epoch = self.registry.epoch
        frame = await self.camera.capture()
        detections = await asyncio.to_thread(self.detector.detect, frame)
        if self.registry.epoch == epoch:  # the arm did not start or stop moving meanwhile
            self.registry.update(detections, self.clock.now())

    async def _first_look(self) -> None:
        """Look until new objects are confirmed (the registry names them after a few frames)."""
        for k in range(self.registry.confirm_frames):
            if k:
                await self.clock.sleep(1.0 / self.settings.perception_hz)
            await self._perceive_once()

    async def _perception_task(self, stop: asyncio.Event) -> None:
        period = 1.0 / self.settings.perception_hz
        while not stop.is_set():
            # Not while the arm occludes the scene: a skill runs, or an arm is still going home.
            assert self.robot is not None
            if not self.registry.paused and not self.robot.is_parking():
                await self._perceive_once()
            await self.clock.sleep(period)

    async def _tick_task(self, stop: asyncio.Event, tree: Any) -> None:
        period = 1.0 / self.settings.tick_hz
        ctx = self.context
        assert ctx is not None
        try:
            while True:
                ctx.begin_tick()
                tree.tick()
                self.state.ticks += 1
                status = tree.root.status
                log.debug("tick %d at %.1f s: %s", self.state.ticks, self.clock.now(), status)
                if status == Status.SUCCESS:
                    self.state.outcome = "success"
                    return
                if ctx.abort_reason is not None:
                    self.state.outcome = ctx.abort_reason
                    return
                if status == Status.FAILURE and ctx.blackboard.scene_clear:
                    self.state.failed_ticks += 1
                    if self.state.failed_ticks >= self.settings.max_failed_ticks:
                        self.state.outcome = ctx.last_failure or "the tree kept failing"
                        return
                if self.clock.now() >= self.settings.max_sim_time_s:
                    self.state.outcome = f"not finished after {self.settings.max_sim_time_s:.0f} s"
                    return
                await self.clock.sleep(period)
        finally:
            self.state.statuses = {path: node.status.name for path, node in self.node_index.items()}
            tree.interrupt()  # terminate whatever still runs (cancels skills and the dialogue)
            stop.set()

    async def run(self) -> RunReport:
        wall_start = time.perf_counter()
        world_type = SimWorld
        extra = {}
        if self.settings.gui:  # PyBullet's window, with the robot's fine meshes for the person watching
            from sim.gui import GuiSimWorld

            world_type, extra = GuiSimWorld, {"robot_visual": "full"}
        self.world = await world_type.open(self.scene, robot_model=self.settings.robot_model,
                                           camera_size=self.settings.camera_size, seed=self.settings.seed,
                                           slip_probability=self.settings.slip_probability, **extra)
        self.robot = SimRobot(self.world, self.clock)
        self.camera = SimCamera(self.world, self.clock, size=self.settings.camera_size)
        error: str | None = None
        try:
            start_positions = self._object_positions()
            channel = self.channel_factory(self.is_intended, self.clock)
            if self.events:
                channel = ScriptedPerson(channel, self.events, self._take_away, self.clock)
            table_centre_m = (sum(TABLE_X_RANGE_M) / 2, sum(TABLE_Y_RANGE_M) / 2)
            self.dialogue = DialogueManager(channel, self.clock, policy=self.settings.policy,
                                            generator=QuestionGenerator(table_center_m=table_centre_m),
                                            answer_error_rate=self.settings.answer_error_rate,
                                            listen_timeout_s=self.settings.listen_timeout_s,
                                            max_unclear=self.settings.max_unclear, transcript=self.transcript)
            self.context = ExecutionContext(self.robot, self.registry, self.clock, self._disambiguate)
            tree, self.node_index = build_tree(self.tree_spec, self.context)
            tree.setup()
            stop = asyncio.Event()
            physics = self.clock.create_task(run_physics(self.world, self.clock, stop), name="physics")
            try:
                await self.clock.create_task(self._first_look(), name="first-look")
                perception = self.clock.create_task(self._perception_task(stop), name="perception")
                ticking = self.clock.create_task(self._tick_task(stop, tree), name="tick")
                await ticking
                stop.set()
                await asyncio.gather(perception, physics)
            finally:
                stop.set()
                for task in (physics,):
                    if not task.done():
                        task.cancel()
                await channel.close()
            end_positions = self._object_positions()
        finally:
            await asyncio.to_thread(self.world.close)
        if self.state.outcome != "success":
            error = self.state.outcome or "the run ended without an outcome"
        return self._report(error, start_positions, end_positions, time.perf_counter() - wall_start)

    # -- report -----------------------------------------------------------------------------------

    def _label(self, index: int | None) -> str | None:
        return None if index is None else f"objects[{index}] ({self.scene.objects[index].category})"

    def _report(self, error: str | None, start: dict[int, np.ndarray], end: dict[int, np.ndarray],
                wall_s: float) -> RunReport:
        assert self.context is not None and self.dialogue is not None
        events = self.context.events
        picked = placed_in = None
        for event in events:  # the first pick and the first release; a re-pick takes the same object
            if event.kind == "pick_started" and picked is None:
                picked = self._scene_index_at(np.asarray(event.detail["grasp_in_base"]), event.detail["object"],
                                              poses=start)
            elif event.kind in ("dropped_started", "placed_started") and placed_in is None:
                poses = {i: p for i, p in start.items() if i != picked}
                placed_in = self._scene_index_at(np.asarray(event.detail["release_in_base"]), event.detail["frame"],
                                                 poses=poses)
        resolved = {e.detail["category"]: e.detail["instance_name"] for e in events if e.kind == "resolved"}
        return RunReport(
            success=error is None,
            error=error,
            questions=[QuestionEntry(r.text, list(r.candidates), r.heard, r.intent) for r in self.dialogue.records],
            resolved=resolved,
            picked=self._label(picked),
            placed_in=self._label(placed_in),
            objects=[ObjectEntry(o.category, [round(float(v), 4) for v in start[i]], [round(float(v), 4) for v in end[i]])
                     for i, o in enumerate(self.scene.objects)],
            ticks=self.state.ticks,
            sim_time_s=round(self.clock.now(), 3),
            wall_s=round(wall_s, 3),
            transcript=[{"t_s": round(t, 2), "speaker": who, "text": text} for t, who, text in self.transcript.lines],
            events=[{"t_s": round(e.at_s, 2), "kind": e.kind, **_jsonable(e.detail)} for e in events],
            tree_status=dict(self.state.statuses),
        )


def _jsonable(detail: dict[str, Any]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in detail.items():
        if isinstance(value, np.ndarray):
            value = value.tolist()
        if isinstance(value, list):
            value = [round(v, 4) if isinstance(v, float) else v for v in value]
        out[key] = value
    return out


def run_task(tree: NodeSpec, scene: Scene, settings: RunSettings, channel_factory: ChannelFactory) -> RunReport:
    """Run one task to its end in a fresh event loop (the CLI's entry point)."""
    return asyncio.run(TaskRun(tree, scene, settings, channel_factory).run())
