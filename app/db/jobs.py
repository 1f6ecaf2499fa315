"""Jobs in the database: every state change of a job is written (the row is replaced), so a
job outlives the process; at start-up the jobs a previous process left unfinished are marked
``interrupted`` (decision: not resumed, see docs/architecture.md)."""

from __future__ import annotations

from datetime import UTC, datetime

from sqlalchemy import delete, select, update
from sqlalchemy.orm import Session

from app.core.jobs import INTERRUPTED, UNFINISHED, Job
from app.db.database import Database
from app.db.tables import JobRow


def _dt(value: float | None) -> datetime | None:
    return None if value is None else datetime.fromtimestamp(value, tz=UTC)


def _ts(value: datetime | None) -> float | None:
    return None if value is None else value.timestamp()


def to_row(job: Job) -> JobRow:
    created = _dt(job.created_at)
    assert created is not None
    return JobRow(
        id=job.id,
        kind=job.kind,
        status=job.status,
        total=job.total,
        done=job.done,
        created_at=created,
        started_at=_dt(job.started_at),
        finished_at=_dt(job.finished_at),
        api_key_id=job.api_key_id,
        request=job.request,
        result=job.result,
        error=job.error,
    )


def to_job(row: JobRow) -> Job:
    return Job(
        id=row.id,
        kind=row.kind,
        total=row.total,
        done=row.done,
        status=row.status,  # type: ignore[arg-type]
        result=row.result,
        error=row.error,
        created_at=row.created_at.timestamp(),
        started_at=_ts(row.started_at),
        finished_at=_ts(row.finished_at),
        request=row.request,
        api_key_id=row.api_key_id,
    )


class JobRecords:
    """The job store's sink (``app.core.jobs.JobSink``)."""

    def __init__(self, db: Database) -> None:
        self.db = db

    def save(self, job: Job) -> None:
        row = to_row(job)
        self.db.submit(lambda session: session.merge(row))

    async def load(self, job_id: str) -> Job | None:
        def read(session: Session) -> Job | None:
            row = session.get(JobRow, job_id)
            return None if row is None else to_job(row)

        return await self.db.call(read)

    def interrupt_unfinished(self) -> int:
        """Blocking, at start-up: jobs left queued or running by a previous process."""

        def mark(session: Session) -> int:
            statement = (
                update(JobRow)
                .where(JobRow.status.in_(UNFINISHED))
                .values(status="interrupted", error=INTERRUPTED, finished_at=datetime.now(UTC))
            )
            return int(session.execute(statement).rowcount or 0)  # type: ignore[attr-defined]

        return self.db.run(mark)

    def prune(self, older_than: datetime) -> int:
        """Delete jobs that finished before ``older_than`` (blocking). Never an unfinished
        one, however old; a job just marked ``interrupted`` is counted from then."""

        def remove(session: Session) -> int:
            statement = delete(JobRow).where(
                JobRow.finished_at < older_than, JobRow.status.not_in(UNFINISHED)
            )
            return int(session.execute(statement).rowcount or 0)  # type: ignore[attr-defined]

        return self.db.run(remove)


def unfinished_ids(session: Session) -> list[str]:
    return list(session.scalars(select(JobRow.id).where(JobRow.status.in_(UNFINISHED))))
