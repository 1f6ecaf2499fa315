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

import os
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from typing import TypeVar

T = TypeVar("T")
R = TypeVar("R")
DEFAULT_MAX_THREADS = 2


def model_threads() -> int:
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
