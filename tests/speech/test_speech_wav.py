"""WAV reading, conversion and the typed errors for bad files."""

from __future__ import annotations

import wave
from pathlib import Path

import numpy as np
import pytest

from speech.errors import AudioFileError, CorruptWavError, EmptyAudioError, NotWavError
from speech.wav import SAMPLE_RATE_HZ, read_wav, wav_bytes, write_wav


def _tone(rate: int, seconds: float = 0.5, hz: float = 440.0) -> np.ndarray:
    t = np.arange(int(rate * seconds)) / rate
    return np.sin(2 * np.pi * hz * t)


def _write(path: Path, samples: np.ndarray, rate: int, width: int) -> None:
    with wave.open(str(path), "wb") as out:
        out.setnchannels(samples.shape[1] if samples.ndim == 2 else 1)
        out.setsampwidth(width)
        out.setframerate(rate)
        if width == 1:
            data = np.round(samples * 127 + 128).astype(np.uint8)
        elif width == 2:
            data = np.round(samples * 32767).astype("<i2")
        else:
            data = np.round(samples * 2**31 * 0.999).astype("<i4")
        out.writeframes(data.tobytes())


@pytest.mark.parametrize("rate,width,channels", [(44100, 2, 2), (22050, 1, 1), (8000, 4, 1), (16000, 2, 1)])
def test_any_wav_becomes_16k_mono_int16_of_the_same_length(tmp_path: Path, rate: int, width: int, channels: int) -> None:
    tone = _tone(rate) * 0.5
    samples = np.stack([tone] * channels, axis=1) if channels > 1 else tone
    path = tmp_path / "in.wav"
    _write(path, samples, rate, width)
    audio = read_wav(path)
    assert audio.dtype == np.int16 and audio.ndim == 1
    assert abs(len(audio) / SAMPLE_RATE_HZ - 0.5) < 0.01
    assert 0.3 < np.abs(audio).max() / 32767 < 0.6  # level kept through the conversion


def test_write_then_read_round_trips(tmp_path: Path) -> None:
    audio = (np.round(_tone(SAMPLE_RATE_HZ) * 10000)).astype(np.int16)
    write_wav(tmp_path / "a.wav", audio)
    assert np.array_equal(read_wav(tmp_path / "a.wav"), audio)


@pytest.mark.parametrize("content,error", [
    (b"", EmptyAudioError),
    (b"hello, this is not audio at all", NotWavError),
    ("truncated", CorruptWavError),
    ("header-only", EmptyAudioError),
    ("garbage-fmt", CorruptWavError),
])
def test_bad_files_raise_typed_errors_naming_the_file(tmp_path: Path, content: object, error: type) -> None:
    good = wav_bytes(np.zeros(16000, np.int16))
    data = {"truncated": good[: len(good) // 2], "header-only": wav_bytes(np.zeros(0, np.int16)),
            "garbage-fmt": good[:12] + b"fmt \x02\x00\x00\x00\x01\x00" + b"\x00" * 20}.get(content, content)
    path = tmp_path / "bad.wav"
    path.write_bytes(data)  # type: ignore[arg-type]
    with pytest.raises(error) as info:
        read_wav(path)
    assert "bad.wav" in str(info.value) and "\n" not in str(info.value)
    assert isinstance(info.value, AudioFileError)


def test_missing_file_is_an_audio_file_error(tmp_path: Path) -> None:
    with pytest.raises(AudioFileError, match="no such file"):
        read_wav(tmp_path / "nope.wav")
