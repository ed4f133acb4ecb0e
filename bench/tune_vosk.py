#!/usr/bin/env python3
"""Choose vosk's decision settings on the TUNING part only, by replaying cached passes.

Why a script: :class:`speech.recognizers.vosk_engine.VoskDecision` holds thresholds, and a
threshold is only honest if it was chosen on voices it is not then reported on. This script reads
only the tuning part of :mod:`speech.corpora` (people split by speaker, espeak-ng and flite), so it
cannot see a held-out clip. Each clip is decoded once by both passes, with the trailing silence
:meth:`~speech.recognizers.vosk_engine.VoskRecognizer.transcribe` adds (the grammar pass's N-best
and the free pass's word posteriors, vosk's JSON as it comes) and cached; every setting of the
grid is then replayed through :func:`~speech.recognizers.vosk_engine.decide`, the very rule the
engine runs, in milliseconds. The held-out figures come from ``bench/bench_speech.py``.

The tuning part's synthetic families have answers only, so ``--synthetic-non-answers`` (on by
default) also synthesises the Speech Commands words that answer nothing ("go", "down", "sheila",
digits ...) in three espeak-ng and the four flite voices, into a folder outside the checkout
(:data:`SYNTHETIC_DIR`): non-answers of the tuning families, which a rule against taking
non-answers can be measured on without a held-out speaker.

    .venv/bin/python bench/tune_vosk.py [--vosk-model DIR] [--cache FILE] [--no-synthetic-non-answers]
"""

from __future__ import annotations

import argparse
import dataclasses
import itertools
import json
import sys
from collections import Counter
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from agent.disambiguation.channel import Question  # noqa: E402
from agent.disambiguation.intents import expected_phrases, understand  # noqa: E402
from speech import corpora  # noqa: E402
from speech.recognizers.base import CHUNK_SAMPLES, as_pcm16  # noqa: E402
from speech.recognizers.vosk_engine import (  # noqa: E402
    MAX_ALTERNATIVES,
    TRAILING_SILENCE_S,
    Grammar,
    VoskDecision,
    VoskRecognizer,
    decide,
    grammar_is_sure,
)
from speech.wav import SAMPLE_RATE_HZ, read_wav  # noqa: E402

DEFAULT_VOSK = ROOT.parent / "shared" / "models" / "vosk-model-small-en-us-0.15"
DATASETS = ROOT.parent / "shared" / "datasets"
Q = Question("Is the banana to the left of the bowl?", "banana", ("banana_1",), ("banana_1", "banana_2"),
             "left_of", "bowl")
ANSWER_INTENTS = ("yes", "no", "other", "left", "right")
GRAMMAR_GRID = (0.0, 0.3, 0.35, 0.4, 0.45, 0.5, 0.6)
FREE_GRID = (0.4, 0.5, 0.55, 0.6, 0.7)
VETO_GRID = (None, 0.7, 0.8, 0.9, 0.95, 0.99)
#: Where the synthetic non-answers are made (never in the checkout: no speech files in the repo).
SYNTHETIC_DIR = Path("/tmp/clarify-bt-synthetic-non-answers")
#: Speech Commands words that answer nothing, spoken by the tuning synthesisers.
NON_ANSWER_WORDS = ("go", "on", "off", "up", "down", "stop", "bed", "bird", "cat", "dog", "happy", "house",
                    "marvin", "sheila", "tree", "wow", "zero", "one", "two", "three", "four", "five", "six",
                    "seven", "eight", "nine", "learn", "follow", "forward", "backward", "visual")
#: (family, voice, command with ``{out}`` and ``{text}``): tuning families only.
SYNTHETIC_VOICES = (
    *(("espeak-ng", v, ["espeak-ng", "-v", v, "-w", "{out}", "{text}"]) for v in ("en-us", "en-gb", "en-us+f3")),
    *(("flite", v, ["flite", "-voice", v, "-t", "{text}", "-o", "{out}"]) for v in ("kal", "slt", "rms", "awb")),
)


def tuning_clips() -> list[tuple[corpora.Clip, str]]:
    """The tuning part only, with each clip's condition: real people of the tuning half, and the
    espeak-ng and flite clips, clean and noisy."""
    clips = [(c, "clean") for c in corpora.people_clips(DATASETS)]
    for condition in ("clean", "noisy"):
        clips += [(c, condition) for c in corpora.recorded_clips(ROOT / "recordings", (condition,)) if c.family != "noise"]
    return [(c, condition) for c, condition in clips if c.part == corpora.TUNING]


def synthetic_non_answers(out_dir: Path = SYNTHETIC_DIR) -> list[corpora.Clip]:
    """Each of :data:`NON_ANSWER_WORDS` in each tuning synthesiser voice, made once into ``out_dir``."""
    import subprocess

    from speech.wav import read_wav_info, to_mono16k, write_wav

    clips = []
    for family, voice, command in SYNTHETIC_VOICES:
        for word in NON_ANSWER_WORDS:
            path = out_dir / f"{family}-{voice.replace('+', '-')}" / f"{word}.wav"
            if not path.is_file():
                path.parent.mkdir(parents=True, exist_ok=True)
                raw = path.with_suffix(".raw.wav")
                subprocess.run([str(raw) if a == "{out}" else word if a == "{text}" else a for a in command],
                               check=True, capture_output=True, timeout=60)
                samples, rate, _ = read_wav_info(raw)
                pad = np.zeros(int(0.3 * SAMPLE_RATE_HZ), dtype=np.int16)
                write_wav(path, np.concatenate([pad, to_mono16k(samples, rate), pad]))
                raw.unlink()
            clips.append(corpora.Clip(path=path, family=family, voice=voice, text=word, expected=(),
                                      part=corpora.family_part(family), source="synthesised"))
    assert all(c.part == corpora.TUNING for c in clips)
    return clips


def decode_both(recognizer: VoskRecognizer, grammar: Grammar, clip: corpora.Clip, condition: str) -> dict[str, Any]:
    """Both passes' segment results for one clip, fed in 0.1 s chunks as a microphone delivers them."""
    import vosk

    model = recognizer._model_blocking()
    rec = vosk.KaldiRecognizer(model, float(SAMPLE_RATE_HZ), json.dumps(list(grammar.entries)))
    rec.SetMaxAlternatives(MAX_ALTERNATIVES)
    free = vosk.KaldiRecognizer(model, float(SAMPLE_RATE_HZ))
    free.SetWords(True)
    audio = read_wav(clip.path)  # with the end of utterance VoskRecognizer.transcribe gives a recording
    audio = np.concatenate([audio, np.zeros(int(TRAILING_SILENCE_S * SAMPLE_RATE_HZ), dtype=np.int16)])
    grammar_results, free_results = [], []
    for start in range(0, len(audio), CHUNK_SAMPLES):
        pcm = as_pcm16(audio[start:start + CHUNK_SAMPLES])
        if rec.AcceptWaveform(pcm):
            grammar_results.append(json.loads(rec.Result()))
        if free.AcceptWaveform(pcm):
            free_results.append(json.loads(free.Result()))
    grammar_results.append(json.loads(rec.FinalResult()))
    free_results.append(json.loads(free.FinalResult()))
    family = clip.family if condition == "clean" else f"{clip.family} {condition}"
    return {"path": str(clip.path), "family": family, "text": clip.text, "expected": list(clip.expected),
            "part": clip.part, "trailing_silence_s": TRAILING_SILENCE_S, "grammar": grammar_results, "free": free_results}


def figures(rows: list[dict[str, Any]], grammar: Grammar, decision: VoskDecision) -> Counter[str]:
    """Per family: answers right, answers wrong (another answer), non-answers taken as yes/no."""
    out: Counter[str] = Counter()
    for row in rows:
        free = [] if grammar_is_sure(row["grammar"], grammar, decision) else row["free"]
        intent = understand(decide(row["grammar"], free, grammar, decision).text, Q).intent
        family = row["family"]
        if row["expected"]:
            out[f"{family} answers"] += 1
            out[f"{family} right"] += intent in row["expected"]
            out[f"{family} wrong"] += intent not in row["expected"] and intent in ANSWER_INTENTS
        else:
            out[f"{family} non-answers"] += 1
            out[f"{family} as yes/no"] += intent in ("yes", "no")
    return out


def grid() -> list[VoskDecision]:
    """Every setting tried: the thresholds with each rule for recombinations and each free-pass veto,
    then, at the shipped thresholds, an unsure answer kept and a likelier recombination taken."""
    shipped = VoskDecision()
    out = [VoskDecision(g, f, False, False, agree, veto) for g, f, agree, veto
           in itertools.product(GRAMMAR_GRID, FREE_GRID, (False, True), VETO_GRID)]
    for keep, likelier in ((True, False), (False, True), (True, True)):
        out.append(dataclasses.replace(shipped, keep_unsure=keep, likelier_recombination=likelier))
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vosk-model", type=Path, default=DEFAULT_VOSK)
    parser.add_argument("--cache", type=Path, default=Path("/tmp/clarify-bt-vosk-tuning.json"),
                        help="where both passes' results of the tuning part are kept between runs")
    parser.add_argument("--no-synthetic-non-answers", dest="synthetic_non_answers", action="store_false",
                        help="leave out the non-answer words synthesised by espeak-ng and flite")
    args = parser.parse_args()
    if not args.vosk_model.is_dir():
        print(f"tune_vosk: no vosk model at {args.vosk_model} (use --vosk-model)", file=sys.stderr)
        return 2
    recognizer = VoskRecognizer(args.vosk_model)
    grammar = recognizer.grammar(tuple(expected_phrases(Q)))
    clips = tuning_clips()
    if args.synthetic_non_answers:
        clips += [(c, "clean") for c in synthetic_non_answers()]
    cached: dict[str, dict[str, Any]] = {}
    if args.cache.is_file():  # clips decoded before, with this end of utterance
        cached = {r["path"]: r for r in json.loads(args.cache.read_text(encoding="utf-8"))
                  if r.get("trailing_silence_s") == TRAILING_SILENCE_S and r.get("part") == corpora.TUNING}
    rows = [cached.get(str(c.path)) or decode_both(recognizer, grammar, c, condition) for c, condition in clips]
    args.cache.write_text(json.dumps(rows), encoding="utf-8")
    families = sorted({r["family"] for r in rows})
    header = ["grammar min", "free min", "unsure kept", "likelier recombination", "recombination agreement",
              "free veto"]
    first = figures(rows, grammar, VoskDecision())
    for family in families:
        if first[f"{family} answers"]:
            header += [f"{family} right", f"{family} wrong"]
        if first[f"{family} non-answers"]:
            header.append(f"{family} non-answers as yes/no")
    print("| " + " | ".join(header) + " |\n|" + "---|" * len(header))
    for decision in grid():
        got = figures(rows, grammar, decision)
        cells = [f"{decision.grammar_min_confidence:.2f}", f"{decision.free_min_confidence:.2f}",
                 *("yes" if flag else "no" for flag in (decision.keep_unsure, decision.likelier_recombination,
                                                         decision.recombination_agreement)),
                 "-" if decision.free_veto_confidence is None else f"{decision.free_veto_confidence:.2f}"]
        for family in families:
            if first[f"{family} answers"]:
                cells += [f"{got[family + ' right']}/{got[family + ' answers']}", str(got[family + " wrong"])]
            if first[f"{family} non-answers"]:
                cells.append(f"{got[family + ' as yes/no']}/{got[family + ' non-answers']}")
        print("| " + " | ".join(cells) + " |")
    default = VoskDecision()
    print(f"\nshipped: {default}; {len(rows)} tuning clips")
    return 0


if __name__ == "__main__":
    sys.exit(main())
