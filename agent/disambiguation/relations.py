"""Spatial relations from the person's viewpoint, and the analytic relation models.

Why the person's viewpoint: "the banana to the left of the bowl" is what the *person* sees, from
where they stand, looking at the workspace (the table's centre, or the objects), not at the robot
(docs/design.md, "The person"). Their view is measured from their eyes: "more to the left" is a
difference of **bearings** from the person, "nearer" a difference of **distances** from them
(:meth:`Viewpoint.to_view`). Turning the head changes no bearing difference, so a relation so
computed does not depend on where exactly the person looks: the gaze may be :data:`GAZE_ERROR_DEG`
off and every relation stays what it was. Positions may be off too (the detector's estimate, the
person's own eye): :data:`POSITION_ERROR_M` per object, which the question generator adds to every
margin (:func:`position_shifts`).

Everything is computed on **view boxes**: axis-aligned boxes ``(x_min, y_min, x_max, y_max)`` in a
normalised image as the person would see the table from above-behind: ``x`` grows to the person's
right, ``y`` grows toward the person (image "down" is near), the table centre sits at (0.5, 0.5)
and one unit is :data:`SPAN_M` metres. 3-D positions become view boxes with
:func:`view_boxes`; image-only input (a detector's boxes in a picture taken from the person's
side) is used as it is, normalised by the image size. One representation means one analytic
model, and the torch networks of :mod:`agent.disambiguation.models` take the same input (the paper's box pair).

Relations between a target ``a`` and a landmark ``b`` (:data:`PAIR_RELATIONS`)::

    left_of, right_of, in_front_of (closer to the person), behind   one per 90° sector, exclusive
    close_to                                                         centre distance < CLOSE_M

and, when no pair relation singles a candidate out, the paper's backup by table position
(:data:`TABLE_RELATIONS`): "on your left side of the table", "closer to you", …

Models (swappable, see :class:`PresenceModel` and :class:`InformativenessModel`):
*presence* — the probability that relation r holds between a and b; *informativeness* — how
clearly "a r b" describes a (a clear, nearby relation is better than a borderline one). Whether a
description singles a out among its look-alikes is decided by :mod:`agent.disambiguation.questions` from
presence over every candidate.
"""

from __future__ import annotations

from core.errors import BadInputError
from collections.abc import Sequence
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Protocol

import numpy as np

#: Metres per view-box unit.
SPAN_M = 1.0
#: Default footprint of an object when only its position is known (metres).
DEFAULT_SIZE_M = 0.08
#: A direction holds only beyond this offset (metres), so "left of" is not a coin flip.
MARGIN_M = 0.02
#: Softness of the analytic scores (metres): the width of the sigmoid around a threshold.
SOFTNESS_M = 0.008
#: "close to" holds when the centres are nearer than this (metres).
CLOSE_M = 0.15
#: How far the person's gaze may be from the workspace centre the robot assumes (degrees); the
#: bearing geometry of :meth:`Viewpoint.to_view` is independent of it (tests/agent/disambiguation),
#: but a person may take their gaze for "ahead": a candidate the question is not about must be
#: outside a relation even with its offset turned this much (:mod:`agent.disambiguation.questions`).
GAZE_ERROR_DEG = 30.0
#: How far each object's position may be off, as the robot knows it or the person judges it
#: (metres): a relation between two objects must survive twice this.
POSITION_ERROR_M = 0.03



class Relation(StrEnum):
    """How a question describes a candidate (``Question.relation``, ``Description.relation``).

    A ``str`` enum: each compares equal to its name as a plain string (``"left_of"``).
    """

    # a target relative to a landmark of another category (PAIR_RELATIONS)
    LEFT_OF = "left_of"
    RIGHT_OF = "right_of"
    IN_FRONT_OF = "in_front_of"
    BEHIND = "behind"
    CLOSE_TO = "close_to"
    # a candidate's place on the table among the others of its category (TABLE_RELATIONS)
    TABLE_LEFT = "table_left"
    TABLE_RIGHT = "table_right"
    TABLE_NEAR = "table_near"
    TABLE_FAR = "table_far"
    TABLE_LEFTMOST = "table_leftmost"
    TABLE_RIGHTMOST = "table_rightmost"
    # the last resort, "the second banana from your left", which always exists
    ORDINAL = "ordinal"
    # the split policy's questions about a run of candidates from one side
    GROUP_LATERAL = "group_lateral"
    GROUP_DEPTH = "group_depth"


#: The pair relations, in the order of the presence scores' columns (and the networks' outputs).
PAIR_RELATIONS: tuple[Relation, ...] = (
    Relation.LEFT_OF, Relation.RIGHT_OF, Relation.IN_FRONT_OF, Relation.BEHIND, Relation.CLOSE_TO,
)
#: The presence network's class for "none of the four directions".
NO_DIRECTION = "none"
#: The presence network's softmax classes: the four exclusive directions or none of them.
DIRECTION_CLASSES: tuple[str, ...] = (*PAIR_RELATIONS[:4], NO_DIRECTION)
#: The table relations, in the order of :func:`table_relations`' columns.
TABLE_RELATIONS: tuple[Relation, ...] = (
    Relation.TABLE_LEFT, Relation.TABLE_RIGHT, Relation.TABLE_NEAR, Relation.TABLE_FAR,
    Relation.TABLE_LEFTMOST, Relation.TABLE_RIGHTMOST,
)


class RelationError(BadInputError, ValueError):
    """Positions or boxes that cannot be related (wrong shape, person standing on the robot)."""


@dataclass(frozen=True)
class SceneObject:
    """An object as the dialogue sees it: registry name (e.g. ``banana_1``), category, base-frame position.

    ``instance_id`` is the tracker's identity of the object, when it comes from a frame registry:
    the dialogue's belief is about that object, whatever it is called (see
    :class:`agent.disambiguation.dialogue.DialogueManager`).
    """

    name: str
    category: str
    position_m: np.ndarray = field(compare=False)
    size_m: float = DEFAULT_SIZE_M  # footprint side, metres
    instance_id: int | None = None


@dataclass(frozen=True)
class Viewpoint:
    """Where the person stands and what they look at; maps base-frame xy to (right_m, toward_m) of the person.

    ``facing_xy`` is the unit vector from the person to the workspace centre, ``range_m`` its
    distance: bearings are turned into metres at that range.
    """

    user_xy_m: tuple[float, float]
    facing_xy: tuple[float, float]  # unit vector of the person's gaze in the base frame
    range_m: float = 1.0

    @classmethod
    def facing(cls, user_position_m: Sequence[float], looking_at_m: Sequence[float]) -> Viewpoint:
        """The person at ``user_position_m`` looking at ``looking_at_m`` (the workspace: table centre or objects)."""
        try:
            user = np.asarray(user_position_m, dtype=float).reshape(-1)[:2]
            target = np.asarray(looking_at_m, dtype=float).reshape(-1)[:2]
        except (TypeError, ValueError) as exc:
            raise RelationError(f"user position must be numbers [x, y], got {user_position_m!r}") from exc
        if user.shape != (2,) or not np.all(np.isfinite(user)):
            raise RelationError(f"user position must be [x, y] in metres, got {user_position_m!r}")
        if target.shape != (2,) or not np.all(np.isfinite(target)):
            raise RelationError(f"the point looked at must be [x, y] in metres, got {looking_at_m!r}")
        gaze = target - user
        norm = float(np.hypot(*gaze))
        if norm < 1e-6:
            raise RelationError(f"the person at {user.tolist()} stands where they look: no left or right")
        return cls((float(user[0]), float(user[1])), (float(gaze[0] / norm), float(gaze[1] / norm)), norm)

    def to_view(self, xy_m: np.ndarray) -> np.ndarray:
        """Base-frame xy (n, 2) → (n, 2) of (to the person's right, toward the person) in metres.

        Right: the bearing from the person's eyes, clockwise from the gaze, times ``range_m``;
        toward: how much nearer to the person than the point looked at. Rotating the gaze shifts
        every object's ``right`` alike, so no relation between objects changes.
        """
        xy = np.asarray(xy_m, dtype=float).reshape(-1, 2)
        rel = xy - np.asarray(self.user_xy_m)
        fx, fy = self.facing_xy
        ahead = rel[:, 0] * fx + rel[:, 1] * fy
        leftward = rel[:, 1] * fx - rel[:, 0] * fy
        bearing_right = -np.arctan2(leftward, ahead)
        return np.stack([bearing_right * self.range_m, self.range_m - np.hypot(rel[:, 0], rel[:, 1])], axis=1)

    def turned(self, by_deg: float) -> Viewpoint:
        """The same person looking ``by_deg`` further to their left (for the gaze-error check)."""
        a = np.radians(by_deg)
        fx, fy = self.facing_xy
        return Viewpoint(self.user_xy_m, (float(fx * np.cos(a) - fy * np.sin(a)), float(fx * np.sin(a) + fy * np.cos(a))),
                         self.range_m)


def position_shifts(error_m: float = POSITION_ERROR_M) -> np.ndarray:
    """Relative shifts (9, 2) of one object against another, view metres: none, and ``2 * error_m`` in 8 directions.

    Each of two objects may be ``error_m`` off, so their offset may be off by twice that; a
    relation is robust when it holds (or fails) under every shift.
    """
    angles = np.radians(np.arange(8) * 45.0)
    ring = 2.0 * error_m * np.stack([np.cos(angles), np.sin(angles)], axis=1)
    return np.vstack([np.zeros((1, 2)), ring])


def turned_about(boxes_a: np.ndarray, boxes_b: np.ndarray, by_deg: float) -> np.ndarray:
    """``boxes_a`` (n, 4) with their centres turned ``by_deg`` about the centres of ``boxes_b`` (n, 4)."""
    a, b = np.asarray(boxes_a, dtype=float), np.asarray(boxes_b, dtype=float)
    ca = np.stack([(a[:, 0] + a[:, 2]) / 2, (a[:, 1] + a[:, 3]) / 2], axis=1)
    cb = np.stack([(b[:, 0] + b[:, 2]) / 2, (b[:, 1] + b[:, 3]) / 2], axis=1)
    t = np.radians(by_deg)
    d = ca - cb
    new = cb + np.stack([d[:, 0] * np.cos(t) - d[:, 1] * np.sin(t), d[:, 0] * np.sin(t) + d[:, 1] * np.cos(t)], axis=1)
    move = new - ca
    out: np.ndarray = a + np.hstack([move, move])
    return out


def shifted(boxes: np.ndarray, shift_m: np.ndarray) -> np.ndarray:
    """``boxes`` (n, 4) moved by ``shift_m`` (2,) view metres."""
    d = np.asarray(shift_m, dtype=float) / SPAN_M
    moved: np.ndarray = np.asarray(boxes, dtype=float) + np.array([d[0], d[1], d[0], d[1]])
    return moved


def view_boxes(
    objects: Sequence[SceneObject], view: Viewpoint, table_centre_m: Sequence[float] | None = None
) -> np.ndarray:
    """View boxes (n, 4) of ``objects``; the table centre (default: the objects' centroid) maps to 0.5."""
    if not objects:
        return np.zeros((0, 4))
    xy = np.array([np.asarray(o.position_m, dtype=float).reshape(-1)[:2] for o in objects])
    if not np.all(np.isfinite(xy)):
        raise RelationError("object positions must be finite numbers")
    centre = xy.mean(axis=0) if table_centre_m is None else np.asarray(table_centre_m, dtype=float)[:2]
    v = (view.to_view(xy) - view.to_view(centre[None, :])) / SPAN_M + 0.5
    half = np.array([o.size_m for o in objects]) / (2 * SPAN_M)
    return np.stack([v[:, 0] - half, v[:, 1] - half, v[:, 0] + half, v[:, 1] + half], axis=1)


def _check_boxes(boxes: np.ndarray, what: str) -> np.ndarray:
    b = np.asarray(boxes, dtype=float)
    if b.ndim == 1:
        b = b[None, :]
    if b.ndim != 2 or b.shape[1] != 4 or not np.all(np.isfinite(b)):
        raise RelationError(f"{what} must be boxes (n, 4) of x_min, y_min, x_max, y_max; got shape {b.shape}")
    if np.any(b[:, 2] < b[:, 0]) or np.any(b[:, 3] < b[:, 1]):
        raise RelationError(f"{what}: a box has x_max < x_min or y_max < y_min")
    return b


def _sigmoid(x: np.ndarray) -> np.ndarray:
    result: np.ndarray = 0.5 * (1.0 + np.tanh(0.5 * x))
    return result


def _offsets(boxes_a: np.ndarray, boxes_b: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(a more to the person's left than b, a nearer the person than b, centre distance), in metres."""
    a = _check_boxes(boxes_a, "boxes_a")
    b = _check_boxes(boxes_b, "boxes_b")
    if a.shape != b.shape:
        raise RelationError(f"box pairs differ in number: {a.shape[0]} and {b.shape[0]}")
    ca = np.stack([(a[:, 0] + a[:, 2]) / 2, (a[:, 1] + a[:, 3]) / 2], axis=1) * SPAN_M
    cb = np.stack([(b[:, 0] + b[:, 2]) / 2, (b[:, 1] + b[:, 3]) / 2], axis=1) * SPAN_M
    left = cb[:, 0] - ca[:, 0]
    near = ca[:, 1] - cb[:, 1]
    return left, near, np.hypot(left, near)


def analytic_presence(boxes_a: np.ndarray, boxes_b: np.ndarray) -> np.ndarray:
    """Soft truth (n, 5) of each of :data:`PAIR_RELATIONS` for a relative to b; > 0.5 means it holds."""
    left, near, dist = _offsets(boxes_a, boxes_b)
    s = SOFTNESS_M
    lateral_wins = _sigmoid((np.abs(left) - np.abs(near)) / s)
    depth_wins = 1.0 - lateral_wins
    out = np.stack(
        [
            _sigmoid((left - MARGIN_M) / s) * lateral_wins,
            _sigmoid((-left - MARGIN_M) / s) * lateral_wins,
            _sigmoid((near - MARGIN_M) / s) * depth_wins,
            _sigmoid((-near - MARGIN_M) / s) * depth_wins,
            _sigmoid((CLOSE_M - dist) / s),
        ],
        axis=1,
    )
    return out


def direction_class(presence: np.ndarray) -> np.ndarray:
    """Index into :data:`DIRECTION_CLASSES` (n,) from presence scores (n, 5): the direction that holds, or none."""
    p = np.asarray(presence)[:, :4]
    best = p.argmax(axis=1)
    return np.where(p[np.arange(len(p)), best] > 0.5, best, 4)


def analytic_informativeness(boxes_a: np.ndarray, boxes_b: np.ndarray, relation_idx: np.ndarray) -> np.ndarray:
    """How clearly "a r b" describes a (n,) in 0..1: the relation holds, unmistakably, near the landmark.

    A direction is clearest along its axis (45° off is borderline) and with the landmark close by;
    "close to" is clearest when the two nearly touch. Values above 0.5 are good descriptions.
    """
    left, near, dist = _offsets(boxes_a, boxes_b)
    r = np.asarray(relation_idx, dtype=int).reshape(-1)
    if r.shape[0] != left.shape[0] or np.any((r < 0) | (r >= len(PAIR_RELATIONS))):
        raise RelationError(f"relation indices must be 0..{len(PAIR_RELATIONS) - 1}, one per pair")
    presence = analytic_presence(boxes_a, boxes_b)[np.arange(len(r)), r]
    safe = np.maximum(dist, 1e-9)
    along = np.where(r < 2, np.abs(left), np.abs(near))
    across = np.where(r < 2, np.abs(near), np.abs(left))
    clarity = np.clip((along - across) / safe, 0.0, 1.0)
    proximity = np.exp(-dist / 0.35)
    directional = presence * (0.35 + 0.65 * clarity) * (0.55 + 0.45 * proximity)
    touching = presence * (0.45 + 0.55 * np.clip(1.0 - dist / CLOSE_M, 0.0, 1.0))
    scores: np.ndarray = np.where(r == 4, touching, directional)
    return scores


class PresenceModel(Protocol):
    """Is relation r true between a and b? Probabilities (n, 5) over :data:`PAIR_RELATIONS`."""

    def presence(self, boxes_a: np.ndarray, boxes_b: np.ndarray) -> np.ndarray: ...


class InformativenessModel(Protocol):
    """How well does "a r b" single a out? Scores (n,) in 0..1; ``relation_idx`` indexes :data:`PAIR_RELATIONS`."""

    def informativeness(self, boxes_a: np.ndarray, boxes_b: np.ndarray, relation_idx: np.ndarray) -> np.ndarray: ...


class AnalyticPresence:
    """The default presence model: geometry with soft thresholds (:func:`analytic_presence`)."""

    def presence(self, boxes_a: np.ndarray, boxes_b: np.ndarray) -> np.ndarray:
        return analytic_presence(boxes_a, boxes_b)


class AnalyticInformativeness:
    """The default informativeness model (:func:`analytic_informativeness`)."""

    def informativeness(self, boxes_a: np.ndarray, boxes_b: np.ndarray, relation_idx: np.ndarray) -> np.ndarray:
        return analytic_informativeness(boxes_a, boxes_b, relation_idx)


def table_relations(candidate_boxes: np.ndarray, margin_m: float = MARGIN_M) -> np.ndarray:
    """Soft truth (n, 6) of :data:`TABLE_RELATIONS` for each candidate among the others of its category.

    ``table_left``/``right``: on that half of the table (the table centre is x = 0.5).
    ``table_near``/``far``: nearer to / farther from the person than every other candidate.
    ``table_leftmost``/``rightmost``: further to that side than every other candidate.
    Each by at least ``margin_m`` (negative: by less than that the other way, for "surely not").
    """
    b = _check_boxes(candidate_boxes, "candidate_boxes")
    n = b.shape[0]
    cx = (b[:, 0] + b[:, 2]) / 2 * SPAN_M
    cy = (b[:, 1] + b[:, 3]) / 2 * SPAN_M
    s, m = SOFTNESS_M, margin_m
    half = 0.5 * SPAN_M
    out = np.zeros((n, len(TABLE_RELATIONS)))
    out[:, 0] = _sigmoid((half - cx - m) / s)
    out[:, 1] = _sigmoid((cx - half - m) / s)
    for i in range(n):
        others = np.delete(np.arange(n), i)
        if others.size == 0:
            out[i, 2:] = 1.0
            continue
        out[i, 2] = np.prod(_sigmoid((cy[i] - cy[others] - m) / s))
        out[i, 3] = np.prod(_sigmoid((cy[others] - cy[i] - m) / s))
        out[i, 4] = np.prod(_sigmoid((cx[others] - cx[i] - m) / s))
        out[i, 5] = np.prod(_sigmoid((cx[i] - cx[others] - m) / s))
    return out


def lateral_order(candidate_boxes: np.ndarray) -> np.ndarray:
    """Candidate indices from the person's left to their right."""
    b = _check_boxes(candidate_boxes, "candidate_boxes")
    return np.argsort((b[:, 0] + b[:, 2]) / 2, kind="stable")


def depth_order(candidate_boxes: np.ndarray) -> np.ndarray:
    """Candidate indices from nearest the person to farthest."""
    b = _check_boxes(candidate_boxes, "candidate_boxes")
    return np.argsort(-(b[:, 1] + b[:, 3]) / 2, kind="stable")
