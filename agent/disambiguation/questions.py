"""Questions: describe a candidate by the relation that singles it out, in words the person knows.

Why: "Is the banana to the left of the bowl?" is only a useful question if that relation holds
for this banana and for no other banana (otherwise "yes" leaves the robot as unsure as before).
For each candidate the generator ranks the descriptions that are unique among its look-alikes:

1. pair relations with a landmark of another, unambiguous category (``left_of bowl``), ranked by
   informativeness × how surely no other candidate has the same relation to that landmark;
2. the paper's backup by table position ("on your left side of the table", "closer to you");
3. an ordinal ("the second banana from your left").

A description is offered only when it is **robust**: it holds for its candidate and fails for
every other one even with each object :data:`~agent.disambiguation.relations.POSITION_ERROR_M`
off (the person's view is independent of where exactly they look, see
:mod:`agent.disambiguation.relations`). A person asked about a borderline relation answers at
random or not at all; a robust one they answer as the robot means it. Only a candidate left with
no robust description gets its ordinal anyway, scored last, so that every candidate can be asked
about; the policies ask about the others first, and elimination usually spares it.

It also words group questions for the ``split`` policy ("Is it one of the two bananas on your
left?"). Everything here is pure computation on numpy arrays: well under a millisecond for a few
objects, a few milliseconds for twenty (``bench/bench_dialogue.py``).
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from agent.disambiguation.channel import Question
from agent.disambiguation.relations import (
    GAZE_ERROR_DEG,
    MARGIN_M,
    PAIR_RELATIONS,
    POSITION_ERROR_M,
    SPAN_M,
    TABLE_RELATIONS,
    AnalyticInformativeness,
    AnalyticPresence,
    InformativenessModel,
    PresenceModel,
    Relation,
    SceneObject,
    Viewpoint,
    depth_order,
    lateral_order,
    position_shifts,
    shifted,
    table_relations,
    turned_about,
    view_boxes,
)

log = logging.getLogger(__name__)

_PAIR_PHRASES: dict[Relation, str] = {
    Relation.LEFT_OF: "to the left of the {lm}",
    Relation.RIGHT_OF: "to the right of the {lm}",
    Relation.IN_FRONT_OF: "in front of the {lm}",
    Relation.BEHIND: "behind the {lm}",
    Relation.CLOSE_TO: "close to the {lm}",
}
_TABLE_PHRASES: dict[Relation, tuple[str, str]] = {
    Relation.TABLE_LEFT: ("on your left side of the table", "on your left side of the table"),
    Relation.TABLE_RIGHT: ("on your right side of the table", "on your right side of the table"),
    # (two candidates, more than two)
    Relation.TABLE_NEAR: ("closer to you", "closest to you"),
    Relation.TABLE_FAR: ("farther from you", "farthest from you"),
    Relation.TABLE_LEFTMOST: ("more to your left", "furthest to your left"),
    Relation.TABLE_RIGHTMOST: ("more to your right", "furthest to your right"),
}
#: Descriptions asked as "Is the banana …?" (the others as "Is it the banana …?").
_IS_THE: frozenset[Relation] = frozenset((*PAIR_RELATIONS, Relation.TABLE_LEFT, Relation.TABLE_RIGHT))
#: Table-position descriptions rank below every clear pair relation (the paper's backup).
_TABLE_WEIGHT = 0.3
#: How far apart two candidates must be along the axis that orders them (metres), so that each
#: may be :data:`POSITION_ERROR_M` off and the order still holds.
ROBUST_GAP_M = MARGIN_M + 2 * POSITION_ERROR_M
#: The turns of a rival's offset (degrees) under which it must still fail a pair relation.
_TURNS_DEG = (-GAZE_ERROR_DEG, -GAZE_ERROR_DEG / 2, 0.0, GAZE_ERROR_DEG / 2, GAZE_ERROR_DEG)
#: An ordinal that is not robust is a last resort: it ranks below every robust description.
_FALLBACK_WEIGHT = 1e-4
_ORDINALS = ("first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth", "tenth")
_NUMBERS = ("zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten")


def plural(noun: str) -> str:
    """English plural of a category name ("banana" → "bananas", "glass" → "glasses")."""
    if noun.endswith(("s", "x", "z", "ch", "sh")):
        return noun + "es"
    if noun.endswith("y") and len(noun) > 1 and noun[-2] not in "aeiou":
        return noun[:-1] + "ies"
    return noun + "s"


def number_word(n: int) -> str:
    return _NUMBERS[n] if 0 <= n < len(_NUMBERS) else str(n)


def _spoken(category: str) -> str:
    return category.replace("_", " ")


@dataclass(frozen=True)
class Description:
    """One way to single out a candidate: ``phrase`` completes "the banana …"."""

    candidate: str  # registry name, e.g. "banana_2"
    relation: Relation  # one of PAIR_RELATIONS, TABLE_RELATIONS, or ORDINAL
    landmark: str  # landmark category ("bowl"), empty for table positions and ordinals
    phrase: str  # e.g. "to the left of the bowl"
    score: float  # informativeness × uniqueness, 0..1; higher is asked first
    #: True when it holds for the candidate and fails for the others with every position off by the
    #: error margin; False only for the last-resort ordinal of a candidate with nothing robust
    robust: bool = True

    def question_text(self, category: str) -> str:
        if self.relation in _IS_THE:
            return f"Is the {_spoken(category)} {self.phrase}?"
        return f"Is it the {_spoken(category)} {self.phrase}?"

    def confirmation_texts(self, category: str) -> tuple[str, ...]:
        """Different wordings of the same description, to confirm it without repeating a question."""
        c = _spoken(category)
        return (
            f"Just to be sure, do you mean the {c} {self.phrase}?",
            f"So it is the {c} {self.phrase}, right?",
            f"Let me check once more: the {c} {self.phrase}?",
        )


@dataclass(frozen=True)
class Group:
    """A set of candidates the ``split`` policy can ask about in one question."""

    members: tuple[str, ...]
    text: str
    relation: Relation
    landmark: str = ""


class QuestionGenerator:
    """Ranks unique descriptions of candidates and words questions; the models are swappable.

    ``table_centre_m`` is the table's centre in the base frame (for "your left side of the
    table"); by default the centroid of the objects in the question.
    """

    def __init__(
        self,
        presence: PresenceModel | None = None,
        informativeness: InformativenessModel | None = None,
        *,
        table_centre_m: Sequence[float] | None = None,
    ) -> None:
        self.presence_model: PresenceModel = presence or AnalyticPresence()
        self.informativeness_model: InformativenessModel = informativeness or AnalyticInformativeness()
        self.table_centre_m = None if table_centre_m is None else tuple(float(v) for v in table_centre_m[:2])

    # -- descriptions ------------------------------------------------------------------------

    @staticmethod
    def viewpoint(user_position_m: Sequence[float], objects: Sequence[SceneObject]) -> Viewpoint:
        """The person's view of ``objects``: from where they stand, looking at the objects' centroid."""
        xy = np.array([np.asarray(o.position_m, dtype=float).reshape(-1)[:2] for o in objects])
        return Viewpoint.facing(user_position_m, xy.mean(axis=0))

    def describe(
        self,
        candidates: Sequence[SceneObject],
        others: Sequence[SceneObject],
        user_position_m: Sequence[float],
    ) -> dict[str, list[Description]]:
        """Unique descriptions per candidate name, best first (never empty for distinct positions)."""
        category = candidates[0].category if candidates else ""
        landmarks = usable_landmarks(category, others)
        everything = list(candidates) + list(landmarks)
        boxes = view_boxes(everything, self.viewpoint(user_position_m, everything), self.table_centre_m)
        return self.describe_boxes(
            [c.name for c in candidates], boxes[: len(candidates)],
            [o.category for o in landmarks], boxes[len(candidates):],
        )

    def describe_boxes(
        self,
        candidate_names: Sequence[str],
        candidate_boxes: np.ndarray,
        landmark_categories: Sequence[str],
        landmark_boxes: np.ndarray,
    ) -> dict[str, list[Description]]:
        """:meth:`describe` for image-only input: view boxes (see :mod:`agent.disambiguation.relations`), one per object.

        The boxes are in the person's view, normalised (x to the person's right, y toward them,
        the table centre at 0.5); each landmark category must appear once.
        """
        cand_boxes = np.asarray(candidate_boxes, dtype=float).reshape(-1, 4)
        lm_boxes = np.asarray(landmark_boxes, dtype=float).reshape(-1, 4)
        if len(cand_boxes) != len(candidate_names) or len(lm_boxes) != len(landmark_categories):
            raise ValueError("one box per candidate and per landmark is needed")
        if len(set(landmark_categories)) != len(landmark_categories):
            raise ValueError("each landmark category must appear once")
        out: dict[str, list[Description]] = {name: [] for name in candidate_names}
        n, m = len(candidate_names), len(landmark_categories)
        if n == 0:
            return out
        if m:
            a = np.repeat(cand_boxes, m, axis=0)  # pair (i, j) at row i*m + j
            b = np.tile(lm_boxes, (n, 1))
            shifts = position_shifts()
            moved = np.vstack([shifted(a, sh) for sh in shifts])
            presence = np.asarray(self.presence_model.presence(moved, np.tile(b, (len(shifts), 1))), dtype=float)
            presence = presence.reshape(len(shifts), n, m, len(PAIR_RELATIONS))
            surely = presence.min(axis=0) > 0.5  # holds however the positions are off
            # A rival must be clearly outside the relation: people stretch a direction further than
            # its 45° sector, so it must fail with its offset turned up to GAZE_ERROR_DEG either way too.
            turned = np.vstack([shifted(turned_about(a, b, deg), sh) for deg in _TURNS_DEG for sh in shifts])
            stretched = np.asarray(self.presence_model.presence(turned, np.tile(b, (len(_TURNS_DEG) * len(shifts), 1))),
                                   dtype=float).reshape(len(_TURNS_DEG) * len(shifts), n, m, len(PAIR_RELATIONS))
            possibly = stretched.max(axis=0)  # > 0.5: may hold for some error of the positions or the direction
            rel_idx = np.tile(np.arange(len(PAIR_RELATIONS)), n * m)
            info = np.asarray(
                self.informativeness_model.informativeness(
                    np.repeat(a, len(PAIR_RELATIONS), axis=0), np.repeat(b, len(PAIR_RELATIONS), axis=0), rel_idx
                ),
                dtype=float,
            ).reshape(n, m, len(PAIR_RELATIONS))
            for i, cand in enumerate(candidate_names):
                rivals = np.delete(np.arange(n), i)
                unique = surely[i] & ~(possibly[rivals] > 0.5).any(axis=0)
                margin = np.prod(1.0 - possibly[rivals], axis=0) if rivals.size else np.ones((m, len(PAIR_RELATIONS)))
                for j, r in zip(*np.nonzero(unique)):
                    lm = _spoken(landmark_categories[j])
                    out[cand].append(
                        Description(cand, PAIR_RELATIONS[r], landmark_categories[j],
                                    _PAIR_PHRASES[PAIR_RELATIONS[r]].format(lm=lm),
                                    float(info[i, j, r] * margin[j, r]))
                    )
        surely_table = table_relations(cand_boxes, MARGIN_M + 2 * POSITION_ERROR_M)
        possibly_table = table_relations(cand_boxes, MARGIN_M - 2 * POSITION_ERROR_M)
        many = 1 if n > 2 else 0
        for i, cand in enumerate(candidate_names):
            rivals = np.delete(np.arange(n), i)
            for k, rel in enumerate(TABLE_RELATIONS):
                if surely_table[i, k] <= 0.5 or (rivals.size and np.any(possibly_table[rivals, k] > 0.5)):
                    continue
                margin = float(np.prod(1.0 - possibly_table[rivals, k])) if rivals.size else 1.0
                out[cand].append(
                    Description(cand, rel, "", _TABLE_PHRASES[rel][many],
                                _TABLE_WEIGHT * float(surely_table[i, k]) * margin)
                )
        order = lateral_order(cand_boxes)
        x = (cand_boxes[order, 0] + cand_boxes[order, 2]) / 2 * SPAN_M
        gaps = np.diff(x)
        for rank, i in enumerate(order):
            ordinal = _ORDINALS[rank] if rank < len(_ORDINALS) else f"number {rank + 1}"
            near = [gaps[k] for k in (rank - 1, rank) if 0 <= k < len(gaps)]
            robust = min(near, default=np.inf) >= ROBUST_GAP_M
            if robust or not out[candidate_names[i]]:
                weight = 0.01 if robust else _FALLBACK_WEIGHT
                out[candidate_names[i]].append(
                    Description(candidate_names[i], Relation.ORDINAL, "", f"{ordinal} from your left",
                                weight / (rank + 1), robust)
                )
        for name in out:
            out[name].sort(key=lambda d: -d.score)
        return out

    def question(self, description: Description, candidates: Sequence[SceneObject], *, text: str | None = None) -> Question:
        """The yes/no :class:`Question` asking whether the person means ``description``'s candidate."""
        category = candidates[0].category
        return Question(
            text=text or description.question_text(category),
            category=category,
            about=(description.candidate,),
            candidates=tuple(c.name for c in candidates),
            relation=description.relation,
            landmark=description.landmark,
        )

    def best_question(
        self,
        target: str,
        candidates: Sequence[SceneObject],
        others: Sequence[SceneObject],
        user_position_m: Sequence[float],
        asked: set[str] | frozenset[str] = frozenset(),
    ) -> Question | None:
        """The most informative question about ``target`` whose text was not asked yet (None when exhausted)."""
        for d in self.describe(candidates, others, user_position_m)[target]:
            text = d.question_text(candidates[0].category)
            if text not in asked:
                return self.question(d, candidates)
        return None

    # -- groups (split policy) -----------------------------------------------------------------

    def groups(
        self,
        live: Sequence[SceneObject],
        all_candidates: Sequence[SceneObject],
        others: Sequence[SceneObject],
        user_position_m: Sequence[float],
        context: str = "",
    ) -> list[Group]:
        """Questions about sets of ``live`` candidates: runs from the left, right, near and far side.

        ``context`` prefixes the text when ``live`` is not every candidate ("Of those three, …").
        Single-member groups use the best unique description within ``live``.
        """
        seen_objects = list(all_candidates) + usable_landmarks(all_candidates[0].category, others)
        view = self.viewpoint(user_position_m, seen_objects)
        centre = self.table_centre_m
        if centre is None:
            centre = tuple(np.mean([np.asarray(o.position_m, dtype=float)[:2] for o in seen_objects], axis=0))
        boxes = view_boxes(live, view, centre)
        x = (boxes[:, 0] + boxes[:, 2]) / 2 * SPAN_M
        y = (boxes[:, 1] + boxes[:, 3]) / 2 * SPAN_M
        n = len(live)
        cat = _spoken(live[0].category)
        cats = plural(cat)
        out: list[Group] = []
        seen: set[tuple[str, ...]] = set()
        lat, dep = lateral_order(boxes), depth_order(boxes)
        for order, along, (side_a, side_b), rel in (
            (lat, x, ("on your left", "on your right"), Relation.GROUP_LATERAL),
            (dep, -y, ("closest to you", "farthest from you"), Relation.GROUP_DEPTH),
        ):
            for k in range(1, n):
                if abs(float(along[order[k]] - along[order[k - 1]])) < ROBUST_GAP_M:
                    continue  # a cut between two candidates too close to tell apart on that axis
                for members, side in ((order[:k], side_a), (order[k:], side_b)):
                    key = tuple(sorted(live[i].name for i in members))
                    if key in seen or len(members) == 1:
                        continue
                    seen.add(key)
                    count = number_word(len(members))
                    text = f"{context}is it one of the {count} {cats} {side}?"
                    out.append(Group(key, text[0].upper() + text[1:], rel))
        descriptions = self.describe(all_candidates, others, user_position_m)
        for obj in live:  # single members: described among *all* candidates, as the person sees them
            descs = descriptions[obj.name]
            texts = [(d.question_text(obj.category), d) for d in descs]
            texts += [(t, descs[0]) for t in descs[0].confirmation_texts(obj.category)]
            for text, d in texts:
                out.append(Group((obj.name,), text, d.relation, d.landmark))
        return out


def usable_landmarks(category: str, others: Sequence[SceneObject]) -> list[SceneObject]:
    """Objects of other categories that "the <category>" names unambiguously."""
    counts: dict[str, int] = {}
    for o in others:
        counts[o.category] = counts.get(o.category, 0) + 1
    return [o for o in others if o.category != category and counts[o.category] == 1]
