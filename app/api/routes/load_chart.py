"""``POST /v1/load-chart``: radius x boom length, directly (small, on the pool) or as a
background job (on the pool's background workers, or the Dask cluster: ``ChartRun``)."""

from __future__ import annotations

import asyncio
from typing import Annotated, Any

from fastapi import APIRouter, Body
from fastapi.responses import JSONResponse

from app.api.deps import (
    AdviceDep,
    CacheDep,
    ChartCellsDep,
    JobsDep,
    KeyIdDep,
    PoolDep,
    SettingsDep,
)
from app.api.schemas.errors import ErrorBody
from app.api.schemas.examples import LOAD_CHART_EXAMPLES
from app.api.schemas.jobs import JobView, job_location
from app.api.schemas.requests import LoadChartIn
from app.api.schemas.results import ChartCellOut, LoadChartOut
from app.core.errors import error_body
from app.core.failures import ComputeTimeout
from app.core.jobs import Outcome, Progress
from app.services.catalogue import versions
from app.services.charts import CellError, ChartRun, lost_cells_error

router = APIRouter(tags=["load chart"])

DIRECT_CELLS = 4
JOB_KIND = "load-chart"


async def _chart(
    body: LoadChartIn, run: ChartRun, progress: Progress | None = None
) -> tuple[LoadChartOut, dict[int, CellError]]:
    """The chart and the cells the service lost, by index (none in a complete chart)."""
    cells = body.cells()
    answers = await run.cells(cells, progress)
    out = [
        ChartCellOut.cell(q.radius_m, q.boom_length_m, a)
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
    return chart, {i: a for i, a in enumerate(answers) if isinstance(a, CellError) and a.lost}


@router.post(
    "/load-chart",
    summary="A load chart (radius x boom length) for one ground and operation",
    description=(
        f"Up to {DIRECT_CELLS} cells: answered directly (200, the chart; a cell the service "
        "could not compute makes it a 503/504, never a chart with holes). More: a background "
        "job (202 with `Location: /v1/jobs/{id}`; poll it for progress; its `result` is the "
        "chart and `/v1/jobs/{id}/result.csv` the CSV; `DELETE /v1/jobs/{id}` cancels it). "
        "Unreachable cells carry an `error` instead of a load; cells the service lost (a "
        "worker died on every try, a cell timeout) make the job `done_with_errors`. Every "
        "chart is kept: `advice_id` names its record."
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
    chart_cells: ChartCellsDep,
    cache: CacheDep,
    jobs: JobsDep,
    settings: SettingsDep,
    advice: AdviceDep,
    key_id: KeyIdDep,
) -> Any:
    body.cells()  # refuse a bad chart before anything is queued
    n_cells = len(body.radii_m) * len(body.boom_lengths_m)
    timeout, retries = settings.request_timeout_s, settings.cell_retries
    if n_cells <= DIRECT_CELLS:
        run = ChartRun(pool, cache, timeout, background=False, retries=retries)
        chart, lost = await _chart(body, run)
        if lost:
            raise next(iter(lost.values())).failure  # type: ignore[misc]
        return await advice.kept("load-chart", chart, api_key_id=key_id)
    job = jobs.create(JOB_KIND, total=n_cells, request=body.echo(), api_key_id=key_id)
    run = ChartRun(chart_cells, cache, timeout, background=True, retries=retries)

    async def work(progress: Progress) -> Outcome:
        try:
            chart, lost = await asyncio.wait_for(_chart(body, run, progress),
                                                 settings.chart_timeout_s)  # fmt: skip
        except TimeoutError:
            limit = settings.chart_timeout_s
            raise ComputeTimeout(limit, "CRANE_CHART_TIMEOUT_S", "running") from None
        result = chart.model_dump(mode="json")
        result["advice_id"] = await advice.keep("load-chart", result, api_key_id=key_id,
                                                job_id=job.id)  # fmt: skip
        if not lost:
            return Outcome(result)
        cells = [result["cells"][i] for i in sorted(lost)]
        return Outcome(result, "done_with_errors", lost_cells_error(cells, n_cells))

    jobs.start(job, work, on_error=error_body)
    view = JobView.of(job).model_dump(mode="json")
    return JSONResponse(status_code=202, content=view, headers={"Location": job_location(job)})
