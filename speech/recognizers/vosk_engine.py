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
decoding. When the grammar finds no answer, the utterance's audio is decoded once more without a
grammar (see :class:`VoskStream` for why not in step), and :func:`decide` takes an answer the free
pass heard with a high enough word posterior (:class:`VoskDecision`). Homophones ("know" for "no") are normalised in both passes, and readings
of one answer pool their posterior. The result says which pass decided and carries every pass's
readings (``Recognition.alternatives``), so ``transcribe --json`` can show why an answer was not
taken. Every threshold and word list here was chosen on the tuning part of
:mod:`speech.corpora` and is reported on the held-out part (``bench/bench_speech.py``).

Model loading (~0.3 s, 70 MB) and every ``AcceptWaveform`` run on the engine's worker thread.
"""

from __future__ import annotations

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
)
from speech.wav import SAMPLE_RATE_HZ

log = logging.getLogger(__name__)

UNK = "[unk]"


#: Seconds of silence after a whole recording, as the listener's end of utterance gives a live
#: answer (``end_silence_s``; see :meth:`VoskRecognizer.transcribe`).
TRAILING_SILENCE_S = 0.7

#: N-best hypotheses asked of vosk per segment (see :func:`choose_hypothesis`).
MAX_ALTERNATIVES = 10

#: The rejection words vosk's grammar gets: the generic list but "now", which real people's "no"
#: sounds like to this model (the grammar's best reading for 5 of the 25 "no" clips of the tuning
#: part). On the tuning part of the Speech Commands people (111 answers, 140 non-answers), grammar
#: alone, without "now": 102/111 answers against 99/111, non-answers heard as yes/no 1/140 either way.
VOSK_FILLER_WORDS: tuple[str, ...] = tuple(w for w in FILLER_WORDS if w != "now")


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


def choose_hypothesis(alternatives: Sequence[dict[str, Any]], grammar: Grammar | None) -> tuple[list[str], float]:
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
        spelled = tuple(HOMOPHONES.get(w, w) for w in words)
        if grammar.well_formed(words):
            key = tuple(words)
        elif " ".join(spelled) in grammar.phrases:
            key = spelled
        else:
            continue
        groups[key] = groups.get(key, 0.0) + _posterior(scored, index)
    if not groups:  # a recombination no phrase allows ("yes it in"): the top one, for understand()
        return scored[0][0], _posterior(scored, 0)
    best = max(groups, key=lambda k: groups[k])  # first-best wins a tie (dicts keep insertion order)
    return list(best), groups[best]


def _posterior(scored: Sequence[tuple[list[str], float]], index: int) -> float:
    """Softmax of the hypotheses' total scores (natural-log likelihoods) at ``index``."""
    best = max(c for _, c in scored)
    weights = [np.exp(c - best) for _, c in scored]
    return float(weights[index] / sum(weights))


def _final(result_json: str, grammar: Grammar | None) -> tuple[str, float, bool]:
    """(answer text, confidence, rejected) of one finished segment."""
    result = json.loads(result_json)
    if "alternatives" in result:
        words, confidence = choose_hypothesis(result["alternatives"], grammar)
    else:
        words = str(result.get("text", "")).split()
        confidence = 1.0 if words else 0.0
    fillers = grammar.fillers if grammar is not None else frozenset()
    kept = [w for w in words if w != UNK and w not in fillers]
    rejected = bool(words) and not kept
    return " ".join(kept), (confidence if kept else 0.0), rejected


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
    #: to be taken without asking the free pass. Below it the
    #: free pass decides; when it hears no sure answer, nothing is taken (a rejection: the dialogue
    #: asks again). 0.35, the middle of the plateau 0.30-0.40 of the tuning part
    #: (``bench/tune_vosk.py``, 305 clean clips and 30 noisy espeak-ng and flite ones): real people
    #: 105/111 answers, none taken as another answer, 0/140 non-answers as yes/no, against 1/140
    #: ("down" as "no", pooled posterior 0.25) with no threshold; espeak-ng 36/36 and 17/18 noisy,
    #: flite 18/18 and 9/12 noisy either way; 0.45 loses a noisy espeak-ng answer, 0.5 a clean one.
    grammar_min_confidence: float = 0.35
    #: Word posterior a free-pass answer needs to be taken when the grammar is not sure: 0.6 (0.5
    #: measured the same on the tuning part, 0.7 lost a real "yes" the free pass heard at 0.65).
    free_min_confidence: float = 0.6
    #: Keep an unsure grammar answer when the free pass has no sure one (True: the rule before the
    #: threshold). False: reject it; on the tuning part keeping it only added the "down" taken as "no".
    keep_unsure: bool = False


def _grammar_hypotheses(result: dict[str, Any], grammar: Grammar) -> list[Hypothesis]:
    scored = [(str(a.get("text", "")).split(), float(a.get("confidence", 0.0))) for a in result.get("alternatives", [])]
    return [Hypothesis(text=" ".join(w), confidence=_posterior(scored, i), source=GRAMMAR_PASS,
                       answer=" ".join(w) if " ".join(w) in grammar.phrases else "")
            for i, (w, _) in enumerate(scored)]


def decide(grammar_results: Sequence[dict[str, Any]], free_results: Sequence[dict[str, Any]],
           grammar: Grammar | None, decision: VoskDecision, model: str = "", audio_s: float = 0.0) -> Recognition:
    """The utterance's :class:`Recognition` from both passes' segment results (vosk's JSON, parsed).

    A pure function of what vosk returned, so the benchmark can replay cached results through the
    very rule the engine uses. The grammar's reading is taken when it is an answer and sure enough;
    otherwise an answer the free pass heard (homophones normalised, :func:`answer_in`) when its
    words' posterior is high enough; otherwise the grammar's unsure reading, or nothing.
    """
    free_words = [(str(w.get("word", "")), float(w.get("conf", 0.0))) for r in free_results for w in r.get("result", [])]
    free_text = " ".join(w for w, _ in free_words)
    common: dict[str, Any] = dict(engine="vosk", audio_s=audio_s, model=model)
    if grammar is None:  # free vocabulary only
        confidence = float(np.mean([c for _, c in free_words])) if free_words else 0.0
        free_alt = (Hypothesis(text=free_text, confidence=confidence, source=FREE_PASS),) if free_text else ()
        return Recognition(text=free_text, confidence=confidence, decided_by=FREE_PASS if free_text else "",
                           alternatives=free_alt, **common)
    segments = [_final(json.dumps(r), grammar) for r in grammar_results]
    spoken = [(t, c) for t, c, _ in segments if t]
    grammar_text = " ".join(t for t, _ in spoken)
    grammar_confidence = float(np.mean([c for _, c in spoken])) if spoken else 0.0
    alternatives = [h for r in grammar_results for h in _grammar_hypotheses(r, grammar) if h.text]
    free_answer = answer_in(free_text, sorted(grammar.phrases))
    free_confidence = _answer_confidence(free_words, free_answer)
    if free_text:
        shown = free_confidence if free_answer else float(np.mean([c for _, c in free_words]))
        alternatives.append(Hypothesis(text=free_text, confidence=shown, source=FREE_PASS, answer=free_answer))
    common["alternatives"] = tuple(alternatives)
    if _sure(spoken, decision):
        return Recognition(text=grammar_text, confidence=grammar_confidence, decided_by=GRAMMAR_PASS, **common)
    if free_answer and free_confidence >= decision.free_min_confidence:
        log.debug("vosk: grammar %r (%.2f), free pass %r (%.2f): the free pass's answer is taken",
                  grammar_text, grammar_confidence, free_text, free_confidence)
        return Recognition(text=free_answer, confidence=free_confidence, decided_by=FREE_PASS, **common)
    if grammar_text and decision.keep_unsure:  # unsure, and nothing better: kept, with its low confidence
        return Recognition(text=grammar_text, confidence=grammar_confidence, decided_by=GRAMMAR_PASS, **common)
    heard = any(r for _, _, r in segments) or bool(free_text) or bool(grammar_text)
    return Recognition(text="", confidence=0.0, rejected=heard, **common)


def _sure(spoken: Sequence[tuple[str, float]], decision: VoskDecision) -> bool:
    """Whether the grammar's answer segments are each sure enough to be taken without the free pass."""
    return bool(spoken) and all(_per_word(c, t) >= decision.grammar_min_confidence for t, c in spoken)


def grammar_is_sure(grammar_results: Sequence[dict[str, Any]], grammar: Grammar | None, decision: VoskDecision) -> bool:
    """True when the grammar pass alone decides (no free pass needed): a sure answer."""
    segments = [_final(json.dumps(r), grammar) for r in grammar_results]
    return _sure([(t, c) for t, c, _ in segments if t], decision)


def _per_word(confidence: float, text: str) -> float:
    """A reading's posterior per word (its geometric mean over the words)."""
    return float(confidence ** (1.0 / max(1, len(text.split()))))


class VoskStream:
    """One utterance on a grammar ``KaldiRecognizer``; its audio is kept for a free pass if needed.

    With ``free_vocabulary`` the free recogniser decodes in step (it is the only pass). Otherwise
    the free pass runs at the end, on the kept audio, and only when the grammar found no answer:
    most answers then cost one decoding, and a rejected one about 0.1 s of free decoding per
    second of speech more (measured: decoding both passes in step doubled the work of every answer,
    and on a loaded two-core machine the decoder fell seconds behind the speaker).
    """

    def __init__(self, engine: VoskRecognizer, recognizer: Any | None, grammar: Grammar | None,
                 free: Any | None = None) -> None:
        self._engine = engine
        self._rec = recognizer  # the grammar pass (None: free vocabulary only)
        self._free: Any = free  # the free-vocabulary pass, when there is one (vosk objects are untyped)
        self._grammar = grammar
        self._grammar_results: list[dict[str, Any]] = []  # segments vosk closed (at an inner pause)
        self._free_results: list[dict[str, Any]] = []
        self._audio: list[bytes] = []  # what the free pass decodes, if it is needed
        self._samples = 0
        self._last_partial = ""

    def _feed_blocking(self, chunk: np.ndarray) -> Recognition | None:
        for start in range(0, max(len(chunk), 1), CHUNK_SAMPLES):
            piece = chunk[start:start + CHUNK_SAMPLES]
            if len(piece) == 0:
                break
            self._samples += len(piece)
            pcm = as_pcm16(piece)
            if self._rec is None:  # free vocabulary: the free recogniser is the only pass
                if self._free.AcceptWaveform(pcm):
                    self._free_results.append(json.loads(self._free.Result()))
                continue
            if self._engine.two_pass:
                self._audio.append(pcm)
            if self._rec.AcceptWaveform(pcm):
                self._grammar_results.append(json.loads(self._rec.Result()))
        partial = _partial_text((self._rec or self._free).PartialResult(), self._grammar)
        closed = [_final(json.dumps(r), self._grammar)[0] for r in self._grammar_results] if self._grammar else []
        text = " ".join([*(t for t in closed if t), partial]).strip()
        if text == self._last_partial:
            return None
        self._last_partial = text
        return Recognition(text=text, confidence=0.0, partial=True, engine="vosk",
                           audio_s=self._samples / SAMPLE_RATE_HZ, model=self._engine.model_name)

    def _finish_blocking(self) -> Recognition:
        audio_s = self._samples / SAMPLE_RATE_HZ
        model = self._engine.model_name
        if self._rec is None:
            self._free_results.append(json.loads(self._free.FinalResult()))
            return decide([], self._free_results, None, self._engine.decision, model, audio_s)
        self._grammar_results.append(json.loads(self._rec.FinalResult()))
        if (grammar_is_sure(self._grammar_results, self._grammar, self._engine.decision)
                or not self._engine.two_pass or not self._audio):
            return decide(self._grammar_results, [], self._grammar, self._engine.decision, model, audio_s)
        free = self._engine._free_recognizer()
        for pcm in self._audio:
            if free.AcceptWaveform(pcm):
                self._free_results.append(json.loads(free.Result()))
        self._free_results.append(json.loads(free.FinalResult()))
        return decide(self._grammar_results, self._free_results, self._grammar, self._engine.decision, model, audio_s)

    async def feed(self, chunk: np.ndarray) -> Recognition | None:
        as_pcm16(chunk[:1])  # validate on the caller's side, before the thread
        return await self._engine._thread.call(self._feed_blocking, chunk)

    async def finish(self) -> Recognition:
        return await self._engine._thread.call(self._finish_blocking)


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
        self._model: Any | None = None

    def _model_blocking(self) -> Any:
        if self._model is None:
            import vosk

            vosk.SetLogLevel(-1)
            try:
                self._model = vosk.Model(str(self.model_path))
            except Exception as exc:
                raise RecognizerError(f"vosk could not load the model at {self.model_path}: {exc}") from exc
            log.info("vosk model loaded from %s", self.model_path)
        return self._model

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
        return VoskStream(self, rec, grammar)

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
        Speech Commands clips, most WAV answers) gives vosk no such end. :data:`TRAILING_SILENCE_S`
        of silence is appended so a file and a live answer decode alike: on the tuning part's real
        people 105/111 answers instead of 103/111, still 0/140 non-answers as yes or no.
        """
        pcm = np.asarray(audio)
        if pcm.ndim == 1 and pcm.dtype == np.int16 and len(pcm):
            pcm = np.concatenate([pcm, np.zeros(int(TRAILING_SILENCE_S * SAMPLE_RATE_HZ), dtype=np.int16)])
        return await transcribe_by_stream(self, pcm, expected_phrases)

    async def close(self) -> None:
        self._thread.close(wait=False)
        self._model = None
