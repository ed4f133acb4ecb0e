"""A world without PyBullet: a table of objects, a robot that moves them, a camera that sees them.

Why: the runtime is given its world (agent.runtime.World); these fakes are a second world, so the
tree, the registry, the dialogue and the tick and perception loops are tested without the
simulator. They keep the contracts a real world must keep: skills take clock time and raise the
typed skill errors of core.robot, the camera sees only what lies on the table (not what the
gripper holds), and nothing here imports pybullet.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from core.clock import Clock
from core.pose import Pose, quat_from_yaw
from core.robot import GraspMissedError, SkillError, UnreachableError
from vision.registry import Detection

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
