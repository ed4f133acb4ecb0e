"""The vosk tuning rule: vosk's decision settings chosen on the TUNING part only, from cached passes.

Why a rule in code: :class:`~speech.recognizers.vosk_decision.VoskDecision` holds thresholds, and
a threshold is only honest if it was chosen on voices it is not then reported on. This reads only
the tuning part of :mod:`speech.corpora` (people split by speaker, espeak-ng and flite), so it
cannot see a held-out clip. Each clip is decoded once by both passes, with the trailing silence
:meth:`~speech.recognizers.vosk_engine.VoskRecognizer.transcribe` adds (the grammar pass's N-best
and the free pass's word posteriors, vosk's JSON as it comes) and cached; every setting of the
grid is then replayed through :func:`~speech.recognizers.vosk_decision.decide`, the very rule the
engine runs, in milliseconds. The grammar's fillers are an axis too (:data:`FILLER_AXIS`: only
the grammar pass is decoded again per variant). :func:`choose` is the rule that picks the
shipped point; ``bench/tune_vosk.py`` is its command line (it exits 1 when the shipped settings
are not the rule's choice).

The cost, and why per population: the speech goals are stated per population (real people's
answers >= 97 %, synthetic voices' answers >= 98 %, non-answers taken as yes or no <= 0.5 %), so
the rule weighs each population's error rate against the rate its goal allows (:func:`cost`),
not raw clip counts: the many synthetic non-answers must not outweigh the fewer real people's
answers by their number. What the rule chose and what each choice traded, measured, and which
figures are optimistic and why, are in docs/speech-tuning.md.

The tuning part's synthetic families have answers only, so :func:`synthetic_non_answers` also
synthesises the Speech Commands words that answer nothing ("go", "down", "sheila", digits ...) in
three espeak-ng and the four flite voices, into a folder outside the checkout
(:data:`SYNTHETIC_DIR`): non-answers of the tuning families, which a rule against taking
non-answers can be measured on without a held-out speaker.
"""

from __future__ import annotations

import dataclasses
import itertools
import json
from collections import Counter
from fractions import Fraction
from pathlib import Path
from typing import Any

import numpy as np

from agent.disambiguation.channel import Question
from agent.disambiguation.intents import expected_phrases, understand
from speech import corpora
from speech.recognizers.base import (
    CHUNK_SAMPLES,
    END_SILENCE_S,
    FILLER_WORDS,
    with_end_of_utterance,
)
from speech.recognizers.vosk_decision import (
    Grammar,
    VoskDecision,
    decide,
    needs_free_pass,
)
from speech.recognizers.vosk_engine import MAX_ALTERNATIVES, VoskRecognizer
from speech.recognizers.vosk_model import DITHER_SEED
from speech.wav import SAMPLE_RATE_HZ, read_wav

#: The checkout: the recordings the tuning part reads are in it, the shared data beside it.
REPO = Path(__file__).resolve().parents[2]

#: The vosk model and the speech data sets, in ``shared/`` beside the checkout.
DEFAULT_VOSK = REPO.parent / "shared" / "models" / "vosk-model-small-en-us-0.15"
DATASETS = REPO.parent / "shared" / "datasets"
#: The question every clip is understood against (its answers are the grammar's phrases).
Q = Question("Is the banana to the left of the bowl?", "banana", ("banana_1",), ("banana_1", "banana_2"),
             "left_of", "bowl")
#: The intents that are answers: one of them for another is an answer taken wrongly.
ANSWER_INTENTS = ("yes", "no", "other", "left", "right")
#: The grid of :class:`VoskDecision`'s thresholds (``grammar_min_confidence``, ``free_min_confidence``,
#: ``free_veto_confidence``).
GRAMMAR_GRID = (0.0, 0.3, 0.35, 0.4, 0.45, 0.5, 0.6)
FREE_GRID = (0.4, 0.5, 0.55, 0.6, 0.7)
VETO_GRID = (None, 0.8, 0.9, 0.95, 0.99)
#: :attr:`VoskDecision.free_pass_max_rejection`: None (the free pass for every unsure clip) first,
#: then from the most conservative skip to the boldest.
SKIP_GRID = (None, 0.999, 0.99, 0.95, 0.9)
#: The rule's populations and the error rate each may have, from the speech goals: real people's
#: answers understood >= 97 % (a miss: an answer not taken, the question asked again), synthetic
#: voices' answers >= 98 %, and non-answers (people's and synthesised alike: the goal names no
#: speaker kind) taken as yes or no <= 0.5 %. An answer taken as ANOTHER answer makes the robot act
#: on what nobody said, as a non-answer taken as yes or no does: it gets that goal's 0.5 %. The
#: cost of a point is each population's error rate divided by its allowed rate, summed (see
#: :func:`cost`): a population weighs by its goal, not by how many clips it has.
MISS_ALLOWED = {"real people's answers": Fraction(3, 100), "synthetic voices' answers": Fraction(2, 100)}
ACT_ALLOWED = Fraction(5, 1000)
#: The rule's compute budget: the free pass (several times the grammar pass's time a clip) on at
#: most this share of the tuning clips, the share of clips the grammar alone is unsure of. Why a
#: budget: the veto needs the free pass beside every utterance, in step on the second core (at the
#: end it would miss the latency goal), which doubles the decoding of every answer and the held-out
#: test's time. Without the budget the rule would pick the veto: docs/speech-tuning.md has what it
#: would buy, to be said wherever the choice is quoted.
MAX_FREE_PASS_SHARE = 0.67
#: Free passes within this share of the clips of the fewest count as as few (see :func:`choose`).
FREE_PASS_TOLERANCE = 0.01
#: Extra grammar competitors tried (beside :data:`VOSK_FILLER_WORDS`): the confusable command
#: words not in it already ("down", "go", "on", "off", "up", "stop" are). No digits, no Speech
#: Commands word list: the whole of it as competitors lost a "right" to "five", and a person's
#: non-answer is not drawn from that list.
FILLER_AXIS: tuple[tuple[str, ...], ...] = ((), ("low",), ("now",), ("low", "now"))
#: The grammar fillers the axis extends: the generic list but "now" (the grammar the tuning cache
#: was decoded with; ``VOSK_FILLER_WORDS`` is these plus the chosen extra words).
BASE_FILLERS: tuple[str, ...] = tuple(w for w in FILLER_WORDS if w != "now")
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
        clips += [(c, condition) for c in corpora.recorded_clips(REPO / "recordings", (condition,)) if c.family != "noise"]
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

    model = recognizer.model_blocking()
    rec = vosk.KaldiRecognizer(model, float(SAMPLE_RATE_HZ), json.dumps(list(grammar.entries)))
    rec.SetMaxAlternatives(MAX_ALTERNATIVES)
    free = vosk.KaldiRecognizer(model, float(SAMPLE_RATE_HZ))
    free.SetWords(True)
    grammar_results, free_results = [], []
    for pcm in chunks(recognizer, clip.path):  # both passes hear the same noise, as in VoskStream
        if rec.AcceptWaveform(pcm):
            grammar_results.append(json.loads(rec.Result()))
        if free.AcceptWaveform(pcm):
            free_results.append(json.loads(free.Result()))
    grammar_results.append(json.loads(rec.FinalResult()))
    free_results.append(json.loads(free.FinalResult()))
    family = clip.family if condition == "clean" else f"{clip.family} {condition}"
    return {"path": str(clip.path), "family": family, "text": clip.text, "expected": list(clip.expected),
            "part": clip.part, "trailing_silence_s": END_SILENCE_S, "decoding": DECODING, "grammar": grammar_results,
            "free": free_results}


#: How the cached rows were decoded; rows decoded otherwise (vosk's own unseeded dither) are decoded again.
DECODING = f"dither seeded {DITHER_SEED}"


def decoded_alike(row: dict[str, Any]) -> bool:
    """Whether a cached row was decoded as :func:`decode_both` decodes now (end of utterance, dither)."""
    return row.get("trailing_silence_s") == END_SILENCE_S and row.get("decoding") == DECODING


def figures(rows: list[dict[str, Any]], grammar: Grammar, decision: VoskDecision) -> Counter[str]:
    """Per family: answers right, answers wrong (another answer), non-answers taken as yes/no."""
    out: Counter[str] = Counter()
    for row in rows:
        in_step = decision.free_veto_confidence is not None  # the free pass beside every clip
        run_free = in_step or needs_free_pass(row["grammar"], grammar, decision)
        out["free passes"] += run_free
        tally(out, row, understood(decide(row["grammar"], row["free"] if run_free else [], grammar, decision).text))
    return out


def tally(out: Counter[str], row: dict[str, Any], intent: str) -> None:
    """Count one clip's understood ``intent`` into ``out``, per family and per population (the
    counts :func:`cost` reads); :mod:`agent.tuning.second_opinion` counts the same way."""
    family = row["family"]
    if row["expected"]:
        population = "real people's answers" if family == "people" else "synthetic voices' answers"
        out[f"{family} answers"] += 1
        out[f"{family} right"] += intent in row["expected"]
        wrong = intent not in row["expected"] and intent in ANSWER_INTENTS
        out[f"{family} wrong"] += wrong
        out[population] += 1
        out[f"{population} wrong"] += wrong
        out[f"{population} missed"] += intent not in row["expected"] and not wrong
    else:
        out[f"{family} non-answers"] += 1
        taken = intent in ("yes", "no")
        out[f"{family} as yes/no"] += taken
        out["non-answers"] += 1
        out["non-answers as yes/no"] += taken


def cost(got: Counter[str]) -> Fraction:
    """The rule's cost of one point's :func:`figures`: per population, its error rate over the rate
    its goal allows (:data:`MISS_ALLOWED`, :data:`ACT_ALLOWED`), summed. Exact (fractions), so
    points with the same rates tie exactly."""
    total = Fraction(0)
    for population, allowed in MISS_ALLOWED.items():
        if got[population]:
            total += Fraction(got[f"{population} missed"], got[population]) / allowed
            total += Fraction(got[f"{population} wrong"], got[population]) / ACT_ALLOWED
    if got["non-answers"]:
        total += Fraction(got["non-answers as yes/no"], got["non-answers"]) / ACT_ALLOWED
    return total


_INTENTS: dict[str, str] = {}


def understood(text: str) -> str:
    """:func:`understand`'s intent for ``text`` (memoised: the grid replays the same few texts)."""
    if text not in _INTENTS:
        _INTENTS[text] = understand(text, Q).intent
    return _INTENTS[text]


Variants = dict[tuple[str, ...], tuple[Grammar, list[dict[str, Any]]]]


def grammar_variants(recognizer: VoskRecognizer, rows: list[dict[str, Any]], cache: Path) -> Variants:
    """Each :data:`FILLER_AXIS` grammar with the rows' grammar pass decoded against it (the free
    pass does not depend on the grammar: it is the rows'). Cached beside ``cache`` per variant."""
    import vosk

    model = recognizer.model_blocking()
    out: Variants = {}
    for extra in FILLER_AXIS:
        grammar = VoskRecognizer(recognizer.model_path, fillers=(*BASE_FILLERS, *extra)).grammar(
            tuple(expected_phrases(Q)))
        if not extra:
            out[extra] = (grammar, rows)
            continue
        path = cache.with_name(f"{cache.stem}-{'-'.join(extra)}{cache.suffix}")
        known = {r["path"]: r["grammar"] for r in json.loads(path.read_text(encoding="utf-8"))
                 if decoded_alike(r)} if path.is_file() else {}
        decoded = []
        for row in rows:
            if row["path"] not in known:
                rec = vosk.KaldiRecognizer(model, float(SAMPLE_RATE_HZ), json.dumps(list(grammar.entries)))
                rec.SetMaxAlternatives(MAX_ALTERNATIVES)
                results = []
                for pcm in chunks(recognizer, Path(row["path"])):
                    if rec.AcceptWaveform(pcm):
                        results.append(json.loads(rec.Result()))
                known[row["path"]] = [*results, json.loads(rec.FinalResult())]
            decoded.append({**row, "grammar": known[row["path"]]})
        path.write_text(json.dumps([{"path": r["path"], "trailing_silence_s": END_SILENCE_S, "decoding": DECODING,
                                     "grammar": r["grammar"]} for r in decoded]), encoding="utf-8")
        out[extra] = (grammar, decoded)
    return out


def chunks(recognizer: VoskRecognizer, path: Path) -> list[bytes]:
    """A clip as ``VoskRecognizer.transcribe`` gives it to vosk: with its end of utterance, in
    microphone chunks, and with the utterance's seeded dither."""
    audio = with_end_of_utterance(read_wav(path))
    dither = recognizer.utterance_dither()
    return [dither(audio[start:start + CHUNK_SAMPLES]) for start in range(0, len(audio), CHUNK_SAMPLES)]


def subset(variants: Variants, keep: Any) -> Variants:
    """The same variants with only the rows ``keep(row)`` is true for."""
    return {extra: (grammar, [r for r in rows if keep(r)]) for extra, (grammar, rows) in variants.items()}


Candidate = tuple[tuple[str, ...], VoskDecision]


def choose(variants: Variants, points: list[VoskDecision]) -> tuple[Candidate, list[Candidate]]:
    """The tuning rule, the same for the shipped settings and for each cross-validation fold.

    0. Only points within the compute budget (:data:`MAX_FREE_PASS_SHARE` of the clips get the
       free pass; the veto's in-step free pass counts on every clip).
    1. The least :func:`cost`: per population of ``rows`` (real people's answers, synthetic
       voices' answers, non-answers), its error rate over the rate its goal allows, summed.
    2. Among those, the fewest free passes, give or take :data:`FREE_PASS_TOLERANCE` of the clips
       (a difference of a few clips is no reason to be bolder).
    3. Among those, the point nearest the middle of the tied plateau (per threshold, the median of
       the tied points' values, distances in grid steps); the first of the grid on a tie.

    Every point is tried with every grammar of :data:`FILLER_AXIS` (``variants``); on a tie the
    first of that axis (the fewest extra fillers). Returns the chosen (extra fillers, point) and
    the tied set of step 2.
    """
    scored: list[tuple[Candidate, Counter[str]]] = []
    for extra, (grammar, rows) in variants.items():
        for point in points:
            if point.free_veto_confidence is not None and MAX_FREE_PASS_SHARE < 1:
                continue  # the veto's in-step free pass runs on every clip: over the budget
            got = figures(rows, grammar, point)
            if got["free passes"] <= MAX_FREE_PASS_SHARE * len(rows):
                scored.append(((extra, point), got))
    n_rows = len(next(iter(variants.values()))[1])
    least = min(cost(got) for _, got in scored)
    cheapest = [(c, got) for c, got in scored if cost(got) == least]
    fewest = min(got["free passes"] for _, got in cheapest)
    tied = [c for c, got in cheapest if got["free passes"] <= fewest + FREE_PASS_TOLERANCE * n_rows]

    def steps(value: float | None, axis: tuple[float | None, ...]) -> int:
        return axis.index(value)

    axes = {"grammar_min_confidence": GRAMMAR_GRID, "free_min_confidence": FREE_GRID,
            "free_veto_confidence": VETO_GRID, "free_pass_max_rejection": SKIP_GRID}
    middle = {name: float(np.median([steps(getattr(p, name), axis) for _, p in tied])) for name, axis in axes.items()}
    best = min(tied, key=lambda c: (FILLER_AXIS.index(c[0]),
                                    sum(abs(steps(getattr(c[1], n), axis) - middle[n]) for n, axis in axes.items())))
    return best, tied


def grid() -> list[VoskDecision]:
    """Every setting tried: the thresholds with each rule for recombinations and each free-pass veto,
    then, at the shipped thresholds, an unsure answer kept and a likelier recombination taken."""
    shipped = VoskDecision()
    out = [VoskDecision(g, f, False, False, agree, veto, skip) for g, f, agree, veto, skip
           in itertools.product(GRAMMAR_GRID, FREE_GRID, (False, True), VETO_GRID, SKIP_GRID)]
    for keep, likelier in ((True, False), (False, True), (True, True)):
        out.append(dataclasses.replace(shipped, keep_unsure=keep, likelier_recombination=likelier))
    return out
