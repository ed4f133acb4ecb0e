"""Conditions: instantaneous checks of the world through the frame registry and the robot."""

from __future__ import annotations

import logging

import numpy as np
import py_trees
from py_trees.common import Status

from bt.behaviours.context import RunContext
from vision.registry import AmbiguousFrameError, FrameError, PendingFrameError, TrackedObject

log = logging.getLogger(__name__)


class Condition(py_trees.behaviour.Behaviour):
    def __init__(self, name: str, context: RunContext) -> None:
        super().__init__(name)
        self.context = context

    def lookup(self, frame: str, *, located: bool = False) -> TrackedObject:
        """Look up ``frame`` (``located``: its pose must be current, see FrameRegistry.locate).

        An ambiguous frame is written to the blackboard; a frame not settled yet is noted so that
        actions wait this tick instead of acting on a guess; both are re-raised.
        """
        registry = self.context.services.registry
        try:
            return registry.locate(frame) if located else registry.lookup(frame)
        except AmbiguousFrameError as exc:
            self.context.state.report_ambiguity(exc.category)
            raise
        except PendingFrameError:
            self.context.state.pending_frames.add(frame)
            raise


class SceneClear(Condition):
    """True until a condition found an ambiguous frame (reads ``scene_clear``)."""

    def update(self) -> Status:
        return Status.SUCCESS if self.context.state.blackboard.scene_clear else Status.FAILURE


class GripperOpen(Condition):
    def update(self) -> Status:
        return Status.SUCCESS if self.context.gripper_is_open() else Status.FAILURE


class InGripper(Condition):
    """``in gripper X?``; ``X = none`` checks the gripper holds nothing."""

    def __init__(self, name: str, context: RunContext, obj: str) -> None:
        super().__init__(name, context)
        self.obj = obj

    def update(self) -> Status:
        holding = self.context.is_holding()
        if self.obj == "none":
            return Status.FAILURE if holding else Status.SUCCESS
        if not holding:
            return Status.FAILURE
        try:
            wanted = self.lookup(self.obj)
        except FrameError:
            return Status.FAILURE
        return Status.SUCCESS if self.context.state.blackboard.held == wanted.instance_id else Status.FAILURE


class ObjectRoughlyAt(Condition):
    """``obj roughly at p ± r in frame?``: a sphere (place) or an upright cylinder (drop) around p.

    The reference frame is looked up before the object, so a drop's frame (the bowl) is
    disambiguated before the object to pick (the banana), as in the paper.
    """

    def __init__(
        self,
        name: str,
        context: RunContext,
        obj: str,
        frame: str,
        position: list[float],
        tolerance_m: float,
        shape: str,
    ) -> None:
        super().__init__(name, context)
        self.obj = obj
        self.frame = frame
        self.position = np.asarray(position, dtype=float)
        self.tolerance_m = float(tolerance_m)
        self.shape = shape

    def update(self) -> Status:
        try:
            reference = self.lookup(self.frame, located=True)
            # Identity first: still in the gripper it is not placed yet, wherever it is. Why before
            # its pose: after a release that failed before letting go, the held object is not seen
            # where the release would have put it, and waiting to see it there would wait for ever.
            target = self.lookup(self.obj)
            if self.context.state.blackboard.held == target.instance_id and self.context.is_holding():
                self.feedback_message = f"{self.obj} is still in the gripper"
                return Status.FAILURE
            target = self.lookup(self.obj, located=True)
        except FrameError as exc:
            self.feedback_message = str(exc)
            return Status.FAILURE
        offset = reference.pose_in_base.inverse().transform_point(target.position) - self.position
        if self.shape == "cylinder":
            # Paper: a drop lands anywhere inside a 10 cm cylinder; the object rests below the release point.
            inside = float(np.hypot(offset[0], offset[1])) <= self.tolerance_m and abs(offset[2]) <= 0.10
        else:
            inside = float(np.linalg.norm(offset)) <= self.tolerance_m
        return Status.SUCCESS if inside else Status.FAILURE
