"""Wall time of one load chart on the local pool and on a Dask cluster of 1 and 2 workers.

Side by side in one run: a 4 x 3 chart (envelope on, the paper's slewing case on 1 m2 mats,
c_p 50 MN/m3) computed by the service's own ``ChartRun`` (no cache) on the local pool as the
service runs it (2 workers, 1 kept for interactive requests: 1 for the chart), on the pool
with both workers, and on a ``distributed.LocalCluster`` (separate processes, 1 thread each)
of 1 and 2 workers; then the per-cell overhead: the median time of one cell submitted alone to
the 1-worker cluster minus the median time of the same cell in-process. Medians of
``--repeats`` runs.
Run: python -m benchmarks.bench_dask_chart [--repeats N]
"""

from __future__ import annotations

import argparse
import asyncio
import os
import statistics
import time
from collections.abc import Awaitable, Callable
from typing import Any

from api_tests.real_components import loopback_cluster
from app.api.schemas.requests import LoadChartIn
from app.core.cache import ResultCache
from app.core.compute_pool import ComputePool, Submitter
from app.core.dask_cells import DaskCells
from app.services import tasks
from app.services.charts import CellError, ChartRun
from model.search import max_load

BODY: dict[str, Any] = {
    "radii_m": [5.0, 6.0, 7.0, 8.0],
    "boom_lengths_m": [10.0, 12.0, 14.0],
    "ground": {"compressibility_mn_per_m3": 50, "mat_area_m2": 1.0},
    "operation": {"type": "slewing", "angle_deg": 120, "speed_rad_per_s": 0.0675},
}
CELLS = LoadChartIn.model_validate(BODY).cells()


async def chart_s(where: Submitter) -> float:
    run = ChartRun(where, ResultCache(0), 300.0, background=True, retries=0)
    started = time.perf_counter()
    answers = await run.cells(CELLS)
    elapsed = time.perf_counter() - started
    lost = [a for a in answers if isinstance(a, CellError) and a.lost]
    assert not lost, lost
    return elapsed


async def median_of(repeats: int, once: Callable[[], Awaitable[float]]) -> float:
    return statistics.median([await once() for _ in range(repeats)])


async def on_pool(workers: int, interactive: int, repeats: int) -> float:
    pool = ComputePool(workers, 0, preload=tasks.PRELOAD, interactive_workers=interactive)
    await pool.start()
    await pool.warm_up(60)
    await pool.submit(tasks.MAX_LOAD, CELLS[0][0], timeout_s=60)  # first-call costs
    try:
        return await median_of(repeats, lambda: chart_s(pool))
    finally:
        await pool.shutdown()


async def on_dask(workers: int, repeats: int) -> tuple[float, list[float]]:
    """Chart time, and (1 worker) the time of each cell submitted alone."""
    with loopback_cluster(workers) as local:
        cells = await DaskCells.connect(local.scheduler_address)
        try:
            for _ in range(workers):  # first-call costs on every worker
                await cells.submit(tasks.MAX_LOAD, CELLS[0][0], timeout_s=60)
            chart = await median_of(repeats, lambda: chart_s(cells))
            alone: list[float] = []
            if workers == 1:
                for query, _ in CELLS:
                    started = time.perf_counter()
                    await cells.submit(tasks.MAX_LOAD, query, timeout_s=60)
                    alone.append(time.perf_counter() - started)
            return chart, alone
        finally:
            await cells.close()


def in_process() -> list[float]:
    max_load(CELLS[0][0])
    times = []
    for query, _ in CELLS:
        started = time.perf_counter()
        max_load(query)
        times.append(time.perf_counter() - started)
    return times


async def main(repeats: int) -> None:
    n = len(CELLS)
    print(f"chart: {len(BODY['radii_m'])} x {len(BODY['boom_lengths_m'])} = {n} cells, "
          f"envelope on, c_p 50 MN/m3 on 1 m2 mats; {os.cpu_count()} cores; "
          f"medians of {repeats}")  # fmt: skip
    local = in_process()
    pool_1 = await on_pool(2, 1, repeats)
    pool_2 = await on_pool(2, 0, repeats)
    dask_1, alone = await on_dask(1, repeats)
    dask_2, _ = await on_dask(2, repeats)
    print(f"{'where':<44} {'chart s':>8} {'per cell s':>11}")
    rows = [
        ("in-process, one after another", sum(local)),
        ("local pool, service default (1 of 2 workers)", pool_1),
        ("local pool, both workers", pool_2),
        ("dask LocalCluster, 1 worker", dask_1),
        ("dask LocalCluster, 2 workers", dask_2),
    ]
    for name, seconds in rows:
        print(f"{name:<44} {seconds:8.2f} {seconds / n:11.3f}")
    cell_local, cell_dask = statistics.median(local), statistics.median(alone)
    print(f"median cell: in-process {cell_local:.3f} s, alone on dask {cell_dask:.3f} s; "
          f"per-cell overhead {1000 * (cell_dask - cell_local):.0f} ms")  # fmt: skip
    print(f"dask speed-up 1 -> 2 workers: {dask_1 / dask_2:.2f} x")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeats", type=int, default=3)
    asyncio.run(main(parser.parse_args().repeats))
