"""vosk decodes the same audio alike every time: Kaldi's dither off in the model, seeded per utterance here.

Before, a real person's "no" (Speech Commands dev, speaker dcb57584) got a free-pass posterior of
0.69 and then 0.59 in one process, and whether a replayed answer was taken depended on what had
been decoded before it.
"""

from __future__ import annotations

import asyncio
import tempfile
from pathlib import Path

import numpy as np
import pytest

from speech.errors import RecognizerError
from speech.recognizers.base import FREE_PASS, as_pcm16
from speech.recognizers.vosk_engine import VoskRecognizer
from speech.recognizers.vosk_model import KALDI_DEFAULT_DITHER, SeededDither, dither_of, load_without_dither
from speech.wav import read_wav

ROOT = Path(__file__).resolve().parents[2]
SHARED = ROOT.parent / "shared"
VOSK_MODEL = SHARED / "models" / "vosk-model-small-en-us-0.15"
SWINGING_NO = SHARED / "datasets" / "speech-commands-dev" / "no" / "dcb57584_nohash_0.wav"
needs_vosk = pytest.mark.skipif(not VOSK_MODEL.is_dir(), reason=f"vosk model not at {VOSK_MODEL}")
needs_clip = pytest.mark.skipif(not SWINGING_NO.is_file(), reason=f"speech commands dev clip not at {SWINGING_NO}")


def test_dither_of_reads_kaldis_option_and_defaults_to_kaldis_own() -> None:
    assert dither_of("--sample-frequency=16000\n--use-energy=false\n") == KALDI_DEFAULT_DITHER == 1.0
    assert dither_of("--dither=0.5\n") == 0.5
    assert dither_of("--dither=0.5\n--dither=0.0  # off\n") == 0.0  # the last one wins, as in Kaldi
    assert dither_of("# --dither=3\n--num-ceps=40\n") == 1.0  # a comment sets nothing


@pytest.mark.parametrize("text", ["--dither=lots\n", "--dither=-1\n", "--dither=nan\n"])
def test_a_dither_that_is_no_non_negative_number_is_refused_in_one_line(text: str) -> None:
    with pytest.raises(RecognizerError, match="--dither=") as caught:
        dither_of(text)
    assert "\n" not in str(caught.value)


def test_seeded_dither_adds_the_same_noise_however_the_audio_is_chunked() -> None:
    audio = (np.sin(np.arange(16000) / 7.0) * 3000).astype(np.int16)
    whole = SeededDither(1.0)(audio)
    chunked = SeededDither(1.0)
    assert b"".join(chunked(audio[k:k + 1600]) for k in range(0, len(audio), 1600)) == whole
    # an utterance starts from the seed: the next one gets the same noise, not the continuation
    assert SeededDither(1.0)(audio) == whole
    assert SeededDither(1.0, seed=1)(audio) != whole


def test_seeded_dither_is_noise_of_its_scale_and_stays_in_sixteen_bits() -> None:
    silence = np.zeros(100_000, dtype=np.int16)
    noise = np.frombuffer(SeededDither(2.0)(silence), dtype="<i2").astype(float)
    assert abs(noise.mean()) < 0.05 and 1.9 < noise.std() < 2.1
    loud = np.full(1000, 32767, dtype=np.int16)
    assert np.frombuffer(SeededDither(5.0)(loud), dtype="<i2").max() == 32767  # clipped, never wrapped
    assert SeededDither(0.0)(silence) == as_pcm16(silence)  # a model that turns it off gets none


def test_seeded_dither_refuses_what_vosk_cannot_take_as_as_pcm16_does() -> None:
    with pytest.raises(ValueError, match="int16"):
        SeededDither(1.0)(np.zeros(10, dtype=np.float32))
    with pytest.raises(ValueError, match="mono"):
        SeededDither(1.0)(np.zeros((10, 2), dtype=np.int16))


@needs_vosk
def test_the_model_loads_with_its_dither_off_leaving_its_folder_untouched(tmp_path: Path,
                                                                           monkeypatch: pytest.MonkeyPatch) -> None:
    before = {p: p.read_bytes() for p in (VOSK_MODEL / "conf").iterdir()}
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    loaded = load_without_dither(VOSK_MODEL)
    assert loaded.dither == 1.0  # the model's mfcc.conf sets none: Kaldi's default, now added by us
    assert {p: p.read_bytes() for p in (VOSK_MODEL / "conf").iterdir()} == before
    assert list(tmp_path.iterdir()) == []  # the overlay is gone once vosk has read it


def test_a_missing_model_is_one_clear_error() -> None:
    async def run() -> None:
        stt = VoskRecognizer("/nonexistent/vosk-model")
        try:
            await stt.transcribe(np.zeros(1600, dtype=np.int16), ["yes", "no"])
        finally:
            await stt.close()

    with pytest.raises(RecognizerError, match="^vosk could not load the model at /nonexistent/vosk-model: no such folder$"):
        asyncio.run(run())


def test_a_model_whose_config_sets_a_bad_dither_is_refused_naming_the_model(tmp_path: Path) -> None:
    (tmp_path / "conf").mkdir()
    (tmp_path / "conf" / "mfcc.conf").write_text("--sample-frequency=16000\n--dither=loud\n")
    with pytest.raises(RecognizerError, match=f"^vosk could not load the model at {tmp_path}: the model's feature "
                                              "config sets --dither='loud', not a number$"):
        load_without_dither(tmp_path)


@needs_vosk
@needs_clip
def test_the_same_answer_decodes_alike_whatever_was_decoded_before() -> None:
    """The swinging "no", decoded three times with other audio between: the same result each time."""
    no = read_wav(SWINGING_NO)
    other = read_wav(sorted((ROOT / "recordings" / "clean").glob("*.wav"))[0])
    phrases = ["yes", "no", "left", "right"]

    async def run() -> list[tuple[object, ...]]:
        stt = VoskRecognizer(VOSK_MODEL)
        try:
            seen = []
            for _ in range(3):
                r = await stt.transcribe(no, phrases)
                seen.append((r.text, r.confidence, r.rejected, r.decided_by,
                             tuple((a.text, a.confidence, a.source) for a in r.alternatives)))
                await stt.transcribe(other, phrases)
                await stt.transcribe(np.concatenate([other, no]), phrases)
            return seen
        finally:
            await stt.close()

    seen = asyncio.run(run())
    assert seen[0] == seen[1] == seen[2], seen
    assert any(0.0 < confidence < 1.0 for _, confidence, source in seen[0][4]
               if source == FREE_PASS)  # it was a posterior that can swing
