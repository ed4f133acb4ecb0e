"""SimRobot: the :class:`bt.robot.Robot` interface on the simulated YuMi.

Skills plan a Cartesian route (up, over, down, so the hand never sweeps through other objects),
solve it with IK in the kinematic client, then stream joint targets to the physics client at
``control_hz``, sleeping on the injected Clock between control steps; the physics task
(:func:`sim.physics.run_physics`) moves the arm in between. Under a SimClock a pick takes a few
simulated seconds and little wall time.

The arm is chosen by reachability: the arm on the object's side first, the other if that one
cannot reach. Grasping closes both fingers (PyBullet ignores ``<mimic>``), requires both to touch
the same object, then fixes it to the tool (friction grasps are flaky in PyBullet) and verifies the
hold after the lift: the object must have risen with the gripper and stay between the fingers.

Fault injection: ``slip_probability`` (per transport, from the world's seeded generator) or
:meth:`SimRobot.force_slip` lets the next transport drop the object, which the skill reports as
:class:`~bt.robot.ObjectSlippedError`.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np

from agent.clock import Clock
from bt.robot import GraspMissedError, ObjectSlippedError, SkillError, UnreachableError
from sim.kinematics import HOME_Q, IkSolution, reached
from sim.objects import CATEGORIES
from sim.reach import down_pose
from sim.robot_model import ARMS, FINGER_TRAVEL_M
from sim.world import SimWorld
from vision.geometry import Pose, yaw_of

log = logging.getLogger(__name__)

#: Minimum finger joint value (each finger) that counts as "closed on something", metres.
MIN_GRASP_FINGER_M = 0.004
#: The held object must stay this close (horizontally) to the tool point, metres.
HOLD_TOLERANCE_M = 0.04


class PhysicsNotRunningError(RuntimeError):
    """A skill was started with no physics task stepping the world."""


@dataclass(frozen=True)
class MotionSettings:
    """How skills move; speeds in m/s and rad/s, rates in hertz."""

    control_hz: float = 60.0
    tool_speed_m_s: float = 0.35
    approach_speed_m_s: float = 0.15  # the last centimetres down to a grasp or placement
    waypoint_spacing_m: float = 0.02
    approach_height_m: float = 0.08  # above a grasp / release point the slow approach starts
    clearance_m: float = 0.10  # travel height above the tallest object
    settle_timeout_s: float = 1.0
    gripper_time_s: float = 0.5


def _close_enough(sol: IkSolution, final: bool) -> bool:
    """Key poses need the IK tolerance; via points between them may be a few millimetres off."""
    if final:
        return reached(sol)
    return sol.position_error_m <= 0.004 and sol.angle_error_rad <= 0.05


def _slerp(a: np.ndarray, b: np.ndarray, t: float) -> np.ndarray:
    if float(np.dot(a, b)) < 0:
        b = -b
    dot = min(1.0, float(np.dot(a, b)))
    if dot > 0.9995:
        q = a + t * (b - a)
        return q / np.linalg.norm(q)
    theta = math.acos(dot)
    return (math.sin((1 - t) * theta) * a + math.sin(t * theta) * b) / math.sin(theta)


class SimRobot:
    """The YuMi in :class:`SimWorld` behind the :class:`bt.robot.Robot` protocol."""

    def __init__(self, world: SimWorld, clock: Clock, settings: MotionSettings | None = None) -> None:
        self.world = world
        self.clock = clock
        self.settings = settings or MotionSettings()
        self._next_arm = "right"
        self._force_slip = False
        self.last_arm: str | None = None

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

    async def pick(self, grasp_in_base: Pose) -> None:
        """Approach from above, close on the object at ``grasp_in_base``, lift and verify the hold."""
        self._require_physics()
        if self.is_holding():
            raise SkillError("pick: a gripper already holds an object; drop or place it first")
        target = np.asarray(grasp_in_base.position, dtype=float)
        yaw = yaw_of(grasp_in_base.orientation)
        plans = []
        for arm in self._arms_for(float(target[1])):
            try:
                plans.append(await self._plan_route(arm, target, yaw))
            except UnreachableError:
                continue
        plan = None
        if plans:
            # both arms reach: take the one that also reaches the containers (where it will likely drop)
            scores = [await self.world.kinematics.call(self._containers_reached, arm) for arm, _ in plans]
            plan = plans[int(np.argmax(scores))]
        if plan is None:
            raise UnreachableError(
                f"pick: no arm reaches ({target[0]:.3f}, {target[1]:.3f}, {target[2]:.3f}) pointing down"
            )
        arm, route = plan
        self._next_arm = arm
        self.last_arm = arm
        state = self.world.arms[arm]
        if not state.gripper_open:
            await self.world.physics.call(self.world._hold_arm, arm, state.q, FINGER_TRAVEL_M)
            await self.clock.sleep(self.settings.gripper_time_s)
            state.gripper_open = True
        await self._follow(arm, route, FINGER_TRAVEL_M)
        # close both fingers until they stop
        await self.world.physics.call(self.world._hold_arm, arm, state.q, 0.0, 25.0)
        await self._wait_fingers(arm)
        state.gripper_open = False
        fingers = await self.world.physics.call(self.world.finger_positions, arm)
        contacts = await self.world.physics.call(self.world.finger_contacts, arm)
        gripped = [obj for obj, n in contacts.items() if n == 2]
        if min(fingers) < MIN_GRASP_FINGER_M or not gripped:
            raise GraspMissedError(
                f"pick: the {arm} gripper closed on nothing at ({target[0]:.3f}, {target[1]:.3f}, {target[2]:.3f})"
            )
        obj_id = gripped[0]
        await self.world.physics.call(self.world.attach, arm, obj_id)
        start_z = self.world.object_frames()[obj_id].position[2]
        lift = await self._plan_line(arm, [target + np.array([0, 0, self._travel_z() - target[2]])])
        await self._follow(arm, lift, None, may_slip=True)
        await self._verify_hold(arm, obj_id, min_rise_m=0.5 * (self._travel_z() - target[2]), start_z=start_z)
        log.info("picked %s (%s) with the %s arm", obj_id, self.world.specs[obj_id].name, arm)

    async def drop(self, release_in_base: Pose) -> None:
        """Carry the held object over ``release_in_base`` (tool pose), let go and retreat."""
        await self._release_at(release_in_base, lower=False)

    async def place(self, place_in_base: Pose) -> None:
        """Lower the held object until the tool reaches ``place_in_base``, release and retreat."""
        await self._release_at(place_in_base, lower=True)

    async def home(self) -> None:
        """Move every empty arm back to its home pose (out of the camera's way)."""
        self._require_physics()
        for arm, state in self.world.arms.items():
            q_now = np.array(state.q)
            q_home = np.array(HOME_Q[arm])
            steps = max(2, int(np.max(np.abs(q_home - q_now)) / 1.5 * self.settings.control_hz))
            path = [tuple(q_now + (q_home - q_now) * (k / steps)) for k in range(1, steps + 1)]
            await self._stream(arm, path, None if not state.gripper_open else FINGER_TRAVEL_M)

    # -- internals ---------------------------------------------------------------------------------

    def _require_physics(self) -> None:
        if not self.world.physics_running:
            raise PhysicsNotRunningError(
                "the physics task is not running: start sim.physics.run_physics(world, clock, stop) first"
            )

    def _arms_for(self, y_m: float) -> tuple[str, ...]:
        return ARMS if y_m < 0 else tuple(reversed(ARMS))

    def _travel_z(self) -> float:
        tallest = max((CATEGORIES[o.category].height_m for o in self.world.scene.objects), default=0.0)
        return max(0.20, tallest + self.settings.clearance_m)

    async def _release_at(self, pose: Pose, lower: bool) -> None:
        self._require_physics()
        holding = [a for a, s in self.world.arms.items() if s.held is not None]
        verb = "place" if lower else "drop"
        if not holding:
            raise SkillError(f"{verb}: no gripper holds an object")
        arm = holding[0]
        state = self.world.arms[arm]
        obj_id = state.held
        assert obj_id is not None
        target = np.asarray(pose.position, dtype=float)
        # a parallel gripper is symmetric; a drop does not care about yaw, so it may turn a quarter too
        turns = (0.0, math.pi, math.pi / 2, -math.pi / 2) if not lower else (0.0, math.pi)
        _, route = await self._plan_route(arm, target, yaw_of(pose.orientation), turns=turns)
        await self._follow(arm, route, None, may_slip=True)
        await self._verify_hold(arm, obj_id, min_rise_m=None, start_z=None)
        await self.world.physics.call(self.world.release, arm)
        await self.world.physics.call(self.world._hold_arm, arm, state.q, FINGER_TRAVEL_M)
        await self.clock.sleep(self.settings.gripper_time_s)
        state.gripper_open = True
        retreat = await self._plan_line(arm, [np.array([target[0], target[1], max(self._travel_z(), target[2])])])
        await self._follow(arm, retreat, FINGER_TRAVEL_M)
        await self.home()
        log.info("%s %s with the %s arm", "placed" if lower else "dropped", obj_id, arm)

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

    async def _plan_route(self, arm: str, target: np.ndarray, yaw: float,
                          turns: tuple[float, ...] = (0.0, math.pi)) -> tuple[str, list[tuple[float, ...]]]:
        """Up to travel height, over to above the target, down; raises UnreachableError."""
        travel_z = max(self._travel_z(), float(target[2]))
        return arm, await self.world.kinematics.call(self._solve_route, arm, target, yaw, travel_z, turns)

    async def _plan_line(self, arm: str, points: list[np.ndarray]) -> list[tuple[float, ...]]:
        return await self.world.kinematics.call(self._solve_points, arm, points, None)

    def _solve_route(self, arm: str, target: np.ndarray, yaw: float, travel_z: float,
                     turns: tuple[float, ...]) -> list[tuple[float, ...]]:
        start = self._commanded_tool(arm)
        p0 = start.position
        approach_z = min(travel_z, float(target[2]) + self.settings.approach_height_m)
        best: list[tuple[float, ...]] | None = None
        best_cost = float("inf")
        last_error = ""
        for turn in turns:
            candidate_yaw = yaw + turn
            q_end = down_pose(target, candidate_yaw).orientation
            keys = [
                (np.array([p0[0], p0[1], max(travel_z, p0[2])]), start.orientation),
                (np.array([target[0], target[1], travel_z]), q_end),
                (np.array([target[0], target[1], approach_z]), q_end),
                (target.copy(), q_end),
            ]
            try:
                path = self._solve_keys(arm, start, keys)
            except UnreachableError as exc:
                last_error = str(exc)
                continue
            cost = float(sum(np.abs(np.array(a) - np.array(b)).sum() for a, b in zip(path, path[1:])))
            if cost < best_cost:
                best, best_cost = path, cost
        if best is None:
            raise UnreachableError(last_error or f"the {arm} arm cannot reach {target}")
        return best

    def _solve_points(self, arm: str, points: list[np.ndarray], _: object) -> list[tuple[float, ...]]:
        start = self._commanded_tool(arm)
        return self._solve_keys(arm, start, [(p, start.orientation) for p in points])

    def _containers_reached(self, arm: str) -> int:
        """How many containers' drop points ``arm`` reaches (kinematics thread)."""
        ik = self.world.ik
        assert ik is not None
        count = 0
        for obj_id, frame in self.world.object_frames().items():
            if self.world.specs[obj_id].opening_radius_m <= 0:
                continue
            point = frame.position + np.array([0.0, 0.0, 0.10])
            if any(reached(ik.solve(arm, down_pose(point, t), restarts=1)) for t in (0.0, math.pi / 2)):
                count += 1
        return count

    def _commanded_tool(self, arm: str) -> Pose:
        """Tool pose at the last commanded joint values (kinematics thread)."""
        assert self.world.ik is not None
        return self.world.ik.forward(arm, self.world.arms[arm].q)

    def _solve_keys(self, arm: str, start: Pose, keys: list[tuple[np.ndarray, np.ndarray]]) -> list[tuple[float, ...]]:
        """IK along straight lines between key poses, every ``waypoint_spacing_m``; the joint path."""
        ik = self.world.ik
        assert ik is not None
        q = tuple(self.world.arms[arm].q)
        path: list[tuple[float, ...]] = []
        prev_p, prev_o = start.position, start.orientation
        for p, o in keys:
            dist = float(np.linalg.norm(p - prev_p))
            turn = 2 * math.acos(min(1.0, abs(float(np.dot(prev_o, o)))))
            n = max(1, int(math.ceil(max(dist / self.settings.waypoint_spacing_m, turn / 0.15))))
            for k in range(1, n + 1):
                t = k / n
                pose = Pose(prev_p + (p - prev_p) * t, _slerp(prev_o, o, t))
                final = k == n
                sol: IkSolution = ik.solve(arm, pose, seed=q, restarts=0)
                if not _close_enough(sol, final):
                    sol = ik.solve(arm, pose, seed=q, restarts=3)
                if not _close_enough(sol, final):
                    raise UnreachableError(
                        f"the {arm} arm cannot reach ({pose.position[0]:.3f}, {pose.position[1]:.3f}, "
                        f"{pose.position[2]:.3f}) (off by {sol.position_error_m * 1000:.0f} mm)"
                    )
                if path and float(np.max(np.abs(np.array(sol.q) - np.array(q)))) > 1.0:
                    raise UnreachableError(f"the {arm} arm would flip its wrist on the way to {p}")
                q = sol.q
                path.append(q)
            prev_p, prev_o = p, o
        return path

    async def _follow(self, arm: str, waypoints: list[tuple[float, ...]], finger_m: float | None,
                      may_slip: bool = False) -> None:
        """Stream the joint path at the tool speed, then wait for the arm to settle."""
        s = self.settings
        per_step = s.tool_speed_m_s / s.control_hz
        steps: list[tuple[float, ...]] = []
        q_prev = np.array(self.world.arms[arm].q)
        for q in waypoints:
            q_arr = np.array(q)
            n = max(1, int(math.ceil(s.waypoint_spacing_m / per_step)))
            for k in range(1, n + 1):
                steps.append(tuple(q_prev + (q_arr - q_prev) * (k / n)))
            q_prev = q_arr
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
