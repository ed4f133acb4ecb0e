"""The person over ROS 2 (``--user ros``), and a guard against asking about a scene nobody sees.

:class:`RosChannel` publishes each question (``/clarify/dialogue/question``, JSON with an id) and
takes the first authentic answer with that id (``/clarify/dialogue/answer``): from any node that
holds the installation's key (:mod:`ros.auth`) — the voice node, a keyboard node, a speech stack
on another machine — and from no one else. No answer within the listening timeout (the run's
clock) is silence, as for a microphone.

:class:`FreshSceneChannel` wraps any channel: before a question it checks that the camera's newest
frame is at most ``max_age_s`` old. When it is older, it first waits for the camera's next frame
(a frame late because the agent's process was busy, as on a loaded machine, is not a dead camera).
Only when none comes does it refuse: a question about a scene the robot can no longer see could be
about objects that moved or left; so it asks nothing and fails with :class:`StaleSceneError`,
which the dialogue reports and the run ends with (exit 1).
"""

from __future__ import annotations

import asyncio
import itertools
import logging
import uuid
from collections.abc import Awaitable, Callable

from agent.disambiguation.channel import Heard, Question, UserChannel
from core.clock import Clock
from core.errors import TaskFailedError
from ros import contract as c
from ros.bridge import RosBridge

log = logging.getLogger(__name__)


class StaleSceneError(TaskFailedError):
    """The camera has been silent too long to ask about what it showed."""


class RosChannel:
    """Questions out, answers in, on the dialogue topics."""

    def __init__(self, bridge: RosBridge, clock: Clock) -> None:
        self.clock = clock
        self._auth = bridge.auth
        self._question_pub = bridge.signed_publisher(c.QUESTION, "latched")
        self._say_pub = bridge.signed_publisher(c.SAY, "latched")
        bridge.subscribe_signed(c.ANSWER, lambda text, sender: self._on_answer(text), "latched")
        self._waiting: dict[str, asyncio.Future[c.AnswerMessage]] = {}
        self._ids = itertools.count(1)
        self._session = uuid.uuid4().hex[:8]

    def _on_answer(self, text: str) -> None:
        try:
            answer = c.AnswerMessage.from_json(text)
        except c.ContractError as exc:
            self._auth.drop("malformed", c.ANSWER, str(exc))
            return
        fut = self._waiting.get(answer.question_id)
        if fut is not None and not fut.done():
            fut.set_result(answer)
        else:
            log.info("an answer to %s, which is not waiting for one: ignored", answer.question_id)

    async def say(self, text: str) -> None:
        self._say_pub.publish(c.say_json(text))

    async def ask(self, question: Question, listen_timeout_s: float) -> Heard:
        message = c.QuestionMessage(f"{self._session}-{next(self._ids)}", question.text, question.category,
                                    question.candidates, listen_timeout_s)
        fut: asyncio.Future[c.AnswerMessage] = asyncio.get_running_loop().create_future()
        self._waiting[message.question_id] = fut
        self._question_pub.publish(message.to_json())
        try:
            answer = await self.clock.wait_for(fut, listen_timeout_s)
        except TimeoutError:
            return Heard("")
        finally:
            self._waiting.pop(message.question_id, None)
        return Heard(answer.text, answer.confidence, source=answer.source)

    async def close(self) -> None:
        self._waiting.clear()


class FreshSceneChannel:
    """Any channel, but no question while the camera's newest frame is older than ``max_age_s``.

    ``next_frame`` (the camera's capture: the next frame, or a :class:`TimeoutError` after its own
    wait) is awaited once before refusing; without it a stale frame is refused at once.
    """

    def __init__(self, inner: UserChannel, frame_age_s: Callable[[], float], max_age_s: float,
                 next_frame: Callable[[], Awaitable[object]] | None = None) -> None:
        self.inner = inner
        self.frame_age_s = frame_age_s
        self.max_age_s = max_age_s
        self.next_frame = next_frame
        self.refused = 0
        self.waited = 0  #: questions that waited for a late frame first

    async def say(self, text: str) -> None:
        await self.inner.say(text)

    async def ask(self, question: Question, listen_timeout_s: float) -> Heard:
        age = self.frame_age_s()
        if age > self.max_age_s and self.next_frame is not None:
            self.waited += 1
            log.info("the newest camera frame is %.1f s old: waiting for the next before asking", age)
            try:
                await self.next_frame()
            except TimeoutError:
                pass  # none came: refused below, with the frame's age now
            age = self.frame_age_s()
        if age > self.max_age_s:
            self.refused += 1
            raise StaleSceneError(f"the camera has sent nothing for {age:.1f} s (more than {self.max_age_s:.1f} s): "
                                  "no question about a scene the robot cannot see")
        return await self.inner.ask(question, listen_timeout_s)

    async def close(self) -> None:
        await self.inner.close()
