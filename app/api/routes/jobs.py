"""Polling endpoint for background jobs (load charts)."""

from __future__ import annotations

from fastapi import APIRouter, HTTPException, Response

from app.api.deps import JobsDep
from app.api.schemas.errors import ErrorBody
from app.api.schemas.jobs import JobView

router = APIRouter(tags=["jobs"])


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
