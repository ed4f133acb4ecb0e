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
from speech.errors import AudioTooLongError, CorruptWavError, EmptyAudioError, NotWavError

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


#: Sample rates a WAV answer may have (hertz): telephone to studio.
MIN_RATE_HZ = 8000
MAX_RATE_HZ = 192000
MAX_CHANNELS = 8
#: Bytes of a WAV file read at most (about 6 minutes of 44.1 kHz stereo 16-bit).
MAX_WAV_BYTES = 64 << 20
_HEADER_BYTES = 1 << 16
#: The encodings the decoder reads (the fmt chunk's format tag): integer PCM and IEEE float.
#: A-law (6) and mu-law (7) headers are valid RIFF, but scipy cannot decode them.
WAVE_FORMAT_PCM = 1
WAVE_FORMAT_IEEE_FLOAT = 3
WAVE_FORMAT_EXTENSIBLE = 0xFFFE
_FORMAT_NAMES = {2: "ADPCM", 6: "A-law", 7: "mu-law", 0x11: "IMA ADPCM", 0x55: "MP3"}


@dataclass(frozen=True)
class WavHeader:
    """What the RIFF chunks say, checked before any sample is allocated."""

    rate_hz: int
    channels: int
    bits: int
    data_bytes: int

    @property
    def duration_s(self) -> float:
        """The recording's length as its header declares it."""
        return self.data_bytes / float(self.rate_hz * self.channels * (self.bits // 8))


def _check_encoding(path: Path, tag: int, bits: int, head: bytes, body: int, size: int, endian: str) -> None:
    """Refuse an encoding the decoder cannot read, before the run rather than in the middle of it."""
    if tag == WAVE_FORMAT_EXTENSIBLE and size >= 40 and body + 26 <= len(head):
        tag = struct.unpack(endian + "H", head[body + 24:body + 26])[0]  # the sub-format GUID's first field
    if tag not in (WAVE_FORMAT_PCM, WAVE_FORMAT_IEEE_FLOAT):
        name = _FORMAT_NAMES.get(tag, f"format {tag}")
        raise CorruptWavError(f"{path}: WAV encoded as {name}, which is not read; expected PCM or float samples "
                              "(convert it, e.g. sox in.wav -e signed-integer out.wav)")
    if tag == WAVE_FORMAT_IEEE_FLOAT and bits not in (32, 64):
        raise CorruptWavError(f"{path}: WAV header says {bits}-bit float samples, expected 32 or 64")


def check_wav_header(path: Path, head: bytes, file_bytes: int) -> WavHeader:
    """Walk the RIFF chunks of ``head`` (the file's first bytes) and check fmt and data.

    Why before decoding: scipy trusts the header, so zero channels divided by zero and a 1 Hz rate
    made the resampler allocate gigabytes. Refused here: channels outside 1..8, a rate outside
    8..192 kHz, a sample width other than 8/16/24/32/64 bits, a data chunk longer than the file.
    """
    _check_riff(path, head[:12])
    endian = "<" if head[:4] == b"RIFF" else ">"
    declared = struct.unpack(endian + "I", head[4:8])[0] + 8
    if declared > file_bytes:
        # A RIFF size larger than the file: the recording was cut off (a crashed writer, a partial copy).
        raise CorruptWavError(f"{path}: truncated WAV (header says {declared} bytes, file has {file_bytes})")
    offset, fmt = 12, None
    end = min(declared, file_bytes)  # decoders stop where the RIFF size says the file ends
    while offset + 8 <= min(len(head), end):
        chunk, size = head[offset:offset + 4], struct.unpack(endian + "I", head[offset + 4:offset + 8])[0]
        body = offset + 8
        if chunk == b"fmt ":
            if size < 16 or body + 16 > len(head):
                raise CorruptWavError(f"{path}: corrupt WAV: its fmt chunk has {size} bytes, expected at least 16")
            tag, channels, rate, _, _, bits = struct.unpack(endian + "HHIIHH", head[body:body + 16])
            if not 1 <= channels <= MAX_CHANNELS:
                raise CorruptWavError(f"{path}: WAV header says {channels} channels, expected 1 to {MAX_CHANNELS}")
            if not MIN_RATE_HZ <= rate <= MAX_RATE_HZ:
                raise CorruptWavError(f"{path}: WAV header says a sample rate of {rate} Hz, expected "
                                      f"{MIN_RATE_HZ} to {MAX_RATE_HZ} Hz")
            if bits not in (8, 16, 24, 32, 64):
                raise CorruptWavError(f"{path}: WAV header says {bits} bits per sample, expected 8, 16, 24, 32 or 64")
            _check_encoding(path, tag, bits, head, body, size, endian)
            fmt = (rate, channels, bits)
        elif chunk == b"data":
            if fmt is None:
                raise CorruptWavError(f"{path}: corrupt WAV: data comes before its fmt chunk")
            if body + size > file_bytes:
                raise CorruptWavError(f"{path}: truncated WAV (data chunk says {size} bytes, the file holds "
                                      f"{max(0, file_bytes - body)})")
            if body + size > declared:
                raise CorruptWavError(f"{path}: corrupt WAV: the RIFF header says {declared} bytes, its data "
                                      f"chunk ends at byte {body + size}")
            if size == 0:
                raise EmptyAudioError(f"{path}: WAV holds no audio samples")
            return WavHeader(fmt[0], fmt[1], fmt[2], size)
        offset = body + size + (size & 1)
    if fmt is None:
        raise CorruptWavError(f"{path}: corrupt WAV: no fmt chunk")
    raise CorruptWavError(f"{path}: corrupt WAV: no data chunk")


def read_wav_info(path: str | os.PathLike[str], header_only: bool = False,
                  max_duration_s: float | None = None) -> tuple[np.ndarray, int, WavInfo]:
    """Read a WAV as stored: (samples, rate in Hz, info). Raises :class:`AudioFileError` subtypes.

    The header is read first (the file's first 64 KiB) and checked (:func:`check_wav_header`): a
    recording longer than ``max_duration_s`` is refused from it, before the rest is read. Then only
    a regular file of at most :data:`MAX_WAV_BYTES` is read (:mod:`core.inputs`) and decoded, and
    NaN or infinite samples are refused. ``header_only`` stops after the header (samples empty).
    """
    from core.inputs import check_regular_file, read_input_bytes

    p = Path(path)
    info_stat = check_regular_file(p, "WAV", NotWavError)
    try:
        with open(p, "rb", buffering=0) as handle:  # a regular file: open cannot block
            head = handle.read(_HEADER_BYTES)
    except OSError as exc:
        raise CorruptWavError(f"{p}: cannot read: {exc.strerror or exc}") from exc
    header = check_wav_header(p, head, info_stat.st_size)
    if max_duration_s is not None and header.duration_s > max_duration_s:
        raise AudioTooLongError(f"{p}: a recording of {header.duration_s:.1f} s, longer than the "
                                f"{max_duration_s:g} s accepted here")
    if header_only:
        frames = header.data_bytes // max(1, header.channels * header.bits // 8)
        return (np.zeros(0, np.int16), header.rate_hz,
                WavInfo(header.rate_hz, header.channels, header.bits // 8, frames / header.rate_hz))
    data = read_input_bytes(p, "WAV", max_bytes=MAX_WAV_BYTES, error=NotWavError)
    check_wav_header(p, data[:_HEADER_BYTES], len(data))  # again: the file may have changed since
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # scipy only *warns* on a truncated data chunk
            rate, samples = wavfile.read(io.BytesIO(data))
    except (ValueError, EOFError, struct.error, wavfile.WavFileWarning, TypeError, IndexError,
            ZeroDivisionError, MemoryError) as exc:
        raise CorruptWavError(f"{p}: corrupt or unsupported WAV: {str(exc)[:80]}") from exc
    except Exception as exc:  # noqa: BLE001 - scipy's own bugs on odd headers (UnboundLocalError): still bad input
        log.debug("scipy failed on %s", p, exc_info=True)
        raise CorruptWavError(f"{p}: corrupt or unsupported WAV ({exc.__class__.__name__} in the decoder)") from exc
    channels = 1 if samples.ndim == 1 else int(samples.shape[1])
    frames = int(samples.shape[0])
    if frames == 0 or rate <= 0:
        raise EmptyAudioError(f"{p}: WAV holds no audio samples")
    if np.issubdtype(samples.dtype, np.floating) and not np.isfinite(samples).all():
        bad = int(np.count_nonzero(~np.isfinite(samples)))
        raise CorruptWavError(f"{p}: WAV holds {bad} NaN or infinite samples; expected finite float samples")
    info = WavInfo(rate_hz=int(rate), channels=channels, sample_width_bytes=int(samples.dtype.itemsize),
                   duration_s=frames / float(rate))
    return samples, int(rate), info


def read_wav(path: str | os.PathLike[str], max_duration_s: float | None = None) -> np.ndarray:
    """Read any PCM/float WAV of at most ``max_duration_s`` and return it as 16 kHz mono ``int16``."""
    samples, rate, info = read_wav_info(path, max_duration_s=max_duration_s)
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
