"""``POST /v1/load-chart``: radius x boom length, directly (small) or as a background job.

A background chart leaves one worker free (at most ``workers - 1`` of its cells run at once),
so interactive requests still find a worker.
"""

from __future__ import annotations

import asyncio
from typing import Annotated, Any

from fastapi import APIRouter, Body
from fastapi.responses import JSONResponse

from app.api.deps import CacheDep, JobsDep, PoolDep, SettingsDep
from app.api.schemas.errors import ErrorBody
from app.api.schemas.examples import LOAD_CHART_EXAMPLES
from app.api.schemas.jobs import JobView, job_location
from app.api.schemas.requests import LoadChartIn
from app.api.schemas.results import ChartCellOut, LoadChartOut
from app.core.errors import error_body
from app.core.failures import ComputeTimeout
from app.core.jobs import Progress
from app.services.catalogue import versions
from app.services.charts import ChartRun

router = APIRouter(tags=["load chart"])

DIRECT_CELLS = 4
JOB_KIND = "load-chart"


async def _chart(
    body: LoadChartIn, run: ChartRun, progress: Progress | None = None
) -> dict[str, Any]:
    cells = body.cells()
    answers = await run.cells(cells, progress)
    out = [
        ChartCellOut.failed(q.radius_m, q.boom_length_m, a)
        if isinstance(a, str)
        else ChartCellOut.of(q.radius_m, q.boom_length_m, a)
        for (q, _), a in zip(cells, answers, strict=True)
    ]
    width = len(body.radii_m)
    chart = LoadChartOut(
        radii_m=body.radii_m,
        boom_lengths_m=body.boom_lengths_m,
        cells=out,
        max_load_kg=[
            [c.max_load_kg for c in out[i : i + width]] for i in range(0, len(out), width)
        ],
        versions=versions(body.crane, body.model),  # type: ignore[arg-type]
        inputs=body.echo(),
    )
    return chart.model_dump(mode="json")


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
    body.cells()  # refuse a bad chart before anything is queued
    n_cells = len(body.radii_m) * len(body.boom_lengths_m)
    timeout = settings.request_timeout_s
    if n_cells <= DIRECT_CELLS:
        return await _chart(body, ChartRun(pool, cache, timeout, background=False))
    job = jobs.create(JOB_KIND, total=n_cells)
    run = ChartRun(pool, cache, timeout, background=True)

    async def work(progress: Progress) -> dict[str, Any]:
        try:
            return await asyncio.wait_for(_chart(body, run, progress), settings.chart_timeout_s)
        except TimeoutError:
            limit = settings.chart_timeout_s
            raise ComputeTimeout(limit, "CRANE_CHART_TIMEOUT_S", "running") from None

    jobs.start(job, work, on_error=error_body)
    view = JobView.of(job).model_dump(mode="json")
    return JSONResponse(status_code=202, content=view, headers={"Location": job_location(job)})
