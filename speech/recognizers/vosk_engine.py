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
from pathlib import Path
from typing import Any

import numpy as np

from speech.errors import RecognizerError
from speech.recognizers.base import (
    CHUNK_SAMPLES,
    FILLER_WORDS,
    EngineThread,
    Recognition,
    as_pcm16,
    grammar_phrases,
    transcribe_by_stream,
)
from speech.wav import SAMPLE_RATE_HZ

log = logging.getLogger(__name__)

UNK = "[unk]"


def _parse(result_json: str, partial: bool, audio_s: float, fillers: frozenset[str] = frozenset()) -> Recognition:
    result = json.loads(result_json)
    if partial:
        words = result.get("partial", "").split()
        confs: list[float] = []
    else:
        words = result.get("text", "").split()
        confs = [float(w.get("conf", 0.0)) for w in result.get("result", []) if w.get("word") != UNK]
    heard_unk = UNK in words or any(w in fillers for w in words)
    if not partial:
        confs = [float(w.get("conf", 0.0)) for w in result.get("result", [])
                 if w.get("word") != UNK and w.get("word") not in fillers]
    words = [w for w in words if w != UNK and w not in fillers]
    text = " ".join(words)
    confidence = float(np.mean(confs)) if confs else (0.0 if not text else 1.0)
    return Recognition(text=text, confidence=confidence, partial=partial, rejected=heard_unk and not text,
                       engine="vosk", audio_s=audio_s)


class VoskStream:
    """One utterance on a ``KaldiRecognizer`` (created on the engine thread)."""

    def __init__(self, engine: "VoskRecognizer", recognizer: Any) -> None:
        self._engine = engine
        self._rec = recognizer
        self._segments: list[str] = []  # texts of segments vosk already closed (an inner pause)
        self._confs: list[tuple[str, float]] = []
        self._samples = 0
        self._last_partial = ""

    def _feed_blocking(self, chunk: np.ndarray) -> Recognition | None:
        for start in range(0, max(len(chunk), 1), CHUNK_SAMPLES):
            piece = chunk[start:start + CHUNK_SAMPLES]
            if len(piece) == 0:
                break
            self._samples += len(piece)
            if self._rec.AcceptWaveform(as_pcm16(piece)):
                self._keep(self._rec.Result())
        partial = _parse(self._rec.PartialResult(), partial=True, audio_s=self._samples / SAMPLE_RATE_HZ,
                         fillers=self._engine._filler_set)
        text = " ".join([*(s for s in self._segments if s), partial.text]).strip()
        if text == self._last_partial:
            return None
        self._last_partial = text
        return Recognition(text=text, confidence=partial.confidence, partial=True, engine="vosk",
                           audio_s=partial.audio_s)

    def _keep(self, result_json: str) -> None:
        seg = _parse(result_json, partial=False, audio_s=0.0, fillers=self._engine._filler_set)
        self._segments.append(seg.text)
        self._confs.append((seg.text, seg.confidence))
        if seg.rejected:
            self._confs.append((UNK, 0.0))

    def _finish_blocking(self) -> Recognition:
        self._keep(self._rec.FinalResult())
        spoken = [(t, c) for t, c in self._confs if t and t != UNK]
        text = " ".join(t for t, _ in spoken)
        rejected = not text and any(t == UNK for t, _ in self._confs)
        confidence = float(np.mean([c for _, c in spoken])) if spoken else 0.0
        return Recognition(text=text, confidence=confidence, rejected=rejected, engine="vosk",
                           audio_s=self._samples / SAMPLE_RATE_HZ)

    async def feed(self, chunk: np.ndarray) -> Recognition | None:
        as_pcm16(chunk[:1])  # validate on the caller's side, before the thread
        return await self._engine._thread.run(self._feed_blocking, chunk)

    async def finish(self) -> Recognition:
        return await self._engine._thread.run(self._finish_blocking)


class VoskRecognizer:
    """Vosk with a per-utterance grammar; ``free_vocabulary=True`` decodes without one."""

    name = "vosk"

    def __init__(self, model_path: str | Path, free_vocabulary: bool = False,
                 fillers: Sequence[str] = FILLER_WORDS) -> None:
        self.model_path = Path(model_path)
        self.free_vocabulary = free_vocabulary
        self._fillers = tuple(fillers)
        self._filler_set: frozenset[str] = frozenset()
        self._grammars: dict[tuple[str, ...], list[str]] = {}
        self._thread = EngineThread("vosk")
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
        await self._thread.run(self._model_blocking)

    def grammar(self, expected_phrases: Sequence[str]) -> list[str]:
        """The grammar vosk gets: known-word phrases plus ``[unk]`` (needs the model loaded)."""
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
        answer_words = {w for p in kept for w in p.split()}
        fillers = [w for w in self._fillers if w not in answer_words and model.vosk_model_find_word(w) >= 0]
        self._filler_set = self._filler_set | frozenset(fillers)
        self._grammars[key] = [*kept, *fillers, UNK]
        return self._grammars[key]

    def _open_blocking(self, expected_phrases: Sequence[str]) -> VoskStream:
        import vosk

        model = self._model_blocking()
        if self.free_vocabulary:
            rec = vosk.KaldiRecognizer(model, float(SAMPLE_RATE_HZ))
        else:
            rec = vosk.KaldiRecognizer(model, float(SAMPLE_RATE_HZ), json.dumps(self.grammar(expected_phrases)))
        rec.SetWords(True)
        return VoskStream(self, rec)

    async def open_stream(self, expected_phrases: Sequence[str] = ()) -> VoskStream:
        return await self._thread.run(self._open_blocking, tuple(expected_phrases))

    async def transcribe(self, audio: np.ndarray, expected_phrases: Sequence[str] = ()) -> Recognition:
        return await transcribe_by_stream(self, audio, expected_phrases)

    async def close(self) -> None:
        self._thread.shutdown()
        self._model = None
