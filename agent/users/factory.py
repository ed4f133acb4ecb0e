"""Who answers the robot's questions: builds the UserChannel a run talks to.

``sim``        a simulated person who answers truthfully (or noisily) from the scene's ``intended``
               marks, in text;
``person``     a simulated person with their own view of the table and people's words
               (:mod:`agent.users.person`): they judge each question themselves, hesitate near a
               relation's boundary, and answer from the answer corpus;
``sim-voice``  the same person, but every answer goes through TTS → WAV → the recogniser;
``text``       the keyboard (the headless fallback);
``voice``      microphone and speaker;
``--answers``  replays a file: one answer per line, text or WAV paths.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from agent.disambiguation.channel import UserChannel
from core.clock import Clock
from core.conversation import LISTEN_TIMEOUT_S
from core.errors import BadInputError

if TYPE_CHECKING:  # speech loads only for the channels that speak
    from agent.users.person import TableTruth
    from agent.users.voice import SpeechSettings

USER_KINDS = ("sim", "person", "sim-voice", "text", "voice")
#: The channels that go through speech or text (``answers`` replays ``--answers FILE``).
CHANNEL_KINDS = ("sim-voice", "text", "voice", "answers")

#: How often the dialogue assumes a typed answer (``text``, a text line of ``--answers``) is wrong:
#: on answers nobody had tuned the rules on, the understanding acted against the person's word on
#: 4 of 280 (author c of the answer corpus, 1.4 %; author b, scored before any tuning on it, 9 of
#: 280, 3.2 %; docs/answer_corpus.md). Those are fixed, new phrasings will find new gaps; 3 % also
#: leaves room for slips of the keyboard, which nothing here measures.
TYPED_ERROR_RATE = 0.03
#: For a spoken answer (``voice``, ``ros``, a WAV line of ``--answers``), the typed rate plus the
#: recogniser's held-out figures (README, Speech models): real people's non-answers taken as an
#: answer about 1 % (2 to 3 of 216) and answers heard as another answer 0/138 (under 2.2 % at 95 %).
SPOKEN_ERROR_RATE = 0.06
#: The least error rate assumed for a noisy simulated person: below it the dialogue would trust a
#: flipped answer more than the bench's rounds can check.
SIMULATED_NOISE_FLOOR = 0.1


def assumed_error_rate(kind: str, user_noise: float | None = None, *, spoken: bool = False) -> float:
    """The answer error rate the dialogue assumes for the channel ``kind``.

    A simulated person (``sim``, ``sim-voice``) is trusted unless ``--user-noise P`` makes it flip
    answers, and then assumed wrong with probability ``max(P, 0.1)``. A person's channel (``text``,
    ``voice``, ``ros``, ``answers``; ``spoken`` when a replayed file holds WAVs) is never trusted
    fully: :data:`TYPED_ERROR_RATE` or :data:`SPOKEN_ERROR_RATE`, or ``P`` when given.
    """
    if kind in ("sim", "sim-voice"):
        return max(user_noise, SIMULATED_NOISE_FLOOR) if user_noise else 0.0
    if user_noise is not None:
        return user_noise
    return SPOKEN_ERROR_RATE if spoken or kind in ("voice", "ros") else TYPED_ERROR_RATE


@dataclass(frozen=True)
class UserSettings:
    kind: str = "sim"
    answers_file: str | None = None
    noise_p: float = 0.0
    seed: int = 0
    engine: str = "auto"
    vosk_model: str | None = None
    voice: str | None = None
    rate_wpm: int | None = None
    listen_timeout_s: float = LISTEN_TIMEOUT_S
    save_audio: str | None = None  #: sim-voice: the whole conversation as one WAV
    #: person: the folder of the answer corpus (``*.yaml``); None: the repository's data/answers/corpus
    answer_corpus: str | None = None


def channel_factory(settings: UserSettings) -> Callable[..., UserChannel]:
    """A factory the runtime calls once the world exists (the sim user needs its oracle)."""
    if settings.kind not in USER_KINDS:
        raise BadInputError(f"unknown --user {settings.kind!r} (choose from {', '.join(USER_KINDS)})")
    if not 0.0 <= settings.noise_p <= 1.0:
        raise BadInputError(f"--user-noise must be a probability in [0, 1], got {settings.noise_p}")

    if settings.kind == "person":  # the corpus is read now: a missing one is bad input, before any run
        from agent.users.answer_corpus import DEFAULT_CORPUS_DIR, load_corpus

        corpus = load_corpus(settings.answer_corpus or DEFAULT_CORPUS_DIR)

    def make(is_intended: Callable[[str], bool], clock: Clock, table: TableTruth | None = None) -> UserChannel:
        from agent.users.simulated import SimulatedUser

        if settings.kind == "person":
            from agent.users.answer_corpus import AnswerPhrasing
            from agent.users.person import SimulatedPerson

            if table is None:
                raise BadInputError("--user person needs a simulated table to look at (run or bench, not ros)")
            rng = np.random.default_rng(settings.seed)
            return SimulatedPerson(is_intended, table, AnswerPhrasing(corpus, rng), rng, noise_p=settings.noise_p)

        def sim_user() -> UserChannel:
            return SimulatedUser(is_intended, clock=clock, noise_p=settings.noise_p,
                                 rng=np.random.default_rng(settings.seed))

        if settings.kind == "sim" and settings.answers_file is None:
            return sim_user()
        from agent.users.voice import SpeechSettings

        speech = SpeechSettings(engine=settings.engine, vosk_model=settings.vosk_model, voice=settings.voice,
                                rate=settings.rate_wpm, listen_timeout_s=settings.listen_timeout_s,
                                answers_file=settings.answers_file, save_audio=settings.save_audio)
        kind = "answers" if settings.answers_file is not None else settings.kind
        return make_speech_channel(kind, sim_user() if kind == "sim-voice" else None, speech, clock)

    return make


def make_speech_channel(kind: str, inner_sim_user: UserChannel | None, settings: SpeechSettings, clock: Clock) -> UserChannel:
    """The channel for ``--user``/``--answers``: "sim-voice", "text", "voice" or "answers".

    Speech engines load lazily: a run with the plain simulated user never imports them.
    """
    from agent.users.errors import ChannelSetupError
    from agent.users.keyboard import TextChannel
    from agent.users.replay import ReplayChannel
    from agent.users.voice import SimVoiceChannel, VoiceChannel
    from speech.recognizers import make_recognizer
    from speech.recognizers.base import SpeechToText
    from speech.tts import Pyttsx3Speaker

    if kind == "sim-voice":
        if inner_sim_user is None:
            raise ChannelSetupError("sim-voice needs a simulated user to answer")
        stt = make_recognizer(settings.engine, settings.vosk_model)
        return SimVoiceChannel(inner_sim_user, Pyttsx3Speaker(settings.user_voice), stt, clock,
                               robot_tts=Pyttsx3Speaker(settings.voice, settings.rate), save_audio=settings.save_audio)
    if kind == "text":
        return TextChannel(clock)
    if kind == "answers":
        if not settings.answers_file:
            raise ChannelSetupError("the answers channel needs an answers file (--answers FILE)")
        replay_stt: SpeechToText | None = None
        if ReplayChannel.needs_recognizer(settings.answers_file):
            replay_stt = make_recognizer(settings.engine, settings.vosk_model)
        return ReplayChannel.from_file(settings.answers_file, clock, replay_stt, out=sys.stdout)
    if kind == "voice":
        from speech.audio import MicrophoneSource, SpeakerSink, require_audio_devices

        require_audio_devices()
        stt = make_recognizer(settings.engine, settings.vosk_model)
        sink = SpeakerSink()
        source = MicrophoneSource()
        return VoiceChannel(Pyttsx3Speaker(settings.voice, settings.rate, sink=sink), source, stt, clock)
    raise ChannelSetupError(f"unknown user channel {kind!r}; choose one of {', '.join(CHANNEL_KINDS)}")
