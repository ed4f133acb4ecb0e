"""The voice node (``clarify-bt ros voice``): speaks each question, publishes what it understood.

Why a node of its own: the microphone and speaker may sit on another machine than the robot, and
another speech stack may take this node's place — the agent only sees answers on
``/clarify/dialogue/answer`` with the question's id, whoever sent them. The node reuses the
channels of ``--user voice`` / ``text`` / ``--answers`` (:mod:`agent.users.voice`) to speak and
listen, and :func:`agent.disambiguation.intents.understand` for the intent it publishes beside
the text (the agent re-reads the text itself; the intent is for other listeners). Without this
node the agent's own ``--user`` channels work as before.
"""

from __future__ import annotations

import asyncio
import logging
from collections.abc import Callable
from dataclasses import dataclass, field

from agent.disambiguation import intents
from agent.disambiguation.channel import ChannelClosedError, Question
from agent.users.factory import make_speech_channel
from agent.users.voice import SpeechSettings
from core.clock import RealtimeClock
from ros import contract as c
from ros.bridge import RosBridge

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class VoiceNodeSettings:
    kind: str = "voice"  #: voice (microphone and speaker) | text (keyboard) | answers (a file)
    speech: SpeechSettings = field(default_factory=SpeechSettings)
    node_name: str = "clarify_voice"


async def serve_voice(settings: VoiceNodeSettings, stop: asyncio.Event, ready: Callable[[], None] | None = None) -> int:
    """Answer questions until ``stop`` (or the answers run out); the number of answers published."""
    from std_msgs.msg import String

    clock = RealtimeClock()
    channel = make_speech_channel(settings.kind, None, settings.speech, clock)
    bridge = RosBridge(settings.node_name, asyncio.get_running_loop())
    inbox: asyncio.Queue[c.QuestionMessage | str] = asyncio.Queue()

    def on_question(text: str) -> None:
        try:
            inbox.put_nowait(c.QuestionMessage.from_json(text))
        except c.ContractError as exc:
            log.warning("ignored a question: %s", exc)

    answers = bridge.publisher(String, c.ANSWER, "latched")
    bridge.subscribe(String, c.QUESTION, lambda m: on_question(m.data), "latched")
    bridge.subscribe(String, c.SAY, lambda m: inbox.put_nowait(m.data), "latched")
    answered = 0
    seen: set[str] = set()
    if ready is not None:
        ready()
    stopping = asyncio.get_running_loop().create_task(stop.wait())
    try:
        while not stop.is_set():
            getting = asyncio.get_running_loop().create_task(inbox.get())
            await asyncio.wait({getting, stopping}, return_when=asyncio.FIRST_COMPLETED)
            if not getting.done():
                getting.cancel()
                break
            item = getting.result()
            if isinstance(item, str):
                await channel.say(item)
                continue
            if item.question_id in seen:
                continue  # a latched question heard again
            seen.add(item.question_id)
            question = Question(item.text, item.category, (), item.candidates)
            try:
                heard = await channel.ask(question, item.listen_timeout_s)
            except ChannelClosedError as exc:
                log.warning("no more answers: %s", exc)
                break
            meaning = intents.understand(heard.text, question) if heard.text else None
            answer = c.AnswerMessage(item.question_id, heard.text, meaning.intent if meaning else "none",
                                     heard.confidence, source=settings.node_name)
            answers.publish(String(data=answer.to_json()))
            answered += 1
            log.info("answered %s: %r (%s)", item.question_id, heard.text, answer.intent)
    finally:
        stopping.cancel()
        await channel.close()
        bridge.close()
    return answered
