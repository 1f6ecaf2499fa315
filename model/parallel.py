"""Independent simulations side by side in threads of one process.

The compiled integrator releases the GIL for the whole run (cffi does for every call into C),
so two threads keep both cores of the target machine busy without a second copy of the model in
another process (measured: 4 simulations in 294 ms one after the other, 159 ms on 2 threads).
The results do not depend on the threads: every task is a pure function of its inputs, and the
results come back in the order of the inputs.

CRANE_MODEL_THREADS sets how many threads one search may use (default: the cores this process
may run on, at most 2; 1 runs everything in the calling thread).
"""

from __future__ import annotations

import math
import os
import threading
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from typing import Any, TypeVar

T = TypeVar("T")
R = TypeVar("R")
DEFAULT_MAX_THREADS = 2


def model_threads() -> int:
    if current_pool() is not None:  # a search inside a batch pool: the pool is the parallelism
        return 1
    raw = os.environ.get("CRANE_MODEL_THREADS", "")
    if raw.strip().isdigit() and int(raw) >= 1:
        return int(raw)
    return max(1, min(DEFAULT_MAX_THREADS, _usable_cores()))


def _usable_cores() -> int:
    """The cores this process may run on (a container's cpuset), else the machine's."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def map_in_threads(task: Callable[[T], R], items: Sequence[T]) -> list[R]:
    """[task(x) for x in items], run side by side; the first exception raised is re-raised."""
    threads = min(model_threads(), len(items))
    if threads <= 1:
        return [task(x) for x in items]
    with ThreadPoolExecutor(max_workers=threads, thread_name_prefix="crane-model") as pool:
        return list(pool.map(task, items))


def start_beside(task: Callable[[], R]) -> Callable[[], R]:
    """Start task in a thread of its own (with more than one thread allowed) and return what
    waits for its result and re-raises its error; with one thread, task itself (run on call).

    If the caller fails before it asks for the result, the task still runs to its end (a
    search is bounded by its simulation budget) and its result is dropped."""
    if model_threads() <= 1:
        return task
    pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="crane-model")
    future = pool.submit(task)
    pool.shutdown(wait=False)  # the thread ends with the task
    return future.result


# How long a waiting search gives the others to join a batch before it runs what is waiting:
# the grouping changes only the speed, never a number (every job is independent of its batch).
BATCH_WAIT_S = 0.02

_local = threading.local()


class _Ticket:
    def __init__(self, jobs: list[Any], since_s: float) -> None:
        self.jobs = jobs
        self.since_s = since_s
        self.done = False
        self.error: BaseException | None = None


class BatchPool:
    """Runs the jobs of several searches (threads, its clients) together in batches.

    A client's call of run_jobs (model/native_job.py) hands its jobs to the pool and waits. A
    waiting client runs the oldest waiting jobs, a set of lanes' worth, as one batch in its own
    thread, when a runner slot is free (one per model thread) and every other live client is
    waiting or in a batch, or when the oldest has waited max_wait_s. The compiled integrator
    runs CRANE_LANES jobs side by side, so searches that each run one simulation at a time share
    the lanes, and with two slots one batch runs while the next gathers."""

    def __init__(
        self,
        run: Callable[[list[Any]], None],
        threads: int,
        lanes: int,
        max_wait_s: float = BATCH_WAIT_S,
    ) -> None:
        self._run = run
        self._max_wait_s = max_wait_s
        self._slots = max(1, threads)
        self._lanes = lanes
        self._cond = threading.Condition()
        self._live = 0
        self._waiting: list[_Ticket] = []
        self._busy = 0  # batches running
        self._in_batches = 0  # tickets in running batches

    @property
    def live_clients(self) -> int:
        """Clients running now (each counted from its start to its end, failed or not)."""
        with self._cond:
            return self._live

    def map(self, task: Callable[[T], R], items: Sequence[T]) -> list[R]:
        """[task(x) for x in items], each in a client thread of this pool. Every client counts
        as live from the start, so no batch runs before the others could join it."""
        if not items:
            return []
        started = 0
        with self._cond:
            self._live += len(items)

        def client(x: T) -> R:
            nonlocal started
            with self._cond:
                started += 1
            _local.pool = self
            try:
                return task(x)
            finally:
                _local.pool = None
                with self._cond:
                    self._live -= 1
                    self._cond.notify_all()

        try:
            with ThreadPoolExecutor(len(items), thread_name_prefix="crane-search") as pool:
                return list(pool.map(client, items))
        finally:  # clients cancelled before they started (another one failed) are gone too
            with self._cond:
                self._live -= len(items) - started
                self._cond.notify_all()

    def submit(self, jobs: list[Any]) -> None:
        """Run jobs in a batch with the other clients' (blocks until they have run)."""
        ticket = _Ticket(jobs, time.perf_counter())
        with self._cond:
            self._waiting.append(ticket)
            while not ticket.done:
                if self._should_run():
                    self._run_waiting()
                else:
                    self._cond.wait(BATCH_WAIT_S)
        if ticket.error is not None:
            raise ticket.error

    def _should_run(self) -> bool:
        if self._busy >= self._slots or not self._waiting:
            return False
        everyone = len(self._waiting) + self._in_batches >= self._live
        return everyone or time.perf_counter() - self._waiting[0].since_s >= self._max_wait_s

    def _run_waiting(self) -> None:
        """With the lock held: run the oldest waiting tickets' jobs, a set of lanes' worth (at
        least one ticket, and more while they fit into the lanes its last round leaves idle;
        the rest is for the next free slot), the lock released meanwhile."""
        take, jobs = 0, 0
        while take < len(self._waiting) and (
            take == 0 or self._rounds(jobs + len(self._waiting[take].jobs)) <= self._rounds(jobs)
        ):
            jobs += len(self._waiting[take].jobs)
            take += 1
        batch, self._waiting = self._waiting[:take], self._waiting[take:]
        self._busy += 1
        self._in_batches += len(batch)
        error: BaseException | None = None
        self._cond.release()
        try:
            self._run([job for t in batch for job in t.jobs])
        except BaseException as exc:  # every client of the batch sees it
            error = exc
        finally:
            self._cond.acquire()
            for t in batch:
                t.done, t.error = True, error
            self._busy -= 1
            self._in_batches -= len(batch)
            self._cond.notify_all()

    def _rounds(self, jobs: int) -> int:
        """How many times the lanes fill for this many jobs (at least once)."""
        return max(1, math.ceil(jobs / self._lanes))


def current_pool() -> BatchPool | None:
    """The batch pool this thread is a client of, if any."""
    pool: BatchPool | None = getattr(_local, "pool", None)
    return pool


def side_by_side(
    main: Callable[[], T],
    beside: Callable[[], R],
    run: Callable[[list[Any]], None],
    lanes: int,
) -> tuple[T, R]:
    """(main(), beside()), computed at the same time: with more than one model thread, beside
    in a thread of its own; with one, both as the clients of a batch pool (run, lanes: the
    compiled integrator's), so that the lanes one leaves idle run the other's simulations (a
    search's first rounds run one or two). Inside a batch pool already (a search among
    others), one after the other: that pool shares the lanes. The results are the same
    either way; the first error (main's before beside's) is re-raised."""
    if current_pool() is not None:
        return main(), beside()
    if model_threads() > 1:
        wait = start_beside(beside)
        return main(), wait()
    # on one core a client's Python runs while the other waits anyway: no batch goes alone
    pool = BatchPool(run, 1, lanes, max_wait_s=math.inf)
    first, second = pool.map(lambda task: task(), [main, beside])
    return first, second  # type: ignore[return-value]
