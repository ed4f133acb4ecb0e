"""Tracking: which detection in this frame is which object seen before.

Why a module of its own: keeping an object's identity across frames (association, hysteresis,
label voting, pose smoothing, the object moved by the arm) is one concept; naming the objects
and resolving ambiguity (:mod:`vision.naming`) is another, built on the tracks this one keeps.
:class:`vision.registry.FrameRegistry` puts the two together for the rest of the code.

The rules, and why (a detector blinks, jitters and now and then mislabels):

* a new detection starts a *tentative* track, confirmed once seen in ``confirm_frames`` frames,
  with the same label, within ``confirm_radius_m``; it survives up to ``tentative_miss_limit``
  consecutive misses (a real second banana must not be dropped before it is ever named);
* a confirmed track missed ``absent_frames`` frames in a row is *absent*: it is no longer an
  object on the table (no name, no candidate, nothing to ask about), so an object taken away is
  gone from every question within ``absent_frames`` detection periods; it is kept, hidden, for up
  to ``miss_limit`` consecutive misses so that a blink longer than that keeps the object's name
  when it is seen again, and is forgotten after that;
* the object in the gripper (``resume(..., held=True)``) is never absent: the robot holds it,
  whatever the camera sees;
* confirmed tracks are matched first, tentative ones only to what is left; a pinned track (the
  instance the person chose) only takes detections of its own category within
  ``resolved_radius_m``; across categories a wrong label costs ``mismatch_cost_m`` extra; a
  track's category is the majority vote of its last labels;
* the pose is the mean of the recent observations that agree with the latest one;
* during manipulation nothing is merged (:meth:`Tracker.pause`); on resume the one object that
  may have moved takes the leftover detection of its category nearest to where it was put
  (``moved_to``, within ``moved_radius_m``) until seen ``confirm_frames`` times there. Not seen
  there, it becomes absent like any other object: its old pose never stands for it (else a phantom
  banana is asked about after it has been dropped elsewhere).
"""

from __future__ import annotations

import logging
import math
from collections import Counter, deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
from numpy.typing import NDArray
from vision.assignment import min_cost_assignment

from core.pose import Pose, quat_from_yaw

log = logging.getLogger(__name__)

_FAR = 1e6  # assignment cost of a pair outside the gate


@dataclass(frozen=True)
class Detection:
    """One object seen in one camera frame, in the robot base frame.

    ``mask`` (image-sized, boolean) and ``box`` (u_min, v_min, u_max, v_max pixels) are what the
    detector saw, when it has them; tracking itself uses only category, pose and score.
    """

    category: str
    pose_in_base: Pose
    score: float = 1.0
    mask: NDArray[np.bool_] | None = field(default=None, compare=False, repr=False)
    box: tuple[int, int, int, int] | None = field(default=None, compare=False)


@dataclass
class TrackedObject:
    """An object kept across detections."""

    instance_id: int
    category: str
    pose_in_base: Pose
    score: float
    first_seen_s: float
    last_seen_s: float
    ordinal: int  # order of appearance within its category: the k of banana_k (0 while tentative)
    misses: int = 0  # consecutive frames without a detection
    hits: int = 1  # frames with one: consecutive once confirmed, all of them while tentative
    confirmed: bool = False
    absent: bool = False  # confirmed, but missed absent_frames in a row: not on the table as far as we know
    history: list[tuple[float, Pose]] = field(default_factory=list)  # observations of its own category
    labels: deque[str] = field(default_factory=deque)  # the categories it was detected as, newest last

    @property
    def position(self) -> np.ndarray:
        return self.pose_in_base.position

    @property
    def present(self) -> bool:
        """Confirmed and seen recently: an object on the table that names and questions may refer to."""
        return self.confirmed and not self.absent


class TrackListener(Protocol):
    """What the naming layer hears from tracking (all called inside :meth:`Tracker.update`)."""

    def confirmed(self, obj: TrackedObject) -> None: ...

    def recategorised(self, obj: TrackedObject, old_category: str) -> None: ...

    def went_absent(self, obj: TrackedObject) -> None: ...

    def forgotten(self, obj: TrackedObject, places: list[tuple[np.ndarray, float]]) -> None:
        """``places``: (x, y, radius) where the object, if it was moved, may turn up again."""


@dataclass(frozen=True)
class TrackingSettings:
    """The gates and counts of :class:`Tracker` (metres, frames); see the module docstring."""

    match_radius_m: float = 0.06
    miss_limit: int = 6
    history_len: int = 20
    confirm_frames: int = 2
    mismatch_cost_m: float = 0.03
    still_radius_m: float = 0.015
    smooth_frames: int = 5
    confirm_radius_m: float = 0.025
    tentative_miss_limit: int = 2
    absent_frames: int = 2
    resolved_radius_m: float = 0.03
    moved_radius_m: float = 0.15

    def __post_init__(self) -> None:
        if self.confirm_frames < 1 or self.miss_limit < 0 or self.history_len < 1 or self.smooth_frames < 1:
            raise ValueError("confirm_frames, history_len and smooth_frames must be at least 1, miss_limit at least 0")
        if self.tentative_miss_limit < 0:
            raise ValueError("tentative_miss_limit must not be negative")
        if self.absent_frames < 1:
            raise ValueError(f"absent_frames must be at least 1, got {self.absent_frames}")
        for name in ("match_radius_m", "resolved_radius_m", "moved_radius_m", "confirm_radius_m"):
            if getattr(self, name) <= 0:
                raise ValueError(f"{name} must be positive, got {getattr(self, name)}")


def absent_frames_for(miss_p: float, odds: float = 1e-4) -> int:
    """Missed frames in a row before an object counts as taken away, for a detector that misses a
    present object with probability ``miss_p`` per frame: a real object is wrongly given up at
    most ``odds`` of the time (``miss_p ** n <= odds``), and never after fewer than 2 frames.

    Why: 2 frames answers a removal within 2 detection periods with a clean detector; a detector
    that misses 15 % of frames needs 5 (0.15 ** 5 is about 8e-5).
    """
    if not 0.0 <= miss_p < 1.0:
        raise ValueError(f"miss_p must be in [0, 1), got {miss_p}")
    if miss_p == 0.0:
        return 2
    return max(2, math.ceil(math.log(odds) / math.log(miss_p)))


class Tracker:
    """Keeps tracks across frames; tells a :class:`TrackListener` what happened to them."""

    def __init__(self, settings: TrackingSettings, listener: TrackListener,
                 pinned: Callable[[TrackedObject], bool] = lambda obj: False) -> None:
        self.settings = settings
        self.listener = listener
        self.pinned = pinned  # tracks that keep to their own kind close by (the person's choice)
        self._objects: dict[int, TrackedObject] = {}
        self._next_id = 1
        self._paused = False
        self.moved_hint: int | None = None  # the object the arm moved, until seen at its new place
        self.moved_to: list[np.ndarray] = []  # where it may be (x, y in the base frame)
        self.moved_seen = False  # has it been seen since the resume?
        self.held: int | None = None  # the object in the gripper: present whatever the camera sees
        self.update_count = 0  # frames merged (not counting paused ones)
        self.epoch = 0  # bumped on every pause and resume: a frame captured in another epoch is stale

    # -- reading -------------------------------------------------------------------------------

    def all(self) -> list[TrackedObject]:
        """Every track (tentative and absent ones included), oldest first."""
        return sorted(self._objects.values(), key=lambda o: o.instance_id)

    def present(self) -> list[TrackedObject]:
        """The objects on the table as far as tracking knows, oldest first."""
        return [o for o in self.all() if o.present]

    def get(self, instance_id: int) -> TrackedObject | None:
        return self._objects.get(instance_id)

    def tentative(self, category: str) -> bool:
        return any(not o.confirmed and o.category == category for o in self._objects.values())

    # -- pause and resume ------------------------------------------------------------------------

    @property
    def paused(self) -> bool:
        return self._paused

    def pause(self) -> None:
        self._paused = True
        self.epoch += 1

    def resume(self, moved_instance: int | None = None, moved_to: Sequence[float] | np.ndarray | None = None,
               held: bool = False) -> None:
        """Accept detections again; see :meth:`vision.registry.FrameRegistry.resume`."""
        self._paused = False
        self.held = None
        if moved_instance is not None and moved_instance in self._objects:
            if self.moved_hint != moved_instance or self.moved_seen:
                self.moved_to = []
            if moved_to is not None:
                self.moved_to.append(np.asarray(moved_to, dtype=float)[:2].copy())
            self.moved_hint = moved_instance
            self.moved_seen = False
            obj = self._objects[moved_instance]
            obj.hits = 0
            if held:
                self.held = moved_instance
                self._set_present(obj)
        self.epoch += 1

    # -- one frame -------------------------------------------------------------------------------

    def update(self, detections: Sequence[Detection], stamp_s: float) -> bool:
        """Merge one frame; False (and nothing changes) while paused."""
        if self._paused:
            return False
        s = self.settings
        self.update_count += 1
        hint = self._objects.get(self.moved_hint) if self.moved_hint is not None else None
        confirmed = [o for o in self._objects.values() if o.confirmed and o is not hint]
        tentative = [o for o in self._objects.values() if not o.confirmed and o is not hint]
        # Named tracks first: what they explain never starts or feeds a tentative track.
        pairs, leftover = self._associate(list(detections), confirmed)
        matched: set[int] = set()
        for det, obj in pairs:
            self._observe(obj, det, stamp_s)
            matched.add(obj.instance_id)
        if hint is not None:
            found = self._moved_detection(hint, leftover)
            if found is not None:
                # By identity: a Detection compares by value, and numpy poses cannot be compared so.
                leftover = [d for d in leftover if d is not found]
                if float(np.linalg.norm(found.pose_in_base.position - hint.position)) > s.match_radius_m:
                    hint.history.clear()  # a new place: the old observations say nothing about it
                self._observe(hint, found, stamp_s)
                matched.add(hint.instance_id)
                self.moved_seen = True
                if hint.hits >= s.confirm_frames:
                    self.moved_hint = None
                    self.moved_to = []
        pairs, leftover = self._associate(leftover, tentative)
        for det, obj in pairs:
            self._observe(obj, det, stamp_s)
            matched.add(obj.instance_id)
        for obj in list(self._objects.values()):
            if obj.instance_id in matched or obj.instance_id == self.held:
                continue
            obj.misses += 1
            if obj.confirmed:
                obj.hits = 0
                if obj.misses > s.miss_limit:
                    self._forget(obj)
                elif obj.misses >= s.absent_frames and not obj.absent:
                    obj.absent = True
                    log.info("instance %d (%s) is not seen any more", obj.instance_id, obj.category)
                    self.listener.went_absent(obj)
            elif obj.misses > s.tentative_miss_limit:
                self._forget(obj)
        for det in leftover:
            self._add(det, stamp_s)
        return True

    def _moved_detection(self, hint: TrackedObject, leftover: list[Detection]) -> Detection | None:
        """The leftover detection of the moved object's category nearest to where it was put, if any."""
        own = [d for d in leftover if d.category == hint.category]
        if not own:
            return None
        if self.moved_to:
            def away(d: Detection) -> float:
                xy = d.pose_in_base.position[:2]
                return min(float(np.linalg.norm(xy - p)) for p in self.moved_to)
            near = [d for d in own if away(d) <= self.settings.moved_radius_m]
            return min(near, key=away) if near else None
        # No place given: near its last pose, else the best leftover of its category.
        return min(own, key=lambda d: (float(np.linalg.norm(d.pose_in_base.position - hint.position))
                                       > self.settings.match_radius_m, -d.score))

    def _associate(
        self, dets: list[Detection], tracks: list[TrackedObject]
    ) -> tuple[list[tuple[Detection, TrackedObject]], list[Detection]]:
        """Gated minimum-cost matching of detections to tracks; a different label costs extra."""
        if not dets or not tracks:
            return [], list(dets)
        s = self.settings
        cost = np.full((len(dets), len(tracks)), _FAR)
        for i, d in enumerate(dets):
            for j, t in enumerate(tracks):
                c = float(np.linalg.norm(d.pose_in_base.position - t.position))
                if not t.confirmed:
                    # A tentative track must be seen again at the same place with the same label:
                    # two phantoms rarely agree on both.
                    if d.category != t.category or c > s.confirm_radius_m:
                        continue
                elif self.pinned(t):
                    # The chosen instance does not move by itself: only its own kind, close by.
                    if d.category != t.category or c > s.resolved_radius_m:
                        continue
                elif d.category != t.category:
                    c += s.mismatch_cost_m
                if c <= s.match_radius_m:
                    cost[i, j] = c
        rows, cols = min_cost_assignment(cost)
        pairs, used = [], set()
        for r, c in zip(rows, cols, strict=True):
            if cost[r, c] < _FAR:
                pairs.append((dets[r], tracks[c]))
                used.add(r)
        return pairs, [d for i, d in enumerate(dets) if i not in used]

    def _observe(self, obj: TrackedObject, det: Detection, stamp_s: float) -> None:
        s = self.settings
        obj.last_seen_s = stamp_s
        obj.misses = 0
        obj.hits += 1
        obj.labels.append(det.category)
        while len(obj.labels) > s.history_len:
            obj.labels.popleft()
        voted = self._vote(obj)
        if voted != obj.category:
            old, obj.category = obj.category, voted
            obj.history.clear()
            log.info("instance %d is a %s after all (was %s)", obj.instance_id, voted, old)
            self.listener.recategorised(obj, old)
        if det.category == obj.category:  # a mislabelled sighting keeps the track alive but says nothing of its pose
            obj.score = det.score
            obj.history.append((stamp_s, det.pose_in_base))
            del obj.history[: -s.history_len]
            obj.pose_in_base = self._smoothed(obj)
        self._set_present(obj)
        if not obj.confirmed and obj.hits >= s.confirm_frames:
            self._confirm(obj)

    def _set_present(self, obj: TrackedObject) -> None:
        if obj.absent:
            obj.absent = False
            log.info("instance %d (%s) is seen again", obj.instance_id, obj.category)

    @staticmethod
    def _vote(obj: TrackedObject) -> str:
        counts = Counter(obj.labels)
        best = max(counts.values())
        if counts.get(obj.category, 0) == best:
            return obj.category  # ties keep the category it has
        return max(counts, key=lambda c: counts[c])

    def _smoothed(self, obj: TrackedObject) -> Pose:
        """Mean of the latest observations that lie within ``still_radius_m`` of the newest one."""
        s = self.settings
        latest = obj.history[-1][1]
        recent = [p for _, p in obj.history[-s.smooth_frames:]]
        still = [p for p in recent if float(np.linalg.norm(p.position - latest.position)) <= s.still_radius_m]
        position = np.mean([p.position for p in still], axis=0)
        yaw0 = latest.yaw_rad
        turns = [_wrap(p.yaw_rad - yaw0) for p in still]
        turns = [t for t in turns if abs(t) < math.radians(30)]  # a half-turn flip of a symmetric object is no turn
        yaw = yaw0 + (float(np.mean(turns)) if turns else 0.0)
        return Pose(position, quat_from_yaw(yaw))

    def _confirm(self, obj: TrackedObject) -> None:
        obj.confirmed = True
        self.listener.confirmed(obj)

    def _add(self, det: Detection, stamp_s: float) -> None:
        obj = TrackedObject(self._next_id, det.category, det.pose_in_base, det.score, stamp_s, stamp_s, 0)
        obj.history.append((stamp_s, det.pose_in_base))
        obj.labels.append(det.category)
        self._objects[obj.instance_id] = obj
        self._next_id += 1
        if self.settings.confirm_frames <= 1:
            self._confirm(obj)

    def _forget(self, obj: TrackedObject) -> None:
        del self._objects[obj.instance_id]
        places = [(obj.position[:2].copy(), self.settings.match_radius_m)]
        if self.moved_hint == obj.instance_id:
            if not self.moved_seen:
                places = [(p, self.settings.moved_radius_m) for p in self.moved_to] or places
            self.moved_hint = None
            self.moved_to = []
        if obj.confirmed:
            log.info("instance %d (%s) is gone", obj.instance_id, obj.category)
        self.listener.forgotten(obj, places)


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2 * math.pi) - math.pi
