"""Compute pool over HTTP: concurrency, event loop stays free, overload, timeout, worker death."""

from __future__ import annotations

import asyncio
import time

import httpx
import pytest

from api_tests.conftest import Server

COMPUTE = "/v1/_test/compute"


def _compute_many(server: Server, xs: list[float]) -> list[httpx.Response]:
    async def run() -> list[httpx.Response]:
        async with server.async_client() as client:
            return list(await asyncio.gather(*(client.post(COMPUTE, json={"x": x}) for x in xs)))

    return asyncio.run(run())


def _wait_until_ready(client: httpx.Client, limit_s: float = 60.0) -> None:
    """Until /readyz answers 200: a worker killed for its time limit is replaced by a fresh
    process, whose start (the model's imports: 3.3 s on a slow machine) can outlast a short
    request limit; a client that got a 504 waits for readiness before it sends more."""
    deadline = time.monotonic() + limit_s
    while client.get("/readyz").status_code != 200:
        assert time.monotonic() < deadline, "the pool did not become ready again"
        time.sleep(0.2)


def test_single_compute(client: httpx.Client) -> None:
    response = client.post(COMPUTE, json={"x": 0.5})
    assert response.status_code == 200
    body = response.json()
    assert body["x"] == 0.5
    assert body["y"] == pytest.approx(0.25, rel=1e-6)
    assert body["cached"] is False


@pytest.mark.slow
def test_concurrent_requests_all_answered_correctly(server: Server) -> None:
    xs = [0.4, 0.8, 1.2, 1.6]  # 2 workers + 2 queued = exactly the capacity
    responses = _compute_many(server, xs)
    assert [r.status_code for r in responses] == [200] * len(xs)
    for x, response in zip(xs, responses, strict=True):
        assert response.json()["x"] == x
        assert response.json()["y"] == pytest.approx(x * x, rel=1e-6)


@pytest.mark.slow
def test_event_loop_not_blocked_by_computation(server: Server) -> None:
    async def run() -> float:
        async with server.async_client() as client:
            slow = asyncio.create_task(client.post(COMPUTE, json={"x": 4.0}))  # ~1 s
            await asyncio.sleep(0.2)
            started = time.perf_counter()
            health = await client.get("/healthz")
            elapsed = time.perf_counter() - started
            assert health.status_code == 200
            assert (await slow).status_code == 200
            return elapsed

    assert asyncio.run(run()) < 0.5


def test_cache_hit_on_repeat(client: httpx.Client) -> None:
    first = client.post(COMPUTE, json={"x": 0.3, "use_cache": True})
    second = client.post(COMPUTE, json={"x": 0.3, "use_cache": True})
    assert first.status_code == second.status_code == 200
    assert second.json()["cached"] is True
    assert second.json()["y"] == first.json()["y"]


@pytest.mark.slow
def test_overload_gives_503_with_retry_after(small_server: Server) -> None:
    responses = _compute_many(small_server, [1.0] * 8)  # 1 worker, 1 queued, 6 refused
    codes = [r.status_code for r in responses]
    assert set(codes) <= {200, 503}, codes
    assert codes.count(200) >= 1
    assert codes.count(503) >= 4, codes
    for response in responses:
        if response.status_code == 503:
            assert int(response.headers["retry-after"]) >= 1
            body = response.json()
            assert body["error"] == "busy"
            assert "CRANE_MAX_QUEUE" in body["detail"]
    with small_server.client() as client:  # capacity is back once the burst is over
        assert client.post(COMPUTE, json={"x": 0.1}).status_code == 200


@pytest.mark.slow
def test_timeout_gives_504_and_service_recovers(server: Server) -> None:
    with server.client() as client:
        started = time.perf_counter()
        response = client.post("/v1/_test/hang", json={"timeout_s": 1.0})
        assert time.perf_counter() - started < 8
        assert response.status_code == 504
        body = response.json()
        assert body["error"] == "compute_timeout"
        assert body["limit_s"] == 1.0
        assert "raise the limit" in body["detail"]
        # the runaway worker was killed and replaced: full capacity again
        assert client.get("/readyz").json()["workers"] == 2
        assert client.post(COMPUTE, json={"x": 0.2}).status_code == 200


@pytest.mark.slow
def test_request_timeout_setting_quoted(small_server: Server) -> None:
    with small_server.client() as client:
        response = client.post(COMPUTE, json={"x": 10.0})  # ~3 s > CRANE_REQUEST_TIMEOUT_S=2
        assert response.status_code == 504
        body = response.json()
        assert body["limit_s"] == 2.0
        assert body["setting"] == "CRANE_REQUEST_TIMEOUT_S"
        assert "CRANE_REQUEST_TIMEOUT_S" in body["detail"]
        _wait_until_ready(client)
        assert client.post(COMPUTE, json={"x": 0.1}).status_code == 200


@pytest.mark.slow
def test_worker_death_gives_503_then_next_request_works(server: Server) -> None:
    with server.client() as client:
        response = client.post("/v1/_test/crash")
        assert response.status_code == 503
        body = response.json()
        assert body["error"] == "worker_died"
        assert "worker died, retry" in body["detail"]
        assert response.headers["retry-after"] == "1"
        after = client.post(COMPUTE, json={"x": 0.2})
        assert after.status_code == 200
        assert after.json()["y"] == pytest.approx(0.04, rel=1e-6)
        assert client.get("/readyz").json()["workers"] == 2


def test_job_runs_to_completion(client: httpx.Client) -> None:
    created = client.post("/v1/_test/job", json={"steps": 3, "x": 0.1})
    assert created.status_code == 202
    location = created.headers["location"]
    assert location == f"/v1/jobs/{created.json()['id']}"
    deadline = time.monotonic() + 15
    body = created.json()
    while body["status"] not in ("done", "failed") and time.monotonic() < deadline:
        time.sleep(0.1)
        polled = client.get(location)
        assert polled.status_code == 200
        body = polled.json()
    assert body["status"] == "done", body
    assert body["progress"] == {"done": 3, "total": 3}
    assert body["result"]["values"] == pytest.approx([0.01] * 3, rel=1e-6)


def test_job_failure_recorded_with_error_body(client: httpx.Client) -> None:
    created = client.post("/v1/_test/job", json={"steps": 2, "x": -1})
    assert created.status_code == 202
    deadline = time.monotonic() + 15
    body = created.json()
    while body["status"] not in ("done", "failed") and time.monotonic() < deadline:
        time.sleep(0.1)
        body = client.get(created.headers["location"]).json()
    assert body["status"] == "failed"
    assert body["error"]["error"] == "invalid_input"
    assert body["error"]["detail"][0]["field"] == "body.x"


def test_unknown_job_is_404_json(client: httpx.Client) -> None:
    response = client.get("/v1/jobs/0123456789abcdef0123456789abcdef")
    assert response.status_code == 404
    assert response.json()["error"] == "not_found"
