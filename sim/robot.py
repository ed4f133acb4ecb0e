"""SimRobot: the :class:`core.robot.Robot` interface on the simulated YuMi.

A skill is planned on the kinematics worker (:mod:`sim.planner`), then streamed as joint targets to
the physics client at ``control_hz``, sleeping on the injected Clock between control steps; the
physics task (:func:`sim.physics.run_physics`) moves the arm in between. Under a SimClock a
pick-and-drop takes about ten simulated seconds and about a second of wall time.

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

Releasing (drop and place) is gentle: the arm stops over the target, settles, lets go and opens,
waits until the object has left the fingers, and retreats straight up before going home. A drop
lowers the held object only as far as its lowest point stays ``drop_clearance_m`` above the rims
of the containers under it (measured from the object's actual hold), so it falls in rather than
being pushed through a wall.

Fault injection: ``slip_probability`` (per transport, from the world's seeded generator) or
:meth:`SimRobot.force_slip` lets the next transport drop the object, which the skill reports as
:class:`~core.robot.ObjectSlippedError`.
"""

from __future__ import annotations

from core.errors import ClarifyError
import asyncio
import logging
import math
from dataclasses import dataclass

import numpy as np

from core.clock import Clock
from core.robot import GraspMissedError, ObjectSlippedError, SkillError, UnreachableError
from sim.kinematics import HOME_Q
from sim.objects import CATEGORIES, footprint_in_table
from sim.planner import ArmPlanner, Config, Corridor, joint_distance
from sim.reach import down_pose
from sim.robot_model import ARMS, FINGER_TRAVEL_M
from sim.world import SimWorld
from core.pose import Pose, yaw_of

log = logging.getLogger(__name__)

#: Minimum finger joint value (each finger) that counts as "closed on something", metres.
MIN_GRASP_FINGER_M = 0.004
#: The held object must stay this close (horizontally) to the tool point, metres.
HOLD_TOLERANCE_M = 0.04
#: Drops may turn the wrist to any of these yaws (relative to the current one): a drop ignores yaw.
DROP_TURNS_RAD = tuple(k * math.pi / 4 for k in (0, 1, -1, 2, -2, 3, -3, 4))
#: A place keeps the object's yaw; the symmetric gripper may still hold it turned by a half.
PLACE_TURNS_RAD = (0.0, math.pi, -math.pi)
#: A pick may turn the grasp this far off the requested yaw (fingers clear of a neighbour), with a
#: ranking cost per radian of deviation; the grasp across the object stays a grasp across it.
PICK_YAW_DEVIATIONS_RAD = (0.0, 0.2, -0.2, 0.4, -0.4)
PICK_YAW_COST_PER_RAD = 4.0
#: How far a drop may move its release point toward the robot when the point is just out of reach
#: (the container's opening is wider than this; the drop tolerance is 10 cm).
DROP_SHIFTS_M = (0.0, 0.015, 0.03)
#: When the caller gives no release hint, how high above a container's frame the arm must reach.
CONTAINER_REACH_HEIGHT_M = 0.13



@dataclass(frozen=True)
class Segment:
    """Joint waypoints, the tool position at each (for timing), and the tool speed, m/s."""

    waypoints: list[Config]
    tool_m: list[np.ndarray]
    speed_m_s: float


class PhysicsNotRunningError(ClarifyError, RuntimeError):
    """A skill was started with no physics task stepping the world."""


@dataclass(frozen=True)
class MotionSettings:
    """How skills move; speeds in m/s and rad/s, rates in hertz, heights and distances in metres."""

    control_hz: float = 60.0
    tool_speed_m_s: float = 0.35
    approach_speed_m_s: float = 0.15  # the last centimetres down to a grasp or release, and back up
    waypoint_spacing_m: float = 0.02
    approach_height_m: float = 0.08  # above a grasp / release point the slow approach starts
    clearance_m: float = 0.10  # travel height of the tool above the tallest object
    corridor_clearance_m: float = 0.04  # between transports' via points: lowest point over the tallest object
    drop_clearance_m: float = 0.02  # a dropped object's lowest point above the rims under it
    settle_timeout_s: float = 1.0
    gripper_time_s: float = 0.5
    release_timeout_s: float = 2.0  # waiting for a released object to leave the fingers
    max_joint_speed_rad_s: float = 1.5


class SimRobot:
    """The YuMi in :class:`SimWorld` behind the :class:`core.robot.Robot` protocol."""

    def __init__(self, world: SimWorld, clock: Clock, settings: MotionSettings | None = None) -> None:
        self.world = world
        self.clock = clock
        self.settings = settings or MotionSettings()
        self._next_arm = "right"
        self._force_slip = False
        self._planner: ArmPlanner | None = None
        self._parking: asyncio.Task[None] | None = None
        self._planner_seed = int(world.rng.integers(1 << 31))
        self.last_arm: str | None = None
        #: The release point of the latest drop/place, after the rim adjustment (for tests, reports).
        self.last_release_m: np.ndarray | None = None

    # -- instantaneous queries (cached state only) -----------------------------------------------

    def gripper_is_open(self) -> bool:
        return self.world.arms[self._acting_arm()].gripper_open

    def is_holding(self) -> bool:
        return any(state.held is not None for state in self.world.arms.values())

    def held_object(self) -> str | None:
        """Scene id of the held object, or None (ground truth, for tests and reports)."""
        return self.world.held_object()

    def force_slip(self) -> None:
        """Make the next transport of a held object lose it (fault injection for tests)."""
        self._force_slip = True

    def _acting_arm(self) -> str:
        for arm, state in self.world.arms.items():
            if state.held is not None:
                return arm
        return self._next_arm

    # -- skills ------------------------------------------------------------------------------------

    async def open_gripper(self) -> None:
        """Open every gripper that holds nothing."""
        self._require_physics()
        arms = [a for a, s in self.world.arms.items() if s.held is None and not s.gripper_open]
        if not arms:
            return
        for arm in arms:
            await self.world.physics.call(self.world._hold_arm, arm, self.world.arms[arm].q, FINGER_TRAVEL_M)
        await self.clock.sleep(self.settings.gripper_time_s)
        for arm in arms:
            self.world.arms[arm].gripper_open = True

    async def pick(self, grasp_in_base: Pose, release_hint: Pose | None = None) -> None:
        """Approach from above, close on the object at ``grasp_in_base``, lift and verify the hold.

        ``release_hint``: where the object will be dropped or placed next (tool pose), if known;
        the arm must reach it too, else :class:`UnreachableError` before anything moves.
        """
        self._require_physics()
        await self._await_parking()
        try:
            await self._pick(grasp_in_base, release_hint)
        except asyncio.CancelledError:
            self._park_after_cancel()
            raise

    async def _pick(self, grasp_in_base: Pose, release_hint: Pose | None) -> None:
        if self.is_holding():
            raise SkillError("pick: a gripper already holds an object; drop or place it first")
        target = np.asarray(grasp_in_base.position, dtype=float)
        yaw = yaw_of(grasp_in_base.orientation)
        where = f"({target[0]:.3f}, {target[1]:.3f}, {target[2]:.3f})"
        candidates: list[tuple[int, str, list[Segment]]] = []
        reasons = []
        for arm in self._arms_for(float(target[1])):
            try:
                route = await self.world.kinematics.call(self._plan_pick, arm, target, yaw)
            except UnreachableError as exc:
                log.debug("pick: %s arm: %s", arm, exc)
                reasons.append(str(exc))
                continue
            score = await self.world.kinematics.call(self._release_reach, arm, release_hint)
            candidates.append((score, arm, route))
        if not candidates:
            raise UnreachableError(f"pick: no arm reaches {where} pointing down ({'; '.join(reasons)})")
        if release_hint is not None and all(score == 0 for score, _, _ in candidates):
            r = release_hint.position
            raise UnreachableError(
                f"pick: no arm reaches both the grasp at {where} and the release at "
                f"({r[0]:.3f}, {r[1]:.3f}, {r[2]:.3f})"
            )
        best = max(score for score, _, _ in candidates)
        _, arm, route = next(c for c in candidates if c[0] == best)  # ties: the arm on the object's side
        self._next_arm = arm
        self.last_arm = arm
        state = self.world.arms[arm]
        await self._home_idle(except_arm=arm)
        if not state.gripper_open:
            await self.world.physics.call(self.world._hold_arm, arm, state.q, FINGER_TRAVEL_M)
            await self.clock.sleep(self.settings.gripper_time_s)
            state.gripper_open = True
        await self._run(arm, route, FINGER_TRAVEL_M)
        # close both fingers until they stop
        await self.world.physics.call(self.world._hold_arm, arm, state.q, 0.0, 25.0)
        await self._wait_fingers(arm)
        state.gripper_open = False
        fingers = await self.world.physics.call(self.world.finger_positions, arm)
        contacts = await self.world.physics.call(self.world.finger_contacts, arm)
        gripped = [obj for obj, n in contacts.items() if n == 2]
        if min(fingers) < MIN_GRASP_FINGER_M or not gripped:
            raise GraspMissedError(f"pick: the {arm} gripper closed on nothing at {where}")
        obj_id = gripped[0]
        await self.world.physics.call(self.world.attach, arm, obj_id)
        start_z = self.world.object_frames()[obj_id].position[2]
        travel_z = self._travel_z()
        lift = await self.world.kinematics.call(self._plan_vertical, arm, travel_z)
        await self._run(arm, [lift], None, may_slip=True)
        await self._verify_hold(arm, obj_id, min_rise_m=0.5 * (travel_z - target[2]), start_z=start_z)
        log.info("picked %s (%s) with the %s arm", obj_id, self.world.specs[obj_id].name, arm)

    async def drop(self, release_in_base: Pose) -> None:
        """Carry the held object over ``release_in_base`` (tool pose), let go and retreat."""
        await self._release_at(release_in_base, lower=False)

    async def place(self, place_in_base: Pose) -> None:
        """Lower the held object until the tool reaches ``place_in_base``, release and retreat."""
        await self._release_at(place_in_base, lower=True)

    async def home(self) -> None:
        """Move every empty arm back to its home pose (out of the camera's way), up first."""
        self._require_physics()
        await self._home_idle(except_arm=None)

    def occludes_camera(self) -> bool:
        """An arm is still on its way home (core.robot.Robot): it hides part of the table."""
        return self.is_parking()

    def is_parking(self) -> bool:
        """True while an arm left mid-way by a cancelled skill is still on its way home."""
        return self._parking is not None and not self._parking.done()

    async def wait_parked(self, timeout_s: float = 30.0) -> None:
        """Wait until a cancelled skill's arm is home again (perception may look then)."""
        await self._await_parking(timeout_s)

    def _park_after_cancel(self) -> None:
        """A skill was cancelled mid-way: take its empty arm home in the background.

        Why: an arm left hovering over the table occludes the objects from the camera and is in
        the other arm's way. An arm holding an object keeps it (the next drop carries it on).
        The next skill waits for the parking first.
        """
        if self.is_parking() or not self.world.physics_running:
            return
        self._parking = self.clock.create_task(self._park(), "sim-robot-park")

    async def _park(self) -> None:
        try:
            for arm, state in self.world.arms.items():
                if state.held is None and not state.gripper_open:
                    await self.world.physics.call(self.world._hold_arm, arm, state.q, FINGER_TRAVEL_M)
                    await self.clock.sleep(self.settings.gripper_time_s)
                    state.gripper_open = True
            await self._home_idle(except_arm=None)
        except Exception as exc:  # noqa: BLE001 - parking is best effort; the next skill plans from where it is
            log.warning("parking after a cancelled skill failed: %s", exc)

    async def _await_parking(self, timeout_s: float = 30.0) -> None:
        task = self._parking
        if task is None:
            return
        if not task.done():
            try:
                await self.clock.wait_for(asyncio.shield(task), timeout_s)
            except TimeoutError:
                log.warning("an arm is still parking after %.0f s; planning from where it is", timeout_s)
        self._parking = None

    async def _home_idle(self, except_arm: str | None) -> None:
        """Home every arm (but ``except_arm``) that holds nothing and is away from home."""
        for arm, state in self.world.arms.items():
            if state.held is not None or arm == except_arm:
                continue
            if float(np.max(np.abs(np.array(HOME_Q[arm]) - np.array(state.q)))) < 1e-3:
                continue
            route = await self.world.kinematics.call(self._plan_home, arm)
            await self._run(arm, route, FINGER_TRAVEL_M if state.gripper_open else 0.0)

    # -- planning (kinematics thread) -------------------------------------------------------------

    def _planner_on_thread(self) -> ArmPlanner:
        if self._planner is None:
            assert self.world.ik is not None
            self._planner = ArmPlanner(self.world.ik, np.random.default_rng(self._planner_seed))
        return self._planner

    def _segment(self, arm: str, waypoints: list[Config], speed_m_s: float) -> Segment:
        model = self._planner_on_thread().model
        return Segment(waypoints, [model.forward(arm, q).position for q in waypoints], speed_m_s)

    def _corridor(self, travel_z: float, hang_m: float = 0.0) -> Corridor:
        """The tool stays above the tallest object by what hangs below it plus a margin."""
        tallest = max((CATEGORIES[o.category].height_m for o in self.world.scene.objects), default=0.0)
        floor = tallest + hang_m + self.settings.corridor_clearance_m
        return Corridor(min_tool_z_m=min(floor, travel_z - 0.01))

    def _up_first(self, arm: str, travel_z: float) -> tuple[list[Segment], Config]:
        """A straight climb to ``travel_z`` when the tool is below it (e.g. after a missed grasp)."""
        planner = self._planner_on_thread()
        q0: Config = tuple(self.world.arms[arm].q)
        p0 = planner.model.forward(arm, q0).position
        if p0[2] >= travel_z - 0.01:
            return [], q0
        up = planner.line(arm, q0, [np.array([p0[0], p0[1], travel_z])])
        return [self._segment(arm, up, self.settings.approach_speed_m_s)], up[-1]

    def _plan_vertical(self, arm: str, z_m: float) -> Segment:
        """Straight up (or down) to ``z_m`` from where the tool is, slowly: lifts and retreats."""
        planner = self._planner_on_thread()
        q0: Config = tuple(self.world.arms[arm].q)
        p0 = planner.model.forward(arm, q0).position
        path = planner.line(arm, q0, [np.array([p0[0], p0[1], z_m])])
        return self._segment(arm, path, self.settings.approach_speed_m_s)

    def _plan_pick(self, arm: str, target: np.ndarray, yaw: float) -> list[Segment]:
        """Up, across in joint space to above the grasp, straight down; raises UnreachableError."""
        frames = self.world.object_frames()
        # The object to grasp may touch the fingers: the ones whose frame is under the grasp. Horizontal
        # distance only: a banana that fell and rolled has its frame's height off, not its place.
        dist = {o: float(np.linalg.norm(f.position[:2] - target[:2])) for o, f in frames.items()}
        near = [o for o, d in dist.items() if d < 0.06]
        if not near and dist and min(dist.values()) < 0.10:
            near = [min(dist, key=dist.__getitem__)]
        yaws, costs = [], []
        for dev in PICK_YAW_DEVIATIONS_RAD:  # the requested yaw (and its half turns) first
            for turn in PLACE_TURNS_RAD:
                yaws.append(yaw + turn + dev)
                costs.append(PICK_YAW_COST_PER_RAD * abs(dev))
        return self._plan_descent(arm, target, yaws, self._travel_z(), touching=frozenset(near), yaw_costs=costs,
                                  restart_yaws=len(PLACE_TURNS_RAD))

    def _sync_obstacles(self) -> None:
        """The kinematic client mirrors the objects and both arms, for collision checks."""
        assert self.world.ik is not None
        poses = self.world.object_poses()
        self.world.ik.set_scene({o: (self.world.specs[o], p) for o, p in poses.items()},
                                {a: s.q for a, s in self.world.arms.items()})

    def _check_clear(self, arm: str, waypoints: list[Config], ignore: frozenset[str], where: str) -> None:
        """Raise UnreachableError when the arm would touch an object (but ``ignore``) on ``waypoints``."""
        assert self.world.ik is not None
        for q in waypoints[::2] + waypoints[-1:]:
            hits = self.world.ik.collisions(arm, q, ignore)
            if hits:
                names = ", ".join(sorted({self.world.specs[h].name for h in hits}))
                raise UnreachableError(f"the {arm} arm would hit the {names} {where}")

    def _plan_descent(self, arm: str, target: np.ndarray, yaws: list[float], travel_z: float,
                      hang_m: float = 0.0, touching: frozenset[str] = frozenset(),
                      yaw_costs: list[float] | None = None, restart_yaws: int | None = None) -> list[Segment]:
        """Up if needed, across to above ``target``, straight down to it.

        ``touching``: objects the hand may touch at the bottom (what it grasps or carries); every
        other object must stay clear of the whole arm on the way.
        """
        planner = self._planner_on_thread()
        self._sync_obstacles()
        held = frozenset(st.held for st in self.world.arms.values() if st.held is not None)
        s = self.settings
        segments, q0 = self._up_first(arm, travel_z)
        top = max(travel_z, float(target[2]))
        approach_z = min(top, float(target[2]) + s.approach_height_m)
        above = np.array([target[0], target[1], top])
        # key configurations near the current one and near home (the latter keep clear of joint limits)
        candidates = planner.solve_down(arm, above, yaws, q0, yaw_costs=yaw_costs, restart_yaws=restart_yaws)
        last = f"the {arm} arm cannot reach above ({target[0]:.3f}, {target[1]:.3f}) pointing down"
        for yaw, sol in candidates:
            try:
                fast = planner.line(arm, sol.q, [np.array([target[0], target[1], approach_z])])
                slow = planner.line(arm, fast[-1], [target.copy()])
                self._check_clear(arm, fast + slow, held | touching, f"going down to ({target[0]:.3f}, {target[1]:.3f})")
                try:
                    across = planner.joint_path(arm, q0, sol.q, self._corridor(travel_z, hang_m))
                except UnreachableError as exc:  # a straight line across, and down from where it ends
                    log.debug("%s arm, yaw %.0f deg: %s; trying a straight line", arm, math.degrees(yaw), exc)
                    across = planner.line(arm, q0, [above], orientation=down_pose(above, yaw).orientation)
                    fast = planner.line(arm, across[-1], [np.array([target[0], target[1], approach_z])])
                    slow = planner.line(arm, fast[-1], [target.copy()])
                    self._check_clear(arm, fast + slow, held | touching,
                                      f"going down to ({target[0]:.3f}, {target[1]:.3f})")
                self._check_clear(arm, across, held, "on the way across")
            except UnreachableError as exc:
                log.debug("%s arm, yaw %.0f deg: %s", arm, math.degrees(yaw), exc)
                last = str(exc)
                continue
            return segments + [self._segment(arm, across, s.tool_speed_m_s), self._segment(arm, fast, s.tool_speed_m_s),
                               self._segment(arm, slow, s.approach_speed_m_s)]
        raise UnreachableError(last)

    def _plan_home(self, arm: str) -> list[Segment]:
        planner = self._planner_on_thread()
        travel_z = self._travel_z()
        segments, q0 = self._up_first(arm, travel_z)
        try:
            home = planner.joint_path(arm, q0, tuple(HOME_Q[arm]), self._corridor(travel_z))
        except UnreachableError as exc:  # the home pose itself is high; a straight joint move is the fallback
            log.warning("going home the direct way: %s", exc)
            home = planner.joint_path(arm, q0, tuple(HOME_Q[arm]), Corridor(-1.0, math.pi))
        return segments + [self._segment(arm, home, self.settings.tool_speed_m_s)]

    def _release_reach(self, arm: str, hint: Pose | None) -> int:
        """How well ``arm`` reaches where the object goes next: 1/0 for a hint, else containers reached."""
        planner = self._planner_on_thread()
        seed: Config = tuple(HOME_Q[arm])
        yaws = [k * math.pi / 2 for k in range(4)]
        if hint is not None:
            point = np.asarray(hint.position, dtype=float).copy()
            point[2] = max(point[2], CONTAINER_REACH_HEIGHT_M)
            return int(bool(planner.solve_down(arm, point, yaws, seed, restarts=1, first_only=True)))
        count = 0
        for obj_id, frame in self.world.object_frames().items():
            if self.world.specs[obj_id].opening_radius_m <= 0:
                continue
            point = frame.position + np.array([0.0, 0.0, CONTAINER_REACH_HEIGHT_M])
            if planner.solve_down(arm, point, yaws, seed, restarts=1, first_only=True):
                count += 1
        return count

    # -- internals ---------------------------------------------------------------------------------

    def _require_physics(self) -> None:
        if not self.world.physics_running:
            raise PhysicsNotRunningError(
                "the physics task is not running: start sim.physics.run_physics(world, clock, stop) first"
            )

    def _arms_for(self, y_m: float) -> tuple[str, ...]:
        return ARMS if y_m < 0 else tuple(reversed(ARMS))

    def _travel_z(self, hang_m: float = 0.0) -> float:
        """Tool height for moving across: clear of the tallest object, and of it by what hangs below."""
        tallest = max((CATEGORIES[o.category].height_m for o in self.world.scene.objects), default=0.0)
        return max(0.20, tallest + self.settings.clearance_m, tallest + hang_m + self.settings.clearance_m / 2)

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

    async def _release_at(self, pose: Pose, lower: bool) -> None:
        self._require_physics()
        await self._await_parking()
        try:
            await self._release(pose, lower)
        except asyncio.CancelledError:
            self._park_after_cancel()
            raise

    async def _release(self, pose: Pose, lower: bool) -> None:
        holding = [a for a, s in self.world.arms.items() if s.held is not None]
        verb = "place" if lower else "drop"
        if not holding:
            raise SkillError(f"{verb}: no gripper holds an object")
        arm = holding[0]
        state = self.world.arms[arm]
        obj_id = state.held
        assert obj_id is not None
        s = self.settings
        await self._home_idle(except_arm=arm)
        target = np.asarray(pose.position, dtype=float).copy()
        hang, reach = await self.world.physics.call(self.world.held_extent, arm)
        if not lower:
            rim = self._rim_under(target[:2], reach, exclude=obj_id)
            lowest_tool_z = rim + s.drop_clearance_m + hang
            if target[2] < lowest_tool_z:
                log.debug("drop: release raised from %.3f to %.3f m to clear the rim at %.3f m",
                          target[2], lowest_tool_z, rim)
                target[2] = lowest_tool_z
        self.last_release_m = target.copy()
        travel_z = max(self._travel_z(hang), float(target[2]))
        tool_yaw = yaw_of(self.world.snapshot.tools[arm].orientation)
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
                route = await self.world.kinematics.call(self._plan_descent, arm, shifted, yaws, travel_z, hang,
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
        await self._run(arm, route, None, may_slip=True)
        await self._verify_hold(arm, obj_id, min_rise_m=None, start_z=None)
        await self._settle_tool(arm)
        await self.world.physics.call(self.world.release, arm)
        await self.world.physics.call(self.world._hold_arm, arm, state.q, FINGER_TRAVEL_M)
        await self._wait_released(arm, obj_id)
        state.gripper_open = True
        retreat = await self.world.kinematics.call(self._plan_vertical, arm, travel_z)
        await self._run(arm, [retreat], FINGER_TRAVEL_M)
        await self.home()
        log.info("%s %s with the %s arm", "placed" if lower else "dropped", obj_id, arm)

    async def _settle_tool(self, arm: str) -> None:
        """Wait until the tool has stopped (under 0.5 mm per control step) before letting go."""
        dt = 1.0 / self.settings.control_hz
        deadline = self.clock.now() + self.settings.settle_timeout_s
        previous = self.world.snapshot.tools[arm].position.copy()
        still = 0
        while self.clock.now() < deadline and still < 3:
            await self.clock.sleep(dt)
            now = self.world.snapshot.tools[arm].position.copy()
            still = still + 1 if float(np.linalg.norm(now - previous)) < 5e-4 else 0
            previous = now

    async def _wait_released(self, arm: str, obj_id: str) -> None:
        """Wait until the fingers are open, nothing of the object touches them and it has come to rest."""
        dt = 1.0 / self.settings.control_hz
        deadline = self.clock.now() + max(self.settings.release_timeout_s, self.settings.gripper_time_s)
        earliest = self.clock.now() + self.settings.gripper_time_s / 2
        previous = self.world.object_poses()[obj_id].position.copy()
        while self.clock.now() < deadline:
            await self.clock.sleep(dt)
            now = self.world.object_poses()[obj_id].position.copy()
            speed = float(np.linalg.norm(now - previous)) / dt
            previous = now
            if self.clock.now() < earliest:
                continue
            fingers = await self.world.physics.call(self.world.finger_positions, arm)
            contacts = await self.world.physics.call(self.world.finger_contacts, arm)
            if min(fingers) > 0.8 * FINGER_TRAVEL_M and obj_id not in contacts and speed < 0.05:
                return
        log.warning("the released %s did not leave the %s gripper cleanly within %.1f s",
                    obj_id, arm, self.settings.release_timeout_s)

    async def _verify_hold(self, arm: str, obj_id: str, min_rise_m: float | None, start_z: float | None) -> None:
        """The object must be near the tool (the grasp point between the fingers) and have risen."""
        state = self.world.arms[arm]
        frame = self.world.object_frames()[obj_id]
        tool = self.world.snapshot.tools[arm]
        offset_xy = float(np.linalg.norm(frame.position[:2] - tool.position[:2]))
        rose = True
        if min_rise_m is not None and start_z is not None:
            rose = frame.position[2] - start_z >= min_rise_m
        if state.held != obj_id or offset_xy > HOLD_TOLERANCE_M or not rose:
            if state.held is not None:
                await self.world.physics.call(self.world.release, arm)
            state.held = None
            raise ObjectSlippedError(f"the {arm} gripper lost {obj_id} ({self.world.specs[obj_id].name})")

    async def _run(self, arm: str, segments: list[Segment], finger_m: float | None, may_slip: bool = False) -> None:
        """Stream the segments' joint paths, each at its tool speed, then wait for the arm to settle."""
        s = self.settings
        steps: list[tuple[float, ...]] = []
        q_prev = np.array(self.world.arms[arm].q)
        p_prev: np.ndarray | None = self.world.snapshot.tools[arm].position.copy()
        joint_step = s.max_joint_speed_rad_s / s.control_hz
        for segment in segments:
            tool_step = segment.speed_m_s / s.control_hz
            for q, p in zip(segment.waypoints, segment.tool_m):
                q_arr = np.array(q)
                travel = float(np.linalg.norm(p - p_prev)) if p_prev is not None else s.waypoint_spacing_m
                n = max(1, int(math.ceil(max(travel / tool_step, float(np.max(np.abs(q_arr - q_prev))) / joint_step))))
                for k in range(1, n + 1):
                    steps.append(tuple(q_prev + (q_arr - q_prev) * (k / n)))
                q_prev, p_prev = q_arr, p
        slip_at = -1
        if may_slip and self.world.arms[arm].held is not None:
            if self._force_slip or (self.world.slip_probability > 0 and self.world.rng.random() < self.world.slip_probability):
                slip_at = len(steps) // 2
                self._force_slip = False
        await self._stream(arm, steps, finger_m, slip_at)

    async def _stream(self, arm: str, steps: list[tuple[float, ...]], finger_m: float | None, slip_at: int = -1) -> None:
        dt = 1.0 / self.settings.control_hz
        state = self.world.arms[arm]
        finger = finger_m if finger_m is not None else (FINGER_TRAVEL_M if state.gripper_open else 0.0)
        force = 40.0 if finger > 0 else 25.0
        for k, q in enumerate(steps):
            if k == slip_at:
                log.info("fault injection: %s slips from the %s gripper", state.held, arm)
                await self.world.physics.call(self.world.release, arm)
                finger = FINGER_TRAVEL_M  # the fingers spring open: nothing holds the object any more
                state.gripper_open = True
            await self.world.physics.call(self.world._hold_arm, arm, q, finger, force)
            state.q = q
            await self.clock.sleep(dt)
        if steps:
            deadline = self.clock.now() + self.settings.settle_timeout_s
            while self.clock.now() < deadline:
                actual = await self.world.physics.call(self.world.joint_positions, arm)
                if float(np.max(np.abs(np.array(actual) - np.array(steps[-1])))) < 0.01:
                    break
                await self.clock.sleep(dt)

    async def _wait_fingers(self, arm: str) -> None:
        dt = 1.0 / self.settings.control_hz
        previous = None
        deadline = self.clock.now() + self.settings.gripper_time_s
        while self.clock.now() < deadline:
            await self.clock.sleep(dt)
            fingers = await self.world.physics.call(self.world.finger_positions, arm)
            if previous is not None and max(abs(a - b) for a, b in zip(fingers, previous)) < 1e-4:
                break
            previous = fingers


__all__ = ["SimRobot", "MotionSettings", "PhysicsNotRunningError"]
