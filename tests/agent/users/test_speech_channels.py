"""Voice channels in simulated time: sim-voice, replayed answers, listening with a VAD."""

from __future__ import annotations

import asyncio
from pathlib import Path

import numpy as np
import pytest

from agent.disambiguation.channel import ChannelClosedError, Heard, Question
from core.clock import SimClock
from agent.users.errors import ChannelSetupError
from agent.users.replay import ReplayChannel
from agent.users.voice import SimVoiceChannel
from speech.audio import ArraySource
from speech.listen import listen
from speech.recognizers import make_recognizer
from speech.tts import Pyttsx3Speaker
from speech.wav import read_wav

ROOT = Path(__file__).resolve().parents[3]
Q = Question("Is the banana to the left of the bowl?", "banana", ("banana_1",), ("banana_1", "banana_2"))


class _Says:
    def __init__(self, text: str) -> None:
        self.text = text

    async def say(self, text: str) -> None: ...
    async def ask(self, question: Question, listen_timeout_s: float) -> Heard:
        return Heard(self.text)
    async def close(self) -> None: ...


def _in_clock(coro_fn):  # noqa: ANN001, ANN202
    async def main():  # noqa: ANN202
        clock = SimClock()
        result = await clock.create_task(coro_fn(clock), "dialogue")
        return result, clock.now()
    return asyncio.run(main())


def test_sim_voice_answer_goes_through_tts_and_stt_and_takes_its_time() -> None:
    async def run(clock: SimClock) -> Heard:
        ch = SimVoiceChannel(_Says("yes"), Pyttsx3Speaker("en-gb"), make_recognizer("pocketsphinx"), clock,
                             robot_tts=Pyttsx3Speaker())
        try:
            return await ch.ask(Q, 5.0)
        finally:
            await ch.close()
    heard, now = _in_clock(run)
    assert heard.text == "yes" and heard.audio_s > 0.3
    assert now > heard.audio_s + 1.0  # the question was spoken too, in simulated seconds


def test_replay_channel_replays_text_and_wavs_then_closes(tmp_path: Path) -> None:
    wav = ROOT / "recordings" / "clean" / "yes__gmw-en-us-160.wav"
    answers = tmp_path / "answers.txt"
    answers.write_text(f"no, the other one\n# a comment\n{wav}\n\n")

    async def run(clock: SimClock) -> list[Heard]:
        ch = ReplayChannel.from_file(answers, clock, make_recognizer("pocketsphinx"))
        heard = [await ch.ask(Q, 4.0) for _ in range(3)]
        with pytest.raises(ChannelClosedError):
            await ch.ask(Q, 4.0)
        await ch.close()
        return heard
    heard, now = _in_clock(run)
    assert [h.text for h in heard] == ["no, the other one", "yes", ""]
    assert heard[1].source == str(wav) and now >= 4.0
    assert heard[1].engine == "pocketsphinx (en-us, bundled with the wheel), grammar pass"


def test_replay_channel_rejects_a_bad_wav_before_starting(tmp_path: Path) -> None:
    (tmp_path / "bad.wav").write_bytes(b"not audio")
    (tmp_path / "a.txt").write_text("bad.wav\n")
    with pytest.raises(ChannelSetupError, match=r"a.txt: line 1: .*bad.wav: not a WAV"):
        ReplayChannel.from_file(tmp_path / "a.txt", SimClock(), make_recognizer("pocketsphinx"))


def test_listen_ends_after_silence_and_times_out_on_nothing() -> None:
    audio = read_wav(ROOT / "recordings" / "clean" / "yes__gmw-en-us-160.wav")
    stt = make_recognizer("pocketsphinx")

    async def spoken(clock: SimClock):  # noqa: ANN202
        return await listen(ArraySource(np.concatenate([np.zeros(16000, np.int16), audio]), clock), stt, (), clock,
                            listen_timeout_s=5.0, end_silence_s=0.7)

    async def silent(clock: SimClock):  # noqa: ANN202
        return await listen(ArraySource(np.zeros(1600, np.int16), clock), stt, (), clock, listen_timeout_s=3.0)
    heard, _ = _in_clock(spoken)
    assert heard.recognition.text == "yes"
    assert 1.0 + 0.4 < heard.waited_s < 1.0 + len(audio) / 16000 + 0.9  # stopped ~0.7 s after speech
    nothing, now = _in_clock(silent)
    assert nothing.recognition.text == "" and 3.0 <= now < 3.3
