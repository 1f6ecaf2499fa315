"""Public view of a background job."""

from __future__ import annotations

from datetime import datetime
from typing import Any

from pydantic import BaseModel, Field

from app.core.jobs import Job, JobStatus


class JobProgress(BaseModel):
    done: int = Field(ge=0, description="Units of work finished (chart cells).")
    total: int = Field(ge=0, description="Units of work in the job.")


class JobView(BaseModel):
    id: str = Field(description="Job id (the last part of the Location URL).")
    kind: str = Field(description="What the job computes, e.g. 'load-chart'.")
    status: JobStatus = Field(
        description="queued, running, then: done (every cell has a value or a reason that "
        "belongs to the input), done_with_errors (cells the service could not compute: see "
        "`error.cells`), failed, cancelled (DELETE), interrupted (the service stopped or "
        "restarted while the job ran)."
    )
    progress: JobProgress = Field(description="Progress of the job.")
    created_at: datetime = Field(description="When the job was created (UTC).")
    started_at: datetime | None = Field(default=None, description="When it started (UTC).")
    finished_at: datetime | None = Field(default=None, description="When it ended (UTC).")
    result: Any = Field(
        default=None, description="The chart, when status is done or done_with_errors."
    )
    error: dict[str, Any] | None = Field(
        default=None, description="Why the job is not plainly done (every status but done)."
    )

    @classmethod
    def of(cls, job: Job) -> JobView:
        return cls.model_validate(job, from_attributes=True)


def job_location(job: Job) -> str:
    """The ``Location`` header value of a 202 answer."""
    return f"/v1/jobs/{job.id}"
