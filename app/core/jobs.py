"""In-memory store of long-running jobs (load charts), polled via ``GET /v1/jobs/{id}``.

A route creates a job, starts its work with :meth:`JobStore.start` and answers ``202`` with
``Location: /v1/jobs/{id}``. The work coroutine reports progress through the callback it gets.
The store keeps every unfinished job and at most ``max_finished`` finished ones (oldest evicted).
State lives in this process only: run one uvicorn process (parallelism comes from the pool).
"""

from __future__ import annotations

import asyncio
import logging
import time
import uuid
from collections import OrderedDict
from collections.abc import Awaitable, Callable
from dataclasses import dataclass, field
from typing import Any, Literal

from app.core.failures import JobsBusy

JobStatus = Literal["queued", "running", "done", "failed"]
Progress = Callable[[int], None]
JobWork = Callable[[Progress], Awaitable[Any]]
ErrorMapper = Callable[[BaseException], dict[str, Any]]

log = logging.getLogger("app.jobs")


@dataclass
class Job:
    id: str
    kind: str
    total: int
    done: int = 0
    status: JobStatus = "queued"
    result: Any = None
    error: dict[str, Any] | None = None
    created_at: float = field(default_factory=time.time)
    started_at: float | None = None
    finished_at: float | None = None

    @property
    def finished(self) -> bool:
        return self.status in ("done", "failed")


def default_error(exc: BaseException) -> dict[str, Any]:
    return {"error": "internal_error", "detail": f"{type(exc).__name__}: {exc}"}


class JobStore:
    def __init__(self, max_finished: int = 100, max_active: int = 16) -> None:
        self.max_finished = max_finished
        self.max_active = max_active
        self._jobs: OrderedDict[str, Job] = OrderedDict()
        self._tasks: dict[str, asyncio.Task[None]] = {}

    def __len__(self) -> int:
        return len(self._jobs)

    def create(self, kind: str, total: int) -> Job:
        """Register a queued job. Raises :class:`JobsBusy` beyond ``max_active`` unfinished."""
        active = sum(1 for j in self._jobs.values() if not j.finished)
        if active >= self.max_active:
            raise JobsBusy(active, self.max_active)
        job = Job(id=uuid.uuid4().hex, kind=kind, total=max(total, 0))
        self._jobs[job.id] = job
        self._evict()
        return job

    def get(self, job_id: str) -> Job | None:
        return self._jobs.get(job_id)

    def set_progress(self, job_id: str, done: int) -> None:
        job = self._jobs[job_id]
        job.done = max(0, min(done, job.total))

    def mark_running(self, job_id: str) -> None:
        job = self._jobs[job_id]
        job.status, job.started_at = "running", time.time()

    def finish(self, job_id: str, result: Any) -> None:
        job = self._jobs[job_id]
        job.status, job.result, job.done = "done", result, job.total
        job.finished_at = time.time()
        self._evict()

    def fail(self, job_id: str, error: dict[str, Any]) -> None:
        job = self._jobs[job_id]
        job.status, job.error, job.finished_at = "failed", error, time.time()
        self._evict()

    def start(self, job: Job, work: JobWork, on_error: ErrorMapper = default_error) -> None:
        """Run ``work(progress)`` as a background task; its return value becomes the result.

        ``on_error`` turns an exception into the job's JSON error body (use the same mapping as
        the HTTP error handlers so that a failed job reads like a failed request).
        """
        task = asyncio.get_running_loop().create_task(self._run(job.id, work, on_error))
        self._tasks[job.id] = task
        task.add_done_callback(lambda _: self._tasks.pop(job.id, None))

    async def cancel_all(self) -> None:
        tasks = list(self._tasks.values())
        for task in tasks:
            task.cancel()
        await asyncio.gather(*tasks, return_exceptions=True)

    async def _run(self, job_id: str, work: JobWork, on_error: ErrorMapper) -> None:
        self.mark_running(job_id)
        try:
            result = await work(lambda done: self.set_progress(job_id, done))
        except asyncio.CancelledError:
            self.fail(job_id, {"error": "cancelled", "detail": "the service shut down"})
            raise
        except Exception as exc:  # recorded on the job, not lost
            log.warning("job %s failed: %r", job_id, exc)
            self.fail(job_id, on_error(exc))
            return
        self.finish(job_id, result)

    def _evict(self) -> None:
        finished = [j.id for j in self._jobs.values() if j.finished]
        for job_id in finished[: max(0, len(finished) - self.max_finished)]:
            del self._jobs[job_id]
