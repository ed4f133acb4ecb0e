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
    """The person, as the dialogue reaches them: one question out, what was heard back.

    Why an interface: the dialogue manager must not know who answers (a simulated user, the
    keyboard, a microphone, recordings, a ROS 2 topic), so its rules and the bench's measurements
    hold for every one of them. An implementation must:

    * in :meth:`ask`, put the question to the person (say it, print it, publish it) and wait at
      most ``listen_timeout_s`` of its clock's time for an answer; silence or a late answer is
      ``Heard("")``, never an exception;
    * return what was *heard*, not what it means (``text``, with ``confidence`` 0..1 and who
      decided): understanding is :mod:`agent.disambiguation.intents`' alone, so every channel's
      answers are read by the same rules;
    * raise :class:`ChannelClosedError` when the person's side is gone for good (the answers file or
      the keyboard input ended), so the round fails with that reason instead of waiting;
    * never block the event loop (devices, TTS and STT engines work in threads) and stop cleanly
      when the task awaiting it is cancelled (the scene became unambiguous, the run ended);
    * in :meth:`close`, called once when the run ends, release its devices and engines.

    The answer error rate the dialogue assumes for a channel is not the channel's to say: it is
    chosen per kind of person (:func:`agent.users.factory.assumed_error_rate`).
    """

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
