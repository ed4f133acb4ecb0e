"""A second recogniser for utterances vosk could not place: Whisper (CTranslate2) on the same audio.

Why: the small vosk model loses real people's answers acoustically. On the tuning part, 3 of its
9 misses were a plain "no" that both of vosk's passes heard as "now"; 2 more came out as the stray
word "that". No threshold or filler wins those back (``bench/tune_vosk.py``). Whisper, trained on
far more voices, hears most of them plainly (OpenAI's base model, MIT; see
:mod:`speech.recognizers.whisper_model`). It is only *asked* when vosk heard speech but took no
answer from it (:func:`needs_second_opinion`), so a sure vosk answer costs nothing more, and it is
*believed* only when its whole reading is one of the turn's answer phrases, its mean token
log-probability is at least :attr:`SecondOpinionRule.min_score` and its no-speech probability
at most :attr:`SecondOpinionRule.max_no_speech`. So Whisper can win back an answer vosk lost, but
it can never overrule an answer vosk heard, and it can never turn noise into an answer by
inventing one ("Thank you.", "Okay." on silence are not taken: they are no phrase, or unsure).

Why a short window: Whisper's encoder is made for 30 s, and on two cores a 30 s window costs
0.57 s (base). CTranslate2 encodes a shorter window; :func:`window_seconds` gives the utterance
plus 0.5 s, at least 3 s: 0.12 s at the median on the tuning part. Short windows make Whisper
repeat itself ("Up. Up. Up."), so a reading is taken with its repeats collapsed
(:func:`collapse_repeats`).

The rule's two thresholds were chosen on the tuning part only (``bench/tune_second_opinion.py``
prints its grid and exits 1 when the shipped rule is not its choice) and are reported on the
held-out part (``bench/bench_speech.py``, ``tests/speech/test_speech_held_out.py``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from speech.errors import RecognizerError
from speech.recognizers.base import WHISPER_PASS, Hypothesis, Recognition, answer_in, normalise_phrase
from speech.recognizers.whisper_features import log_mel
from speech.wav import SAMPLE_RATE_HZ

#: Seconds of window beyond the utterance, and the shortest window (see the module docstring).
WINDOW_MARGIN_S = 0.5
MIN_WINDOW_S = 3
MAX_WINDOW_S = 30
#: Readings asked of Whisper's beam (the n-best that ``transcribe --json`` shows).
NUM_HYPOTHESES = 3
BEAM_SIZE = 5
MAX_TOKENS = 30


@dataclass(frozen=True)
class WhisperReading:
    """What Whisper heard in one utterance: its n-best, best first."""

    texts: tuple[str, ...]  #: as Whisper wrote them (" No. No.")
    scores: tuple[float, ...]  #: mean token log-probability of each
    no_speech: float  #: Whisper's probability that the window holds no speech
    seconds: float = 0.0  #: the window decoded

    @property
    def text(self) -> str:
        """The best reading, normalised and with its repeats collapsed ("no")."""
        return collapse_repeats(self.texts[0]) if self.texts else ""

    @property
    def score(self) -> float:
        return self.scores[0] if self.scores else -math.inf


@dataclass(frozen=True)
class SecondOpinionRule:
    """When Whisper's reading is taken (chosen on the tuning part by ``bench/tune_second_opinion.py``).

    The rule's grid: min_score -3.0 to -0.3, max_no_speech 0.1 to 1.0, on the 552 tuning clips
    (Whisper asked on 341 of them). The cheapest points (cost 5.23 against vosk alone's 7.32: the
    tuning people's answers 102 -> 107/111, noisy flite 9 -> 10/12, no non-answer more taken as yes
    or no, no answer taken as another) are min_score -3.0 to -2.0 with max_no_speech 0.5 to 1.0;
    the rule takes the strictest of them. At min_score -1.5 or max_no_speech 0.4 a real answer is
    lost again (cost 5.83, 5.53).
    """

    min_score: float = -2.0
    max_no_speech: float = 0.5

    def answer(self, reading: WhisperReading, phrases: Sequence[str]) -> str:
        """The answer phrase Whisper's reading is, when it is sure enough; "" otherwise."""
        text = reading.text
        if text in phrases and reading.score >= self.min_score and reading.no_speech <= self.max_no_speech:
            return text
        return ""


def collapse_repeats(text: str) -> str:
    """``text`` normalised, and a reading that is one phrase said again and again made that phrase
    ("No. No." -> "no", "up up up" -> "up"); anything else only normalised."""
    words = normalise_phrase(text).split()
    for period in range(1, len(words) // 2 + 1):
        if all(words[i] == words[i % period] for i in range(len(words))):
            return " ".join(words[:period])
    return " ".join(words)


def needs_second_opinion(result: Recognition, phrases: Sequence[str]) -> bool:
    """Whether vosk heard speech but took no answer from it: nothing (a rejection), or a stray
    reading that is no phrase and holds none ("that", "the one")."""
    if not result.text:
        return result.rejected
    return result.text not in phrases and not answer_in(result.text, phrases)


def with_second_opinion(result: Recognition, reading: WhisperReading, phrases: Sequence[str],
                        rule: SecondOpinionRule, model: str) -> Recognition:
    """``result`` with Whisper's readings among its alternatives, and Whisper's answer when the rule
    takes it (a pure function, so the tuning script replays the engine's very rule)."""
    hypotheses = tuple(Hypothesis(text=collapse_repeats(t), confidence=float(math.exp(s)), source=WHISPER_PASS,
                                  answer=answer_in(collapse_repeats(t), phrases))
                       for t, s in zip(reading.texts, reading.scores))
    alternatives = (*result.alternatives, *hypotheses)
    taken = rule.answer(reading, phrases)
    if not taken:
        return replace(result, alternatives=alternatives)
    return replace(result, text=taken, confidence=float(math.exp(reading.score)), rejected=False,
                   decided_by=WHISPER_PASS, model=model, alternatives=alternatives)


def window_seconds(samples: int) -> int:
    """Whole seconds of window for an utterance of ``samples`` (see the module docstring)."""
    return int(min(MAX_WINDOW_S, max(MIN_WINDOW_S, math.ceil(samples / SAMPLE_RATE_HZ + WINDOW_MARGIN_S))))


class WhisperListener:
    """Whisper through CTranslate2 (int8 on the CPU); blocking, so it runs on its caller's worker thread."""

    def __init__(self, model_dir: str | Path, threads: int = 2) -> None:
        self.model_dir = Path(model_dir)
        self.name = self.model_dir.name
        self._threads = threads
        self._model: Any | None = None
        self._tokenizer: Any | None = None
        self._prompt: list[int] = []

    def load_blocking(self) -> None:
        """Load the model, its tokenizer and the prompt (once; about 0.3 s for base)."""
        if self._model is not None:
            return
        try:
            import ctranslate2
            import tokenizers
        except ImportError as exc:
            raise RecognizerError(f"the Whisper second opinion needs ctranslate2 and tokenizers ({exc}); "
                                  f"reinstall clarify-bt") from exc
        try:
            model = ctranslate2.models.Whisper(str(self.model_dir), device="cpu", compute_type="int8",
                                               intra_threads=self._threads)
            tokenizer = tokenizers.Tokenizer.from_file(str(self.model_dir / "tokenizer.json"))
        except Exception as exc:  # noqa: BLE001 - CTranslate2 raises RuntimeError/ValueError for a bad folder
            raise RecognizerError(f"could not load the Whisper model at {self.model_dir}: {exc}") from exc
        special = ["<|startoftranscript|>", *(["<|en|>", "<|transcribe|>"] if model.is_multilingual else []),
                   "<|notimestamps|>"]
        ids = [tokenizer.token_to_id(t) for t in special]
        prompt = [i for i in ids if i is not None]
        if len(prompt) != len(special):
            raise RecognizerError(f"the Whisper model at {self.model_dir} has no {special} tokens")
        self._model, self._tokenizer, self._prompt = model, tokenizer, prompt

    def hear_blocking(self, audio: np.ndarray) -> WhisperReading:
        """Whisper's n-best for one utterance (16 kHz mono int16)."""
        import ctranslate2

        self.load_blocking()
        seconds = window_seconds(len(audio))
        samples = np.asarray(audio, dtype=np.float32) / 32768.0
        features = log_mel(samples, seconds)
        model: Any = self._model
        result = model.generate(ctranslate2.StorageView.from_array(np.ascontiguousarray(features, dtype=np.float32)),
                                [self._prompt], beam_size=BEAM_SIZE, num_hypotheses=NUM_HYPOTHESES,
                                return_scores=True, return_no_speech_prob=True, max_length=MAX_TOKENS)[0]
        tokenizer: Any = self._tokenizer
        return WhisperReading(texts=tuple(tokenizer.decode(ids) for ids in result.sequences_ids),
                              scores=tuple(float(s) for s in result.scores),
                              no_speech=float(result.no_speech_prob), seconds=float(seconds))

    def close(self) -> None:
        self._model = None
        self._tokenizer = None
