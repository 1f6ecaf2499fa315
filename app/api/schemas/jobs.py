"""Public view of a background job."""

from __future__ import annotations

from datetime import UTC, datetime
from typing import Any

from pydantic import BaseModel, Field

from app.core.jobs import Job, JobStatus


def _ts(value: float | None) -> datetime | None:
    return None if value is None else datetime.fromtimestamp(value, tz=UTC)


class JobProgress(BaseModel):
    done: int = Field(ge=0)
    total: int = Field(ge=0)


class JobView(BaseModel):
    id: str
    kind: str
    status: JobStatus
    progress: JobProgress
    created_at: datetime
    started_at: datetime | None = None
    finished_at: datetime | None = None
    result: Any = Field(default=None, description="Present when status is 'done'.")
    error: dict[str, Any] | None = Field(default=None, description="When status is 'failed'.")

    @classmethod
    def of(cls, job: Job) -> JobView:
        return cls(
            id=job.id,
            kind=job.kind,
            status=job.status,
            progress=JobProgress(done=job.done, total=job.total),
            created_at=datetime.fromtimestamp(job.created_at, tz=UTC),
            started_at=_ts(job.started_at),
            finished_at=_ts(job.finished_at),
            result=job.result,
            error=job.error,
        )


def job_location(job: Job) -> str:
    """The ``Location`` header value of a 202 answer."""
    return f"/v1/jobs/{job.id}"
