"""Actions: start a robot skill as an asyncio task in ``initialise``, poll it in ``update``.

A manipulation pauses perception (the arm occludes the scene) and only succeeds once perception
has seen the scene again, so the next tick judges conditions on fresh positions, never stale ones.
"""

from __future__ import annotations

import asyncio
import logging
from collections.abc import Coroutine
from typing import Any

import numpy as np
import py_trees
from py_trees.common import Status

from bt.behaviours.conditions import ObjectRoughlyAt
from bt.behaviours.context import EventKind, RunContext
from core.robot import ObjectSlippedError, SkillError
from core.pose import Pose, rotate
from vision.registry import AmbiguousFrameError, FrameError, PendingFrameError

log = logging.getLogger(__name__)


class AsyncAction(py_trees.behaviour.Behaviour):
    """Runs :meth:`start` as a task; RUNNING until it ends, then SUCCESS or FAILURE."""

    pauses_perception = False
    #: Wait for one perception update after the skill, so the next tick sees where things went.
    awaits_perception = False

    def __init__(self, name: str, context: RunContext) -> None:
        super().__init__(name)
        self.context = context
        self._task: asyncio.Task[Any] | None = None
        self._failed: str | None = None
        self._moved_instance: int | None = None
        self._moved_to: np.ndarray | None = None  # where the skill takes the object (base frame)
        self._await_perception_from: int | None = None
        self._pending = False  # the frame is not settled yet (a second instance may be appearing)

    def start(self) -> Coroutine[Any, Any, Any] | None:
        """The skill to run, or None (with ``self._failed`` set) when it cannot start."""
        raise NotImplementedError

    def on_success(self) -> None:
        """Bookkeeping once the skill finished (blackboard, events)."""

    def initialise(self) -> None:
        self._failed = None
        self._await_perception_from = None
        self._try_start()

    def _try_start(self) -> None:
        self._pending = False
        if self.context.state.pending_frames:
            self._pending = True  # a condition found a frame not settled yet: do not act on a guess
            return
        if self._out_of_attempts():
            return
        try:
            coro = self.start()
        except PendingFrameError:
            self._pending = True  # never act on a frame that may turn out ambiguous: wait
            return
        except AmbiguousFrameError as exc:
            self.context.state.report_ambiguity(exc.category)
            self._failed = str(exc)
            return
        except FrameError as exc:
            self._failed = str(exc)
            return
        if coro is None:
            return
        self.context.state.attempts[self.id] = self.context.state.attempts.get(self.id, 0) + 1
        if self.pauses_perception:
            self.context.services.registry.pause()
        self.context.skill_started()
        self._task = self.context.spawn(coro, name=f"skill:{self.name}")

    def _out_of_attempts(self) -> bool:
        """Stop the run when this action already ran its skill ``max_attempts`` times.

        Why: a goal the skills cannot reach (a carrot that never rests inside the place tolerance)
        would otherwise be retried for as long as the run may last, each try shoving the container a
        little further. A tree is reactive, so a skill that ran and succeeded is asked for again only
        when its goal still does not hold: the bound says so and ends the run (exit 1).
        """
        tried = self.context.state.attempts.get(self.id, 0)
        if tried < self.context.services.max_attempts:
            return False
        goal = _goal_of(self)
        still = f"; {goal!r} still does not hold" if goal else ""
        self._failed = (f"tried {tried} times (the most allowed, --max-attempts {self.context.services.max_attempts}){still}: "
                        "stopping rather than trying again")
        self.context.state.abort_reason = f"{self.name}: {self._failed}"
        return True

    def update(self) -> Status:
        if self._pending:
            self._try_start()
            if self._pending:
                self.feedback_message = "waiting for perception to settle"
                return Status.RUNNING
        if self._failed is not None:
            self.feedback_message = self._failed
            self.context.state.last_failure = f"{self.name}: {self._failed}"
            return Status.FAILURE
        if self._await_perception_from is not None:
            # The skill is done; wait for one perception update on the scene as it is now.
            if self.context.services.registry.update_count > self._await_perception_from:
                self._await_perception_from = None
                return Status.SUCCESS
            return Status.RUNNING
        if self._task is None:
            return Status.SUCCESS
        if not self._task.done():
            return Status.RUNNING
        task, self._task = self._task, None
        self.context.skill_ended()
        error = task.exception() if not task.cancelled() else asyncio.CancelledError()
        if self.pauses_perception:
            held = self.context.services.robot.is_holding()  # in the gripper: on the table's list whatever the camera sees
            for place in self._places_after(error):
                self.context.services.registry.resume(moved_instance=self._moved_instance, moved_to=place, held=held)
        if error is not None:
            reason = str(error) if isinstance(error, SkillError) else f"{error.__class__.__name__}: {error}"
            self.feedback_message = reason
            self.context.state.last_failure = f"{self.name}: {reason}"
            self.context.record(EventKind.SKILL_FAILED, action=self.name, reason=reason)
            if not isinstance(error, SkillError | asyncio.CancelledError):
                log.error("skill %s crashed", self.name, exc_info=error)
            return Status.FAILURE
        self.on_success()
        if self.awaits_perception:
            self._await_perception_from = self.context.services.registry.update_count
            return Status.RUNNING
        return Status.SUCCESS

    def _places_after(self, error: BaseException | None) -> list[np.ndarray | None]:
        """Where the moved object may be once the skill ended: where it was taken, or — when it
        slipped on the way — anywhere under the path it was carried along (every 10 cm)."""
        if isinstance(error, ObjectSlippedError) and self._moved_to is not None and self.context.state.held_from_m is not None:
            start, end = self.context.state.held_from_m[:2], np.asarray(self._moved_to, dtype=float)[:2]
            steps = max(1, int(np.ceil(np.linalg.norm(end - start) / 0.10)))
            return [start + (end - start) * k / steps for k in range(steps + 1)]
        return [self._moved_to]

    def terminate(self, new_status: Status) -> None:
        """Preempted (or the run ends): cancel the skill and let perception look again."""
        task, self._task = self._task, None
        if task is None:
            return
        self.context.skill_ended()
        if task.done():
            _retrieve(task)  # a finished skill's error was already reported
        else:
            task.cancel()
            task.add_done_callback(_retrieve)  # it may still end with an error of its own, unread
        if self.pauses_perception:
            self.context.services.registry.resume(moved_instance=self._moved_instance, moved_to=self._moved_to,
                                         held=self.context.services.robot.is_holding())


def _retrieve(task: asyncio.Task[Any]) -> None:
    """Read a finished skill's exception, so none is reported as "never retrieved" when the run ends."""
    if not task.cancelled():
        task.exception()


def _goal_of(action: py_trees.behaviour.Behaviour) -> str | None:
    """The name of the goal condition an action works towards: the first child of the nearest
    fallback above it whose first child is an ``obj roughly at`` check (None if there is none)."""
    node = action.parent
    while node is not None:
        if isinstance(node, py_trees.composites.Selector) and node.children \
                and isinstance(node.children[0], ObjectRoughlyAt):
            return node.children[0].name
        node = node.parent
    return None


def _pose(position: list[float], orientation: list[float]) -> Pose:
    return Pose(np.asarray(position, dtype=float), np.asarray(orientation, dtype=float))


class OpenGripper(AsyncAction):
    def start(self) -> Coroutine[Any, Any, Any]:
        return self.context.services.robot.open_gripper()


def centred_across_fingers(grasp_in_object: Pose) -> Pose:
    """The learned grasp with its offset along the fingers' closing axis (tool y) removed.

    Why: a parallel gripper centres what it closes on, so across the fingers a demonstrated offset
    is demonstration noise, not intent — and with a 3.6 cm banana in a 5 cm opening, the 8 mm the
    paper's real demonstrations carry is enough to land a finger on the banana. Along the object
    and in height the learned offset is kept.
    """
    closing = rotate(grasp_in_object.orientation, np.array([0.0, 1.0, 0.0]))
    position = grasp_in_object.position - float(grasp_in_object.position @ closing) * closing
    return Pose(position, grasp_in_object.orientation)


class Pick(AsyncAction):
    """Grasp ``obj`` at the learned end-effector pose in the object's frame (centred across the fingers)."""

    pauses_perception = True

    def __init__(self, name: str, context: RunContext, obj: str, position: list[float],
                 orientation: list[float], release: tuple[str, list[float], list[float]] | None = None) -> None:
        super().__init__(name, context)
        self.obj = obj
        self.grasp_in_object = centred_across_fingers(_pose(position, orientation))
        # Where the tree puts the object next (frame, position, orientation), so the robot picks with
        # an arm that also reaches there.
        self.release = release
        self._instance: int | None = None

    def _release_hint(self) -> Pose | None:
        if self.release is None:
            return None
        frame, position, orientation = self.release
        try:
            reference = self.context.services.registry.lookup(frame)
        except FrameError:
            return None  # not known yet (e.g. still ambiguous): the robot chooses without it
        return reference.pose_in_base.compose(_pose(position, orientation))

    def start(self) -> Coroutine[Any, Any, Any]:
        target = self.context.services.registry.locate(self.obj)
        self._instance = self._moved_instance = target.instance_id
        grasp = target.pose_in_base.compose(self.grasp_in_object)
        self._moved_to = grasp.position
        self.context.record(EventKind.PICK_STARTED, object=self.obj, instance=target.instance_id,
                            grasp_in_base=grasp.as_lists()[0])
        return self.context.services.robot.pick(grasp, release_hint=self._release_hint())

    def on_success(self) -> None:
        self.context.state.blackboard.held = self._instance
        self.context.state.held_from_m = self._moved_to
        self.context.record(EventKind.PICKED, object=self.obj, instance=self._instance)


class _Release(AsyncAction):
    """Shared by drop and place: move the held object to a pose in another object's frame."""

    pauses_perception = True
    awaits_perception = True
    verb = "release"
    started_event: EventKind
    done_event: EventKind

    def __init__(self, name: str, context: RunContext, obj: str, frame: str, position: list[float],
                 orientation: list[float]) -> None:
        super().__init__(name, context)
        self.obj = obj
        self.frame = frame
        self.release_in_frame = _pose(position, orientation)
        self._reference: int | None = None

    def skill(self, pose: Pose) -> Coroutine[Any, Any, Any]:
        raise NotImplementedError

    def start(self) -> Coroutine[Any, Any, Any] | None:
        held = self.context.state.blackboard.held
        if held is None or not self.context.is_holding():
            self._failed = f"nothing in the gripper to {self.verb}"
            return None
        reference = self.context.services.registry.locate(self.frame)
        self._reference = reference.instance_id
        self._moved_instance = held
        pose = reference.pose_in_base.compose(self.release_in_frame)
        self._moved_to = pose.position
        self.context.record(self.started_event, object=self.obj, frame=self.frame,
                            instance=reference.instance_id, release_in_base=pose.as_lists()[0])
        return self.skill(pose)

    def on_success(self) -> None:
        self.context.record(self.done_event, object=self.obj, frame=self.frame, instance=self._reference,
                            held=self.context.state.blackboard.held)
        self.context.state.blackboard.held = None


class Drop(_Release):
    verb = "drop"
    started_event = EventKind.DROP_STARTED
    done_event = EventKind.DROPPED

    def skill(self, pose: Pose) -> Coroutine[Any, Any, Any]:
        return self.context.services.robot.drop(pose)


class Place(_Release):
    verb = "place"
    started_event = EventKind.PLACE_STARTED
    done_event = EventKind.PLACED

    def skill(self, pose: Pose) -> Coroutine[Any, Any, Any]:
        return self.context.services.robot.place(pose)
