"""User channels that go through speech or text: sim-voice, recorded answers, keyboard, microphone.

Why: the dialogue manager talks to one :class:`agent.disambiguation.channel.UserChannel`; these implementations
put real TTS and STT (or the keyboard) between it and the person, so the same dialogue is tested
with synthetic voices in simulated time and used with a real person in real time.

* :class:`SimVoiceChannel` — a simulated user's text answer goes TTS → audio → the recogniser;
  the clock advances by the audio's duration (question and answer), so runs stay in simulated time.
* :class:`ReplayChannel` — ``--answers FILE``: one answer per line, text or a WAV path (recognised).
* :class:`TextChannel` — prints the question, reads a line from the keyboard on a reader thread.
* :class:`VoiceChannel` — speaker + microphone + recogniser, with end-of-utterance detection.

Every ``ask`` decodes against the phrases that answer the question (:func:`expected_phrases`).
"""

from __future__ import annotations

import asyncio
import logging
import sys
import threading
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TextIO

import numpy as np

from agent.disambiguation import intents
from agent.users.answers import MAX_ANSWER_S
from agent.disambiguation.channel import (
    ChannelClosedError,
    Heard,
    Question,
    UserChannel,
)
from core.clock import Clock
from core.conversation import LISTEN_TIMEOUT_S
from core.errors import BadInputError
from speech.conversation import ConversationRecording
from speech.errors import AudioFileError
from speech.recognizers.base import END_SILENCE_S, Recognition, SpeechToText, how_decided
from speech.tts import TextToSpeech
from speech.wav import SAMPLE_RATE_HZ, duration_s, read_wav, read_wav_info

log = logging.getLogger(__name__)



class ChannelSetupError(BadInputError, ValueError):
    """A channel cannot be built from what the user gave (an answers file, a device, a voice)."""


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


def expected_phrases_default() -> tuple[str, ...]:
    """The grammar for an answer to no particular question (``transcribe``)."""
    return tuple(intents.expected_phrases(None))


def expected_phrases(question: Question) -> tuple[str, ...]:
    """The phrases that answer ``question``: the recogniser's grammar for this turn.

    Taken from :func:`agent.disambiguation.intents.expected_phrases`, the one place that knows what answers mean.
    """
    return tuple(intents.expected_phrases(question))


#: Seconds of quiet a microphone records around an answer in the simulated person's voice.
ROOM_SILENCE_S = 0.3


def engine_label(stt: SpeechToText) -> str:
    """Which recogniser (and model) decides, as transcripts and reports name it; with the Whisper
    model of its second opinion when it has one."""
    model = getattr(stt, "model_path", None)
    label = f"{stt.name} ({Path(model).name})" if model else stt.name
    listener = getattr(stt, "listener", None)
    return f"{label}, second opinion {listener.name}" if listener is not None else label


def decided_by(stt: SpeechToText, recognition: Recognition) -> str:
    """Which recogniser, model and pass decided one answer: "vosk (vosk-model-small-en-us-0.15), free pass"."""
    label = f"{recognition.engine} ({recognition.model})" if recognition.model else engine_label(stt)
    return label + how_decided(recognition.decided_by)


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


def _is_wav_line(line: str) -> bool:
    return line.lower().endswith(".wav")


class ReplayChannel:
    """Answers replayed from a file (``--answers FILE``): text lines, or WAV paths to recognise.

    Blank lines are silence, ``#`` starts a comment line; relative WAV paths are taken from the
    answers file's folder. Every WAV is checked when the channel is built, so a bad file fails
    before the robot moves.
    """

    def __init__(self, answers: Sequence[str], clock: Clock, stt: SpeechToText | None = None,
                 base_dir: Path | None = None, out: TextIO | None = None) -> None:
        self._clock = clock
        self._stt = stt
        self._out = out
        self._lines: list[str] = []
        base = base_dir or Path.cwd()
        for number, raw in enumerate(answers, start=1):
            line = raw.strip()
            if line.startswith("#"):
                continue
            if _is_wav_line(line):  # checked whole here: the run replays it later
                path = Path(line) if Path(line).is_absolute() else base / line
                try:
                    read_wav_info(path, max_duration_s=MAX_ANSWER_S)
                except AudioFileError as exc:
                    raise ChannelSetupError(f"answer {number}: {exc}") from exc
                if stt is None:
                    raise ChannelSetupError(f"answer {number} is a WAV ({line}) but no recogniser was given")
                line = str(path)
            self._lines.append(line)
        self._next = 0

    @classmethod
    def from_file(cls, path: str | Path, clock: Clock, stt: SpeechToText | None = None,
                  out: TextIO | None = None) -> ReplayChannel:
        from agent.users.answers import AnswersFileError, read_answers

        try:
            lines = read_answers(path)
        except AnswersFileError as exc:
            raise ChannelSetupError(str(exc)) from exc
        return cls(lines, clock, stt, base_dir=Path(path).parent, out=out)

    @staticmethod
    def needs_recognizer(path: str | Path) -> bool:
        """Whether an answers file holds WAV lines (so the caller builds a recogniser only then)."""
        from agent.users.answers import AnswersFileError, read_answers

        try:
            return any(_is_wav_line(line) for line in read_answers(path))
        except AnswersFileError as exc:
            raise ChannelSetupError(str(exc)) from exc

    @property
    def remaining(self) -> int:
        return len(self._lines) - self._next

    async def say(self, text: str) -> None:
        if self._out is not None:
            print(f"robot: {text}", file=self._out, flush=True)

    async def ask(self, question: Question, listen_timeout_s: float) -> Heard:
        if self._next >= len(self._lines):
            raise ChannelClosedError(f"no answer left for {question.text!r}: all {len(self._lines)} replayed")
        await self.say(question.text)
        line = self._lines[self._next]
        self._next += 1
        if not line:
            await self._clock.sleep(listen_timeout_s)
            return Heard(text="", confidence=0.0, source="answers:silence")
        if not _is_wav_line(line):
            return Heard(text=line, confidence=1.0, source="answers")
        assert self._stt is not None  # checked in __init__
        audio = await asyncio.to_thread(read_wav, line, MAX_ANSWER_S)
        recognition = await self._stt.transcribe(audio, expected_phrases(question))
        await self._clock.sleep(duration_s(audio))
        return Heard(text=recognition.text, confidence=recognition.confidence, audio_s=duration_s(audio),
                     source=line, engine=decided_by(self._stt, recognition))

    async def close(self) -> None:
        if self._stt is not None:
            await self._stt.close()


class TextChannel:
    """The keyboard: prints the question and reads one line per answer.

    A daemon thread reads stdin (a blocking ``readline`` has no place in the event loop) and hands
    lines over with ``call_soon_threadsafe``; end of input closes the channel.
    """

    def __init__(self, clock: Clock, stdin: TextIO | None = None, stdout: TextIO | None = None) -> None:
        self._clock = clock
        self._stdin = stdin or sys.stdin
        self._stdout = stdout or sys.stdout
        self._queue: asyncio.Queue[str | None] | None = None
        self._reader: threading.Thread | None = None

    def _start_reader(self) -> asyncio.Queue[str | None]:
        if self._queue is None:
            loop = asyncio.get_running_loop()
            queue: asyncio.Queue[str | None] = asyncio.Queue()

            def read_lines() -> None:
                for line in self._stdin:
                    loop.call_soon_threadsafe(queue.put_nowait, line.rstrip("\n"))
                loop.call_soon_threadsafe(queue.put_nowait, None)

            self._reader = threading.Thread(target=read_lines, name="keyboard", daemon=True)
            self._reader.start()
            self._queue = queue
        return self._queue

    async def say(self, text: str) -> None:
        print(f"robot: {text}", file=self._stdout, flush=True)

    async def ask(self, question: Question, listen_timeout_s: float) -> Heard:
        queue = self._start_reader()
        print(f"robot: {question.text}", file=self._stdout, flush=True)
        print("you> ", end="", file=self._stdout, flush=True)
        try:
            line = await self._clock.wait_for(queue.get(), listen_timeout_s)
        except TimeoutError:
            print(file=self._stdout, flush=True)
            return Heard(text="", confidence=0.0, source="keyboard")
        if line is None:
            raise ChannelClosedError("the keyboard input ended")
        return Heard(text=line.strip(), confidence=1.0, source="keyboard")

    async def close(self) -> None:
        return None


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
