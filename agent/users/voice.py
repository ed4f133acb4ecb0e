"""User channels that go through speech: the simulated person's voice and the microphone.

Why: the dialogue manager talks to one :class:`agent.disambiguation.channel.UserChannel`; these implementations
put real TTS and STT between it and the person, so the same dialogue is tested with synthetic
voices in simulated time and used with a real person in real time.

* :class:`SimVoiceChannel` — a simulated user's text answer goes TTS → audio → the recogniser;
  the clock advances by the audio's duration (question and answer), so runs stay in simulated time.
* :class:`VoiceChannel` — speaker + microphone + recogniser, with end-of-utterance detection.

The keyboard is :mod:`agent.users.keyboard`'s, replayed answers :mod:`agent.users.replay`'s. Every
``ask`` decodes against the phrases that answer the question (:mod:`agent.users.decoding`).
"""

from __future__ import annotations

import asyncio
import logging
from dataclasses import dataclass
from typing import Any

import numpy as np

from agent.disambiguation.channel import (
    Heard,
    Question,
    UserChannel,
)
from agent.users.decoding import decided_by, expected_phrases
from core.clock import Clock
from core.conversation import LISTEN_TIMEOUT_S
from speech.conversation import ConversationRecording
from speech.recognizers.base import END_SILENCE_S, SpeechToText
from speech.tts import TextToSpeech
from speech.wav import SAMPLE_RATE_HZ

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class SpeechSettings:
    """How the runtime speaks and listens; built by the CLI from its options."""

    engine: str = "auto"  #: auto | vosk | pocketsphinx
    vosk_model: str | None = None  #: folder of a vosk model; None: $CLARIFY_BT_VOSK_MODEL, then the cache
    voice: str | None = None  #: espeak-ng voice of the robot (None: gmw/en-us)
    rate: int | None = None  #: robot's speech rate, words per minute
    listen_timeout_s: float = LISTEN_TIMEOUT_S  #: how long to wait for the person to start answering
    user_voice: str = "en-us+f3"  #: voice of the simulated user in sim-voice runs (en-gb's "no" is often lost by pocketsphinx)
    answers_file: str | None = None  #: ``--answers FILE`` for the "answers" kind
    save_audio: str | None = None  #: write the whole conversation here as one WAV (sim-voice)


#: Seconds of quiet a microphone records around an answer in the simulated person's voice.
ROOM_SILENCE_S = 0.3


def _with_room_silence(audio: np.ndarray) -> np.ndarray:
    pad = np.zeros(int(ROOM_SILENCE_S * SAMPLE_RATE_HZ), dtype=np.int16)
    return np.concatenate([pad, np.asarray(audio, dtype=np.int16), pad])


class SimVoiceChannel:
    """A simulated user heard through real TTS and STT (``--user sim-voice``)."""

    def __init__(self, inner: UserChannel, tts: TextToSpeech, stt: SpeechToText, clock: Clock,
                 robot_tts: TextToSpeech | None = None, recording: ConversationRecording | None = None,
                 save_audio: str | None = None) -> None:
        self._inner = inner
        self._tts = tts  # the user's voice
        self._robot_tts = robot_tts
        self._stt = stt
        self._clock = clock
        #: every utterance, kept when ``save_audio`` names a WAV to write on close
        self.recording = recording if recording is not None else ConversationRecording()
        self.save_audio = save_audio

    async def _robot_says(self, text: str) -> None:
        if self._robot_tts is not None:
            synthesis = await self._robot_tts.synthesize(text)
            self.recording.add("robot", self._clock.now(), synthesis.audio)
            await self._clock.sleep(synthesis.duration_s)

    async def say(self, text: str) -> None:
        await self._robot_says(text)
        await self._inner.say(text)

    async def ask(self, question: Question, listen_timeout_s: float) -> Heard:
        await self._robot_says(question.text)
        answer = await self._inner.ask(question, listen_timeout_s)
        if not answer.text.strip():
            await self._clock.sleep(listen_timeout_s)
            return Heard(text="", confidence=0.0, source="sim-voice")
        synthesis = await self._tts.synthesize(answer.text)
        # Heard as a microphone would hear it: with the room's quiet before and after the words
        # (a synthesised clip starts and ends on them; short words are then often lost).
        heard_audio = _with_room_silence(synthesis.audio)
        self.recording.add("user", self._clock.now(), heard_audio)
        recognition = await self._stt.transcribe(heard_audio, expected_phrases(question))
        await self._clock.sleep(synthesis.duration_s)
        log.info("sim-voice: user said %r, heard %r (%.2f)", answer.text, recognition.text, recognition.confidence)
        return Heard(text=recognition.text, confidence=recognition.confidence, audio_s=synthesis.duration_s,
                     source=f"sim-voice:{answer.text}", engine=decided_by(self._stt, recognition))

    async def close(self) -> None:
        if self.save_audio is not None and self.recording.utterances:
            self.recording.save(self.save_audio)
        await self._inner.close()
        await self._stt.close()
        await self._tts.close()
        if self._robot_tts is not None:
            await self._robot_tts.close()


class VoiceChannel:
    """A person at a microphone and speaker: speak, listen until the end of the utterance, decode."""

    def __init__(self, tts: TextToSpeech, source: Any, stt: SpeechToText, clock: Clock,
                 end_silence_s: float = END_SILENCE_S) -> None:
        self._tts = tts
        self._source = source
        self._stt = stt
        self._clock = clock
        self._end_silence_s = end_silence_s
        # Load the model now, while the robot looks at the scene, not when the first answer comes:
        # loading took seconds on a busy machine, and the first answer waited for it.
        self._loading: asyncio.Task[None] | None = None
        load = getattr(stt, "load", None)
        try:
            loop = asyncio.get_running_loop()
        except RuntimeError:
            loop = None
        if loop is not None and load is not None:
            self._loading = loop.create_task(load(), name="load-recogniser")

    async def say(self, text: str) -> None:
        await self._tts.speak(text)

    async def ask(self, question: Question, listen_timeout_s: float) -> Heard:
        from speech.listen import listen

        # The microphone and the decoder open while the question is said, so a person who answers
        # the moment it ends is heard from their first word (opening them took up to a second).
        said = asyncio.Event()
        listening = asyncio.create_task(
            listen(self._source, self._stt, expected_phrases(question), self._clock, listen_timeout_s=listen_timeout_s,
                   end_silence_s=self._end_silence_s, ready=said), name="listen")
        try:
            await self._tts.speak(question.text)
            said.set()
            log.debug("question said, listening")
            result = await listening
        finally:
            if not listening.done():
                listening.cancel()
        return Heard(text=result.recognition.text, confidence=result.recognition.confidence,
                     audio_s=result.speech_s, source="microphone", engine=decided_by(self._stt, result.recognition))

    async def close(self) -> None:
        if self._loading is not None and not self._loading.done():
            self._loading.cancel()
        await self._source.close()
        await self._stt.close()
        await self._tts.close()
