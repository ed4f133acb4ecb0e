"""Listening for one answer: energy VAD, end of utterance after silence, and a listen timeout.

Why: a person answers after a pause of unknown length and stops without telling us. The loop
streams chunks into the recogniser as they arrive (so decoding keeps pace with speech and the
result is ready soon after the person stops), declares speech when a chunk is well above the noise
floor, and ends the utterance after ``end_silence_s`` of quiet; nobody speaking within
``listen_timeout_s`` gives an empty result. Times are audio seconds (see :func:`listen`).
"""

from __future__ import annotations

import asyncio
import logging
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from core.clock import Clock
from core.conversation import LISTEN_TIMEOUT_S
from speech.recognizers.base import END_SILENCE_S, Recognition, SpeechToText
from speech.wav import SAMPLE_RATE_HZ

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Listened:
    recognition: Recognition
    speech_s: float  #: seconds from the start of speech to its end (0 when none)
    waited_s: float  #: clock seconds from the start of listening to the end of the utterance


def level_dbfs(chunk: np.ndarray) -> float:
    """RMS level of a chunk in dB relative to full scale."""
    rms = float(np.sqrt(np.mean(chunk.astype(np.float64) ** 2))) if len(chunk) else 0.0
    return 20.0 * np.log10(max(rms, 1e-3) / 32768.0)


class EnergyVad:
    """Speech when a chunk is ``margin_db`` above the running noise floor (and above ``min_dbfs``)."""

    def __init__(self, margin_db: float = 12.0, min_dbfs: float = -45.0) -> None:
        self.margin_db = margin_db
        self.min_dbfs = min_dbfs
        self.floor_dbfs = -70.0

    def is_speech(self, chunk: np.ndarray) -> bool:
        level = level_dbfs(chunk)
        speech = level > max(self.floor_dbfs + self.margin_db, self.min_dbfs)
        if not speech:  # adapt the floor to the room, slowly upwards and quickly downwards
            self.floor_dbfs = level if level < self.floor_dbfs else 0.9 * self.floor_dbfs + 0.1 * level
        return speech


async def listen(source, stt: SpeechToText, expected_phrases: Sequence[str], clock: Clock,  # noqa: ANN001
                 listen_timeout_s: float = LISTEN_TIMEOUT_S, end_silence_s: float = END_SILENCE_S, max_speech_s: float = 10.0,
                 vad: EnergyVad | None = None, ready: asyncio.Event | None = None) -> Listened:
    """Listen for one utterance from ``source`` and decode it against ``expected_phrases``.

    Times here are *audio* seconds, counted from the chunks: a decoder that falls behind on a busy
    machine then still ends an utterance after ``end_silence_s`` of quiet in the audio, not after
    that much processing time (which cut answers short when each chunk took longer to decode
    than to say). ``ready``, when given, is set by the caller once the question has been said:
    chunks before it are dropped (the robot must not answer itself), but the microphone and the
    decoder are already open, so an answer that follows the question at once is heard whole.
    """
    vad = vad or EnergyVad()
    start = clock.now()
    # The decoder opens (the first time: the model loads, seconds on a busy machine) while the
    # microphone already records; what is said meanwhile waits in ``backlog``.
    opening = asyncio.ensure_future(stt.open_stream(expected_phrases))
    try:
        return await _listen(source, opening, clock, start, listen_timeout_s, end_silence_s, max_speech_s, vad, ready)
    finally:
        if not opening.done():
            opening.cancel()


async def _listen(source, opening: asyncio.Future, clock: Clock, start: float,  # noqa: ANN001
                  listen_timeout_s: float, end_silence_s: float, max_speech_s: float, vad: EnergyVad,
                  ready: asyncio.Event | None) -> Listened:
    backlog: list[np.ndarray] = []

    async def feed(chunk: np.ndarray) -> None:
        backlog.append(chunk)
        if opening.done():
            stream = opening.result()
            while backlog:
                await stream.feed(backlog.pop(0))

    speech_start: float | None = None
    now = last_speech = 0.0  # audio seconds since listening began (since ``ready``)
    pre_roll: list[np.ndarray] = []
    async for chunk in source.chunks():
        if ready is not None and not ready.is_set():
            continue
        now += len(chunk) / SAMPLE_RATE_HZ
        speaking = vad.is_speech(chunk)
        if speech_start is None:
            pre_roll = (pre_roll + [chunk])[-3:]  # keep 0.3 s before the onset: soft word starts
            if speaking:
                speech_start = now - len(chunk) / SAMPLE_RATE_HZ
                last_speech = now
                log.debug("speech starts %.1f s into listening (%.0f dBFS)", speech_start, level_dbfs(chunk))
                await feed(np.concatenate(pre_roll))
            elif now >= listen_timeout_s:
                break
            continue
        await feed(chunk)
        if speaking:
            last_speech = now
        if now - last_speech >= end_silence_s or now - speech_start >= max_speech_s:
            break
    log.debug("listened %.1f s of audio: %s", now,
              "nobody spoke" if speech_start is None else f"speech from {speech_start:.1f} s to {last_speech:.1f} s")
    stream = await opening
    for chunk in backlog:
        await stream.feed(chunk)
    recognition = await stream.finish()
    if speech_start is None:
        recognition = Recognition(text="", confidence=0.0, engine=recognition.engine, model=recognition.model)
    speech_s = 0.0 if speech_start is None else max(0.0, last_speech - speech_start)
    return Listened(recognition=recognition, speech_s=speech_s, waited_s=clock.now() - start)
