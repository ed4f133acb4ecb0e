"""The keyboard channel (``--user text``): the question printed, the answer typed.

Why its own module: the headless fallback when there is no microphone, and the one channel that
reads stdin; its reader thread keeps a blocking ``readline`` out of the event loop.
"""

from __future__ import annotations

import asyncio
import sys
import threading
from typing import TextIO

from agent.disambiguation.channel import ChannelClosedError, Heard, Question
from core.clock import Clock


class TextChannel:
    """The keyboard: prints the question and reads one line per answer.

    A daemon thread reads stdin (a blocking ``readline`` has no place in the event loop) and hands
    lines over with ``call_soon_threadsafe``; end of input closes the channel.
    """

    def __init__(self, clock: Clock, stdin: TextIO | None = None, stdout: TextIO | None = None) -> None:
        self._clock = clock
        self._stdin = stdin or sys.stdin
        self._stdout = stdout or sys.stdout
        self._queue: asyncio.Queue[str | None] | None = None
        self._reader: threading.Thread | None = None

    def _start_reader(self) -> asyncio.Queue[str | None]:
        if self._queue is None:
            loop = asyncio.get_running_loop()
            queue: asyncio.Queue[str | None] = asyncio.Queue()

            def read_lines() -> None:
                for line in self._stdin:
                    loop.call_soon_threadsafe(queue.put_nowait, line.rstrip("\n"))
                loop.call_soon_threadsafe(queue.put_nowait, None)

            self._reader = threading.Thread(target=read_lines, name="keyboard", daemon=True)
            self._reader.start()
            self._queue = queue
        return self._queue

    async def say(self, text: str) -> None:
        print(f"robot: {text}", file=self._stdout, flush=True)

    async def ask(self, question: Question, listen_timeout_s: float) -> Heard:
        queue = self._start_reader()
        print(f"robot: {question.text}", file=self._stdout, flush=True)
        print("you> ", end="", file=self._stdout, flush=True)
        try:
            line = await self._clock.wait_for(queue.get(), listen_timeout_s)
        except TimeoutError:
            print(file=self._stdout, flush=True)
            return Heard(text="", confidence=0.0, source="keyboard")
        if line is None:
            raise ChannelClosedError("the keyboard input ended")
        return Heard(text=line.strip(), confidence=1.0, source="keyboard")

    async def close(self) -> None:
        return None
