"""HEAD answers like GET without a body; a body that is not JSON gets 415 with the error body."""

from __future__ import annotations

import json
import time
from concurrent.futures import ThreadPoolExecutor

import httpx
import pytest

from api_tests.conftest import PAPER_SLEWING, Server


def test_head_on_get_routes_has_the_headers_and_no_body(client: httpx.Client) -> None:
    for path in ("/healthz", "/v1/cranes", "/v1/ground-classes", "/"):
        got = client.get(path)
        head = client.head(path)
        assert head.status_code == got.status_code == 200, path
        assert head.content == b"", path
        assert head.headers["content-type"] == got.headers["content-type"], path
        assert "x-request-id" in head.headers


def test_head_on_a_post_route_is_refused(client: httpx.Client) -> None:
    assert client.head("/v1/max-load").status_code == 405


def test_a_body_that_is_not_json_gets_415(client: httpx.Client) -> None:
    text = json.dumps(PAPER_SLEWING)
    for content_type in ("text/plain", "application/x-www-form-urlencoded", "application/xml"):
        r = client.post("/v1/max-load", content=text, headers={"content-type": content_type})
        assert r.status_code == 415, (content_type, r.text)
        body = r.json()
        assert body["error"] == "unsupported_media_type"
        assert "application/json" in body["detail"]
        assert body["request_id"] == r.headers["x-request-id"]
    missing = client.post("/v1/max-load", content=text, headers={"content-type": ""})
    assert missing.status_code == 415


def test_json_with_a_charset_is_accepted(client: httpx.Client) -> None:
    body = {**PAPER_SLEWING, "radius_m": 40.0}  # out of range: refused by the schema, not 415
    r = client.post(
        "/v1/max-load",
        content=json.dumps(body),
        headers={"content-type": "application/json; charset=utf-8"},
    )
    assert r.status_code == 422, r.text


@pytest.mark.slow
def test_a_busy_pool_refuses_computing_requests_before_reading_them(small_server: Server) -> None:
    """Worker and queue held by two hanging computations: a max-load gets the busy 503 before
    its body is parsed (even an invalid one), while /healthz answers; afterwards the same body
    is parsed again and refused with 422."""
    invalid = {**PAPER_SLEWING, "radius_m": 999.0}
    with ThreadPoolExecutor(2) as hold, small_server.client() as client:
        hanging = [hold.submit(client.post, "/v1/_test/hang") for _ in range(2)]
        deadline = time.monotonic() + 5
        refused = client.post("/v1/max-load", json=invalid)
        while refused.status_code != 503 and time.monotonic() < deadline:
            time.sleep(0.05)
            refused = client.post("/v1/max-load", json=invalid)
        assert refused.status_code == 503, refused.text
        assert refused.json()["error"] == "busy" and int(refused.headers["retry-after"]) >= 1
        assert client.get("/healthz").status_code == 200
        for h in hanging:
            h.result(timeout=30)
        assert client.post("/v1/max-load", json=invalid).status_code == 422
