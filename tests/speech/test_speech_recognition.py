"""Recognisers on the committed recordings and on real human words (Speech Commands sample).

Accuracy is of the *intent* (agent.disambiguation.intents.understand of the recognised text), per engine, with
each clip decoded the way the dialogue decodes an answer: against the grammar of the question it
answers (``expected_phrases(Q)``; the recordings answer "Is the banana to the left of the bowl?").
Per-voice figures over every espeak-ng voice: ``bench/bench_speech.py`` and the slow sweep in
``tests/test_speech_voices.py``.
"""

from __future__ import annotations

import asyncio
import csv
import time
from pathlib import Path

import pytest

from agent.disambiguation.channel import Question
from agent.disambiguation.intents import expected_phrases, understand
from speech.recognizers import make_recognizer
from speech.wav import read_wav

ROOT = Path(__file__).resolve().parents[2]
SHARED = Path(__file__).parents[2].parent / "shared"
VOSK_MODEL = SHARED / "models" / "vosk-model-small-en-us-0.15"
COMMANDS = SHARED / "datasets" / "speech-commands-sample"
needs_vosk = pytest.mark.skipif(not VOSK_MODEL.is_dir(), reason=f"vosk model not at {VOSK_MODEL}")
needs_commands = pytest.mark.skipif(not COMMANDS.is_dir(), reason=f"speech commands sample not at {COMMANDS}")

Q = Question("Is the banana to the left of the bowl?", "banana", ("banana_1",), ("banana_1", "banana_2"),
             "left_of", "bowl")


def _manifest(condition: str, synthesiser: str | None = None) -> list[dict[str, str]]:
    """Rows of one condition; ``synthesiser`` "espeak-ng", "flite" or "festival" narrows them."""
    with open(ROOT / "recordings" / "manifest.csv", encoding="utf-8") as handle:
        rows = [r for r in csv.DictReader(handle) if r["condition"] == condition]
    if synthesiser is not None:
        rows = [r for r in rows if _synthesiser(r) == synthesiser]
    return rows


def _synthesiser(row: dict[str, str]) -> str:
    return row["voice"].split("/")[0] if row["voice"].startswith(("flite/", "festival/")) else "espeak-ng"


def _intents(engine: str, files: list[Path]) -> list[tuple[str, str]]:
    async def run() -> list[tuple[str, str]]:
        stt = make_recognizer(engine, VOSK_MODEL if engine == "vosk" else None)
        try:
            out = []
            for f in files:
                r = await stt.transcribe(read_wav(f), expected_phrases(Q))
                out.append((r.text, understand(r.text, Q).intent))
            return out
        finally:
            await stt.close()
    return asyncio.run(run())


def _wrong(engine: str, rows: list[dict[str, str]]) -> list[tuple[str, str, str]]:
    """(file, meant, understood) for each manifest row ``engine`` understands otherwise."""
    got = _intents(engine, [ROOT / "recordings" / r["file"] for r in rows])
    return [(r["file"], r["intent"], g[1]) for r, g in zip(rows, got) if g[1] != r["intent"]]


def _accuracy(engine: str, condition: str, synthesiser: str | None = None) -> tuple[float, list[tuple[str, str, str]]]:
    rows = _manifest(condition, synthesiser)
    wrong = _wrong(engine, rows)
    return 1 - len(wrong) / len(rows), wrong


def test_manifest_lists_every_committed_wav() -> None:
    listed = {r["file"] for c in ("clean", "noisy", "silence", "noise") for r in _manifest(c)}
    on_disk = {str(p.relative_to(ROOT / "recordings")) for p in (ROOT / "recordings").rglob("*.wav")}
    assert listed == on_disk
    assert {"yes", "no", "other", "left", "right", "unknown", "repeat", "none"} <= {
        r["intent"] for c in ("clean", "noisy", "silence") for r in _manifest(c)}


@needs_vosk
def test_vosk_clean_speech_meets_the_98_percent_goal() -> None:
    accuracy, wrong = _accuracy("vosk", "clean")
    assert accuracy >= 0.98, wrong  # measured 63/63 (espeak-ng 36/36, flite 18/18, festival 9/9)


@needs_vosk
def test_vosk_noisy_speech_intent_accuracy() -> None:
    accuracy, wrong = _accuracy("vosk", "noisy", "espeak-ng")
    assert accuracy >= 0.90, wrong  # measured 17/18 (one 10 dB SNR clip heard as "the one")
    accuracy, wrong = _accuracy("vosk", "noisy", "flite")
    assert accuracy >= 0.70, wrong  # measured 9/12: three of the six 10 dB SNR clips heard as nothing useful


@pytest.mark.slow
def test_pocketsphinx_clean_speech_intent_accuracy() -> None:
    # Goal 95% reached: 61/63 (97%) over all clean clips, espeak-ng 35/36 (97%), flite 17/18,
    # festival 9/9 (docs/speech-tuning.md: what the settings changed). Left: en-gb-x-rp "nope" and
    # flite awb "correct" lost to fillers. The
    # broader per-voice sweep (tests/test_speech_voices.py) is at 129/144.
    rows = _manifest("clean")
    wrong = _wrong("pocketsphinx", rows)  # decoded once for both checks
    assert 1 - len(wrong) / len(rows) >= 0.95, wrong
    espeak = {r["file"] for r in rows if _synthesiser(r) == "espeak-ng"}
    espeak_wrong = [w for w in wrong if w[0] in espeak]
    assert 1 - len(espeak_wrong) / len(espeak) >= 0.95, espeak_wrong


def test_pocketsphinx_result_does_not_depend_on_what_was_decoded_before() -> None:
    # One decoder serves every utterance; were its live cepstral mean carried over, a clip's result
    # would depend on the clips before it. Each utterance starts afresh.
    files = [ROOT / "recordings" / r["file"] for r in _manifest("clean")[:24]]
    forward = _intents("pocketsphinx", files)
    backward = _intents("pocketsphinx", files[::-1])[::-1]
    assert forward == backward


def test_pocketsphinx_rejects_a_malformed_cepstral_mean_prior() -> None:
    from speech.errors import RecognizerError
    from speech.recognizers.pocketsphinx_engine import PocketSphinxRecognizer

    with pytest.raises(RecognizerError, match="13 comma-separated"):
        PocketSphinxRecognizer(cmn_prior="40,3,-1")


def test_noise_floor_is_faint_and_the_same_however_the_audio_is_chunked() -> None:
    import numpy as np

    from speech.recognizers.noise_floor import NoiseFloor

    audio = read_wav(ROOT / "recordings" / "clean" / "yes__gmw-en-us-160.wav")
    whole = NoiseFloor(-60.0)(audio)
    floor = NoiseFloor(-60.0)
    pieces = np.concatenate([floor(audio[i:i + 1000]) for i in range(0, len(audio), 1000)])
    assert np.array_equal(whole, pieces)
    added = whole.astype(float) - audio
    assert 20 < np.sqrt(np.mean(added**2)) < 45  # -60 dBFS is an RMS of about 33 (full scale 32768)
    assert whole.dtype == np.int16 and not np.array_equal(whole, audio)
    with pytest.raises(ValueError, match="outside"):
        NoiseFloor(0.0)


@pytest.mark.parametrize("engine", [pytest.param("vosk", marks=needs_vosk), "pocketsphinx"])
def test_silence_and_noise_are_heard_as_nothing(engine: str) -> None:
    rows = _manifest("silence") + _manifest("noise")
    got = _intents(engine, [ROOT / "recordings" / r["file"] for r in rows])
    assert [g[1] for g in got] == ["none"] * len(rows), list(zip([r["file"] for r in rows], got))


def _commands(words: tuple[str, ...]) -> list[tuple[str, Path]]:
    return [(w, f) for w in words for f in sorted((COMMANDS / w).glob("*.wav"))]


NON_ANSWERS = ("go", "on", "off", "up", "down", "stop", "bed", "bird", "wow", "tree")


@needs_commands
@pytest.mark.parametrize("engine", [pytest.param("vosk", marks=needs_vosk),
                                    pytest.param("pocketsphinx", marks=pytest.mark.slow)])
def test_human_non_answers_never_come_out_as_yes_or_no(engine: str) -> None:
    items = _commands(NON_ANSWERS)
    if engine == "vosk":  # the fast part: 3 clips a word (100 took 80 s); the held-out test takes the rest
        items = [item for word in NON_ANSWERS for item in [i for i in items if i[0] == word][:3]]
    got = _intents(engine, [f for _, f in items])
    false = [(w, f.name, g) for (w, f), g in zip(items, got) if g[1] in ("yes", "no")]
    # measured 0/100 for both. One "down" (563aa4e6_nohash_2) is a close call: pocketsphinx rejects
    # it only with its cepstral mean prior (CMN_PRIOR); its free LM decoding and a phone loop hear
    # "no"/"N OW" too.
    assert not false


@needs_commands
@needs_vosk
def test_vosk_human_yes_no_left_right() -> None:
    items = _commands(("yes", "no", "left", "right"))
    got = _intents("vosk", [f for _, f in items])
    ok = sum(g[1] == w or (w == "right" and g[1] == "yes") for (w, _), g in zip(items, got))
    assert ok / len(items) >= 0.9, [(w, f.name, g) for (w, f), g in zip(items, got)]  # measured 37/40


@pytest.mark.parametrize("engine", [pytest.param("vosk", marks=needs_vosk), "pocketsphinx"])
def test_event_loop_keeps_ticking_while_recognising(engine: str) -> None:
    audio = read_wav(ROOT / "recordings" / "clean" / "no-the-other-one__en-029-165.wav")
    import numpy as np
    long_audio = np.concatenate([audio] * 6)

    async def run() -> tuple[int, float]:
        stt = make_recognizer(engine, VOSK_MODEL if engine == "vosk" else None)
        await stt.load()  # type: ignore[attr-defined]
        ticks = 0
        worst = 0.0

        async def ticker() -> None:
            nonlocal ticks, worst
            loop = asyncio.get_running_loop()
            while True:
                before = loop.time()
                await asyncio.sleep(0.005)
                worst = max(worst, loop.time() - before - 0.005)
                ticks += 1

        task = asyncio.create_task(ticker())
        began = time.perf_counter()
        await stt.transcribe(long_audio, expected_phrases(Q))
        spent = time.perf_counter() - began
        task.cancel()
        await stt.close()
        return ticks, spent

    ticks, spent = asyncio.run(run())
    assert ticks >= max(3, int(spent / 0.005 * 0.2)), (ticks, spent)  # the loop ran during decoding


@needs_vosk
def test_with_the_free_veto_the_free_pass_decodes_in_step_beside_every_answer() -> None:
    from speech.recognizers.base import FREE_PASS, GRAMMAR_PASS
    from speech.recognizers.vosk_decision import VoskDecision
    from speech.recognizers.vosk_engine import VoskRecognizer

    audio = read_wav(ROOT / "recordings" / "clean" / "yes__gmw-en-us-160.wav")

    async def run() -> list[tuple[str, str, tuple[str, ...]]]:
        out = []
        for decision in (VoskDecision(), VoskDecision(free_veto_confidence=0.95)):
            stt = VoskRecognizer(VOSK_MODEL, decision=decision)
            try:
                got = await stt.transcribe(audio, expected_phrases(Q))
                out.append((got.text, got.decided_by, tuple(h.source for h in got.alternatives)))
            finally:
                await stt.close()
        return out

    shipped, veto = asyncio.run(run())
    assert shipped[:2] == veto[:2] == ("yes", GRAMMAR_PASS)
    assert FREE_PASS not in shipped[2]  # a sure answer needs no free pass
    assert FREE_PASS in veto[2]  # the free pass heard it too, beside the grammar
