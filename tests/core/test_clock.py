"""SimClock: simulated time moves only when every participant waits on the clock."""

from __future__ import annotations

import asyncio
import time

import pytest

from core.clock import ClockDeadlockError, PacedClock, RealtimeClock, SimClock


def run(coro):
    return asyncio.run(coro)


def test_sim_clock_interleaves_sleepers_in_time_order():
    async def main():
        clock, log = SimClock(), []

        async def every(period, tag, n):
            for _ in range(n):
                log.append((clock.now(), tag))
                await clock.sleep(period)

        await asyncio.gather(clock.create_task(every(2.5, "tick", 3), "tick"),
                             clock.create_task(every(1.0, "sense", 4), "sense"))
        return log

    log = run(main())
    assert [t for t, _ in log] == sorted(t for t, _ in log)
    assert (2.5, "tick") in log and (3.0, "sense") in log and (5.0, "tick") in log


def test_sim_clock_runs_much_faster_than_real_time():
    async def main():
        clock = SimClock()

        async def long_sleep():
            await clock.sleep(3600.0)

        start = time.perf_counter()
        await clock.create_task(long_sleep(), "hour")
        return clock.now(), time.perf_counter() - start

    sim_s, wall_s = run(main())
    assert sim_s == pytest.approx(3600.0)
    assert wall_s < 1.0


def test_time_is_frozen_while_a_participant_awaits_a_thread():
    async def main():
        clock = SimClock()
        seen = {}

        async def worker():
            await asyncio.to_thread(time.sleep, 0.2)  # external work: time must not move meanwhile
            seen["after_thread"] = clock.now()

        async def ticker():
            await clock.sleep(0.5)
            seen["ticker_woke"] = clock.now()

        await asyncio.gather(clock.create_task(worker(), "worker"), clock.create_task(ticker(), "ticker"))
        return seen

    seen = run(main())
    assert seen["after_thread"] == 0.0
    assert seen["ticker_woke"] == 0.5


def test_wait_for_times_out_in_simulated_time_and_returns_early_on_result():
    async def main():
        clock = SimClock()
        event = asyncio.Event()
        out = {}

        async def waiter():
            try:
                await clock.wait_for(event.wait(), 10.0)
            except TimeoutError:
                out["timeout_at"] = clock.now()
            out["second"] = await clock.wait_for(event.wait(), 10.0)
            out["second_at"] = clock.now()

        async def setter():
            await clock.sleep(12.0)
            event.set()

        await asyncio.gather(clock.create_task(waiter(), "w"), clock.create_task(setter(), "s"))
        return out

    out = run(main())
    assert out["timeout_at"] == 10.0
    assert out["second"] is True and out["second_at"] == 12.0


def test_deadlock_is_reported_instead_of_hanging():
    async def main():
        clock = SimClock()

        async def forever():
            await clock.wait_for(asyncio.Event().wait(), None)

        await clock.create_task(forever(), "forever")

    with pytest.raises(ClockDeadlockError, match="forever"):
        run(main())


def test_realtime_clock_measures_wall_time():
    async def main():
        clock = RealtimeClock()
        clock.now()
        await clock.sleep(0.05)
        return clock.now()

    assert 0.04 <= run(main()) < 0.5


def test_paced_clock_keeps_to_the_wall_clock_and_the_order_of_a_sim_clock():
    async def main():
        clock, log = PacedClock(), []

        async def every(period, tag, n):
            for _ in range(n):
                log.append((clock.now(), tag))
                await clock.sleep(period)

        started = time.perf_counter()
        await asyncio.gather(clock.create_task(every(0.25, "tick", 3), "tick"),
                             clock.create_task(every(0.1, "sense", 6), "sense"))
        return log, time.perf_counter() - started, clock.now()

    log, wall_s, sim_s = run(main())
    assert [t for t, _ in log] == sorted(t for t, _ in log) and (0.5, "tick") in log
    assert sim_s == pytest.approx(0.75) and wall_s >= 0.74  # never faster than real time


def test_paced_clock_waits_for_slow_work_then_goes_on_in_slow_motion():
    """A physics step that takes longer than it simulates freezes time; it does not make deadlines pass."""

    async def main():
        clock = PacedClock()
        steps = []

        async def physics():
            for _ in range(5):
                await asyncio.to_thread(time.sleep, 0.1)  # 0.1 s of work for 0.02 s of simulated time
                steps.append(clock.now())
                await clock.sleep(0.02)

        async def skill():
            # 0.05 s of simulated time sees the three steps due by then; on a wall clock, none yet.
            await clock.sleep(0.05)
            return clock.now(), len(steps)

        started = time.perf_counter()
        _, (now, steps_done) = await asyncio.gather(clock.create_task(physics(), "sim"),
                                                    clock.create_task(skill(), "skill"))
        return now, steps_done, time.perf_counter() - started

    now, steps_done, wall_s = run(main())
    assert now == pytest.approx(0.05) and steps_done == 3
    assert wall_s >= 0.45  # the five slow steps: slow motion, not skipped


def test_paced_clock_refuses_a_speed_that_is_not_positive():
    with pytest.raises(ValueError, match="positive speed"):
        PacedClock(speed=0.0)
