"""The simulator as one world for the runtime: the composition root of ``run`` and ``demo``.

Why apart from :mod:`agent.runtime`: the runtime is given its world and knows nothing of PyBullet.
This module builds the simulated one — the simulated robot (:class:`~sim.rig.SimRig`: the world
with its physics task, the robot and the camera) and a detector of the caller's choice — and adds
what only a simulator can: ground truth for the simulated person's oracle
(:mod:`agent.users.oracle`) and eyes, scripted events (a person takes an object away), and a
report whose ``objects`` come from ground truth (:mod:`agent.report`).
"""

from __future__ import annotations

import asyncio
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from enum import Enum
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from agent.detection import DetectorChoice
from agent.disambiguation.channel import Transcript, UserChannel
from agent.report import RunReport, report_in_scene
from agent.runtime import CameraPerception, RunOutcome, RuntimeSettings, World, run_tree
from agent.scenario import ScriptedPerson, parse_events, timed_events
from agent.users.oracle import SAME_OBJECT_RADIUS_M, is_intended_in
from bt.tree_spec import NodeSpec
from core.clock import Clock, PacedClock, RealtimeClock, SimClock
from core.workspace import TABLE_CENTRE_M, TABLE_X_RANGE_M, TABLE_Y_RANGE_M
from sim.rig import RigSettings, SimRig
from sim.scene import Scene
from sim.visibility import ViewSettings
from sim.world import DEFAULT_ROBOT_VISUAL, SimWorld
from vision.detectors import Detector
from vision.noise import DetectionNoise
from vision.registry import FrameError, FrameRegistry
from vision.tracking import absent_frames_for

if TYPE_CHECKING:
    from agent.users.person import TableTruth

class Pace(str, Enum):
    """Which clock a run keeps: one choice, made by the CLI from who answers and whether anyone watches."""

    #: Simulated time, as fast as the physics (the simulated person, tests, the bench, a headless demo).
    SIMULATED = "simulated"
    #: Simulated time never ahead of the wall clock, nor of its physics (``--gui``, ``--realtime``): a watched
    #: run is the headless run, in slow motion when the window draws slowly (:class:`core.clock.PacedClock`).
    PACED = "paced"
    #: The wall clock itself: a person answers, at a microphone or the keyboard, in wall-clock seconds, and
    #: the listening timeout must be theirs (:class:`core.clock.RealtimeClock`).
    WALL = "wall"

    def clock(self) -> Clock:
        if self is Pace.WALL:
            return RealtimeClock()
        return PacedClock() if self is Pace.PACED else SimClock()


@dataclass(frozen=True)
class RunSettings:
    """Everything a simulated run needs besides the tree and the scene; built by the CLI."""

    runtime: RuntimeSettings = RuntimeSettings()
    pace: Pace = Pace.SIMULATED
    gui: bool = False
    #: PyBullet's window, width and height in pixels (with ``gui``).
    window_size: tuple[int, int] = (1024, 768)
    camera_size: tuple[int, int] = (320, 240)
    robot_model: str = "yumi"
    #: One of agent.detection.DETECTOR_KINDS: "sim" (the simulator's segmentation) or "detr" (a
    #: transformers checkpoint on the RGB image).
    detector: str = "sim"
    detector_checkpoint: str | None = None
    #: Noise on the simulated detector (missed detections, jitter, wrong labels); None: clean.
    detection_noise: DetectionNoise | None = None
    #: Fault injection: the chance that a carried object slips out of the gripper on the way.
    slip_probability: float = 0.0
    #: Fault injection: the first transport in this phase loses the object ("pick": the lift, "carry":
    #: on the way to the target, "drop": over it; core.robot.SLIP_PHASES); None: no forced slip.
    slip_once_in: str | None = None
    seed: int = 0

    def with_runtime(self, **changes: Any) -> RunSettings:
        return replace(self, runtime=replace(self.runtime, **changes))

    @property
    def robot_visual(self) -> str:
        """The window shows the robot's fine meshes to the person watching; headless, the coarse ones."""
        return "full" if self.gui else DEFAULT_ROBOT_VISUAL

    @property
    def detector_choice(self) -> DetectorChoice:
        return DetectorChoice(self.detector, self.detector_checkpoint, self.detection_noise, self.seed)

    def rig(self) -> RigSettings:
        """How this run's simulated robot is built."""
        return RigSettings(robot_model=self.robot_model, camera_size=self.camera_size, seed=self.seed,
                           slip_probability=self.slip_probability, robot_visual=self.robot_visual)

    def view(self) -> ViewSettings:
        """How this run's camera sees the scene, for the scene check made before it starts (the check's
        pixel threshold is twice the detector's: sim.visibility.MIN_VISIBLE_PIXELS)."""
        return ViewSettings(robot_model=self.robot_model, camera_size=self.camera_size,
                            robot_visual=self.robot_visual)


class ChannelFactory(Protocol):
    """Builds the person's channel once the world exists: ``is_intended(instance_name) -> bool``, the
    clock, and (from a simulator) the table as it is, for a person with eyes of their own."""

    def __call__(self, is_intended: Callable[[str], bool], clock: Clock,
                 table: TableTruth | None = None) -> UserChannel: ...


class SimulatedRun:
    """One run of a tree in a simulated scene: builds the world, runs, reports from ground truth."""

    def __init__(self, tree: NodeSpec, scene: Scene, settings: RunSettings, channel_factory: ChannelFactory,
                 detector: Detector | None = None) -> None:
        self.tree_spec = tree
        self.scene = scene
        self.settings = settings
        self.channel_factory = channel_factory
        self.detector = detector if detector is not None else settings.detector_choice.make()
        self.clock: Clock = settings.pace.clock()
        # A noisy detector needs more missed frames before an object counts as taken away.
        miss_p = settings.detection_noise.miss_p if settings.detection_noise is not None else 0.0
        self.registry = FrameRegistry(absent_frames=absent_frames_for(miss_p))
        self.transcript = Transcript()
        self.events = parse_events(scene.extra.get("events"), len(scene.objects), scene.source)
        self.world: SimWorld | None = None
        self.outcome: RunOutcome | None = None  # after run(): what the runtime saw, figures included

    # -- ground truth ---------------------------------------------------------------------------

    def _object_positions(self, world: SimWorld) -> dict[int, np.ndarray]:
        """Ground-truth body positions by scene index (the report and the simulated user use them)."""
        poses = world.object_poses()
        return {i: poses[o.id].position.copy() for i, o in enumerate(self.scene.objects)}

    def is_intended(self, instance_name: str) -> bool:
        """Does the registry instance ``instance_name`` stand for the scene object marked ``intended``?"""
        assert self.world is not None
        return is_intended_in(self.scene, self.registry, self._object_positions(self.world), instance_name)

    async def _take_away(self, index: int) -> None:
        assert self.world is not None
        obj = self.scene.objects[index]
        self.transcript.add(self.clock.now(), "user", f"(takes the {obj.category} objects[{index}] away)")
        await self.world.physics.call(self.world.take_away, obj.id)

    # -- the run --------------------------------------------------------------------------------

    async def _open_rig(self) -> SimRig:
        world_type: type[SimWorld] = SimWorld
        if self.settings.gui:  # PyBullet's window
            from sim.gui import GuiSimWorld

            world_type = GuiSimWorld.sized(self.settings.window_size)
        return await SimRig.open(self.scene, self.clock, self.settings.rig(), world_type)

    async def run(self) -> RunReport:
        wall_start = time.perf_counter()
        rig = await self._open_rig()
        self.world = world = rig.world
        try:
            start = self._object_positions(world)
            channel = self.channel_factory(self.is_intended, self.clock, GroundTruthTable(self))
            if any(e.at_s is None for e in self.events):
                channel = ScriptedPerson(channel, self.events, self._take_away, self.clock)
            background = [rig.physics]
            if any(e.at_s is not None for e in self.events):
                background.append(lambda stop: timed_events(self.events, self._take_away, self.clock, stop))
            try:
                if self.settings.slip_once_in is not None:
                    rig.robot.force_slip(self.settings.slip_once_in)
                sim_world = World(
                    robot=rig.robot,
                    perception=CameraPerception(rig.camera, self.detector),
                    clock=self.clock,
                    channel=channel,
                    user_position_m=self.scene.user_position_m,
                    table_centre_m=TABLE_CENTRE_M,
                    background=background,
                )
                outcome = await run_tree(self.tree_spec, sim_world, self.settings.runtime,
                                         registry=self.registry, transcript=self.transcript)
                self.outcome = outcome
            finally:
                await channel.close()
            end = self._object_positions(world)
        finally:
            await rig.close()
        return self._report(outcome, start, end, time.perf_counter() - wall_start)

    # -- report ---------------------------------------------------------------------------------

    def _report(self, outcome: RunOutcome, start: dict[int, np.ndarray], end: dict[int, np.ndarray],
                wall_s: float) -> RunReport:
        return report_in_scene(outcome, wall_s, self.scene, start, end)


class GroundTruthTable:
    """The table as the simulated person sees it: the scene's objects where the simulator has them."""

    def __init__(self, run: SimulatedRun) -> None:
        self.run = run
        self.user_xy_m = (float(run.scene.user_position_m[0]), float(run.scene.user_position_m[1]))
        self.table_centre_xy_m = (float(TABLE_CENTRE_M[0]), float(TABLE_CENTRE_M[1]))

    def _on_table(self) -> dict[int, np.ndarray]:
        assert self.run.world is not None
        return {i: p for i, p in self.run._object_positions(self.run.world).items()
                if TABLE_X_RANGE_M[0] <= p[0] <= TABLE_X_RANGE_M[1] and TABLE_Y_RANGE_M[0] <= p[1] <= TABLE_Y_RANGE_M[1]}

    def locate(self, name: str) -> tuple[float, float] | None:
        try:
            obj = self.run.registry.last_known(name)
        except FrameError:
            return None
        positions = self._on_table()
        index = self.run.scene.index_at(obj.position, positions, obj.category)
        if index is None or np.linalg.norm(positions[index][:2] - obj.position[:2]) > SAME_OBJECT_RADIUS_M:
            return None
        return float(positions[index][0]), float(positions[index][1])

    def landmarks(self) -> dict[str, tuple[float, float]]:
        by_category: dict[str, list[np.ndarray]] = {}
        for i, p in self._on_table().items():
            by_category.setdefault(self.run.scene.objects[i].category, []).append(p)
        return {c: (float(ps[0][0]), float(ps[0][1])) for c, ps in by_category.items() if len(ps) == 1}


def run_task(tree: NodeSpec, scene: Scene, settings: RunSettings, channel_factory: ChannelFactory) -> RunReport:
    """Run one task to its end in a fresh event loop (the CLI's entry point)."""
    return asyncio.run(SimulatedRun(tree, scene, settings, channel_factory).run())
