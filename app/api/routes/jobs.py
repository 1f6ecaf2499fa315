"""Background jobs (load charts): status, a finished chart's CSV, cancellation."""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter, HTTPException, Response
from fastapi.responses import JSONResponse

from app.api.deps import JobsDep
from app.api.schemas.errors import ErrorBody
from app.api.schemas.jobs import JobView
from app.services.charts import chart_csv

router = APIRouter(tags=["jobs"])

CHART_KIND = "load-chart"
WITH_RESULT = ("done", "done_with_errors")
NOT_FOUND: dict[int | str, dict[str, Any]] = {
    404: {"model": ErrorBody, "description": "No such job."}
}


def _missing(job_id: str) -> HTTPException:
    return HTTPException(status_code=404, detail=f"no job with id {job_id!r}")


@router.get(
    "/jobs/{job_id}",
    summary="Status, progress and (when done) result of a background job",
    description="Jobs are kept in the database: a job from before a restart is still here "
    "(ended `interrupted` if it was running then). A job cancelled by DELETE answers 410 "
    "Gone, with its last state.",
    response_model=JobView,
    responses={
        **NOT_FOUND,
        410: {"model": JobView, "description": "Cancelled (DELETE): the job's last state."},
    },
)
async def get_job(job_id: str, jobs: JobsDep, response: Response) -> Any:
    job = await jobs.find(job_id)
    if job is None:
        raise _missing(job_id)
    if job.status == "cancelled":  # deleted for HTTP; kept for the record
        return JSONResponse(status_code=410, content=JobView.of(job).model_dump(mode="json"))
    if not job.finished:
        response.headers["Retry-After"] = "1"  # polling hint
    return JobView.of(job)


@router.delete(
    "/jobs/{job_id}",
    summary="Cancel a background job (its queued and running cells with it)",
    description="The job ends `cancelled` and stays readable. A finished job is left as it "
    "is (409).",
    responses={
        **NOT_FOUND,
        409: {"model": ErrorBody, "description": "The job had already finished."},
    },
)
async def cancel_job(job_id: str, jobs: JobsDep) -> JobView:
    job = await jobs.find(job_id)
    if job is not None and job.finished:
        raise HTTPException(status_code=409, detail=f"job {job_id} already ended {job.status}")
    job = await jobs.cancel(job_id)
    if job is None:
        raise _missing(job_id)
    return JobView.of(job)


@router.get(
    "/jobs/{job_id}/result.csv",
    summary="The CSV of a finished load chart (one row per cell)",
    response_class=Response,
    responses={
        200: {
            "description": "Columns: boom_length_m, radius_m, max_load_kg, limit, "
            "governing_support, error. `X-Job-Status`: done or done_with_errors (then the "
            "error column of each lost cell says why it has no load).",
            "content": {"text/csv": {"schema": {"type": "string"}}},
        },
        404: {"model": ErrorBody, "description": "No such job, or it is not a load chart."},
        409: {"model": ErrorBody, "description": "The job has not finished, or has no chart."},
    },
)
async def get_job_csv(job_id: str, jobs: JobsDep) -> Response:
    job = await jobs.find(job_id)
    if job is None or job.kind != CHART_KIND:
        raise HTTPException(status_code=404, detail=f"no load-chart job with id {job_id!r}")
    if job.status not in WITH_RESULT:
        state = f"ended {job.status}" if job.finished else f"is {job.status}"
        raise HTTPException(
            status_code=409,
            detail=f"job {job_id} {state} ({job.done}/{job.total}): no CSV",
            headers=None if job.finished else {"Retry-After": "1"},
        )
    text = chart_csv(job.result["cells"])
    return Response(content=text, media_type="text/csv; charset=utf-8",
                    headers={"X-Job-Status": job.status})  # fmt: skip
