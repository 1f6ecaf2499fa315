"""``POST /v1/load-chart``: maximum loads over radius x boom length.

Up to ``DIRECT_CELLS`` cells are answered directly (200); larger charts become a background job
(202, ``Location: /v1/jobs/{id}``; its result is the chart, ``/v1/jobs/{id}/result.csv`` the
CSV). Each cell is one max-load search in the compute pool (cached per cell). A job runs at
most ``workers - 1`` cells at a time (at least one), so interactive requests still find a
worker.
"""

from __future__ import annotations

import asyncio
from typing import Annotated, Any

from fastapi import APIRouter, Body
from fastapi.responses import JSONResponse

from app.api.deps import CacheDep, JobsDep, PoolDep, SettingsDep
from app.api.schemas.errors import ErrorBody
from app.api.schemas.examples import LOAD_CHART_EXAMPLES
from app.api.schemas.inputs import LoadChartIn
from app.api.schemas.jobs import JobView, job_location
from app.api.schemas.results import LoadChartOut
from app.core.cache import ResultCache
from app.core.compute_pool import ComputePool, ComputeTimeout, WorkerDied
from app.core.config import Settings
from app.core.errors import job_error_body
from app.core.jobs import Progress
from app.services import model_bridge, normalise
from app.services.compute import cached_compute

router = APIRouter(tags=["load chart"])

DIRECT_CELLS = 4
JOB_KIND = "load-chart"


class ChartRun:
    """Computes the cells of one chart with bounded concurrency."""

    def __init__(
        self,
        pool: ComputePool,
        cache: ResultCache,
        settings: Settings,
        *,
        background: bool,
    ) -> None:
        self.pool, self.cache, self.settings = pool, cache, settings
        self.background = background
        width = max(1, pool.size - 1) if background else pool.size
        self._slots = asyncio.Semaphore(width)

    async def cell(self, cell: dict[str, Any]) -> dict[str, Any]:
        async with self._slots:
            try:
                result, _ = await cached_compute(
                    self.pool,
                    self.cache,
                    version=model_bridge.CACHE_VERSION,
                    request={"kind": "chart-cell", **cell},
                    fn=model_bridge.compute_chart_cell,
                    args=(cell,),
                    timeout_s=self.settings.request_timeout_s,
                    wait_for_capacity=self.background,
                )
            except (ComputeTimeout, WorkerDied) as exc:  # that cell has no value; the rest do
                return _failed_cell(cell, str(exc))
            return result

    async def chart(
        self, norm: dict[str, Any], cells: list[dict[str, Any]], progress: Progress | None = None
    ) -> dict[str, Any]:
        done = 0

        async def counted(cell: dict[str, Any]) -> dict[str, Any]:
            nonlocal done
            result = await self.cell(cell)
            done += 1
            if progress is not None:
                progress(done)
            return result

        results = list(await asyncio.gather(*(counted(c) for c in cells)))
        width = len(norm["radii_m"])
        grid = [
            [c["max_load_kg"] for c in results[row : row + width]]
            for row in range(0, len(results), width)
        ]
        return {
            "radii_m": norm["radii_m"],
            "boom_lengths_m": norm["boom_lengths_m"],
            "cells": results,
            "max_load_kg": grid,
            "versions": model_bridge.versions(norm),
            "inputs": norm,
        }


def _failed_cell(cell: dict[str, Any], error: str) -> dict[str, Any]:
    return {
        "radius_m": cell["radius_m"],
        "boom_length_m": cell["boom_length_m"],
        "max_load_kg": None,
        "limit": None,
        "governing_support": None,
        "governing_support_position": None,
        "error": error,
    }


@router.post(
    "/load-chart",
    summary="A load chart (radius x boom length) for one ground and operation",
    description=(
        f"Up to {DIRECT_CELLS} cells: answered directly (200, the chart). More: a background "
        "job (202 with `Location: /v1/jobs/{id}`; poll it for progress; its `result` is the "
        "chart and `/v1/jobs/{id}/result.csv` the CSV). Unreachable cells carry an `error` "
        "instead of a load."
    ),
    response_model=LoadChartOut,
    status_code=200,
    responses={
        202: {"model": JobView, "description": "A background job was started."},
        503: {"model": ErrorBody, "description": "Busy (workers or too many unfinished jobs)."},
    },
)
async def load_chart(
    body: Annotated[LoadChartIn, Body(openapi_examples=LOAD_CHART_EXAMPLES)],
    pool: PoolDep,
    cache: CacheDep,
    jobs: JobsDep,
    settings: SettingsDep,
) -> Any:
    norm, cells = normalise.chart(body)
    if len(cells) <= DIRECT_CELLS:
        return await ChartRun(pool, cache, settings, background=False).chart(norm, cells)
    job = jobs.create(JOB_KIND, total=len(cells))
    run = ChartRun(pool, cache, settings, background=True)

    async def work(progress: Progress) -> dict[str, Any]:
        try:
            return await asyncio.wait_for(
                run.chart(norm, cells, progress), settings.chart_timeout_s
            )
        except TimeoutError:
            limit = settings.chart_timeout_s
            raise ComputeTimeout(limit, "CRANE_CHART_TIMEOUT_S", "running") from None

    jobs.start(job, work, on_error=job_error_body)
    view = JobView.of(job).model_dump(mode="json")
    return JSONResponse(status_code=202, content=view, headers={"Location": job_location(job)})
