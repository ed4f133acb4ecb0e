"""Vosk (Kaldi) recognition: the engine's I/O, with a runtime grammar of the expected answers plus ``[unk]``.

Why a grammar: the small English model decoding freely turns a short, clipped "no" into "know",
"now" or "go". With the question's answer phrases as the grammar (vosk compiles them into a word
bigram over the model's dynamic graph ``HCLr.fst``/``Gr.fst``), the search is restricted to what
a person can answer, and ``[unk]`` soaks up everything else so that "go" or "bird" comes out as
*rejected*, not as the closest answer. ``[unk]`` alone is weak against short words ("go" → "know"),
so the grammar also lists fillers (:data:`~speech.recognizers.vosk_decision.VOSK_FILLER_WORDS`),
frequent words that answer nothing; hearing only those is a rejection too. Words the model does not
know are dropped from the grammar here (vosk would drop them with a warning) so a phrase never
silently turns into a shorter one.

Why a second, free-vocabulary pass after the grammar: a grammar forced to choose between its
phrases and its fillers throws away what the whole model hears. Real people's answers the grammar
rejected ("yes" lost to ``[unk]``, "no" read as the filler "now") were often heard plainly by free
decoding. When the grammar finds no answer (and is not near certain that nothing was answered,
which spares most non-answers the free pass's cost), the utterance's audio is decoded once more
without a grammar (see :class:`VoskStream` for why not in step). Which reading is then taken is
:mod:`speech.recognizers.vosk_decision`'s rule, a pure function of what both passes returned; the
result says which pass decided and carries every pass's readings (``Recognition.alternatives``),
so ``transcribe --json`` can show why an answer was not taken.

Model loading (~0.3 s, 70 MB) and every ``AcceptWaveform`` run on the engine's worker thread. The
model is loaded with Kaldi's dither off and each utterance gets it from a fixed seed instead
(:mod:`speech.recognizers.vosk_model`), so the same audio always decodes alike.
"""

from __future__ import annotations

import asyncio
import json
import logging
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from core.worker import SingleThreadWorker
from speech.errors import RecognizerError
from speech.recognizers.base import (
    CHUNK_SAMPLES,
    Recognition,
    as_pcm16,
    grammar_phrases,
    transcribe_by_stream,
    with_end_of_utterance,
)
from speech.recognizers.vosk_decision import (
    UNK,
    VOSK_FILLER_WORDS,
    Grammar,
    VoskDecision,
    decide,
    needs_free_pass,
    partial_text,
    read_segment,
)
from speech.recognizers.vosk_model import SeededDither, load_without_dither
from speech.wav import SAMPLE_RATE_HZ

log = logging.getLogger(__name__)

#: N-best hypotheses asked of vosk per segment (see :func:`~speech.recognizers.vosk_decision.choose_hypothesis`).
MAX_ALTERNATIVES = 10


@dataclass(frozen=True)
class StreamSetup:
    """What one utterance's :class:`VoskStream` is given by its engine, so it needs nothing else of it.

    Vosk objects are untyped and not thread-safe: the grammar pass (and the free pass at the end)
    is used only on ``worker``, the in-step free pass only on ``free_worker``.
    """

    worker: SingleThreadWorker
    free_worker: SingleThreadWorker
    #: A new free-vocabulary recogniser with word posteriors; call it on ``worker``.
    new_free_recognizer: Callable[[], Any]
    decision: VoskDecision
    model_name: str
    #: Keep the utterance's audio for a free pass at the end, when the grammar is not sure.
    two_pass: bool
    #: Kaldi's dither (the model's), added per utterance from a fixed seed.
    dither: float


class VoskStream:
    """One utterance on a grammar ``KaldiRecognizer``, and the free pass when it is needed.

    With ``free_vocabulary`` the free recogniser decodes in step (it is the only pass). With a
    ``beside`` recogniser (:attr:`VoskDecision.free_veto_confidence` set: every answer needs the
    free pass) the free pass decodes in step too, on the engine's second thread, so both passes
    keep pace with the speaker on two cores and the end of speech waits only for their last
    chunk (done at the end, on the kept audio, it would delay every answer by the whole free
    pass). Otherwise the free pass runs at the end, on the kept audio, and
    only when the grammar found no sure answer.
    """

    def __init__(self, setup: StreamSetup, recognizer: Any | None, grammar: Grammar | None,
                 free: Any | None = None, beside: Any | None = None) -> None:
        self._setup = setup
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
        self._dither = SeededDither(setup.dither)
        self._beside_dither = SeededDither(setup.dither)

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
            if self._setup.two_pass and self._beside is None:
                self._audio.append(pcm)
            if self._rec.AcceptWaveform(pcm):
                self._grammar_results.append(json.loads(self._rec.Result()))
        partial = partial_text((self._rec or self._free).PartialResult(), self._grammar)
        decision = self._setup.decision
        closed = [read_segment(r, self._grammar, decision).text for r in self._grammar_results] if self._grammar else []
        text = " ".join([*(t for t in closed if t), partial]).strip()
        if text == self._last_partial:
            return None
        self._last_partial = text
        return Recognition(text=text, confidence=0.0, partial=True, engine="vosk",
                           audio_s=self._samples / SAMPLE_RATE_HZ, model=self._setup.model_name)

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
        return decide(self._grammar_results, self._free_results, self._grammar, self._setup.decision,
                      self._setup.model_name, self._samples / SAMPLE_RATE_HZ)

    def _finish_blocking(self) -> Recognition:
        if self._rec is None:
            self._free_results.append(json.loads(self._free.FinalResult()))
            return decide([], self._free_results, None, self._setup.decision, self._setup.model_name,
                          self._samples / SAMPLE_RATE_HZ)
        self._grammar_final_blocking()
        if (not needs_free_pass(self._grammar_results, self._grammar, self._setup.decision)
                or not self._setup.two_pass or not self._audio):
            return decide(self._grammar_results, [], self._grammar, self._setup.decision, self._setup.model_name,
                          self._samples / SAMPLE_RATE_HZ)
        free = self._setup.new_free_recognizer()
        for pcm in self._audio:
            if free.AcceptWaveform(pcm):
                self._free_results.append(json.loads(free.Result()))
        self._free_results.append(json.loads(free.FinalResult()))
        return self._decide()

    async def feed(self, chunk: np.ndarray) -> Recognition | None:
        as_pcm16(chunk[:1])  # validate on the caller's side, before the thread
        if self._beside is None:
            return await self._setup.worker.call(self._feed_blocking, chunk)
        partial, _ = await asyncio.gather(self._setup.worker.call(self._feed_blocking, chunk),
                                          self._setup.free_worker.call(self._beside_blocking, chunk))
        return partial

    async def finish(self) -> Recognition:
        if self._beside is None:
            return await self._setup.worker.call(self._finish_blocking)
        await asyncio.gather(self._setup.worker.call(self._grammar_final_blocking),
                             self._setup.free_worker.call(self._beside_final_blocking))
        return self._decide()  # a pure function of both passes' results: well under a millisecond


class VoskRecognizer:
    """Vosk with a per-utterance grammar and a free-vocabulary pass beside it.

    ``free_vocabulary=True`` decodes with the free pass alone (no grammar); ``two_pass=False``
    with the grammar alone (for comparison: what the free pass adds).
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

    def model_blocking(self) -> Any:
        """The vosk ``Model``, loaded on first use (blocking: the engine calls it on its thread)."""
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

    def _stream_setup(self) -> StreamSetup:
        return StreamSetup(worker=self._thread, free_worker=self._free_thread,
                           new_free_recognizer=self._free_recognizer, decision=self.decision,
                           model_name=self.model_name, two_pass=self.two_pass, dither=self._dither)

    async def load(self) -> None:
        """Load the model now (otherwise the first utterance does)."""
        await self._thread.call(self.model_blocking)

    def grammar(self, expected_phrases: Sequence[str]) -> Grammar:
        """The grammar vosk gets: known-word phrases, fillers and ``[unk]`` (needs the model loaded)."""
        model = self.model_blocking()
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

        model = self.model_blocking()
        if self.free_vocabulary:
            return VoskStream(self._stream_setup(), None, None, self._free_recognizer())
        grammar = self.grammar(expected_phrases)
        rec = vosk.KaldiRecognizer(model, float(SAMPLE_RATE_HZ), json.dumps(list(grammar.entries)))
        rec.SetMaxAlternatives(MAX_ALTERNATIVES)
        in_step = self.two_pass and self.decision.free_veto_confidence is not None
        return VoskStream(self._stream_setup(), rec, grammar, beside=self._free_recognizer() if in_step else None)

    def _free_recognizer(self) -> Any:
        """A free-vocabulary recogniser with word posteriors (the free pass's confidence)."""
        import vosk

        free = vosk.KaldiRecognizer(self.model_blocking(), float(SAMPLE_RATE_HZ))
        free.SetWords(True)
        return free

    async def open_stream(self, expected_phrases: Sequence[str] = ()) -> VoskStream:
        return await self._thread.call(self._open_blocking, tuple(expected_phrases))

    async def transcribe(self, audio: np.ndarray, expected_phrases: Sequence[str] = ()) -> Recognition:
        """Decode a whole recording as the listener would have fed it: with its end of utterance.

        :func:`speech.listen.listen` ends an utterance only after ``end_silence_s`` (0.7 s) of
        quiet and feeds that quiet to the recogniser; a recording cut right after the word (the
        Speech Commands clips, most WAV answers) gives vosk no such end. The listener's quiet
        (:func:`~speech.recognizers.base.with_end_of_utterance`) is appended so a file and a live
        answer decode alike (on the tuning part it heard more real people's answers and took no
        more non-answers: docs/speech-tuning.md).
        """
        return await transcribe_by_stream(self, with_end_of_utterance(audio), expected_phrases)

    async def close(self) -> None:
        self._thread.close(wait=False)
        self._free_thread.close(wait=False)
        self._model = None


__all__ = ["MAX_ALTERNATIVES", "StreamSetup", "VoskRecognizer", "VoskStream"]
