"""Text-to-speech: pyttsx3 driving espeak-ng, and a printing fallback for headless runs.

Why: the robot asks its questions aloud, and ``sim-voice`` runs need the question and the
simulated user's answer as real synthesised audio. pyttsx3 blocks, keeps process-wide espeak
state (espeak-ng initialises once per process and has one synthesis callback) and is not
thread-safe, so every pyttsx3 call runs on one dedicated worker thread owned by the speaker and
serialised by a process-wide lock; the event loop only awaits the result.

We always synthesise to a WAV (``save_to_file`` + ``runAndWait``, which works with no sound
device) and play it ourselves through an :class:`speech.audio.AudioSink`, so the same audio can
be timed, saved, or fed to a recogniser.
"""

from __future__ import annotations

import asyncio
import io
import logging
import sys
import tempfile
import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Any, BinaryIO, Protocol, TextIO

import numpy as np

from core.worker import SingleThreadWorker
from speech.errors import AudioFileError, SynthesisError
from speech.wav import SAMPLE_RATE_HZ, duration_s, read_wav, write_wav

log = logging.getLogger(__name__)

#: espeak-ng state is per process (one init, one synthesis callback): one synthesis at a time.
_ESPEAK_LOCK = threading.Lock()

#: Words per minute when none is given (espeak-ng's own default is 175; 160 is clearer).
DEFAULT_RATE_WPM = 160

#: Tries per utterance (see ``Pyttsx3Speaker._synthesize_blocking``).
_ATTEMPTS = 3


@dataclass(frozen=True)
class Synthesis:
    """Synthesised speech as 16 kHz mono ``int16`` samples."""

    audio: np.ndarray
    duration_s: float  #: seconds of audio
    text: str
    voice: str


class TextToSpeech(Protocol):
    """Anything that turns text into audio and can play it."""

    async def synthesize(self, text: str) -> Synthesis:
        """Speech for ``text`` as 16 kHz mono ``int16``."""

    async def speak(self, text: str) -> float:
        """Say ``text`` to the person; returns the seconds it took to say."""

    async def close(self) -> None:
        """Stop the worker thread."""


class _DropSavedNotice(io.TextIOBase):
    """A stdout wrapper that swallows pyttsx3's "Audio saved to …" line.

    Why: pyttsx3's espeak driver ``print``s that line after every file, from espeak's own callback
    thread; under ``transcribe --json`` or ``run`` it would corrupt our stdout. Everything else
    passes through unchanged.
    """

    _NOTICE = "Audio saved to "

    def __init__(self, inner: TextIO) -> None:
        self._inner = inner
        self._drop_newline = False

    def write(self, s: str) -> int:
        if s.startswith(self._NOTICE):
            self._drop_newline = not s.endswith("\n")
            return len(s)
        if self._drop_newline and s == "\n":
            self._drop_newline = False
            return len(s)
        self._drop_newline = False
        return self._inner.write(s)

    def flush(self) -> None:
        self._inner.flush()

    # What else a writer may ask of stdout, the real one's answers (named, so a typo fails).
    @property
    def encoding(self) -> str:  # type: ignore[override]
        return self._inner.encoding

    @property
    def errors(self) -> str | None:  # type: ignore[override]
        return self._inner.errors

    @property
    def buffer(self) -> BinaryIO:
        return self._inner.buffer

    def fileno(self) -> int:
        return self._inner.fileno()

    def isatty(self) -> bool:
        return self._inner.isatty()


class Pyttsx3Speaker:
    """Speech through pyttsx3 + espeak-ng, on a dedicated worker thread.

    ``voice`` is an espeak-ng voice id or name (``gmw/en-us``, ``en-us``, ``en-gb-x-rp``), optionally
    with a variant (``en-us+f3``); ``rate_wpm`` is words per minute.
    """

    def __init__(self, voice: str | None = None, rate_wpm: int | None = None, sink: Any | None = None) -> None:
        self.voice = voice or "gmw/en-us"
        self.rate_wpm = int(rate_wpm or DEFAULT_RATE_WPM)
        if not 40 <= self.rate_wpm <= 600:
            raise SynthesisError(f"speech rate {self.rate_wpm} words/min is outside 40..600")
        self._sink = sink
        self._worker = SingleThreadWorker("tts")
        self._engine: Any | None = None
        self._tmpdir = tempfile.TemporaryDirectory(prefix="clarify-bt-tts-")
        self._count = 0
        self.failed_attempts = 0  #: empty files pyttsx3 wrote and we retried (for the benchmark)

    # -- blocking work, always on the worker thread -------------------------------------------

    def _engine_in_thread(self) -> Any:
        if self._engine is None:
            import pyttsx3

            try:
                self._engine = pyttsx3.init("espeak")
            except Exception as exc:  # noqa: BLE001 - third-party init errors vary (RuntimeError, OSError)
                raise SynthesisError(f"cannot start espeak-ng through pyttsx3: {exc}") from exc
        return self._engine

    def _resolve_voice(self, engine: Any) -> str:
        base, _, variant = self.voice.partition("+")
        wanted = base.lower()
        for v in engine.getProperty("voices"):
            names = {v.id.lower(), v.id.lower().split("/")[-1], str(v.name).lower()}
            names.update(str(lang).lower() for lang in (v.languages or []))
            if wanted in names:
                return v.id + (f"+{variant}" if variant else "")
        raise SynthesisError(f"unknown voice {self.voice!r} (try gmw/en-us, en-gb, en-gb-x-rp, en-us+f3)")

    def _synthesize_once(self, text: str) -> np.ndarray | None:
        with _ESPEAK_LOCK:
            engine = self._engine_in_thread()
            engine.setProperty("voice", self._resolve_voice(engine))
            engine.setProperty("rate", self.rate_wpm)
            self._count += 1
            path = Path(self._tmpdir.name) / f"say{self._count}.wav"
            saved_stdout = sys.stdout
            sys.stdout = _DropSavedNotice(saved_stdout)
            try:
                engine.save_to_file(text, str(path))
                engine.runAndWait()
            except Exception as exc:  # noqa: BLE001
                raise SynthesisError(f"espeak-ng failed to say {text!r}: {exc}") from exc
            finally:
                if isinstance(sys.stdout, _DropSavedNotice):
                    sys.stdout = saved_stdout
        try:
            return read_wav(path)
        except AudioFileError:
            return None
        finally:
            path.unlink(missing_ok=True)

    def _synthesize_blocking(self, text: str) -> np.ndarray:
        # pyttsx3 2.99's espeak driver now and then writes an empty file (its synthesis callback
        # drops the utterance when it races ``runAndWait``); a second try has always worked.
        for attempt in range(1, _ATTEMPTS + 1):
            audio = self._synthesize_once(text)
            if audio is not None and len(audio) > 0:
                return audio
            log.warning("pyttsx3 wrote no audio for %r (attempt %d of %d)", text, attempt, _ATTEMPTS)
            self.failed_attempts += 1
        raise SynthesisError(f"espeak-ng wrote no audio for {text!r} after {_ATTEMPTS} attempts")

    # -- the async interface -------------------------------------------------------------------

    async def synthesize(self, text: str) -> Synthesis:
        """Speech for ``text`` as 16 kHz mono int16 (runs on the TTS thread; the loop keeps going)."""
        if not text.strip():
            raise SynthesisError("nothing to say: empty text")
        audio = await self._worker.call(self._synthesize_blocking, text)
        return Synthesis(audio=audio, duration_s=duration_s(audio), text=text, voice=self.voice)

    async def save(self, text: str, path: str | Path) -> Synthesis:
        """Synthesise ``text`` and write it, atomically, as a 16 kHz WAV."""
        synthesis = await self.synthesize(text)
        await asyncio.to_thread(write_wav, path, synthesis.audio, SAMPLE_RATE_HZ)
        return synthesis

    async def speak(self, text: str) -> float:
        """Say ``text`` through the sink (the speaker unless one was injected)."""
        synthesis = await self.synthesize(text)
        if self._sink is None:
            from speech.audio import SpeakerSink

            self._sink = SpeakerSink()
        await self._sink.play(synthesis.audio)
        return synthesis.duration_s

    async def close(self) -> None:
        self._worker.close(wait=False)
        self._tmpdir.cleanup()
