"""Arm motion planning on the YuMi's kinematic model: joint-space transports, straight lines, key poses.

Why joint space for transports: a straight Cartesian line across the table (object on one side,
bowl on the other) drives a 7-joint arm's IK through its wrist limits, so the solution jumps
(a "wrist flip") or fails. A joint-space segment between two IK solutions is smooth by
construction; forward kinematics then checks that the tool stays in a :class:`Corridor` (high
above the objects, gripper pointing down). Where it leaves the corridor, a Cartesian via-point
half-way, solved by IK seeded from the joint midpoint, splits the segment, recursively.

Why a free yaw: the parallel gripper is symmetric (yaw and yaw + pi are the same grasp) and a drop
does not care about yaw at all, so the planner solves the key pose for several yaws, seeded from
the current configuration, and keeps the one closest in joint space.

Approaches and retreats (the last centimetres down to a grasp or a release, and back up) are
straight lines solved every ``TOOL_STEP_M`` (:meth:`ArmPlanner.line`), so the hand never sweeps
sideways near the objects.

:class:`ArmPlanner` knows only the kinematic model, no world and no objects: the skills' routes in a
world are :mod:`sim.skill_planner`'s. It runs on the kinematics worker (it sets joint states of the
kinematic client); it raises :class:`~core.robot.UnreachableError` when no plan exists.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from core.pose import Pose, rotate, yaw_of
from core.robot import UnreachableError
from sim.kinematics import HOME_Q, IkSolution, KinematicModel, reached, via_reached
from sim.reach import down_pose

log = logging.getLogger(__name__)

Config = tuple[float, ...]

#: Joint-space paths are sampled so no joint moves more than this between waypoints, radians.
JOINT_STEP_RAD = 0.04
#: ... and the tool moves at most this far between waypoints, metres (the skills' waypoint spacing).
TOOL_STEP_M = 0.02
#: A transport keeps the gripper within this angle of straight down near its floor, radians ...
MAX_TILT_RAD = 0.35
#: ... and may tilt this much more per metre above the floor, up to MAX_TILT_HIGH_RAD.
TILT_PER_M = 6.0
MAX_TILT_HIGH_RAD = 0.8
#: Along a straight line, one tracking step (at most ``TOOL_STEP_M``) may move a joint this far, radians.
JUMP_PER_STEP_RAD = 0.35
#: Via-point subdivisions of one joint segment before giving up.
MAX_SUBDIVISIONS = 5


@dataclass(frozen=True)
class Corridor:
    """Where the tool may go during a transport: at or above ``min_tool_z_m``, pointing down.

    Near the floor the gripper may tilt ``max_tilt_rad``; higher up it may tilt more (what it
    carries swings lower when it tilts, and there is room for that up there).
    """

    min_tool_z_m: float
    max_tilt_rad: float = MAX_TILT_RAD

    def allows(self, pose: Pose) -> bool:
        z = float(pose.position[2])
        if z < self.min_tool_z_m:
            return False
        room = max(0.0, z - self.min_tool_z_m - 0.02)
        return tilt_of(pose) <= min(MAX_TILT_HIGH_RAD, self.max_tilt_rad + TILT_PER_M * room)


def tilt_of(pose: Pose) -> float:
    """Angle between the tool's z axis and straight down, radians."""
    axis = rotate(pose.orientation, np.array([0.0, 0.0, 1.0]))
    return float(math.acos(max(-1.0, min(1.0, -float(axis[2])))))


def joint_distance(a: Sequence[float], b: Sequence[float]) -> float:
    """Largest joint move plus a tenth of the total: time-like, and prefers moving fewer joints."""
    d = np.abs(np.asarray(a, dtype=float) - np.asarray(b, dtype=float))
    return float(d.max() + 0.1 * d.sum())


def _slerp(a: np.ndarray, b: np.ndarray, t: float) -> np.ndarray:
    if float(np.dot(a, b)) < 0:
        b = -b
    dot = min(1.0, float(np.dot(a, b)))
    if dot > 0.9995:
        q = a + t * (b - a)
        return q / np.linalg.norm(q)
    theta = math.acos(dot)
    return (math.sin((1 - t) * theta) * a + math.sin(t * theta) * b) / math.sin(theta)


class ArmPlanner:
    """Plans on the kinematic client ``model``; use only from the thread that owns it."""

    def __init__(self, model: KinematicModel, rng: np.random.Generator | None = None) -> None:
        self.model = model
        self.rng = rng if rng is not None else np.random.default_rng(0)
        self._home_yaw: dict[str, tuple[float, float]] | None = None

    # -- key poses ------------------------------------------------------------------------------

    def _ik(self, arm: str, pose: Pose, seed: Config, restarts: int, lean_home: bool = False) -> IkSolution:
        """IK from ``seed``; key poses (``lean_home``) lean toward the home posture, so plans stay on
        one branch of the arm; points along a line do not (they must stay close to their neighbours)."""
        return self.model.solve(arm, pose, seed=seed, rng=self.rng, restarts=restarts,
                                rest=HOME_Q[arm] if lean_home else None)

    def solve(self, arm: str, pose: Pose, seed: Config, restarts: int = 2, lean_home: bool = False) -> IkSolution | None:
        """IK seeded from ``seed`` first (the nearest solution), then random restarts; None if unreached.
        ``lean_home``: a key pose (see :meth:`_ik`)."""
        sol = self._ik(arm, pose, seed, 0, lean_home)
        if not reached(sol) and restarts > 0:
            sol = self._ik(arm, pose, seed, restarts, lean_home)
        return sol if reached(sol) else None

    def solve_down(self, arm: str, position: np.ndarray, yaws: Sequence[float], seed: Config,
                   restarts: int = 2, first_only: bool = False,
                   yaw_costs: Sequence[float] | None = None,
                   restart_yaws: int | None = None) -> list[tuple[float, IkSolution]]:
        """The yaws in ``yaws`` the arm reaches pointing down at ``position``, nearest to ``seed`` first.

        Each yaw is solved from ``seed`` (the solution near the current configuration) and from the
        home posture with the wrist turned to that yaw (the arm's usual branch, clear of the joint
        limits); random restarts only when no yaw is reached that way. ``first_only``: stop at the
        first yaw reached. ``yaw_costs`` (one per yaw, radians-equivalent) rank less wanted yaws later.
        ``restart_yaws``: only the first this many yaws get random restarts (unreachable targets fail fast).
        """
        costs = dict(zip(yaws, yaw_costs)) if yaw_costs is not None else {}
        position = np.asarray(position, dtype=float)
        for tries in (0, restarts) if restarts > 0 else (0,):
            found: list[tuple[float, IkSolution]] = []
            for yaw in (yaws if tries == 0 or restart_yaws is None else yaws[:restart_yaws]):
                pose = down_pose(position, yaw)
                for start in (seed, self.home_turned(arm, yaw)):
                    sol = self._ik(arm, pose, start, tries, lean_home=True)
                    if reached(sol) and all(joint_distance(sol.q, other.q) > 0.05 for _, other in found):
                        found.append((yaw, sol))
                        if first_only:
                            return found
                    if tries > 0:
                        break  # restarts already include home and random starts
            if found:
                found.sort(key=lambda item: joint_distance(item[1].q, seed) + self._limit_penalty(arm, item[1].q)
                           + costs.get(item[0], 0.0))
                return found
        return []

    def home_turned(self, arm: str, yaw: float) -> Config:
        """The home posture with the last (flange) joint turned so the tool's yaw is ``yaw``."""
        if self._home_yaw is None:
            self._home_yaw = {a: (yaw_of(self.model.forward(a, HOME_Q[a]).orientation),
                                  yaw_of(self.model.forward(a, HOME_Q[a][:6] + (HOME_Q[a][6] + 0.1,)).orientation))
                              for a in HOME_Q}
        base, turned = self._home_yaw[arm]
        sign = 1.0 if math.sin(turned - base) > 0 else -1.0
        q = list(HOME_Q[arm])
        lower, upper = self.model.parts.arms[arm].lower[6], self.model.parts.arms[arm].upper[6]
        delta = math.atan2(math.sin(yaw - base), math.cos(yaw - base)) * sign
        for candidate in (q[6] + delta, q[6] + delta + 2 * math.pi, q[6] + delta - 2 * math.pi):
            if lower <= candidate <= upper:
                q[6] = candidate
                break
        return tuple(q)

    def _limit_penalty(self, arm: str, q: Config) -> float:
        """Configurations within a tenth of a radian of a joint limit leave no room to move on."""
        parts = self.model.parts.arms[arm]
        margin = min(min(v - lo, hi - v) for v, lo, hi in zip(q, parts.lower, parts.upper))
        return 0.0 if margin > 0.1 else 2.0

    # -- paths ----------------------------------------------------------------------------------

    def line(self, arm: str, q_start: Config, points: Sequence[np.ndarray],
             orientation: np.ndarray | None = None) -> list[Config]:
        """Straight lines from the tool at ``q_start`` through ``points`` (orientation kept or slerped).

        Tracked in steps of at most ``TOOL_STEP_M``, each solved by IK seeded from the previous
        one (no random restarts: they would hop to another branch of the arm). A step whose joints
        jump is halved down to a millimetre; a jump that remains is a wrist flip.
        """
        start = self.model.forward(arm, q_start)
        target_o = start.orientation if orientation is None else np.asarray(orientation, dtype=float)
        q: Config = tuple(q_start)
        path: list[Config] = []
        prev_p, prev_o = start.position, start.orientation
        for p in points:
            p = np.asarray(p, dtype=float)
            dist = float(np.linalg.norm(p - prev_p))
            turn = 2 * math.acos(min(1.0, abs(float(np.dot(prev_o, target_o)))))
            full = 1.0 / max(1, int(math.ceil(max(dist / TOOL_STEP_M, turn / 0.15))))
            smallest = min(full, 0.001 / max(dist, 1e-9), 0.005 / max(turn, 1e-9))
            done, step = 0.0, full
            while done < 1.0 - 1e-9:
                t = min(1.0, done + step)
                pose = Pose(prev_p + (p - prev_p) * t, _slerp(prev_o, target_o, t))
                sol = self._ik(arm, pose, q, 0)
                ok = reached(sol) if t >= 1.0 else via_reached(sol)
                jump = float(np.max(np.abs(np.array(sol.q) - np.array(q))))
                if not ok or jump > JUMP_PER_STEP_RAD:
                    if step > smallest * 1.01:
                        step = max(smallest, step / 2)
                        continue
                    where = f"({pose.position[0]:.3f}, {pose.position[1]:.3f}, {pose.position[2]:.3f})"
                    if not ok:
                        raise UnreachableError(f"the {arm} arm cannot reach {where} "
                                               f"(off by {sol.position_error_m * 1000:.0f} mm)")
                    raise UnreachableError(f"the {arm} arm would flip its wrist at {where} on the straight "
                                           f"line to ({p[0]:.3f}, {p[1]:.3f}, {p[2]:.3f})")
                q = sol.q
                path.append(q)
                done, step = t, min(full, step * 2)
            prev_p, prev_o = p, target_o
        return path

    def joint_path(self, arm: str, qa: Config, qb: Config, corridor: Corridor, _depth: int = 0) -> list[Config]:
        """Waypoints from ``qa`` (excluded) to ``qb`` in joint space, inside ``corridor``."""
        a, b = np.asarray(qa, dtype=float), np.asarray(qb, dtype=float)
        samples, poses = self._sample(arm, a, b)
        bad = [k for k, pose in enumerate(poses[:-1]) if not corridor.allows(pose)]
        if not bad:
            return samples
        if _depth >= MAX_SUBDIVISIONS:
            pose = poses[bad[0]]
            log.debug("joint path stuck: qa %s qb %s z %s tilt %s", np.round(a, 2), np.round(b, 2),
                      [round(float(p.position[2]), 3) for p in poses[::max(1, len(poses) // 8)]],
                      [round(tilt_of(p), 2) for p in poses[::max(1, len(poses) // 8)]])
            raise UnreachableError(
                f"the {arm} arm finds no way above the table near ({pose.position[0]:.3f}, "
                f"{pose.position[1]:.3f}) (the tool would dip to {pose.position[2]:.3f} m "
                f"or tilt {math.degrees(tilt_of(pose)):.0f} degrees)"
            )
        pa, pb = self.model.forward(arm, qa), self.model.forward(arm, qb)
        # the via point half-way, higher with every split (the arm bows less when lifted)
        mid_z = max(corridor.min_tool_z_m + 0.04 + 0.02 * _depth, (pa.position[2] + pb.position[2]) / 2)
        mid = Pose(np.array([(pa.position[0] + pb.position[0]) / 2, (pa.position[1] + pb.position[1]) / 2, mid_z]),
                   _slerp(pa.orientation, pb.orientation, 0.5))
        seed = tuple((a + b) / 2)
        sol = self._ik(arm, mid, seed, 0, lean_home=True)
        if not via_reached(sol):
            sol = self._ik(arm, mid, seed, 3, lean_home=True)
        if not via_reached(sol):
            raise UnreachableError(
                f"the {arm} arm cannot pass over ({mid.position[0]:.3f}, {mid.position[1]:.3f}, "
                f"{mid.position[2]:.3f}) on its way"
            )
        return (self.joint_path(arm, qa, sol.q, corridor, _depth + 1)
                + self.joint_path(arm, sol.q, qb, corridor, _depth + 1))

    def _sample(self, arm: str, a: np.ndarray, b: np.ndarray) -> tuple[list[Config], list[Pose]]:
        """Samples of the straight joint segment, fine enough in joints and in tool travel."""
        n = max(1, int(math.ceil(float(np.max(np.abs(b - a))) / JOINT_STEP_RAD)))
        for _ in range(4):
            samples = [tuple(float(v) for v in a + (b - a) * (k / n)) for k in range(1, n + 1)]
            poses = [self.model.forward(arm, q) for q in samples]
            prev = self.model.forward(arm, tuple(a)).position
            longest = 0.0
            for pose in poses:
                longest = max(longest, float(np.linalg.norm(pose.position - prev)))
                prev = pose.position
            if longest <= TOOL_STEP_M * 1.05:
                break
            n = int(math.ceil(n * longest / TOOL_STEP_M))
        return samples, poses


__all__ = ["ArmPlanner", "Config", "Corridor", "JOINT_STEP_RAD", "JUMP_PER_STEP_RAD", "TOOL_STEP_M", "joint_distance",
           "tilt_of"]
