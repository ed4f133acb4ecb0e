"""The frame registry: detected objects, their stable names, and ambiguity.

Why: the learned tree refers to frames by category (``banana``, ``bowl``). When a category is
seen several times, its instances are named ``banana_1``, ``banana_2`` … (stable across
detections by tracking), and looking up plain ``banana`` raises :class:`AmbiguousFrameError`
until the person has said which one is meant; that instance then takes the plain name.

Why hysteresis: a detector blinks. An object that is missed for one frame must keep its name, and
a detection of nothing (or a banana labelled "apple" once) must not become a phantom instance that
makes the scene look ambiguous — or, worse, makes a vanished banana look present. So

* a new detection starts a *tentative* track, which gets a name only once it has been seen in
  ``confirm_frames`` frames, with the same label, within ``confirm_radius_m``; it survives up to
  ``tentative_miss_limit`` consecutive misses (a detector that misses 15 % of the time would
  otherwise drop a real second banana before it is ever named, and the first banana would take
  the plain name: the wrong pick this registry exists to prevent);
* a named track is forgotten only after more than ``miss_limit`` consecutive missed frames;
* a plain category name is handed out only once the category has been *settled*: at least
  ``settle_frames`` frames merged since the start and since a named track of it vanished,
  ``recheck_frames`` since a tentative one did, and no tentative track of it now
  (:class:`PendingFrameError` until then). Why: absence of a second
  banana is only known after enough looks; asking is safe, acting on one of two is not;
* confirmed tracks are matched first, tentative ones only to what is left (a mislabelled sighting
  of a known apple never feeds a tentative "banana" there); the instance the person chose keeps
  to detections of its own category within ``resolved_radius_m``: a resolved identity never
  jumps to another object;
* detections are matched to tracks by position across categories (a wrong label costs
  ``mismatch_cost_m`` extra), and a track's category is the majority vote of its last labels,
  so a label that is wrong now and then changes nothing;
* the pose is the mean of the recent observations that agree with the latest one (jitter
  averages out; an object that moved follows at once).

During manipulation detection is paused; on resume the one object that may have moved
(``moved_instance``) takes the leftover detection of its category nearest to where it was put
(``moved_to``: the grasp or release point; within ``moved_radius_m``, horizontally), and keeps that
privilege until it has been seen ``confirm_frames`` times at its new place. If the chosen instance
vanishes (a banana dropped where the camera cannot see it), its plain name passes to no other
instance (:class:`LostFrameError`); a new track confirmed where it was last, or where it was put,
is the chosen one again. Until it is seen there,
:meth:`FrameRegistry.locate` (a look-up that needs the pose) raises :class:`PendingFrameError`;
:meth:`FrameRegistry.lookup` still answers who it is (``in gripper banana?``). Listeners (:meth:`subscribe`) hear of
every change of names, so a dialogue about a banana that was taken away can stop.

Errors::

    FrameError
    ├── UnknownFrameError      no object of that name or category is known
    ├── PendingFrameError      not settled yet (another instance may appear, or it moved unseen): wait
    ├── LostFrameError         the instance the person chose is no longer seen: never another in its place
    └── AmbiguousFrameError    several instances of the category, none resolved
"""

from __future__ import annotations

from core.errors import TaskFailedError
import logging
import math
from collections import Counter, deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import linear_sum_assignment

from core.pose import Pose, quat_from_yaw

log = logging.getLogger(__name__)

_FAR = 1e6  # assignment cost of a pair outside the gate


class FrameError(TaskFailedError, LookupError):
    """A frame name that cannot be resolved to one object."""


class UnknownFrameError(FrameError):
    def __init__(self, name: str, known: Sequence[str]) -> None:
        super().__init__(f"no object named {name!r} in the scene (known: {', '.join(known) or 'none'})")
        self.name = name


class PendingFrameError(FrameError):
    """Not settled yet: another instance of the category may appear, or the object moved and is unseen."""

    def __init__(self, category: str, reason: str = "another one may be there") -> None:
        super().__init__(f"{category!r} is not settled yet: {reason} (wait for the next frames)")
        self.category = category


class LostFrameError(FrameError):
    """The instance the person chose vanished; the plain name must not pass to another instance."""

    def __init__(self, category: str, where: np.ndarray) -> None:
        super().__init__(f"the {category} chosen earlier is no longer seen (last near x {where[0]:.2f} m, "
                         f"y {where[1]:.2f} m); no other {category} takes its place without asking")
        self.category = category


class AmbiguousFrameError(FrameError):
    def __init__(self, category: str, candidates: Sequence[str]) -> None:
        super().__init__(f"{category!r} is ambiguous: {', '.join(candidates)}")
        self.category = category
        self.candidates = list(candidates)


@dataclass(frozen=True)
class Detection:
    """One object seen in one camera frame, in the robot base frame.

    ``mask`` (image-sized, boolean) and ``box`` (u_min, v_min, u_max, v_max pixels) are what the
    detector saw, when it has them; the registry itself uses only category, pose and score.
    """

    category: str
    pose_in_base: Pose
    score: float = 1.0
    mask: NDArray[np.bool_] | None = field(default=None, compare=False, repr=False)
    box: tuple[int, int, int, int] | None = field(default=None, compare=False)


@dataclass
class TrackedObject:
    """An object the registry keeps across detections."""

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
    history: list[tuple[float, Pose]] = field(default_factory=list)  # observations of its own category
    labels: deque[str] = field(default_factory=deque)  # the categories it was detected as, newest last

    @property
    def position(self) -> np.ndarray:
        return self.pose_in_base.position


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
                 settle_frames: int = 5, recheck_frames: int = 3, resolved_radius_m: float = 0.03, moved_radius_m: float = 0.15) -> None:
        if confirm_frames < 1 or miss_limit < 0 or history_len < 1 or smooth_frames < 1:
            raise ValueError("confirm_frames, history_len and smooth_frames must be at least 1, miss_limit at least 0")
        if tentative_miss_limit < 0 or settle_frames < 0 or recheck_frames < 0:
            raise ValueError("tentative_miss_limit, settle_frames and recheck_frames must not be negative")
        for name, value in (("match_radius_m", match_radius_m), ("resolved_radius_m", resolved_radius_m),
                            ("moved_radius_m", moved_radius_m), ("confirm_radius_m", confirm_radius_m)):
            if value <= 0:
                raise ValueError(f"{name} must be positive, got {value}")
        self.match_radius_m = match_radius_m
        self.miss_limit = miss_limit
        self.history_len = history_len
        self.confirm_frames = confirm_frames
        self.mismatch_cost_m = mismatch_cost_m
        self.still_radius_m = still_radius_m
        self.smooth_frames = smooth_frames
        self.confirm_radius_m = confirm_radius_m
        self.tentative_miss_limit = tentative_miss_limit
        self.settle_frames = settle_frames
        self.recheck_frames = recheck_frames
        self.resolved_radius_m = resolved_radius_m
        self.moved_radius_m = moved_radius_m
        self._unsettled_until: dict[str, int] = {}  # category -> update_count before which its plain name waits
        self._moved_to: list[np.ndarray] = []  # where the moved object may be (x, y in the base frame)
        self._moved_seen = False  # has the moved object been seen since the resume?
        self._objects: dict[int, TrackedObject] = {}
        self._next_id = 1
        self._next_ordinal: dict[str, int] = {}
        self._resolved: dict[str, int] = {}  # category -> instance id chosen by the person
        #: category -> places (x, y, radius) where its chosen instance, now vanished, may turn up again
        self._lost: dict[str, list[tuple[np.ndarray, float]]] = {}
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

    def resume(self, moved_instance: int | None = None, moved_to: Sequence[float] | np.ndarray | None = None) -> None:
        """Accept detections again; ``moved_instance`` is the one object that may have moved.

        ``moved_to`` (base frame, metres; only x and y count) is where the skill took it: the grasp
        point of a pick (the object is lifted above it), the release point of a drop. A detection
        farther than ``moved_radius_m`` from it is never taken for the moved object. Resuming
        again before it was seen (a failed skill) keeps the earlier places as candidates too.
        """
        self._paused = False
        if moved_instance is not None and moved_instance in self._objects:
            if self._moved_hint != moved_instance or self._moved_seen:
                self._moved_to = []
            if moved_to is not None:
                self._moved_to.append(np.asarray(moved_to, dtype=float)[:2].copy())
            self._moved_hint = moved_instance
            self._moved_seen = False
            self._objects[moved_instance].hits = 0
        self.epoch += 1

    def subscribe(self, listener: Callable[[NameChange], None]) -> None:
        """Call ``listener`` with a :class:`NameChange` whenever the names change."""
        self._listeners.append(listener)

    def update(self, detections: Sequence[Detection], stamp_s: float) -> bool:
        """Merge one frame's detections; returns True when the names changed. Ignored while paused."""
        if self._paused:
            return False
        self.update_count += 1
        before = self.name_map()
        hint = self._objects.get(self._moved_hint) if self._moved_hint is not None else None
        confirmed = [o for o in self._objects.values() if o.confirmed and o is not hint]
        tentative = [o for o in self._objects.values() if not o.confirmed and o is not hint]
        # Named tracks first: what they explain never starts or feeds a tentative track.
        pairs, leftover = self._associate(list(detections), confirmed)
        matched: set[int] = set()
        for det, obj in pairs:
            self._observe(obj, det, stamp_s)
            matched.add(obj.instance_id)
        if hint is not None:
            det = self._moved_detection(hint, leftover)
            if det is not None:
                # By identity: a Detection compares by value, and numpy poses cannot be compared so.
                leftover = [d for d in leftover if d is not det]
                if float(np.linalg.norm(det.pose_in_base.position - hint.position)) > self.match_radius_m:
                    hint.history.clear()  # a new place: the old observations say nothing about it
                self._observe(hint, det, stamp_s)
                matched.add(hint.instance_id)
                self._moved_seen = True
                if hint.hits >= self.confirm_frames:
                    self._moved_hint = None
                    self._moved_to = []
        pairs, leftover = self._associate(leftover, tentative)
        for det, obj in pairs:
            self._observe(obj, det, stamp_s)
            matched.add(obj.instance_id)
        for obj in list(self._objects.values()):
            if obj.instance_id in matched:
                continue
            obj.misses += 1
            if obj.confirmed:
                obj.hits = 0
                if obj.misses > self.miss_limit:
                    self._forget(obj)
            elif obj.misses > self.tentative_miss_limit:
                self._forget(obj)
        for det in leftover:
            self._add(det, stamp_s)
        return self._announce(before)

    def _moved_detection(self, hint: TrackedObject, leftover: list[Detection]) -> Detection | None:
        """The leftover detection of the moved object's category nearest to where it was put, if any."""
        own = [d for d in leftover if d.category == hint.category]
        if not own:
            return None
        if self._moved_to:
            def away(d: Detection) -> float:
                xy = d.pose_in_base.position[:2]
                return min(float(np.linalg.norm(xy - p)) for p in self._moved_to)
            near = [d for d in own if away(d) <= self.moved_radius_m]
            return min(near, key=away) if near else None
        # No place given: near its last pose, else the best leftover of its category.
        return min(own, key=lambda d: (float(np.linalg.norm(d.pose_in_base.position - hint.position)) > self.match_radius_m,
                                       -d.score))

    def _announce(self, before: dict[str, int]) -> bool:
        after = self.name_map()
        if after == before:
            return False
        log.info("frames renamed: %s -> %s", sorted(before), sorted(after))
        change = NameChange(before, after)
        for listener in list(self._listeners):
            listener(change)
        return True

    def _associate(
        self, dets: list[Detection], tracks: list[TrackedObject]
    ) -> tuple[list[tuple[Detection, TrackedObject]], list[Detection]]:
        """Gated minimum-cost matching of detections to tracks; a different label costs extra."""
        if not dets or not tracks:
            return [], list(dets)
        cost = np.full((len(dets), len(tracks)), _FAR)
        for i, d in enumerate(dets):
            for j, t in enumerate(tracks):
                c = float(np.linalg.norm(d.pose_in_base.position - t.position))
                if not t.confirmed:
                    # A tentative track must be seen again at the same place with the same label:
                    # two phantoms rarely agree on both.
                    if d.category != t.category or c > self.confirm_radius_m:
                        continue
                elif self._resolved.get(t.category) == t.instance_id:
                    # The chosen instance does not move by itself: only its own kind, close by.
                    if d.category != t.category or c > self.resolved_radius_m:
                        continue
                elif d.category != t.category:
                    c += self.mismatch_cost_m
                if c <= self.match_radius_m:
                    cost[i, j] = c
        rows, cols = linear_sum_assignment(cost)
        pairs, used = [], set()
        for r, c in zip(rows, cols, strict=True):
            if cost[r, c] < _FAR:
                pairs.append((dets[r], tracks[c]))
                used.add(r)
        return pairs, [d for i, d in enumerate(dets) if i not in used]

    def _observe(self, obj: TrackedObject, det: Detection, stamp_s: float) -> None:
        obj.last_seen_s = stamp_s
        obj.misses = 0
        obj.hits += 1
        obj.labels.append(det.category)
        while len(obj.labels) > self.history_len:
            obj.labels.popleft()
        voted = self._vote(obj)
        if voted != obj.category:
            self._recategorise(obj, voted)
        if det.category == obj.category:  # a mislabelled sighting keeps the track alive but says nothing of its pose
            obj.score = det.score
            obj.history.append((stamp_s, det.pose_in_base))
            del obj.history[: -self.history_len]
            obj.pose_in_base = self._smoothed(obj)
        if not obj.confirmed and obj.hits >= self.confirm_frames:
            self._confirm(obj)

    def _vote(self, obj: TrackedObject) -> str:
        counts = Counter(obj.labels)
        best = max(counts.values())
        if counts.get(obj.category, 0) == best:
            return obj.category  # ties keep the category it has
        return max(counts, key=lambda c: counts[c])

    def _recategorise(self, obj: TrackedObject, category: str) -> None:
        log.info("instance %d is a %s after all (was %s)", obj.instance_id, category, obj.category)
        if self._resolved.get(obj.category) == obj.instance_id:
            del self._resolved[obj.category]
        if obj.confirmed:
            self._unsettle(obj.category, self.settle_frames)  # one fewer of the old kind: hiding, or gone?
        obj.category = category
        obj.history.clear()
        if obj.confirmed:
            obj.ordinal = self._take_ordinal(category)

    def _smoothed(self, obj: TrackedObject) -> Pose:
        """Mean of the latest observations that lie within ``still_radius_m`` of the newest one."""
        latest = obj.history[-1][1]
        recent = [p for _, p in obj.history[-self.smooth_frames:]]
        still = [p for p in recent if float(np.linalg.norm(p.position - latest.position)) <= self.still_radius_m]
        position = np.mean([p.position for p in still], axis=0)
        yaw0 = latest.yaw_rad
        turns = [_wrap(p.yaw_rad - yaw0) for p in still]
        turns = [t for t in turns if abs(t) < math.radians(30)]  # a half-turn flip of a symmetric object is no turn
        yaw = yaw0 + (float(np.mean(turns)) if turns else 0.0)
        return Pose(position, quat_from_yaw(yaw))

    def _take_ordinal(self, category: str) -> int:
        if not any(o.confirmed and o.category == category for o in self._objects.values()):
            self._next_ordinal[category] = 1  # nobody left to confuse: numbering starts again
        ordinal = self._next_ordinal.get(category, 1)
        self._next_ordinal[category] = ordinal + 1
        return ordinal

    def _confirm(self, obj: TrackedObject) -> None:
        obj.ordinal = self._take_ordinal(obj.category)
        obj.confirmed = True
        places = self._lost.get(obj.category)
        if places and any(float(np.linalg.norm(obj.position[:2] - p)) <= r for p, r in places):
            # The chosen one seen again where it was last (the banana in the bowl, hidden a while).
            del self._lost[obj.category]
            self._resolved[obj.category] = obj.instance_id
            log.info("instance %d is the chosen %s again", obj.instance_id, obj.category)
        log.debug("instance %d confirmed as %s #%d", obj.instance_id, obj.category, obj.ordinal)

    def _unsettle(self, category: str, frames: int) -> None:
        until = self.update_count + frames
        self._unsettled_until[category] = max(self._unsettled_until.get(category, 0), until)

    def _add(self, det: Detection, stamp_s: float) -> None:
        obj = TrackedObject(self._next_id, det.category, det.pose_in_base, det.score, stamp_s, stamp_s, 0)
        obj.history.append((stamp_s, det.pose_in_base))
        obj.labels.append(det.category)
        self._objects[obj.instance_id] = obj
        self._next_id += 1
        if self.confirm_frames <= 1:
            self._confirm(obj)

    def _forget(self, obj: TrackedObject) -> None:
        del self._objects[obj.instance_id]
        # A vanished instance, or a candidate that stopped being seen, may only be hiding: the plain
        # name waits for a few more frames without it.
        self._unsettle(obj.category, self.settle_frames if obj.confirmed else self.recheck_frames)
        if obj.confirmed:
            log.info("instance %d (%s) is gone", obj.instance_id, obj.category)
        if self._resolved.get(obj.category) == obj.instance_id:
            del self._resolved[obj.category]
            places = [(obj.position[:2].copy(), self.match_radius_m)]
            if self._moved_hint == obj.instance_id and not self._moved_seen:
                places = [(p, self.moved_radius_m) for p in self._moved_to] or places
            self._lost[obj.category] = places
            log.info("the chosen %s (instance %d) is no longer seen", obj.category, obj.instance_id)
        if self._moved_hint == obj.instance_id:
            self._moved_hint = None
            self._moved_to = []

    # -- naming and lookup -------------------------------------------------------------------------

    def objects(self) -> list[TrackedObject]:
        """The named (confirmed) objects, oldest first."""
        return sorted((o for o in self._objects.values() if o.confirmed), key=lambda o: o.instance_id)

    def tracks(self) -> list[TrackedObject]:
        """Every track, tentative ones included (for diagnostics)."""
        return sorted(self._objects.values(), key=lambda o: o.instance_id)

    def name_of(self, obj: TrackedObject) -> str:
        if not obj.confirmed:
            raise UnknownFrameError(f"#{obj.instance_id} (not confirmed yet)", sorted(self.name_map()))
        same = [o for o in self._objects.values() if o.confirmed and o.category == obj.category]
        if (len(same) == 1 and obj.category not in self._lost) or self._resolved.get(obj.category) == obj.instance_id:
            return obj.category
        # The ordinal is fixed at first sight, so an instance keeps its name while others come and go.
        return f"{obj.category}_{obj.ordinal}"

    def name_map(self) -> dict[str, int]:
        return {self.name_of(o): o.instance_id for o in self.objects()}

    def candidates(self, category: str) -> list[tuple[str, TrackedObject]]:
        """Every named instance of ``category`` with its current name, in name order."""
        found = [(self.name_of(o), o) for o in self.objects() if o.category == category]
        return sorted(found, key=lambda item: item[1].ordinal)

    def pending(self, category: str) -> bool:
        """Is a tentative track of ``category`` being watched (a second banana that may be real)?

        Why: acting on the plain name while a second instance is about to be confirmed would pick
        one of two bananas without asking. A tentative track lives until it is confirmed or has
        been missed more than ``tentative_miss_limit`` frames in a row.
        """
        return any(not o.confirmed and o.category == category for o in self._objects.values())

    def settled(self, category: str) -> bool:
        """May the plain name ``category`` be trusted to mean its one instance?

        Only after ``settle_frames`` frames since the start and since a named track of it was last
        forgotten, ``recheck_frames`` since a tentative one was dropped (a real object missed a few
        times in a row must not be given up on at once), with no tentative track of it now, and
        no named track of another category with fewer than ``settle_frames`` labels yet.
        Why these counts: with a detector that misses one frame in five, an object unseen in
        five frames is still there with odds of about 1 in 2000.
        """
        until = max(self.settle_frames, self._unsettled_until.get(category, 0))
        if self.update_count < until or self.pending(category):
            return False
        # A young named track may still turn out to be one of these (a banana called "carrot" twice).
        return not any(o.confirmed and o.category != category and len(o.labels) < self.settle_frames
                       for o in self._objects.values())

    def is_ambiguous(self, category: str) -> bool:
        return len(self.candidates(category)) > 1 and category not in self._resolved and category not in self._lost

    def lookup(self, name: str) -> TrackedObject:
        """The object called ``name``: a plain category, or an instance name such as ``banana_2``."""
        for obj in self.objects():
            if self.name_of(obj) == name:
                if name == obj.category and obj.category not in self._resolved and not self.settled(name):
                    raise PendingFrameError(name, "another one may be there" if self.pending(name)
                                            else "too few frames since the start or since one vanished")
                return obj
        if name in self._lost:
            raise LostFrameError(name, self._lost[name][-1][0])
        if self.is_ambiguous(name):
            raise AmbiguousFrameError(name, [n for n, _ in self.candidates(name)])
        raise UnknownFrameError(name, sorted(self.name_map()))

    def locate(self, name: str) -> TrackedObject:
        """Like :meth:`lookup`, for a use that needs the pose (a grasp, "is it in the bowl?").

        Why separate: the moved object keeps its identity while it is in the gripper (``lookup``
        answers ``in gripper banana?``), but its pose is unknown until it is seen at its new place.
        """
        obj = self.lookup(name)
        if obj.instance_id == self._moved_hint and not self._moved_seen:
            raise PendingFrameError(obj.category, "it was moved and is not seen at its new place yet")
        return obj

    def get(self, instance_id: int) -> TrackedObject | None:
        obj = self._objects.get(instance_id)
        return obj if obj is not None and obj.confirmed else None

    def resolve(self, category: str, instance_id: int) -> None:
        """The person chose ``instance_id``: it takes the plain name ``category``."""
        obj = self.get(instance_id)
        if obj is None or obj.category != category:
            raise UnknownFrameError(f"{category}#{instance_id}", sorted(self.name_map()))
        before = self.name_map()
        self._resolved[category] = instance_id
        self._lost.pop(category, None)
        self._announce(before)

    def resolved(self) -> dict[str, int]:
        return dict(self._resolved)


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2 * math.pi) - math.pi
