"""Speech-to-text engines behind one streaming interface (see :mod:`speech.recognizers.base`)."""

from speech.recognizers.base import (
    DEFAULT_ANSWER_PHRASES,
    Recognition,
    RecognitionStream,
    SpeechToText,
    normalise_phrase,
)
from speech.recognizers.factory import find_vosk_model, make_recognizer

__all__ = [
    "DEFAULT_ANSWER_PHRASES",
    "Recognition",
    "RecognitionStream",
    "SpeechToText",
    "find_vosk_model",
    "make_recognizer",
    "normalise_phrase",
]
