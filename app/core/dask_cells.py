"""Chart cells on a Dask distributed cluster (``CRANE_DASK_SCHEDULER``), instead of the pool,
with the semantics of the pool's background work as far as they apply (docs/architecture.md,
"Charts beyond one machine"): submitted by name (:func:`app.core.pool_worker.run_named`), so
the web process never imports the model; one FIFO of cells here, at most as many running as
the cluster has threads (a cell's time limit counts its running time); a lost worker or
scheduler is :class:`DaskWorkerLost` (retried as a dead worker), any other failure
:class:`DaskCellFailed` (a cell error, never a silent hole); the model's refusals pass as they
are. Timeout or cancellation releases the future (a running one finishes, thrown away).
"""

from __future__ import annotations

import asyncio
import logging
import time
import uuid
from collections.abc import Callable
from contextlib import suppress
from typing import Any, TypeVar, TypeVarTuple, Unpack, cast

from app.core.compute_pool import DEFAULT_TIMEOUT_SETTING
from app.core.failures import ComputeTimeout, ServiceError, WorkerDied
from app.core.jobs import Slots
from app.core.pool_worker import Task, run_named

R = TypeVar("R")
Ts = TypeVarTuple("Ts")

log = logging.getLogger("app.dask")

CONNECT_TIMEOUT_S = 30.0
CAPACITY_REFRESH_S = 2.0


class DaskWorkerLost(WorkerDied):
    code = "worker_died"

    def __init__(self, reason: str) -> None:
        super().__init__(None)
        self.reason = reason

    def detail(self) -> str:
        return f"a Dask worker was lost while computing ({self.reason}); retry."


class DaskCellFailed(ServiceError):
    code = "dask_cell_failed"

    def __init__(self, reason: str) -> None:
        super().__init__(reason)
        self.reason = reason

    def detail(self) -> str:
        return f"the Dask cluster could not compute it: {self.reason}"


def _is_model_error(exc: BaseException) -> bool:
    """The model's refusals (``CraneModelError``) are answers about the input, not failures;
    recognised by their class's module, so the web process imports no model code here."""
    return any(k.__module__ == "model.errors" for k in type(exc).__mro__)


class DaskCells:
    """Runs named tasks on a Dask cluster; ``submit`` has the pool's signature."""

    def __init__(self, client: Any) -> None:
        self.client = client
        self.slots = Slots(self.capacity, CAPACITY_REFRESH_S)
        self._capacity = 0
        self._capacity_at = -1e9

    @classmethod
    async def connect(cls, address: str, timeout_s: float = CONNECT_TIMEOUT_S) -> DaskCells:
        from distributed import Client  # only when configured: the service starts faster

        client = await Client(address, asynchronous=True, timeout=timeout_s)  # type: ignore[no-untyped-call]
        cells = cls(client)
        log.info("dask scheduler connected", extra={"address": address,
                                                    "threads": await cells.capacity()})  # fmt: skip
        return cells

    async def close(self) -> None:
        with suppress(Exception):
            await self.client.close()

    async def capacity(self) -> int:
        """Worker threads of the cluster now (cached for a few seconds)."""
        now = time.monotonic()
        if now - self._capacity_at > CAPACITY_REFRESH_S:
            with suppress(Exception):
                self._capacity = sum((await self.client.nthreads()).values())
            self._capacity_at = now
        return self._capacity

    async def submit(
        self,
        fn: Callable[[Unpack[Ts]], R],
        *args: *Ts,
        timeout_s: float,
        timeout_setting: str = DEFAULT_TIMEOUT_SETTING,
        wait_for_capacity: bool = True,
    ) -> R:
        """``fn(*args)`` on a Dask worker; ``fn`` must be a :class:`Task` (submitted by name)."""
        if not isinstance(fn, Task):
            raise TypeError("only named tasks (app.core.pool_worker.Task) run on Dask")
        async with self.slots.slot():  # 0 workers: waits for one to join
            return cast(R, await self._run(fn, args, timeout_s, timeout_setting))

    async def _run(
        self, task: Task[Any], args: tuple[Any, ...], timeout_s: float, setting: str
    ) -> Any:
        from distributed import KilledWorker
        from distributed.client import FutureCancelledError

        key = f"crane-cell-{uuid.uuid4().hex}"  # its prefix in the dashboard: crane-cell
        try:
            future = self.client.submit(run_named, task.module, task.name, *args, key=key,
                                        pure=False, retries=0)  # fmt: skip
        except Exception as exc:
            raise DaskWorkerLost(f"submit failed: {type(exc).__name__}: {exc}") from exc
        try:
            return await asyncio.wait_for(future.result(), timeout_s)
        except TimeoutError:
            raise ComputeTimeout(timeout_s, setting, "running") from None
        except (KilledWorker, FutureCancelledError, OSError) as exc:  # worker or scheduler lost
            raise DaskWorkerLost(f"{type(exc).__name__}: {exc}") from exc
        except Exception as exc:
            if _is_model_error(exc):
                raise
            raise DaskCellFailed(f"{type(exc).__name__}: {exc}") from exc
        finally:
            if not future.done():
                with suppress(Exception):
                    await asyncio.shield(future.cancel())
