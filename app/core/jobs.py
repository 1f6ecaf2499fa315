"""Store of long-running jobs (load charts), polled via ``GET /v1/jobs/{id}`` (statuses: the
``JobView`` schema). A route creates a job and starts its work (:meth:`JobStore.start`); the
work reports progress through its callback and returns the result, or an :class:`Outcome`
when cells failed. Memory keeps every unfinished job and ``max_finished`` finished ones; the
``sink`` (the database, ``app.db.jobs``) keeps every state change: a job outlives the process.
"""

from __future__ import annotations

import asyncio
import logging
import uuid
from collections import OrderedDict
from collections.abc import AsyncIterator, Awaitable, Callable
from contextlib import asynccontextmanager, suppress
from dataclasses import dataclass, field, replace
from datetime import UTC, datetime
from typing import Any, Literal, Protocol

from app.core.failures import JobsBusy

JobStatus = Literal[
    "queued", "running", "done", "done_with_errors", "failed", "cancelled", "interrupted"
]
UNFINISHED: tuple[JobStatus, ...] = ("queued", "running")
Progress = Callable[[int], None]
ErrorMapper = Callable[[BaseException], dict[str, Any]]

INTERRUPTED = {
    "error": "interrupted",
    "detail": "the service stopped while this job ran; its cells were not all computed. "
    "Submit the chart again.",
}
CANCELLED = {"error": "cancelled", "detail": "cancelled by DELETE /v1/jobs/{id}"}

log = logging.getLogger("app.jobs")


class Slots:
    """At most ``capacity()`` holders at once, granted in the order they asked (an
    ``asyncio.Lock`` queues its waiters first come, first served). The capacity is re-read
    every ``refresh_s`` while a holder is awaited: it may change (Dask workers join, leave).

    One instance shared by all jobs is a FIFO of cells (the Dask cluster's threads); one per
    job, sized like the shared one, makes the jobs take turns in front of it (a job has at
    most one round of cells in the shared queue, so a later job's cells are not queued
    behind all of an earlier job's: round-robin)."""

    def __init__(self, capacity: Callable[[], Awaitable[int]], refresh_s: float = 2.0) -> None:
        self.capacity, self.refresh_s = capacity, refresh_s
        self.held = 0
        self._turn = asyncio.Lock()
        self._freed = asyncio.Event()

    @asynccontextmanager
    async def slot(self) -> AsyncIterator[None]:
        async with self._turn:  # the first in line waits for room; the others behind it
            while True:
                self._freed.clear()
                if self.held < await self.capacity():
                    break
                with suppress(TimeoutError):
                    await asyncio.wait_for(self._freed.wait(), self.refresh_s)
            self.held += 1
        try:
            yield
        finally:
            self.held -= 1
            self._freed.set()


@dataclass(frozen=True)
class Outcome:
    """What a job's work returns when the plain 'done' would hide something."""

    result: Any
    status: JobStatus = "done"
    error: dict[str, Any] | None = None


JobWork = Callable[[Progress], Awaitable[Any]]


@dataclass
class Job:
    id: str
    kind: str
    total: int
    done: int = 0
    status: JobStatus = "queued"
    result: Any = None
    error: dict[str, Any] | None = None
    created_at: datetime = field(default_factory=lambda: datetime.now(UTC))
    started_at: datetime | None = None
    finished_at: datetime | None = None
    request: dict[str, Any] | None = None
    api_key_id: str | None = None

    @property
    def finished(self) -> bool:
        return self.status not in UNFINISHED

    @property
    def progress(self) -> dict[str, int]:
        return {"done": self.done, "total": self.total}


class JobSink(Protocol):
    """Where job states are kept beyond this process (the database)."""

    def save(self, job: Job) -> None:
        """Record this state of the job (non-blocking, in order)."""

    async def load(self, job_id: str) -> Job | None:
        """A job not in memory (finished long ago, or from before a restart)."""


def default_error(exc: BaseException) -> dict[str, Any]:
    return {"error": "internal_error", "detail": f"{type(exc).__name__}: {exc}"}


class JobStore:
    def __init__(
        self, max_finished: int = 100, max_active: int = 16, sink: JobSink | None = None
    ) -> None:
        self.max_finished = max_finished
        self.max_active = max_active
        self.sink = sink
        self._jobs: OrderedDict[str, Job] = OrderedDict()
        self._tasks: dict[str, asyncio.Task[None]] = {}
        self._cancelled: set[str] = set()

    def create(
        self,
        kind: str,
        total: int,
        *,
        request: dict[str, Any] | None = None,
        api_key_id: str | None = None,
    ) -> Job:
        """Register a queued job. Raises :class:`JobsBusy` beyond ``max_active`` unfinished."""
        active = sum(1 for j in self._jobs.values() if not j.finished)
        if active >= self.max_active:
            raise JobsBusy(active, self.max_active)
        job = Job(uuid.uuid4().hex, kind, max(total, 0), request=request, api_key_id=api_key_id)
        self._jobs[job.id] = job
        self._save(job)
        self._evict()
        return job

    def get(self, job_id: str) -> Job | None:
        """The job if it is in memory (see :meth:`find` for every job ever kept)."""
        return self._jobs.get(job_id)

    async def find(self, job_id: str) -> Job | None:
        job = self._jobs.get(job_id)
        if job is None and self.sink is not None:
            job = await self.sink.load(job_id)
        return job

    def finish(self, job_id: str, result: Any, status: JobStatus = "done",
               error: dict[str, Any] | None = None) -> None:  # fmt: skip
        total = self._jobs[job_id].total
        self._set(job_id, status=status, result=result, error=error, done=total,
                  finished_at=datetime.now(UTC))  # fmt: skip

    def fail(self, job_id: str, error: dict[str, Any], status: JobStatus = "failed") -> None:
        self._set(job_id, status=status, error=error, finished_at=datetime.now(UTC))

    def _set(self, job_id: str, **changes: Any) -> None:
        """Change the job's state and keep it (every change reaches the sink, in order)."""
        job = self._jobs[job_id]
        for name, value in changes.items():
            setattr(job, name, value)
        self._save(job)
        if job.finished:
            self._evict()

    def start(self, job: Job, work: JobWork, on_error: ErrorMapper = default_error) -> None:
        """Run ``work(progress)`` as a background task; its return value becomes the result.

        ``on_error`` turns an exception into the job's JSON error body (use the same mapping as
        the HTTP error handlers so that a failed job reads like a failed request).
        """
        task = asyncio.get_running_loop().create_task(self._run(job.id, work, on_error))
        self._tasks[job.id] = task
        task.add_done_callback(lambda _: self._tasks.pop(job.id, None))

    async def cancel(self, job_id: str) -> Job | None:
        """Cancel an unfinished job (its queued and running cells with it); ``None``: unknown.
        A finished job is returned unchanged."""
        job = await self.find(job_id)
        if job is None or job.finished:
            return job
        task = self._tasks.get(job_id)
        self._cancelled.add(job_id)
        if task is None:  # never started (or already gone): just record it
            self.fail(job_id, CANCELLED, "cancelled")
            return job
        task.cancel()
        await asyncio.gather(task, return_exceptions=True)
        return job

    async def cancel_all(self) -> None:
        """At shutdown: every running job ends ``interrupted``."""
        tasks = list(self._tasks.values())
        for task in tasks:
            task.cancel()
        await asyncio.gather(*tasks, return_exceptions=True)

    async def _run(self, job_id: str, work: JobWork, on_error: ErrorMapper) -> None:
        self._set(job_id, status="running", started_at=datetime.now(UTC))
        total = self._jobs[job_id].total
        try:
            result = await work(lambda done: self._set(job_id, done=max(0, min(done, total))))
        except asyncio.CancelledError:
            if job_id in self._cancelled:
                self.fail(job_id, CANCELLED, "cancelled")
                return
            self.fail(job_id, INTERRUPTED, "interrupted")
            raise
        except Exception as exc:  # recorded on the job, not lost
            log.warning("job %s failed: %r", job_id, exc)
            self.fail(job_id, on_error(exc))
            return
        if isinstance(result, Outcome):
            self.finish(job_id, result.result, result.status, result.error)
        else:
            self.finish(job_id, result)

    def _save(self, job: Job) -> None:
        if self.sink is not None:
            self.sink.save(replace(job))  # a snapshot: later changes do not race the write

    def _evict(self) -> None:
        finished = [j.id for j in self._jobs.values() if j.finished]
        for job_id in finished[: max(0, len(finished) - self.max_finished)]:
            del self._jobs[job_id]
            self._cancelled.discard(job_id)
