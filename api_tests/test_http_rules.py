"""HEAD answers like GET without a body; a body that is not JSON gets 415 with the error body."""

from __future__ import annotations

import json

import httpx

from api_tests.conftest import PAPER_SLEWING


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
