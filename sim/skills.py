"""The simulated YuMi's skills: pick, drop, place, open the gripper, go home.

Each skill plans on the kinematics worker (:class:`sim.skill_planner.SkillPlanner`) and streams the plan
(:class:`sim.motion.ArmMotion`); :class:`sim.robot.SimRobot` wraps them behind the
:class:`core.robot.Robot` protocol (and takes an arm home when a skill is cancelled).

Motions: up to the travel height, across in joint space (a corridor that keeps the tool above
every object and pointing down; yaw chosen freely where the task allows), then straight down,
slowly for the last centimetres. So the hand never sweeps through other objects, and carrying
across the table does not run the wrist into its limits.

The arm is chosen by reachability: every arm that reaches the grasp is a candidate; the one that
also reaches where the object will go wins (``release_hint`` when the caller knows it, otherwise
the containers in the scene), the arm on the object's side on a tie. When the caller gives a
``release_hint`` that no arm reaches together with the grasp, the pick fails with
:class:`~core.robot.UnreachableError` before anything moves.

Grasping closes both fingers (PyBullet ignores ``<mimic>``), requires both to touch the same
object, then fixes it to the tool (friction grasps are flaky in PyBullet) and verifies the hold
after the lift: the object must have risen with the gripper and stay between the fingers.

Which grasp: the one asked for, pointing down, with either arm; else the same grasp slid along an
elongated object; else those grasps with the gripper rolled about its long axis (one finger riding
over a neighbour's tip); else, for an object no grasp clears (on its side after a slip), its middle
with the fingers allowed to land on it. Never one that lands on a neighbour: that is refused.

A place comes down only until the held object touches what is under it (a guarded descent), so
it rests where it can, never pressed on into a container. Releasing (drop and place) is gentle: the arm stops over the target, settles, lets go and opens,
waits until the object has left the fingers, and retreats straight up before going home. A drop
lowers the held object only as far as its lowest point stays ``drop_clearance_m`` above the rims
of the containers under it (measured from the object's actual hold), so it falls in rather than
being pushed through a wall.
"""

from __future__ import annotations

import logging
import math

import numpy as np

from core.clock import Clock
from core.errors import ClarifyError
from core.pose import Pose, yaw_of
from core.robot import GraspMissedError, ObjectSlippedError, SkillError, UnreachableError
from sim.kinematics import HOME_Q
from sim.motion import ArmMotion, MotionSettings, Segment, command_close, command_open, open_grippers
from sim.objects import footprint_in_table
from sim.skill_planner import PICK_ROLLS_RAD, PLACE_TURNS_RAD, GraspCandidate, SkillPlanner
from sim.robot_model import ARMS, FINGER_TRAVEL_M
from sim.world import SimWorld

log = logging.getLogger(__name__)

#: Minimum finger joint value (each finger) that counts as "closed on something", metres.
MIN_GRASP_FINGER_M = 0.004
#: The held object must stay this close (horizontally) to the tool point, metres.
HOLD_TOLERANCE_M = 0.04
#: Drops may turn the wrist to any of these yaws (relative to the current one): a drop ignores yaw.
DROP_TURNS_RAD = tuple(k * math.pi / 4 for k in (0, 1, -1, 2, -2, 3, -3, 4))
#: How far a drop may move its release point toward the robot when the point is just out of reach
#: (the container's opening is wider than this; the drop tolerance is 10 cm).
DROP_SHIFTS_M = (0.0, 0.015, 0.03)


#: How far along its control steps a transport loses the object in each slip phase
#: (core.robot.SLIP_PHASES): the carry and the last descent over the target are one streamed route.
SLIP_AT_FRACTION: dict[str, float] = {"pick": 0.5, "carry": 0.3, "drop": 0.85}


#: A planned pick: the arm's release score (higher reaches better), the arm, its route, the slide (metres).
_Candidate = tuple[int, str, list[Segment], float]


class PhysicsNotRunningError(ClarifyError, RuntimeError):
    """A skill was started with no physics task stepping the world."""


def require_physics(world: SimWorld) -> None:
    """Raise :class:`PhysicsNotRunningError` unless the physics task steps ``world``."""
    if not world.physics_running:
        raise PhysicsNotRunningError(
            "the physics task is not running: start sim.physics.run_physics(world, clock, stop) first"
        )


class Skills:
    """The skills on one world; they plan, stream and check, and remember the arm that acts next."""

    def __init__(self, world: SimWorld, clock: Clock, settings: MotionSettings, planner_seed: int) -> None:
        self.world = world
        self.clock = clock
        self.settings = settings
        self.planner = SkillPlanner(world, settings, planner_seed)
        self.motion = ArmMotion(world, clock, settings)
        #: The arm a pick chose last: the one whose gripper "the" gripper is while nothing is held.
        self.next_arm = "right"
        #: Fault injection: the next transport of a held object in this phase loses it (None: none armed).
        self.slip_next: str | None = None
        self.last_arm: str | None = None
        #: The release point of the latest drop/place, after the rim adjustment (for tests, reports).
        self.last_release_m: np.ndarray | None = None
        #: How far each arm's latest grasp slid from the object's grasp frame (the hold check allows it).
        self._slide_m: dict[str, float] = {}

    # -- the skills -------------------------------------------------------------------------------

    async def open_gripper(self) -> None:
        """Open every gripper that holds nothing."""
        arms = [a for a, s in self.world.arms.items() if s.held is None and not s.gripper_open]
        await open_grippers(self.world, self.clock, arms, self.settings.gripper_time_s)

    async def pick(self, grasp_in_base: Pose, release_hint: Pose | None) -> None:
        """Choose the arm, approach from above, close on the object, lift and verify the hold."""
        world = self.world
        if any(state.held is not None for state in world.arms.values()):
            raise SkillError("pick: a gripper already holds an object; drop or place it first")
        target = np.asarray(grasp_in_base.position, dtype=float)
        yaw = yaw_of(grasp_in_base.orientation)
        where = f"({target[0]:.3f}, {target[1]:.3f}, {target[2]:.3f})"
        candidates: list[_Candidate] = []
        reasons: list[str] = []
        scores: dict[str, int] = {}
        # The grasp asked for with either arm first; only when neither is clear, the same grasp slid
        # along the object (nearest the asked point first), again with either arm.
        grasps = await world.kinematics.call(self.planner.grasp_candidates, target, yaw)
        touching = await world.kinematics.call(self.planner.touching_at, target)
        for grasp in grasps:
            for arm in _arms_for(float(target[1])):
                found = await self._plan_candidate(arm, grasp, touching, False, release_hint, scores, reasons)
                if found is not None:
                    candidates.append(found)
            if _enough(candidates, scores, release_hint):
                if grasp.slide_m:
                    log.info("pick: the grasp at %s is blocked; grasping %.0f mm along the object instead",
                             where, grasp.slide_m * 1000)
                break
        rolled: list[GraspCandidate] = []
        if not candidates:
            # Every grasp pointing down is blocked (a neighbour's tip under an open finger at every
            # slide): the same grasps with the gripper rolled about the object's long axis, one finger
            # riding over what blocks it.
            rolled = await world.kinematics.call(self.planner.rolled_candidates, target, grasps)
            for grasp in rolled:
                for arm in _arms_for(float(target[1])):
                    found = await self._plan_candidate(arm, grasp, touching, False, release_hint, scores, [])
                    if found is not None:
                        candidates.append(found)
                if _enough(candidates, scores, release_hint):
                    log.info("pick: no grasp pointing down at %s is clear; grasping %.0f mm along the object with "
                             "the gripper rolled %.0f degrees", where, grasp.slide_m * 1000, math.degrees(grasp.roll_rad))
                    break
        if not candidates:
            # No grasp clears the object itself (lying on its side after a slip, say): its middle as it
            # lies, the fingers allowed to land on it, never on a neighbour (the slipped banana of
            # tests/agent/test_end_to_end.py is picked so).
            for arm in _arms_for(float(target[1])):
                found = await self._plan_candidate(arm, grasps[0], touching, True, release_hint, scores, [])
                if found is not None:
                    candidates.append(found)
            if candidates:
                log.warning("pick: no grasp at %s clears the object with open fingers; grasping it as it lies", where)
        if not candidates:
            slid = sorted({round(abs(g.slide_m) * 1000) for g in grasps if g.slide_m})  # mm
            tried = []
            if slid:
                span = f"{slid[0]}" if len(slid) == 1 else f"{slid[0]} to {slid[-1]}"
                tried.append(f"slid {span} mm along it either way")
            if rolled:
                tried.append(f"rolled up to {math.degrees(max(PICK_ROLLS_RAD)):.0f} degrees")
            also = f"; {' and '.join(tried)}: no clear grasp" if tried else ""
            raise UnreachableError(f"pick: no arm reaches {where} pointing down ({'; '.join(reasons)}{also})")
        if release_hint is not None and all(c[0] == 0 for c in candidates):
            r = release_hint.position
            raise UnreachableError(
                f"pick: no arm reaches both the grasp at {where} and the release at "
                f"({r[0]:.3f}, {r[1]:.3f}, {r[2]:.3f})"
            )
        best = max(c[0] for c in candidates)
        _, arm, route, slide = _tie_broken([c for c in candidates if c[0] == best], float(target[1]), release_hint)
        self._slide_m[arm] = abs(slide)
        self.next_arm = arm
        self.last_arm = arm
        await self.home_idle(except_arm=arm)
        if not world.arms[arm].gripper_open:
            await open_grippers(world, self.clock, [arm], self.settings.gripper_time_s)
        await self._run(arm, route, FINGER_TRAVEL_M)
        # close both fingers until they stop
        await command_close(world, arm)
        await self.motion.wait_fingers(arm)
        world.set_gripper_open(arm, False)
        fingers = await world.physics.call(world.finger_positions, arm)
        contacts = await world.physics.call(world.finger_contacts, arm)
        gripped = [obj for obj, n in contacts.items() if n == 2]
        if min(fingers) < MIN_GRASP_FINGER_M or not gripped:
            raise GraspMissedError(f"pick: the {arm} gripper closed on nothing at {where}")
        obj_id = gripped[0]
        await world.physics.call(world.attach, arm, obj_id)
        start_z = world.object_frames()[obj_id].position[2]
        travel_z = self.planner.travel_z()
        lift = await world.kinematics.call(self.planner.plan_vertical, arm, travel_z)
        await self._run(arm, [lift], None, slip_phase="pick")
        await self._verify_hold(arm, obj_id, min_rise_m=0.5 * (travel_z - target[2]), start_z=start_z)
        log.info("picked %s (%s) with the %s arm", obj_id, world.specs[obj_id].name, arm)

    async def release(self, pose: Pose, lower: bool) -> None:
        """Drop (``lower`` False: let go over ``pose``) or place (lower to ``pose``) the held object."""
        world = self.world
        holding = [a for a, s in world.arms.items() if s.held is not None]
        verb = "place" if lower else "drop"
        if not holding:
            raise SkillError(f"{verb}: no gripper holds an object")
        arm = holding[0]
        obj_id = world.arms[arm].held
        assert obj_id is not None
        s = self.settings
        await self.home_idle(except_arm=arm)
        target = np.asarray(pose.position, dtype=float).copy()
        hang, reach = await world.physics.call(world.held_extent, arm)
        if not lower:
            rim = self._rim_under(target[:2], reach, exclude=obj_id)
            lowest_tool_z = rim + s.drop_clearance_m + hang
            if target[2] < lowest_tool_z:
                log.debug("drop: release raised from %.3f to %.3f m to clear the rim at %.3f m",
                          target[2], lowest_tool_z, rim)
                target[2] = lowest_tool_z
        self.last_release_m = target.copy()
        travel_z = max(self.planner.travel_z(hang), float(target[2]))
        tool_yaw = yaw_of(world.snapshot.tools[arm].orientation)
        if lower:
            yaws = [yaw_of(pose.orientation) + t for t in PLACE_TURNS_RAD]
        else:
            yaws = [tool_yaw + t for t in DROP_TURNS_RAD]
        # a place may touch what it puts the object on; a drop stays clear of everything but what it holds
        touching = {obj_id} | (set(self._objects_under(target[:2], reach, obj_id)) if lower else set())
        # A drop lands anywhere in the container: at the edge of the arm's reach, release a little
        # closer to the robot rather than not at all (a place keeps its pose).
        shifts = (0.0,) if lower else DROP_SHIFTS_M
        toward_base = -target[:2] / max(float(np.linalg.norm(target[:2])), 1e-9)
        first_error: UnreachableError | None = None
        for shift in shifts:
            shifted = target.copy()
            shifted[:2] += shift * toward_base
            try:
                route = await world.kinematics.call(self.planner.plan_descent, arm, shifted, yaws, travel_z, hang,
                                                    frozenset(touching))
            except UnreachableError as exc:
                first_error = first_error or exc
                continue
            if shift:
                log.info("drop: released %.0f mm closer to the robot to stay in reach", shift * 1000)
            self.last_release_m = shifted.copy()
            break
        else:
            assert first_error is not None
            raise UnreachableError(f"{verb}: {first_error}") from first_error
        # A place comes down until what it holds rests on what is under it, never pressing on into it
        # (a carrot longer than the bowl's bottom rests on its wall, above the pose asked for).
        guard_from = len(self.motion.control_steps(arm, route[:-1])) if lower else -1
        if await self._run(arm, route, None, slip_phase=("carry", "drop"), stop_on_touch_from=guard_from):
            self.last_release_m = world.snapshot.tools[arm].position.copy()
            log.info("place: %s rests on what is under it with the tool at %.3f m, %.0f mm above the pose asked for",
                     obj_id, self.last_release_m[2], 1000 * (self.last_release_m[2] - target[2]))
        await self._verify_hold(arm, obj_id, min_rise_m=None, start_z=None)
        await self.motion.settle_tool(arm)
        await world.physics.call(world.release, arm)
        await command_open(world, arm)
        await self.motion.wait_released(arm, obj_id)
        world.set_gripper_open(arm, True)
        retreat = await world.kinematics.call(self.planner.plan_vertical, arm, travel_z)
        await self._run(arm, [retreat], FINGER_TRAVEL_M)
        require_physics(world)
        await self.home_idle(except_arm=None)
        log.info("%s %s with the %s arm", "placed" if lower else "dropped", obj_id, arm)

    async def home_idle(self, except_arm: str | None) -> None:
        """Home every arm (but ``except_arm``) that holds nothing and is away from home."""
        for arm, state in self.world.arms.items():
            if state.held is not None or arm == except_arm:
                continue
            if float(np.max(np.abs(np.array(HOME_Q[arm]) - np.array(state.q)))) < 1e-3:
                continue
            route = await self.world.kinematics.call(self.planner.plan_home, arm)
            await self._run(arm, route, FINGER_TRAVEL_M if state.gripper_open else 0.0)

    async def park(self) -> None:
        """Open every empty closed gripper, one after the other, and take the empty arms home."""
        for arm, state in self.world.arms.items():
            if state.held is None and not state.gripper_open:
                await open_grippers(self.world, self.clock, [arm], self.settings.gripper_time_s)
        await self.home_idle(except_arm=None)

    # -- internals --------------------------------------------------------------------------------

    async def _plan_candidate(self, arm: str, grasp: GraspCandidate, touching: frozenset[str],
                              fingers_may_land_on_it: bool, release_hint: Pose | None, scores: dict[str, int],
                              reasons: list[str]) -> _Candidate | None:
        """Plan ``grasp`` with ``arm``: (release score, arm, route, slide), or None when it is refused.

        The refusal of an unslid grasp goes to ``reasons`` (the error quotes them); each arm's release
        score is computed once per pick, into ``scores``.
        """
        world = self.world
        try:
            route = await world.kinematics.call(self.planner.plan_pick, arm, grasp.position_m, grasp.yaw_rad,
                                                touching, fingers_may_land_on_it, bool(grasp.slide_m or grasp.roll_rad),
                                                grasp.roll_rad, grasp.roll_axis_below_m)
        except UnreachableError as exc:
            log.debug("pick: %s arm, grasp slid %.0f mm, rolled %.0f deg%s: %s", arm, grasp.slide_m * 1000,
                      math.degrees(grasp.roll_rad),
                      ", fingers on the object allowed" if fingers_may_land_on_it else "", exc)
            if not grasp.slide_m and not grasp.roll_rad:
                reasons.append(str(exc))
            return None
        if arm not in scores:
            scores[arm] = await world.kinematics.call(self.planner.release_reach, arm, release_hint)
        return scores[arm], arm, route, grasp.slide_m

    async def _run(self, arm: str, segments: list[Segment], finger_m: float | None,
                   slip_phase: str | tuple[str, ...] = (), stop_on_touch_from: int = -1) -> bool:
        """Stream the segments' joint paths; a transport of a held object may lose it (fault injection).

        ``slip_phase``: the phases (:data:`core.robot.SLIP_PHASES`) this transport is, where an armed slip
        (:attr:`slip_next`) or a random one (``world.slip_probability``, half-way) may happen.
        ``stop_on_touch_from``: see :meth:`sim.motion.ArmMotion.stream`; returns whether it stopped so.
        """
        world = self.world
        steps = self.motion.control_steps(arm, segments)
        phases = (slip_phase,) if isinstance(slip_phase, str) else slip_phase
        slip_at = -1
        if phases and world.arms[arm].held is not None:
            if self.slip_next in phases:
                slip_at = int(len(steps) * SLIP_AT_FRACTION[self.slip_next])
                self.slip_next = None
            elif world.slip_probability > 0 and world.rng.random() < world.slip_probability:
                slip_at = len(steps) // 2
        return await self.motion.stream(arm, steps, finger_m, slip_at, stop_on_touch_from)

    async def _verify_hold(self, arm: str, obj_id: str, min_rise_m: float | None, start_z: float | None) -> None:
        """The object must be near the tool (the grasp point between the fingers) and have risen.

        Near: its frame within ``HOLD_TOLERANCE_M`` of the tool, plus however far the grasp slid along it.
        """
        world = self.world
        state = world.arms[arm]
        frame = world.object_frames()[obj_id]
        tool = world.snapshot.tools[arm]
        offset_xy = float(np.linalg.norm(frame.position[:2] - tool.position[:2]))
        rose = True
        if min_rise_m is not None and start_z is not None:
            rose = frame.position[2] - start_z >= min_rise_m
        if state.held != obj_id or offset_xy > HOLD_TOLERANCE_M + self._slide_m.get(arm, 0.0) or not rose:
            if state.held is not None:
                await world.physics.call(world.release, arm)
            raise ObjectSlippedError(f"the {arm} gripper lost {obj_id} ({world.specs[obj_id].name})")

    def _objects_under(self, xy: np.ndarray, radius_m: float, exclude: str) -> list[str]:
        """Objects whose footprint comes within ``radius_m`` of ``xy``."""
        under = []
        for obj_id, pose in self.world.object_poses().items():
            if obj_id == exclude:
                continue
            circles = footprint_in_table(self.world.specs[obj_id], float(pose.position[0]), float(pose.position[1]),
                                         yaw_of(pose.orientation))
            if any(math.hypot(x - xy[0], y - xy[1]) < r + radius_m for x, y, r in circles):
                under.append(obj_id)
        return under

    def _rim_under(self, xy: np.ndarray, radius_m: float, exclude: str) -> float:
        """Top of the tallest object whose footprint comes within ``radius_m`` of ``xy`` (0: the table)."""
        poses = self.world.object_poses()
        return max((float(poses[o].position[2]) + self.world.specs[o].height_m
                    for o in self._objects_under(xy, radius_m, exclude)), default=0.0)


def _enough(candidates: list[_Candidate], scores: dict[str, int], release_hint: Pose | None) -> bool:
    """Done looking: an arm can take a planned grasp to the release, or no arm reaches the release at all."""
    usable = [c for c in candidates if release_hint is None or c[0] > 0]
    return bool(usable) or bool(candidates and all(scores.get(a) == 0 for a in ARMS))


def _tie_broken(best: list[_Candidate], object_y_m: float, release_hint: Pose | None) -> _Candidate:
    """Of the candidates that reach the release equally well, the arm on the object's side; but the
    arm on the release's side when the release lies across the middle and farther out than the object.

    Why: carrying from one side of the table to far out on the other, the arm on the object's side
    ends at the edge of its reach, where the way across turns its wrist over (a banana picked at
    y 0.22 m could not be taken to a bowl at y -0.29 m); the other arm reaches both with room.
    """
    if release_hint is not None:
        release_y_m = float(release_hint.position[1])
        if release_y_m * object_y_m < 0 and abs(release_y_m) > abs(object_y_m):
            return next((c for c in best if c[1] == _arms_for(release_y_m)[0]), best[0])
    return best[0]  # candidates come with the arm on the object's side first


def _arms_for(y_m: float) -> tuple[str, ...]:
    """Both arms, the one on the object's side first (it wins a tie)."""
    return ARMS if y_m < 0 else tuple(reversed(ARMS))


__all__ = ["SLIP_AT_FRACTION", "Skills", "PhysicsNotRunningError", "require_physics", "MIN_GRASP_FINGER_M", "HOLD_TOLERANCE_M"]
