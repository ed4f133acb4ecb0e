"""Lead-through teaching in PyBullet's window: the person moves the gripper, keys record the actions.

Why an event source: the window's mouse and keyboard (``sim.leadthrough_window.GuiEventSource``) and a test's script
(:class:`ScriptedEventSource`) feed the same :class:`LeadThrough` session, so the recording logic is
tested exactly as a person uses it. The source is polled on the physics worker once per control
step (PyBullet's events belong to the physics client's thread).

Keys: ``p`` pick (close on what is between the fingers and hold it), ``d`` drop, ``l`` place,
``n`` next demonstration (writes the ones so far), ``q`` finish. In the window the gripper follows
a magenta handle (sim/leadthrough_window.py). Each pick/drop/place records the end effector's
pose in every candidate frame exactly as the scripted demonstrator does (:mod:`sim.demonstrator`).
"""

from __future__ import annotations

import asyncio
import logging
import math
import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Protocol, Union

import numpy as np

from core.clock import Clock
from core.demonstrations import DemonstratedAction, Demonstration, DemonstrationSet, write_demonstrations
from sim.demonstrator import DemonstrationTask, demonstration_frames, frames_now, pose_in_frames, randomised
from sim.gui import GuiSimWorld
from sim.kinematics import HOME_Q, reached
from sim.physics import run_physics
from sim.motion import command_close, open_grippers
from sim.robot_model import FINGER_TRAVEL_M, finger_force_n
from sim.scene import Scene, SceneError
from sim.world import ROBOT_BASE_FRAME, SimWorld
from core.pose import Pose, quat_from_rpy, yaw_of

log = logging.getLogger(__name__)

KEYS: dict[str, str] = {"p": "pick", "d": "drop", "l": "place", "n": "next demonstration", "q": "finish"}
CONTROL_HZ = 30.0
#: How fast the gripper follows the handle: a person's hand, not a jump.
TOOL_SPEED_M_S = 0.25
YAW_SPEED_RAD_S = 2.0
GRIPPER_TIME_S = 0.5
#: The handle is within this of the tool when the tool "is there" (scripted moves wait for it).
SETTLED_M = 0.004
MIN_TOOL_Z_M = 0.005
#: Where each demonstration starts: the gripper over the table on its arm's side, in view of the
#: window's camera (at home it hides under the arm), pointing down.
READY_TOOL_M: dict[str, tuple[float, float, float]] = {"right": (0.36, -0.12, 0.22), "left": (0.36, 0.12, 0.22)}
#: The most any joint may turn in one control step. Why: the IK may find the same tool pose on
#: another branch of the arm (e.g. once a joint sits at its limit); a real arm in lead-through
#: cannot jump there, and the swing would sweep through the scene, so the move is refused.
MAX_JOINT_STEP_RAD = 0.35
OUT_OF_REACH = "out of reach"
NO_SMOOTH_PATH = "the arm would have to swing round to go on: move the handle back"
#: Null-space steps toward the home posture per control step: keeps the arm off its joint limits
#: (and so on one IK branch) without swinging the elbow.
POSTURE_STEPS = 2


@dataclass(frozen=True)
class MoveTo:
    """Where the person wants the tool (base frame, metres) and its yaw, pointing down."""

    position: tuple[float, float, float]
    yaw_rad: float = 0.0


@dataclass(frozen=True)
class KeyPress:
    key: str


LeadEvent = Union[MoveTo, KeyPress]


@dataclass(frozen=True)
class LeadView:
    """What a source may look at when polled: the world and whether the tool reached its goal."""

    world: SimWorld
    tool_settled: bool
    tool: Pose
    now_s: float = 0.0  # the session's clock, for sources that move things at a rate


class EventSource(Protocol):
    """Mouse/keyboard (or a script) behind the lead-through; every method runs on the physics worker."""

    def setup(self, world: SimWorld) -> None: ...

    def poll(self, view: LeadView) -> list[LeadEvent]: ...

    def reset(self, world: SimWorld, goal: Pose) -> None:
        """A new demonstration: the tool is sent to ``goal`` (the ready pose)."""
        ...

    def show(self, world: SimWorld, text: str) -> None: ...


class LeadThroughError(SceneError):
    """The lead-through cannot start (bad scene or task)."""


ScriptStep = Union[LeadEvent, Callable[[SimWorld], LeadEvent]]


class ScriptedEventSource:
    """A script of moves and keys (for tests): one step per poll, each move held until the tool is there.

    A step may be a callable of the world (evaluated when its turn comes), so a script can say
    "over the banana" wherever this demonstration's placement put it.
    """

    def __init__(self, steps: Sequence[ScriptStep]) -> None:
        self._steps = list(steps)
        self._waiting = False
        self.shown: list[str] = []

    def setup(self, world: SimWorld) -> None:
        pass

    def poll(self, view: LeadView) -> list[LeadEvent]:
        if self._waiting and not view.tool_settled:
            return []
        self._waiting = False
        if not self._steps:
            return [KeyPress("q")]
        step = self._steps.pop(0)
        event = step(view.world) if callable(step) else step
        self._waiting = isinstance(event, MoveTo)
        return [event]

    def reset(self, world: SimWorld, goal: Pose) -> None:
        pass

    def show(self, world: SimWorld, text: str) -> None:
        if not self.shown or self.shown[-1] != text:
            self.shown.append(text)


class LeadThrough:
    """One lead-through session: the tool follows the source's moves, keys record the demonstrations."""

    def __init__(self, world: SimWorld, clock: Clock, source: EventSource, n: int,
                 out_dir: str | os.PathLike[str] | None,
                 task: DemonstrationTask | Sequence[DemonstrationTask] | None = None, seed: int = 0) -> None:
        self.world = world
        self.clock = clock
        self.source = source
        self.n = n
        self.out_dir = out_dir
        # Several steps (a task file's, or repeated --step): one demonstration holds a pick and a
        # release per step, recorded as the person does them; each step's categories must be unique.
        self.steps = (task or DemonstrationTask(),) if task is None or isinstance(task, DemonstrationTask) else tuple(task)
        self.task = self.steps[0]
        self.scene: Scene = world.scene
        try:
            self.frames, self.frame_ids = demonstration_frames(self.scene, *self.steps)
        except SceneError as exc:
            raise LeadThroughError(str(exc)) from exc
        self.rng = np.random.default_rng(seed)
        self.demos: list[Demonstration] = []
        self.actions: list[DemonstratedAction] = []
        self.arm = "right"
        self.goal: MoveTo | None = None
        self.cmd = np.zeros(3)
        self.cmd_yaw = 0.0
        self.message = ""
        self.finished = False
        self.window_closed = False
        #: when the commanded tool pose last changed (a move that makes no progress ends)
        self._moved_at = 0.0

    # -- the session ------------------------------------------------------------------------------

    async def run(self) -> DemonstrationSet:
        """Run until ``n`` demonstrations are recorded or ``q``; returns (and has written) them."""
        stop = asyncio.Event()
        physics = self.clock.create_task(run_physics(self.world, self.clock, stop), "sim-leadthrough")
        pb_error = self.world.pb.error
        try:
            await self.world.physics.call(self.source.setup, self.world)
            await self._new_scene()
            await self.clock.create_task(self._control(), "leadthrough-control")
        except pb_error:
            if await self.world.physics.call(self._connected):
                raise
            self.window_closed = True  # the person closed the window: what was written is kept
            log.warning("lead-through: the window was closed after %d demonstration(s)", len(self.demos))
        finally:
            stop.set()
            try:
                await physics
            except pb_error:
                if not self.window_closed:
                    raise
        return self._demo_set()

    def _connected(self) -> bool:
        return bool(self.world.pb.isConnected(physicsClientId=self.world.client))

    async def _control(self) -> None:
        dt = 1.0 / CONTROL_HZ
        last_s = self.clock.now()
        shown = ""
        while not self.finished:
            tool = self.world.snapshot.tools[self.arm]
            # there (position and yaw), or as near as it gets (blocked, out of reach) for a second
            settled = self.goal is None or (
                (float(np.linalg.norm(tool.position - self._goal_position())) < SETTLED_M
                 and abs(math.remainder(self.goal.yaw_rad - self.cmd_yaw, math.pi)) < 1e-3)
                or self.clock.now() - self._moved_at > 1.0)
            view = LeadView(self.world, settled, tool, self.clock.now())
            events = await self.world.physics.call(self.source.poll, view)
            for event in events:
                if isinstance(event, MoveTo):
                    if event != self.goal:
                        self._moved_at = self.clock.now()
                    self.goal = event
                else:
                    await self._key(event.key)
                if self.finished:
                    return
            now = self.clock.now()
            # a hand's speed in wall time even when a step takes longer than planned (a slow window)
            await self._follow(min(max(now - last_s, dt), 0.1))
            last_s = now
            status = self._status()
            if status != shown:  # redrawing the text waits for the window's next frame: only on change
                await self.world.physics.call(self.source.show, self.world, status)
                shown = status
            await self.clock.sleep(dt)

    def _status(self) -> str:
        keys = "  ".join(f"{k}: {v}" for k, v in KEYS.items())
        held = self.world.arms[self.arm].held
        holding = f"holding {self.world.specs[held].name}" if held else "gripper open"
        return (f"demonstrations {len(self.demos)}/{self.n}, actions {len(self.actions)}, {holding}. "
                f"{self.message}\n{keys}")

    def _goal_position(self) -> np.ndarray:
        assert self.goal is not None
        goal = np.array(self.goal.position, dtype=float)
        goal[2] = max(goal[2], MIN_TOOL_Z_M)
        return goal

    async def _follow(self, dt: float) -> None:
        """Move the commanded tool pose toward the goal at a hand's speed and hold the arm there by IK."""
        if self.goal is None:
            return
        world = self.world
        goal = self._goal_position()
        if world.arms[self.arm].held is None:
            side = "left" if goal[1] > 0.02 else "right" if goal[1] < -0.02 else self.arm
            if side != self.arm:
                await world.physics.call(world.hold_arm, self.arm, HOME_Q[self.arm], FINGER_TRAVEL_M)
                self.arm = side
                self.cmd = world.snapshot.tools[side].position.copy()
                self.cmd_yaw = yaw_of(world.snapshot.tools[side].orientation)
        step = goal - self.cmd
        dist = float(np.linalg.norm(step))
        max_step = TOOL_SPEED_M_S * dt
        new_cmd = goal if dist <= max_step else self.cmd + step / dist * max_step
        # a parallel gripper is the same grasp turned half a turn: turn to the nearer of the two
        dyaw = math.remainder(self.goal.yaw_rad - self.cmd_yaw, math.pi)
        new_yaw = math.remainder(self.cmd_yaw + max(-YAW_SPEED_RAD_S * dt, min(YAW_SPEED_RAD_S * dt, dyaw)),
                                 2 * math.pi)
        state = world.arms[self.arm]
        assert world.ik is not None
        target = Pose(new_cmd, quat_from_rpy(math.pi, 0.0, new_yaw))
        sol = await world.kinematics.call(world.ik.solve, self.arm, target, state.q, self.rng, 0,
                                          HOME_Q[self.arm], POSTURE_STEPS)
        if reached(sol) and _joint_step(sol.q, state.q) > MAX_JOINT_STEP_RAD:
            # far from home the posture pull alone can be a big step: then just the nearest solution
            sol = await world.kinematics.call(world.ik.solve, self.arm, target, state.q, self.rng, 0)
        if not reached(sol):
            self.message = OUT_OF_REACH
            return
        if _joint_step(sol.q, state.q) > MAX_JOINT_STEP_RAD:
            self.message = NO_SMOOTH_PATH
            return
        if self.message in (OUT_OF_REACH, NO_SMOOTH_PATH):
            self.message = ""
        if float(np.linalg.norm(new_cmd - self.cmd)) > 1e-6 or abs(new_yaw - self.cmd_yaw) > 1e-6:
            self._moved_at = self.clock.now()
        self.cmd, self.cmd_yaw = new_cmd, new_yaw
        finger = FINGER_TRAVEL_M if state.gripper_open else 0.0
        await world.physics.call(world.hold_arm, self.arm, sol.q, finger, finger_force_n(finger))

    # -- keys ---------------------------------------------------------------------------------------

    async def _key(self, key: str) -> None:
        if key == "p":
            await self._pick()
        elif key in ("d", "l"):
            await self._release("drop" if key == "d" else "place")
        elif key == "n":
            await self._next()
        elif key == "q":
            self.finished = True

    async def _pick(self) -> None:
        world, arm = self.world, self.arm
        state = world.arms[arm]
        if state.held is not None:
            self.message = "already holding: drop (d) or place (l) first"
            return
        frames_at_grasp = frames_now(world, self.frame_ids)
        tool = world.snapshot.tools[arm]
        await command_close(world, arm)
        await self.clock.sleep(GRIPPER_TIME_S)
        contacts = await world.physics.call(world.finger_contacts, arm)
        gripped = [obj for obj, count in contacts.items() if count == 2]
        if not gripped:
            await open_grippers(world, self.clock, [arm], GRIPPER_TIME_S)
            self.message = "nothing between the fingers: not recorded"
            return
        await world.physics.call(world.attach, arm, gripped[0])
        world.set_gripper_open(arm, False)
        self.actions.append(DemonstratedAction("pick", pose_in_frames(tool, frames_at_grasp), self._name()))
        self.message = f"picked {world.specs[gripped[0]].name}"
        log.info("lead-through: pick of %s recorded", gripped[0])

    async def _release(self, kind: str) -> None:
        world, arm = self.world, self.arm
        state = world.arms[arm]
        if state.held is None:
            self.message = f"{kind}: nothing in the gripper"
            return
        frames_then = frames_now(world, self.frame_ids)
        tool = world.snapshot.tools[arm]
        held = await world.physics.call(world.release, arm)
        await open_grippers(world, self.clock, [arm], GRIPPER_TIME_S)
        self.actions.append(DemonstratedAction(kind, pose_in_frames(tool, frames_then), self._name()))
        self.message = f"{kind} of {world.specs[held].name if held else 'the object'} recorded"
        log.info("lead-through: %s of %s recorded", kind, held)

    async def _next(self) -> None:
        if self.world.arms[self.arm].held is not None:
            self.message = "drop (d) or place (l) the object before the next demonstration"
            return
        if not self.actions:
            self.message = "nothing recorded in this demonstration yet"
            return
        self.demos.append(Demonstration(self._name(), tuple(self.actions)))
        self.actions = []
        if self.out_dir is not None:
            await asyncio.to_thread(write_demonstrations, self._demo_set(), self.out_dir)
        log.info("lead-through: demonstration %d/%d written", len(self.demos), self.n)
        self.message = f"demonstration {len(self.demos)} written"
        if len(self.demos) >= self.n:
            self.finished = True
            return
        await self._new_scene()

    async def _new_scene(self) -> None:
        """Objects to a fresh random placement (as the scripted demonstrator does), arms home."""
        placed = randomised(self.scene, self.rng, self.task, tuple(t.object_category for t in self.steps[1:]))
        await self.world.physics.call(self.world.reset_scene, placed)
        tool = self.world.snapshot.tools[self.arm]
        self.cmd = tool.position.copy()
        self.cmd_yaw = yaw_of(tool.orientation)
        self.goal = MoveTo(READY_TOOL_M[self.arm], self.cmd_yaw)
        self._moved_at = self.clock.now()
        await self.world.physics.call(self.source.reset, self.world, Pose(np.array(self.goal.position)))

    def _name(self) -> str:
        return f"demo{len(self.demos) + 1}"

    def _demo_set(self) -> DemonstrationSet:
        return DemonstrationSet(self.frames, ROBOT_BASE_FRAME, tuple(self.demos), str(self.out_dir or ""))


def _joint_step(q: tuple[float, ...], from_q: tuple[float, ...]) -> float:
    return float(np.max(np.abs(np.subtract(q, from_q))))


async def lead_through_async(scene: Scene, n: int, out_dir: str | os.PathLike[str] | None, clock: Clock,
                             source: EventSource | None = None,
                             task: DemonstrationTask | Sequence[DemonstrationTask] | None = None,
                             seed: int = 0, robot_model: str = "primitive", gui: bool = True,
                             robot_visual: str = "full") -> DemonstrationSet:
    """Open the world (in the window when ``gui``) and record by lead-through; the window closes after."""
    if n < 1:
        raise LeadThroughError(f"need at least one demonstration, got {n}")
    cls = GuiSimWorld if gui else SimWorld
    world = await cls.open(scene, robot_model=robot_model, seed=seed, robot_visual=robot_visual)
    try:
        if source is None:
            from sim.leadthrough_window import GuiEventSource

            source = GuiEventSource()
        session = LeadThrough(world, clock, source, n, out_dir, task, seed)
        return await session.run()
    finally:
        await asyncio.to_thread(world.close)


__all__ = ["LeadThrough", "EventSource", "ScriptedEventSource", "MoveTo", "KeyPress",
           "LeadView", "LeadThroughError", "lead_through_async", "KEYS"]
