"""A second recogniser for utterances the engine could not place or placed on one word: Whisper (CTranslate2) on the same audio.

Why: the small vosk model loses real people's answers acoustically. On the tuning part, 3 of its
9 misses were a plain "no" that both of vosk's passes heard as "now"; 2 more came out as the stray
word "that". No threshold or filler wins those back (``bench/tune_vosk.py``). Whisper, trained on
far more voices, hears most of them plainly (OpenAI's base model, MIT; see
:mod:`speech.recognizers.whisper_model`). :class:`SecondOpinionRecognizer` wraps an engine: Whisper
is asked for an answer only when the engine heard speech but took no answer from it
(:func:`needs_second_opinion`), and its answer is *believed* only
when its whole reading is one of the turn's answer phrases, its mean token log-probability is at
least :attr:`SecondOpinionRule.min_score` and its no-speech probability at most
:attr:`SecondOpinionRule.max_no_speech`. So Whisper can win back an answer the engine lost, but it
can never turn noise into an answer by inventing one ("Thank you.", "Okay." on silence are not
taken: they are no phrase, or unsure).

The veto: a one-word answer the engine took is checked too. On the tuning part, every non-answer
vosk took was one word heard as another (flite's "dog" as "no", "house" as "yes", "up" and "nine"
as "nope"), two of them at vosk's full confidence, so no threshold of vosk's own drops them all.
Whisper then hears the audio again, and the engine's word is scored *as Whisper would write it*
(" No.", its log-probability forced through Whisper's decoder, :meth:`WhisperListener.hear_blocking`),
against Whisper's own readings scored the same way. When a reading that holds no answer phrase at all beats every
answer by more than :attr:`SecondOpinionRule.veto_margin` nats, the answer is dropped and the
robot asks again (:func:`vetoed`). Whisper never swaps one answer for another: a reading that holds
an answer phrase only ever supports the engine. Multi-word phrases are not checked: the grammar
does not make "the one on the left" out of a stray word.

Why a short window: Whisper's encoder is made for 30 s, and on two cores a 30 s window costs
0.57 s (base). CTranslate2 encodes a shorter window; :func:`window_seconds` gives the utterance
plus 0.5 s, at least 3 s: 0.05 s a consult on one thread (0.12 s at the median with two threads
on a loaded machine, the tuning part's first run). Short windows make Whisper
repeat itself ("Up. Up. Up."), so a reading is taken with its repeats collapsed
(:func:`collapse_repeats`).

Each engine's three thresholds (:data:`RULES`) were chosen on its tuning-part results only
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
    WHISPER_VETO,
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
    #: for a veto check: each reading's summed token log-probability, forced through the decoder
    totals: tuple[float, ...] = ()
    checked: str = ""  #: the engine's one-word answer that was checked ("" when none)
    checked_total: float = -math.inf  #: its summed log-probability, as Whisper writes it (" No.")

    @property
    def text(self) -> str:
        """The best reading, normalised and with its repeats collapsed ("no")."""
        return collapse_repeats(self.texts[0]) if self.texts else ""

    @property
    def score(self) -> float:
        return self.scores[0] if self.scores else -math.inf


@dataclass(frozen=True)
class SecondOpinionRule:
    """When Whisper's reading is taken, chosen per engine on the tuning part by
    :mod:`agent.tuning.second_opinion` (``bench/tune_second_opinion.py``).

    The rescue takes the strictest of the cheapest grid points (the highest score floor, then the
    lowest no-speech ceiling): a looser point lets more non-answers through for no answer more. The
    veto takes the middle of the cheapest run of margins, the furthest from both dropping answers
    and keeping non-answers. What each engine's choice traded, measured: docs/speech-tuning.md.
    """

    min_score: float = -2.0
    max_no_speech: float = 0.5
    #: nats by which a reading holding no answer must beat the engine's one-word answer to veto it
    #: (None: no veto). Chosen on the tuning part by ``bench/tune_second_opinion.py``.
    veto_margin: float | None = None

    def answer(self, reading: WhisperReading, phrases: Sequence[str]) -> str:
        """The answer phrase Whisper's reading is, when it is sure enough; "" otherwise."""
        text = reading.text
        if text in phrases and reading.score >= self.min_score and reading.no_speech <= self.max_no_speech:
            return text
        return ""


def veto_margin(reading: WhisperReading, phrases: Sequence[str]) -> float:
    """How far the engine's checked answer leads Whisper's best reading that holds no answer phrase
    (nats, summed log-probabilities); +inf when every reading holds an answer or none was checked.

    The lead side is the checked word or any reading holding an answer phrase (" Yeah." supports a
    "yes": the rule never swaps answers); the other side is any reading with no answer phrase in
    it, digits included (" 9 9 9" for "nine")."""
    if not reading.checked or not reading.totals:
        return math.inf
    answer, other = reading.checked_total, -math.inf
    for text, total in zip(reading.texts, reading.totals):
        if not text.strip():
            continue
        if answer_in(collapse_repeats(text), phrases):
            answer = max(answer, total)
        else:
            other = max(other, total)
    return answer - other


def vetoed(reading: WhisperReading, phrases: Sequence[str], rule: SecondOpinionRule) -> bool:
    """Whether ``rule`` drops the engine's checked answer on Whisper's ``reading``."""
    return rule.veto_margin is not None and veto_margin(reading, phrases) < rule.veto_margin


def one_word_answer(result: Recognition, phrases: Sequence[str]) -> str:
    """The one-word answer phrase the engine took ("no", "left"), which the veto checks; "" for
    none or for a longer phrase."""
    if result.rejected or not result.text:
        return ""
    phrase = result.text if result.text in phrases else answer_in(result.text, phrases)
    return phrase if phrase and " " not in phrase else ""


def as_whisper_writes(phrase: str) -> str:
    """A one-word phrase the way Whisper writes a word said alone: " No.", " Left."."""
    return f" {phrase[:1].upper()}{phrase[1:]}."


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
    if reading.checked:
        if reading.checked == one_word_answer(result, phrases) and vetoed(reading, phrases, rule):
            return replace(result, text="", confidence=0.0, rejected=True, decided_by=WHISPER_VETO, model=model,
                           alternatives=alternatives)
        return replace(result, alternatives=alternatives)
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

    def hear_blocking(self, audio: np.ndarray, check: str = "") -> WhisperReading:
        """Whisper's n-best for one utterance (16 kHz mono int16); with ``check`` (the engine's
        one-word answer), also that word's and each reading's summed log-probability, forced
        through the decoder (about 12 ms each on one thread), for :func:`vetoed`."""
        import ctranslate2

        self.load_blocking()
        seconds = window_seconds(len(audio))
        samples = np.asarray(audio, dtype=np.float32) / 32768.0
        features = log_mel(samples, seconds)
        model: Any = self._model
        encoded = np.asarray(model.encode(ctranslate2.StorageView.from_array(
            np.ascontiguousarray(features, dtype=np.float32)), to_cpu=True))
        result = model.generate(ctranslate2.StorageView.from_array(encoded), [self._prompt], beam_size=BEAM_SIZE,
                                num_hypotheses=NUM_HYPOTHESES, return_scores=True, return_no_speech_prob=True,
                                max_length=MAX_TOKENS)[0]
        tokenizer: Any = self._tokenizer
        reading = WhisperReading(texts=tuple(tokenizer.decode(ids) for ids in result.sequences_ids),
                                 scores=tuple(float(s) for s in result.scores),
                                 no_speech=float(result.no_speech_prob), seconds=float(seconds))
        if not check:
            return reading
        sequences = [tokenizer.encode(as_whisper_writes(check), add_special_tokens=False).ids,
                     *(list(ids) for ids in result.sequences_ids if len(ids))]
        batch = ctranslate2.StorageView.from_array(np.ascontiguousarray(np.repeat(encoded, len(sequences), axis=0)))
        aligned = model.align(batch, self._prompt, sequences, [seconds * 100] * len(sequences))
        sums = [float(sum(math.log(max(p, 1e-30)) for p in a.text_token_probs)) for a in aligned]
        totals = iter(sums[1:])
        return replace(reading, totals=tuple(next(totals) if len(ids) else -math.inf for ids in result.sequences_ids),
                       checked=check, checked_total=sums[0])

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
        if not self.audio:
            return result
        return await self.owner.second_opinion(result, np.concatenate(self.audio), self.phrases)


class SecondOpinionRecognizer:
    """A :class:`~speech.recognizers.base.SpeechToText` that wraps any engine and asks Whisper when
    the engine heard speech but took no answer, and to check a one-word answer it took (when its
    rule has a veto).

    Why a wrapper: the engines stay unaware of Whisper, and every caller gets the second opinion by
    asking the factory for a recogniser. It offers the protocol and, by name, what callers read of
    the engine (:attr:`name`, :attr:`model_path`); anything else is the engine's, on :attr:`inner`.
    Whisper runs on a worker thread of its own, so the event loop only awaits it. The rule is the
    engine's (:data:`RULES`): each was chosen on that engine's tuning-part results.
    """

    def __init__(self, inner: SpeechToText, listener: WhisperListener, rule: SecondOpinionRule | None = None) -> None:
        self.inner = inner
        self.listener = listener
        self.rule = rule or RULES.get(inner.name, SecondOpinionRule())
        self.name = inner.name
        self._thread = SingleThreadWorker("whisper")

    @property
    def model_path(self) -> Path | None:
        """The engine's model folder, for the labels of who decided; None for a bundled model."""
        path = getattr(self.inner, "model_path", None)  # not every engine has one (SpeechToText does not say)
        return Path(path) if path is not None else None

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
        if not len(audio):
            return result
        return await self.second_opinion(result, as_heard(audio), grammar_phrases(expected_phrases))

    async def second_opinion(self, result: Recognition, audio: np.ndarray, phrases: Sequence[str]) -> Recognition:
        """``result`` as the engine gave it, or with Whisper asked: for the answer the engine could
        not place, or to check the one-word answer it took (when :attr:`rule` has a veto)."""
        if needs_second_opinion(result, phrases):
            return await self.consult(result, audio, phrases)
        check = one_word_answer(result, phrases) if self.rule.veto_margin is not None else ""
        return await self.consult(result, audio, phrases, check) if check else result

    async def consult(self, result: Recognition, audio: np.ndarray, phrases: Sequence[str], check: str = "") -> Recognition:
        """``result`` with Whisper's readings, and its answer (or its veto of ``check``) when :attr:`rule` says so."""
        reading = await self._thread.call(self.listener.hear_blocking, audio, check)
        return with_second_opinion(result, reading, phrases, self.rule, self.listener.name)

    async def close(self) -> None:
        await self.inner.close()
        self._thread.close(wait=False)
        self.listener.close()


#: Each engine's rule, chosen on its own tuning-part results by :mod:`agent.tuning.second_opinion`
#: (what each traded: docs/speech-tuning.md). pocketsphinx's rescue has no no-speech ceiling: it
#: wins back many real answers for two more non-answers taken, which its veto then more than drops.
RULES: dict[str, SecondOpinionRule] = {
    "vosk": SecondOpinionRule(min_score=-2.0, max_no_speech=0.5, veto_margin=-5.0),
    "pocketsphinx": SecondOpinionRule(min_score=-2.0, max_no_speech=1.0, veto_margin=-4.0),
}
