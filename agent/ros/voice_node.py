"""The voice node (``clarify-bt ros voice``): speaks each question, publishes what it understood.

Why a node of its own: the microphone and speaker may sit on another machine than the robot, and
another speech stack may take this node's place — the agent only sees answers on
``/clarify/dialogue/answer`` with the question's id, whoever sent them. The node reuses the
channels of ``--user voice`` / ``text`` / ``--answers`` (:mod:`agent.users.factory`) to speak and
listen, and :func:`agent.disambiguation.intents.understand` for the intent it publishes beside
the text (the agent re-reads the text itself; the intent is for other listeners). Without this
node the agent's own ``--user`` channels work as before. Questions and sentences are heard only
when signed with the installation's key, and answers go out signed (:mod:`ros.auth`).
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
from ros.auth import Authenticator
from ros.bridge import RosBridge

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class VoiceNodeSettings:
    key: bytes = b""  #: the installation's key (ros.auth.load_key)
    kind: str = "voice"  #: voice (microphone and speaker) | text (keyboard) | answers (a file)
    speech: SpeechSettings = field(default_factory=SpeechSettings)
    node_name: str = "clarify_voice"


async def serve_voice(settings: VoiceNodeSettings, stop: asyncio.Event, ready: Callable[[], None] | None = None) -> int:
    """Answer questions until ``stop`` (or the answers run out); the number of answers published."""
    clock = RealtimeClock()
    auth = Authenticator(settings.key, settings.node_name)
    channel = make_speech_channel(settings.kind, None, settings.speech, clock)
    bridge = RosBridge(settings.node_name, asyncio.get_running_loop(), auth)
    #: Questions waiting to be asked: a few, as a person answers one at a time (more are dropped).
    inbox: asyncio.Queue[c.QuestionMessage | str] = asyncio.Queue(maxsize=16)

    def on_message(topic: str, decode: Callable[[str], c.QuestionMessage | str], text: str) -> None:
        try:
            item = decode(text)
        except c.ContractError as exc:
            auth.drop("malformed", topic, str(exc))
            return
        try:
            inbox.put_nowait(item)
        except asyncio.QueueFull:
            log.warning("dropped a message on %s: %d are waiting already", topic, inbox.maxsize)

    answers = bridge.signed_publisher(c.ANSWER, "latched")
    bridge.subscribe_signed(c.QUESTION, lambda text, _: on_message(c.QUESTION, c.QuestionMessage.from_json, text),
                            "latched")
    bridge.subscribe_signed(c.SAY, lambda text, _: on_message(c.SAY, c.said_text, text), "latched")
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
            answer = c.AnswerMessage(item.question_id, heard.text[: c.MAX_TEXT_CHARS],
                                     meaning.intent if meaning else "none", min(1.0, max(0.0, heard.confidence)),
                                     source=settings.node_name)
            answers.publish(answer.to_json())
            answered += 1
            log.info("answered %s: %r (%s)", item.question_id, heard.text, answer.intent)
    finally:
        stopping.cancel()
        await channel.close()
        bridge.close()
    return answered
