"""Scripted things the simulated person does besides answering (the scene's ``events``).

Why: the paper's experiments have the person change the scene while the robot works: in (a) a
banana is taken away while the robot, unable to ask, waits; in (e-remove) a banana is taken away
while the robot asks about the bowl, so that no banana question follows. A scene declares them::

    events:
      - {at_s: 30, remove: 1}            # at 30 s (clock time), take objects[1] away
      - {during_question: 1, remove: 1}  # while question 1 is asked, take objects[1] away, then answer
      - {at_question: 2, remove: 1}      # instead of answering question 2, take objects[1] away
"""

from __future__ import annotations

import asyncio
from collections.abc import Awaitable, Callable, Sequence
from dataclasses import dataclass
from typing import Any

from agent.disambiguation.channel import Heard, Question, UserChannel
from core.clock import Clock
from core.errors import BadInputError

#: The moments an event may be tied to (exactly one per event, besides ``remove``).
WHEN_KEYS = ("at_s", "during_question", "at_question")
_SHAPE = "{at_s: SECONDS | during_question: N | at_question: N, remove: INDEX}"


class ScenarioError(BadInputError, ValueError):
    """A scene's ``events`` entry that cannot be carried out."""


@dataclass(frozen=True)
class TakeAway:
    """The person takes ``object_index`` (into the scene's objects) away at a moment."""

    object_index: int
    at_question: int | None = None  # 1-based count of questions asked in the run; instead of answering it
    during_question: int | None = None  # ... while it is asked, then answers it
    at_s: float | None = None  # clock seconds since the run started


def parse_events(raw: Any, n_objects: int, source: str = "<scene>") -> list[TakeAway]:
    if raw is None:
        return []
    if not isinstance(raw, list):
        raise ScenarioError(f"{source}: events must be a list of {_SHAPE}")
    events = []
    for i, entry in enumerate(raw):
        when = [k for k in WHEN_KEYS if isinstance(entry, dict) and k in entry]
        if not isinstance(entry, dict) or len(when) != 1 or set(entry) != {when[0], "remove"}:
            raise ScenarioError(f"{source}: events[{i}] must be {_SHAPE}")
        key, value, index = when[0], entry[when[0]], entry["remove"]
        if key == "at_s":
            if not isinstance(value, int | float) or isinstance(value, bool) or not 0 <= value < 1e6:
                raise ScenarioError(f"{source}: events[{i}].at_s must be a number of seconds >= 0, got {value!r}")
        elif not isinstance(value, int) or isinstance(value, bool) or value < 1:
            raise ScenarioError(f"{source}: events[{i}].{key} must be a positive integer, got {value!r}")
        if not isinstance(index, int) or isinstance(index, bool) or not 0 <= index < n_objects:
            raise ScenarioError(f"{source}: events[{i}].remove must index the scene's objects (0..{n_objects - 1})")
        if key == "at_s":
            events.append(TakeAway(index, at_s=float(value)))
        elif key == "during_question":
            events.append(TakeAway(index, during_question=value))
        else:
            events.append(TakeAway(index, at_question=value))
    return events


async def timed_events(events: Sequence[TakeAway], take_away: Callable[[int], Awaitable[None]], clock: Clock,
                       stop: asyncio.Event, poll_s: float = 1.0) -> None:
    """Carry out the ``at_s`` events in time order until ``stop`` (a background task of the run).

    It sleeps on the clock in steps of at most ``poll_s``, so it ends soon after ``stop`` is set.
    """
    for event in sorted((e for e in events if e.at_s is not None), key=lambda e: e.at_s or 0.0):
        assert event.at_s is not None
        while clock.now() < event.at_s:
            if stop.is_set():
                return
            await clock.sleep(min(poll_s, event.at_s - clock.now()))
        if stop.is_set():
            return
        await take_away(event.object_index)


class ScriptedPerson:
    """A :class:`UserChannel` that takes objects away at the scripted questions."""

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
        for event in self.events:
            if event.during_question == self.asked:
                await self.take_away(event.object_index)
        instead = [e for e in self.events if e.at_question == self.asked]
        if not instead:
            return await self.inner.ask(question, listen_timeout_s)
        for event in instead:
            await self.take_away(event.object_index)
        await self.clock.sleep(listen_timeout_s)  # busy moving the object: no answer
        return Heard("", confidence=0.0)

    async def close(self) -> None:
        await self.inner.close()
