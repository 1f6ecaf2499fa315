"""One structured JSON log line per request, with the inputs' sha256 and a result summary."""

from __future__ import annotations

import hashlib
import time
from typing import Any

import httpx

from api_tests.conftest import Server


def _find(server: Server, request_id: str) -> dict[str, Any]:
    deadline = time.monotonic() + 5
    while time.monotonic() < deadline:
        for record in server.log_records():
            if record.get("event") == "request" and record.get("request_id") == request_id:
                return record
        time.sleep(0.1)
    raise AssertionError(f"no log line for request {request_id}")


def test_request_line_has_hash_status_duration_summary(
    server: Server, client: httpx.Client
) -> None:
    raw = b'{"x": 0.25}'
    response = client.post(
        "/v1/_test/compute", content=raw, headers={"content-type": "application/json"}
    )
    assert response.status_code == 200
    record = _find(server, response.headers["x-request-id"])
    assert record["method"] == "POST"
    assert record["path"] == "/v1/_test/compute"
    assert record["status"] == 200
    assert record["duration_ms"] > 0
    assert record["inputs_sha256"] == hashlib.sha256(raw).hexdigest()
    assert record["summary"]["y"] == response.json()["y"]
    assert record["level"] == "INFO"


def test_error_requests_logged_with_status(server: Server, client: httpx.Client) -> None:
    response = client.post("/v1/_test/compute", json={"x": 99})
    assert response.status_code == 422
    record = _find(server, response.headers["x-request-id"])
    assert record["status"] == 422
    assert "summary" not in record


def test_all_log_lines_are_json(server: Server, client: httpx.Client) -> None:
    client.get("/healthz")
    lines = [ln for ln in server.log_path.read_text().splitlines() if ln.strip()]
    assert lines
    assert len(server.log_records()) == len(lines), "a non-JSON line was logged"
