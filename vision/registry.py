"""The frame registry: detected objects, their stable names, and ambiguity — one facade.

Why: the learned tree refers to frames by category (``banana``, ``bowl``). When a category is
seen several times, its instances are named ``banana_1``, ``banana_2`` … (stable across
detections by tracking), and looking up plain ``banana`` raises :class:`AmbiguousFrameError`
until the person has said which one is meant; that instance then takes the plain name.

Two concepts, two modules, put together here for the rest of the code:

* :mod:`vision.tracking` keeps each object's identity across frames: hysteresis against a
  blinking, jittery, now-and-then mislabelling detector; an object taken away is *absent* after
  ``absent_frames`` missed frames (gone from names and questions); the object the arm moved is
  found where it was put;
* :mod:`vision.naming` turns the objects on the table into names, refuses a plain name that
  could mean two of them, and hands it out only once the category is settled.

During manipulation detection is paused; on resume the one object that may have moved
(``moved_instance``) takes the leftover detection of its category nearest to where it was put.
If the chosen instance vanishes, its plain name passes to no other instance
(:class:`LostFrameError`). :meth:`FrameRegistry.locate` (a look-up that needs the pose) raises
:class:`PendingFrameError` until the moved object is seen at its new place;
:meth:`FrameRegistry.lookup` still answers who it is (``in gripper banana?``). Listeners
(:meth:`subscribe`) hear of every change of names, so a dialogue about a banana that was taken
away can stop.

Errors (defined in :mod:`vision.naming`)::

    FrameError
    ├── UnknownFrameError      no object of that name or category is known
    ├── PendingFrameError      not settled yet (another instance may appear, or it moved unseen): wait
    ├── LostFrameError         the instance the person chose is no longer seen: never another in its place
    └── AmbiguousFrameError    several instances of the category, none resolved
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from vision.naming import (
    AmbiguousFrameError,
    FrameError,
    FrameNames,
    LostFrameError,
    PendingFrameError,
    UnknownFrameError,
)
from vision.tracking import Detection, TrackedObject, Tracker, TrackingSettings

__all__ = ["AmbiguousFrameError", "Detection", "FrameError", "FrameRegistry", "LostFrameError", "NameChange",
           "PendingFrameError", "TrackedObject", "UnknownFrameError"]

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class NameChange:
    """Names before and after an update, for listeners (a dialogue about a vanished banana)."""

    before: dict[str, int]
    after: dict[str, int]

    @property
    def removed(self) -> set[str]:
        return set(self.before) - set(self.after)

    @property
    def added(self) -> set[str]:
        return set(self.after) - set(self.before)


class FrameRegistry:
    """Keeps detected objects, tracks them, names them, and resolves ambiguity."""

    def __init__(self, match_radius_m: float = 0.06, miss_limit: int = 6, history_len: int = 20,
                 confirm_frames: int = 2, mismatch_cost_m: float = 0.03, still_radius_m: float = 0.015,
                 smooth_frames: int = 5, confirm_radius_m: float = 0.025, tentative_miss_limit: int = 2,
                 settle_frames: int = 5, recheck_frames: int = 3, resolved_radius_m: float = 0.03,
                 moved_radius_m: float = 0.15, absent_frames: int = 2) -> None:
        settings = TrackingSettings(match_radius_m=match_radius_m, miss_limit=miss_limit, history_len=history_len,
                                    confirm_frames=confirm_frames, mismatch_cost_m=mismatch_cost_m,
                                    still_radius_m=still_radius_m, smooth_frames=smooth_frames,
                                    confirm_radius_m=confirm_radius_m, tentative_miss_limit=tentative_miss_limit,
                                    absent_frames=absent_frames, resolved_radius_m=resolved_radius_m,
                                    moved_radius_m=moved_radius_m)
        self.names = FrameNames(settle_frames=settle_frames, recheck_frames=recheck_frames)
        self.tracker = Tracker(settings, self.names, pinned=self.names.is_pinned)
        self.names.tracker = self.tracker
        self._listeners: list[Callable[[NameChange], None]] = []
        self._last_holder: dict[str, int] = {}  # name -> the instance that had it last

    # -- settings read by the runtime and the tests ------------------------------------------------

    @property
    def confirm_frames(self) -> int:
        return self.tracker.settings.confirm_frames

    @property
    def settle_frames(self) -> int:
        return self.names.settle_frames

    @property
    def update_count(self) -> int:
        """Frames merged (not counting paused ones)."""
        return self.tracker.update_count

    @property
    def epoch(self) -> int:
        """Bumped on every pause and resume: a frame captured in another epoch is stale."""
        return self.tracker.epoch

    # -- perception side -------------------------------------------------------------------------

    @property
    def paused(self) -> bool:
        return self.tracker.paused

    def pause(self) -> None:
        """Stop accepting detections (the arm occludes the scene during manipulation)."""
        self.tracker.pause()

    def resume(self, moved_instance: int | None = None, moved_to: Sequence[float] | np.ndarray | None = None,
               held: bool = False) -> None:
        """Accept detections again; ``moved_instance`` is the one object that may have moved.

        ``moved_to`` (base frame, metres; only x and y count) is where the skill took it: the grasp
        point of a pick (the object is lifted above it), the release point of a drop. A detection
        farther than ``moved_radius_m`` from it is never taken for the moved object. Resuming
        again before it was seen (a failed skill) keeps the earlier places as candidates too.
        ``held``: the moved object is in the gripper, so it is on the table's list whether the
        camera sees it or not.
        """
        before = self.name_map()
        self.tracker.resume(moved_instance, moved_to, held)
        self._announce(before)

    def subscribe(self, listener: Callable[[NameChange], None]) -> None:
        """Call ``listener`` with a :class:`NameChange` whenever the names change."""
        self._listeners.append(listener)

    def update(self, detections: Sequence[Detection], stamp_s: float) -> bool:
        """Merge one frame's detections; returns True when the names changed. Ignored while paused."""
        if self.tracker.paused:
            return False
        before = self.name_map()
        self.tracker.update(detections, stamp_s)
        return self._announce(before)

    def _announce(self, before: dict[str, int]) -> bool:
        after = self.name_map()
        self._last_holder.update(after)
        if after == before:
            return False
        log.info("frames renamed: %s -> %s", sorted(before), sorted(after))
        change = NameChange(before, after)
        for listener in list(self._listeners):
            listener(change)
        return True

    # -- naming and lookup -------------------------------------------------------------------------

    def objects(self) -> list[TrackedObject]:
        """The named objects (confirmed and on the table), oldest first."""
        return self.names.objects()

    def tracks(self) -> list[TrackedObject]:
        """Every track, tentative and absent ones included (for diagnostics)."""
        return self.tracker.all()

    def name_of(self, obj: TrackedObject) -> str:
        return self.names.name_of(obj)

    def name_map(self) -> dict[str, int]:
        return self.names.name_map()

    def candidates(self, category: str) -> list[tuple[str, TrackedObject]]:
        """Every named instance of ``category`` on the table with its current name, in name order."""
        return self.names.candidates(category)

    def pending(self, category: str) -> bool:
        """Is a tentative track of ``category`` being watched (a second banana that may be real)?"""
        return self.tracker.tentative(category)

    def settled(self, category: str) -> bool:
        """May the plain name ``category`` be trusted to mean its one instance? (see vision.naming)"""
        return self.names.settled(category)

    def is_ambiguous(self, category: str) -> bool:
        return self.names.is_ambiguous(category)

    def lookup(self, name: str) -> TrackedObject:
        """The object called ``name``: a plain category, or an instance name such as ``banana_2``."""
        return self.names.lookup(name)

    def last_known(self, name: str) -> TrackedObject:
        """The object last called ``name``, whether the camera sees it now or not.

        Why: a question describes an object by the name it had when it was asked; a person answers
        about that object, which does not leave the table when our detector misses it for a frame or
        two (its track is *absent*, and nameless, meanwhile). A simulated person's oracle looks here.
        Raises :class:`UnknownFrameError` once the track is forgotten, or never had the name.
        """
        instance_id = self.name_map().get(name, self._last_holder.get(name))
        obj = self.tracker.get(instance_id) if instance_id is not None else None
        if obj is None or not obj.confirmed:
            raise UnknownFrameError(name, sorted(self.name_map()))
        return obj

    def locate(self, name: str) -> TrackedObject:
        """Like :meth:`lookup`, for a use that needs the pose (a grasp, "is it in the bowl?").

        Why separate: the moved object keeps its identity while it is in the gripper (``lookup``
        answers ``in gripper banana?``), but its pose is unknown until it is seen at its new place.
        """
        obj = self.lookup(name)
        if obj.instance_id == self.tracker.moved_hint and not self.tracker.moved_seen:
            raise PendingFrameError(obj.category, "it was moved and is not seen at its new place yet")
        return obj

    def get(self, instance_id: int) -> TrackedObject | None:
        """The named object with this id (None when unknown, tentative or not on the table)."""
        obj = self.tracker.get(instance_id)
        return obj if obj is not None and obj.present else None

    def resolve(self, category: str, instance_id: int) -> None:
        """The person chose ``instance_id``: it takes the plain name ``category``."""
        before = self.name_map()
        self.names.resolve(category, instance_id)
        self._announce(before)

    def resolved(self) -> dict[str, int]:
        return self.names.resolved()
