"""Vosk (Kaldi) recognition with a runtime grammar of the expected answers plus ``[unk]``.

Why a grammar: the small English model decoding freely turns a short, clipped "no" into "know",
"now" or "go". With the question's answer phrases as the grammar (vosk compiles them into a word
bigram over the model's dynamic graph ``HCLr.fst``/``Gr.fst``), the search is restricted to what
a person can answer, and ``[unk]`` soaks up everything else so that "go" or "bird" comes out as
*rejected*, not as the closest answer. ``[unk]`` alone is weak against short words ("go" → "know"),
so the grammar also lists :data:`speech.recognizers.base.FILLER_WORDS`, frequent words that answer
nothing; hearing only those is a rejection too. Words the model does not know are dropped from the grammar
here (vosk would drop them with a warning) so a phrase never silently turns into a shorter one.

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
    Recognition,
    as_pcm16,
    grammar_phrases,
    transcribe_by_stream,
)
from speech.wav import SAMPLE_RATE_HZ

log = logging.getLogger(__name__)

UNK = "[unk]"


#: N-best hypotheses asked of vosk per segment (see :func:`choose_hypothesis`).
MAX_ALTERNATIVES = 10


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
    hypothesis that is an exact phrase (or a pure rejection) restores the grammar as written; the
    confidence is that hypothesis's posterior among the well-formed ones (1.0 when it has no rival;
    0.5 for a tie such as "no"/"know"). With no well-formed hypothesis (or no grammar) the top one
    is taken as it is.
    """
    if not alternatives:
        return [], 0.0
    scored = [(str(a.get("text", "")).split(), float(a.get("confidence", 0.0))) for a in alternatives]
    if grammar is None:
        return scored[0][0], 1.0 if len(scored) == 1 else _posterior(scored, 0)
    formed = [(w, c) for w, c in scored if grammar.well_formed(w)]
    if not formed:
        return scored[0][0], _posterior(scored, 0)
    return formed[0][0], _posterior(formed, 0)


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


class VoskStream:
    """One utterance on a ``KaldiRecognizer`` (created on the engine thread)."""

    def __init__(self, engine: "VoskRecognizer", recognizer: Any, grammar: Grammar | None) -> None:
        self._engine = engine
        self._rec = recognizer
        self._grammar = grammar
        self._segments: list[tuple[str, float, bool]] = []  # segments vosk closed (at an inner pause)
        self._samples = 0
        self._last_partial = ""

    def _feed_blocking(self, chunk: np.ndarray) -> Recognition | None:
        for start in range(0, max(len(chunk), 1), CHUNK_SAMPLES):
            piece = chunk[start:start + CHUNK_SAMPLES]
            if len(piece) == 0:
                break
            self._samples += len(piece)
            if self._rec.AcceptWaveform(as_pcm16(piece)):
                self._segments.append(_final(self._rec.Result(), self._grammar))
        partial = _partial_text(self._rec.PartialResult(), self._grammar)
        text = " ".join([*(t for t, _, _ in self._segments if t), partial]).strip()
        if text == self._last_partial:
            return None
        self._last_partial = text
        return Recognition(text=text, confidence=0.0, partial=True, engine="vosk",
                           audio_s=self._samples / SAMPLE_RATE_HZ)

    def _finish_blocking(self) -> Recognition:
        self._segments.append(_final(self._rec.FinalResult(), self._grammar))
        spoken = [(t, c) for t, c, _ in self._segments if t]
        text = " ".join(t for t, _ in spoken)
        rejected = not text and any(r for _, _, r in self._segments)
        confidence = float(np.mean([c for _, c in spoken])) if spoken else 0.0
        return Recognition(text=text, confidence=confidence, rejected=rejected, engine="vosk",
                           audio_s=self._samples / SAMPLE_RATE_HZ)

    async def feed(self, chunk: np.ndarray) -> Recognition | None:
        as_pcm16(chunk[:1])  # validate on the caller's side, before the thread
        return await self._engine._thread.call(self._feed_blocking, chunk)

    async def finish(self) -> Recognition:
        return await self._engine._thread.call(self._finish_blocking)


class VoskRecognizer:
    """Vosk with a per-utterance grammar; ``free_vocabulary=True`` decodes without one."""

    name = "vosk"

    def __init__(self, model_path: str | Path, free_vocabulary: bool = False,
                 fillers: Sequence[str] = FILLER_WORDS) -> None:
        self.model_path = Path(model_path)
        self.free_vocabulary = free_vocabulary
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
            except Exception as exc:  # noqa: BLE001 - vosk raises a bare Exception on a bad folder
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
        grammar = None if self.free_vocabulary else self.grammar(expected_phrases)
        if grammar is None:
            rec = vosk.KaldiRecognizer(model, float(SAMPLE_RATE_HZ))
        else:
            rec = vosk.KaldiRecognizer(model, float(SAMPLE_RATE_HZ), json.dumps(list(grammar.entries)))
        rec.SetMaxAlternatives(MAX_ALTERNATIVES)
        return VoskStream(self, rec, grammar)

    async def open_stream(self, expected_phrases: Sequence[str] = ()) -> VoskStream:
        return await self._thread.call(self._open_blocking, tuple(expected_phrases))

    async def transcribe(self, audio: np.ndarray, expected_phrases: Sequence[str] = ()) -> Recognition:
        return await transcribe_by_stream(self, audio, expected_phrases)

    async def close(self) -> None:
        self._thread.close(wait=False)
        self._model = None
