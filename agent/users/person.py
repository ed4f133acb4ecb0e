"""A simulated person who does not share the robot's models: their own view, their own words.

Why: the bench's plain simulated user (:mod:`agent.users.simulated`) answers from the question's
``about`` field, so it agrees with the robot by construction. This person

* reads the question's words and judges them from where they stand, with their own geometry
  (:mod:`agent.users.person_view`, written apart from the robot's relations);
* is not sure where the scene is near a description's boundary — says so ("I'm not sure") or
  guesses, and errs more often the nearer it is (:data:`HESITATE_WITHIN_M`);
* words every answer from a corpus of people's answers (:mod:`agent.users.answer_corpus`),
  negations and side picks included ("not the left one", "no, the right one").

It knows the table as it is (:class:`TableTruth`, from the simulator's ground truth) and whom it
means (``is_intended``). A question it cannot read, or one about "the ones still possible" (it
does not keep the robot's books), it answers from whom it means, as the plain user would.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from typing import Protocol

import numpy as np

from agent.disambiguation.channel import ChannelClosedError, Heard, Question
from agent.users.answer_corpus import AnswerPhrasing, CorpusError
from agent.users.person_view import PersonView, Verdict, read_question

log = logging.getLogger(__name__)

#: Within this of a description's boundary (metres) the person hesitates and errs now and then.
HESITATE_WITHIN_M = 0.015
#: Near the boundary: the chance of "I'm not sure", and the chance of a wrong answer at the boundary
#: itself (falling to none at :data:`HESITATE_WITHIN_M`).
NEAR_UNSURE_P = 0.15
NEAR_WRONG_P = 0.10
#: Where the person cannot tell at all: the chance they say so (else they guess, right half the time).
DOUBT_UNSURE_P = 0.7


class TableTruth(Protocol):
    """What the person sees on the table (base frame, metres)."""

    user_xy_m: tuple[float, float]
    table_centre_xy_m: tuple[float, float]

    def locate(self, name: str) -> tuple[float, float] | None:
        """Where the object the robot calls ``name`` is (None: not on the table any more)."""

    def landmarks(self) -> dict[str, tuple[float, float]]:
        """Category -> where, for each category with exactly one object on the table."""


class SimulatedPerson:
    """A :class:`~agent.disambiguation.channel.UserChannel` with the person's own view and words."""

    def __init__(self, is_intended: Callable[[str], bool], table: TableTruth, phrasing: AnswerPhrasing,
                 rng: np.random.Generator, *, noise_p: float = 0.0) -> None:
        if not 0.0 <= noise_p <= 1.0:
            raise ValueError(f"noise_p must be a probability in [0, 1], got {noise_p}")
        self.is_intended = is_intended
        self.table = table
        self.phrasing = phrasing
        self.rng = rng
        self.noise_p = noise_p
        self.asked: list[Question] = []
        self.said: list[str] = []
        self.closed = False
        self.wrong = 0  # answers the person got wrong (for benchmarks)
        self.unsure = 0

    async def say(self, text: str) -> None:
        if self.closed:
            raise ChannelClosedError("the simulated person left")
        self.said.append(text)

    async def close(self) -> None:
        self.closed = True

    async def ask(self, question: Question, listen_timeout_s: float) -> Heard:
        if self.closed:
            raise ChannelClosedError("the simulated person left")
        self.asked.append(question)
        meant = [n for n in question.candidates if self.is_intended(n)]
        where = {n: xy for n in question.candidates if (xy := self.table.locate(n)) is not None}
        view = PersonView(self.table.user_xy_m, self.table.table_centre_xy_m)
        order = view.in_order("left", where) if where else list(question.candidates)
        verdict = self._verdict(question, meant, where, view)
        answer = self._decide(verdict)
        if answer is None:
            self.unsure += 1
            return Heard(self._words(question, order, None))
        truth = verdict.holds if verdict.holds is not None else bool(set(meant) & set(question.about))
        if answer != truth:
            self.wrong += 1
        # what the answer leaves possible, in positions from the person's left
        about = frozenset(order.index(n) for n in question.about if n in order)
        everyone = frozenset(range(len(order)))
        if answer:
            shape = about
        elif answer == truth and len(meant) == 1 and meant[0] in order and self.rng.random() < 0.5:
            shape = frozenset({order.index(meant[0])})  # "no, the right one"
        else:
            shape = everyone - about
        return Heard(self._words(question, order, shape, fallback=everyone - about if not answer else about))

    # -- what the person thinks -------------------------------------------------------------------

    def _verdict(self, question: Question, meant: list[str], where: dict[str, tuple[float, float]],
                 view: PersonView) -> Verdict:
        """Is the question true of the one the person means, as they see it?"""
        meaning = read_question(question.text)
        readable = (meaning is not None and "still possible" not in question.text.lower()
                    and len(meant) == 1 and meant[0] in where and len(where) == len(question.candidates))
        if not readable or meaning is None:
            return Verdict(bool(set(meant) & set(question.about)), float("inf"))
        return view.judge(meaning, meant[0], where, self.table.landmarks())

    def _decide(self, verdict: Verdict) -> bool | None:
        """The answer the person gives (None: "I'm not sure"), from what they see and how surely."""
        r = self.rng.random
        if verdict.holds is None:
            return None if r() < DOUBT_UNSURE_P else bool(r() < 0.5)
        answer = verdict.holds
        if verdict.clearance_m < HESITATE_WITHIN_M:
            closeness = 1.0 - verdict.clearance_m / HESITATE_WITHIN_M
            if r() < NEAR_UNSURE_P:
                return None
            if r() < NEAR_WRONG_P * closeness:
                return not answer
        if self.noise_p and r() < self.noise_p:
            return not answer
        return answer

    def _words(self, question: Question, order: list[str], shape: frozenset[int] | None,
               fallback: frozenset[int] | None = None) -> str:
        about = frozenset(order.index(n) for n in question.about if n in order)
        try:
            return self.phrasing.phrase(len(order), about, shape, question.category)
        except CorpusError:  # no answer of that shape (a pick among five): a plain yes or no instead
            if fallback is None or fallback == shape:
                raise
            return self.phrasing.phrase(len(order), about, fallback, question.category)
