"""Load charts: one max-load search per cell (shared with ``/v1/max-load`` through the cache),
with bounded concurrency, and the chart's CSV."""

from __future__ import annotations

import asyncio
import csv
import io
from collections.abc import Sequence
from typing import Any

from app.core.cache import ResultCache
from app.core.compute_pool import ComputePool
from app.core.failures import ComputeTimeout, WorkerDied
from app.core.jobs import Progress
from app.services import tasks
from app.services.compute import cached_compute
from model.errors import CraneModelError
from model.types import LiftQuery, MaxLoadAnswer

Cell = tuple[LiftQuery, dict[str, Any]]


class ChartRun:
    """Computes the cells of one chart; a background chart leaves one worker to other users."""

    def __init__(
        self, pool: ComputePool, cache: ResultCache, timeout_s: float, *, background: bool
    ) -> None:
        self.pool, self.cache, self.timeout_s = pool, cache, timeout_s
        self.background = background
        self._slots = asyncio.Semaphore(max(1, pool.size - 1) if background else pool.size)

    async def cell(self, query: LiftQuery, key: dict[str, Any]) -> MaxLoadAnswer | str:
        """The cell's answer, or why it has none (an unreachable radius, a lost worker)."""
        async with self._slots:
            try:
                answer, _ = await cached_compute(
                    self.pool,
                    self.cache,
                    key=key,
                    fn=tasks.MAX_LOAD,
                    args=(query,),
                    timeout_s=self.timeout_s,
                    wait_for_capacity=self.background,
                )
            except (CraneModelError, ComputeTimeout, WorkerDied) as exc:
                return str(exc)
            return answer

    async def cells(
        self, cells: Sequence[Cell], progress: Progress | None = None
    ) -> list[MaxLoadAnswer | str]:
        done = 0

        async def counted(query: LiftQuery, key: dict[str, Any]) -> MaxLoadAnswer | str:
            nonlocal done
            result = await self.cell(query, key)
            done += 1
            if progress is not None:
                progress(done)
            return result

        return list(await asyncio.gather(*(counted(q, k) for q, k in cells)))


CSV_COLUMNS = ["boom_length_m", "radius_m", "max_load_kg", "limit", "governing_support", "error"]


def chart_csv(rows: Sequence[Any]) -> str:
    """One row per cell (``ChartCellOut``-like rows), as ``model.chart.chart_csv`` writes it."""
    out = io.StringIO()
    writer = csv.writer(out)
    writer.writerow(CSV_COLUMNS)
    for c in rows:
        load = "" if c["max_load_kg"] is None else f"{c['max_load_kg']:.0f}"
        where = c["governing_support_position"] or ""
        writer.writerow(
            [c["boom_length_m"], c["radius_m"], load, c["limit"] or "", where, c["error"] or ""]
        )
    return out.getvalue()
