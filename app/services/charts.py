"""Load charts: one max-load search per cell (shared with ``/v1/max-load`` through the cache),
with bounded concurrency, and the chart's CSV."""

from __future__ import annotations

import asyncio
import csv
import io
import logging
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from app.core.cache import ResultCache
from app.core.compute_pool import ComputePool, Submitter
from app.core.dask_cells import DaskCells
from app.core.failures import ServiceError, WorkerDied
from app.core.jobs import Progress, Slots
from app.services import tasks
from model.errors import CraneModelError
from model.types import LiftQuery, MaxLoadAnswer

log = logging.getLogger("app.charts")

Cell = tuple[LiftQuery, dict[str, Any]]


@dataclass(frozen=True)
class CellError:
    """Why a cell has no value. ``lost``: the service failed (timeout, a worker died on every
    try), not the input; ``failure`` is that failure."""

    message: str
    failure: ServiceError | None = None

    @property
    def lost(self) -> bool:
        return self.failure is not None


class ChartRun:
    """Computes the cells of one chart (docs/architecture.md, "Fair chart jobs"): at most as
    many cells queued or running as all jobs together may run (its ``share``: jobs take
    turns; a direct chart does not fill the queue against itself); a cell whose worker dies
    is retried ``retries`` times; any other failure of the service is the cell's error."""

    def __init__(
        self,
        pool: Submitter,
        cache: ResultCache,
        timeout_s: float,
        *,
        background: bool,
        retries: int = 1,
    ) -> None:
        self.pool, self.cache, self.timeout_s = pool, cache, timeout_s
        self.background, self.retries = background, retries
        self.share = Slots(self._capacity)

    async def _capacity(self) -> int:
        if isinstance(self.pool, DaskCells):
            return await self.pool.capacity()
        if isinstance(self.pool, ComputePool):
            reserved = self.pool.interactive_workers if self.background else 0
            return max(1, self.pool.size - reserved)
        return 1

    async def cell(self, query: LiftQuery, key: dict[str, Any]) -> MaxLoadAnswer | CellError:
        """The cell's answer, or why it has none (an unreachable radius, a lost worker)."""
        for attempt in range(self.retries + 1):
            try:
                async with self.share.slot():
                    answer, _ = await self.cache.computed(
                        self.pool,
                        tasks.MAX_LOAD,
                        query,
                        key=key,
                        timeout_s=self.timeout_s,
                        wait_for_capacity=self.background,
                    )
            except CraneModelError as exc:
                return CellError(str(exc))
            except WorkerDied as exc:
                if attempt < self.retries:
                    log.warning("chart cell: worker died, retrying", extra={"try": attempt + 1})
                    continue
                tries = self.retries + 1
                return CellError(f"not computed: the worker died on each of {tries} tries", exc)
            except ServiceError as exc:  # a timeout (it would recur: not retried), a Dask failure
                return CellError(f"not computed: {exc}", exc)
            return answer
        raise AssertionError("unreachable")

    async def cells(
        self, cells: Sequence[Cell], progress: Progress | None = None
    ) -> list[MaxLoadAnswer | CellError]:
        done = 0

        async def counted(query: LiftQuery, key: dict[str, Any]) -> MaxLoadAnswer | CellError:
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


def lost_cells_error(lost: Sequence[dict[str, Any]], total: int) -> dict[str, Any]:
    """The job's ``error`` when cells were lost: each with its radius, boom length and why."""
    return {
        "error": "cells_not_computed",
        "detail": f"{len(lost)} of {total} cells could not be computed (the service failed, "
        "not the input): their load is null and their error says why. Submit the chart again.",
        "cells": list(lost),
    }
