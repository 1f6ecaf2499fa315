"""The service's own failures (not the caller's input): one base, one HTTP handler.

Each says its status, a stable ``error`` code, a plain ``detail``, headers and extra fields; the
handler in ``app.core.errors`` and a failed background job both answer with ``body()``. Stdlib
only: the pool and the job store raise them.
"""

from __future__ import annotations

from typing import Any, Literal


class ServiceError(Exception):
    """Busy, timed out or a worker died: the request was fine, the service could not answer."""

    status = 503
    code = "service_error"
    retry_after_s: int | None = None

    def detail(self) -> str:
        return self.code

    def __str__(self) -> str:
        return self.detail()

    def extra(self) -> dict[str, Any]:
        return {} if self.retry_after_s is None else {"retry_after_s": self.retry_after_s}

    def headers(self) -> dict[str, str]:
        return {} if self.retry_after_s is None else {"Retry-After": str(self.retry_after_s)}

    def body(self) -> dict[str, Any]:
        return {"error": self.code, "detail": self.detail(), **self.extra()}


class PoolBusy(ServiceError):
    code = "busy"

    def __init__(self, retry_after_s: int, waiting: int, max_queue: int) -> None:
        super().__init__(retry_after_s, waiting, max_queue)
        self.retry_after_s, self.waiting, self.max_queue = retry_after_s, waiting, max_queue

    def detail(self) -> str:
        return (
            f"All compute workers are busy and {self.waiting} requests are waiting "
            f"(limit CRANE_MAX_QUEUE={self.max_queue}). Retry after {self.retry_after_s} s."
        )


class JobsBusy(ServiceError):
    """Too many unfinished jobs."""

    code = "busy"
    retry_after_s = 10

    def __init__(self, active: int, max_active: int) -> None:
        super().__init__(active, max_active)
        self.active, self.max_active = active, max_active

    def detail(self) -> str:
        return f"{self.active} jobs are unfinished (limit {self.max_active}); retry later."


class WorkerDied(ServiceError):
    code = "worker_died"
    retry_after_s = 1

    def __init__(self, exitcode: int | None) -> None:
        super().__init__(exitcode)
        self.exitcode = exitcode

    def detail(self) -> str:
        return (
            f"worker died, retry (exit code {self.exitcode}); it was replaced, the next "
            "request runs on a fresh worker."
        )


class ComputeTimeout(ServiceError):
    status = 504
    code = "compute_timeout"

    def __init__(self, limit_s: float, setting: str, phase: Literal["queued", "running"]) -> None:
        super().__init__(limit_s, setting, phase)
        self.limit_s, self.setting, self.phase = limit_s, setting, phase

    def detail(self) -> str:
        return (
            f"The computation did not finish within {self.limit_s:g} s (it was {self.phase} "
            "when the limit passed) and was stopped. Simplify the request, or raise the "
            f"limit with {self.setting} (seconds)."
        )

    def extra(self) -> dict[str, Any]:
        return {"limit_s": self.limit_s, "setting": self.setting, "phase": self.phase}
