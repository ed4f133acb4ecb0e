"""Audio is bounded by its duration, and what the decoder cannot read is refused before the run.

- A spoken answer longer than ``MAX_ANSWER_S`` and a file to transcribe longer than
  ``MAX_TRANSCRIBE_S`` are refused from the WAV header: the test files declare their length in the
  header and hold almost nothing, so a decoder that read them would fail differently (truncated).
- NaN and infinite float samples, and encodings scipy does not decode (A-law, mu-law), are refused
  by the answers file's check, which runs before the simulator starts.
"""

from __future__ import annotations

import re
import struct
from pathlib import Path

import numpy as np
import pytest
from scipy.io import wavfile

from agent.cli import main
from agent.commands.transcribe import MAX_TRANSCRIBE_S
from agent.users.answers import MAX_ANSWER_S, AnswersFileError, read_answers
from speech.errors import AudioTooLongError, CorruptWavError
from speech.wav import read_wav_info

CORPUS = Path(__file__).resolve().parent.parent / "bad_inputs" / "files"


def _header(rate_hz: int, seconds: float, tag: int = 1, bits: int = 16, channels: int = 1) -> bytes:
    """A RIFF/WAVE header whose data chunk declares ``seconds`` of audio."""
    block = channels * bits // 8
    data_bytes = int(rate_hz * seconds) * block
    fmt = struct.pack("<HHIIHH", tag, channels, rate_hz, rate_hz * block, block, bits)
    body = b"WAVE" + b"fmt " + struct.pack("<I", len(fmt)) + fmt + b"data" + struct.pack("<I", data_bytes)
    return b"RIFF" + struct.pack("<I", len(body) + data_bytes) + body


def _sparse_wav(path: Path, rate_hz: int, seconds: float) -> Path:
    """A WAV of ``seconds`` (a sparse file: the header, then a hole as long as the data)."""
    header = _header(rate_hz, seconds)
    data_bytes = int(rate_hz * seconds) * 2
    with open(path, "wb") as out:
        out.write(header)
        out.truncate(len(header) + data_bytes)
    return path


def test_a_long_answer_is_refused_from_its_header(tmp_path: Path) -> None:
    _sparse_wav(tmp_path / "long.wav", 8000, MAX_ANSWER_S + 1)
    (tmp_path / "answers.txt").write_text("long.wav\n")
    with pytest.raises(AnswersFileError, match=r"line 1: .*long.wav: a recording of 31.0 s, longer than the 30 s"):
        read_answers(tmp_path / "answers.txt")


def test_an_answer_within_the_bound_is_accepted(tmp_path: Path) -> None:
    wavfile.write(tmp_path / "short.wav", 16000, np.zeros(16000, np.int16))
    (tmp_path / "answers.txt").write_text("short.wav\n")
    assert read_answers(tmp_path / "answers.txt") == [str(tmp_path / "short.wav")]


def test_a_half_hour_file_to_transcribe_is_refused_before_decoding(tmp_path: Path,
                                                                   capsys: pytest.CaptureFixture[str]) -> None:
    path = _sparse_wav(tmp_path / "lecture.wav", 8000, 30 * 60)
    assert main(["transcribe", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and re.search(rf"a recording of 1800.0 s, longer than the {MAX_TRANSCRIBE_S:g} s", err[0]), err


def test_the_duration_is_judged_without_reading_the_samples(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Only the first 64 KiB are read: the reader of whole files is never called for a long one."""
    path = _sparse_wav(tmp_path / "long.wav", 16000, 60.0)

    def whole_file(*args: object, **kwargs: object) -> bytes:
        raise AssertionError("the whole file was read")

    monkeypatch.setattr("core.inputs.read_input_bytes", whole_file)
    with pytest.raises(AudioTooLongError):
        read_wav_info(path, max_duration_s=MAX_ANSWER_S)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf], ids=["nan", "inf", "-inf"])
def test_non_finite_samples_are_refused_before_the_run(bad: float, tmp_path: Path) -> None:
    samples = np.zeros(1600, np.float32)
    samples[100] = bad
    wavfile.write(tmp_path / "bad.wav", 16000, samples)
    (tmp_path / "answers.txt").write_text("bad.wav\n")
    with pytest.raises(AnswersFileError, match=r"bad.wav: WAV holds 1 NaN or infinite samples"):
        read_answers(tmp_path / "answers.txt")


@pytest.mark.parametrize("tag, name", [(6, "A-law"), (7, "mu-law")])
def test_an_encoding_the_decoder_cannot_read_is_refused_before_the_run(tag: int, name: str, tmp_path: Path,
                                                                      capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "law.wav").write_bytes(_header(8000, 0.5, tag=tag, bits=8) + b"\x55" * 4000)
    with pytest.raises(CorruptWavError, match=rf"encoded as {name}, which is not read"):
        read_wav_info(tmp_path / "law.wav", header_only=True)
    (tmp_path / "answers.txt").write_text("law.wav\n")
    status = main(["run", "--tree", str(CORPUS / "tree.yaml"), "--scene", str(CORPUS / "scene_ok.yaml"),
                   "--answers", str(tmp_path / "answers.txt")])
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 2 and len(err) == 1 and f"encoded as {name}" in err[0], (status, err)


def test_float_and_integer_pcm_still_decode(tmp_path: Path) -> None:
    for dtype in (np.float32, np.float64, np.int16, np.int32):
        wavfile.write(tmp_path / "ok.wav", 16000, np.zeros(800, dtype))
        _, rate, info = read_wav_info(tmp_path / "ok.wav", max_duration_s=MAX_ANSWER_S)
        assert rate == 16000 and info.duration_s == pytest.approx(0.05)
