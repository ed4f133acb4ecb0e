"""Naming: what the learned tree calls the tracked objects, and when a name is ambiguous.

Why a module of its own: the tree refers to frames by category (``banana``, ``bowl``); turning
the tracks of :mod:`vision.tracking` into those names, and refusing a name that could mean two
objects, is the safety rule of the whole project (never pick one of two bananas at random).

* a category with one object on the table is ``banana``; several are ``banana_1``, ``banana_2``
  … by order of appearance (an instance keeps its number while others come and go); only
  objects on the table count (:attr:`~vision.tracking.TrackedObject.present`): a banana taken
  away is nobody's name and no candidate within ``absent_frames`` frames;
* looking up the plain name of several raises :class:`AmbiguousFrameError` until the person
  chose one (:meth:`FrameNames.resolve`): that one takes the plain name, the others keep theirs;
* the plain name is handed out only once the category is *settled*: at least ``settle_frames``
  frames merged since the start and since an object of it went missing, ``recheck_frames``
  since a tentative one was dropped, and no tentative track of it now
  (:class:`PendingFrameError` until then). Why: absence of a second banana is only known after
  enough looks; asking is safe, acting on one of two is not. With a detector that misses one
  frame in five, an object unseen in five frames is still there with odds of about 1 in 2000;
* the chosen instance missing for a few frames makes its name wait (pending); forgotten, its
  name passes to no other instance (:class:`LostFrameError`) until a new track is confirmed
  where it was last, or where it was put.

Errors::

    FrameError
    ├── UnknownFrameError      no object of that name or category is known
    ├── PendingFrameError      not settled yet (another instance may appear, or it moved unseen): wait
    ├── LostFrameError         the instance the person chose is no longer seen: never another in its place
    └── AmbiguousFrameError    several instances of the category, none resolved
"""

from __future__ import annotations

import logging
from collections.abc import Sequence

import numpy as np

from core.errors import TaskFailedError
from vision.tracking import TrackedObject, Tracker

log = logging.getLogger(__name__)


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


class FrameNames:
    """Names the present tracks of a :class:`~vision.tracking.Tracker`; the tracker's listener."""

    def __init__(self, settle_frames: int = 5, recheck_frames: int = 3) -> None:
        if settle_frames < 0 or recheck_frames < 0:
            raise ValueError("settle_frames and recheck_frames must not be negative")
        self.settle_frames = settle_frames
        self.recheck_frames = recheck_frames
        self.tracker: Tracker | None = None  # bound by the registry
        self._unsettled_until: dict[str, int] = {}  # category -> update_count before which its plain name waits
        self._next_ordinal: dict[str, int] = {}
        self._resolved: dict[str, int] = {}  # category -> instance id chosen by the person
        #: category -> places (x, y, radius) where its chosen instance, now vanished, may turn up again
        self._lost: dict[str, list[tuple[np.ndarray, float]]] = {}

    @property
    def _tracks(self) -> Tracker:
        assert self.tracker is not None, "FrameNames is used through FrameRegistry"
        return self.tracker

    # -- what tracking tells us ------------------------------------------------------------------

    def is_pinned(self, obj: TrackedObject) -> bool:
        return self._resolved.get(obj.category) == obj.instance_id

    def confirmed(self, obj: TrackedObject) -> None:
        obj.ordinal = self._take_ordinal(obj.category, exclude=obj)
        places = self._lost.get(obj.category)
        if places and any(float(np.linalg.norm(obj.position[:2] - p)) <= r for p, r in places):
            # The chosen one seen again where it was last (the banana in the bowl, hidden a while).
            del self._lost[obj.category]
            self._resolved[obj.category] = obj.instance_id
            log.info("instance %d is the chosen %s again", obj.instance_id, obj.category)
        log.debug("instance %d confirmed as %s #%d", obj.instance_id, obj.category, obj.ordinal)

    def recategorised(self, obj: TrackedObject, old_category: str) -> None:
        if self._resolved.get(old_category) == obj.instance_id:
            del self._resolved[old_category]
        if obj.confirmed:
            self._unsettle(old_category, self.settle_frames)  # one fewer of the old kind: hiding, or gone?
            obj.ordinal = self._take_ordinal(obj.category, exclude=obj)

    def went_absent(self, obj: TrackedObject) -> None:
        # Taken away, or only hiding: the plain name of its category waits a few more frames.
        self._unsettle(obj.category, self.settle_frames)

    def forgotten(self, obj: TrackedObject, places: list[tuple[np.ndarray, float]]) -> None:
        if not obj.confirmed:
            self._unsettle(obj.category, self.recheck_frames)  # a candidate that stopped being seen
        elif not obj.absent:
            self._unsettle(obj.category, self.settle_frames)
        if self._resolved.get(obj.category) == obj.instance_id:
            del self._resolved[obj.category]
            self._lost[obj.category] = places
            log.info("the chosen %s (instance %d) is no longer seen", obj.category, obj.instance_id)

    def _take_ordinal(self, category: str, exclude: TrackedObject) -> int:
        if not any(o.confirmed and o.category == category for o in self._tracks.all() if o is not exclude):
            self._next_ordinal[category] = 1  # nobody left to confuse: numbering starts again
        ordinal = self._next_ordinal.get(category, 1)
        self._next_ordinal[category] = ordinal + 1
        return ordinal

    def _unsettle(self, category: str, frames: int) -> None:
        until = self._tracks.update_count + frames
        self._unsettled_until[category] = max(self._unsettled_until.get(category, 0), until)

    # -- names -----------------------------------------------------------------------------------

    def objects(self) -> list[TrackedObject]:
        return self._tracks.present()

    def name_of(self, obj: TrackedObject) -> str:
        if not obj.present:
            raise UnknownFrameError(f"#{obj.instance_id} (not {'seen now' if obj.confirmed else 'confirmed yet'})",
                                    sorted(self.name_map()))
        if self._resolved.get(obj.category) == obj.instance_id:
            return obj.category
        same = [o for o in self.objects() if o.category == obj.category]
        if len(same) == 1 and obj.category not in self._lost and obj.category not in self._resolved:
            return obj.category
        # The ordinal is fixed at first sight, so an instance keeps its name while others come and go.
        return f"{obj.category}_{obj.ordinal}"

    def name_map(self) -> dict[str, int]:
        return {self.name_of(o): o.instance_id for o in self.objects()}

    def candidates(self, category: str) -> list[tuple[str, TrackedObject]]:
        found = [(self.name_of(o), o) for o in self.objects() if o.category == category]
        return sorted(found, key=lambda item: item[1].ordinal)

    def settled(self, category: str) -> bool:
        tracks = self._tracks
        until = max(self.settle_frames, self._unsettled_until.get(category, 0))
        if tracks.update_count < until or tracks.tentative(category):
            return False
        # A young named track may still turn out to be one of these (a banana called "carrot" twice).
        return not any(o.confirmed and o.category != category and len(o.labels) < self.settle_frames
                       for o in tracks.all())

    def is_ambiguous(self, category: str) -> bool:
        return len(self.candidates(category)) > 1 and category not in self._resolved and category not in self._lost

    def lookup(self, name: str) -> TrackedObject:
        for obj in self.objects():
            if self.name_of(obj) == name:
                if name == obj.category and obj.category not in self._resolved and not self.settled(name):
                    raise PendingFrameError(name, "another one may be there" if self._tracks.tentative(name)
                                            else "too few frames since the start or since one vanished")
                return obj
        chosen = self._resolved.get(name)
        if chosen is not None:  # the chosen one, not seen for a few frames: wait, never another in its place
            raise PendingFrameError(name, "the one chosen is not seen right now")
        if name in self._lost:
            raise LostFrameError(name, self._lost[name][-1][0])
        if self.is_ambiguous(name):
            raise AmbiguousFrameError(name, [n for n, _ in self.candidates(name)])
        raise UnknownFrameError(name, sorted(self.name_map()))

    def resolve(self, category: str, instance_id: int) -> None:
        obj = self._tracks.get(instance_id)
        if obj is None or not obj.present or obj.category != category:
            raise UnknownFrameError(f"{category}#{instance_id}", sorted(self.name_map()))
        self._resolved[category] = instance_id
        self._lost.pop(category, None)

    def resolved(self) -> dict[str, int]:
        return dict(self._resolved)

    def lost(self, category: str) -> bool:
        return category in self._lost
