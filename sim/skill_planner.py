"""The skills' routes in the simulated world: up to the travel height, across, straight down.

:class:`SkillPlanner` plans each skill (pick, drop, place, home) in one world: it reads the world's
objects and the arms' cached state, chooses the grasp (:class:`GraspCandidate`: turned, slid along
an elongated object, or as the last resort rolled about its long axis), and checks that every other
object stays clear of the whole arm on the way. The arm's own motions come from
:class:`sim.arm_planner.ArmPlanner`, which knows only the kinematic model.

Approaches and retreats stay straight vertical lines. The one exception is the last resort of a
pick, a grasp rolled about the object's long axis (``PICK_ROLLS_RAD``): it comes down along its own
tilted tool axis (the fingers move in their plane) and lifts straight up, still rolled; the carry
turns it to pointing down. Everything here runs on the kinematics worker; raise
:class:`~core.robot.UnreachableError` when no plan exists. :mod:`sim.skills` streams the plans.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np

from core.pose import Pose, quat_multiply, rotate, yaw_of
from core.robot import UnreachableError
from sim.arm_planner import ArmPlanner, Config, Corridor
from sim.kinematics import HOME_Q, IkSolution
from sim.motion import MotionSettings, Segment
from sim.objects import CATEGORIES, footprint_in_table
from sim.reach import down_pose
from sim.world import SimWorld

log = logging.getLogger(__name__)


#: A place keeps the object's yaw; the symmetric gripper may still hold it turned by a half.
PLACE_TURNS_RAD = (0.0, math.pi, -math.pi)
#: A pick may turn the grasp this far off the requested yaw (fingers clear of a neighbour), with a
#: ranking cost per radian of deviation; the grasp across the object stays a grasp across it (on a
#: banana, 0.4 rad puts an open finger on it: GRASP_CLEARANCE_M refuses that; a thinner object takes it).
PICK_YAW_DEVIATIONS_RAD = (0.0, 0.1, -0.1, 0.2, -0.2, 0.4, -0.4)
PICK_YAW_COST_PER_RAD = 4.0
#: When the caller gives no release hint, how high above a container's frame the arm must reach.
CONTAINER_REACH_HEIGHT_M = 0.13
#: When the grasp at the requested point is blocked (an open finger on a neighbour's tip), how far
#: along an elongated object's centre line the grasp may slide instead, nearest the requested point
#: first; each shifted grasp stays across the object (its yaw follows the line's local direction).
#: Every 2.5 mm from 1 to 3 cm: the open-finger check on the object itself (GRASP_CLEARANCE_M) passes
#: on a banana only up to 2 to 2.5 cm from its middle, at a yaw 0.1 to 0.2 rad short of the line's
#: local direction (beyond that its straight pads meet the bend: 1 to 4 mm into it at 4 to 6 cm, at
#: yaw deviations 0, +-0.1 and +-0.2 rad), in narrow bands: a crowded scene may be clear at one
#: slide only (22.5 mm and not 20 or 25), hence the fine step. Each refused slide costs a bottom-pose screen per arm
#: (:meth:`SkillPlanner.plan_pick`).
PICK_SLIDES_M = tuple(sign * k * 0.0025 for k in range(4, 13) for sign in (1, -1))
#: A shifted grasp keeps this much of the centre line beyond it (both fingers on the object), metres.
PICK_SLIDE_END_MARGIN_M = 0.01
#: On the way down to a grasp, the open fingers stay this far from the object they will close on,
#: metres. A centred grasp across a banana clears it by about 2.7 mm; turned 0.4 rad, or slid 3 cm
#: along its bend, an open finger lands on it and shoves it (closed on nothing, or on its side).
GRASP_CLEARANCE_M = 0.0005
#: The last resort when every grasp pointing down is refused: the gripper rolled about the object's
#: long axis (its centre line, so both pads stay as far from it as pointing down), the finger on one
#: side riding higher (over a neighbour's tip beside the object) and the other lower. Scenes with a
#: neighbour's tip under a finger at every slide and yaw pointing down are clear rolled 20 degrees,
#: 1.5 to 2.5 cm along the banana; at 25 degrees the lower fingertip meets the table. Both ways, the smaller roll first; each costs an IK per yaw and arm, so a refusal
#: (every roll of every slide) screens rolls only every ``PICK_ROLL_SLIDE_STEP_M`` along the object,
#: at fewer yaws: about 500 IKs, some 5 s.
PICK_ROLLS_RAD = tuple(sign * math.radians(deg) for deg in (10.0, 20.0) for sign in (1, -1))
#: The yaw deviations a rolled grasp tries (with the half turn).
PICK_ROLL_YAW_DEVIATIONS_RAD = (0.0, 0.1, -0.1)
#: Rolled grasps are tried at the slides (``PICK_SLIDES_M``) that are multiples of this, metres.
PICK_ROLL_SLIDE_STEP_M = 0.005
#: A rolled gripper's fingertips stay this high above the table, metres (measured on their bounding
#: boxes, which PyBullet rounds up by about 2 mm: zero leaves that much).
TABLE_CLEARANCE_M = 0.0


@dataclass(frozen=True)
class GraspCandidate:
    """One grasp a pick may take: the tool point (base frame, metres) and yaw, and how far it slid."""

    position_m: np.ndarray
    yaw_rad: float
    slide_m: float = 0.0
    #: The roll about the object's long axis (0: pointing down), radians; the axis lies this far below.
    roll_rad: float = 0.0
    roll_axis_below_m: float = 0.0


def grasp_pose(position: np.ndarray, yaw_rad: float, roll_rad: float = 0.0, axis_below_m: float = 0.0) -> Pose:
    """The tool pointing down at ``position`` and ``yaw_rad``, then rolled ``roll_rad`` about the
    horizontal line along the yaw ``axis_below_m`` below it (the object's centre line)."""
    down = down_pose(np.asarray(position, dtype=float), yaw_rad)
    if not roll_rad:
        return down
    half = roll_rad / 2
    roll = np.array([math.cos(yaw_rad) * math.sin(half), math.sin(yaw_rad) * math.sin(half), 0.0, math.cos(half)])
    pivot = down.position - np.array([0.0, 0.0, axis_below_m])
    return Pose(pivot + rotate(roll, down.position - pivot), quat_multiply(roll, down.orientation))


class SkillPlanner:
    """The skills' routes in one world: up to the travel height, across in joint space, straight down.

    Why here and not in the skills: planning reads the world's cached state and the kinematic
    client only, and runs on the kinematics worker (every ``plan_*`` and :meth:`release_reach`,
    through ``world.kinematics.call``); the skills stream what it returns. Every other object must
    stay clear of the whole arm on the way; :class:`~core.robot.UnreachableError` when no route is.
    """

    def __init__(self, world: SimWorld, settings: MotionSettings, seed: int) -> None:
        self.world = world
        self.settings = settings
        self._seed = seed
        self._planner: ArmPlanner | None = None

    def travel_z(self, hang_m: float = 0.0) -> float:
        """Tool height for moving across: clear of the tallest object, and of it by what hangs below."""
        tallest = max((CATEGORIES[o.category].height_m for o in self.world.scene.objects), default=0.0)
        return max(0.20, tallest + self.settings.clearance_m, tallest + hang_m + self.settings.clearance_m / 2)

    def _arm_planner(self) -> ArmPlanner:
        """Built on first use, on the kinematics worker that owns the kinematic client."""
        if self._planner is None:
            assert self.world.ik is not None
            self._planner = ArmPlanner(self.world.ik, np.random.default_rng(self._seed))
        return self._planner

    def _segment(self, arm: str, waypoints: list[Config], speed_m_s: float) -> Segment:
        model = self._arm_planner().model
        return Segment(waypoints, [model.forward(arm, q).position for q in waypoints], speed_m_s)

    def _corridor(self, travel_z: float, hang_m: float = 0.0) -> Corridor:
        """The tool stays above the tallest object by what hangs below it plus a margin."""
        tallest = max((CATEGORIES[o.category].height_m for o in self.world.scene.objects), default=0.0)
        floor = tallest + hang_m + self.settings.corridor_clearance_m
        return Corridor(min_tool_z_m=min(floor, travel_z - 0.01))

    def _up_first(self, arm: str, travel_z: float) -> tuple[list[Segment], Config]:
        """A straight climb to ``travel_z`` when the tool is below it (e.g. after a missed grasp)."""
        planner = self._arm_planner()
        q0: Config = tuple(self.world.arms[arm].q)
        p0 = planner.model.forward(arm, q0).position
        if p0[2] >= travel_z - 0.01:
            return [], q0
        up = planner.line(arm, q0, [np.array([p0[0], p0[1], travel_z])])
        return [self._segment(arm, up, self.settings.approach_speed_m_s)], up[-1]

    def plan_vertical(self, arm: str, z_m: float) -> Segment:
        """Straight up (or down) to ``z_m`` from where the tool is, slowly: lifts and retreats."""
        planner = self._arm_planner()
        q0: Config = tuple(self.world.arms[arm].q)
        p0 = planner.model.forward(arm, q0).position
        path = planner.line(arm, q0, [np.array([p0[0], p0[1], z_m])])
        return self._segment(arm, path, self.settings.approach_speed_m_s)

    def _grasped(self, target: np.ndarray) -> list[str]:
        """The objects the fingers may touch at ``target``: the ones whose frame is under the grasp.

        Horizontal distance only: a banana that fell and rolled has its frame's height off, not its place.
        """
        frames = self.world.object_frames()
        dist = {o: float(np.linalg.norm(f.position[:2] - target[:2])) for o, f in frames.items()}
        near = [o for o, d in dist.items() if d < 0.06]
        if not near and dist and min(dist.values()) < 0.10:
            near = [min(dist, key=dist.__getitem__)]
        return sorted(near, key=dist.__getitem__)

    def grasp_candidates(self, target: np.ndarray, yaw: float) -> list[GraspCandidate]:
        """The requested grasp first, then the same grasp slid along the object's centre line.

        Why: the requested grasp is the object's middle; when an open finger would land on a
        neighbour there (two bananas tip to side), a grasp a few centimetres along the object is
        as good, and taking it beats refusing. Only elongated graspable objects (a centre line of
        several footprint circles: banana, carrot) slide; the line is the object's own model placed
        at its pose, so a bent banana is grasped on its arc, across it, not beside it.
        """
        target = np.asarray(target, dtype=float)
        out = [GraspCandidate(target.copy(), yaw)]
        near = self._grasped(target)
        if not near:
            return out
        obj_id = near[0]
        spec = self.world.specs[obj_id]
        if not spec.graspable or len(spec.footprint) < 2:
            return out
        pose = self.world.object_poses()[obj_id]
        line = np.array([(x, y) for x, y, _ in footprint_in_table(spec, float(pose.position[0]),
                                                                  float(pose.position[1]), yaw_of(pose.orientation))])
        lengths = np.linalg.norm(np.diff(line, axis=0), axis=1)
        cumulative = np.concatenate([[0.0], np.cumsum(lengths)])
        s0 = _project_on_line(line, cumulative, target[:2])
        heading0 = _heading_at(line, cumulative, s0)
        for slide in PICK_SLIDES_M:
            s = s0 + slide
            if not PICK_SLIDE_END_MARGIN_M <= s <= cumulative[-1] - PICK_SLIDE_END_MARGIN_M:
                continue
            point = target.copy()
            point[:2] = _point_at(line, cumulative, s)
            turn = _heading_at(line, cumulative, s) - heading0
            out.append(GraspCandidate(point, yaw + math.atan2(math.sin(turn), math.cos(turn)), slide))
        return out

    def rolled_candidates(self, target: np.ndarray, grasps: list[GraspCandidate]) -> list[GraspCandidate]:
        """The grasps of ``grasps`` slid a multiple of ``PICK_ROLL_SLIDE_STEP_M``, each rolled by each of
        ``PICK_ROLLS_RAD`` (see there) about the grasped object's centre line; none for an object that
        does not slide (round ones: no long axis)."""
        near = self._grasped(np.asarray(target, dtype=float))
        if not near:
            return []
        spec = self.world.specs[near[0]]
        if not spec.graspable or len(spec.footprint) < 2:
            return []
        axis_z = float(self.world.object_frames()[near[0]].position[2]) - spec.height_m / 2
        return [GraspCandidate(g.position_m, g.yaw_rad, g.slide_m, roll, max(0.0, float(g.position_m[2]) - axis_z))
                for g in grasps if abs(math.remainder(g.slide_m, PICK_ROLL_SLIDE_STEP_M)) < 1e-6
                for roll in PICK_ROLLS_RAD]

    def touching_at(self, target: np.ndarray) -> frozenset[str]:
        """What the fingers may touch when they close at ``target`` (see :meth:`plan_pick`)."""
        return frozenset(self._grasped(np.asarray(target, dtype=float)))

    def plan_pick(self, arm: str, target: np.ndarray, yaw: float,
                  touching: frozenset[str] | None = None, fingers_may_land_on_it: bool = False,
                  quick: bool = False, roll_rad: float = 0.0, roll_axis_below_m: float = 0.0) -> list[Segment]:
        """Up, across in joint space to above the grasp, straight down; raises UnreachableError.

        ``touching``: what the fingers may touch (default: the objects under ``target``); a slid grasp
        passes the set of the grasp it slid from. ``fingers_may_land_on_it``: the open fingers may come
        down on the object grasped (the one nearest ``target``), never on another: the last resort for
        an object that lies so that no grasp clears it (a banana fallen on its side). ``quick``: refuse
        at once when no yaw is reached from the home posture (a slid grasp: the one it slid from was
        searched with restarts already; an arm that cannot reach the object costs seconds a grasp).
        ``roll_rad``: a rolled grasp (:func:`grasp_pose`), approached along the rolled tool axis.
        """
        near = frozenset(self._grasped(target)) if touching is None else touching
        around = near - frozenset(self._grasped(target)[:1]) if fingers_may_land_on_it else near
        held = frozenset(st.held for st in self.world.arms.values() if st.held is not None)
        if roll_rad:
            bottoms = self._screen_rolled(arm, np.asarray(target, dtype=float), yaw, roll_rad, roll_axis_below_m,
                                          held | near, around)
            return self._plan_rolled(arm, bottoms, self.travel_z(), touching=near, grasped=around)
        yaws, costs = [], []
        for dev in PICK_YAW_DEVIATIONS_RAD:  # the requested yaw (and its half turns) first
            for turn in PLACE_TURNS_RAD:
                yaws.append(yaw + turn + dev)
                costs.append(PICK_YAW_COST_PER_RAD * abs(dev))
        self._screen_bottom(arm, np.asarray(target, dtype=float), yaws, held | near, around, quick)
        return self.plan_descent(arm, target, yaws, self.travel_z(), touching=near, yaw_costs=costs,
                                 restart_yaws=len(PLACE_TURNS_RAD), grasped=around)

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
                raise UnreachableError(f"the {arm} arm would hit {self._named(hits)} {where}")

    def _check_fingers_around(self, arm: str, waypoints: list[Config], grasped: frozenset[str], where: str) -> None:
        """Raise UnreachableError when the open fingers would land on what they are to close on."""
        assert self.world.ik is not None
        others = frozenset(self.world.specs) - grasped
        for q in waypoints[::2] + waypoints[-1:]:
            hits = self.world.ik.collisions(arm, q, others, margin_m=GRASP_CLEARANCE_M)
            if hits:
                raise UnreachableError(f"the {arm} arm's open fingers would land on {self._named(hits)} {where}")

    def _named(self, obj_ids: list[str]) -> str:
        """``the banana obj1, the bowl obj3``: the category a person reads, the instance a log can find."""
        return ", ".join(f"the {self.world.specs[o].name} {o}" for o in sorted(set(obj_ids)))

    def _screen_bottom(self, arm: str, target: np.ndarray, yaws: list[float], ignore: frozenset[str],
                       grasped: frozenset[str], require_reach: bool = False) -> None:
        """Raise UnreachableError when, at every yaw reached at ``target``, the arm there hits something.

        Why: planning a route (key poses with restarts, straight lines down) takes a second or more
        for one grasp, and a grasp blocked by a neighbour is blocked at the bottom: one IK per yaw,
        from the home posture turned to it, tells. When no yaw is reached so, :meth:`plan_descent`
        decides (it restarts), unless ``require_reach``.
        """
        planner = self._arm_planner()
        self._sync_obstacles()
        where = f"going down to ({target[0]:.3f}, {target[1]:.3f})"
        first: UnreachableError | None = None
        distinct: list[float] = []
        for yaw in yaws:  # yaw + pi and yaw - pi are one pose
            if all(abs(math.remainder(yaw - other, 2 * math.pi)) > 1e-6 for other in distinct):
                distinct.append(yaw)
        for yaw in distinct:
            q, blocked = self._clear_bottom(planner, arm, down_pose(target, yaw), yaw, ignore, grasped, where)
            first = first or blocked
            if q is not None:
                return
        if first is not None:
            raise first
        if require_reach:
            raise UnreachableError(f"the {arm} arm cannot reach ({target[0]:.3f}, {target[1]:.3f}, {target[2]:.3f}) "
                                   "pointing down from its home posture")

    def _clear_bottom(self, planner: ArmPlanner, arm: str, pose: Pose, yaw: float, ignore: frozenset[str],
                      grasped: frozenset[str], where: str, table: bool = False) -> tuple[Config | None, UnreachableError | None]:
        """One bottom of a screen: one IK from the home posture turned to ``yaw``, then the checks
        (clear of all but ``ignore``, the open fingers around ``grasped``, and with ``table`` the
        fingertips above the table). (joints, None) when clear; (None, why) when blocked; (None, None)
        when not reached."""
        sol = planner.solve(arm, pose, planner.home_turned(arm, yaw), restarts=0)
        if sol is None:
            return None, None
        try:
            self._check_clear(arm, [sol.q], ignore, where)
            self._check_fingers_around(arm, [sol.q], grasped, where)
            if table:
                self._check_table(arm, [sol.q], where)
        except UnreachableError as exc:
            return None, exc
        return sol.q, None

    def _check_table(self, arm: str, waypoints: list[Config], where: str) -> None:
        """Raise UnreachableError when a fingertip would go below ``TABLE_CLEARANCE_M`` on ``waypoints``."""
        assert self.world.ik is not None
        for q in waypoints[::2] + waypoints[-1:]:
            if self.world.ik.finger_floor_m(arm, q) < TABLE_CLEARANCE_M:
                raise UnreachableError(f"the {arm} arm's fingertips would meet the table {where}")

    def _screen_rolled(self, arm: str, target: np.ndarray, yaw: float, roll_rad: float, axis_below_m: float,
                       ignore: frozenset[str], grasped: frozenset[str]) -> list[tuple[float, Pose, Config]]:
        """The rolled bottoms (yaw, pose, joints) that are clear, cheapest yaw first: one IK each from the
        home posture turned to the yaw, as :meth:`_screen_bottom`; UnreachableError when none is."""
        planner = self._arm_planner()
        self._sync_obstacles()
        where = f"going down to ({target[0]:.3f}, {target[1]:.3f}) rolled {math.degrees(roll_rad):.0f} degrees"
        first: UnreachableError | None = None
        clear: list[tuple[float, Pose, Config]] = []
        for dev in PICK_ROLL_YAW_DEVIATIONS_RAD:
            for turn in (0.0, math.pi):
                pose = grasp_pose(target, yaw + dev + turn, roll_rad, axis_below_m)
                q, blocked = self._clear_bottom(planner, arm, pose, yaw + dev + turn, ignore, grasped, where, table=True)
                first = first or blocked
                if q is not None:
                    clear.append((yaw + dev + turn, pose, q))
        if clear:
            return clear
        raise first or UnreachableError(f"the {arm} arm cannot reach ({target[0]:.3f}, {target[1]:.3f}) "
                                        f"rolled {math.degrees(roll_rad):.0f} degrees from its home posture")

    def _plan_rolled(self, arm: str, bottoms: list[tuple[float, Pose, Config]], travel_z: float,
                     touching: frozenset[str], grasped: frozenset[str]) -> list[Segment]:
        """Up if needed, across to the rolled tool axis at the travel height, along it down to a bottom.

        Why along the axis: the fingers come down in their own plane, so the lifted finger passes
        over the neighbour it rides above and the lower one slides down beside the object.
        """
        planner = self._arm_planner()
        self._sync_obstacles()
        held = frozenset(st.held for st in self.world.arms.values() if st.held is not None)
        s = self.settings
        segments, q0 = self._up_first(arm, travel_z)
        last = "no rolled grasp"
        for yaw, bottom, q_bottom in bottoms:
            axis = rotate(bottom.orientation, np.array([0.0, 0.0, 1.0]))  # the tool's z: down, to one side
            per_m = max(1e-6, -float(axis[2]))  # height lost per metre along it
            z = float(bottom.position[2])
            top = max(travel_z, z)
            start = bottom.position - axis * ((top - z) / per_m)
            approach = bottom.position - axis * (min(top - z, s.approach_height_m) / per_m)
            where = (f"going down to ({bottom.position[0]:.3f}, {bottom.position[1]:.3f}) rolled "
                     f"{math.degrees(math.acos(min(1.0, per_m))):.0f} degrees")
            try:
                key: IkSolution | None = None
                for seed in (q0, planner.home_turned(arm, yaw), q_bottom):
                    key = planner.solve(arm, Pose(start, bottom.orientation), seed, restarts=0, lean_home=True)
                    if key is not None:
                        break
                if key is None:
                    raise UnreachableError(f"the {arm} arm cannot reach ({start[0]:.3f}, {start[1]:.3f}, "
                                           f"{start[2]:.3f}) on the rolled approach")
                try:
                    across = planner.joint_path(arm, q0, key.q, self._corridor(travel_z))
                    q_top = key.q
                except UnreachableError as exc:  # a straight line across, and down from where it ends
                    log.debug("%s arm, rolled: %s; trying a straight line", arm, exc)
                    across = planner.line(arm, q0, [start], orientation=bottom.orientation)
                    q_top = across[-1]
                fast, slow = self._down_checked(planner, arm, q_top, approach, bottom.position.copy(), held | touching,
                                                grasped, where)
                self._check_table(arm, slow, where)
                self._check_clear(arm, across, held, "on the way across")
            except UnreachableError as exc:
                log.debug("%s arm, rolled grasp at yaw %.0f deg: %s", arm, math.degrees(yaw), exc)
                last = str(exc)
                continue
            return segments + self._across_and_down(arm, across, fast, slow)
        raise UnreachableError(last)

    def _down_checked(self, planner: ArmPlanner, arm: str, q_top: Config, approach: np.ndarray, bottom: np.ndarray,
                      may_touch: frozenset[str], grasped: frozenset[str], where: str) -> tuple[list[Config], list[Config]]:
        """The way down from ``q_top``: fast to ``approach``, slow to ``bottom``; clear of all but ``may_touch``,
        the open fingers around ``grasped``, or :class:`UnreachableError` naming ``where``."""
        fast = planner.line(arm, q_top, [approach])
        slow = planner.line(arm, fast[-1], [bottom])
        self._check_clear(arm, fast + slow, may_touch, where)
        self._check_fingers_around(arm, fast + slow, grasped, where)
        return fast, slow

    def _across_and_down(self, arm: str, across: list[Config], fast: list[Config], slow: list[Config]) -> list[Segment]:
        """A descent's segments: across and the fast part down at tool speed, the last part at approach speed."""
        s = self.settings
        return [self._segment(arm, across, s.tool_speed_m_s), self._segment(arm, fast, s.tool_speed_m_s),
                self._segment(arm, slow, s.approach_speed_m_s)]

    def plan_descent(self, arm: str, target: np.ndarray, yaws: list[float], travel_z: float,
                     hang_m: float = 0.0, touching: frozenset[str] = frozenset(),
                     yaw_costs: list[float] | None = None, restart_yaws: int | None = None,
                     grasped: frozenset[str] = frozenset()) -> list[Segment]:
        """Up if needed, across to above ``target``, straight down to it.

        ``touching``: objects the hand may touch at the bottom (what it grasps or carries); every
        other object must stay clear of the whole arm on the way. ``grasped``: of those, what the
        fingers will close on: the open fingers must come down around it, not on it.
        """
        planner = self._arm_planner()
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
                down = f"going down to ({target[0]:.3f}, {target[1]:.3f})"
                approach = np.array([target[0], target[1], approach_z])
                fast, slow = self._down_checked(planner, arm, sol.q, approach, target.copy(), held | touching, grasped,
                                                down)
                try:
                    across = planner.joint_path(arm, q0, sol.q, self._corridor(travel_z, hang_m))
                except UnreachableError as exc:  # a straight line across, and down from where it ends
                    log.debug("%s arm, yaw %.0f deg: %s; trying a straight line", arm, math.degrees(yaw), exc)
                    across = planner.line(arm, q0, [above], orientation=down_pose(above, yaw).orientation)
                    fast, slow = self._down_checked(planner, arm, across[-1], approach, target.copy(), held | touching,
                                                    grasped, down)
                self._check_clear(arm, across, held, "on the way across")
            except UnreachableError as exc:
                log.debug("%s arm, yaw %.0f deg: %s", arm, math.degrees(yaw), exc)
                last = str(exc)
                continue
            return segments + self._across_and_down(arm, across, fast, slow)
        raise UnreachableError(last)

    def plan_home(self, arm: str) -> list[Segment]:
        """Up if needed, then across in joint space to the home pose (out of the camera's way)."""
        planner = self._arm_planner()
        travel_z = self.travel_z()
        segments, q0 = self._up_first(arm, travel_z)
        try:
            home = planner.joint_path(arm, q0, tuple(HOME_Q[arm]), self._corridor(travel_z))
        except UnreachableError as exc:  # the home pose itself is high; a straight joint move is the fallback
            log.warning("going home the direct way: %s", exc)
            home = planner.joint_path(arm, q0, tuple(HOME_Q[arm]), Corridor(-1.0, math.pi))
        return segments + [self._segment(arm, home, self.settings.tool_speed_m_s)]

    def release_reach(self, arm: str, hint: Pose | None) -> int:
        """How well ``arm`` reaches where the object goes next, higher is better.

        With a hint: 2 when the arm comes straight down to it from the travel height with the
        hint's own yaw (or the gripper turned by a half), as a place does; 1 when it reaches the
        point only with another yaw; 0 not at all. Why: a drop may turn the wrist freely, a place
        keeps the object's yaw and comes down a straight line; an arm that reaches the point alone
        (on another branch of its joints) picks the object and then cannot place it. Without a
        hint: the containers it reaches.
        """
        planner = self._arm_planner()
        seed: Config = tuple(HOME_Q[arm])
        yaws = [k * math.pi / 2 for k in range(4)]
        if hint is not None:
            point = np.asarray(hint.position, dtype=float).copy()
            reach_point = point.copy()
            reach_point[2] = max(point[2], CONTAINER_REACH_HEIGHT_M)
            # Any yaw first: at the edge of an arm's reach the answer depends on the IK's random
            # restarts, and checked first it draws them as it does for a drop.
            if not planner.solve_down(arm, reach_point, yaws, seed, restarts=1, first_only=True):
                return 0
            above = np.array([point[0], point[1], max(self.travel_z(), float(point[2]))])
            own = [yaw_of(hint.orientation) + t for t in PLACE_TURNS_RAD]
            for _, sol in planner.solve_down(arm, above, own, seed, restarts=1):
                try:
                    planner.line(arm, sol.q, [point])
                except UnreachableError:
                    continue
                return 2
            return 1
        count = 0
        for obj_id, frame in self.world.object_frames().items():
            if self.world.specs[obj_id].opening_radius_m <= 0:
                continue
            point = frame.position + np.array([0.0, 0.0, CONTAINER_REACH_HEIGHT_M])
            if planner.solve_down(arm, point, yaws, seed, restarts=1, first_only=True):
                count += 1
        return count


def _project_on_line(line: np.ndarray, cumulative: np.ndarray, xy: np.ndarray) -> float:
    """Arc length along the polyline ``line`` of the point on it nearest ``xy``."""
    best, best_d = 0.0, math.inf
    for k in range(len(line) - 1):
        a, b = line[k], line[k + 1]
        ab = b - a
        t = min(1.0, max(0.0, float(np.dot(xy - a, ab) / max(float(np.dot(ab, ab)), 1e-12))))
        d = float(np.linalg.norm(a + t * ab - xy))
        if d < best_d:
            best, best_d = float(cumulative[k] + t * (cumulative[k + 1] - cumulative[k])), d
    return best


def _segment_at(cumulative: np.ndarray, s: float) -> int:
    """The polyline segment that arc length ``s`` falls on (the first or last beyond the ends)."""
    k = int(np.searchsorted(cumulative, s, side="right")) - 1
    return min(len(cumulative) - 2, max(0, k))


def _point_at(line: np.ndarray, cumulative: np.ndarray, s: float) -> np.ndarray:
    """The point at arc length ``s`` along the polyline."""
    k = _segment_at(cumulative, s)
    t = (s - cumulative[k]) / max(float(cumulative[k + 1] - cumulative[k]), 1e-12)
    return np.asarray(line[k] + t * (line[k + 1] - line[k]), dtype=float)


def _heading_at(line: np.ndarray, cumulative: np.ndarray, s: float) -> float:
    """Direction of the polyline at arc length ``s``, radians: the two segments around it blended."""
    k = _segment_at(cumulative, s)
    headings = np.arctan2(np.diff(line[:, 1]), np.diff(line[:, 0]))
    t = (s - cumulative[k]) / max(float(cumulative[k + 1] - cumulative[k]), 1e-12)
    # a segment's heading holds at its middle; between middles, interpolate (the arc turns smoothly)
    j = k + 1 if t >= 0.5 and k + 1 < len(headings) else k - 1 if t < 0.5 and k > 0 else k
    if j == k:
        return float(headings[k])
    w = abs(t - 0.5)
    delta = math.atan2(math.sin(headings[j] - headings[k]), math.cos(headings[j] - headings[k]))
    return float(headings[k] + w * delta)


__all__ = ["GraspCandidate", "PICK_ROLLS_RAD", "PICK_SLIDES_M", "PLACE_TURNS_RAD", "SkillPlanner", "grasp_pose"]
