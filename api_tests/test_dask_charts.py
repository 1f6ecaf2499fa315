"""Chart jobs on a Dask cluster (``CRANE_DASK_SCHEDULER``): a real ``distributed.LocalCluster``
of separate worker processes on 127.0.0.1, always closed.

Over HTTP, a chart job on the cluster ends ``done`` with the same cells as the local pool gives,
also when a Dask worker is killed mid-job (its cell is retried, like a dead local worker); in
the test process, the cluster's failures map onto the service's (a lost worker is
``WorkerDied``, anything else a failure with its reason, a timeout a ``ComputeTimeout``).
"""

from __future__ import annotations

import asyncio
import os
import signal
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import dask
import httpx
import pytest
from distributed import LocalCluster

from api_tests.conftest import (
    PAPER_SLEWING,
    Server,
    assert_same_cells,
    finished_job,
    job_cells,
    poll_job,
    start_server,
    stop,
    without,
)
from api_tests.real_components import loopback_cluster
from app.core.cache import ResultCache
from app.core.dask_cells import DaskCellFailed, DaskCells, DaskWorkerLost
from app.core.failures import ComputeTimeout, WorkerDied
from app.core.pool_worker import Task
from app.services.charts import CellError, ChartRun

CHART = "/v1/load-chart"
BODY = {**without(PAPER_SLEWING, "radius_m", "boom_length_m"),
        "radii_m": [5.5, 7.5, 8.5], "boom_lengths_m": [10.0, 12.0, 14.0]}  # fmt: skip
# radii no other test asks for: the shared server caches cells, and test_load_chart needs its
# job still running when it first looks
CLOSE_TIMEOUT_S = 30


@pytest.fixture(scope="module")
def cluster() -> Iterator[LocalCluster]:
    # a task whose worker dies fails at once (the service retries it), as the pool's does
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}):
        local = loopback_cluster(2, timeout=60)
    try:
        yield local
    finally:
        local.close(timeout=CLOSE_TIMEOUT_S)


@pytest.fixture(scope="module")
def dask_server(cluster: LocalCluster, log_dir: Path) -> Iterator[Server]:
    overrides = {"CRANE_WORKERS": "1", "CRANE_DASK_SCHEDULER": cluster.scheduler_address}
    server = start_server(overrides, log_dir, "dask")
    try:
        yield server
    finally:
        stop(server.process)


def kill_a_busy_worker(cluster: LocalCluster, within_s: float = 30.0) -> int:
    """SIGKILL the process of a worker that is running a cell now (the nanny starts a fresh
    one), so that a cell is surely lost; an idle worker's death would test nothing."""
    scheduler: Any = cluster.scheduler
    deadline = time.monotonic() + within_s
    while time.monotonic() < deadline:
        busy = {ws.address for ws in scheduler.workers.values() if ws.processing}
        for nanny in cluster.workers.values():
            if nanny.worker_address in busy:
                pid = int(nanny.process.process.pid)
                os.kill(pid, signal.SIGKILL)
                return pid
        time.sleep(0.005)
    raise AssertionError("no worker was running a cell")


@pytest.mark.slow
def test_chart_job_on_dask_equals_local_pool_even_with_a_killed_worker(
    cluster: LocalCluster, dask_server: Server, server: Server
) -> None:
    with dask_server.client() as remote, server.client() as local:
        started = remote.post(CHART, json=BODY)
        assert started.status_code == 202, started.text
        location = started.headers["location"]
        deadline = time.monotonic() + 60
        while remote.get(location).json()["progress"]["done"] < 1:  # mid-job: both busy
            assert time.monotonic() < deadline
            time.sleep(0.05)
        kill_a_busy_worker(cluster)
        on_dask = poll_job(remote, location)
        on_pool = finished_job(local, CHART, BODY)
    assert_same_cells(on_dask, on_pool)
    scheduler: Any = cluster.scheduler
    counts = dict(scheduler.task_prefixes["crane-cell"].state_counts)
    assert sum(counts.values()) >= len(job_cells(on_dask)) + 1, counts  # on the cluster, 1 retry
    retried = [r for r in dask_server.log_records() if "worker died, retrying" in str(r.get("msg"))]
    assert retried, "the killed worker's cell was not retried"


@pytest.mark.slow
def test_dask_failures_are_service_failures_with_reasons(cluster: LocalCluster) -> None:
    async def check() -> None:
        cells = await DaskCells.connect(cluster.scheduler_address)
        try:
            assert await cells.capacity() == 2
            pid = await cells.submit(Task[int]("os", "getpid"), timeout_s=30)
            assert pid != os.getpid()
            with pytest.raises(DaskCellFailed, match="ModuleNotFoundError"):
                await cells.submit(Task[Any]("app.no_such_module", "f"), timeout_s=30)
            with pytest.raises(WorkerDied) as died:
                await cells.submit(Task[None]("os", "_exit"), 1, timeout_s=30)
            assert isinstance(died.value, DaskWorkerLost) and "KilledWorker" in str(died.value)
            with pytest.raises(ComputeTimeout):
                await cells.submit(Task[None]("time", "sleep"), 3.0, timeout_s=0.5)
            with pytest.raises(TypeError, match="named tasks"):
                await cells.submit(os.getpid, timeout_s=1)
        finally:
            await cells.close()

    asyncio.run(check())


@pytest.mark.slow
def test_a_cell_that_kills_every_worker_is_tried_a_bounded_number_of_times(
    cluster: LocalCluster,
) -> None:
    """A cell whose every run kills its worker: the scheduler runs it allowed-failures + 1
    times, then the service retries it CRANE_CELL_RETRIES times; then it is a lost cell with
    its reason (the chart's job would say done_with_errors), not a hang."""
    scheduler: Any = cluster.scheduler
    started = time.monotonic()

    class Poison:  # every cell of the chart runs os._exit(1) on a Dask worker
        def __init__(self, cells: DaskCells) -> None:
            self.cells = cells

        async def submit(self, fn: object, *args: object, timeout_s: float, **_: object) -> Any:
            return await self.cells.submit(Task[None]("os", "_exit"), 1, timeout_s=timeout_s)

    async def check() -> CellError | object:
        cells = await DaskCells.connect(cluster.scheduler_address)
        try:
            run = ChartRun(Poison(cells), ResultCache(0), 60.0, background=True, retries=1)
            return await run.cell(None, {"poison": 1})  # type: ignore[arg-type]
        finally:
            await cells.close()

    before = dict(scheduler.task_prefixes["crane-cell"].state_counts)
    scheduler.allowed_failures = 1  # Dask's own retry of a task whose worker died
    try:
        cell = asyncio.run(asyncio.wait_for(check(), 120))
    finally:
        scheduler.allowed_failures = 0
    assert isinstance(cell, CellError) and cell.lost, cell
    assert "died on each of 2 tries" in cell.message, cell.message
    assert "on 2 different workers" in str(cell.failure)  # allowed-failures + 1 each try
    after = scheduler.task_prefixes["crane-cell"].state_counts
    assert after["erred"] - before.get("erred", 0) == 2  # two submissions, no third
    print(f"poison cell reported after {time.monotonic() - started:.1f} s")


def test_blank_scheduler_setting_means_the_local_pool() -> None:
    from app.core.config import Settings

    assert Settings(dask_scheduler="  ").dask_scheduler is None
    assert Settings(dask_scheduler="tcp://127.0.0.1:8786").dask_scheduler is not None
    assert httpx  # (imported for the fixtures' clients)
