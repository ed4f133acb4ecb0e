"""The robot interface the tree's actions use; sim/ implements it, a real robot could too.

Why a Protocol: bt/ must run unchanged on PyBullet, ROS 2 or ABB RWS. Skills are coroutines (long
work the behaviours start as tasks); state queries are instantaneous reads of cached state, so a
tick stays pure logic.

Errors::

    SkillError                 any skill that did not achieve its post-condition
    ├── UnreachableError       no arm reaches the pose
    ├── GraspMissedError       the gripper closed on nothing
    └── ObjectSlippedError     the held object fell during the motion
"""

from __future__ import annotations

from core.errors import TaskFailedError
from typing import Protocol

from core.pose import Pose


class SkillError(TaskFailedError, RuntimeError):
    """A skill failed; the tree sees FAILURE and may retry."""


class UnreachableError(SkillError):
    """No arm can reach the requested pose."""


class GraspMissedError(SkillError):
    """The gripper closed without holding anything."""


class ObjectSlippedError(SkillError):
    """The object was lost from the gripper during the motion."""


#: The phases of moving an object in which a fault injection may make it slip: the lift of a pick,
#: the carry to the target, the last descent over it (a robot's driver may ignore them).
SLIP_PHASES = ("pick", "carry", "drop")


class Robot(Protocol):
    """A manipulator with a parallel gripper, acting in the robot base frame (metres).

    Poses are of the tool point between the fingertips: its z axis points out of the gripper and
    its y axis is the direction in which the fingers close.
    """

    def gripper_is_open(self) -> bool:
        """True when the gripper of the arm that acts next is open."""

    def is_holding(self) -> bool:
        """True when a gripper holds an object."""

    def occludes_camera(self) -> bool:
        """True while an arm moves where the camera looks, outside a skill (e.g. an empty arm going
        home after a cancelled skill): perception waits, as the registry would see a half-hidden scene."""

    async def open_gripper(self) -> None:
        """Open every gripper that holds nothing."""

    async def pick(self, grasp_in_base: Pose, release_hint: Pose | None = None) -> None:
        """Approach from above, grasp at ``grasp_in_base`` (gripper pointing down), lift, verify.

        ``release_hint`` is where the object will be put next, when known: a robot with several arms
        picks with one that reaches both, and says so before moving if none does.
        """

    async def place(self, place_in_base: Pose) -> None:
        """Lower the held object so the gripper reaches ``place_in_base``, release, retreat."""

    async def drop(self, release_in_base: Pose) -> None:
        """Move the held object above ``release_in_base`` and let go."""
