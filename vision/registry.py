"""The frame registry: detected objects, their stable names, and ambiguity.

Why: the learned tree refers to frames by category (``banana``, ``bowl``). When a category is
seen several times, its instances are named ``banana_1``, ``banana_2`` … (stable across
detections by tracking), and looking up plain ``banana`` raises :class:`AmbiguousFrameError`
until the person has said which one is meant; that instance then takes the plain name.

Errors::

    FrameError
    ├── UnknownFrameError      no object of that name or category is known
    └── AmbiguousFrameError    several instances of the category, none resolved
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import linear_sum_assignment

from vision.geometry import Pose

log = logging.getLogger(__name__)

class FrameError(LookupError):
    """A frame name that cannot be resolved to one object."""

class UnknownFrameError(FrameError):
    def __init__(self, name: str, known: Sequence[str]) -> None:
        super().__init__(f"no object named {name!r} in the scene (known: {', '.join(known) or 'none'})")
        self.name = name

class AmbiguousFrameError(FrameError):
    def __init__(self, category: str, candidates: Sequence[str]) -> None:
        super().__init__(f"{category!r} is ambiguous: {', '.join(candidates)}")
        self.category = category
        self.candidates = list(candidates)

@dataclass(frozen=True)
class Detection:
    """One object seen in one camera frame, in the robot base frame."""

    category: str
    pose_in_base: Pose
    score: float = 1.0

@dataclass
class TrackedObject:
    """An object the registry keeps across detections."""

    instance_id: int
    category: str
    pose_in_base: Pose
    score: float
    first_seen_s: float
    last_seen_s: float
    ordinal: int  # order of appearance within its category: the k of banana_k
    misses: int = 0
    history: list[tuple[float, Pose]] = field(default_factory=list)

    @property
    def position(self) -> np.ndarray:
        return self.pose_in_base.position

@dataclass(frozen=True)
class NameChange:
    """Names before and after an update, for listeners (a dialogue about a vanished banana)."""

    before: dict[str, int]
    after: dict[str, int]

class FrameRegistry:
    """Keeps detected objects, tracks them, names them, and resolves ambiguity."""

    def __init__(self, match_radius_m: float = 0.06, miss_limit: int = 2, history_len: int = 20) -> None:
        self.match_radius_m = match_radius_m
        self.miss_limit = miss_limit
        self.history_len = history_len
        self._objects: dict[int, TrackedObject] = {}
        self._next_id = 1
        self._next_ordinal: dict[str, int] = {}
        self._resolved: dict[str, int] = {}  # category -> instance id chosen by the person
        self._paused = False
        self._moved_hint: int | None = None
        self._listeners: list[Callable[[NameChange], None]] = []
        self.update_count = 0  # detections merged (not counting paused frames)
        self.epoch = 0  # bumped on every pause and resume: a frame captured in another epoch is stale

    # -- perception side -------------------------------------------------------------------------

    @property
    def paused(self) -> bool:
        return self._paused

    def pause(self) -> None:
        """Stop accepting detections (the arm occludes the scene during manipulation)."""
        self._paused = True
        self.epoch += 1

    def resume(self, moved_instance: int | None = None) -> None:
        """Accept detections again; ``moved_instance`` is the one object that may have moved."""
        self._paused = False
        self._moved_hint = moved_instance
        self.epoch += 1

    def subscribe(self, listener: Callable[[NameChange], None]) -> None:
        self._listeners.append(listener)

    def update(self, detections: Sequence[Detection], stamp_s: float) -> bool:
        """Merge one frame's detections; returns True when the names changed. Ignored while paused."""
        if self._paused:
            return False
        self.update_count += 1
        before = self.name_map()
        matched: set[int] = set()
        unmatched: list[Detection] = []
        for category in sorted({d.category for d in detections} | {o.category for o in self._objects.values()}):
            dets = [d for d in detections if d.category == category]
            tracks = [o for o in self._objects.values() if o.category == category]
            pairs, leftover = self._associate(dets, tracks)
            for det, obj in pairs:
                self._observe(obj, det, stamp_s)
                matched.add(obj.instance_id)
            unmatched.extend(leftover)
        # The manipulated object may have moved anywhere: give it the leftover of its category.
        hint = self._objects.get(self._moved_hint) if self._moved_hint is not None else None
        if hint is not None and hint.instance_id not in matched:
            for det in unmatched:
                if det.category == hint.category:
                    self._observe(hint, det, stamp_s)
                    matched.add(hint.instance_id)
                    unmatched.remove(det)
                    break
        self._moved_hint = None
        for obj in list(self._objects.values()):
            if obj.instance_id not in matched:
                obj.misses += 1
                if obj.misses > self.miss_limit:
                    self._forget(obj)
        for det in unmatched:
            self._add(det, stamp_s)
        after = self.name_map()
        if after != before:
            change = NameChange(before, after)
            log.info("frames renamed: %s -> %s", sorted(before), sorted(after))
            for listener in self._listeners:
                listener(change)
            return True
        return False

    def _associate(
        self, dets: list[Detection], tracks: list[TrackedObject]
    ) -> tuple[list[tuple[Detection, TrackedObject]], list[Detection]]:
        if not dets or not tracks:
            return [], list(dets)
        cost = np.array([[float(np.linalg.norm(d.pose_in_base.position - t.position)) for t in tracks] for d in dets])
        rows, cols = linear_sum_assignment(cost)
        pairs, used = [], set()
        for r, c in zip(rows, cols, strict=True):
            if cost[r, c] <= self.match_radius_m:
                pairs.append((dets[r], tracks[c]))
                used.add(r)
        return pairs, [d for i, d in enumerate(dets) if i not in used]

    def _observe(self, obj: TrackedObject, det: Detection, stamp_s: float) -> None:
        obj.pose_in_base = det.pose_in_base
        obj.score = det.score
        obj.last_seen_s = stamp_s
        obj.misses = 0
        obj.history.append((stamp_s, det.pose_in_base))
        del obj.history[: -self.history_len]

    def _add(self, det: Detection, stamp_s: float) -> None:
        ordinal = self._next_ordinal.get(det.category, 1)
        self._next_ordinal[det.category] = ordinal + 1
        obj = TrackedObject(self._next_id, det.category, det.pose_in_base, det.score, stamp_s, stamp_s, ordinal)
        obj.history.append((stamp_s, det.pose_in_base))
        self._objects[obj.instance_id] = obj
        self._next_id += 1

    def _forget(self, obj: TrackedObject) -> None:
        del self._objects[obj.instance_id]
        if self._resolved.get(obj.category) == obj.instance_id:
            del self._resolved[obj.category]

    # -- naming and lookup -------------------------------------------------------------------------

    def objects(self) -> list[TrackedObject]:
        return sorted(self._objects.values(), key=lambda o: o.instance_id)

    def name_of(self, obj: TrackedObject) -> str:
        same = [o for o in self._objects.values() if o.category == obj.category]
        if len(same) == 1 or self._resolved.get(obj.category) == obj.instance_id:
            return obj.category
        # The ordinal is fixed at first sight, so an instance keeps its name while others come and go.
        return f"{obj.category}_{obj.ordinal}"

    def name_map(self) -> dict[str, int]:
        return {self.name_of(o): o.instance_id for o in self.objects()}

    def candidates(self, category: str) -> list[tuple[str, TrackedObject]]:
        """Every instance of ``category`` with its current name, in name order."""
        found = [(self.name_of(o), o) for o in self.objects() if o.category == category]
        return sorted(found, key=lambda item: item[1].ordinal)

    def is_ambiguous(self, category: str) -> bool:
        return len(self.candidates(category)) > 1 and category not in self._resolved

    def lookup(self, name: str) -> TrackedObject:
        """The object called ``name``: a plain category, or an instance name such as ``banana_2``."""
        for obj in self._objects.values():
            if self.name_of(obj) == name:
                return obj
        if self.is_ambiguous(name):
            raise AmbiguousFrameError(name, [n for n, _ in self.candidates(name)])
        raise UnknownFrameError(name, sorted(self.name_map()))

    def get(self, instance_id: int) -> TrackedObject | None:
        return self._objects.get(instance_id)

    def resolve(self, category: str, instance_id: int) -> None:
        """The person chose ``instance_id``: it takes the plain name ``category``."""
        obj = self._objects.get(instance_id)
        if obj is None or obj.category != category:
            raise UnknownFrameError(f"{category}#{instance_id}", sorted(self.name_map()))
        before = self.name_map()
        self._resolved[category] = instance_id
        after = self.name_map()
        for listener in self._listeners:
            listener(NameChange(before, after))

    def resolved(self) -> dict[str, int]:
        return dict(self._resolved)
