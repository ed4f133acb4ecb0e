"""The simulated world: a PyBullet physics client with the table, the YuMi and the scene's objects.

Why one class: the physics client, the kinematic (IK) client, the objects' ids and the cached
robot state belong together and are created and torn down together. Every PyBullet call runs on
the world's workers (:mod:`core.worker`): ``physics`` owns the physics client, ``kinematics`` the
IK client, so the event loop never blocks and IK can run while physics steps.

Ground truth for tests and reports is served from a snapshot refreshed after every physics chunk,
so :meth:`SimWorld.object_poses` and :meth:`SimWorld.object_frames` are instantaneous and never
touch PyBullet from the loop.
"""

from __future__ import annotations

import asyncio
import logging
import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from sim.kinematics import KinematicModel
from sim.objects import CATEGORIES, CategorySpec, build
from sim.robot_model import ARMS, FINGER_TRAVEL_M, OPEN_FORCE_N, RobotParts, prepared_urdf, resolve_parts
from sim.scene import Scene, SceneError
from core.worker import SingleThreadWorker
from core.pose import Pose, quat_from_yaw, rotation_matrix, yaw_of
from core.workspace import TABLE_CENTRE_M, TABLE_HALF_EXTENTS_M

log = logging.getLogger(__name__)

PHYSICS_HZ = 240.0
ROBOT_BASE_FRAME = "abb_yumi_base_link"
#: The camera sees the YuMi's coarse (collision) meshes unless asked otherwise: see sim/robot_model.py.
DEFAULT_ROBOT_VISUAL = "coarse"


#: How far past the opening they closed to the fingers are driven while they hold an object, metres.
GRIP_SQUEEZE_M = 0.001
#: The fingers' top speed, metres per second (a full stroke in the skills' 0.5 s gripper time). Without
#: it they slam shut: the first to touch a banana pushes it 9 mm aside and the other goes into it, so
#: they close on nothing and the banana tips onto its side, where it is no longer detected.
FINGER_SPEED_M_S = 0.05


@dataclass
class ArmState:
    """Cached per-arm state the robot's instantaneous queries read.

    Read it anywhere; change it only through the world's methods (:meth:`SimWorld.hold_arm`,
    :meth:`SimWorld.set_gripper_open`, :meth:`SimWorld.attach`, :meth:`SimWorld.release`), so the cache
    and the physics client cannot disagree.
    """

    q: tuple[float, ...]
    gripper_open: bool = True
    held: str | None = None  # object id
    constraint: int | None = None
    #: While an object is held: the fingers' target, the opening they closed to less a squeeze (metres).
    grip_m: float | None = None


@dataclass
class Snapshot:
    """Object poses (body frame) after the latest physics chunk, and the simulated time of it."""

    poses: dict[str, Pose] = field(default_factory=dict)
    tools: dict[str, Pose] = field(default_factory=dict)
    physics_time_s: float = 0.0


def _body_frame(com_position: Sequence[float], orientation: Sequence[float], com_offset_m: Sequence[float]) -> Pose:
    """An object's body frame from its centre of mass's pose (PyBullet's base pose) and the offset of
    that centre in the body frame: the body frame is the centre moved back by the rotated offset.

    Plain floats: every physics chunk takes one per object, and numpy's pose algebra cost most of it.
    """
    r0, r1, r2, r3, r4, r5, r6, r7, r8 = rotation_matrix(orientation)
    ox, oy, oz = com_offset_m
    rx, ry, rz = r0 * ox + r1 * oy + r2 * oz, r3 * ox + r4 * oy + r5 * oz, r6 * ox + r7 * oy + r8 * oz
    px, py, pz = com_position
    return Pose(np.array([px - rx, py - ry, pz - rz]), np.array(orientation))


class SimWorld:
    """The simulated YuMi world; create with :meth:`create` (blocking) or :meth:`open` (async)."""

    def __init__(self, scene: Scene, robot_model: str, camera_size: tuple[int, int], seed: int,
                 slip_probability: float, robot_visual: str = DEFAULT_ROBOT_VISUAL) -> None:
        from sim.bullet import load_pybullet

        pb = load_pybullet()

        self.pb = pb
        self.scene = scene
        self.robot_model = robot_model
        self.robot_visual = robot_visual
        self.camera_size = camera_size
        self.rng = np.random.default_rng(seed)
        self.slip_probability = slip_probability
        self.physics = SingleThreadWorker("sim-physics")
        self.kinematics = SingleThreadWorker("sim-kinematics")
        self.client: int = -1
        self.robot: int = -1
        self.table: int = -1
        self.parts: RobotParts | None = None
        self.ik: KinematicModel | None = None
        self.bodies: dict[str, int] = {}
        self.specs: dict[str, CategorySpec] = {}
        self.arms: dict[str, ArmState] = {}
        self.snapshot = Snapshot()
        self.steps = 0
        self.physics_running = False
        self._closed = False

    # -- construction ---------------------------------------------------------------------------

    @classmethod
    def create(cls, scene: Scene, robot_model: str = "yumi", camera_size: tuple[int, int] = (640, 480),
               seed: int = 0, slip_probability: float = 0.0, robot_visual: str = DEFAULT_ROBOT_VISUAL) -> SimWorld:
        """Build the world (blocking: call outside the event loop, or use :meth:`open`).

        ``robot_visual``: how the yumi model looks to the camera, "coarse" (its collision meshes:
        renders about ten times faster) or "full" (the fine visual meshes, for a person watching).
        """
        if not 0.0 <= slip_probability <= 1.0:
            raise SceneError(f"slip_probability must be in [0, 1], got {slip_probability}")
        world = cls(scene, robot_model, camera_size, seed, slip_probability, robot_visual)
        try:
            # physics first: a GUI client must be PyBullet's client 0, or getDebugVisualizerCamera
            # answers zeros (pybullet 3.2.7) and the window's mouse cannot be turned into rays
            world.physics.call_sync(world._build_physics)
            world.kinematics.call_sync(world._build_kinematics)
        except BaseException:
            world.close()
            raise
        return world

    @classmethod
    async def open(cls, scene: Scene, robot_model: str = "yumi", camera_size: tuple[int, int] = (640, 480),
                   seed: int = 0, slip_probability: float = 0.0,
                   robot_visual: str = DEFAULT_ROBOT_VISUAL) -> SimWorld:
        """:meth:`create` from inside the event loop, without blocking it."""
        return await asyncio.to_thread(cls.create, scene, robot_model, camera_size, seed, slip_probability,
                                       robot_visual)

    def _build_kinematics(self) -> None:
        self.ik = KinematicModel()

    def _connect(self) -> int:
        """Open the physics client (worker thread). Why a method: the GUI lead-through
        (sim/leadthrough.py) overrides it to open PyBullet's window instead of a DIRECT client."""
        return self.pb.connect(self.pb.DIRECT)

    def _build_physics(self) -> None:
        from sim.kinematics import HOME_Q

        pb = self.pb
        self.client = self._connect()
        cid = self.client
        pb.setGravity(0, 0, -9.81, physicsClientId=cid)
        pb.setTimeStep(1.0 / PHYSICS_HZ, physicsClientId=cid)
        pb.setPhysicsEngineParameter(numSolverIterations=60, physicsClientId=cid)
        hx, hy, hz = TABLE_HALF_EXTENTS_M
        col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[hx, hy, hz], physicsClientId=cid)
        vis = pb.createVisualShape(pb.GEOM_BOX, halfExtents=[hx, hy, hz], rgbaColor=[0.72, 0.6, 0.45, 1],
                                   physicsClientId=cid)
        self.table = pb.createMultiBody(0, col, vis, [TABLE_CENTRE_M[0], TABLE_CENTRE_M[1], -hz], physicsClientId=cid)
        pb.changeDynamics(self.table, -1, lateralFriction=0.7, physicsClientId=cid)
        self.robot = pb.loadURDF(str(prepared_urdf(self.robot_model, self.robot_visual)), [0, 0, 0], useFixedBase=True,
                                 flags=pb.URDF_ENABLE_CACHED_GRAPHICS_SHAPES, physicsClientId=cid)
        self.parts = resolve_parts(cid, self.robot)
        for arm_name, arm in self.parts.arms.items():
            for j, v in zip(arm.joints, HOME_Q[arm_name]):
                pb.resetJointState(self.robot, j, v, physicsClientId=cid)
            for link in arm.finger_links:
                pb.changeDynamics(self.robot, link, lateralFriction=1.2, physicsClientId=cid)
            for j in arm.fingers:
                pb.resetJointState(self.robot, j, FINGER_TRAVEL_M, physicsClientId=cid)
            self.arms[arm_name] = ArmState(q=tuple(HOME_Q[arm_name]))
            self.hold_arm(arm_name, HOME_Q[arm_name], FINGER_TRAVEL_M)
        for obj in self.scene.objects:
            spec = CATEGORIES[obj.category]
            self.bodies[obj.id] = build(pb, cid, spec, obj.x_m, obj.y_m, obj.yaw_rad)
            self.specs[obj.id] = spec
            # Objects at rest may sleep while no arm moves (see hold_arm): resting contacts with the
            # table are most of a physics step (docs/measurements.md).
            pb.changeDynamics(self.bodies[obj.id], -1, activationState=pb.ACTIVATION_STATE_ENABLE_SLEEPING,
                              physicsClientId=cid)
        self._settle(0.3)

    def reset_scene(self, scene: Scene) -> None:
        """Move the same objects to ``scene``'s placements and the arms home (worker thread).

        Why: reloading the YuMi's meshes takes a second; the demonstrator records several
        demonstrations in one world.
        """
        from sim.kinematics import HOME_Q

        pb, cid = self.pb, self.client
        if [o.category for o in scene.objects] != [o.category for o in self.scene.objects]:
            raise SceneError("reset_scene needs the same objects in the same order")
        assert self.parts is not None
        for arm_name, arm in self.parts.arms.items():
            self._release(arm_name)
            for j, v in zip(arm.joints, HOME_Q[arm_name]):
                pb.resetJointState(self.robot, j, v, physicsClientId=cid)
            for j in arm.fingers:
                pb.resetJointState(self.robot, j, FINGER_TRAVEL_M, physicsClientId=cid)
            self.arms[arm_name] = ArmState(q=tuple(HOME_Q[arm_name]))
            self.hold_arm(arm_name, HOME_Q[arm_name], FINGER_TRAVEL_M)
        for obj in scene.objects:
            spec = self.specs[obj.id]
            com = np.array(spec.com_offset_m)
            c, s = math.cos(obj.yaw_rad), math.sin(obj.yaw_rad)
            pos = (obj.x_m + c * com[0] - s * com[1], obj.y_m + s * com[0] + c * com[1], com[2] + 0.0005)
            pb.resetBasePositionAndOrientation(self.bodies[obj.id], pos, tuple(quat_from_yaw(obj.yaw_rad)),
                                               physicsClientId=cid)
            pb.resetBaseVelocity(self.bodies[obj.id], [0, 0, 0], [0, 0, 0], physicsClientId=cid)
        self.scene = scene
        self._settle(0.3)

    def _settle(self, seconds: float) -> None:
        self.step(int(seconds * PHYSICS_HZ))

    # -- worker-thread operations ---------------------------------------------------------------

    def step(self, n: int) -> None:
        """Advance physics by ``n`` steps of 1/240 s and refresh the snapshot (worker thread)."""
        pb, cid = self.pb, self.client
        for _ in range(n):
            pb.stepSimulation(physicsClientId=cid)
        self.steps += n
        poses = {}
        for obj_id, body in self.bodies.items():
            pos, orn = pb.getBasePositionAndOrientation(body, physicsClientId=cid)
            poses[obj_id] = _body_frame(pos, orn, self.specs[obj_id].com_offset_m)
        tools = {arm: self.tool_pose(arm) for arm in self.arms}
        self.snapshot = Snapshot(poses, tools, self.steps / PHYSICS_HZ)

    def hold_arm(self, arm_name: str, q: Sequence[float] | np.ndarray, finger_m: float,
                 finger_force_n: float = OPEN_FORCE_N) -> None:
        """Set the arm's and both fingers' position targets, and cache ``q`` as the arm's (worker thread).

        ``finger_force_n``: the fingers' motor force (:func:`sim.robot_model.finger_force_n`).
        """
        assert self.parts is not None
        arm = self.parts.arms[arm_name]
        pb, cid = self.pb, self.client
        pb.setJointMotorControlArray(self.robot, list(arm.joints), pb.POSITION_CONTROL,
                                     targetPositions=[float(v) for v in q], forces=[300.0] * 7,
                                     positionGains=[0.3] * 7, physicsClientId=cid)
        for finger in arm.fingers:  # one by one: only the single-joint call takes a speed limit
            pb.setJointMotorControl2(self.robot, finger, pb.POSITION_CONTROL, targetPosition=finger_m,
                                     force=finger_force_n, positionGain=0.2, maxVelocity=FINGER_SPEED_M_S,
                                     physicsClientId=cid)
        self.arms[arm_name].q = tuple(q)
        # Every motion wakes every object, so while an arm moves physics runs as it did without
        # sleeping (woken by touch alone, a dropped banana was flung out of the bowl: tests/sim).
        for body in self.bodies.values():
            pb.changeDynamics(body, -1, activationState=pb.ACTIVATION_STATE_WAKE_UP, physicsClientId=cid)

    def set_gripper_open(self, arm_name: str, is_open: bool) -> None:
        """Record whether the arm's gripper is open now (the robot's cached query reads it)."""
        self.arms[arm_name].gripper_open = is_open

    def joint_positions(self, arm_name: str) -> tuple[float, ...]:
        assert self.parts is not None
        arm = self.parts.arms[arm_name]
        return tuple(s[0] for s in self.pb.getJointStates(self.robot, list(arm.joints), physicsClientId=self.client))

    def finger_positions(self, arm_name: str) -> tuple[float, float]:
        assert self.parts is not None
        arm = self.parts.arms[arm_name]
        s = self.pb.getJointStates(self.robot, list(arm.fingers), physicsClientId=self.client)
        return float(s[0][0]), float(s[1][0])

    def tool_pose(self, arm_name: str) -> Pose:
        assert self.parts is not None
        state = self.pb.getLinkState(self.robot, self.parts.arms[arm_name].tool_link, computeForwardKinematics=True,
                                     physicsClientId=self.client)
        return Pose(np.array(state[4]), np.array(state[5]))

    def finger_contacts(self, arm_name: str) -> dict[str, int]:
        """Object id -> how many fingers (0-2) touch it."""
        assert self.parts is not None
        arm = self.parts.arms[arm_name]
        out: dict[str, int] = {}
        for obj_id, body in self.bodies.items():
            n = sum(
                1 for link in arm.finger_links
                if self.pb.getContactPoints(self.robot, body, linkIndexA=link, physicsClientId=self.client)
            )
            if n:
                out[obj_id] = n
        return out

    def attach(self, arm_name: str, obj_id: str) -> None:
        """Fix ``obj_id`` to the arm's tool at their current relative pose (worker thread)."""
        assert self.parts is not None
        pb, cid = self.pb, self.client
        tool = self.tool_pose(arm_name)
        pos, orn = pb.getBasePositionAndOrientation(self.bodies[obj_id], physicsClientId=cid)
        rel = Pose(np.array(pos), np.array(orn)).relative_to(tool)
        # parent frame: where the object's COM sits in the tool frame; child frame: the COM itself
        constraint = pb.createConstraint(
            self.robot, self.parts.arms[arm_name].tool_link, self.bodies[obj_id], -1, pb.JOINT_FIXED,
            [0, 0, 0], list(rel.position), [0, 0, 0], parentFrameOrientation=list(rel.orientation),
            physicsClientId=cid,
        )
        pb.changeConstraint(constraint, maxForce=200.0, physicsClientId=cid)
        state = self.arms[arm_name]
        state.constraint = constraint
        # The weld carries the object; the fingers only keep touching it. Driven on toward closed
        # (the target of the closing), they pressed on for a whole transport, tunnelled into the
        # welded banana (one finger 1 cm past closed) and flung it when they opened over the bowl.
        state.grip_m = max(0.0, min(self.finger_positions(arm_name)) - GRIP_SQUEEZE_M)
        state.held = obj_id

    def held_extent(self, arm_name: str) -> tuple[float, float]:
        """How far the held object reaches below the tool point and around it, metres (worker thread).

        From the object's bounding box as it hangs now, so a drop can keep it above the rims
        whatever the grasp left it like; (0, 0) when the arm holds nothing.
        """
        held = self.arms[arm_name].held
        if held is None:
            return 0.0, 0.0
        lo, hi = (np.array(v) for v in self.pb.getAABB(self.bodies[held], physicsClientId=self.client))
        tool = self.tool_pose(arm_name).position
        corners = [(x, y) for x in (lo[0], hi[0]) for y in (lo[1], hi[1])]
        reach = max(math.hypot(x - tool[0], y - tool[1]) for x, y in corners)
        return max(0.0, float(tool[2] - lo[2])), float(reach)

    def held_touches(self, arm_name: str) -> bool:
        """Does the held object touch anything but the robot: the table, another object (worker thread)?"""
        held = self.arms[arm_name].held
        if held is None:
            return False
        body = self.bodies[held]
        return any(int(c[2]) not in (self.robot, body)
                   for c in self.pb.getContactPoints(bodyA=body, physicsClientId=self.client))

    def _release(self, arm_name: str) -> str | None:
        state = self.arms.get(arm_name)
        if state is None:
            return None
        if state.constraint is not None:
            self.pb.removeConstraint(state.constraint, physicsClientId=self.client)
        held = state.held
        state.constraint = None
        state.held = None
        state.grip_m = None
        return held

    def release(self, arm_name: str) -> str | None:
        """Remove the grasp constraint; returns the object id that was held (worker thread)."""
        return self._release(arm_name)

    def take_away(self, obj_id: str) -> None:
        """A person lifts ``obj_id`` off the table and keeps it (worker thread; experiment e-remove).

        The body is parked, static, far outside the camera's view, so perception sees it vanish.
        """
        pb, cid = self.pb, self.client
        if obj_id not in self.bodies:
            raise SceneError(f"no object {obj_id!r} to take away (known: {', '.join(self.bodies)})")
        body = self.bodies[obj_id]
        pb.resetBaseVelocity(body, [0, 0, 0], [0, 0, 0], physicsClientId=cid)
        pb.changeDynamics(body, -1, mass=0.0, physicsClientId=cid)
        pb.resetBasePositionAndOrientation(body, (2.5, 0.0, 0.05), (0, 0, 0, 1), physicsClientId=cid)
        self.step(1)

    # -- ground truth (instantaneous: from the snapshot) ----------------------------------------

    def object_poses(self) -> dict[str, Pose]:
        """Body frame (footprint centre, z up when upright) of every object, keyed by scene id."""
        return dict(self.snapshot.poses)

    def object_categories(self) -> dict[str, str]:
        return {o.id: o.category for o in self.scene.objects}

    def object_frames(self) -> dict[str, Pose]:
        """Each object's grasp frame (see sim/objects.py): origin at the grasp point, z up, x = yaw.

        A rotationally symmetric object's frame is aligned with the base (yaw 0), as vision sees it.
        """
        frames = {}
        for obj_id, pose in self.snapshot.poses.items():
            spec = self.specs[obj_id]
            point = pose.transform_point(np.array(spec.grasp_offset_m))
            yaw = 0.0 if spec.rotationally_symmetric else yaw_of(pose.orientation)
            frames[obj_id] = Pose(point, quat_from_yaw(yaw))
        return frames

    def held_object(self) -> str | None:
        for state in self.arms.values():
            if state.held is not None:
                return state.held
        return None

    @property
    def physics_time_s(self) -> float:
        return self.snapshot.physics_time_s

    # -- tear-down ------------------------------------------------------------------------------

    def close(self) -> None:
        """Disconnect both clients and stop the workers; safe to call twice."""
        if self._closed:
            return
        self._closed = True
        if self.client >= 0:
            try:
                self.physics.call_sync(self.pb.disconnect, self.client)
            except Exception:  # noqa: BLE001 - already disconnected
                pass
        if self.ik is not None:
            self.kinematics.call_sync(self.ik.close)
        self.physics.close()
        self.kinematics.close()

    def __enter__(self) -> SimWorld:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


__all__ = ["SimWorld", "ArmState", "PHYSICS_HZ", "ROBOT_BASE_FRAME", "ARMS"]
