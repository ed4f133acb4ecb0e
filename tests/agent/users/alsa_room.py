"""A room for microphone tests: ALSA devices backed by two FIFOs, a scripted person and an ear.

Why this shape: ``clarify-bt run --user voice`` must be tested through the stack a person uses
(sounddevice → PortAudio → ALSA), with no sound card. ALSA's ``file`` plugin gives capture and
playback devices on top of the ``null`` device, but ``null`` is not paced: reading a regular file
it captures millions of frames a second, and it plays a minute of speech in a few milliseconds.
So both files are FIFOs, and this module does the pacing a sound card does:

* **capture** (``infile``): a *person* thread writes 100 ms blocks (1600 frames, the chunk
  :class:`speech.audio.MicrophoneSource` asks for) on the wall clock's beat: background (silence or
  noise) mixed with whatever the person is saying. Each write is a whole block of at most
  ``PIPE_BUF`` bytes, so it is atomic and PortAudio never reads half a block (a short read would be
  padded with silence). The FIFO is opened read-write and non-blocking with a one-page buffer: it
  never blocks PortAudio's open while it lists devices (the hang a plain FIFO has), and a block
  nobody reads is dropped, as a microphone's sound is lost when no stream is open.
* **playback** (``file``): an *ear* thread reads what the robot says no faster than real time
  (PortAudio's writes block on the one-page pipe), and keeps it with the time it was heard, so the
  test knows when a question started and ended and can transcribe it.

The ALSA configuration goes in ``$HOME/.asoundrc`` of a scratch home the run is started with.
The person reacts to the robot: :class:`Room` calls ``on_robot_starts(room, t)`` when the robot
starts to speak, ``on_robot_sound(room, samples)`` with each block of what it says (so a person can
follow the words as they come), and ``on_robot_quiet(room, utterance)`` each time it has spoken and
then been quiet for ``quiet_s``; the callbacks schedule what the person says with :meth:`Room.say_at`.
"""

from __future__ import annotations

import errno
import fcntl
import os
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

RATE_HZ = 16000
BLOCK_FRAMES = 1600  #: 100 ms, the chunk MicrophoneSource reads
BLOCK_S = BLOCK_FRAMES / RATE_HZ
_F_SETPIPE_SZ = 1031  # fcntl.F_SETPIPE_SZ (Python 3.10+ has it on Linux; spelled out for clarity)
#: Samples above this (|x|) count as the robot speaking.
_SOUND_LEVEL = 300


ASOUNDRC = """# written by tests/agent/users/alsa_room.py: capture and playback through FIFOs on the null device
pcm.!default {{
  type asym
  playback.pcm "room_speaker"
  capture.pcm "room_microphone"
}}
pcm.room_speaker {{
  type file
  slave.pcm "null"
  file "{playback}"
  format "raw"
}}
pcm.room_microphone {{
  type file
  slave.pcm "null"
  file "/dev/null"
  infile "{capture}"
  format "raw"
}}
"""


@dataclass
class Utterance:
    """Something the robot said, as the ear heard it (wall-clock times, ``time.monotonic``)."""

    start_t: float
    end_t: float
    audio: np.ndarray


@dataclass
class Room:
    """The FIFOs, the ALSA configuration, the person and the ear (start with :meth:`open`)."""

    home: Path
    background: Callable[[int], np.ndarray] | None = None  #: frames → background block (None: silence)
    on_robot_quiet: Callable[[Room, Utterance], None] | None = None
    on_robot_starts: Callable[[Room, float], None] | None = None  #: called with the start time
    on_robot_sound: Callable[[Room, np.ndarray], None] | None = None  #: each block of an utterance
    quiet_s: float = 0.4
    utterances: list[Utterance] = field(default_factory=list)
    said: list[tuple[float, float]] = field(default_factory=list)  #: (start_t, end_t) of the person's words
    dropped_blocks: int = 0

    def __post_init__(self) -> None:
        self._lock = threading.Lock()
        self._speech: list[tuple[float, np.ndarray]] = []  # (start_t, audio) scheduled
        self._stop = threading.Event()
        self._threads: list[threading.Thread] = []

    # -- set-up ------------------------------------------------------------------------------------

    def open(self) -> Room:
        self.home.mkdir(parents=True, exist_ok=True)
        capture, playback = self.home / "microphone.fifo", self.home / "speaker.fifo"
        for fifo in (capture, playback):
            os.mkfifo(fifo)
        (self.home / ".asoundrc").write_text(ASOUNDRC.format(capture=capture, playback=playback))
        self._capture_fd = os.open(capture, os.O_RDWR | os.O_NONBLOCK)
        self._playback_fd = os.open(playback, os.O_RDWR)
        for fd in (self._capture_fd, self._playback_fd):
            fcntl.fcntl(fd, _F_SETPIPE_SZ, 4096)
        self._threads = [threading.Thread(target=self._person, name="room-person", daemon=True),
                         threading.Thread(target=self._ear, name="room-ear", daemon=True)]
        for thread in self._threads:
            thread.start()
        return self

    def env(self, base: dict[str, str] | None = None) -> dict[str, str]:
        """The environment a run needs to use this room's devices (its HOME holds ``.asoundrc``)."""
        env = dict(os.environ if base is None else base)
        env["HOME"] = str(self.home)
        env.pop("XDG_CONFIG_HOME", None)
        env.pop("ALSA_CONFIG_PATH", None)
        return env

    def close(self) -> None:
        self._stop.set()
        for thread in self._threads:
            thread.join(timeout=2)
        for fd in (self._capture_fd, self._playback_fd):
            os.close(fd)

    # -- the person --------------------------------------------------------------------------------

    def say_at(self, start_t: float, audio: np.ndarray) -> None:
        """Schedule ``audio`` (16 kHz int16) to be spoken into the microphone from ``start_t``."""
        audio = np.asarray(audio, dtype=np.int16)
        with self._lock:
            self._speech.append((start_t, audio))
            self.said.append((start_t, start_t + len(audio) / RATE_HZ))

    def _block(self, t0: float) -> np.ndarray:
        block = (self.background(BLOCK_FRAMES) if self.background else np.zeros(BLOCK_FRAMES)).astype(np.float64)
        with self._lock:
            for start_t, audio in self._speech:
                offset = int(round((t0 - start_t) * RATE_HZ))
                if offset + BLOCK_FRAMES <= 0 or offset >= len(audio):
                    continue
                lo, hi = max(0, offset), min(len(audio), offset + BLOCK_FRAMES)
                block[lo - offset:hi - offset] += audio[lo:hi]
        return np.clip(np.round(block), -32768, 32767).astype("<i2")

    def _person(self) -> None:
        start = time.monotonic()
        n = 0
        while not self._stop.is_set():
            t0 = start + n * BLOCK_S
            delay = t0 - time.monotonic()
            if delay > 0:
                time.sleep(delay)
            try:
                os.write(self._capture_fd, self._block(t0).tobytes())
            except BlockingIOError:
                self.dropped_blocks += 1  # nobody is recording: the sound is lost
            except OSError as exc:
                if exc.errno != errno.EAGAIN:
                    raise
            n += 1

    # -- the ear -----------------------------------------------------------------------------------

    def _ear(self) -> None:
        heard_until = time.monotonic()  # the time the last byte read "plays" until
        current: list[np.ndarray] = []
        current_start = current_end = 0.0
        pending = b""
        os.set_blocking(self._playback_fd, False)
        while not self._stop.is_set():
            try:
                data = os.read(self._playback_fd, 3200)
            except BlockingIOError:
                data = b""
            now = time.monotonic()
            if data:
                data, pending = pending + data, b""
                if len(data) % 2:
                    data, pending = data[:-1], data[-1:]
                samples = np.frombuffer(data, dtype="<i2").astype(np.int16)
                start_t = max(heard_until, now)
                heard_until = start_t + len(samples) / RATE_HZ
                loud = np.nonzero(np.abs(samples.astype(np.int32)) > _SOUND_LEVEL)[0]
                if len(loud):
                    if not current:
                        current_start = start_t + loud[0] / RATE_HZ
                        if self.on_robot_starts is not None:
                            self.on_robot_starts(self, current_start)
                    current_end = start_t + (loud[-1] + 1) / RATE_HZ
                if current or len(loud):
                    current.append(samples)
                    if self.on_robot_sound is not None:
                        self.on_robot_sound(self, samples)
                delay = heard_until - time.monotonic() - 0.05  # stay about one block ahead
                if delay > 0:
                    time.sleep(delay)
                continue
            if current and now - current_end >= self.quiet_s and now >= heard_until:
                utterance = Utterance(current_start, current_end, np.concatenate(current))
                self.utterances.append(utterance)
                current = []
                if self.on_robot_quiet is not None:
                    self.on_robot_quiet(self, utterance)
            time.sleep(0.01)
