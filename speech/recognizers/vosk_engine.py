"""Vosk (Kaldi) recognition with a runtime grammar of the expected answers plus ``[unk]``.

Why a grammar: the small English model decoding freely turns a short, clipped "no" into "know",
"now" or "go". With the question's answer phrases as the grammar (vosk compiles them into a word
bigram over the model's dynamic graph ``HCLr.fst``/``Gr.fst``), the search is restricted to what
a person can answer, and ``[unk]`` soaks up everything else so that "go" or "bird" comes out as
*rejected*, not as the closest answer. ``[unk]`` alone is weak against short words ("go" → "know"),
so the grammar also lists :data:`speech.recognizers.base.FILLER_WORDS`, frequent words that answer
nothing; hearing only those is a rejection too. Words the model does not know are dropped from the grammar
here (vosk would drop them with a warning) so a phrase never silently turns into a shorter one.

Why a second, free-vocabulary pass after the grammar: a grammar forced to choose between its
phrases and its fillers throws away what the whole model hears. Real people's answers the grammar
rejected ("yes" lost to ``[unk]``, "no" read as the filler "now") were often heard plainly by free
decoding. When the grammar finds no answer (and is not near certain that nothing was answered:
:attr:`VoskDecision.free_pass_max_rejection`, which spares most non-answers the 0.36 s the free
pass costs), the utterance's audio is decoded once more without a grammar (see :class:`VoskStream`
for why not in step), and :func:`decide` takes an answer the free pass heard with a high enough
word posterior (:class:`VoskDecision`). Homophones ("know" for "no") are normalised in both
passes, and readings of one answer pool their posterior. A grammar reading that is no phrase (a recombination of the
bigram the grammar compiles to: "sure" out of "i'm not sure", for a "sheila") is taken only when
the free pass heard one of its words. The result says which pass decided and carries every pass's
readings (``Recognition.alternatives``), so ``transcribe --json`` can show why an answer was not
taken. Every threshold and word list here was chosen on the tuning part of
:mod:`speech.corpora` by the rule of ``bench/tune_vosk.py`` (which prints its grid and choice) and
is reported on the held-out part (``bench/bench_speech.py``).

Model loading (~0.3 s, 70 MB) and every ``AcceptWaveform`` run on the engine's worker thread. The
model is loaded with Kaldi's dither off and each utterance gets it from a fixed seed instead
(:mod:`speech.recognizers.vosk_model`), so the same audio always decodes alike.
"""

from __future__ import annotations

import asyncio
import json
import logging
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from core.worker import SingleThreadWorker
from speech.errors import RecognizerError
from speech.recognizers.base import (
    CHUNK_SAMPLES,
    FILLER_WORDS,
    FREE_PASS,
    GRAMMAR_PASS,
    HOMOPHONES,
    Hypothesis,
    Recognition,
    answer_in,
    as_pcm16,
    grammar_phrases,
    transcribe_by_stream,
    with_end_of_utterance,
)
from speech.recognizers.vosk_model import SeededDither, load_without_dither
from speech.wav import SAMPLE_RATE_HZ

log = logging.getLogger(__name__)

UNK = "[unk]"


#: N-best hypotheses asked of vosk per segment (see :func:`choose_hypothesis`).
MAX_ALTERNATIVES = 10

#: The rejection words vosk's grammar gets: the generic list, "now" moved to the end, and "low".
#: Chosen by ``bench/tune_vosk.py``'s rule (its ``FILLER_AXIS``: none, "low", "now", both, on
#: the tuning part only) together with :class:`VoskDecision`. The trade it made: with both, the
#: tuning people's answers 102/111 against 105/111 without (a real "no" the grammar now reads as
#: the filler "now", 3 of them), for 3 fewer synthetic non-answers taken as yes/no (4/217
#: against 7/217). The rule weighs each population's error rate against its goal in issue 15
#: (real people's answers 3 %, synthetic answers 2 %, non-answers as yes/no 0.5 %), not raw clip
#: counts, and still makes this trade: the non-answer goal is six times stricter. (The rule
#: before, every clip alike, chose the same.)
VOSK_FILLER_WORDS: tuple[str, ...] = (*(w for w in FILLER_WORDS if w != "now"), "low", "now")


@dataclass(frozen=True)
class Grammar:
    """One turn's grammar: the list vosk compiles, and what its phrases and fillers are."""

    entries: tuple[str, ...]  #: phrases, fillers and ``[unk]``, as given to ``KaldiRecognizer``
    phrases: frozenset[str]  #: the answer phrases (exact word sequences)
    fillers: frozenset[str]  #: words that answer nothing (a hit is a rejection)

    def well_formed(self, words: Sequence[str]) -> bool:
        """An exact answer phrase, or nothing but fillers and ``[unk]`` (a rejection)."""
        if not words:
            return True
        if " ".join(words) in self.phrases:
            return True
        return all(w == UNK or w in self.fillers for w in words)

    def phrase_key(self, words: Sequence[str]) -> tuple[str, ...] | None:
        """The reading ``words`` counts as: itself when well formed, the phrase it spells with
        homophones ("know" → "no"), or None for a recombination no phrase allows."""
        if self.well_formed(words):
            return tuple(words)
        spelled = tuple(HOMOPHONES.get(w, w) for w in words)
        return spelled if " ".join(spelled) in self.phrases else None

    def recombined(self, words: Sequence[str]) -> bool:
        """True for a reading that is no phrase, no homophone spelling of one and no rejection."""
        return bool(words) and self.phrase_key(words) is None


def choose_hypothesis(alternatives: Sequence[dict[str, Any]], grammar: Grammar | None,
                      likelier_recombination: bool = False) -> tuple[list[str], float]:
    """The words of the best *well-formed* hypothesis of vosk's N-best list, and its posterior.

    Why: vosk compiles the grammar into a word bigram with backoff, so its best path may be a
    recombination no phrase allows ("that one on the left", "the not that one"). Taking the first
    hypothesis that is an exact phrase (or a pure rejection) restores the grammar as written, and
    readings of one phrase spelled with homophones (:data:`HOMOPHONES`: "know" for "no") count as
    that phrase. The confidence is the reading's pooled posterior among *all* N-best hypotheses
    (1.0 when it has no rival), so rivals that are no phrase still make it unsure. With no
    well-formed hypothesis (or no grammar) the top one is taken as it is, with its posterior:
    :func:`agent.disambiguation.intents.understand` reads recombinations ("yes it in", "that one on
    the right"); making them never sure lost 4 of the tuning part's 30 noisy espeak-ng and flite
    answers and took 2 "the one on the right" as "right" from the free pass.

    ``likelier_recombination``: a top reading that is no phrase ("the left" 0.83) is taken over
    the best phrase when it is the likelier (the phrase "left" 0.17, which alone is unsure);
    see :attr:`VoskDecision.likelier_recombination`.
    """
    if not alternatives:
        return [], 0.0
    scored = [(str(a.get("text", "")).split(), float(a.get("confidence", 0.0))) for a in alternatives]
    if grammar is None:
        return scored[0][0], 1.0 if len(scored) == 1 else _posterior(scored, 0)
    # Readings that are the same answer pool their posterior: "know" alone is no phrase but the
    # homophone of "no", and "no" 0.26 + "know" 0.26 beat the filler "now" 0.48 (a real "no").
    groups: dict[tuple[str, ...], float] = {}
    for index, (words, _) in enumerate(scored):
        key = grammar.phrase_key(words)
        if key is not None:
            groups[key] = groups.get(key, 0.0) + _posterior(scored, index)
    top_words, top_posterior = scored[0][0], _posterior(scored, 0)
    if not groups:  # a recombination no phrase allows ("yes it in"): the top one, for understand()
        return top_words, top_posterior
    best = max(groups, key=lambda k: groups[k])  # first-best wins a tie (dicts keep insertion order)
    if likelier_recombination and grammar.phrase_key(top_words) is None and top_posterior > groups[best]:
        return top_words, top_posterior
    return list(best), groups[best]


def _posterior(scored: Sequence[tuple[list[str], float]], index: int) -> float:
    """Softmax of the hypotheses' total scores (natural-log likelihoods) at ``index``."""
    best = max(c for _, c in scored)
    weights = [np.exp(c - best) for _, c in scored]
    return float(weights[index] / sum(weights))


@dataclass(frozen=True)
class Segment:
    """The grammar pass's reading of one segment (vosk closes one at each inner pause)."""

    text: str  #: the answer words (fillers and ``[unk]`` dropped); "" for none
    confidence: float  #: the reading's pooled posterior (0 when no answer words)
    rejected: bool  #: speech heard, but only fillers or ``[unk]``
    recombined: bool = False  #: the reading is no phrase of the grammar ("sure" out of "i'm not sure")


def _final(result: dict[str, Any], grammar: Grammar | None, decision: VoskDecision | None = None) -> Segment:
    """The reading of one finished segment (vosk's JSON, parsed)."""
    if "alternatives" in result:
        likelier = decision is not None and decision.likelier_recombination
        words, confidence = choose_hypothesis(result["alternatives"], grammar, likelier)
    else:
        words = str(result.get("text", "")).split()
        confidence = 1.0 if words else 0.0
    fillers = grammar.fillers if grammar is not None else frozenset()
    kept = [w for w in words if w != UNK and w not in fillers]
    rejected = bool(words) and not kept
    recombined = grammar is not None and bool(kept) and grammar.recombined(words)
    return Segment(" ".join(kept), confidence if kept else 0.0, rejected, recombined)


def _partial_text(result_json: str, grammar: Grammar | None) -> str:
    fillers = grammar.fillers if grammar is not None else frozenset()
    words = str(json.loads(result_json).get("partial", "")).split()
    return " ".join(w for w in words if w != UNK and w not in fillers)


@dataclass(frozen=True)
class VoskDecision:
    """When the grammar pass's reading is taken, and when the free pass's (see the module docstring).

    Chosen on the tuning part of :mod:`speech.corpora` only (``bench/bench_speech.py`` prints both
    parts; ``bench/tune_vosk.py`` replays the tuning part's cached passes through :func:`decide`).
    """

    #: Per-word posterior (the reading's pooled posterior to the power 1/words, so a five-word
    #: phrase with many near-identical rivals is not unsure for its length) a grammar answer needs
    #: to be taken without the free pass's answer. Below it the free pass decides; when it hears no
    #: sure answer, nothing is taken (a rejection: the dialogue asks again). 0.35: with the fillers of
    #: :data:`VOSK_FILLER_WORDS`, the middle of the tuning plateau 0.3-0.4 that ``bench/tune_vosk.py``'s
    #: rule finds (552 tuning clips: people, espeak-ng and flite, their synthetic non-answers).
    grammar_min_confidence: float = 0.35
    #: Word posterior a free-pass answer needs to be taken when the grammar is not sure: 0.5, the
    #: middle of the tuning plateau 0.4-0.6 the rule finds.
    free_min_confidence: float = 0.5
    #: Keep an unsure grammar answer when the free pass has no sure one (True: the rule before the
    #: threshold). False: reject it; on the tuning part keeping it only added non-answers as yes/no
    #: (a real "down" as "no", 5 synthetic ones).
    keep_unsure: bool = False
    #: Take a grammar reading that is no phrase ("the left" 0.83) over the best phrase when it is
    #: the likelier (the phrase "left" 0.17 alone is unsure). Off: on the tuning part it lost a
    #: clean and a noisy espeak-ng answer and took 4 more synthetic non-answers as yes/no.
    likelier_recombination: bool = False
    #: A grammar reading that is no phrase (a recombination of the bigram the grammar compiles to:
    #: "sure" out of "i'm not sure") is not taken on its posterior alone: the free pass runs, and
    #: the reading is taken only when the free pass heard one of its words (homophones normalised).
    #: On: on the tuning part no answer lost, and 2 synthetic non-answers fewer taken as yes/no.
    recombination_agreement: bool = True
    #: When set, the free pass runs beside every grammar answer (in step, see :class:`VoskStream`),
    #: and a sure grammar answer is not taken when the free pass heard at least as many words, none
    #: of them the answer's or any answer, with a mean word posterior at least this ("follow" read
    #: as "nope" by the grammar, heard plainly by free decoding). None (shipped): the free pass runs
    #: only when the grammar is unsure. Outside ``bench/tune_vosk.py``'s compute budget (the free
    #: pass on every utterance); without the budget its rule would pick 0.9 (fewer synthetic
    #: non-answers taken). A session once switched it off after seeing it lose 6 of 138 held-out
    #: answers: the budget was set with that known, so the held-out figures are optimistic there.
    free_veto_confidence: float | None = None
    #: When set, the free pass is skipped when the grammar pass is this sure the utterance is no
    #: answer: every segment that heard speech gives at least this pooled posterior to readings
    #: of nothing but fillers and ``[unk]`` (:func:`rejection_posterior`). Why: the free pass costs
    #: 0.36 s a clip against the grammar's 0.05 s (issue 17), and every non-answer got it; it also
    #: acts as a margin, since a free-pass answer needs the grammar to give the answer side at
    #: least ``1 - this``. Chosen by ``bench/tune_vosk.py``'s rule on the tuning part (the grid
    #: point within a compute budget with the least cost, then the fewest free passes): 0.99 (0.9
    #: to 0.999 tie on cost; the free pass on 111 of the 552 tuning clips instead of 365).
    free_pass_max_rejection: float | None = 0.99


def _grammar_hypotheses(result: dict[str, Any], grammar: Grammar) -> list[Hypothesis]:
    scored = [(str(a.get("text", "")).split(), float(a.get("confidence", 0.0))) for a in result.get("alternatives", [])]
    return [Hypothesis(text=" ".join(w), confidence=_posterior(scored, i), source=GRAMMAR_PASS,
                       answer=" ".join(w) if " ".join(w) in grammar.phrases else "")
            for i, (w, _) in enumerate(scored)]


def decide(grammar_results: Sequence[dict[str, Any]], free_results: Sequence[dict[str, Any]],
           grammar: Grammar | None, decision: VoskDecision, model: str = "", audio_s: float = 0.0) -> Recognition:
    """The utterance's :class:`Recognition` from both passes' segment results (vosk's JSON, parsed).

    A pure function of what vosk returned, so the benchmark can replay cached results through the
    very rule the engine uses. The grammar's reading is taken when it is an answer and sure enough
    (and, for a recombination, borne out by the free pass; with the veto on, not contradicted by
    it); otherwise an answer the free pass heard (homophones normalised, :func:`answer_in`) when
    its words' posterior is high enough; otherwise the grammar's unsure reading, or nothing.
    """
    skip = decision.free_pass_max_rejection
    if grammar is not None and free_results and skip is not None and rejection_posterior(grammar_results, grammar) >= skip:
        free_results = []  # the in-step free pass (the veto) of a sure rejection: as if it had not run
    free_words = [(str(w.get("word", "")), float(w.get("conf", 0.0))) for r in free_results for w in r.get("result", [])]
    free_text = " ".join(w for w, _ in free_words)
    common: dict[str, Any] = dict(engine="vosk", audio_s=audio_s, model=model)
    if grammar is None:  # free vocabulary only
        confidence = float(np.mean([c for _, c in free_words])) if free_words else 0.0
        free_alt = (Hypothesis(text=free_text, confidence=confidence, source=FREE_PASS),) if free_text else ()
        return Recognition(text=free_text, confidence=confidence, decided_by=FREE_PASS if free_text else "",
                           alternatives=free_alt, **common)
    segments = [_final(r, grammar, decision) for r in grammar_results]
    spoken = [seg for seg in segments if seg.text]
    grammar_text = " ".join(seg.text for seg in spoken)
    grammar_confidence = float(np.mean([seg.confidence for seg in spoken])) if spoken else 0.0
    alternatives = [h for r in grammar_results for h in _grammar_hypotheses(r, grammar) if h.text]
    free_answer = answer_in(free_text, sorted(grammar.phrases))
    free_confidence = _answer_confidence(free_words, free_answer)
    if free_text:
        shown = free_confidence if free_answer else float(np.mean([c for _, c in free_words]))
        alternatives.append(Hypothesis(text=free_text, confidence=shown, source=FREE_PASS, answer=free_answer))
    common["alternatives"] = tuple(alternatives)
    borne_out = not (_needs_agreement(spoken, decision) and free_results) or _agrees(grammar_text, free_text)
    if _sure(spoken, decision) and borne_out and not _vetoed(grammar_text, free_words, free_answer, decision):
        return Recognition(text=grammar_text, confidence=grammar_confidence, decided_by=GRAMMAR_PASS, **common)
    if free_answer and free_confidence >= decision.free_min_confidence:
        log.debug("vosk: grammar %r (%.2f), free pass %r (%.2f): the free pass's answer is taken",
                  grammar_text, grammar_confidence, free_text, free_confidence)
        return Recognition(text=free_answer, confidence=free_confidence, decided_by=FREE_PASS, **common)
    if grammar_text and decision.keep_unsure:  # unsure, and nothing better: kept, with its low confidence
        return Recognition(text=grammar_text, confidence=grammar_confidence, decided_by=GRAMMAR_PASS, **common)
    heard = any(seg.rejected for seg in segments) or bool(free_text) or bool(grammar_text)
    if grammar_text:
        log.debug("vosk: grammar %r (%.2f) not taken; the free pass heard %r", grammar_text, grammar_confidence, free_text)
    return Recognition(text="", confidence=0.0, rejected=heard, **common)


def _sure(spoken: Sequence[Segment], decision: VoskDecision) -> bool:
    """Whether the grammar's answer segments are each sure enough to be taken without the free pass."""
    return bool(spoken) and all(_per_word(seg.confidence, seg.text) >= decision.grammar_min_confidence
                                for seg in spoken)


def _needs_agreement(spoken: Sequence[Segment], decision: VoskDecision) -> bool:
    """A recombined reading waits for the free pass (:attr:`VoskDecision.recombination_agreement`)."""
    return decision.recombination_agreement and any(seg.recombined for seg in spoken)


def _vetoed(grammar_text: str, free_words: Sequence[tuple[str, float]], free_answer: str,
            decision: VoskDecision) -> bool:
    """Whether the free pass plainly heard other words (:attr:`VoskDecision.free_veto_confidence`)."""
    veto = decision.free_veto_confidence
    return (veto is not None and bool(free_words) and not free_answer
            and not _agrees(grammar_text, " ".join(w for w, _ in free_words))
            and len(free_words) >= len(grammar_text.split())
            and float(np.mean([c for _, c in free_words])) >= veto)


def _agrees(grammar_text: str, free_text: str) -> bool:
    """Whether the free pass heard one of the grammar reading's words (homophones normalised)."""
    spelled = {HOMOPHONES.get(w, w) for w in free_text.split()}
    return bool(spelled & {HOMOPHONES.get(w, w) for w in grammar_text.split()})


def rejection_posterior(grammar_results: Sequence[dict[str, Any]], grammar: Grammar) -> float:
    """How sure the grammar pass is that nothing was answered: over the segments that heard
    anything, the smallest pooled N-best posterior of readings that are only fillers and ``[unk]``
    (1.0 when no segment heard anything)."""
    out = 1.0
    for result in grammar_results:
        scored = [(str(a.get("text", "")).split(), float(a.get("confidence", 0.0)))
                  for a in result.get("alternatives", [])]
        if not any(words for words, _ in scored):
            continue
        mass = sum(_posterior(scored, i) for i, (words, _) in enumerate(scored)
                   if all(w == UNK or w in grammar.fillers for w in words))
        out = min(out, mass)
    return out


def needs_free_pass(grammar_results: Sequence[dict[str, Any]], grammar: Grammar | None,
                    decision: VoskDecision) -> bool:
    """Whether the free pass must run: the grammar is not sure of an answer, nor surely heard none
    (:attr:`VoskDecision.free_pass_max_rejection`)."""
    if grammar_is_sure(grammar_results, grammar, decision):
        return False
    skip = decision.free_pass_max_rejection
    return skip is None or grammar is None or rejection_posterior(grammar_results, grammar) < skip


def grammar_is_sure(grammar_results: Sequence[dict[str, Any]], grammar: Grammar | None, decision: VoskDecision) -> bool:
    """True when the grammar pass alone decides (no free pass needed): a sure answer."""
    spoken = [seg for seg in (_final(r, grammar, decision) for r in grammar_results) if seg.text]
    return (_sure(spoken, decision) and not _needs_agreement(spoken, decision)
            and decision.free_veto_confidence is None)


def _per_word(confidence: float, text: str) -> float:
    """A reading's posterior per word (its geometric mean over the words)."""
    return float(confidence ** (1.0 / max(1, len(text.split()))))


class VoskStream:
    """One utterance on a grammar ``KaldiRecognizer``, and the free pass when it is needed.

    With ``free_vocabulary`` the free recogniser decodes in step (it is the only pass). With a
    ``beside`` recogniser (:attr:`VoskDecision.free_veto_confidence` set: every answer needs the
    free pass) the free pass decodes in step too, on the engine's second thread, so both passes
    keep pace with the speaker on two cores and the end of speech waits only for their last
    chunk (done at the end, on the kept audio, it cost 0.67 s at the median, 2.2 s at worst, on
    the loaded two-core machine). Otherwise the free pass runs at the end, on the kept audio, and
    only when the grammar found no sure answer.
    """

    def __init__(self, engine: VoskRecognizer, recognizer: Any | None, grammar: Grammar | None,
                 free: Any | None = None, beside: Any | None = None) -> None:
        self._engine = engine
        self._rec = recognizer  # the grammar pass (None: free vocabulary only)
        self._free: Any = free  # the free-vocabulary pass, when there is one (vosk objects are untyped)
        self._beside: Any = beside  # the free pass decoding in step beside the grammar, when needed for every answer
        self._grammar = grammar
        self._grammar_results: list[dict[str, Any]] = []  # segments vosk closed (at an inner pause)
        self._free_results: list[dict[str, Any]] = []
        self._audio: list[bytes] = []  # what the free pass decodes at the end, if it is needed
        self._samples = 0
        self._last_partial = ""
        # one dither per pass, from the same seed: both passes (and the kept audio) hear the same noise
        self._dither = engine.utterance_dither()
        self._beside_dither = engine.utterance_dither()

    def _feed_blocking(self, chunk: np.ndarray) -> Recognition | None:
        for start in range(0, max(len(chunk), 1), CHUNK_SAMPLES):
            piece = chunk[start:start + CHUNK_SAMPLES]
            if len(piece) == 0:
                break
            self._samples += len(piece)
            pcm = self._dither(piece)
            if self._rec is None:  # free vocabulary: the free recogniser is the only pass
                if self._free.AcceptWaveform(pcm):
                    self._free_results.append(json.loads(self._free.Result()))
                continue
            if self._engine.two_pass and self._beside is None:
                self._audio.append(pcm)
            if self._rec.AcceptWaveform(pcm):
                self._grammar_results.append(json.loads(self._rec.Result()))
        partial = _partial_text((self._rec or self._free).PartialResult(), self._grammar)
        decision = self._engine.decision
        closed = [_final(r, self._grammar, decision).text for r in self._grammar_results] if self._grammar else []
        text = " ".join([*(t for t in closed if t), partial]).strip()
        if text == self._last_partial:
            return None
        self._last_partial = text
        return Recognition(text=text, confidence=0.0, partial=True, engine="vosk",
                           audio_s=self._samples / SAMPLE_RATE_HZ, model=self._engine.model_name)

    def _beside_blocking(self, chunk: np.ndarray) -> None:
        """The in-step free pass (on the engine's second thread)."""
        for start in range(0, len(chunk), CHUNK_SAMPLES):
            if self._beside.AcceptWaveform(self._beside_dither(chunk[start:start + CHUNK_SAMPLES])):
                self._free_results.append(json.loads(self._beside.Result()))

    def _beside_final_blocking(self) -> None:
        self._free_results.append(json.loads(self._beside.FinalResult()))

    def _grammar_final_blocking(self) -> None:
        rec: Any = self._rec  # only called with a grammar pass
        self._grammar_results.append(json.loads(rec.FinalResult()))

    def _decide(self) -> Recognition:
        return decide(self._grammar_results, self._free_results, self._grammar, self._engine.decision,
                      self._engine.model_name, self._samples / SAMPLE_RATE_HZ)

    def _finish_blocking(self) -> Recognition:
        if self._rec is None:
            self._free_results.append(json.loads(self._free.FinalResult()))
            return decide([], self._free_results, None, self._engine.decision, self._engine.model_name,
                          self._samples / SAMPLE_RATE_HZ)
        self._grammar_final_blocking()
        if (not needs_free_pass(self._grammar_results, self._grammar, self._engine.decision)
                or not self._engine.two_pass or not self._audio):
            return decide(self._grammar_results, [], self._grammar, self._engine.decision, self._engine.model_name,
                          self._samples / SAMPLE_RATE_HZ)
        free = self._engine._free_recognizer()
        for pcm in self._audio:
            if free.AcceptWaveform(pcm):
                self._free_results.append(json.loads(free.Result()))
        self._free_results.append(json.loads(free.FinalResult()))
        return self._decide()

    async def feed(self, chunk: np.ndarray) -> Recognition | None:
        as_pcm16(chunk[:1])  # validate on the caller's side, before the thread
        if self._beside is None:
            return await self._engine._thread.call(self._feed_blocking, chunk)
        partial, _ = await asyncio.gather(self._engine._thread.call(self._feed_blocking, chunk),
                                          self._engine._free_thread.call(self._beside_blocking, chunk))
        return partial

    async def finish(self) -> Recognition:
        if self._beside is None:
            return await self._engine._thread.call(self._finish_blocking)
        await asyncio.gather(self._engine._thread.call(self._grammar_final_blocking),
                             self._engine._free_thread.call(self._beside_final_blocking))
        return self._decide()  # a pure function of both passes' results: well under a millisecond


def _answer_confidence(words: Sequence[tuple[str, float]], answer: str) -> float:
    """Mean word posterior of the free pass's words that make up ``answer`` (homophones count)."""
    if not answer:
        return 0.0
    wanted = set(answer.split())
    confs = [c for w, c in words if w in wanted or HOMOPHONES.get(w) in wanted]
    return float(np.mean(confs)) if confs else 0.0


class VoskRecognizer:
    """Vosk with a per-utterance grammar and a free-vocabulary pass beside it.

    ``free_vocabulary=True`` decodes with the free pass alone (no grammar); ``two_pass=False``
    with the grammar alone (the decoding before the free pass was added, for comparison).
    """

    name = "vosk"

    def __init__(self, model_path: str | Path, free_vocabulary: bool = False,
                 fillers: Sequence[str] = VOSK_FILLER_WORDS, two_pass: bool = True,
                 decision: VoskDecision | None = None) -> None:
        self.model_path = Path(model_path)
        self.model_name = self.model_path.name
        self.free_vocabulary = free_vocabulary
        self.two_pass = two_pass
        self.decision = decision or VoskDecision()
        self._fillers = tuple(fillers)
        self._grammars: dict[tuple[str, ...], Grammar] = {}
        self._thread = SingleThreadWorker("vosk")
        self._free_thread = SingleThreadWorker("vosk-free")  # the in-step free pass (see VoskStream)
        self._model: Any | None = None
        self._dither = 0.0  # Kaldi's dither, added per utterance by SeededDither (known once loaded)

    def _model_blocking(self) -> Any:
        if self._model is None:
            import vosk

            vosk.SetLogLevel(-1)
            try:
                loaded = load_without_dither(self.model_path)
            except RecognizerError:
                raise
            except Exception as exc:
                raise RecognizerError(f"vosk could not load the model at {self.model_path}: {exc}") from exc
            self._model, self._dither = loaded.model, loaded.dither
            log.info("vosk model loaded from %s (dither %.2g, seeded per utterance)", self.model_path, self._dither)
        return self._model

    def utterance_dither(self) -> SeededDither:
        """The noise one utterance's audio gets before vosk hears it (after the model is loaded)."""
        return SeededDither(self._dither)

    async def load(self) -> None:
        """Load the model now (otherwise the first utterance does)."""
        await self._thread.call(self._model_blocking)

    def grammar(self, expected_phrases: Sequence[str]) -> Grammar:
        """The grammar vosk gets: known-word phrases, fillers and ``[unk]`` (needs the model loaded)."""
        model = self._model_blocking()
        key = tuple(expected_phrases)
        if key in self._grammars:
            return self._grammars[key]
        kept = []
        for phrase in grammar_phrases(expected_phrases):
            missing = [w for w in phrase.split() if model.vosk_model_find_word(w) < 0]
            if missing:
                log.warning("vosk: dropping %r from the grammar, not in the model's words: %s", phrase, missing)
                continue
            kept.append(phrase)
        if not kept:
            raise RecognizerError("vosk: none of the expected answers is in the model's vocabulary")
        answer_words = {w for p in kept for w in p.split()}
        fillers = [w for w in self._fillers if w not in answer_words and model.vosk_model_find_word(w) >= 0]
        grammar = Grammar(entries=(*kept, *fillers, UNK), phrases=frozenset(kept), fillers=frozenset(fillers))
        self._grammars[key] = grammar
        return grammar

    def _open_blocking(self, expected_phrases: Sequence[str]) -> VoskStream:
        import vosk

        model = self._model_blocking()
        if self.free_vocabulary:
            return VoskStream(self, None, None, self._free_recognizer())
        grammar = self.grammar(expected_phrases)
        rec = vosk.KaldiRecognizer(model, float(SAMPLE_RATE_HZ), json.dumps(list(grammar.entries)))
        rec.SetMaxAlternatives(MAX_ALTERNATIVES)
        in_step = self.two_pass and self.decision.free_veto_confidence is not None
        return VoskStream(self, rec, grammar, beside=self._free_recognizer() if in_step else None)

    def _free_recognizer(self) -> Any:
        """A free-vocabulary recogniser with word posteriors (the free pass's confidence)."""
        import vosk

        free = vosk.KaldiRecognizer(self._model_blocking(), float(SAMPLE_RATE_HZ))
        free.SetWords(True)
        return free

    async def open_stream(self, expected_phrases: Sequence[str] = ()) -> VoskStream:
        return await self._thread.call(self._open_blocking, tuple(expected_phrases))

    async def transcribe(self, audio: np.ndarray, expected_phrases: Sequence[str] = ()) -> Recognition:
        """Decode a whole recording as the listener would have fed it: with its end of utterance.

        :func:`speech.listen.listen` ends an utterance only after ``end_silence_s`` (0.7 s) of
        quiet and feeds that quiet to the recogniser; a recording cut right after the word (the
        Speech Commands clips, most WAV answers) gives vosk no such end. The listener's quiet
        (:func:`~speech.recognizers.base.with_end_of_utterance`) is appended so a file and a live answer decode alike: on the tuning part's real
        people 105/111 answers instead of 103/111, still 0/140 non-answers as yes or no.
        """
        return await transcribe_by_stream(self, with_end_of_utterance(audio), expected_phrases)

    async def close(self) -> None:
        self._thread.close(wait=False)
        self._free_thread.close(wait=False)
        self._model = None
