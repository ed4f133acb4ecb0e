"""PocketSphinx recognition with a JSGF grammar: the embedded default, no download needed.

Why: the English acoustic model, dictionary and language model ship inside the ``pocketsphinx``
wheel, so a fresh install can listen with nothing to fetch. Each utterance is decoded against a
JSGF grammar of the expected answers. JSGF has no ``[unk]``, so a plain answer grammar forces
every sound into the nearest answer ("go" → "no"); the grammar therefore also offers *filler*
alternatives (:data:`speech.recognizers.base.FILLER_WORDS`, frequent English words that answer
nothing). Speech that matches a filler better than any answer is rejected.

Before decoding, a faint synthetic noise floor is mixed in (:mod:`speech.recognizers.noise_floor`):
the digital silence of synthesised and zero-padded clips otherwise throws the front end off.

Each utterance starts from a fresh front end and the same cepstral mean (:data:`CMN_PRIOR`): the
decoder is created once and reused, and its live cepstral-mean normalisation otherwise carries the
previous clip's mean into the next, so a clip's result would depend on what was decoded before it
(some clean recordings decode differently in reverse order). Resetting at
``start_utt`` keeps chunked live decoding, costs about 0.03 ms, and makes every result reproducible.

Decoding runs on the engine's worker thread; the decoder is created there once and reused.
"""

from __future__ import annotations

import logging
import os
import time
from collections.abc import Sequence
from typing import Any

import numpy as np

from core.worker import SingleThreadWorker
from speech.errors import RecognizerError
from speech.recognizers.base import (
    CHUNK_SAMPLES,
    FILLER_WORDS,
    FREE_PASS,
    GRAMMAR_PASS,
    Hypothesis,
    Recognition,
    as_pcm16,
    grammar_phrases,
)
from speech.recognizers.noise_floor import DEFAULT_NOISE_FLOOR_DBFS, NoiseFloor
from speech.wav import SAMPLE_RATE_HZ

log = logging.getLogger(__name__)

#: Cepstral mean every utterance starts from: the median cepstral mean of the tuning clips (the
#: answer phrases in six of the eight espeak-ng voices of :mod:`speech.recordings`, all but
#: en-029 and en-gb-x-rp), each decoded from upstream's en-us ``cmninit``
#: (41.00,-5.29,-0.12,5.09,2.48,-4.07,-1.37,-1.78,-5.08,-2.05,-6.45,-1.42,1.17). On the tuning clips
#: plus half the Speech Commands words it was as good as a mean of those words and better than
#: upstream's value (111 against 109 right, none false); the wheel's own 40,3,-1,0… was worst.
#: Phone insertion weight (pocketsphinx ``-pip``); see :class:`PocketSphinxRecognizer`.
PHONE_INSERTION = 5.0

CMN_PRIOR = "42.41,-5.81,-1.35,4.98,-0.60,-4.10,-2.56,-3.13,-4.47,-2.17,-4.32,-1.60,0.58"


def jsgf(phrases: Sequence[str], fillers: Sequence[str]) -> str:
    """A JSGF grammar: one of ``phrases``, or one or more filler words (tagged as rejected)."""
    answers = " | ".join(f"( {p} )" for p in phrases) or "<VOID>"
    body = f"#JSGF V1.0;\ngrammar answers;\npublic <utterance> = <answer> | <filler>;\n<answer> = {answers};\n"
    if fillers:
        body += "<filler> = " + " | ".join(fillers) + ";\n"
    else:
        body = body.replace(" | <filler>", "")
    return body


class PocketSphinxStream:
    """One utterance on the engine's decoder."""

    def __init__(self, engine: PocketSphinxRecognizer, answers: set[str]) -> None:
        self._engine = engine
        self._answers = answers
        level = engine._noise_floor_dbfs
        self._floor = NoiseFloor(level) if level is not None else (lambda chunk: chunk)
        self._samples = 0
        self._last_partial = ""

    def _result(self, partial: bool) -> Recognition:
        decoder = self._engine._decoder
        hyp = decoder.hyp()
        text = hyp.hypstr.strip() if hyp is not None else ""
        audio_s = self._samples / SAMPLE_RATE_HZ
        common: dict[str, Any] = dict(engine=self._engine.name, audio_s=audio_s, model=self._engine.model_name)
        free = self._engine.free_vocabulary
        source = FREE_PASS if free else GRAMMAR_PASS
        confidence = 0.0
        if text and hyp is not None:
            confidence = float(min(1.0, max(0.0, decoder.get_logmath().exp(hyp.prob))))
        seen = (Hypothesis(text=text, confidence=confidence, source=source,
                           answer=text if text in self._answers else ""),) if text and not partial else ()
        if text and not free and text not in self._answers:
            if partial:
                return Recognition(text="", confidence=0.0, partial=True, **common)
            log.debug("pocketsphinx: %r is filler, rejected", text)
            return Recognition(text="", confidence=0.0, rejected=True, alternatives=seen, **common)
        return Recognition(text=text, confidence=confidence, partial=partial, decided_by=source if text else "",
                           alternatives=seen, **common)

    def _feed_blocking(self, chunk: np.ndarray) -> Recognition | None:
        if len(chunk) == 0:
            return None
        self._samples += len(chunk)
        self._engine._decoder.process_raw(as_pcm16(self._floor(chunk)), False, False)
        partial = self._result(partial=True)
        if partial.text == self._last_partial:
            return None
        self._last_partial = partial.text
        return partial

    def _whole_blocking(self, audio: np.ndarray) -> Recognition:
        # pocketsphinx holds the GIL while it decodes: feed short pieces so the event loop gets the
        # interpreter between them (one 2 s call stalled the loop for 0.2 s). Batch mode
        # (``full_utt``) measured no better on our recordings, so live mode it is.
        for start in range(0, len(audio), CHUNK_SAMPLES):
            piece = audio[start:start + CHUNK_SAMPLES]
            self._samples += len(piece)
            self._engine._decoder.process_raw(as_pcm16(self._floor(piece)), False, False)
            time.sleep(0)  # yield the GIL to the event loop between pieces
        return self._finish_blocking()

    def _finish_blocking(self) -> Recognition:
        self._engine._decoder.end_utt()
        return self._result(partial=False)

    async def feed(self, chunk: np.ndarray) -> Recognition | None:
        as_pcm16(chunk[:1])
        return await self._engine._thread.call(self._feed_blocking, chunk)

    async def finish(self) -> Recognition:
        return await self._engine._thread.call(self._finish_blocking)


class PocketSphinxRecognizer:
    """PocketSphinx with the wheel's en-us model and a per-utterance JSGF grammar.

    ``fillers`` is the rejection branch; pass ``()`` to measure the bare answer grammar.
    ``noise_floor_dbfs`` is the level of the synthetic noise floor mixed in before decoding
    (``None``: decode the audio as it is). ``cmn_prior`` is the cepstral mean each utterance starts
    from (13 comma-separated numbers; ``None``: carry the running mean over from the previous
    utterance, so results depend on the order of utterances).
    """

    name = "pocketsphinx"
    model_name = "en-us, bundled with the wheel"

    def __init__(self, fillers: Sequence[str] = FILLER_WORDS,
                 noise_floor_dbfs: float | None = DEFAULT_NOISE_FLOOR_DBFS, cmn_prior: str | None = CMN_PRIOR,
                 free_vocabulary: bool = False, **config: Any) -> None:
        # bestpath off: the lattice rescoring pass picked an empty, all-silence path through our
        # nested JSGF rules (every clip came out "" with the bare answer grammar); the first pass
        # alone heard more of the espeak-ng recordings.
        # pip 5: a phone insertion *bonus* (the default is 1, neutral). Short filler words ("you",
        # "new", "oh") otherwise beat the longer answer they sound like ("yeah", "nope", "no");
        # from 4 to 6.5 it measured the same, at 10 loud white noise was heard as an answer.
        # The measurements: docs/speech-tuning.md.
        self.free_vocabulary = free_vocabulary
        if free_vocabulary:  # the wheel's language model, nothing of ours: the untuned comparison
            noise_floor_dbfs, cmn_prior = None, None
            self._config: dict[str, Any] = dict(config)
        else:
            self._config = {"bestpath": False, "pip": PHONE_INSERTION, **config}  # extra pocketsphinx.Config options
        if cmn_prior is not None:
            self._config.setdefault("cmninit", cmn_prior)
        self._thread = SingleThreadWorker("pocketsphinx")
        self._decoder: Any = None  # a pocketsphinx.Decoder once the engine thread made it
        self._fillers = tuple(fillers)
        if noise_floor_dbfs is not None:
            NoiseFloor(noise_floor_dbfs)  # validates the level here, not at the first utterance
        self._noise_floor_dbfs = noise_floor_dbfs
        if cmn_prior is not None and len(cmn_prior.split(",")) != 13:
            raise RecognizerError(f"pocketsphinx: cmn_prior needs 13 comma-separated numbers, got {cmn_prior!r}")
        self._cmn_prior = cmn_prior
        self._grammars: dict[tuple[str, ...], str] = {}
        self._answer_sets: dict[str, set[str]] = {}

    def _decoder_blocking(self) -> Any:
        if self._decoder is None:
            import pocketsphinx

            try:
                self._decoder = pocketsphinx.Decoder(samprate=SAMPLE_RATE_HZ, loglevel="FATAL", **self._config)
            except Exception as exc:
                raise RecognizerError(f"pocketsphinx could not start with its bundled model: {exc}") from exc
        return self._decoder

    async def load(self) -> None:
        await self._thread.call(self._decoder_blocking)

    def _known(self, phrase: str) -> bool:
        return all(self._decoder_blocking().lookup_word(w) is not None for w in phrase.split())

    def _open_blocking(self, expected_phrases: tuple[str, ...]) -> PocketSphinxStream:
        decoder = self._decoder_blocking()
        if self.free_vocabulary:
            decoder.start_utt()
            return PocketSphinxStream(self, set(grammar_phrases(expected_phrases)))
        phrases = grammar_phrases(expected_phrases)
        key = tuple(phrases)
        name = self._grammars.get(key)
        if name is None:
            kept = [p for p in phrases if self._known(p)]
            for dropped in set(phrases) - set(kept):
                log.warning("pocketsphinx: dropping %r from the grammar, not in its dictionary", dropped)
            if not kept:
                raise RecognizerError("pocketsphinx: none of the expected answers is in its dictionary")
            answers = set(kept)
            fillers = [w for w in self._fillers if w not in {x for p in kept for x in p.split()} and self._known(w)]
            name = f"answers{len(self._grammars)}"
            try:
                decoder.add_jsgf_string(name, jsgf(kept, fillers))
            except ValueError as exc:
                raise RecognizerError(f"pocketsphinx rejected the answer grammar: {exc}") from exc
            self._grammars[key] = name
            self._answer_sets[name] = answers
        decoder.activate_search(name)
        if self._cmn_prior is not None:
            # A fresh front end (cepstral mean from ``cmninit``, noise and pre-emphasis state) for
            # every utterance: set_cmn alone left some state behind (noisy clips still decoded
            # differently after a clean one). Cheap: about 0.03 ms.
            decoder.reinit_feat()
        decoder.start_utt()
        return PocketSphinxStream(self, self._answer_sets[name])

    async def open_stream(self, expected_phrases: Sequence[str] = ()) -> PocketSphinxStream:
        return await self._thread.call(self._open_blocking, tuple(expected_phrases))

    async def transcribe(self, audio: np.ndarray, expected_phrases: Sequence[str] = ()) -> Recognition:
        stream = await self.open_stream(expected_phrases)
        return await self._thread.call(stream._whole_blocking, audio)

    async def close(self) -> None:
        self._thread.close(wait=False)
        self._decoder = None


def bundled_model_dir() -> str:
    """Where the wheel keeps its English model (for messages and the benchmark)."""
    import pocketsphinx

    return os.path.join(os.path.dirname(pocketsphinx.__file__), "model", "en-us")
