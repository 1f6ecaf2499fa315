"""API key on /v1/* (auth_server) and off (server)."""

from __future__ import annotations

from collections.abc import Iterator

import httpx
import pytest

from api_tests.conftest import API_KEY_1, API_KEY_2, CORS_ORIGIN, Server

COMPUTE = "/v1/_test/compute"


@pytest.fixture
def auth_client(auth_server: Server) -> Iterator[httpx.Client]:
    with auth_server.client() as client:
        yield client


def test_missing_key_is_401_json(auth_client: httpx.Client) -> None:
    response = auth_client.post(COMPUTE, json={"x": 0.1})
    assert response.status_code == 401
    body = response.json()
    assert body["error"] == "unauthorized"
    assert "X-API-Key" in body["detail"]


@pytest.mark.parametrize(
    "key",
    [
        b"wrong-key-0123456789",
        (API_KEY_1 + "x").encode(),
        API_KEY_1[:-1].encode(),
        b"",
        b"\xe9t\xe9",
    ],
)
def test_wrong_key_is_401(auth_client: httpx.Client, key: bytes) -> None:
    response = auth_client.post(COMPUTE, json={"x": 0.1}, headers={b"X-API-Key": key})
    assert response.status_code == 401
    assert response.json()["error"] == "unauthorized"


@pytest.mark.parametrize("key", [API_KEY_1, API_KEY_2])
def test_each_configured_key_works(auth_client: httpx.Client, key: str) -> None:
    response = auth_client.post(COMPUTE, json={"x": 0.1}, headers={"X-API-Key": key})
    assert response.status_code == 200, response.text


def test_unknown_v1_path_needs_key_too(auth_client: httpx.Client) -> None:
    assert auth_client.get("/v1/nothing-here").status_code == 401
    assert auth_client.get("/v1/jobs/abc").status_code == 401
    with_key = auth_client.get("/v1/jobs/abc", headers={"X-API-Key": API_KEY_1})
    assert with_key.status_code == 404


@pytest.mark.parametrize(
    "path", ["/healthz", "/readyz", "/docs", "/openapi.json", "/static/swagger-ui/swagger-ui.css"]
)
def test_open_paths_need_no_key(auth_client: httpx.Client, path: str) -> None:
    assert auth_client.get(path).status_code == 200


def test_root_open(auth_client: httpx.Client) -> None:
    response = auth_client.get("/", follow_redirects=False)  # the tablet page
    assert response.status_code == 200
    assert response.headers["content-type"].startswith("text/html")


def test_openapi_documents_api_key(auth_client: httpx.Client) -> None:
    schemes = auth_client.get("/openapi.json").json()["components"]["securitySchemes"]
    assert any(s.get("type") == "apiKey" and s.get("name") == "X-API-Key" for s in schemes.values())


def test_cors_preflight_passes_without_key(auth_client: httpx.Client) -> None:
    preflight = auth_client.options(
        COMPUTE,
        headers={
            "Origin": CORS_ORIGIN,
            "Access-Control-Request-Method": "POST",
            "Access-Control-Request-Headers": "content-type,x-api-key",
        },
    )
    assert preflight.status_code == 200
    assert preflight.headers["access-control-allow-origin"] == CORS_ORIGIN


def test_401_carries_cors_header(auth_client: httpx.Client) -> None:
    response = auth_client.post(COMPUTE, json={"x": 0.1}, headers={"Origin": CORS_ORIGIN})
    assert response.status_code == 401
    assert response.headers["access-control-allow-origin"] == CORS_ORIGIN


def test_auth_off_when_no_keys(client: httpx.Client) -> None:
    assert client.post(COMPUTE, json={"x": 0.1}).status_code == 200
