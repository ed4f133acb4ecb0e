"""Scripted things the simulated person does besides answering (the scene's ``events``).

Why: experiment e-remove of the paper has the person take a banana away while the robot is
asking about bananas; the robot must notice that the scene became unambiguous and go on
without another question. A scene declares it as::

    events:
      - {at_question: 2, remove: 1}    # instead of answering question 2, take objects[1] away
"""

from __future__ import annotations

from core.errors import BadInputError
from collections.abc import Awaitable, Callable, Sequence
from dataclasses import dataclass
from typing import Any

from agent.disambiguation.channel import Heard, Question, UserChannel
from core.clock import Clock


class ScenarioError(BadInputError, ValueError):
    """A scene's ``events`` entry that cannot be carried out."""


@dataclass(frozen=True)
class TakeAway:
    at_question: int  # 1-based count of questions asked in the run
    object_index: int  # index into the scene's objects


def parse_events(raw: Any, n_objects: int, source: str = "<scene>") -> list[TakeAway]:
    if raw is None:
        return []
    if not isinstance(raw, list):
        raise ScenarioError(f"{source}: events must be a list of {{at_question: N, remove: INDEX}}")
    events = []
    for i, entry in enumerate(raw):
        if not isinstance(entry, dict) or set(entry) != {"at_question", "remove"}:
            raise ScenarioError(f"{source}: events[{i}] must be {{at_question: N, remove: INDEX}}")
        k, index = entry["at_question"], entry["remove"]
        if not isinstance(k, int) or isinstance(k, bool) or k < 1:
            raise ScenarioError(f"{source}: events[{i}].at_question must be a positive integer, got {k!r}")
        if not isinstance(index, int) or isinstance(index, bool) or not 0 <= index < n_objects:
            raise ScenarioError(f"{source}: events[{i}].remove must index the scene's objects (0..{n_objects - 1})")
        events.append(TakeAway(k, index))
    return events


class ScriptedPerson:
    """A :class:`UserChannel` that, at the scripted questions, takes an object away instead of answering."""

    def __init__(self, inner: UserChannel, events: Sequence[TakeAway],
                 take_away: Callable[[int], Awaitable[None]], clock: Clock) -> None:
        self.inner = inner
        self.events = list(events)
        self.take_away = take_away
        self.clock = clock
        self.asked = 0

    async def say(self, text: str) -> None:
        await self.inner.say(text)

    async def ask(self, question: Question, listen_timeout_s: float) -> Heard:
        self.asked += 1
        due = [e for e in self.events if e.at_question == self.asked]
        if not due:
            return await self.inner.ask(question, listen_timeout_s)
        for event in due:
            await self.take_away(event.object_index)
        await self.clock.sleep(listen_timeout_s)  # busy moving the object: no answer
        return Heard("", confidence=0.0)

    async def close(self) -> None:
        await self.inner.close()
