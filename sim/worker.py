"""One worker thread per PyBullet client.

Why: PyBullet calls block (a physics step, a camera render) and a client is not safe to use from
several threads. Every call on a client goes through its :class:`PyBulletWorker`, a single-thread
executor: the event loop awaits :meth:`PyBulletWorker.call` and never blocks; setup code outside a
loop uses :meth:`PyBulletWorker.call_sync`.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import functools
import logging
import threading
from collections.abc import Callable
from typing import Any, TypeVar

T = TypeVar("T")
log = logging.getLogger(__name__)


class WorkerClosedError(RuntimeError):
    """A call on a worker that was already shut down."""


class PyBulletWorker:
    """A single thread that owns one PyBullet client (or several that are always used together)."""

    def __init__(self, name: str = "pybullet") -> None:
        self.name = name
        self._executor = concurrent.futures.ThreadPoolExecutor(max_workers=1, thread_name_prefix=name)
        self._closed = False
        self._thread_id: int | None = None
        self.call_sync(self._remember_thread)

    def _remember_thread(self) -> None:
        self._thread_id = threading.get_ident()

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

    def close(self) -> None:
        if not self._closed:
            self._closed = True
            self._executor.shutdown(wait=True)
