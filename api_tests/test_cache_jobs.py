"""Result cache and job store (in-process; no server needed)."""

from __future__ import annotations

import asyncio
from typing import Any

import pytest

from app.core.cache import ResultCache, cache_key, canonical_json
from app.core.failures import JobsBusy
from app.core.jobs import JobStore


def test_key_is_canonical_and_versioned() -> None:
    a = cache_key("v1", {"radius_m": 9.0, "boom_m": 14.0})
    b = cache_key("v1", {"boom_m": 14.0, "radius_m": 9.0})
    assert a == b and len(a) == 64
    assert cache_key("v2", {"radius_m": 9.0, "boom_m": 14.0}) != a
    assert cache_key("v1", {"radius_m": 9.5, "boom_m": 14.0}) != a
    with pytest.raises(ValueError):
        canonical_json({"x": float("nan")})


def test_lru_eviction_and_recency() -> None:
    cache = ResultCache(2)
    cache.put("a", 1)
    cache.put("b", 2)
    assert cache.get("a") == 1  # a is now most recent
    cache.put("c", 3)
    assert cache.get("b") is None
    assert cache.get("a") == 1 and cache.get("c") == 3
    assert len(cache) == 2


def test_size_zero_disables_storage() -> None:
    cache = ResultCache(0)
    cache.put("a", 1)
    assert cache.get("a") is None


def test_single_flight_and_errors_not_cached() -> None:
    calls = 0

    async def compute() -> int:
        nonlocal calls
        calls += 1
        await asyncio.sleep(0.05)
        return 42

    async def failing() -> int:
        raise RuntimeError("boom")

    async def run() -> None:
        cache = ResultCache(8)
        results = await asyncio.gather(*(cache.get_or_compute("k", compute) for _ in range(5)))
        assert [value for value, _ in results] == [42] * 5
        assert sum(1 for _, hit in results if not hit) == 1
        assert calls == 1
        for _ in range(2):
            with pytest.raises(RuntimeError):
                await cache.get_or_compute("bad", failing)
        assert cache.get("bad") is None

    asyncio.run(run())


def test_job_lifecycle_and_eviction() -> None:
    async def run() -> None:
        store = JobStore(max_finished=2, max_active=2)
        jobs = [store.create("chart", total=2) for _ in range(2)]
        with pytest.raises(JobsBusy):
            store.create("chart", total=1)

        async def work(progress: object) -> str:
            assert callable(progress)
            progress(1)
            progress(5)  # clamped to total
            return "ok"

        for job in jobs:
            store.start(job, work)
        await asyncio.sleep(0.05)
        for job in jobs:
            current = store.get(job.id)
            assert current is not None and current.status == "done"
        assert jobs[0].done == 2 and jobs[0].result == "ok"
        store.create("chart", total=1)  # a slot is free again
        for _ in range(3):
            finished = store.create("chart", total=1)
            store.finish(finished.id, None)
        assert store.get(jobs[0].id) is None  # oldest finished evicted
        assert len([j for j in (store.get(x.id) for x in jobs) if j]) == 0

    asyncio.run(run())


def test_failed_job_records_error() -> None:
    async def run() -> None:
        store = JobStore()
        job = store.create("chart", total=3)

        async def work(progress: object) -> None:
            raise ValueError("bad cell")

        store.start(job, work, on_error=lambda exc: {"error": "x", "detail": str(exc)})
        await asyncio.sleep(0.05)
        assert job.status == "failed"
        assert job.error == {"error": "x", "detail": "bad cell"}

    asyncio.run(run())


def test_a_cell_lost_on_every_try_is_an_explained_error() -> None:
    """A worker death is retried once; a second makes the cell a lost one (never a hole)."""
    from app.core.compute_pool import ComputePool
    from app.core.failures import WorkerDied
    from app.services.charts import CellError, ChartRun

    calls = 0

    class DyingPool:
        async def submit(self, *args: object, **kwargs: object) -> object:
            nonlocal calls
            calls += 1
            raise WorkerDied(-9)

    async def run() -> object:
        pool: ComputePool = DyingPool()  # type: ignore[assignment]
        chart = ChartRun(pool, ResultCache(0), 1.0, background=True, retries=1)
        return await chart.cell(None, {"cell": 1})  # type: ignore[arg-type]

    result = asyncio.run(run())
    assert calls == 2
    assert isinstance(result, CellError) and result.lost
    assert "2 tries" in result.message


def test_outcome_status_and_cancel() -> None:
    from app.core.jobs import Outcome

    async def run() -> None:
        store = JobStore()
        partial = store.create("chart", total=2)

        async def holes(progress: object) -> Outcome:
            return Outcome({"cells": []}, "done_with_errors", {"error": "cells_not_computed"})

        store.start(partial, holes)
        slow = store.create("chart", total=2)

        async def forever(progress: object) -> None:
            await asyncio.sleep(60)

        store.start(slow, forever)
        await asyncio.sleep(0.05)
        assert partial.status == "done_with_errors" and partial.error is not None
        cancelled = await store.cancel(slow.id)
        assert cancelled is slow and slow.status == "cancelled" and slow.finished
        left = store.create("chart", total=1)
        store.start(left, forever)
        await asyncio.sleep(0.01)
        await store.cancel_all()  # shutdown
        assert left.status == "interrupted"

    asyncio.run(run())


def test_jobs_take_turns_a_small_job_is_not_queued_behind_a_big_one() -> None:
    """One FIFO slot (as the pool's background workers): a big job's 20 cells, then a small
    job's 3. Taking turns, the small job ends after about 2 x 3 cells, long before the big one
    (first come, first served, it would end after all 23)."""
    from app.services.charts import ChartRun

    order: list[str] = []

    class OneSlotPool:
        def __init__(self) -> None:
            self.gate = asyncio.Semaphore(1)  # FIFO, like ComputePool's background slots

        async def submit(self, fn: object, query: str, **kwargs: object) -> str:
            async with self.gate:
                await asyncio.sleep(0.005)
                order.append(query)
                return query

    async def run() -> None:
        pool: Any = OneSlotPool()

        def cells(name: str, n: int) -> Any:
            run = ChartRun(pool, ResultCache(0), 5.0, background=True)
            return run.cells([(f"{name}{i}", {name: i}) for i in range(n)])  # type: ignore[misc]

        big = asyncio.create_task(cells("big", 20))
        await asyncio.sleep(0.012)  # the big job's first cells are running
        await asyncio.gather(big, cells("small", 3))

    asyncio.run(run())
    last_small = max(i for i, name in enumerate(order) if name.startswith("small"))
    assert last_small < 10, order  # about 6; first come, first served: 22
    assert len(order) == 23
