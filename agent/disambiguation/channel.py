"""The dialogue's view of the person: ask a question, get back what was heard.

Why: the same dialogue manager talks to a simulated user (tests, benchmarks), a simulated user
through real TTS and STT (``sim-voice``), recorded answers (``--answers``), the keyboard (``text``)
and a microphone and speaker (``voice``). Each is a :class:`UserChannel`.
"""

from __future__ import annotations

from core.errors import ClarifyError
from dataclasses import dataclass, field
from typing import Protocol


@dataclass(frozen=True)
class Question:
    """A yes/no question about a group of candidate instances of one category.

    ``about`` names the registry instances (e.g. ``banana_2``) for which "yes" is the true answer;
    a simulated user answers from it, a person from ``text``.
    """

    text: str
    category: str
    about: tuple[str, ...]
    candidates: tuple[str, ...]  # every candidate still in play when it was asked
    relation: str = ""  # a relations.Relation ("left_of", "table_left"); empty for confirmations
    landmark: str = ""  # e.g. "bowl"
    #: The robot has told the person the candidates' names, so "banana two" names ``banana_2``.
    names_said: bool = False


@dataclass(frozen=True)
class Heard:
    """What came back: ``text`` as recognised (empty for silence), the recogniser's confidence 0..1."""

    text: str
    confidence: float = 1.0
    audio_s: float = 0.0  # length of the answer's audio, 0 for typed answers
    source: str = ""  # e.g. a WAV path when replaying
    #: Which recogniser decided, e.g. "vosk (vosk-model-small-en-us-0.15)"; empty for typed answers.
    engine: str = ""


class ChannelClosedError(ClarifyError, RuntimeError):
    """The person's side is gone (end of the answers file, closed keyboard)."""


class UserChannel(Protocol):
    async def say(self, text: str) -> None:
        """Tell the person something that needs no answer (the outcome, a reason)."""

    async def ask(self, question: Question, listen_timeout_s: float) -> Heard:
        """Speak ``question`` and return what the person answered (``Heard('')`` on silence)."""

    async def close(self) -> None:
        """Release devices and engines."""


@dataclass
class Transcript:
    """Every line of the dialogue, for the report."""

    lines: list[tuple[float, str, str]] = field(default_factory=list)  # (clock s, speaker, text)

    def add(self, at_s: float, speaker: str, text: str) -> None:
        self.lines.append((at_s, speaker, text))
