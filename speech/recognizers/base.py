"""The one streaming interface every speech-to-text engine implements, and what it returns.

Why: the dialogue must not care whether vosk or pocketsphinx listens. Audio goes in as 16 kHz mono
``int16`` chunks; partial and final :class:`Recognition` results come out. Engines block (Kaldi and
PocketSphinx decode on the calling thread), so each engine owns one worker thread and the event loop
only awaits it: a tree keeps ticking while an answer is decoded.

Each utterance is decoded against the phrases the question expects (a runtime grammar), so a
"no" is not forced into "yes" and words outside the grammar are *rejected* (``Recognition.text``
empty, ``rejected`` true) rather than mapped onto the nearest answer.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol, TypeVar

import numpy as np

T = TypeVar("T")

#: Samples per chunk when a whole recording is fed at once (0.1 s at 16 kHz).
CHUNK_SAMPLES = 1600
#: Seconds of quiet that end an utterance: the live listener's default (``speech.listen``), and the
#: quiet a recogniser appends to a whole recording so that it ends as a live answer does.
END_SILENCE_S = 0.7

#: Answer phrases for when a caller gives none: every way a person answers the robot's questions.
DEFAULT_ANSWER_PHRASES: tuple[str, ...] = (
    "yes", "yeah", "yep", "yes it is", "yes please", "correct", "that's right", "right",
    "no", "nope", "no it isn't", "no it's not", "not that one", "wrong",
    "the other one", "no the other one", "the other", "no the other",
    "the left one", "left", "the one on the left", "on the left",
    "the right one", "the one on the right", "on the right",
    "i don't know", "i'm not sure", "not sure", "no idea",
    "say that again", "repeat", "repeat please", "pardon", "repeat the question",
)

#: Frequent English words that answer nothing, offered to the grammar as alternatives so that
#: speech outside the answers has somewhere to go ("go" and "on" sound close to "no"). A hit on one
#: of them is a rejection. Generic English (short common words), not a list of test words.
FILLER_WORDS: tuple[str, ...] = (
    "a", "and", "are", "at", "be", "but", "by", "can", "come", "day", "did", "do", "down", "for",
    "from", "get", "go", "good", "got", "had", "has", "have", "he", "her", "here", "him", "his",
    "how", "if", "in", "into", "is", "just", "like", "look", "made", "make", "man", "many", "me",
    "more", "new", "now", "of", "off", "oh", "on", "or", "out", "over", "said", "see", "she", "so",
    "some", "stop", "take", "than", "them", "then", "there", "they", "thing", "think", "time", "to",
    "two", "three", "four", "up", "us", "very", "was", "way", "we", "well", "went", "were", "when",
    "where", "which", "who", "will", "with", "work", "would", "you", "your", "hello", "okay",
)


#: Passes an engine decodes an utterance with (see :class:`Hypothesis`).
GRAMMAR_PASS = "grammar"  #: against the expected answers, fillers and (vosk) ``[unk]``
FREE_PASS = "free"  #: the engine's whole vocabulary and language model
WHISPER_PASS = "whisper"  #: the second recogniser (:mod:`speech.recognizers.second_opinion`)
#: not a reading taken: the second recogniser's check dropped the engine's one-word answer
WHISPER_VETO = "whisper-veto"


@dataclass(frozen=True)
class Hypothesis:
    """One reading of an utterance by one pass: what ``transcribe --json`` shows as the n-best."""

    text: str  #: lower-case words as the pass spelled them (fillers and ``[unk]`` included)
    confidence: float  #: 0..1, the pass's posterior of this reading among its n-best
    source: str  #: GRAMMAR_PASS, FREE_PASS or WHISPER_PASS
    answer: str = ""  #: the expected phrase this reading is, or contains (homophones normalised)


@dataclass(frozen=True)
class Recognition:
    """What an engine heard in one utterance (or so far, when ``partial``)."""

    text: str  #: lower-case words, empty when nothing in the grammar was heard
    confidence: float  #: 0..1, the engine's own word confidence (mean over words)
    partial: bool = False
    rejected: bool = False  #: speech was heard but matched nothing expected ("[unk]")
    engine: str = ""
    audio_s: float = 0.0  #: seconds of audio decoded
    model: str = ""  #: the model that decoded it (a folder name, or the wheel's bundled model)
    decided_by: str = ""  #: the pass whose reading was taken (GRAMMAR_PASS, FREE_PASS, WHISPER_PASS; "" for none), or WHISPER_VETO
    alternatives: tuple[Hypothesis, ...] = ()  #: every pass's n-best, best first within a pass


class RecognitionStream(Protocol):
    """One utterance being decoded: feed chunks, then finish."""

    async def feed(self, chunk: np.ndarray) -> Recognition | None:
        """Decode ``chunk`` (16 kHz mono int16); returns the partial result when it changed."""

    async def finish(self) -> Recognition:
        """End of utterance: the final result."""


class SpeechToText(Protocol):
    """A recogniser: streams for live audio, ``transcribe`` for a whole recording."""

    name: str

    async def open_stream(self, expected_phrases: Sequence[str]) -> RecognitionStream:
        """Start an utterance decoded against ``expected_phrases`` (empty: the default answers)."""

    async def transcribe(self, audio: np.ndarray, expected_phrases: Sequence[str] = ()) -> Recognition:
        """Decode a whole recording."""

    async def close(self) -> None:
        """Stop the worker thread and free the model."""


_NON_WORD = re.compile(r"[^a-z' ]+")


def normalise_phrase(phrase: str) -> str:
    """Lower-case words separated by single spaces: the form grammars and results use."""
    return " ".join(_NON_WORD.sub(" ", phrase.lower().replace("\u2019", "'")).split())


def grammar_phrases(expected_phrases: Sequence[str]) -> list[str]:
    """The normalised, de-duplicated phrases to decode against (the defaults when none given)."""
    phrases = [normalise_phrase(p) for p in (expected_phrases or DEFAULT_ANSWER_PHRASES)]
    seen: dict[str, None] = {}
    for phrase in phrases:
        if phrase:
            seen.setdefault(phrase, None)
    return list(seen)


def as_pcm16(chunk: np.ndarray) -> bytes:
    """Little-endian 16-bit PCM bytes of a mono chunk, validating what came in."""
    pcm = np.asarray(chunk)
    if pcm.ndim != 1:
        raise ValueError(f"expected mono audio (1-D samples), got shape {pcm.shape}")
    if pcm.dtype != np.int16:
        raise ValueError(f"expected int16 samples at 16 kHz, got {pcm.dtype}")
    return pcm.astype("<i2", copy=False).tobytes()



def how_decided(decided_by: str) -> str:
    """``Recognition.decided_by`` as a transcript line ends: ", free pass", ", the engine's answer
    vetoed by whisper", or "" when no pass decided."""
    if decided_by == WHISPER_VETO:
        return ", the engine's answer vetoed by whisper"
    return f", {decided_by} pass" if decided_by else ""


def with_end_of_utterance(audio: np.ndarray) -> np.ndarray:
    """A whole recording as a live answer reaches a recogniser: followed by the listener's
    end-of-utterance quiet (:data:`END_SILENCE_S`; see ``VoskRecognizer.transcribe`` for why)."""
    pcm = np.asarray(audio)
    if pcm.ndim != 1 or pcm.dtype != np.int16 or not len(pcm):
        return pcm
    from speech.wav import SAMPLE_RATE_HZ  # here: speech.wav imports scipy, which CLI start-up must not

    return np.concatenate([pcm, np.zeros(int(END_SILENCE_S * SAMPLE_RATE_HZ), dtype=np.int16)])


async def transcribe_by_stream(stt: SpeechToText, audio: np.ndarray, expected_phrases: Sequence[str]) -> Recognition:
    """Whole-recording decoding through the streaming interface (the generic ``transcribe``)."""
    stream = await stt.open_stream(expected_phrases)
    await stream.feed(audio)
    return await stream.finish()


#: Words a free-vocabulary pass writes for an answer word it heard: the same sounds, another
#: spelling ("know" for "no"). Only these; a word that merely *resembles* an answer ("go", "now")
#: is not one, or every "go" would be a "no".
HOMOPHONES: dict[str, str] = {"know": "no", "yea": "yes", "write": "right", "rite": "right", "wright": "right"}


def answer_in(text: str, phrases: Sequence[str]) -> str:
    """The longest of ``phrases`` that ``text`` is or contains (whole words, homophones normalised).

    Why: a free pass hears "uh yes" or "oh no" where the grammar has "yes" and "no"; the answer in
    it is what the grammar would have had to find. "" when no phrase is in it.
    """
    words = normalise_phrase(text).split()
    spellings = (f" {' '.join(words)} ", f" {' '.join(HOMOPHONES.get(w, w) for w in words)} ")
    best = ""
    for phrase in phrases:  # "i don't know" as written, "no" for "know" alone
        if len(phrase) > len(best) and any(f" {phrase} " in padded for padded in spellings):
            best = phrase
    return best
