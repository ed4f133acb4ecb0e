"""What the behaviours of one run share: robot, frames, clock, blackboard, and how to start work.

Why one object: behaviours are built from a spec with no robot around; the runtime binds them to a
context, so tests can give each run a fresh one (no class-level state across runs).
"""

from __future__ import annotations

import asyncio
import itertools
import logging
from collections.abc import Callable, Coroutine
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Any

import py_trees

from core.clock import Clock
from core.robot import Robot
from vision.registry import FrameRegistry

log = logging.getLogger(__name__)

_run_ids = itertools.count(1)

#: Chooses one instance of a category by asking the person; returns the registry name chosen.
Disambiguator = Callable[[str], Coroutine[Any, Any, str]]


class EventKind(StrEnum):
    """What an :class:`ExecutionEvent` reports; the run report's ``events[].kind`` is its string."""

    PICK_STARTED = "pick_started"
    PICKED = "picked"
    DROP_STARTED = "dropped_started"
    DROPPED = "dropped"
    PLACE_STARTED = "placed_started"
    PLACED = "placed"
    SKILL_FAILED = "skill_failed"
    DISAMBIGUATION_STARTED = "disambiguation_started"
    DISAMBIGUATION_CANCELLED = "disambiguation_cancelled"
    DISAMBIGUATION_FAILED = "disambiguation_failed"
    RESOLVED = "resolved"
    #: A tree without the disambiguation subtree met an ambiguous frame: it waits (experiment a)
    AMBIGUOUS_WAITING = "ambiguous_waiting"
    #: ... and the ambiguity went away (all but one instance taken away)
    AMBIGUITY_CLEARED = "ambiguity_cleared"


#: The events of a release starting (drop or place): where the held object is going.
RELEASE_STARTED: tuple[EventKind, ...] = (EventKind.DROP_STARTED, EventKind.PLACE_STARTED)


@dataclass
class ExecutionEvent:
    """Something the report wants to know: a pick, a drop, a resolution, a failure."""

    at_s: float
    kind: EventKind
    detail: dict[str, Any]


@dataclass
class ExecutionContext:
    robot: Robot
    registry: FrameRegistry
    clock: Clock
    disambiguator: Disambiguator
    events: list[ExecutionEvent] = field(default_factory=list)
    abort_reason: str | None = None  # set when the run must stop (a dialogue failed safely)
    last_failure: str | None = None  # the latest reason a behaviour failed, for the report
    blackboard: py_trees.blackboard.Client = field(init=False)
    running_skills: int = 0
    #: Frames a condition found not settled in this tick; actions wait rather than act meanwhile.
    pending_frames: set[str] = field(default_factory=set)
    #: perf_counter() of the tick that found an ambiguity, for the runtime's latency figure
    ambiguity_seen_wall_s: float | None = None
    held_from: Any = None  # where the held object was picked (base frame), to find it if it slips
    #: How many times each action may start its skill in one run (RuntimeSettings.max_attempts).
    max_attempts: int = 3
    #: Skills started so far, per action node (its id): the bound above is counted here.
    attempts: dict[Any, int] = field(default_factory=dict)
    _frozen_state: tuple[bool, bool] | None = None  # (gripper open, holding) as a running skill began

    def __post_init__(self) -> None:
        # A namespace per run keeps py_trees' process-wide storage from leaking between runs.
        self.blackboard = py_trees.blackboard.Client(name="clarify-bt", namespace=f"/run{next(_run_ids)}")
        for key in ("scene_clear", "target", "held"):
            self.blackboard.register_key(key, access=py_trees.common.Access.WRITE)
        self.blackboard.scene_clear = True
        self.blackboard.target = None
        self.blackboard.held = None  # instance id of the object in the gripper

    def gripper_is_open(self) -> bool:
        """The gripper as conditions see it: between actions, never half-way through one.

        Why: sequences are reactive, so every tick re-checks ``gripper open?`` above a running
        pick; when the fingers close at the end of the grasp the tree would otherwise preempt
        its own pick and open the gripper again.
        """
        return self._frozen_state[0] if self._frozen_state is not None else self.robot.gripper_is_open()

    def is_holding(self) -> bool:
        return self._frozen_state[1] if self._frozen_state is not None else self.robot.is_holding()

    def skill_started(self) -> None:
        if self.running_skills == 0:
            self._frozen_state = (self.robot.gripper_is_open(), self.robot.is_holding())
        self.running_skills += 1

    def skill_ended(self) -> None:
        self.running_skills = max(0, self.running_skills - 1)
        if self.running_skills == 0:
            self._frozen_state = None

    def begin_tick(self) -> None:
        self.pending_frames.clear()

    def spawn(self, coro: Coroutine[Any, Any, Any], name: str) -> asyncio.Task[Any]:
        return self.clock.create_task(coro, name=name)

    def record(self, kind: EventKind, **detail: Any) -> None:
        self.events.append(ExecutionEvent(self.clock.now(), kind, detail))
        log.info("%s %s", kind, detail)

    def report_ambiguity(self, category: str) -> None:
        """What a condition does when its frame is ambiguous (docs/design.md, 'Frames and ambiguity').

        The first ambiguity found wins until it is resolved: the drop frame's condition is
        evaluated first, so the bowl is asked about before the banana (paper, experiment e).
        """
        if self.blackboard.scene_clear:
            self.blackboard.scene_clear = False
            self.blackboard.target = category
