"""Answers replayed from a file (``--answers FILE``): one a line, text or a WAV path to recognise.

Why a channel of its own: a run replays a person's answers exactly (a test, a demonstration, a
bug report), typed or spoken, through the same dialogue as a live person; every WAV is checked
when the channel is built, so a bad file fails before the robot moves.
"""

from __future__ import annotations

import asyncio
from collections.abc import Sequence
from pathlib import Path
from typing import TextIO

from agent.disambiguation.channel import ChannelClosedError, Heard, Question
from agent.users.answers import MAX_ANSWER_S
from agent.users.decoding import decided_by, expected_phrases
from agent.users.errors import ChannelSetupError
from core.clock import Clock
from speech.errors import AudioFileError
from speech.recognizers.base import SpeechToText
from speech.wav import duration_s, read_wav, read_wav_info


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
