"""A second recogniser for utterances the engine could not place: Whisper (CTranslate2) on the same audio.

Why: the small vosk model loses real people's answers acoustically. On the tuning part, 3 of its
9 misses were a plain "no" that both of vosk's passes heard as "now"; 2 more came out as the stray
word "that". No threshold or filler wins those back (``bench/tune_vosk.py``). Whisper, trained on
far more voices, hears most of them plainly (OpenAI's base model, MIT; see
:mod:`speech.recognizers.whisper_model`). :class:`SecondOpinionRecognizer` wraps an engine: Whisper
is only *asked* when the engine heard speech but took no answer from it
(:func:`needs_second_opinion`), so a sure answer costs nothing more, and it is *believed* only
when its whole reading is one of the turn's answer phrases, its mean token log-probability is at
least :attr:`SecondOpinionRule.min_score` and its no-speech probability at most
:attr:`SecondOpinionRule.max_no_speech`. So Whisper can win back an answer the engine lost, but it
can never overrule an answer the engine heard, and it can never turn noise into an answer by
inventing one ("Thank you.", "Okay." on silence are not taken: they are no phrase, or unsure).

Why a short window: Whisper's encoder is made for 30 s, and on two cores a 30 s window costs
0.57 s (base). CTranslate2 encodes a shorter window; :func:`window_seconds` gives the utterance
plus 0.5 s, at least 3 s: 0.05 s a consult on one thread (0.12 s at the median with two threads
on a loaded machine, the tuning part's first run). Short windows make Whisper
repeat itself ("Up. Up. Up."), so a reading is taken with its repeats collapsed
(:func:`collapse_repeats`).

Each engine's two thresholds (:data:`RULES`) were chosen on its tuning-part results only
(``bench/tune_second_opinion.py --engine E`` prints its grid and exits 1 when the shipped rule is
not its choice) and are reported on the held-out part (``bench/bench_speech.py``,
``tests/speech/test_speech_held_out.py``).
"""

from __future__ import annotations

import math
import threading
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from core.worker import SingleThreadWorker
from speech.errors import RecognizerError
from speech.recognizers.base import (
    WHISPER_PASS,
    Hypothesis,
    Recognition,
    RecognitionStream,
    SpeechToText,
    answer_in,
    as_pcm16,
    grammar_phrases,
    normalise_phrase,
    with_end_of_utterance,
)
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
    texts = [collapse_repeats(t) for t in reading.texts]
    hypotheses = tuple(Hypothesis(text=t, confidence=float(math.exp(s)), source=WHISPER_PASS, answer=answer_in(t, phrases))
                       for t, s in zip(texts, reading.scores))
    alternatives = (*result.alternatives, *hypotheses)
    taken = rule.answer(reading, phrases)
    if not taken:
        return replace(result, alternatives=alternatives)
    return replace(result, text=taken, confidence=float(math.exp(reading.score)), rejected=False,
                   decided_by=WHISPER_PASS, model=model, alternatives=alternatives)


def window_seconds(samples: int) -> int:
    """Whole seconds of window for an utterance of ``samples`` (see the module docstring)."""
    return int(min(MAX_WINDOW_S, max(MIN_WINDOW_S, math.ceil(samples / SAMPLE_RATE_HZ + WINDOW_MARGIN_S))))


_LOADED: dict[tuple[Path, int], tuple[Any, Any, list[int]]] = {}
_LOADING = threading.Lock()


def _loaded(model_dir: Path, threads: int) -> tuple[Any, Any, list[int]]:
    """The model, tokenizer and prompt of ``model_dir``, loaded once a process (about 0.5 s and
    100 MB for base) and shared by every listener: CTranslate2 models may be called from several
    threads at once, and a process with several recognisers (a test run, a ROS node) needs one."""
    key = (model_dir.resolve(), threads)
    with _LOADING:
        if key not in _LOADED:
            _LOADED[key] = _load(model_dir, threads)
        return _LOADED[key]


def _load(model_dir: Path, threads: int) -> tuple[Any, Any, list[int]]:
    from speech.recognizers.whisper_model import ensure_joined

    ensure_joined(model_dir)  # the default model's halves, joined on this worker thread the first time
    try:
        import ctranslate2
        import tokenizers
    except ImportError as exc:
        raise RecognizerError(f"the Whisper second opinion needs ctranslate2 and tokenizers ({exc}); "
                              f"reinstall clarify-bt") from exc
    try:
        model = ctranslate2.models.Whisper(str(model_dir), device="cpu", compute_type="int8", intra_threads=threads)
        tokenizer = tokenizers.Tokenizer.from_file(str(model_dir / "tokenizer.json"))
    except Exception as exc:  # noqa: BLE001 - CTranslate2 raises RuntimeError/ValueError for a bad folder
        raise RecognizerError(f"could not load the Whisper model at {model_dir}: {exc}") from exc
    special = ["<|startoftranscript|>", *(["<|en|>", "<|transcribe|>"] if model.is_multilingual else []),
               "<|notimestamps|>"]
    ids = [tokenizer.token_to_id(t) for t in special]
    prompt = [i for i in ids if i is not None]
    if len(prompt) != len(special):
        raise RecognizerError(f"the Whisper model at {model_dir} has no {special} tokens")
    return model, tokenizer, prompt


class WhisperListener:
    """Whisper through CTranslate2 (int8 on the CPU); blocking, so it runs on its caller's worker thread.

    One thread: on this 2-core machine a consult took 47 ms of wall and 95 ms of CPU with one, and
    74 ms and 133 ms with two (80 tuning clips, idle machine); the utterance is too short to split.
    """

    def __init__(self, model_dir: str | Path, threads: int = 1) -> None:
        self.model_dir = Path(model_dir)
        self.name = self.model_dir.name
        self._threads = threads
        self._model: Any | None = None
        self._tokenizer: Any | None = None
        self._prompt: list[int] = []

    def load_blocking(self) -> None:
        """Load the model, its tokenizer and the prompt (once a process: :func:`_loaded`)."""
        if self._model is None:
            self._model, self._tokenizer, self._prompt = _loaded(self.model_dir, self._threads)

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
        """Let go of the model (the process keeps it loaded for the next listener)."""
        self._model = None
        self._tokenizer = None


#: A whole recording as a live answer reaches Whisper (the helper ``VoskRecognizer.transcribe`` uses too).
as_heard = with_end_of_utterance


@dataclass
class SecondOpinionStream:
    """One utterance: the engine's stream, and the audio kept for Whisper."""

    owner: SecondOpinionRecognizer
    inner: RecognitionStream
    phrases: list[str]
    audio: list[np.ndarray] = field(default_factory=list)

    async def feed(self, chunk: np.ndarray) -> Recognition | None:
        as_pcm16(chunk[:1])  # the engine's own check, before anything is kept
        if len(chunk):
            self.audio.append(np.array(chunk, dtype=np.int16))
        return await self.inner.feed(chunk)

    async def finish(self) -> Recognition:
        result = await self.inner.finish()
        if not self.audio or not needs_second_opinion(result, self.phrases):
            return result
        return await self.owner.consult(result, np.concatenate(self.audio), self.phrases)


class SecondOpinionRecognizer:
    """Any engine, with Whisper asked when the engine heard speech but took no answer.

    Whisper runs on a worker thread of its own, so the event loop only awaits it. The rule is the
    engine's (:data:`RULES`): each was chosen on that engine's tuning-part results.
    """

    def __init__(self, inner: SpeechToText, listener: WhisperListener, rule: SecondOpinionRule | None = None) -> None:
        self.inner = inner
        self.listener = listener
        self.rule = rule or RULES.get(inner.name, SecondOpinionRule())
        self.name = inner.name
        self._thread = SingleThreadWorker("whisper")

    def __getattr__(self, name: str) -> Any:
        """The engine's own attributes (``model_path``, ``decision`` ...) read through the wrapper."""
        if name == "inner":  # not set yet (copying, unpickling): no recursion
            raise AttributeError(name)
        return getattr(self.inner, name)

    async def load(self) -> None:
        """Load the engine's model and Whisper's now (otherwise the first utterance does)."""
        load = getattr(self.inner, "load", None)
        if load is not None:
            await load()
        await self._thread.call(self.listener.load_blocking)

    async def open_stream(self, expected_phrases: Sequence[str] = ()) -> SecondOpinionStream:
        inner = await self.inner.open_stream(expected_phrases)
        return SecondOpinionStream(self, inner, grammar_phrases(expected_phrases))

    async def transcribe(self, audio: np.ndarray, expected_phrases: Sequence[str] = ()) -> Recognition:
        result = await self.inner.transcribe(audio, expected_phrases)
        phrases = grammar_phrases(expected_phrases)
        if not len(audio) or not needs_second_opinion(result, phrases):
            return result
        return await self.consult(result, as_heard(audio), phrases)

    async def consult(self, result: Recognition, audio: np.ndarray, phrases: Sequence[str]) -> Recognition:
        """``result`` with Whisper's readings, and its answer when :attr:`rule` takes it."""
        reading = await self._thread.call(self.listener.hear_blocking, audio)
        return with_second_opinion(result, reading, phrases, self.rule, self.listener.name)

    async def close(self) -> None:
        await self.inner.close()
        self._thread.close(wait=False)
        self.listener.close()


#: Each engine's rule, chosen on its own tuning-part results by ``bench/tune_second_opinion.py``.
#: vosk: see :class:`SecondOpinionRule`. pocketsphinx (Whisper asked on 333 of the 552 tuning clips):
#: the only cheapest point is min_score -2.0 with no no-speech ceiling (cost 22.43 against
#: pocketsphinx alone's 36.25; 24.27 with the ceiling at 0.5): the tuning people's answers 77 ->
#: 99/111, noisy espeak-ng 9 -> 16/18, noisy flite 0 -> 5/12, clean espeak-ng and flite 35 -> 36/36
#: and 17 -> 18/18; but 2 more non-answers taken as yes or no (14 -> 16/357), and still 3 answers
#: taken as another (pocketsphinx's own, which the second opinion never overrules).
RULES: dict[str, SecondOpinionRule] = {
    "vosk": SecondOpinionRule(min_score=-2.0, max_no_speech=0.5),
    "pocketsphinx": SecondOpinionRule(min_score=-2.0, max_no_speech=1.0),
}
