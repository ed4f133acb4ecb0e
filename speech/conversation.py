"""The whole conversation as one WAV: what the robot said and what the person answered, in order.

Why: the demo talks through TTS and STT with nobody listening (a machine without a speaker, or a
run in simulated time that takes seconds). Keeping every utterance lets a person listen to the
dialogue afterwards, hear what the recogniser heard, and judge it.

Segments are laid out in the order they were spoken. The robot's work between two turns (a pick
takes seconds) would be long stretches of nothing, so a gap is shortened to at most
``max_gap_s``; a segment that started before the previous one ended (a person talking over the
robot) is mixed in where it started.
"""

from __future__ import annotations

import logging
import os
from dataclasses import dataclass, field

import numpy as np

from speech.errors import AudioFileError
from speech.wav import SAMPLE_RATE_HZ, write_wav

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Utterance:
    """One stretch of speech: who spoke, when (clock seconds) and the 16 kHz mono int16 samples."""

    speaker: str
    start_s: float
    audio: np.ndarray


@dataclass
class ConversationRecording:
    """Collects utterances as they are spoken and writes them as one 16 kHz WAV."""

    max_gap_s: float = 0.8
    utterances: list[Utterance] = field(default_factory=list)

    def add(self, speaker: str, start_s: float, audio: np.ndarray) -> None:
        samples = np.asarray(audio, dtype=np.int16).reshape(-1)
        if samples.size:
            self.utterances.append(Utterance(speaker, float(start_s), samples))

    @property
    def duration_s(self) -> float:
        return len(self.mixdown()) / SAMPLE_RATE_HZ

    def mixdown(self) -> np.ndarray:
        """The conversation as one track, gaps shortened to ``max_gap_s``."""
        if not self.utterances:
            return np.zeros(0, dtype=np.int16)
        max_gap = int(self.max_gap_s * SAMPLE_RATE_HZ)
        placed: list[tuple[int, np.ndarray]] = []
        cursor = 0  # where the previous utterance ended, in samples of the output
        previous_end_s = None
        for u in sorted(self.utterances, key=lambda u: u.start_s):
            if previous_end_s is None:
                at = 0
            else:
                gap = int((u.start_s - previous_end_s) * SAMPLE_RATE_HZ)
                at = cursor + min(gap, max_gap) if gap >= 0 else max(0, cursor + gap)
            placed.append((at, u.audio))
            cursor = max(cursor, at + len(u.audio))
            end_s = u.start_s + len(u.audio) / SAMPLE_RATE_HZ
            previous_end_s = end_s if previous_end_s is None else max(previous_end_s, end_s)
        track = np.zeros(cursor, dtype=np.int32)
        for at, audio in placed:
            track[at:at + len(audio)] += audio
        return np.clip(track, -32768, 32767).astype(np.int16)

    def save(self, path: str | os.PathLike[str]) -> float:
        """Write the conversation (atomically); returns its length in seconds."""
        track = self.mixdown()
        if track.size == 0:
            raise AudioFileError(f"{path}: nothing was said, so no conversation was saved")
        write_wav(path, track, SAMPLE_RATE_HZ)
        log.info("conversation saved to %s (%.1f s)", path, len(track) / SAMPLE_RATE_HZ)
        return len(track) / SAMPLE_RATE_HZ
