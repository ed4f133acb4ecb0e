"""Vosk's decision rule: which reading of an utterance is taken, from what vosk returned.

A pure function of vosk's JSON (no model, no threads), so the tuning (:mod:`agent.tuning.vosk`)
replays cached passes through the very rule the engine (:mod:`speech.recognizers.vosk_engine`)
uses, and tests state it with hand-written results.

The grammar pass decodes against the question's answer phrases plus fillers and ``[unk]``
(:class:`Grammar`); vosk compiles them into a word bigram, so an N-best reading may be a
recombination no phrase allows: :func:`choose_hypothesis` takes the best well-formed one, and
readings of one answer spelled with homophones pool their posterior. When the grammar is not sure
of an answer (nor near certain that nothing was answered), a free-vocabulary pass is decoded too
(:func:`needs_free_pass`), and :func:`decide` takes an answer it heard with a high enough word
posterior. Every threshold is a field of :class:`VoskDecision`, chosen on the tuning part of
:mod:`speech.corpora` only and reported on the held-out part (``bench/bench_speech.py``).
"""

from __future__ import annotations

import json
import logging
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from speech.recognizers.base import FILLER_WORDS, FREE_PASS, GRAMMAR_PASS, HOMOPHONES, Hypothesis, Recognition, answer_in

log = logging.getLogger(__name__)

#: vosk's word for anything outside the grammar.
UNK = "[unk]"


#: The rejection words vosk's grammar gets: the generic list, "now" moved to the end, and "low".
#: Chosen with :class:`VoskDecision` by the tuning rule (:mod:`agent.tuning.vosk`, its filler
#: axis: none, "low", "now", both). With both, a few real "no"s are read as the filler "now", for
#: fewer synthetic non-answers taken as yes or no: the rule weighs each population's error rate
#: against its goal, and the non-answer goal is six times stricter (docs/speech-tuning.md).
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
    the right"); making them never sure lost noisy synthetic answers on the tuning part and let the
    free pass take "the one on the right" as "right".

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


def read_segment(result: dict[str, Any], grammar: Grammar | None, decision: VoskDecision | None = None) -> Segment:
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


def partial_text(result_json: str, grammar: Grammar | None) -> str:
    """The answer words of vosk's partial result so far (fillers and ``[unk]`` dropped)."""
    fillers = grammar.fillers if grammar is not None else frozenset()
    words = str(json.loads(result_json).get("partial", "")).split()
    return " ".join(w for w in words if w != UNK and w not in fillers)


@dataclass(frozen=True)
class VoskDecision:
    """When the grammar pass's reading is taken, and when the free pass's (see the module docstring).

    Chosen on the tuning part of :mod:`speech.corpora` only, by :mod:`agent.tuning.vosk`'s rule
    (which replays the tuning part's cached passes through :func:`decide`); ``bench/bench_speech.py``
    reports both parts. What each choice traded, measured, is in docs/speech-tuning.md.
    """

    #: Per-word posterior (the reading's pooled posterior to the power 1/words, so a five-word
    #: phrase with many near-identical rivals is not unsure for its length) a grammar answer needs
    #: to be taken without the free pass's answer. Below it the free pass decides; when it hears no
    #: sure answer, nothing is taken (a rejection: the dialogue asks again). With the fillers of
    #: :data:`VOSK_FILLER_WORDS`: the middle of the plateau the tuning rule finds.
    grammar_min_confidence: float = 0.35
    #: Word posterior a free-pass answer needs to be taken when the grammar is not sure: the middle
    #: of the plateau the tuning rule finds.
    free_min_confidence: float = 0.5
    #: Keep an unsure grammar answer when the free pass has no sure one. False: reject it; on the
    #: tuning part keeping it only added non-answers taken as yes/no (a real "down" as "no").
    keep_unsure: bool = False
    #: Take a grammar reading that is no phrase ("the left" 0.83) over the best phrase when it is
    #: the likelier (the phrase "left" 0.17 alone is unsure). Off: on the tuning part it lost answers
    #: and took more synthetic non-answers as yes/no.
    likelier_recombination: bool = False
    #: A grammar reading that is no phrase (a recombination of the bigram the grammar compiles to:
    #: "sure" out of "i'm not sure") is not taken on its posterior alone: the free pass runs, and
    #: the reading is taken only when the free pass heard one of its words (homophones normalised).
    #: On: on the tuning part it lost no answer and took fewer synthetic non-answers as yes/no.
    recombination_agreement: bool = True
    #: When set, the free pass runs beside every grammar answer (in step, see :class:`VoskStream`),
    #: and a sure grammar answer is not taken when the free pass heard at least as many words, none
    #: of them the answer's or any answer, with a mean word posterior at least this ("follow" read
    #: as "nope" by the grammar, heard plainly by free decoding). None (shipped): the free pass runs
    #: only when the grammar is unsure. The veto is outside the tuning rule's compute budget (it
    #: runs the free pass on every utterance); docs/speech-tuning.md says what it would buy.
    free_veto_confidence: float | None = None
    #: When set, the free pass is skipped when the grammar pass is this sure the utterance is no
    #: answer: every segment that heard speech gives at least this pooled posterior to readings
    #: of nothing but fillers and ``[unk]`` (:func:`rejection_posterior`). Why: the free pass costs
    #: several times the grammar pass's time a clip, and without the skip every non-answer got it;
    #: it also acts as a margin, since a free-pass answer needs the grammar to give the answer side
    #: at least ``1 - this``. Chosen by the tuning rule (the grid point within its compute budget
    #: with the least cost, then the fewest free passes).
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
    segments = [read_segment(r, grammar, decision) for r in grammar_results]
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
    spoken = [seg for seg in (read_segment(r, grammar, decision) for r in grammar_results) if seg.text]
    return (_sure(spoken, decision) and not _needs_agreement(spoken, decision)
            and decision.free_veto_confidence is None)


def _per_word(confidence: float, text: str) -> float:
    """A reading's posterior per word (its geometric mean over the words)."""
    return float(confidence ** (1.0 / max(1, len(text.split()))))


def _answer_confidence(words: Sequence[tuple[str, float]], answer: str) -> float:
    """Mean word posterior of the free pass's words that make up ``answer`` (homophones count)."""
    if not answer:
        return 0.0
    wanted = set(answer.split())
    confs = [c for w, c in words if w in wanted or HOMOPHONES.get(w) in wanted]
    return float(np.mean(confs)) if confs else 0.0


__all__ = ["UNK", "VOSK_FILLER_WORDS", "Grammar", "Segment", "VoskDecision", "choose_hypothesis", "decide",
           "grammar_is_sure", "needs_free_pass", "partial_text", "read_segment", "rejection_posterior"]
