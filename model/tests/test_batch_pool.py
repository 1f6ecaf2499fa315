"""The batch pool (model/parallel.py): searches in threads hand their jobs to one runner that
runs them together; every job runs exactly once, errors reach the clients, nobody waits forever.
With stand-in jobs: the grouping is the pool's, the numbers are the integrator's (tested in
test_batch_integration.py and test_capacity_threads.py)."""

from __future__ import annotations

import threading

import pytest

from model.parallel import BatchPool, current_pool, model_threads, side_by_side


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


def test_a_ticket_joins_a_batch_where_it_fills_the_last_rounds_idle_lanes() -> None:
    """9 jobs fill four lanes three times with three idle in the last round: a ticket of 2
    joins them (still three rounds), one of 4 more would not (a fourth round)."""
    rec = Recorder()
    pool = BatchPool(rec.run, threads=1, lanes=4, max_wait_s=float("inf"))

    def client(n: int) -> int:
        jobs = [[100 * n + k] for k in range(n)]
        pool.submit(jobs)
        return sum(job[1] for job in jobs)

    pool.map(client, [9, 2])
    assert sorted(len(b) for b in rec.batches) == [11]
    rec.batches.clear()
    pool.map(client, [9, 4])
    assert sorted(len(b) for b in rec.batches) == [4, 9]


def test_side_by_side_on_one_thread_shares_the_lanes(monkeypatch: pytest.MonkeyPatch) -> None:
    """With one model thread, two searches run as clients of one pool: their rounds go in the
    same batches, and the results are those of running them one after the other."""
    monkeypatch.setenv("CRANE_MODEL_THREADS", "1")
    rec = Recorder()

    def search(rounds: int) -> list[int]:
        return _search(rounds)

    first, second = side_by_side(lambda: search(3), lambda: search(2), rec.run, lanes=4)
    assert first == [10 * (300 + k) for k in range(3)]
    assert second == [10 * (200 + k) for k in range(2)]
    assert [sorted(job[0] for job in b) for b in rec.batches] == [[200, 300], [201, 301], [302]]
    assert current_pool() is None


def test_side_by_side_with_two_threads_runs_beside_in_a_thread_of_its_own(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.setenv("CRANE_MODEL_THREADS", "2")
    seen: list[str] = []

    def name() -> str:
        seen.append(threading.current_thread().name)
        return seen[-1]

    main, beside = side_by_side(name, name, Recorder().run, lanes=4)
    assert main == threading.current_thread().name and beside != main
