"""Typed errors of the speech package, translated to one-line CLI messages at the command boundary.

Why: a bad WAV, a missing microphone or a missing model is the user's input problem (exit 2) and
must read as one clear sentence with a hint, never as a traceback from scipy, vosk or PortAudio.

    SpeechError
    ├── AudioError                 audio could not be read, converted, captured or played
    │   ├── AudioFileError         a WAV file is unusable
    │   │   ├── NotWavError        not a RIFF/WAVE file at all
    │   │   ├── CorruptWavError    a WAV header or data chunk that cannot be decoded (or truncated)
    │   │   ├── AudioTooLongError  longer than its use allows (an answer, a file to transcribe)
    │   │   └── EmptyAudioError    a valid file with no samples
    │   └── AudioDeviceError       no microphone or speaker, or PortAudio failed
    ├── RecognizerError            a speech-to-text engine cannot be used
    │   └── ModelNotFoundError     no vosk model where we looked
    ├── SynthesisError             text-to-speech failed
    └── ModelFetchError            downloading or unpacking a model failed
"""

from __future__ import annotations

from core.errors import BadInputError

class SpeechError(BadInputError, RuntimeError):
    """Base of every error the speech package raises on purpose."""


class AudioError(SpeechError):
    """Audio could not be read, converted, captured or played."""


class AudioFileError(AudioError):
    """A WAV file is unusable."""


class NotWavError(AudioFileError):
    """The file is not a RIFF/WAVE file."""


class CorruptWavError(AudioFileError):
    """The WAV header or data cannot be decoded."""


class AudioTooLongError(AudioFileError):
    """The recording lasts longer than its use allows; found from the header, before decoding."""


class EmptyAudioError(AudioFileError):
    """The file holds no samples."""


class AudioDeviceError(AudioError):
    """No usable microphone or speaker."""


class RecognizerError(SpeechError):
    """A speech-to-text engine cannot be used."""


class ModelNotFoundError(RecognizerError):
    """No vosk model in any of the places we looked."""


class SynthesisError(SpeechError):
    """Text-to-speech failed."""


class ModelFetchError(SpeechError):
    """Downloading, checking or unpacking a model failed."""
