"""A scripted demonstrator: teaches "put the banana in the bowl" as a person would in lead-through.

For each demonstration it randomises the objects' initial placements, guides the gripper to the
object (a hand is not precise: a few millimetres and degrees of noise), closes it, carries the
object over the target and lets go (or places it), and records the end effector's pose in every
candidate frame at the pick and at the drop/place, in the paper's format
(:func:`core.demonstrations.write_demonstrations`).

Candidate frames: every category that appears exactly once in the scene, plus
``abb_yumi_base_link`` (the default frame). The object and target categories must be unique in the
demonstration scene (the paper demonstrates in an unambiguous scene).
"""

from __future__ import annotations

import asyncio
import logging
import math
import os
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from core.clock import Clock, SimClock
from core.robot import SkillError
from core.demonstrations import DemonstratedAction, Demonstration, DemonstrationSet, write_demonstrations
from sim.objects import CATEGORIES, footprint_in_table
from sim.physics import run_physics
from sim.robot_model import FINGER_TRAVEL_M, PAD_TIPS_BELOW_TOOL_M
from sim.robot import SimRobot
from sim.scene import Scene, SceneError, validate
from sim.world import ROBOT_BASE_FRAME, SimWorld
from core.pose import Pose, quat_from_rpy

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class DemonstrationTask:
    """What the demonstrator does; offsets in the target's frame, metres."""

    object_category: str = "banana"
    target_category: str = "bowl"
    action: str = "drop"  # drop | place
    release_offset_m: tuple[float, float, float] = (0.02, 0.0, 0.10)
    position_noise_m: float = 0.004
    yaw_noise_deg: float = 8.0
    placement_jitter_m: float = 0.04
    yaw_jitter_deg: float = 25.0
    #: How far below the object's grasp frame (its top) the fingers close; a ball, less (grasp_depth_m).
    grasp_depth_m: float = 0.01
    #: Around a ball's cap, each open finger stays at least this far clear of it, metres.
    ball_clearance_m: float = 0.005

    def grasp_depth_for(self, category: str) -> float:
        """How deep below the top of ``category`` the fingers close, metres.

        Why: a ball is wider than the open fingers (an apple, 7.4 cm, in a 5 cm opening), and the pad
        tips reach 11 mm below the tool point: with the tool 1 cm below its top the tips come down
        where the apple is 7 cm wide, on it. The tips go only as deep into the cap as it is narrow
        enough to come down between them with room to spare (the tool point then above the top:
        a negative depth).
        """
        spec = CATEGORIES[category]
        if not spec.is_sphere:
            return self.grasp_depth_m
        radius = spec.shape["radius"]
        half_width = FINGER_TRAVEL_M - self.ball_clearance_m
        tips_depth = radius - math.sqrt(max(radius**2 - half_width**2, 0.0))
        return min(self.grasp_depth_m, tips_depth - PAD_TIPS_BELOW_TOOL_M)

    def release_offset_for(self, object_category: str, target_category: str) -> np.ndarray:
        """Where over ``target_category``'s frame the hand lets go of ``object_category``, metres.

        Why: a person aims a little off the middle of a wide bowl, but lets an apple go over the
        middle of a cup it barely fits (7.4 cm in an 8.4 cm mouth): 2 cm off, it lands on the rim
        and bounces off the table. Over a container, the sideways part of ``release_offset_m`` is
        cut to the room the object's thickest part leaves inside the opening.
        """
        offset = np.array(self.release_offset_m, dtype=float)
        opening_m = CATEGORIES[target_category].opening_radius_m
        if opening_m <= 0.0:
            return offset  # not a container: nothing to fall into
        thickest_m = max(r for _, _, r in CATEGORIES[object_category].footprint)
        room_m = max(opening_m - thickest_m, 0.0)
        sideways_m = float(np.hypot(offset[0], offset[1]))
        if sideways_m > room_m:
            offset[:2] *= room_m / sideways_m
        return offset


#: How many random placements one demonstration may draw: one the arms cannot demonstrate (out of
#: reach, a wrist that would flip) is drawn again, and said so, rather than ending the recording.
MAX_DRAWS = 10


def candidate_frames(scene: Scene) -> tuple[str, ...]:
    counts = Counter(scene.categories())
    unique = [c for c in dict.fromkeys(scene.categories()) if counts[c] == 1]
    return tuple(unique) + (ROBOT_BASE_FRAME,)


def randomised(scene: Scene, rng: np.random.Generator, task: DemonstrationTask,
               also_picked: tuple[str, ...] = ()) -> Scene:
    """The scene with every object moved a little, re-drawn until the placement is valid."""
    for _ in range(200):
        placements = {
            o.id: (o.x_m + rng.uniform(-1, 1) * task.placement_jitter_m,
                   o.y_m + rng.uniform(-1, 1) * task.placement_jitter_m,
                   o.yaw_deg + rng.uniform(-1, 1) * task.yaw_jitter_deg)
            for o in scene.objects
        }
        candidate = scene.with_positions(placements)
        try:
            validate(candidate, check_reach=False)
        except SceneError:
            continue
        if not all(gripper_fits(candidate, c) for c in (task.object_category, *also_picked)):
            continue
        return candidate
    raise SceneError(f"{scene.source}: could not find a valid random placement of the objects")


#: The gripper's housing is about 9 cm across: a person demonstrating leaves this much room between
#: the grasp point of the object to pick and the edge of any other object, metres.
GRIPPER_CLEARANCE_M = 0.05


def gripper_fits(scene: Scene, category: str) -> bool:
    """Every object of ``category`` has room for the gripper around its grasp point (no rim in the way)."""
    picked = [o for o in scene.objects if o.category == category]
    for obj in picked:
        spec = CATEGORIES[obj.category]
        gx, gy, _ = spec.grasp_offset_m
        c, s_ = math.cos(obj.yaw_rad), math.sin(obj.yaw_rad)
        point = (obj.x_m + c * gx - s_ * gy, obj.y_m + s_ * gx + c * gy)
        for other in scene.objects:
            if other is obj:
                continue
            for x, y, r in footprint_in_table(CATEGORIES[other.category], other.x_m, other.y_m, other.yaw_rad):
                if math.hypot(x - point[0], y - point[1]) < r + GRIPPER_CLEARANCE_M:
                    return False
    return True


def pose_in_frames(tool: Pose, frames: dict[str, Pose]) -> dict[str, Pose]:
    """The end effector's pose in each frame: what a demonstration records at an action."""
    return {name: tool.relative_to(frame) for name, frame in frames.items()}


def demonstration_frames(scene: Scene, *tasks: DemonstrationTask) -> tuple[tuple[str, ...], dict[str, str]]:
    """The candidate frames of ``scene`` and the object id behind each (all but the robot base).

    Raises :class:`SceneError` unless the object to move and the target each appear exactly once:
    a demonstration in a scene with two bananas would not say which one it meant.
    """
    counts = Counter(scene.categories())
    for category in dict.fromkeys(c for task in tasks for c in (task.object_category, task.target_category)):
        if counts[category] != 1:
            raise SceneError(
                f"{scene.source}: demonstrations need exactly one {category} in the scene (found {counts[category]}); "
                "give a --scene with one of each, or leave --scene out for a built-in one"
            )
    frames = candidate_frames(scene)
    return frames, {c: scene.first_of(c).id for c in frames if c != ROBOT_BASE_FRAME}


async def record_demonstrations_async(scene: Scene, n: int, out_dir: str | os.PathLike[str] | None, seed: int = 0,
                                      clock: Clock | None = None, robot_model: str = "primitive",
                                      task: DemonstrationTask | Sequence[DemonstrationTask] | None = None
                                      ) -> DemonstrationSet:
    """Record ``n`` demonstrations of ``task`` in ``scene``; write them to ``out_dir`` when given.

    ``task`` may be several steps, done one after the other in each demonstration (the banana into
    the bowl, then the apple into the cup): each demonstration then holds a pick and a release per step.
    """
    steps = (task or DemonstrationTask(),) if task is None or isinstance(task, DemonstrationTask) else tuple(task)
    if n < 1:
        raise SceneError(f"need at least one demonstration, got {n}")
    if not steps:
        raise SceneError("a task needs at least one step")
    for step in steps:
        if step.action not in ("drop", "place"):
            raise SceneError(f"demonstrated action must be drop or place, got {step.action!r}")
    moved = [step.object_category for step in steps]
    if len(set(moved)) != len(moved):
        raise SceneError(f"each step moves another object; {', '.join(moved)} names one twice")
    frames, frame_ids = demonstration_frames(scene, *steps)
    rng = np.random.default_rng(seed)
    clock = clock or SimClock()
    world = await SimWorld.open(scene, robot_model=robot_model, seed=seed)
    demos: list[Demonstration] = []
    try:
        for k in range(n):
            name = f"demo{k + 1}"
            for draw in range(1, MAX_DRAWS + 1):
                placed = randomised(scene, rng, steps[0], tuple(moved[1:]))
                await world.physics.call(world.reset_scene, placed)
                try:
                    demos.append(await _one(world, clock, steps, frame_ids, rng, name))
                    break
                except SkillError as exc:
                    if draw == MAX_DRAWS:
                        raise SkillError(f"{name}: no placement of {MAX_DRAWS} drawn could be demonstrated; "
                                         f"the last: {exc}") from exc
                    log.warning("%s: %s; drawing the objects' placement again (%d of at most %d)",
                                name, exc, draw + 1, MAX_DRAWS)
            log.info("recorded demonstration %d/%d", k + 1, n)
    finally:
        await asyncio.to_thread(world.close)
    demo_set = DemonstrationSet(frames, ROBOT_BASE_FRAME, tuple(demos), str(out_dir or ""))
    if out_dir is not None:
        await asyncio.to_thread(write_demonstrations, demo_set, out_dir)
    return demo_set


def frames_now(world: SimWorld, frame_ids: dict[str, str]) -> dict[str, Pose]:
    """Every candidate frame as it is now (ground truth), the robot base included."""
    truth = world.object_frames()
    frames = {name: truth[obj] for name, obj in frame_ids.items()}
    frames[ROBOT_BASE_FRAME] = Pose()
    return frames


async def _one(world: SimWorld, clock: Clock, steps: tuple[DemonstrationTask, ...], frame_ids: dict[str, str],
               rng: np.random.Generator, name: str) -> Demonstration:
    stop = asyncio.Event()
    robot = SimRobot(world, clock)
    physics = clock.create_task(run_physics(world, clock, stop), f"sim-{name}")
    actions: list[DemonstratedAction] = []

    async def step(task: DemonstrationTask) -> None:
        obj_id, target_id = frame_ids[task.object_category], frame_ids[task.target_category]
        obj_frame = world.object_frames()[obj_id]
        noise = rng.normal(0.0, task.position_noise_m, 3)
        yaw = obj_frame.yaw_rad + math.radians(rng.normal(0.0, task.yaw_noise_deg))
        depth = task.grasp_depth_for(task.object_category)
        grasp = Pose(obj_frame.position + np.array([noise[0], noise[1], -depth + 0.3 * noise[2]]),
                     quat_from_rpy(math.pi, 0.0, yaw))
        # the pose the person holds the gripper at when it closes, in the frames of that moment
        frames_at_grasp = frames_now(world, frame_ids)
        await robot.pick(grasp)
        actions.append(DemonstratedAction("pick", pose_in_frames(grasp, frames_at_grasp), name))
        target_frame = world.object_frames()[target_id]
        offset = task.release_offset_for(task.object_category, task.target_category) + \
            rng.normal(0.0, task.position_noise_m, 3)
        if task.action == "place":
            offset[2] = 0.0
        release = Pose(target_frame.transform_point(offset),
                       quat_from_rpy(math.pi, 0.0, target_frame.yaw_rad + math.radians(rng.normal(0, task.yaw_noise_deg))))
        frames_then = frames_now(world, frame_ids)
        if task.action == "drop":
            await robot.drop(release)
        else:
            await robot.place(release)
            # A person lowers until the object rests, and that is what is recorded: where the tool was then.
            if robot.last_release_m is not None:
                release = Pose(robot.last_release_m.copy(), release.orientation)
        actions.append(DemonstratedAction(task.action, pose_in_frames(release, frames_then), name))

    async def guide() -> None:
        for task in steps:
            await step(task)

    try:
        await clock.create_task(guide(), f"demonstrator-{name}")
    finally:
        stop.set()
        await physics
    return Demonstration(name, tuple(actions))


def record_demonstrations(scene: Scene, n: int, out_dir: str | os.PathLike[str] | None, seed: int = 0,
                          clock: Clock | None = None, robot_model: str = "primitive",
                          task: DemonstrationTask | Sequence[DemonstrationTask] | None = None) -> DemonstrationSet:
    """Blocking form of :func:`record_demonstrations_async` (runs its own event loop).

    Inside a running loop, await :func:`record_demonstrations_async` instead.
    """
    try:
        asyncio.get_running_loop()
        in_loop = True
    except RuntimeError:
        in_loop = False
    if in_loop:
        raise RuntimeError("record_demonstrations called inside an event loop: await record_demonstrations_async")
    return asyncio.run(record_demonstrations_async(scene, n, out_dir, seed, clock, robot_model, task))
