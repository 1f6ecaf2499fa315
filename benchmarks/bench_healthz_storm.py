"""/healthz while the service refuses a storm of max-load requests with 503 (issue 10).

Starts the service on loopback with one worker and a queue of one, then, side by side in one
run: /healthz latency on the idle service, and while 32 clients (in another process, so that
their own event loop does not delay the measurement) hammer /v1/max-load for a bounded time
(most get 503 + Retry-After). Prints p50 and p99 of both and the storm's status counts.
Loopback only; stops by itself.
Run: python -m benchmarks.bench_healthz_storm [--seconds S] [--clients N]
"""

from __future__ import annotations

import argparse
import asyncio
import itertools
import statistics
import tempfile
import time
from collections import Counter
from multiprocessing import Process, Queue
from pathlib import Path

import httpx

from benchmarks.live_service import free_port, serve

BODY = {
    "radius_m": 9.0,
    "boom_length_m": 14.0,
    "ground": {"compressibility_mn_per_m3": 50.0, "mat_area_m2": 1.0},
    "operation": {"type": "slewing", "angle_deg": 120.0, "speed_rad_per_s": 0.0675},
    "envelope": False,
}


def _health(base: str, n: int) -> list[float]:
    """/healthz latencies from this process (the storm runs in another one)."""
    times = []
    with httpx.Client(base_url=base, timeout=30) as client:
        for _ in range(n):
            start = time.perf_counter()
            r = client.get("/healthz")
            times.append(time.perf_counter() - start)
            assert r.status_code == 200
            time.sleep(0.01)
    return times


_SEQUENCE = itertools.count(1)  # shared by every client: no two ask the same thing


async def _client(client: httpx.AsyncClient, until: float, counts: Counter[int]) -> None:
    while time.monotonic() < until:
        k = next(_SEQUENCE)
        body = {**BODY, "radius_m": 9.0 + k * 1e-4}  # never cached, never shared in flight
        try:
            r = await client.post("/v1/max-load", json=body)
            counts[r.status_code] += 1
        except httpx.HTTPError:
            counts[0] += 1


async def _storm_async(base: str, seconds: float, clients: int) -> dict[int, int]:
    counts: Counter[int] = Counter()
    limits = httpx.Limits(max_connections=clients + 4)
    async with httpx.AsyncClient(base_url=base, timeout=30, limits=limits) as client:
        until = time.monotonic() + seconds
        await asyncio.gather(*(_client(client, until, counts) for _ in range(clients)))
    return dict(sorted(counts.items()))


def _storm(base: str, seconds: float, clients: int, out: Queue[dict[int, int]]) -> None:
    out.put(asyncio.run(_storm_async(base, seconds, clients)))


def _p(times: list[float], q: float) -> float:
    return sorted(times)[min(len(times) - 1, int(q * len(times)))] * 1e3


def _run(base: str, seconds: float, clients: int) -> None:
    idle = _health(base, 200)
    results: Queue[dict[int, int]] = Queue()
    storm = Process(target=_storm, args=(base, seconds, clients, results))
    storm.start()
    time.sleep(1.0)  # the storm is under way
    loaded = _health(base, 200)
    counts = results.get(timeout=seconds + 60)
    storm.join(timeout=30)
    print(f"/healthz idle: p50 {statistics.median(idle) * 1e3:.1f} ms, p99 {_p(idle, 0.99):.1f} ms")
    print(
        f"/healthz during the storm: p50 {statistics.median(loaded) * 1e3:.1f} ms, "
        f"p99 {_p(loaded, 0.99):.1f} ms (target p99 < 100 ms)"
    )
    print(f"storm of {clients} clients (another process) for {seconds:.0f} s: {counts}")


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--clients", type=int, default=32)
    args = parser.parse_args()
    port = free_port()
    with tempfile.TemporaryDirectory() as data:
        proc = serve(port, Path(data), CRANE_WORKERS="1", CRANE_MAX_QUEUE="1")
        try:
            _run(f"http://127.0.0.1:{port}", args.seconds, args.clients)
        finally:
            proc.terminate()
            proc.wait(timeout=30)


if __name__ == "__main__":
    main()
