"""Simulated users: the person as a :class:`agent.disambiguation.channel.UserChannel` in pure logic (no audio).

Why: tests and benchmarks run hundreds of rounds in simulated time. A simulated user knows which
instance is meant (``is_intended``, asked by registry name, from the runtime or the scene's
``intended`` marks) and answers a question truthfully from its ``about`` field — or, when noisy,
flips the answer with probability ``flip_p`` and says "I don't know" with probability
``unknown_p``. A ``delay_s`` makes it think before answering, in the injected clock's time; an
answer later than the listening timeout is silence, as it would be for a microphone.

The person answers about the object the question described, as it was when they heard it: the
truth is taken when the question comes, before thinking (``is_intended`` is asked then, by the
names the question used; the runtime's oracle finds an object by its last name even while the
detector misses it — a real person sees the table, not our detector).
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Sequence

import numpy as np

from agent.disambiguation.channel import ChannelClosedError, Heard, Question
from core.clock import Clock

log = logging.getLogger(__name__)

YES_PHRASES: tuple[str, ...] = ("yes", "yeah", "yep", "correct", "that's right", "yes, that one", "right")
NO_PHRASES: tuple[str, ...] = ("no", "nope", "no, it isn't", "wrong", "not that one", "no, the other one")
UNKNOWN_PHRASES: tuple[str, ...] = ("I don't know", "I'm not sure")


class SimulatedUser:
    """A person answering yes/no questions from ``is_intended``; truthful unless noise is given.

    ``phrasing``: ``"plain"`` always says "yes"/"no"; ``"varied"`` picks among
    :data:`YES_PHRASES`/:data:`NO_PHRASES` (with ``rng``, at random; without, in turn).
    ``rng`` must be given for any noise, so runs are reproducible. ``noise_p`` (the CLI's
    ``--user-noise``) sets ``flip_p``; ``unknown_p`` defaults to ``min(0.05, flip_p / 2)``.
    """

    def __init__(
        self,
        is_intended: Callable[[str], bool],
        *,
        clock: Clock | None = None,
        delay_s: float = 0.0,
        flip_p: float = 0.0,
        unknown_p: float | None = None,
        rng: np.random.Generator | None = None,
        phrasing: str = "plain",
        noise_p: float | None = None,
    ) -> None:
        if noise_p is not None:  # the CLI's --user-noise: flips, and "I don't know" now and then
            flip_p = noise_p
        if unknown_p is None:
            unknown_p = min(0.05, flip_p / 2)
        if not (0.0 <= flip_p <= 1.0 and 0.0 <= unknown_p <= 1.0):
            raise ValueError(f"probabilities must be in [0, 1], got flip_p={flip_p}, unknown_p={unknown_p}")
        if (flip_p or unknown_p) and rng is None:
            raise ValueError("a noisy simulated user needs a seeded numpy Generator (rng)")
        if delay_s < 0 or (delay_s and clock is None):
            raise ValueError("delay_s must be >= 0 and needs a clock")
        if phrasing not in ("plain", "varied"):
            raise ValueError(f"phrasing must be 'plain' or 'varied', got {phrasing!r}")
        self.is_intended = is_intended
        self.clock = clock
        self.delay_s = delay_s
        self.flip_p = flip_p
        self.unknown_p = unknown_p
        self.rng = rng
        self.phrasing = phrasing
        self.asked: list[Question] = []
        self.said: list[str] = []
        self.flipped = 0  # answers given wrongly on purpose, for benchmarks
        self.closed = False
        self._turn = 0

    def truth(self, question: Question) -> bool:
        """The true answer: does the question describe the instance the person means?"""
        return any(self.is_intended(name) for name in question.about)

    async def say(self, text: str) -> None:
        if self.closed:
            raise ChannelClosedError("the simulated user was closed")
        self.said.append(text)

    async def ask(self, question: Question, listen_timeout_s: float) -> Heard:
        if self.closed:
            raise ChannelClosedError("the simulated user was closed")
        self.asked.append(question)
        truth = self.truth(question)  # about what was described, as it was when heard
        if self.delay_s and self.clock is not None:
            await self.clock.sleep(min(self.delay_s, listen_timeout_s))
            if self.delay_s > listen_timeout_s:
                return Heard("")  # answered after the robot stopped listening
        if self.unknown_p and self.rng is not None and self.rng.random() < self.unknown_p:
            return Heard(self._pick(UNKNOWN_PHRASES))
        answer = truth
        if self.flip_p and self.rng is not None and self.rng.random() < self.flip_p:
            answer = not answer
            self.flipped += 1
        phrases = YES_PHRASES if answer else NO_PHRASES
        if len(question.about) != 1:
            phrases = tuple(p for p in phrases if "other" not in p and "that one" not in p)
        return Heard(self._pick(phrases) if self.phrasing == "varied" else ("yes" if answer else "no"))

    async def close(self) -> None:
        self.closed = True

    def _pick(self, phrases: Sequence[str]) -> str:
        if self.rng is not None:
            return phrases[int(self.rng.integers(len(phrases)))]
        self._turn += 1
        return phrases[(self._turn - 1) % len(phrases)]


def truthful_user(intended: str | Sequence[str], **kwargs: object) -> SimulatedUser:
    """A truthful simulated user who means the instance(s) named ``intended``."""
    names = {intended} if isinstance(intended, str) else set(intended)
    return SimulatedUser(names.__contains__, **kwargs)  # type: ignore[arg-type]
