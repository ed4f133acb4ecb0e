"""A world without PyBullet: a table of objects, a robot that moves them, a camera that sees them.

Why: the runtime is given its world (agent.runtime.World); these fakes are a second world, so the
tree, the registry, the dialogue and the tick and perception loops are tested without the
simulator. They keep the contracts a real world must keep: skills take clock time and raise the
typed skill errors of core.robot, the camera sees only what lies on the table (not what the
gripper holds), and nothing here imports pybullet.
"""

from __future__ import annotations

import asyncio
from dataclasses import dataclass, field

import numpy as np

from agent.disambiguation.dialogue import DisambiguationFailedError
from core.clock import Clock
from core.pose import Pose, quat_from_yaw
from core.robot import GraspMissedError, SkillError, UnreachableError
from vision.registry import Detection, FrameError, FrameRegistry

#: Grasp frames sit this high above the table (banana top surface; a bowl's inner bottom is lower).
TABLE_HEIGHTS_M = {"banana": 0.018, "bowl": 0.006, "apple": 0.07, "cup": 0.09}
#: How far from an object's frame a grasp may land and still close on it.
GRASP_RADIUS_M = 0.03
#: The fake arm reaches this far from the base (metres, horizontally).
REACH_M = 0.75


@dataclass
class TableObject:
    category: str
    position: np.ndarray  # base frame, metres: the object's grasp frame
    yaw_rad: float = 0.0
    intended: bool = False
    on_table: bool = True


@dataclass
class FakeTable:
    """What is on the table, by scene index; a scene dict (agent.experiments) fills it."""

    objects: list[TableObject] = field(default_factory=list)

    @classmethod
    def from_scene(cls, scene: dict) -> FakeTable:
        objects = []
        for entry in scene["objects"]:
            x, y = entry["position"]
            z = TABLE_HEIGHTS_M.get(entry["category"], 0.03)
            objects.append(TableObject(entry["category"], np.array([x, y, z], dtype=float),
                                       np.radians(entry.get("yaw", 0.0)), bool(entry.get("intended", False))))
        return cls(objects)

    def nearest(self, position: np.ndarray, category: str | None = None) -> int | None:
        best, best_d = None, float("inf")
        for i, obj in enumerate(self.objects):
            if not obj.on_table or (category is not None and obj.category != category):
                continue
            d = float(np.linalg.norm(obj.position[:2] - np.asarray(position)[:2]))
            if d < best_d:
                best, best_d = i, d
        return best


class FakeRobot:
    """A one-armed robot that teleports objects, in clock time, and records every skill it ran."""

    def __init__(self, table: FakeTable, clock: Clock, skill_s: float = 4.0) -> None:
        self.table = table
        self.clock = clock
        self.skill_s = skill_s
        self.gripper_open = False
        self.held: int | None = None
        self.calls: list[tuple[str, object]] = []
        #: Ground truth of what the skills did: the table index each grasp closed on, and each
        #: release (index, where the object now lies).
        self.grasped: list[int] = []
        self.released: list[tuple[int, np.ndarray]] = []

    def gripper_is_open(self) -> bool:
        return self.gripper_open

    def is_holding(self) -> bool:
        return self.held is not None

    def occludes_camera(self) -> bool:
        return False

    async def open_gripper(self) -> None:
        self.calls.append(("open_gripper", None))
        await self.clock.sleep(0.5)
        if self.held is None:
            self.gripper_open = True

    def _check_reach(self, pose: Pose) -> None:
        if float(np.linalg.norm(pose.position[:2])) > REACH_M:
            raise UnreachableError(f"no arm reaches ({pose.position[0]:.2f}, {pose.position[1]:.2f})")

    async def pick(self, grasp_in_base: Pose, release_hint: Pose | None = None) -> None:
        self._check_reach(grasp_in_base)
        self.calls.append(("pick", grasp_in_base.position.copy()))
        await self.clock.sleep(self.skill_s)
        index = self.table.nearest(grasp_in_base.position)
        if index is None or np.linalg.norm(self.table.objects[index].position[:2] - grasp_in_base.position[:2]) \
                > GRASP_RADIUS_M:
            self.gripper_open = False
            raise GraspMissedError("the gripper closed on nothing")
        self.table.objects[index].on_table = False
        self.held = index
        self.grasped.append(index)
        self.gripper_open = False

    async def _release(self, at: Pose, name: str) -> None:
        if self.held is None:
            raise SkillError(f"{name}: nothing in the gripper")
        self._check_reach(at)
        self.calls.append((name, at.position.copy()))
        await self.clock.sleep(self.skill_s)
        obj = self.table.objects[self.held]
        obj.position = np.array([at.position[0], at.position[1], at.position[2] - 0.03])
        obj.on_table = True
        self.released.append((self.held, obj.position.copy()))
        self.held = None
        self.gripper_open = True

    async def place(self, place_in_base: Pose) -> None:
        await self._release(place_in_base, "place")

    async def drop(self, release_in_base: Pose) -> None:
        await self._release(release_in_base, "drop")


class FakeCamera:
    """A camera with a perfect detector (agent.runtime.Perception): it sees what lies on the table."""

    def __init__(self, table: FakeTable, clock: Clock) -> None:
        self.table = table
        self.clock = clock
        self.frames = 0
        self.publishing = True  # False: a camera that stopped sending frames

    async def observe(self) -> list[Detection] | None:
        await self.clock.sleep(0.05)  # exposure and transfer take a little time
        if not self.publishing:
            return None
        self.frames += 1
        return [Detection(o.category, Pose(o.position.copy(), quat_from_yaw(o.yaw_rad)))
                for o in self.table.objects if o.on_table]


# -- step-by-step fakes for ticking behaviours one at a time ----------------------------------------


@dataclass
class SkillCall:
    """One skill the tree started on a :class:`ManualRobot`; it runs until the test ends it."""

    name: str
    pose: Pose | None
    release_hint: Pose | None
    done: asyncio.Future[None]
    cancelled: bool = False

    @property
    def position(self) -> np.ndarray:
        """Where the skill was sent (base frame, metres)."""
        assert self.pose is not None, f"{self.name} takes no pose"
        return self.pose.position


class ManualRobot:
    """A robot whose skills run until the test says how they end: tick-by-tick tests, no timing.

    Why: a behaviour is RUNNING while its skill runs and SUCCESS or FAILURE when it ends; with a
    skill the test completes (:meth:`finish`) or fails (:meth:`fail`) between two ticks, each
    tick's status is known exactly. A finished skill leaves the gripper as the real one would
    (pick: closed, holding; place and drop: open, empty; open_gripper: open unless holding); a
    cancelled one is marked, so a test sees that preemption reached the robot.
    """

    def __init__(self, gripper_open: bool = True, holding: bool = False) -> None:
        self.gripper_open = gripper_open
        self.holding = holding
        self.calls: list[SkillCall] = []

    def gripper_is_open(self) -> bool:
        return self.gripper_open

    def is_holding(self) -> bool:
        return self.holding

    def occludes_camera(self) -> bool:
        return False

    @property
    def running(self) -> SkillCall | None:
        """The skill still running, if any."""
        live = [c for c in self.calls if not c.done.done()]
        return live[-1] if live else None

    @property
    def cancelled(self) -> list[str]:
        return [c.name for c in self.calls if c.cancelled]

    def finish(self) -> None:
        """End the running skill successfully (the caller lets the loop run before the next tick)."""
        call = self.current()
        if call.name == "pick":
            self.gripper_open, self.holding = False, True
        elif call.name in ("place", "drop"):
            self.gripper_open, self.holding = True, False
        elif call.name == "open_gripper" and not self.holding:
            self.gripper_open = True
        call.done.set_result(None)

    def fail(self, error: BaseException) -> None:
        """End the running skill with ``error`` (a SkillError, or any exception: a crash)."""
        self.current().done.set_exception(error)

    def current(self) -> SkillCall:
        """The skill still running (an assertion error when none is)."""
        call = self.running
        if call is None:
            raise AssertionError("no skill is running")
        return call

    async def _run(self, name: str, pose: Pose | None = None, release_hint: Pose | None = None) -> None:
        call = SkillCall(name, pose, release_hint, asyncio.get_running_loop().create_future())
        self.calls.append(call)
        try:
            await call.done
        except asyncio.CancelledError:
            call.cancelled = True
            raise

    async def open_gripper(self) -> None:
        await self._run("open_gripper")

    async def pick(self, grasp_in_base: Pose, release_hint: Pose | None = None) -> None:
        await self._run("pick", grasp_in_base, release_hint)

    async def place(self, place_in_base: Pose) -> None:
        await self._run("place", place_in_base)

    async def drop(self, release_in_base: Pose) -> None:
        await self._run("drop", release_in_base)


class ManualDialogue:
    """A disambiguator (bt.behaviours.context.Disambiguator) that answers when the test says so.

    Like the runtime's, it resolves the chosen instance in ``registry`` as it answers; a choice
    that cannot be resolved fails the round as the dialogue's own commit does.
    """

    def __init__(self, registry: FrameRegistry) -> None:
        self.registry = registry
        self.asked: list[str] = []  # the categories asked about, in order
        self.cancelled: list[str] = []
        self._answer: asyncio.Future[str] | None = None

    async def __call__(self, category: str) -> str:
        self.asked.append(category)
        self._answer = asyncio.get_running_loop().create_future()
        try:
            chosen = await self._answer
        except asyncio.CancelledError:
            self.cancelled.append(category)
            raise
        self.resolve(category, chosen)
        return chosen

    def resolve(self, category: str, chosen: str) -> None:
        try:
            self.registry.resolve(category, self.registry.lookup(chosen).instance_id)
        except FrameError as exc:
            raise DisambiguationFailedError(f"the chosen {category} cannot be used: {exc}") from exc

    def answer(self, instance_name: str) -> None:
        assert self._answer is not None and not self._answer.done(), "no question is open"
        self._answer.set_result(instance_name)

    def fail(self, error: BaseException) -> None:
        assert self._answer is not None and not self._answer.done(), "no question is open"
        self._answer.set_exception(error)

    def cancel(self) -> None:
        """The dialogue's task is cancelled from below (e.g. the channel closed under it)."""
        assert self._answer is not None and not self._answer.done(), "no question is open"
        self._answer.cancel()


def sighting(category: str, x: float, y: float, yaw_rad: float = 0.0) -> Detection:
    """One detection at table height (base frame, metres)."""
    return Detection(category, Pose.from_xyz_yaw(x, y, TABLE_HEIGHTS_M.get(category, 0.03), yaw_rad))


def see(registry: FrameRegistry, detections: list[Detection], frames: int = 6) -> None:
    """Feed ``registry`` the same detections ``frames`` times, one second apart (default: settled)."""
    for _ in range(frames):
        registry.update(detections, float(registry.update_count))
