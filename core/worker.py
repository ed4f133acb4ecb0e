"""One single-thread worker for every blocking engine: PyBullet clients, recognisers, TTS.

Why: PyBullet calls block (a physics step, a camera render) and a client is not safe to use from
several threads; vosk, pocketsphinx and espeak-ng decode or synthesise on the calling thread and
are not thread-safe either. Each engine owns one :class:`SingleThreadWorker`: the event loop awaits
:meth:`SingleThreadWorker.call` and never blocks; setup code outside a loop uses
:meth:`SingleThreadWorker.call_sync`.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import functools
import logging
import threading
from collections.abc import Callable
from typing import Any, TypeVar

from core.errors import ClarifyError

T = TypeVar("T")
log = logging.getLogger(__name__)


class WorkerClosedError(ClarifyError):
    """A call on a worker that was already shut down."""


class SingleThreadWorker:
    """A single thread that owns one engine (or several that are always used together)."""

    def __init__(self, name: str) -> None:
        self.name = name
        self._executor = concurrent.futures.ThreadPoolExecutor(max_workers=1, thread_name_prefix=name)
        self._closed = False
        self._thread_id: int | None = None
        self.call_sync(self._remember_thread)

    def _remember_thread(self) -> None:
        self._thread_id = threading.get_ident()

    @property
    def closed(self) -> bool:
        return self._closed

    @property
    def on_worker_thread(self) -> bool:
        return threading.get_ident() == self._thread_id

    async def call(self, fn: Callable[..., T], *args: Any, **kwargs: Any) -> T:
        """Run ``fn(*args, **kwargs)`` on the worker thread; the loop keeps running meanwhile."""
        if self._closed:
            raise WorkerClosedError(f"worker {self.name!r} is closed")
        loop = asyncio.get_running_loop()
        return await loop.run_in_executor(self._executor, functools.partial(fn, *args, **kwargs))

    def call_sync(self, fn: Callable[..., T], *args: Any, **kwargs: Any) -> T:
        """Run ``fn`` on the worker thread and wait (setup and tear-down, outside the event loop)."""
        if self._closed:
            raise WorkerClosedError(f"worker {self.name!r} is closed")
        if self.on_worker_thread:
            return fn(*args, **kwargs)
        return self._executor.submit(fn, *args, **kwargs).result()

    def close(self, wait: bool = True) -> None:
        """Stop the thread; ``wait=False`` drops queued calls and returns at once."""
        if not self._closed:
            self._closed = True
            self._executor.shutdown(wait=wait, cancel_futures=not wait)
