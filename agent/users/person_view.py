"""The person's own view of the table: what a question means to them and whether it is true.

Why a module of its own, written apart from :mod:`agent.disambiguation.relations` (and never
importing it): the simulated person and the viewpoint test must be able to disagree with the
robot the way a person would. So the person reads the robot's question as words (not its
``relation`` field) and judges it with their own geometry, measured from their eyes:

* which of two things is more to the left is the difference of their **bearings** from the eyes
  (turning the head changes neither bearing difference, so where the person looks does not
  matter), turned into metres at their distance;
* which is nearer is the difference of their **distances** from the eyes;
* "A is to the left of B" is true when A's offset from B, so seen, points within 45° of the
  person's left and is at least :data:`CLEAR_M` long that way; false when it points to the right,
  or more than 70° off; in between the person is not sure (:attr:`Verdict.sure` is False).

Every verdict carries ``clearance_m``: how far the scene is from changing the person's mind
(metres an object would have to move). The simulated person hesitates and errs near zero.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

#: An offset shorter than this (metres) tells a person nothing about a direction.
CLEAR_M = 0.02
#: A direction is clearly meant when the offset points within this of it (degrees) ...
CLEAR_CONE_DEG = 45.0
#: ... and clearly not meant beyond this (degrees); in between the person is unsure.
DOUBT_CONE_DEG = 70.0
#: "Close to": surely within this centre distance (metres), surely not beyond the far one.
NEAR_M = 0.12
FAR_M = 0.22

_ORDINALS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6,
             "seventh": 7, "eighth": 8, "ninth": 9, "tenth": 10}
_COUNTS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8}


@dataclass(frozen=True)
class Verdict:
    """Is a description true of one object, to the person? ``holds`` None: they cannot tell."""

    holds: bool | None
    clearance_m: float  # how far from the boundary of the description, metres (>= 0)

    @property
    def sure(self) -> bool:
        return self.holds is not None


@dataclass(frozen=True)
class Meaning:
    """What the words of a question say, as the person understands them.

    ``kind``: "direction" (of a landmark: ``side`` left/right/front/behind, ``landmark``),
    "close" (to ``landmark``), "table_side" (``side`` left/right of the table), "extreme" (the
    candidate furthest to ``side`` left/right/near/far), "ordinal" (``rank`` from the left),
    "group" (one of the ``count`` candidates furthest to ``side``).
    """

    kind: str
    side: str = ""
    landmark: str = ""
    rank: int = 0
    count: int = 0


_LANDMARK = r"(?:the )?(?P<lm>[a-z][a-z ]*?)"
_PATTERNS: tuple[tuple[re.Pattern[str], str, str], ...] = tuple(
    (re.compile(p), kind, side) for p, kind, side in (
        (rf"to the left of {_LANDMARK}\??$", "direction", "left"),
        (rf"to the right of {_LANDMARK}\??$", "direction", "right"),
        (rf"in front of {_LANDMARK}\??$", "direction", "front"),
        (rf"behind {_LANDMARK}\??$", "direction", "behind"),
        (rf"(?:close to|next to|near) {_LANDMARK}\??$", "close", ""),
        (r"on your left side of the table", "table_side", "left"),
        (r"on your right side of the table", "table_side", "right"),
        (r"(?:closer|closest|nearer|nearest) to you", "extreme", "near"),
        (r"(?:farther|farthest|further|furthest) from you", "extreme", "far"),
        (r"(?:more|furthest|farthest) to your left", "extreme", "left"),
        (r"(?:more|furthest|farthest) to your right", "extreme", "right"),
    )
)
_ORDINAL = re.compile(r"\b(?P<rank>" + "|".join(_ORDINALS) + r") from your left")
_GROUP = re.compile(r"one of the (?P<count>" + "|".join(_COUNTS) + r") [a-z ]+? "
                    r"(?P<side>on your left|on your right|closest to you|farthest from you)")


def read_question(text: str) -> Meaning | None:
    """The meaning of a question's words; None when the person cannot make sense of them."""
    t = re.sub(r",\s*right\?$", "?", text.lower())  # "So it is the banana left of the bowl, right?"
    t = re.sub(r"\.\s*is that right\?$", "?", t)  # "I will use the banana left of the bowl. Is that right?"
    t = " ".join(t.replace(",", " ").split())
    group = _GROUP.search(t)
    if group:
        side = {"on your left": "left", "on your right": "right", "closest to you": "near",
                "farthest from you": "far"}[group["side"]]
        return Meaning("group", side=side, count=_COUNTS[group["count"]])
    ordinal = _ORDINAL.search(t)
    if ordinal:
        return Meaning("ordinal", rank=_ORDINALS[ordinal["rank"]])
    for pattern, kind, side in _PATTERNS:
        found = pattern.search(t)
        if found:
            landmark = found.groupdict().get("lm") or ""
            return Meaning(kind, side=side, landmark=landmark.strip().replace(" ", "_"))
    return None


@dataclass(frozen=True)
class PersonView:
    """Where the person's eyes are over the table (base-frame xy, metres) and the table's centre."""

    eye_xy_m: tuple[float, float]
    table_centre_xy_m: tuple[float, float]

    def _polar(self, xy: Sequence[float]) -> tuple[float, float]:
        """(bearing in radians from the table's centre, counter-clockwise: to the person's left; distance in metres)."""
        dx, dy = float(xy[0]) - self.eye_xy_m[0], float(xy[1]) - self.eye_xy_m[1]
        cx, cy = self.table_centre_xy_m[0] - self.eye_xy_m[0], self.table_centre_xy_m[1] - self.eye_xy_m[1]
        return math.remainder(math.atan2(dy, dx) - math.atan2(cy, cx), 2 * math.pi), math.hypot(dx, dy)

    def offset(self, a: Sequence[float], b: Sequence[float]) -> tuple[float, float]:
        """How far ``a`` looks (to the left of, nearer than) ``b``, metres, from the person's eyes."""
        bearing_a, dist_a = self._polar(a)
        bearing_b, dist_b = self._polar(b)
        turn = math.remainder(bearing_a - bearing_b, 2 * math.pi)
        return turn * (dist_a + dist_b) / 2, dist_b - dist_a

    # -- judgements ---------------------------------------------------------------------------

    def direction(self, side: str, a: Sequence[float], b: Sequence[float]) -> Verdict:
        """Is ``a`` to the ``side`` (left, right, front, behind) of ``b``?"""
        left, nearer = self.offset(a, b)
        along, across = {"left": (left, nearer), "right": (-left, nearer),
                         "front": (nearer, left), "behind": (-nearer, left)}[side]
        length = math.hypot(along, across)
        angle = math.degrees(math.atan2(abs(across), along))  # 0: straight that way
        # clearance: how far a would have to move to leave the sure region it is in
        if along >= CLEAR_M and angle <= CLEAR_CONE_DEG:
            return Verdict(True, min(along - CLEAR_M, length * math.sin(math.radians(CLEAR_CONE_DEG - angle))))
        if along <= 0.0 or angle >= DOUBT_CONE_DEG:
            to_cone = length * math.sin(math.radians(min(angle - DOUBT_CONE_DEG, 90.0))) if along > 0 else 0.0
            return Verdict(False, max(-along if along <= 0 else 0.0, to_cone))
        return Verdict(None, 0.0)

    def close(self, a: Sequence[float], b: Sequence[float]) -> Verdict:
        d = math.dist(a[:2], b[:2])
        if d <= NEAR_M:
            return Verdict(True, NEAR_M - d)
        if d >= FAR_M:
            return Verdict(False, d - FAR_M)
        return Verdict(None, 0.0)

    def _beyond(self, side: str, a: Sequence[float], b: Sequence[float]) -> float:
        """How far ``a`` lies beyond ``b`` to ``side`` (left, right, near, far), metres, as the person sees it."""
        left, nearer = self.offset(a, b)
        return {"left": left, "right": -left, "near": nearer, "far": -nearer}[side]

    def table_side(self, side: str, xy: Sequence[float]) -> Verdict:
        """Is ``xy`` on the person's ``side`` (left, right) of the line from their eyes through the table's centre?"""
        s = self._beyond(side, xy, self.table_centre_xy_m)
        if s >= CLEAR_M:
            return Verdict(True, s - CLEAR_M)
        if s <= 0.0:
            return Verdict(False, -s)
        return Verdict(None, 0.0)

    def in_order(self, side: str, objects: Mapping[str, Sequence[float]]) -> list[str]:
        """Names of ``objects`` from the one furthest to ``side`` on (by bearing, or by distance)."""
        def key(name: str) -> float:
            bearing, distance = self._polar(objects[name])
            return {"left": -bearing, "right": bearing, "near": distance, "far": -distance}[side]
        return sorted(objects, key=key)

    def ranked(self, side: str, target: str, objects: Mapping[str, Sequence[float]], count: int) -> Verdict:
        """Is ``target`` among the ``count`` of ``objects`` furthest to ``side``?

        Sure when ``target`` is at least :data:`CLEAR_M` beyond (or short of) every object on the
        other side of the cut.
        """
        names = self.in_order(side, objects)
        inside = names.index(target) < count
        others = names[count:] if inside else names[:count]
        gaps = [self._beyond(side, objects[target], objects[o]) * (1 if inside else -1) for o in others]
        gap = min(gaps, default=math.inf)
        if gap >= CLEAR_M:
            return Verdict(inside, gap - CLEAR_M)
        return Verdict(None, 0.0)

    def ordinal(self, rank: int, target: str, objects: Mapping[str, Sequence[float]]) -> Verdict:
        """Is ``target`` the ``rank``-th of ``objects`` from the person's left?"""
        names = self.in_order("left", objects)
        position = names.index(target)
        neighbours = [names[i] for i in (position - 1, position + 1) if 0 <= i < len(names)]
        gap = min((abs(self._beyond("left", objects[target], objects[n])) for n in neighbours), default=math.inf)
        if gap < CLEAR_M:
            return Verdict(None, 0.0)
        return Verdict(position + 1 == rank, gap - CLEAR_M)

    def judge(self, meaning: Meaning, target: str, candidates: Mapping[str, Sequence[float]],
              landmarks: Mapping[str, Sequence[float]]) -> Verdict:
        """Is ``meaning`` true of the candidate ``target`` (``candidates``: name -> xy; ``landmarks``:
        category -> xy of the one object of that category)?"""
        xy = candidates[target]
        if meaning.kind in ("direction", "close"):
            by_word = {category.replace(" ", "_"): at for category, at in landmarks.items()}
            if meaning.landmark not in by_word:
                return Verdict(None, 0.0)
            lm = by_word[meaning.landmark]
            return self.direction(meaning.side, xy, lm) if meaning.kind == "direction" else self.close(xy, lm)
        if meaning.kind == "table_side":
            return self.table_side(meaning.side, xy)
        if meaning.kind == "extreme":
            return self.ranked(meaning.side, target, candidates, 1)
        if meaning.kind == "group":
            return self.ranked(meaning.side, target, candidates, meaning.count)
        if meaning.kind == "ordinal":
            return self.ordinal(meaning.rank, target, candidates)
        return Verdict(None, 0.0)
