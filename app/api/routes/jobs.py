"""Polling endpoint for background jobs (load charts), and a finished chart's CSV."""

from __future__ import annotations

from fastapi import APIRouter, HTTPException, Response

from app.api.deps import JobsDep
from app.api.schemas.errors import ErrorBody
from app.api.schemas.jobs import JobView
from app.services.charts import chart_csv

router = APIRouter(tags=["jobs"])

CHART_KIND = "load-chart"


@router.get(
    "/jobs/{job_id}",
    summary="Status, progress and (when done) result of a background job",
    responses={404: {"model": ErrorBody, "description": "No such job (or it was evicted)."}},
)
async def get_job(job_id: str, jobs: JobsDep, response: Response) -> JobView:
    job = jobs.get(job_id)
    if job is None:
        raise HTTPException(status_code=404, detail=f"no job with id {job_id!r}")
    if not job.finished:
        response.headers["Retry-After"] = "1"  # polling hint
    return JobView.of(job)


@router.get(
    "/jobs/{job_id}/result.csv",
    summary="The CSV of a finished load chart (one row per cell)",
    response_class=Response,
    responses={
        200: {
            "description": "Columns: boom_length_m, radius_m, max_load_kg, limit, "
            "governing_support, error.",
            "content": {"text/csv": {"schema": {"type": "string"}}},
        },
        404: {"model": ErrorBody, "description": "No such job, or it is not a load chart."},
        409: {"model": ErrorBody, "description": "The job has not finished, or it failed."},
    },
)
async def get_job_csv(job_id: str, jobs: JobsDep) -> Response:
    job = jobs.get(job_id)
    if job is None or job.kind != CHART_KIND:
        raise HTTPException(status_code=404, detail=f"no load-chart job with id {job_id!r}")
    if job.status != "done":
        state = "failed" if job.status == "failed" else f"is {job.status} ({job.done}/{job.total})"
        raise HTTPException(
            status_code=409,
            detail=f"job {job_id} {state}: no CSV",
            headers=None if job.finished else {"Retry-After": "1"},
        )
    text = chart_csv(job.result["cells"])
    return Response(content=text, media_type="text/csv; charset=utf-8")
