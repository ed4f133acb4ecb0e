"""An arm's forward kinematics and geometric Jacobian in plain floats, for the IK solver's inner loop.

Why not PyBullet's: setting the joints, reading the tool's frame and ``calculateJacobian`` cost about
80 microseconds an iteration through the bindings; the same sums on seven revolute joints in plain
Python floats cost about half that, and the solver spends most of a pick's CPU in that loop.
The chain is measured from the kinematic client itself (each joint's fixed offset from its parent's
frame, read at zero joint angles), so it is the client's model by construction, not a second copy of
the URDF's numbers.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from core.pose import rotation_matrix

#: A rotation as its nine entries, row by row; a point as three.
Matrix = tuple[float, float, float, float, float, float, float, float, float]
Vector3 = tuple[float, float, float]


class ChainShapeError(ValueError):
    """The arm is not a serial chain of revolute joints about their own z axes, which this module assumes."""


def _times(a: Matrix, b: Matrix) -> Matrix:
    a0, a1, a2, a3, a4, a5, a6, a7, a8 = a
    b0, b1, b2, b3, b4, b5, b6, b7, b8 = b
    return (a0 * b0 + a1 * b3 + a2 * b6, a0 * b1 + a1 * b4 + a2 * b7, a0 * b2 + a1 * b5 + a2 * b8,
            a3 * b0 + a4 * b3 + a5 * b6, a3 * b1 + a4 * b4 + a5 * b7, a3 * b2 + a4 * b5 + a5 * b8,
            a6 * b0 + a7 * b3 + a8 * b6, a6 * b1 + a7 * b4 + a8 * b7, a6 * b2 + a7 * b5 + a8 * b8)


def _apply(r: Matrix, p: Vector3, v: Vector3) -> Vector3:
    """``p + r v``."""
    return (p[0] + r[0] * v[0] + r[1] * v[1] + r[2] * v[2],
            p[1] + r[3] * v[0] + r[4] * v[1] + r[5] * v[2],
            p[2] + r[6] * v[0] + r[7] * v[1] + r[8] * v[2])


def _relative(parent: tuple[Vector3, Matrix], child: tuple[Vector3, Matrix]) -> tuple[Vector3, Matrix]:
    """The child's frame in the parent's: ``parent^-1 child``."""
    (pp, pr), (cp, cr) = parent, child
    d = (cp[0] - pp[0], cp[1] - pp[1], cp[2] - pp[2])
    rt: Matrix = (pr[0], pr[3], pr[6], pr[1], pr[4], pr[7], pr[2], pr[5], pr[8])
    return _apply(rt, (0.0, 0.0, 0.0), d), _times(rt, cr)


def quaternion_of(r: Matrix) -> tuple[float, float, float, float]:
    """The unit quaternion (x, y, z, w) of a rotation matrix (Shepperd's method: the largest pivot)."""
    r0, r1, r2, r3, r4, r5, r6, r7, r8 = r
    trace = r0 + r4 + r8
    if trace > 0:
        s = 2.0 * math.sqrt(trace + 1.0)
        return ((r7 - r5) / s, (r2 - r6) / s, (r3 - r1) / s, 0.25 * s)
    if r0 > r4 and r0 > r8:
        s = 2.0 * math.sqrt(1.0 + r0 - r4 - r8)
        return (0.25 * s, (r1 + r3) / s, (r2 + r6) / s, (r7 - r5) / s)
    if r4 > r8:
        s = 2.0 * math.sqrt(1.0 + r4 - r0 - r8)
        return ((r1 + r3) / s, 0.25 * s, (r5 + r7) / s, (r2 - r6) / s)
    s = 2.0 * math.sqrt(1.0 + r8 - r0 - r4)
    return ((r2 + r6) / s, (r5 + r7) / s, 0.25 * s, (r3 - r1) / s)


@dataclass(frozen=True)
class SerialChain:
    """Seven (or any number of) revolute joints about their z axes, then a fixed tool frame.

    ``offsets[i]``: joint i's frame in joint i-1's at zero angle (joint 0's in the world); ``tool``: the
    tool's frame in the last joint's.
    """

    offsets: tuple[tuple[Vector3, Matrix], ...]
    tool: tuple[Vector3, Matrix]

    @classmethod
    def measured(cls, pb: Any, client: int, body: int, joints: Sequence[int], tool_link: int) -> SerialChain:
        """The chain of ``joints`` (in order from the base) to ``tool_link``, read from a PyBullet body.

        Sets the body's ``joints`` to zero: call it before the body's joints mean anything.
        """
        for previous, joint in zip([None, *joints[:-1]], joints):
            info = pb.getJointInfo(body, joint, physicsClientId=client)
            if info[2] != pb.JOINT_REVOLUTE or tuple(info[13]) != (0.0, 0.0, 1.0):
                raise ChainShapeError(f"joint {info[1].decode()} is not revolute about its z axis")
            if previous is not None and info[16] != previous:
                raise ChainShapeError(f"joint {info[1].decode()} does not follow joint {previous}")
        pb.resetJointStatesMultiDof(body, list(joints), [[0.0]] * len(joints), physicsClientId=client)
        states = pb.getLinkStates(body, [*joints, tool_link], computeForwardKinematics=True,
                                  physicsClientId=client)
        frames = [(tuple(st[4]), rotation_matrix(st[5])) for st in states]
        identity: Matrix = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)
        offsets = [_relative(((0.0, 0.0, 0.0), identity), frames[0])]
        offsets += [_relative(frames[i - 1], frames[i]) for i in range(1, len(joints))]
        return cls(tuple(offsets), _relative(frames[-2], frames[-1]))

    def tool_frame_and_jacobian(self, q: Sequence[float]) -> tuple[Vector3, Matrix, np.ndarray]:
        """The tool's position and rotation at joint angles ``q``, and its Jacobian: rows x, y, z (m/rad),
        then the angular velocity scaled by 0.3 (the solver's weighting of rotation against position)."""
        p: Vector3 = (0.0, 0.0, 0.0)
        r: Matrix = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)
        origins: list[Vector3] = []
        axes: list[Vector3] = []
        for (offset_p, offset_r), angle in zip(self.offsets, q):
            p = _apply(r, p, offset_p)
            r0, r1, r2, r3, r4, r5, r6, r7, r8 = _times(r, offset_r)
            c, s = math.cos(angle), math.sin(angle)
            # r times a turn of ``angle`` about z: the x and y columns mix, z stays.
            r = (c * r0 + s * r1, c * r1 - s * r0, r2,
                 c * r3 + s * r4, c * r4 - s * r3, r5,
                 c * r6 + s * r7, c * r7 - s * r6, r8)
            origins.append(p)
            axes.append((r2, r5, r8))
        tool_p = _apply(r, p, self.tool[0])
        tool_r = _times(r, self.tool[1])
        tx, ty, tz = tool_p
        linear = [(ay * (tz - oz) - az * (ty - oy), az * (tx - ox) - ax * (tz - oz), ax * (ty - oy) - ay * (tx - ox))
                  for (ox, oy, oz), (ax, ay, az) in zip(origins, axes)]
        jac = np.array([*zip(*linear), *zip(*axes)])
        jac[3:] *= 0.3
        return tool_p, tool_r, jac
