"""The batch pool (model/parallel.py): searches in threads hand their jobs to one runner that
runs them together; every job runs exactly once, errors reach the clients, nobody waits forever.
With stand-in jobs: the grouping is the pool's, the numbers are the integrator's (tested in
test_batch_integration.py and test_capacity_threads.py)."""

from __future__ import annotations

import threading

import pytest

from model.parallel import BatchPool, current_pool, model_threads


class Recorder:
    def __init__(self) -> None:
        self.batches: list[list[list[int]]] = []
        self.lock = threading.Lock()

    def run(self, jobs: list[list[int]]) -> None:
        with self.lock:
            self.batches.append(jobs)
        for job in jobs:
            job.append(job[0] * 10)  # the "result" is written into the job, as the C does


def _search(pool_jobs: int) -> list[int]:
    """A client: several rounds of jobs, each waiting for its results before the next."""
    pool = current_pool()
    assert pool is not None and model_threads() == 1  # inside a pool: no nested threads
    out = []
    for k in range(pool_jobs):
        job = [100 * pool_jobs + k]
        pool.submit([job])
        out.append(job[1])
    return out


def test_every_job_runs_once_and_clients_share_batches() -> None:
    rec = Recorder()
    pool = BatchPool(rec.run, threads=2, lanes=4)
    results = pool.map(_search, [3, 5, 8, 8, 2, 1, 6, 4])
    for rounds, got in zip([3, 5, 8, 8, 2, 1, 6, 4], results, strict=True):
        assert got == [10 * (100 * rounds + k) for k in range(rounds)]
    ran = [job[0] for batch in rec.batches for job in batch]
    assert sorted(ran) == sorted(100 * r + k for r in [3, 5, 8, 8, 2, 1, 6, 4] for k in range(r))
    assert len(rec.batches) < len(ran)  # jobs of different clients ran together
    assert current_pool() is None  # the caller's thread is no client


def test_an_error_in_a_batch_reaches_its_clients_and_the_rest_go_on() -> None:
    def run(jobs: list[list[int]]) -> None:
        if any(job[0] == 13 for job in jobs):
            raise RuntimeError("the integrator refused job 13")
        for job in jobs:
            job.append(job[0])

    pool = BatchPool(run, threads=1, lanes=4)

    def client(first: int) -> int:
        job = [first]
        pool.submit([job])
        return job[1]

    with pytest.raises(RuntimeError, match="job 13"):
        pool.map(client, [13, 1, 2])
    assert pool.map(client, [4, 5]) == [4, 5]  # the pool is usable after a failed batch


def test_a_client_that_fails_does_not_hold_the_others() -> None:
    """A client that fails after a job leaves the pool: the others' batches still run (a batch
    waits for every live client, never for one that is gone) and no client stays counted."""
    rec = Recorder()
    pool = BatchPool(rec.run, threads=1, lanes=4)

    def client(n: int) -> int:
        if n == 0:
            _search(1)
            raise ValueError("failed after its first job")
        return sum(_search(n))

    with pytest.raises(ValueError, match="failed after"):
        pool.map(client, [0, 3, 4])
    assert pool.live_clients == 0
    assert pool.map(client, [2, 3]) == [10 * (200 + 201), 10 * (300 + 301 + 302)]
