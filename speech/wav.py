"""WAV files in and out, and conversion to the one audio format the recognisers take.

Why: vosk and pocketsphinx both expect 16 kHz mono 16-bit PCM, while answers arrive as WAVs of any
rate, sample width and channel count (phones record 44.1 kHz stereo, espeak-ng writes 22.05 kHz).
Everything inside clarify-bt passes audio as a 1-D ``int16`` numpy array at :data:`SAMPLE_RATE_HZ`;
this module is the one place that converts to and from it, and the one place that turns a corrupt,
empty, truncated or non-WAV file into a typed :class:`speech.errors.AudioFileError`.
"""

from __future__ import annotations

import io
import logging
import os
import struct
import wave
import warnings
from dataclasses import dataclass
from math import gcd
from pathlib import Path

import numpy as np
from scipy.io import wavfile
from scipy.signal import resample_poly

from core.atomic_io import atomic_write_bytes
from speech.errors import CorruptWavError, EmptyAudioError, NotWavError

log = logging.getLogger(__name__)

#: The sample rate every recogniser in clarify-bt takes (hertz).
SAMPLE_RATE_HZ = 16000


@dataclass(frozen=True)
class WavInfo:
    """What a WAV file held before conversion."""

    rate_hz: int  #: sample rate of the file (hertz)
    channels: int
    sample_width_bytes: int  #: 1, 2, 3, 4 (PCM) or 4/8 (float)
    duration_s: float


def duration_s(audio: np.ndarray, rate_hz: int = SAMPLE_RATE_HZ) -> float:
    """Length of ``audio`` in seconds."""
    return float(len(audio)) / float(rate_hz)


def to_float(samples: np.ndarray) -> np.ndarray:
    """Any integer or float PCM array as float64 in [-1, 1] (channels kept)."""
    if samples.dtype == np.uint8:  # 8-bit WAV is unsigned
        return (samples.astype(np.float64) - 128.0) / 128.0
    if np.issubdtype(samples.dtype, np.integer):
        return samples.astype(np.float64) / float(-np.iinfo(samples.dtype).min)
    return samples.astype(np.float64)


def to_mono16k(samples: np.ndarray, rate_hz: int) -> np.ndarray:
    """Mix down to mono and resample to 16 kHz; returns ``int16``.

    Resampling is polyphase (``scipy.signal.resample_poly``), which low-passes before decimating so
    44.1 kHz recordings do not alias into the speech band.
    """
    if rate_hz <= 0:
        raise CorruptWavError(f"invalid sample rate {rate_hz} Hz")
    audio = to_float(np.asarray(samples))
    if audio.ndim == 2:
        audio = audio.mean(axis=1)
    elif audio.ndim != 1:
        raise CorruptWavError(f"audio with {audio.ndim} dimensions, expected samples x channels")
    if rate_hz != SAMPLE_RATE_HZ and len(audio) > 0:
        g = gcd(int(rate_hz), SAMPLE_RATE_HZ)
        audio = resample_poly(audio, SAMPLE_RATE_HZ // g, int(rate_hz) // g)
    return np.clip(np.round(audio * 32767.0), -32768, 32767).astype(np.int16)


def _check_riff(path: Path, head: bytes) -> None:
    if len(head) == 0:
        raise EmptyAudioError(f"{path}: empty file (0 bytes), not a WAV recording")
    if len(head) < 12 or head[:4] not in (b"RIFF", b"RIFX") or head[8:12] != b"WAVE":
        raise NotWavError(f"{path}: not a WAV file (no RIFF/WAVE header)")


def read_wav_info(path: str | os.PathLike[str]) -> tuple[np.ndarray, int, WavInfo]:
    """Read a WAV as stored: (samples, rate in Hz, info). Raises :class:`AudioFileError` subtypes."""
    p = Path(path)
    try:
        data = p.read_bytes()
    except IsADirectoryError as exc:
        raise NotWavError(f"{p}: is a folder, not a WAV file") from exc
    except FileNotFoundError as exc:
        raise NotWavError(f"{p}: no such file") from exc
    except OSError as exc:
        raise CorruptWavError(f"{p}: cannot read: {exc.strerror or exc}") from exc
    _check_riff(p, data[:12])
    declared = struct.unpack("<I" if data[:4] == b"RIFF" else ">I", data[4:8])[0] + 8
    if declared > len(data):
        # A RIFF size larger than the file: the recording was cut off (a crashed writer, a partial copy).
        raise CorruptWavError(f"{p}: truncated WAV (header says {declared} bytes, file has {len(data)})")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # scipy only *warns* on a truncated data chunk
            rate, samples = wavfile.read(io.BytesIO(data))
    except (ValueError, EOFError, struct.error, wavfile.WavFileWarning, TypeError, IndexError) as exc:
        raise CorruptWavError(f"{p}: corrupt or unsupported WAV: {exc}") from exc
    channels = 1 if samples.ndim == 1 else int(samples.shape[1])
    frames = int(samples.shape[0])
    if frames == 0 or rate <= 0:
        raise EmptyAudioError(f"{p}: WAV holds no audio samples")
    info = WavInfo(rate_hz=int(rate), channels=channels, sample_width_bytes=int(samples.dtype.itemsize),
                   duration_s=frames / float(rate))
    return samples, int(rate), info


def read_wav(path: str | os.PathLike[str]) -> np.ndarray:
    """Read any PCM/float WAV and return it as 16 kHz mono ``int16``."""
    samples, rate, info = read_wav_info(path)
    audio = to_mono16k(samples, rate)
    log.debug("read %s: %d Hz x%d %d-byte -> %.2f s at 16 kHz", path, info.rate_hz, info.channels,
              info.sample_width_bytes, duration_s(audio))
    return audio


def wav_bytes(audio: np.ndarray, rate_hz: int = SAMPLE_RATE_HZ) -> bytes:
    """Mono ``int16`` audio as the bytes of a WAV file."""
    pcm = np.asarray(audio)
    if pcm.dtype != np.int16:
        pcm = np.clip(np.round(to_float(pcm) * 32767.0), -32768, 32767).astype(np.int16)
    buf = io.BytesIO()
    with wave.open(buf, "wb") as out:
        out.setnchannels(1)
        out.setsampwidth(2)
        out.setframerate(int(rate_hz))
        out.writeframes(pcm.astype("<i2").tobytes())
    return buf.getvalue()


def write_wav(path: str | os.PathLike[str], audio: np.ndarray, rate_hz: int = SAMPLE_RATE_HZ) -> None:
    """Write mono audio as a 16-bit WAV, atomically (a reader never sees half a file)."""
    atomic_write_bytes(path, wav_bytes(audio, rate_hz))
