"""A bounded pool of compute worker processes, driven from the asyncio event loop (the
blocking pipe I/O runs in a small thread pool, so ``submit`` never blocks the loop).

* At most ``workers`` jobs run and ``max_queue`` interactive ones wait; one more gets
  :class:`PoolBusy` (HTTP 503 + Retry-After).
* Background work (chart cells, ``wait_for_capacity=True``) has its own queue (bounded by the
  job store), not counted in ``max_queue``, and runs on at most ``workers -
  interactive_workers`` workers, however many jobs run: the rest stay for interactive requests.
* ``timeout_s`` bounds queueing plus running of an interactive request, the running time only
  of background work; at the deadline the worker is killed and replaced (:class:`ComputeTimeout`).
* A worker that dies mid-job (crash, hard exit, OOM kill) is replaced; the caller gets
  :class:`WorkerDied`.
"""

from __future__ import annotations

import asyncio
import math
import multiprocessing
from collections.abc import Callable, Coroutine, Sequence
from concurrent.futures import ThreadPoolExecutor
from contextlib import suppress
from typing import Any, Protocol, TypeVar, TypeVarTuple, Unpack, cast

from app.core.failures import ComputeTimeout, PoolBusy, WorkerDied
from app.core.pool_worker import RemoteTraceback, WorkerHandle, ping

R = TypeVar("R")
Ts = TypeVarTuple("Ts")

DEFAULT_TIMEOUT_SETTING = "CRANE_REQUEST_TIMEOUT_S"


class Submitter(Protocol):
    """Where computations run: the :class:`ComputePool`, or for chart cells a Dask cluster
    (``app.core.dask_cells.DaskCells``), with the same ``submit``."""

    async def submit(
        self,
        fn: Callable[[Unpack[Ts]], R],
        *args: *Ts,
        timeout_s: float,
        timeout_setting: str = ...,
        wait_for_capacity: bool = ...,
    ) -> R: ...


class ComputePool:
    """``workers`` processes started with the 'spawn' method (no inherited locks or threads)."""

    def __init__(
        self,
        workers: int,
        max_queue: int,
        *,
        preload: Sequence[str] = (),
        interactive_workers: int = 1,
    ) -> None:
        if workers < 1 or max_queue < 0:
            raise ValueError("workers must be >= 1 and max_queue >= 0")
        self.size = workers
        self.max_queue = max_queue
        self.interactive_workers = max(0, min(interactive_workers, workers - 1))
        self._background_slots = asyncio.Semaphore(workers - self.interactive_workers)
        self._preload = tuple(preload)
        self._ctx = multiprocessing.get_context("spawn")
        self._threads = ThreadPoolExecutor(max_workers=workers + 4, thread_name_prefix="pool-io")
        self._idle: asyncio.Queue[WorkerHandle] = asyncio.Queue()
        self._workers: set[WorkerHandle] = set()
        self._background: set[asyncio.Task[None]] = set()
        self._waiting = 0
        self._running = 0
        self._mean_job_s = 1.0
        self._closed = False

    # -- lifecycle -------------------------------------------------------------------------

    async def start(self) -> None:
        """Start all worker processes (their imports finish in the background)."""
        handles = await asyncio.gather(*(self._spawn() for _ in range(self.size)))
        for handle in handles:
            self._idle.put_nowait(handle)

    async def shutdown(self) -> None:
        """Stop idle workers gracefully, kill busy ones, release the I/O threads."""
        self._closed = True
        loop = asyncio.get_running_loop()
        for task in list(self._background):
            with suppress(BaseException):
                await asyncio.wait_for(task, timeout=10)
        idle = self._take_idle()
        busy = [w for w in self._workers if w not in idle]
        await asyncio.gather(
            *(loop.run_in_executor(self._threads, w.stop) for w in idle),
            *(loop.run_in_executor(self._threads, w.kill) for w in busy),
            return_exceptions=True,
        )
        self._workers.clear()
        self._threads.shutdown(wait=False, cancel_futures=True)

    # -- public API ------------------------------------------------------------------------

    def busy(self) -> PoolBusy | None:
        """The refusal an interactive request would get now (None: it would be admitted)."""
        if self._closed or (self._idle.empty() and self._waiting >= self.max_queue):
            return PoolBusy(self._retry_after(), self._waiting, self.max_queue)
        return None

    async def submit(
        self,
        fn: Callable[[Unpack[Ts]], R],
        *args: *Ts,
        timeout_s: float,
        timeout_setting: str = DEFAULT_TIMEOUT_SETTING,
        wait_for_capacity: bool = False,
    ) -> R:
        """Run ``fn(*args)`` in a worker process and return its result.

        ``fn`` and ``args`` must be picklable (``fn`` a module-level function). Exceptions raised
        by ``fn`` are re-raised here with the worker's traceback as ``__cause__``.
        ``timeout_setting`` names the setting to quote in the timeout error message.
        ``wait_for_capacity=True``: background work (see the module's description); interactive
        requests leave it False.
        """
        if self._closed:
            raise PoolBusy(self._retry_after(), self._waiting, self.max_queue)
        loop = asyncio.get_running_loop()
        if wait_for_capacity:
            async with self._background_slots:
                worker = await self._acquire(None, timeout_s, timeout_setting)
                deadline = loop.time() + timeout_s  # running time only
                result = await self._run(worker, fn, args, deadline, timeout_s, timeout_setting)
            return cast(R, result)
        deadline = loop.time() + timeout_s
        worker = await self._acquire(deadline, timeout_s, timeout_setting)
        return cast(R, await self._run(worker, fn, args, deadline, timeout_s, timeout_setting))

    async def warm_up(self, timeout_s: float = 10.0) -> int:
        """Ping every idle worker (busy ones count if their process is alive).

        Returns the number of healthy workers; failed ones are replaced.
        """
        deadline = asyncio.get_running_loop().time() + timeout_s
        idle = self._take_idle()
        busy_alive = sum(1 for w in self._workers if w not in idle and w.is_alive())
        results = await asyncio.gather(
            *(self._run(w, ping, (), deadline, timeout_s, "warm-up") for w in idle),
            return_exceptions=True,
        )
        return busy_alive + sum(1 for r in results if isinstance(r, int))

    # -- internals -------------------------------------------------------------------------

    def _take_idle(self) -> list[WorkerHandle]:
        """Every idle worker, taken out of the idle queue."""
        return [self._idle.get_nowait() for _ in range(self._idle.qsize())]

    async def _spawn(self) -> WorkerHandle:
        loop = asyncio.get_running_loop()
        handle = await loop.run_in_executor(self._threads, WorkerHandle, self._ctx, self._preload)
        self._workers.add(handle)
        return handle

    async def _acquire(self, deadline: float | None, limit_s: float, setting: str) -> WorkerHandle:
        """An idle live worker (one that died while idle is replaced quietly): interactive,
        admitted and by ``deadline``; background work (None), however long that takes."""
        loop = asyncio.get_running_loop()
        if deadline is not None:  # only interactive requests count against max_queue
            if (refusal := self.busy()) is not None:
                raise refusal
            self._waiting += 1
        try:
            while True:
                left = None if deadline is None else max(deadline - loop.time(), 0.0)
                worker = await asyncio.wait_for(self._idle.get(), timeout=left)
                if worker.is_alive():
                    return worker
                await self._replace(worker, None)
        except TimeoutError:
            raise ComputeTimeout(limit_s, setting, "queued") from None
        finally:
            if deadline is not None:
                self._waiting -= 1

    async def _run(
        self,
        worker: WorkerHandle,
        fn: Callable[..., Any],
        args: tuple[Any, ...],
        deadline: float,
        limit_s: float,
        setting: str,
    ) -> Any:
        loop = asyncio.get_running_loop()
        started = loop.time()
        self._running += 1
        call = loop.run_in_executor(self._threads, worker.call, fn, args)
        try:
            done, _ = await asyncio.wait({call}, timeout=max(deadline - started, 0.0))
        except asyncio.CancelledError:  # caller went away: the reply would be stale
            self._in_background(self._retire_and_respawn(worker, call))
            raise
        finally:
            self._running -= 1
        if not done:
            await self._replace(worker, call)
            raise ComputeTimeout(limit_s, setting, "running")
        try:
            status, payload, tb = call.result()
        except WorkerDied:
            await self._replace(worker, call)
            raise
        except BaseException:  # pickling failed on either side; the pipe is still in step
            self._idle.put_nowait(worker)
            raise
        self._idle.put_nowait(worker)
        if fn is not ping:  # the mean job time drives Retry-After
            self._mean_job_s = 0.8 * self._mean_job_s + 0.2 * (loop.time() - started)
        if status == "ok":
            return payload
        error = cast(BaseException, payload)
        error.__cause__ = RemoteTraceback(tb or "")
        raise error

    async def _replace(self, worker: WorkerHandle, call: asyncio.Future[Any] | None) -> None:
        """Kill ``worker`` and put a fresh one in the idle queue; completes even if the caller
        is cancelled meanwhile (so no worker slot is ever lost)."""
        await asyncio.shield(self._in_background(self._retire_and_respawn(worker, call)))

    async def _retire_and_respawn(
        self, worker: WorkerHandle, call: asyncio.Future[Any] | None
    ) -> None:
        if self._closed:  # shutdown() already killed it and is releasing the threads
            worker.kill()
        else:
            await asyncio.get_running_loop().run_in_executor(self._threads, worker.kill)
        if call is not None:
            with suppress(BaseException):
                await call  # the blocked thread sees EOF and ends
        worker.close()
        self._workers.discard(worker)
        if not self._closed:
            self._idle.put_nowait(await self._spawn())

    def _in_background(self, coro: Coroutine[Any, Any, None]) -> asyncio.Task[None]:
        task = asyncio.get_running_loop().create_task(coro)
        self._background.add(task)
        task.add_done_callback(self._background.discard)
        return task

    def _retry_after(self) -> int:
        backlog = self._waiting + self._running + 1
        return max(1, min(60, math.ceil(self._mean_job_s * backlog / self.size)))
