"""Fixtures that run the REAL service in a subprocess: ``uvicorn api_tests.harness:build_app``
(``create_app()`` plus the test-only routes of ``api_tests/harness.py``).

Each server gets its own CRANE_* environment, listens on a free loopback port, is waited for on
``/healthz`` (bounded) and is always stopped at the end of the session: SIGTERM, then SIGKILL of
its whole process group (the compute workers included) if it does not exit in time.
"""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import suppress
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import httpx
import pytest

from api_tests.postgres_server import NOT_AVAILABLE, postgres_server

ROOT = Path(__file__).resolve().parents[1]
HTTP_TIMEOUT = httpx.Timeout(20.0, connect=5.0)
STARTUP_TIMEOUT_S = 30.0
STOP_TIMEOUT_S = 10.0

API_KEY_1 = "test-key-0123456789abcdef"
API_KEY_2 = "second-key-fedcba9876543210"
CORS_ORIGIN = "http://tablet.example"
JOB_DEADLINE_S = 90.0

PAPER_SLEWING: dict[str, Any] = {
    "radius_m": 9.0,
    "boom_length_m": 14.0,
    "ground": {"compressibility_mn_per_m3": 50.0, "mat_area_m2": 1.0},
    "operation": {"type": "slewing", "angle_deg": 120.0, "speed_rad_per_s": 0.0675},
}
"""The paper's slewing case (section 3): radius 9 m, boom 14 m, c_p = 50 MN/m3, 120 deg; on
1 m2 mats, so that the outriggers' lift-off governs (bare pads on c_p 50 ground cannot bear
the crane's own weight: ground bearing would answer 0)."""


def without(body: dict[str, Any], *keys: str) -> dict[str, Any]:
    return {k: v for k, v in body.items() if k not in keys}


def finished_job(client: httpx.Client, path: str, body: dict[str, Any]) -> Any:
    """POST a job (202 asserted) and its last view once it has ended (poll_job)."""
    started = client.post(path, json=body)
    assert started.status_code == 202, started.text
    return poll_job(client, started.headers["location"])


def assert_same_cells(view: dict[str, Any], reference: dict[str, Any]) -> None:
    """Two chart jobs done with the same cells, every one computed."""
    assert view["status"] == "done", view
    assert reference["status"] == "done", reference
    assert job_cells(view) == job_cells(reference)
    assert all(c[2] is not None for c in job_cells(view))


def job_cells(view: dict[str, Any]) -> list[tuple[Any, ...]]:
    """A finished chart job's cells as (radius, boom length, max load, limit, error) rows."""
    keys = ("radius_m", "boom_length_m", "max_load_kg", "limit", "error")
    return [tuple(c[k] for k in keys) for c in view["result"]["cells"]]


FINISHED = ("done", "done_with_errors", "failed", "cancelled", "interrupted")


def poll_job(client: httpx.Client, location: str, deadline_s: float = JOB_DEADLINE_S) -> Any:
    """GET ``location`` until the job has ended (bounded); the last job view."""
    deadline = time.monotonic() + deadline_s
    while True:
        response = client.get(location)
        assert response.status_code == 200, response.text
        view = response.json()
        if view["status"] in FINISHED:
            return view
        assert time.monotonic() < deadline, f"job not finished after {deadline_s} s: {view}"
        time.sleep(0.25)


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line("markers", "slow: takes seconds (still part of the default run)")


@dataclass
class Server:
    base_url: str
    log_path: Path
    process: subprocess.Popen[bytes]

    def client(self, **kwargs: Any) -> httpx.Client:
        return httpx.Client(base_url=self.base_url, timeout=HTTP_TIMEOUT, **kwargs)

    def async_client(self, **kwargs: Any) -> httpx.AsyncClient:
        return httpx.AsyncClient(base_url=self.base_url, timeout=HTTP_TIMEOUT, **kwargs)

    def log_records(self) -> list[dict[str, Any]]:
        records = []
        for line in self.log_path.read_text(encoding="utf-8", errors="replace").splitlines():
            with suppress(ValueError):
                record = json.loads(line)
                if isinstance(record, dict):
                    records.append(record)
        return records


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


def server_env(overrides: dict[str, str]) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith("CRANE_")}
    env.update({"PYTHONUNBUFFERED": "1", "PYTHONPATH": str(ROOT)})
    env.update(overrides)
    return env


def launch(overrides: dict[str, str], log_path: Path, port: int) -> subprocess.Popen[bytes]:
    command = [
        sys.executable,
        "-m",
        "uvicorn",
        "api_tests.harness:build_app",
        "--factory",
        "--host",
        "127.0.0.1",
        "--port",
        str(port),
        "--timeout-graceful-shutdown",
        "5",
    ]
    with log_path.open("wb") as log:
        return subprocess.Popen(
            command,
            cwd=ROOT,
            env=server_env(overrides),
            stdin=subprocess.DEVNULL,
            stdout=log,
            stderr=subprocess.STDOUT,
            start_new_session=True,  # own process group: the workers can be reaped with it
        )


def stop(process: subprocess.Popen[bytes]) -> None:
    if process.poll() is None:
        process.send_signal(signal.SIGTERM)
        try:
            process.wait(timeout=STOP_TIMEOUT_S)
        except subprocess.TimeoutExpired:
            with suppress(ProcessLookupError):
                os.killpg(process.pid, signal.SIGKILL)
            process.wait(timeout=STOP_TIMEOUT_S)
    with suppress(ProcessLookupError, PermissionError):
        os.killpg(process.pid, signal.SIGKILL)  # any worker left behind in the group


def wait_healthy(process: subprocess.Popen[bytes], base_url: str) -> bool:
    deadline = time.monotonic() + STARTUP_TIMEOUT_S
    with httpx.Client(base_url=base_url, timeout=httpx.Timeout(2.0)) as client:
        while time.monotonic() < deadline and process.poll() is None:
            with suppress(httpx.HTTPError):
                if client.get("/healthz").status_code == 200:
                    return True
            time.sleep(0.1)
    return False


def start_server(overrides: dict[str, str], log_dir: Path, name: str) -> Server:
    """A server; without CRANE_DATA_DIR or CRANE_DATABASE_URL, its own SQLite database."""
    if "CRANE_DATA_DIR" not in overrides and "CRANE_DATABASE_URL" not in overrides:
        overrides = {**overrides, "CRANE_DATA_DIR": str(log_dir / f"{name}-data")}
    for attempt in range(3):  # a free port can be taken between probe and bind: retry
        port = free_port()
        log_path = log_dir / f"{name}-{attempt}.log"
        process = launch(overrides, log_path, port)
        base_url = f"http://127.0.0.1:{port}"
        if wait_healthy(process, base_url):
            return Server(base_url, log_path, process)
        stop(process)
        text = log_path.read_text(errors="replace")
        if "address already in use" not in text.lower():
            raise RuntimeError(f"server {name} did not start:\n{text[-4000:]}")
    raise RuntimeError(f"server {name}: no free port after 3 attempts")


@pytest.fixture(scope="session")
def log_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("server-logs")


@pytest.fixture(scope="session")
def postgres_url() -> Iterator[str]:
    """The admin URL of a real PostgreSQL server (api_tests/postgres_server.py); skips without."""
    with postgres_server() as url:
        if url is None:
            pytest.skip(NOT_AVAILABLE)
        yield url


def _serve(overrides: dict[str, str], log_dir: Path, name: str) -> Iterator[Server]:
    server = start_server(overrides, log_dir, name)
    try:
        yield server
    finally:
        stop(server.process)


@pytest.fixture(scope="session")
def server(log_dir: Path) -> Iterator[Server]:
    """Two workers, queue of two, no API key, CORS for one origin. A 120 s request limit: the
    page's default ground (a class alone: 340 uncertainty cases) takes 5-25 s a query on a
    quiet 2-core machine, up to 50 s where the drives' worse ends need the box twice, and a
    chart job's cells share the two cores (30 s timed out in CI, session 12)."""
    yield from _serve(
        {
            "CRANE_WORKERS": "2",
            "CRANE_MAX_QUEUE": "2",
            "CRANE_REQUEST_TIMEOUT_S": "120",
            "CRANE_CORS_ORIGINS": CORS_ORIGIN,
            "CRANE_MAX_BODY_BYTES": "65536",
        },
        log_dir,
        "main",
    )


@pytest.fixture(scope="session")
def small_server(log_dir: Path) -> Iterator[Server]:
    """One worker, queue of one, short request timeout: for overload and timeout tests."""
    yield from _serve(
        {
            "CRANE_WORKERS": "1",
            "CRANE_MAX_QUEUE": "1",
            "CRANE_REQUEST_TIMEOUT_S": "2",
        },
        log_dir,
        "small",
    )


@pytest.fixture(scope="session")
def auth_server(log_dir: Path) -> Iterator[Server]:
    """API keys on (two keys), CORS for one origin."""
    yield from _serve(
        {
            "CRANE_WORKERS": "1",
            "CRANE_API_KEYS": f"{API_KEY_1},{API_KEY_2}",
            "CRANE_CORS_ORIGINS": CORS_ORIGIN,
        },
        log_dir,
        "auth",
    )


@pytest.fixture
def client(server: Server) -> Iterator[httpx.Client]:
    with server.client() as c:
        yield c
