"""Clocks: the one source of time for every task in the event loop.

Why: the Behavior Tree ticks at 0.4 Hz and a disambiguation round takes tens of seconds. Tests and
benchmarks must not wait for that, so every component takes a :class:`Clock` and never calls
``time.sleep``/``time.time`` itself.

* :class:`RealtimeClock` paces to the wall clock (``loop.time()``).
* :class:`PacedClock` is a SimClock that never runs ahead of the wall clock: a watched run (the
  window, ``--realtime``) goes at real speed while the CPU keeps up, and in slow motion when it
  does not, never ahead of its own physics.
* :class:`SimClock` is a discrete-event clock. The tasks that make up a run are *participants*
  (started with :meth:`Clock.create_task`). Simulated time jumps to the next wake-up only when
  every live participant is waiting on the clock (``sleep`` or ``wait_for``). A participant that
  awaits anything else — a worker thread stepping PyBullet, a recogniser decoding audio — freezes
  simulated time until that work is done, so results do not depend on how fast the CPU is.

Rule for participants: block only on the clock's own primitives, or on external work (threads).
Waiting on another participant without a clock primitive would freeze time; use
``clock.wait_for(awaitable, timeout_s)`` for that (it counts as waiting on the clock, so do not
wrap thread work in it: time would run on to the deadline).
"""

from __future__ import annotations

from core.errors import ClarifyError
import asyncio
import heapq
import itertools
from collections.abc import Awaitable, Coroutine
from typing import Any, Protocol, TypeVar

T = TypeVar("T")


class ClockDeadlockError(ClarifyError, RuntimeError):
    """Every participant waits on the clock with no deadline: simulated time cannot move."""


class Clock(Protocol):
    """Time for the runtime: seconds since the clock started."""

    def now(self) -> float:
        """Seconds since the clock was created."""

    async def sleep(self, duration_s: float) -> None:
        """Wait ``duration_s`` seconds of this clock's time."""

    async def wait_for(self, awaitable: Awaitable[T], timeout_s: float | None) -> T:
        """Await ``awaitable``; raise :class:`TimeoutError` after ``timeout_s`` of clock time."""

    def create_task(self, coro: Coroutine[Any, Any, T], name: str) -> asyncio.Task[T]:
        """Start a named task that takes part in this clock's time keeping."""


class RealtimeClock:
    """Wall-clock time from the running loop's monotonic clock."""

    def __init__(self) -> None:
        self._start: float | None = None

    def _loop_time(self) -> float:
        return asyncio.get_running_loop().time()

    def now(self) -> float:
        try:
            t = self._loop_time()
        except RuntimeError:  # no running loop yet: time has not started
            return 0.0
        if self._start is None:
            self._start = t
        return t - self._start

    async def sleep(self, duration_s: float) -> None:
        self.now()
        await asyncio.sleep(max(0.0, duration_s))

    async def wait_for(self, awaitable: Awaitable[T], timeout_s: float | None) -> T:
        self.now()
        return await asyncio.wait_for(awaitable, timeout_s)

    def create_task(self, coro: Coroutine[Any, Any, T], name: str) -> asyncio.Task[T]:
        self.now()
        return asyncio.get_running_loop().create_task(coro, name=name)


class SimClock:
    """Discrete-event simulated time; see the module docstring for the advance rule."""

    #: Loop passes to let already-ready work run before simulated time jumps.
    _GRACE_PASSES = 3

    def __init__(self, start_s: float = 0.0) -> None:
        self._now = start_s
        self._participants: set[asyncio.Task[Any]] = set()
        # task -> (its wake-up future, the awaitable it waits on or None)
        self._waiting: dict[asyncio.Task[Any], tuple[asyncio.Future[None], asyncio.Future[Any] | None]] = {}
        self._wakeups: list[tuple[float, int, asyncio.Future[None]]] = []
        self._counter = itertools.count()
        self._advance_scheduled = False

    def now(self) -> float:
        return self._now

    def create_task(self, coro: Coroutine[Any, Any, T], name: str) -> asyncio.Task[T]:
        task = asyncio.get_running_loop().create_task(coro, name=name)
        self._participants.add(task)
        task.add_done_callback(self._on_participant_done)
        return task

    async def sleep(self, duration_s: float) -> None:
        wake = self._wakeup_at(self._now + max(0.0, duration_s))
        task = asyncio.current_task()
        self._enter_wait(task, wake, None)
        try:
            await wake
        finally:
            self._leave_wait(task, wake)

    async def wait_for(self, awaitable: Awaitable[T], timeout_s: float | None) -> T:
        inner: asyncio.Future[T] = asyncio.ensure_future(awaitable)
        at_s = float("inf") if timeout_s is None else self._now + max(0.0, timeout_s)
        wake = self._wakeup_at(at_s)
        task = asyncio.current_task()
        self._enter_wait(task, wake, inner)
        try:
            waiting: set[asyncio.Future[Any]] = {inner, wake}
            await asyncio.wait(waiting, return_when=asyncio.FIRST_COMPLETED)
        except asyncio.CancelledError:
            inner.cancel()
            raise
        finally:
            self._leave_wait(task, wake)
        if inner.done():
            return inner.result()
        inner.cancel()
        if wake.exception() is not None:
            raise wake.exception()  # type: ignore[misc]
        raise TimeoutError(f"no result within {timeout_s:.2f} s of simulated time")

    # -- internals -----------------------------------------------------------------------------

    def _wakeup_at(self, at_s: float) -> asyncio.Future[None]:
        fut: asyncio.Future[None] = asyncio.get_running_loop().create_future()
        if at_s != float("inf"):
            heapq.heappush(self._wakeups, (at_s, next(self._counter), fut))
        return fut

    def _enter_wait(
        self, task: asyncio.Task[Any] | None, wake: asyncio.Future[None], inner: asyncio.Future[Any] | None
    ) -> None:
        if task is not None and task in self._participants:
            self._waiting[task] = (wake, inner)
            self._maybe_schedule_advance()

    def _leave_wait(self, task: asyncio.Task[Any] | None, wake: asyncio.Future[None]) -> None:
        if task is not None:
            self._waiting.pop(task, None)
        if not wake.done():
            wake.cancel()

    def _on_participant_done(self, task: asyncio.Task[Any]) -> None:
        self._participants.discard(task)
        self._waiting.pop(task, None)
        self._maybe_schedule_advance()

    def _all_waiting(self) -> bool:
        if not self._participants:
            return False
        for task in self._participants:
            entry = self._waiting.get(task)
            if entry is None or entry[0].done() or (entry[1] is not None and entry[1].done()):
                return False  # running, or about to resume
        return True

    def _maybe_schedule_advance(self) -> None:
        if not self._advance_scheduled and self._all_waiting():
            self._advance_scheduled = True
            asyncio.get_running_loop().call_soon(self._advance, self._GRACE_PASSES)

    def _advance(self, grace: int) -> None:
        if not self._all_waiting():
            self._advance_scheduled = False
            return  # someone woke up in the meantime (an event, a thread result)
        if grace > 0:  # let work that became ready in this loop pass run first
            asyncio.get_running_loop().call_soon(self._advance, grace - 1)
            return
        self._advance_scheduled = False
        while self._wakeups and self._wakeups[0][2].done():
            heapq.heappop(self._wakeups)  # timeouts of waits that already ended
        if not self._wakeups:
            error = ClockDeadlockError(
                "every task waits on the simulated clock with no deadline: "
                + ", ".join(sorted(t.get_name() for t in self._participants))
            )
            for wake, _ in list(self._waiting.values()):
                if not wake.done():
                    wake.set_exception(error)
            return
        self._now = max(self._now, self._wakeups[0][0])
        while self._wakeups and self._wakeups[0][0] <= self._now:
            _, _, fut = heapq.heappop(self._wakeups)
            if not fut.done():
                fut.set_result(None)


class PacedClock(SimClock):
    """Simulated time paced to the wall clock: a jump to ``t`` waits until ``t`` seconds of wall time passed.

    Why not :class:`RealtimeClock` for a watched simulation: on a busy machine (a window rendering in
    software OpenGL) physics falls behind the wall clock, and every deadline then passes while the
    arm has not moved: skills time out and the run differs from the same run headless. Paced, the run
    is the headless run, only never faster than real time. (A person at a microphone still needs the
    wall clock: the listening loop waits on audio, not on this clock.)
    """

    def __init__(self, start_s: float = 0.0, speed: float = 1.0) -> None:
        if not speed > 0:
            raise ValueError(f"a paced clock needs a positive speed, not {speed}")
        super().__init__(start_s)
        self.speed = speed
        self._wall_origin: float | None = None  # loop time at which simulated time was start_s

    #: Longest wall-clock wait before the advance looks again (a participant may have woken, and
    #: asked for an earlier wake-up, in the meantime).
    _POLL_S = 0.05
    #: How far behind the wall clock simulated time may fall before it stops trying to catch up.
    _CATCH_UP_S = 0.1

    def _advance(self, grace: int) -> None:
        if grace == 0 and self._all_waiting():
            while self._wakeups and self._wakeups[0][2].done():
                heapq.heappop(self._wakeups)  # timeouts of waits that already ended
            if self._wakeups:
                loop = asyncio.get_running_loop()
                nxt = self._wakeups[0][0]
                if self._wall_origin is None:
                    self._wall_origin = loop.time() - self._now / self.speed
                due = self._wall_origin + nxt / self.speed
                if loop.time() - due > self._CATCH_UP_S:  # fell behind (slow physics, a long decode):
                    self._wall_origin = loop.time() - nxt / self.speed  # slow motion, never a race to catch up
                    due = loop.time()
                if due > loop.time():  # still scheduled: no other advance starts meanwhile
                    loop.call_at(min(due, loop.time() + self._POLL_S), self._advance, 0)
                    return
        super()._advance(grace)
