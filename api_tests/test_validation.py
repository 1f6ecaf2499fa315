"""422 bodies: shape, field path, offending value, message, allowed range."""

from __future__ import annotations

from typing import Any

import httpx
import pytest

COMPUTE = "/v1/_test/compute"
JSON = {"content-type": "application/json"}


def assert_invalid_input(response: httpx.Response) -> list[dict[str, Any]]:
    assert response.status_code == 422, response.text
    body = response.json()
    assert body["error"] == "invalid_input"
    assert isinstance(body["request_id"], str)
    assert isinstance(body["detail"], list) and body["detail"]
    for item in body["detail"]:
        assert set(item) == {"field", "value", "message", "allowed"}
        assert item["field"].startswith("body")
        assert isinstance(item["message"], str) and item["message"]
    return list(body["detail"])


@pytest.mark.parametrize(
    "raw",
    [
        b'{"x": NaN}',
        b'{"x": Infinity}',
        b'{"x": -Infinity}',
        b'{"x": 1e400}',
        b'{"x": 10.5}',
        b'{"x": "1.5"}',
        b'{"x": true}',
        b'{"x": null}',
        b'{"x": [1]}',
        b'{"x": {"v": 1}}',
        b'{"x": 1, "unknown": 2}',
        b"{}",
        b'{"x": ',
        b"not json at all",
        b"[1, 2]",
        b'"a string"',
        b"42",
        b"null",
        b"\xff\xfe\x00garbage",
        b"",
    ],
    ids=lambda raw: raw.decode("latin-1")[:20] or "<empty>",
)
def test_bad_bodies_are_422(client: httpx.Client, raw: bytes) -> None:
    assert_invalid_input(client.post(COMPUTE, content=raw, headers=JSON))


def test_non_json_content_type_is_415(client: httpx.Client) -> None:
    """Issue 10: a wrong content type is 415 (it was a 422 before anything was parsed)."""
    response = client.post(COMPUTE, content=b'{"x": 1}', headers={"content-type": "text/plain"})
    assert response.status_code == 415, response.text
    assert response.json()["error"] == "unsupported_media_type"


def test_out_of_range_names_field_value_and_range(client: httpx.Client) -> None:
    [item] = assert_invalid_input(client.post(COMPUTE, json={"x": 11}))
    assert item["field"] == "body.x"
    assert item["value"] == 11
    assert "less than or equal to 10" in item["message"]
    assert item["allowed"] == "a finite number, -10 <= value <= 10"


def test_nan_reported_as_string_with_range(client: httpx.Client) -> None:
    [item] = assert_invalid_input(client.post(COMPUTE, content=b'{"x": NaN}', headers=JSON))
    assert item["field"] == "body.x"
    assert item["value"] == "NaN"
    assert "finite" in item["message"]
    assert "-10 <= value <= 10" in item["allowed"]


def test_unknown_field_lists_known_fields(client: httpx.Client) -> None:
    [item] = assert_invalid_input(client.post(COMPUTE, json={"x": 1, "radius": 3}))
    assert item["field"] == "body.radius"
    assert item["allowed"] == "known fields: x, use_cache"


def test_malformed_json_points_at_body(client: httpx.Client) -> None:
    [item] = assert_invalid_input(client.post(COMPUTE, content=b'{"x": ', headers=JSON))
    assert item["field"] == "body"
    assert "Invalid JSON" in item["message"]


def test_domain_error_raised_in_worker_is_422(client: httpx.Client) -> None:
    [item] = assert_invalid_input(client.post(COMPUTE, json={"x": -1}))
    assert item == {
        "field": "body.x",
        "value": -1.0,
        "message": "the test model is defined for x >= 0",
        "allowed": "0 <= value",
    }


def test_integer_bounds_described(client: httpx.Client) -> None:
    [item] = assert_invalid_input(client.post("/v1/_test/job", json={"steps": 0}))
    assert item["field"] == "body.steps"
    assert item["allowed"] == "an integer, 1 <= value <= 20"


def test_oversized_body_is_json_413(client: httpx.Client) -> None:
    big = b'{"x": 1, "pad": "' + b"a" * 70_000 + b'"}'
    response = client.post(COMPUTE, content=big, headers=JSON)
    assert response.status_code == 413
    assert response.json()["error"] == "payload_too_large"


def test_oversized_chunked_body_is_json_413(client: httpx.Client) -> None:
    def chunks() -> Any:
        yield b'{"x": 1, "pad": "'
        for _ in range(20):
            yield b"a" * 4096
        yield b'"}'

    response = client.post(COMPUTE, content=chunks(), headers=JSON)
    assert response.status_code == 413
    assert response.json()["error"] == "payload_too_large"
