"""What an answer says about the candidates: the ones it leaves possible, or why it says nothing.

Why one place: the dialogue manager updates its belief from it, and the answer corpus
(:mod:`agent.disambiguation.answer_corpus`) scores the understanding through it, so what is
measured is what the robot does with an answer.

- a yes leaves the candidates the question was about; a no (or "the other one") the rest;
- a pick leaves the one it names among the live candidates, as the person sees them; a negated
  pick ("not the left one") every candidate but that one;
- the parts of one answer intersect: "no, the right one" about the left one leaves the right one,
  "yes, the right one" about the left one leaves none: the answer contradicts itself, and the robot
  asks again (:attr:`Outcome.ASK_AGAIN`) rather than act on either half;
- a pick that names no one candidate here (the middle one of four, two candidates side by side
  within :data:`PICK_MARGIN_M`, a landmark that is not on the table, a name the robot never said)
  is no evidence for any: ask again.
"""

from __future__ import annotations

import enum
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from agent.disambiguation.channel import Question
from agent.disambiguation.intents import Choice, Understanding
from agent.disambiguation.questions import QuestionGenerator, usable_landmarks
from agent.disambiguation.relations import SceneObject

__all__ = ["PICK_MARGIN_M", "Evidence", "Outcome", "weigh"]

#: A pick singles out a candidate only when it is this much further to the side (or nearer, or
#: closer to the landmark) than the next one: about the error of a person's glance and of the
#: detector's positions, so "the left one" of two side by side is no pick at all.
PICK_MARGIN_M = 0.03


class Outcome(enum.Enum):
    """What the dialogue does with an answer."""

    POSSIBLE = "possible"  #: update the belief: the meant one is among ``Evidence.possible``
    UNSURE = "unsure"  #: no information ("I don't know", words that answer nothing)
    REPEAT = "repeat"  #: the person asks to hear the question again
    ASK_AGAIN = "ask_again"  #: contradicts itself or names no one candidate: never act on it
    NONE = "none"  #: silence


@dataclass(frozen=True)
class Evidence:
    """One answer's outcome; ``possible`` holds candidate names when the outcome is POSSIBLE."""

    outcome: Outcome
    possible: frozenset[str] = frozenset()
    reason: str = ""


def weigh(
    understood: Understanding,
    question: Question,
    candidates: Sequence[SceneObject],
    user_position_m: Sequence[float],
    *,
    live: Sequence[SceneObject] | None = None,
    others: Sequence[SceneObject] = (),
) -> Evidence:
    """The evidence of ``understood`` as an answer to ``question``.

    ``candidates`` are every candidate of the round; ``live`` those still in play (default: all),
    among which a pick is resolved; ``others`` the objects a landmark pick may name.
    """
    if understood.intent == "none":
        return Evidence(Outcome.NONE, reason="nothing was heard")
    if understood.intent == "repeat":
        return Evidence(Outcome.REPEAT, reason="asked to hear the question again")
    if understood.conflict:
        return Evidence(Outcome.ASK_AGAIN, reason="the answer says yes and no")
    if understood.unread:
        return Evidence(Outcome.ASK_AGAIN, reason=f"words it does not understand ({' '.join(understood.unread)})")
    if not understood.is_answer:
        return Evidence(Outcome.UNSURE, reason="no yes, no or pick in the answer")
    names = frozenset(c.name for c in candidates)
    possible = set(names)
    if understood.polarity is not None:
        about = set(question.about) & names
        possible &= about if understood.polarity else names - about
    in_play = list(live) if live is not None else list(candidates)
    for pick in understood.picks:
        if pick.echo:  # the question's own description, said back: its candidates
            about = set(question.about) & names
            possible &= (names - about) if pick.negated else about
            continue
        picked = _resolve(pick, in_play, question, user_position_m, others)
        if picked is None:
            return Evidence(Outcome.ASK_AGAIN, reason="the pick names no one candidate here")
        possible &= (names - picked) if pick.negated else picked
    if not possible:
        return Evidence(Outcome.ASK_AGAIN, reason="the parts of the answer exclude each other")
    return Evidence(Outcome.POSSIBLE, frozenset(possible))


def _resolve(pick: Choice, live: Sequence[SceneObject], question: Question, user_position_m: Sequence[float],
             others: Sequence[SceneObject]) -> frozenset[str] | None:
    """The live candidates ``pick`` names (one, or for a pair relation those it holds for), or None
    when it names none clearly."""
    if pick.vague or not live:
        return None
    if pick.name is not None:
        return frozenset((pick.name,)) if any(c.name == pick.name for c in live) else None
    if len(live) == 1 and not pick.relation:
        return frozenset((live[0].name,))
    one = _resolve_one(pick, live, question, user_position_m, others)
    if isinstance(one, frozenset) or one is None:
        return one
    return frozenset((one,))


def _resolve_one(pick: Choice, live: Sequence[SceneObject], question: Question, user_position_m: Sequence[float],
                 others: Sequence[SceneObject]) -> str | frozenset[str] | None:
    xy = np.array([np.asarray(c.position_m, dtype=float).reshape(-1)[:2] for c in live])
    # the person's view, as the questions were worded in it (looking at the objects, not the robot)
    person = QuestionGenerator.viewpoint(user_position_m, [*live, *usable_landmarks(question.category, others)])
    view = person.to_view(xy)  # (to the person's right, toward the person), metres
    if pick.landmark:
        marks = [o for o in usable_landmarks(question.category, others) if o.category == pick.landmark]
        if not marks:
            return None
        lm_xy = np.asarray(marks[0].position_m, dtype=float).reshape(-1)[:2]
        if not pick.relation:
            return _clear_extreme(live, -np.hypot(*(xy - lm_xy).T))
        lm = person.to_view(lm_xy[None, :])[0]
        side = {"left_of": lm[0] - view[:, 0], "right_of": view[:, 0] - lm[0],
                "in_front_of": view[:, 1] - lm[1], "behind": lm[1] - view[:, 1]}.get(pick.relation)
        if side is None or np.any(np.abs(side) < PICK_MARGIN_M):
            return None  # a candidate too close to the line to say on which side of the landmark it is
        held = frozenset(c.name for c, d in zip(live, side) if d > 0)
        return held or None
    names = [c.name for c in live]
    order = [names[i] for i in np.argsort(view[:, 0], kind="stable")]  # left to right
    if pick.neighbour:  # "the one next to it": beside the one asked about (on the side said, or its only one)
        if len(question.about) != 1 or question.about[0] not in names:
            return None
        i = order.index(question.about[0])
        steps = {"left": (-1,), "right": (1,)}.get(pick.side or "", (-1, 1))
        beside = [order[i + d] for d in steps if 0 <= i + d < len(order)]
        return beside[0] if len(beside) == 1 else None
    if pick.group:
        return _group(pick, order, view[np.argsort(view[:, 0], kind="stable"), 0], question)
    if pick.middle:
        if len(live) % 2 == 0:
            return None
        return _clear_rank(live, view[:, 0], len(live) // 2)
    if pick.side:
        k = pick.rank - 1
        if k >= len(live):
            return None
        return _clear_rank(live, view[:, 0], k if pick.side == "left" else len(live) - 1 - k)
    if pick.distance:
        return _clear_extreme(live, view[:, 1] if pick.distance == "near" else -view[:, 1])
    return None


def _group(pick: Choice, order: list[str], along_m: np.ndarray, question: Question) -> frozenset[str] | None:
    """"The two on the right": that many from the side; "the right ones": the question's group when it
    lies at that side, the rest when the rest does (a group question splits the row in two)."""
    n = len(order)
    if pick.rank > 0:
        k = pick.rank
        if k >= n:
            return None
        cut = n - k if pick.side == "right" else k  # the group is order[cut:] or order[:cut]
        if abs(along_m[cut] - along_m[cut - 1]) < PICK_MARGIN_M:
            return None
        return frozenset(order[cut:] if pick.side == "right" else order[:cut])
    about = [i for i, name in enumerate(order) if name in question.about]
    if not about or len(about) == n or about != list(range(about[0], about[-1] + 1)):
        return None
    at_left, at_right = about[0] == 0, about[-1] == n - 1
    rest = frozenset(order) - frozenset(question.about)
    if at_left == at_right:
        return None
    if (pick.side == "left") == at_left:
        return frozenset(question.about)
    return rest


def _clear_rank(live: Sequence[SceneObject], along_m: np.ndarray, rank: int) -> str | None:
    """The candidate at ``rank`` in ascending ``along_m``, if its neighbours are at least the margin away."""
    order = np.argsort(along_m, kind="stable")
    value = along_m[order[rank]]
    neighbours = [along_m[order[j]] for j in (rank - 1, rank + 1) if 0 <= j < len(order)]
    if any(abs(value - v) < PICK_MARGIN_M for v in neighbours):
        return None
    return live[int(order[rank])].name


def _clear_extreme(live: Sequence[SceneObject], score: np.ndarray) -> str | None:
    """The candidate with the highest ``score`` (metres), if it leads the next by the margin."""
    return _clear_rank(live, score, len(live) - 1)
