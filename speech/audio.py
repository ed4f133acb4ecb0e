"""Audio sources and sinks: the microphone and speaker (sounddevice), and WAV-backed stand-ins.

Why behind one interface: the listening loop (:mod:`speech.listen`) reads 16 kHz mono int16 chunks
from an :class:`AudioSource` and never knows whether a person or a file is talking, so tests run the
same code in simulated time with WAV files. sounddevice calls back on PortAudio's thread; frames
reach the event loop through ``call_soon_threadsafe`` and an asyncio queue.
"""

from __future__ import annotations

import asyncio
from collections.abc import AsyncIterator
from typing import Any, Protocol

import numpy as np

from core.clock import Clock
from speech.errors import AudioDeviceError
from speech.wav import SAMPLE_RATE_HZ

#: Chunk length for live audio and replay (seconds): 100 ms.
CHUNK_S = 0.1


class AudioSource(Protocol):
    def chunks(self) -> AsyncIterator[np.ndarray]:
        """16 kHz mono int16 chunks, as they arrive."""

    async def close(self) -> None: ...


class AudioSink(Protocol):
    async def play(self, audio: np.ndarray) -> None:
        """Play 16 kHz mono int16 audio to the end."""


class ArraySource:
    """Pre-recorded audio played out in clock time, then silence (a WAV standing in for a person)."""

    def __init__(self, audio: np.ndarray, clock: Clock, chunk_s: float = CHUNK_S, trailing_silence_s: float = 30.0) -> None:
        self._audio = np.asarray(audio, dtype=np.int16)
        self._clock = clock
        self._chunk = int(chunk_s * SAMPLE_RATE_HZ)
        self._trailing = int(trailing_silence_s * SAMPLE_RATE_HZ)

    async def chunks(self) -> AsyncIterator[np.ndarray]:
        total = len(self._audio) + self._trailing
        for start in range(0, total, self._chunk):
            piece = self._audio[start:start + self._chunk]
            if len(piece) < self._chunk:
                piece = np.concatenate([piece, np.zeros(self._chunk - len(piece), np.int16)])
            await self._clock.sleep(self._chunk / SAMPLE_RATE_HZ)  # the chunk takes its time to arrive
            yield piece

    async def close(self) -> None:
        return None


class MicrophoneSource:
    """The default microphone via sounddevice; raises :class:`AudioDeviceError` when there is none."""

    def __init__(self, device: Any | None = None, chunk_s: float = CHUNK_S) -> None:
        self._device = device
        self._blocksize = int(chunk_s * SAMPLE_RATE_HZ)
        self._stream: Any | None = None

    async def chunks(self) -> AsyncIterator[np.ndarray]:
        import sounddevice as sd

        loop = asyncio.get_running_loop()
        queue: asyncio.Queue[np.ndarray] = asyncio.Queue()

        def callback(indata: np.ndarray, frames: int, time_info: Any, status: Any) -> None:
            loop.call_soon_threadsafe(queue.put_nowait, indata[:, 0].copy())

        try:
            self._stream = sd.InputStream(samplerate=SAMPLE_RATE_HZ, channels=1, dtype="int16",
                                          blocksize=self._blocksize, device=self._device, callback=callback)
            self._stream.start()
        except Exception as exc:  # noqa: BLE001 - PortAudioError, ValueError for no device
            raise AudioDeviceError(f"no usable microphone: {exc} (try --user text)") from exc
        try:
            while True:
                yield await queue.get()
        finally:
            await self.close()

    async def close(self) -> None:
        if self._stream is not None:
            stream, self._stream = self._stream, None
            await asyncio.to_thread(stream.close)


class SpeakerSink:
    """The default speaker via sounddevice: one blocking write of the whole utterance, on a worker thread.

    Why not ``sounddevice.play``: it feeds PortAudio from a Python callback, which needs the GIL every
    block, so on a busy process (physics, decoding) a late callback would be an underrun, a gap of
    silence inside the robot's sentence. A blocking write hands PortAudio all the samples at once and
    waits in C, without the GIL; closing the stream waits until they have been played.
    """

    def __init__(self, device: Any | None = None) -> None:
        self._device = device

    def _play_blocking(self, audio: np.ndarray) -> None:
        import sounddevice as sd

        samples = np.ascontiguousarray(np.asarray(audio, dtype=np.int16).reshape(-1, 1))
        try:
            with sd.OutputStream(samplerate=SAMPLE_RATE_HZ, channels=1, dtype="int16", device=self._device,
                                 latency="high") as stream:
                stream.write(samples)
        except Exception as exc:  # noqa: BLE001
            raise AudioDeviceError(f"no usable speaker: {exc} (use -o out.wav or --user text)") from exc

    async def play(self, audio: np.ndarray) -> None:
        await asyncio.to_thread(self._play_blocking, audio)


def require_audio_devices(need_input: bool = True, need_output: bool = True) -> None:
    """Fail early, in one line, when there is no microphone or speaker (before the robot moves)."""
    try:
        import sounddevice as sd
    except OSError as exc:  # PortAudio itself is missing
        raise AudioDeviceError(f"no audio system ({exc}); install libportaudio2, or use --user text") from exc
    for kind, needed in (("input", need_input), ("output", need_output)):
        if not needed:
            continue
        try:
            sd.query_devices(kind=kind)
        except Exception as exc:  # sounddevice raises PortAudioError or ValueError here
            what = "microphone" if kind == "input" else "speaker"
            raise AudioDeviceError(f"no {what} found ({exc}); use --user text or --answers FILE") from exc
