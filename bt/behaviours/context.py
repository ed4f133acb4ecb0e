"""What the behaviours of one run share, split by lifetime.

* :class:`RunServices`: what the run is given once and never changes (robot, frame registry,
  clock, disambiguator, the attempt bound);
* :class:`RunState`: what the behaviours write as the run goes (the blackboard, events, why it
  must stop, what last failed, frames not settled in this tick, what the gripper holds);
* :class:`RunContext`: the two together, which every behaviour is bound to.

The figures a run measures (latencies) are the runtime's, in :class:`agent.runtime.RunFigures`:
no behaviour reads or writes them.

Why bound objects and not class-level state: behaviours are built from a spec with no robot
around; the runtime binds them to a context, so tests give each run a fresh one and nothing leaks
from one run into the next.
"""

from __future__ import annotations

import asyncio
import itertools
import logging
from collections.abc import Callable, Coroutine
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Any
from uuid import UUID

import numpy as np
import py_trees

from core.clock import Clock
from core.errors import ClarifyError
from core.robot import Robot
from vision.registry import FrameRegistry

log = logging.getLogger(__name__)

_run_ids = itertools.count(1)

#: Chooses one instance of a category by asking the person, resolves the chosen track in the
#: registry (``registry.resolve``) before it returns, and returns the registry name chosen.
#: Resolving is the disambiguator's so it happens in the same step as its last look at the
#: candidates: no tick can act on a set that changed between the answer and the resolution.
Disambiguator = Callable[[str], Coroutine[Any, Any, str]]


class UnresolvedChoiceError(ClarifyError):
    """A disambiguator returned a choice without resolving it in the registry: a bug (exit 3)."""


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


@dataclass(frozen=True)
class RunServices:
    """What a run is given once, before its first tick, and never changes: the world's services.

    Frozen, so no behaviour can swap the robot or the clock under another; tests build one on
    fakes (``tests/fakes.py``) and the runtime on the world it is given.
    """

    robot: Robot
    registry: FrameRegistry
    clock: Clock
    disambiguator: Disambiguator
    #: How many times each action may start its skill in one run (RuntimeSettings.max_attempts).
    max_attempts: int = 3


@dataclass
class RunState:
    """What the behaviours write as one run goes: read by later ticks and by the run's report.

    Everything here starts empty with the run; only :attr:`pending_frames` lasts a single tick
    (:meth:`begin_tick` clears it).
    """

    blackboard: py_trees.blackboard.Client = field(init=False)
    events: list[ExecutionEvent] = field(default_factory=list)
    #: Why the run must stop (a dialogue failed safely, an action ran out of attempts); None goes on.
    abort_reason: str | None = None
    #: The latest reason a behaviour failed, for the report when the tree keeps failing.
    last_failure: str | None = None
    #: Frames a condition found not settled in this tick; actions wait rather than act meanwhile.
    pending_frames: set[str] = field(default_factory=set)
    #: Where the held object was grasped (base frame, metres), to find it again if it slips.
    held_from_m: np.ndarray | None = None
    #: Skills started so far, per action node (its py_trees id): RunServices.max_attempts bounds it.
    attempts: dict[UUID, int] = field(default_factory=dict)
    #: Skills running now; while any runs, conditions see the gripper as it was when the first began.
    running_skills: int = 0
    #: (gripper open, holding) as the first running skill began, None while no skill runs.
    gripper_at_skill_start: tuple[bool, bool] | None = None

    def __post_init__(self) -> None:
        # A namespace per run keeps py_trees' process-wide storage from leaking between runs.
        self.blackboard = py_trees.blackboard.Client(name="clarify-bt", namespace=f"/run{next(_run_ids)}")
        for key in ("scene_clear", "target", "held"):
            self.blackboard.register_key(key, access=py_trees.common.Access.WRITE)
        self.blackboard.scene_clear = True
        self.blackboard.target = None
        self.blackboard.held = None  # instance id of the object in the gripper

    def begin_tick(self) -> None:
        """Forget what only the last tick knew (the frames not settled then)."""
        self.pending_frames.clear()

    def report_ambiguity(self, category: str) -> None:
        """What a condition does when its frame is ambiguous (docs/design.md, 'Frames and ambiguity').

        The first ambiguity found wins until it is resolved: the drop frame's condition is
        evaluated first, so the bowl is asked about before the banana (paper, experiment e).
        """
        if self.blackboard.scene_clear:
            self.blackboard.scene_clear = False
            self.blackboard.target = category


@dataclass
class RunContext:
    """What every behaviour of one run is bound to: the run's services and its state.

    The methods here are the ones that need both: an event stamped with the clock, the gripper as
    conditions see it while a skill runs, a skill's task started on the clock.
    """

    services: RunServices
    state: RunState = field(default_factory=RunState)

    def gripper_is_open(self) -> bool:
        """The gripper as conditions see it: between actions, never half-way through one.

        Why: sequences are reactive, so every tick re-checks ``gripper open?`` above a running
        pick; when the fingers close at the end of the grasp the tree would otherwise preempt
        its own pick and open the gripper again.
        """
        frozen = self.state.gripper_at_skill_start
        return frozen[0] if frozen is not None else self.services.robot.gripper_is_open()

    def is_holding(self) -> bool:
        """Whether the gripper holds something, seen like :meth:`gripper_is_open`."""
        frozen = self.state.gripper_at_skill_start
        return frozen[1] if frozen is not None else self.services.robot.is_holding()

    def skill_started(self) -> None:
        robot = self.services.robot
        if self.state.running_skills == 0:
            self.state.gripper_at_skill_start = (robot.gripper_is_open(), robot.is_holding())
        self.state.running_skills += 1

    def skill_ended(self) -> None:
        self.state.running_skills = max(0, self.state.running_skills - 1)
        if self.state.running_skills == 0:
            self.state.gripper_at_skill_start = None

    def spawn(self, coro: Coroutine[Any, Any, Any], name: str) -> asyncio.Task[Any]:
        """Start long work (a skill, the dialogue) as a task of the run's clock."""
        return self.services.clock.create_task(coro, name=name)

    def record(self, kind: EventKind, **detail: Any) -> None:
        """Note an event for the report, stamped with the run's clock."""
        self.state.events.append(ExecutionEvent(self.services.clock.now(), kind, detail))
        log.info("%s %s", kind, detail)
