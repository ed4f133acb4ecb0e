"""Who answers the robot's questions: builds the UserChannel a run talks to.

``sim``        a simulated person who answers truthfully (or noisily) from the scene's ``intended``
               marks, in text;
``sim-voice``  the same person, but every answer goes through TTS → WAV → the recogniser;
``text``       the keyboard (the headless fallback);
``voice``      microphone and speaker;
``--answers``  replays a file: one answer per line, text or WAV paths.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from agent.disambiguation.channel import UserChannel
from core.clock import Clock
from core.errors import BadInputError

USER_KINDS = ("sim", "sim-voice", "text", "voice")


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
    listen_timeout_s: float = 8.0
    save_audio: str | None = None  #: sim-voice: the whole conversation as one WAV


def channel_factory(settings: UserSettings) -> Callable[[Callable[[str], bool], Clock], UserChannel]:
    """A factory the runtime calls once the world exists (the sim user needs its oracle)."""
    if settings.kind not in USER_KINDS:
        raise BadInputError(f"unknown --user {settings.kind!r} (choose from {', '.join(USER_KINDS)})")
    if not 0.0 <= settings.noise_p <= 1.0:
        raise BadInputError(f"--user-noise must be a probability in [0, 1], got {settings.noise_p}")

    def make(is_intended: Callable[[str], bool], clock: Clock) -> UserChannel:
        from agent.users.simulated import SimulatedUser

        def sim_user() -> UserChannel:
            return SimulatedUser(is_intended, clock=clock, noise_p=settings.noise_p,
                                 rng=np.random.default_rng(settings.seed))

        if settings.kind == "sim" and settings.answers_file is None:
            return sim_user()
        from agent.users.voice import SpeechSettings, make_channel

        speech = SpeechSettings(engine=settings.engine, vosk_model=settings.vosk_model, voice=settings.voice,
                                rate=settings.rate_wpm, listen_timeout_s=settings.listen_timeout_s,
                                answers_file=settings.answers_file, save_audio=settings.save_audio)
        kind = "answers" if settings.answers_file is not None else settings.kind
        return make_channel(kind, sim_user() if kind == "sim-voice" else None, speech, clock)

    return make
