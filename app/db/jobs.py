"""Jobs in the database: every state change of a job is written (the row is replaced), so a
job outlives the process; at start-up the jobs a previous process left unfinished are marked
``interrupted`` (decision: not resumed, see docs/architecture.md)."""

from __future__ import annotations

from dataclasses import fields
from datetime import UTC, datetime

from sqlalchemy import delete, update
from sqlalchemy.orm import Session

from app.core.jobs import INTERRUPTED, UNFINISHED, Job
from app.db.database import Database
from app.db.tables import JobRow


def to_row(job: Job) -> JobRow:
    return JobRow(**{f.name: getattr(job, f.name) for f in fields(Job)})


def to_job(row: JobRow) -> Job:
    return Job(**{f.name: getattr(row, f.name) for f in fields(Job)})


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
