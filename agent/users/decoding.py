"""What every channel that decodes an answer shares: the turn's grammar, and who decided.

Why one place: the simulated voice, the replayed WAV answers and the microphone all decode against
the phrases that answer the question and label the result with the recogniser, model and pass
that decided it; the transcript, the report and ``transcribe`` must name them alike.
"""

from __future__ import annotations

from pathlib import Path

from agent.disambiguation import intents
from agent.disambiguation.channel import Question
from speech.recognizers.base import Recognition, SpeechToText, how_decided


def expected_phrases_default() -> tuple[str, ...]:
    """The grammar for an answer to no particular question (``transcribe``)."""
    return tuple(intents.expected_phrases(None))


def expected_phrases(question: Question) -> tuple[str, ...]:
    """The phrases that answer ``question``: the recogniser's grammar for this turn.

    Taken from :func:`agent.disambiguation.intents.expected_phrases`, the one place that knows what answers mean.
    """
    return tuple(intents.expected_phrases(question))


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
