"""Probes, request ids, OpenAPI document, JSON bodies for unknown paths."""

from __future__ import annotations

import httpx


def test_healthz(client: httpx.Client) -> None:
    response = client.get("/healthz")
    assert response.status_code == 200
    assert response.json() == {"status": "ok"}


def test_readyz_reports_workers_and_model(client: httpx.Client) -> None:
    response = client.get("/readyz")
    assert response.status_code == 200, response.text
    body = response.json()
    assert body["status"] == "ready"
    assert body["workers"] == 2
    assert isinstance(body["model"], dict) and "version" in body["model"]


def test_request_id_generated_and_echoed(client: httpx.Client) -> None:
    generated = client.get("/healthz").headers.get("x-request-id")
    assert generated and len(generated) >= 16
    echoed = client.get("/healthz", headers={"X-Request-ID": "abc-123"})
    assert echoed.headers["x-request-id"] == "abc-123"
    junk = client.get("/healthz", headers={"X-Request-ID": "bad id with spaces"})
    assert junk.headers["x-request-id"] != "bad id with spaces"


def test_openapi_documents_error_bodies(client: httpx.Client) -> None:
    response = client.get("/openapi.json")
    assert response.status_code == 200
    schema = response.json()
    operation = schema["paths"]["/v1/_test/compute"]["post"]
    assert {"422", "503", "504"} <= set(operation["responses"])
    ref = operation["responses"]["422"]["content"]["application/json"]["schema"]["$ref"]
    assert ref.endswith("/InvalidInputBody")
    assert "/v1/jobs/{job_id}" in schema["paths"]


def test_unknown_path_and_method_are_json(client: httpx.Client) -> None:
    missing = client.get("/no/such/path")
    assert missing.status_code == 404
    assert missing.json()["error"] == "not_found"
    wrong_method = client.delete("/healthz")
    assert wrong_method.status_code == 405
    assert wrong_method.json()["error"] == "method_not_allowed"


def test_unexpected_exception_is_json_500_with_request_id(client: httpx.Client) -> None:
    response = client.get("/v1/_test/boom")
    assert response.status_code == 500
    body = response.json()
    assert body["error"] == "internal_error"
    assert isinstance(body["request_id"], str) and body["request_id"]


def test_cors_preflight_and_simple_request(client: httpx.Client) -> None:
    preflight = client.options(
        "/v1/_test/compute",
        headers={
            "Origin": "http://tablet.example",
            "Access-Control-Request-Method": "POST",
            "Access-Control-Request-Headers": "content-type",
        },
    )
    assert preflight.status_code == 200
    assert preflight.headers["access-control-allow-origin"] == "http://tablet.example"
    other = client.get("/healthz", headers={"Origin": "http://evil.example"})
    assert "access-control-allow-origin" not in other.headers


def test_no_sympy_in_web_process_or_worker(client: httpx.Client) -> None:
    response = client.get("/v1/_test/sympy")
    assert response.status_code == 200
    assert response.json() == {"web": False, "worker": False}
