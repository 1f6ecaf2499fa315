"""Advice records over HTTP: every max-load, load-chart and simulate answer kept with its exact
inputs, answer, versions, time and API key id (never the key); read back, listed with paging and
filters; append-only (no route mutates; the database refuses UPDATE; reads change nothing)."""

from __future__ import annotations

import hashlib
import sqlite3
import time
from collections.abc import Iterator
from datetime import UTC, datetime, timedelta
from pathlib import Path
from typing import Any

import httpx
import pytest

from api_tests.conftest import API_KEY_1, PAPER_SLEWING, Server, _serve

FAST = {**PAPER_SLEWING, "envelope": False}
CHART = {
    "radii_m": [9.0, 10.0],
    "boom_lengths_m": [14.0],
    "ground": {"compressibility_mn_per_m3": 50.0},
    "operation": {"type": "slewing", "angle_deg": 120.0, "speed_rad_per_s": 0.0675},
}
SIMULATE = {**PAPER_SLEWING, "load_kg": 2000.0, "duration_s": 1.0, "sample_interval_s": 0.1}


@pytest.fixture(scope="module")
def data_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("advice-data")


@pytest.fixture(scope="module")
def keyed(log_dir: Path, data_dir: Path) -> Iterator[Server]:
    """API keys on, a known SQLite file."""
    yield from _serve(
        {"CRANE_WORKERS": "2", "CRANE_API_KEYS": API_KEY_1, "CRANE_DATA_DIR": str(data_dir)},
        log_dir,
        "advice",
    )


@pytest.fixture
def api(keyed: Server) -> Iterator[httpx.Client]:
    with keyed.client(headers={"X-API-Key": API_KEY_1}) as c:
        yield c


def key_id(key: str) -> str:
    return "key-" + hashlib.sha256(key.encode()).hexdigest()[:16]


def check_record(api: httpx.Client, answer: dict[str, Any], kind: str) -> dict[str, Any]:
    response = api.get(f"/v1/advice/{answer['advice_id']}")
    assert response.status_code == 200, response.text
    record = response.json()
    assert record["advice_id"] == answer["advice_id"] and record["kind"] == kind
    assert record["answer"] == answer  # exactly what was given, advice_id included
    assert record["inputs"] == answer["inputs"]
    assert record["versions"] == answer["versions"]
    assert record["crane_id"] == answer["versions"]["crane_id"]
    assert set(record["versions"]) >= {"crane_id", "parameter_set_version",
                                       "model_inputs_sha256", "code_version"}  # fmt: skip
    given = datetime.fromisoformat(record["created_at"])
    assert given.utcoffset() == timedelta(0)
    assert abs((datetime.now(UTC) - given).total_seconds()) < 120
    assert record["api_key_id"] == key_id(API_KEY_1)
    return dict(record)


def test_max_load_answer_is_kept_exactly(api: httpx.Client) -> None:
    response = api.post("/v1/max-load", json=FAST)
    assert response.status_code == 200, response.text
    answer = response.json()
    assert len(answer["advice_id"]) == 32
    check_record(api, answer, "max-load")
    again = api.post("/v1/max-load", json=FAST).json()  # cached: still its own record
    assert again["cached"] is True and again["advice_id"] != answer["advice_id"]
    assert api.get(f"/v1/advice/{answer['advice_id']}?format=csv").status_code == 406


def test_chart_and_simulation_answers_are_kept(api: httpx.Client) -> None:
    chart = api.post("/v1/load-chart", json=CHART)
    assert chart.status_code == 200, chart.text
    check_record(api, chart.json(), "load-chart")
    csv = api.get(f"/v1/advice/{chart.json()['advice_id']}?format=csv")
    assert csv.status_code == 200 and csv.text.startswith("boom_length_m,radius_m")
    assert len(csv.text.strip().splitlines()) == 3
    sim = api.post("/v1/simulate", json=SIMULATE)
    assert sim.status_code == 200, sim.text
    check_record(api, sim.json(), "simulate")
    text = api.post("/v1/simulate?format=csv", json=SIMULATE)
    assert text.status_code == 200
    kept = api.get(f"/v1/advice/{text.headers['X-Advice-ID']}?format=csv")
    assert kept.status_code == 200 and kept.text == text.text


def test_no_route_changes_a_record(api: httpx.Client, keyed: Server) -> None:
    advice_id = api.post("/v1/max-load", json=FAST).json()["advice_id"]
    for method in ("PUT", "PATCH", "DELETE", "POST"):
        assert api.request(method, f"/v1/advice/{advice_id}").status_code == 405
    assert api.delete("/v1/advice").status_code == 405
    paths = api.get("/openapi.json").json()["paths"]
    for path, operations in paths.items():
        if path.startswith("/v1/advice"):
            assert set(operations) <= {"get", "head"}, (path, operations)
    assert api.get("/v1/advice/0123456789abcdef0123456789abcdef").status_code == 404


def test_list_pages_and_filters(api: httpx.Client) -> None:
    before = datetime.now(UTC)
    time.sleep(0.01)
    ids = [api.post("/v1/max-load", json=FAST).json()["advice_id"] for _ in range(5)]
    seen: list[str] = []
    cursor = None
    for _ in range(10):
        params: dict[str, Any] = {"limit": 2, "since": before.isoformat(), "kind": "max-load"}
        if cursor:
            params["cursor"] = cursor
        page = api.get("/v1/advice", params=params)
        assert page.status_code == 200, page.text
        body = page.json()
        assert len(body["items"]) <= 2
        seen += [item["advice_id"] for item in body["items"]]
        cursor = body["next_cursor"]
        if cursor is None:
            break
    assert seen == ids[::-1]  # newest first, each once
    assert api.get("/v1/advice", params={"crane_id": "no-such-crane"}).json()["items"] == []
    crane = api.get("/v1/advice", params={"crane_id": "ad16-class", "limit": 500}).json()
    assert set(ids) <= {item["advice_id"] for item in crane["items"]}
    early = api.get("/v1/advice", params={"until": before.isoformat(), "limit": 500}).json()
    assert not set(ids) & {item["advice_id"] for item in early["items"]}
    assert api.get("/v1/advice", params={"limit": 0}).status_code == 422
    assert api.get("/v1/advice", params={"cursor": "x"}).status_code == 422


def test_database_keeps_the_key_id_never_the_key_and_refuses_updates(
    api: httpx.Client, data_dir: Path
) -> None:
    advice_id = api.post("/v1/max-load", json=FAST).json()["advice_id"]
    path = data_dir / "crane.sqlite3"
    select = "SELECT * FROM advice WHERE advice_id = ?"
    with sqlite3.connect(path) as db:
        row = db.execute(select, (advice_id,)).fetchone()
        for _ in range(3):
            assert api.get(f"/v1/advice/{advice_id}").status_code == 200
        api.get("/v1/advice")
        assert db.execute(select, (advice_id,)).fetchone() == row
        with pytest.raises(sqlite3.DatabaseError, match="append-only"):
            db.execute("UPDATE advice SET answer = '{}' WHERE advice_id = ?", (advice_id,))
        key_ids = {r[0] for r in db.execute("SELECT DISTINCT api_key_id FROM advice")}
    assert key_ids == {key_id(API_KEY_1)}
    for file in data_dir.glob("crane.sqlite3*"):  # the database and its write-ahead log
        assert API_KEY_1.encode() not in file.read_bytes()


@pytest.mark.parametrize("value", ["0.5", "1797200000"])
def test_list_times_are_iso_8601_only(client: httpx.Client, value: str) -> None:
    """The OpenAPI says date-time; a number is not read as a Unix time (schemathesis)."""
    response = client.get("/v1/advice", params={"until": value})
    assert response.status_code == 422, response.text
    assert response.json()["detail"][0]["field"] == "query.until"
