"""POST /v1/load-chart: a small chart answered directly, a larger one as a job (+ CSV)."""

from __future__ import annotations

import csv
import io
from typing import Any

import httpx
import pytest

from api_tests.conftest import PAPER_SLEWING, poll_job, without
from api_tests.test_validation import assert_invalid_input

CHART = "/v1/load-chart"
BASE = without(PAPER_SLEWING, "radius_m", "boom_length_m")
CELL_KEYS = {
    "radius_m",
    "boom_length_m",
    "max_load_kg",
    "limit",
    "governing_support",
    "governing_support_position",
    "error",
}


def check_grid(chart: dict[str, Any], radii: list[float], booms: list[float]) -> None:
    assert chart["radii_m"] == radii and chart["boom_lengths_m"] == booms
    cells = chart["cells"]
    assert [(c["boom_length_m"], c["radius_m"]) for c in cells] == [
        (b, r) for b in booms for r in radii
    ]
    assert all(set(c) == CELL_KEYS for c in cells)
    assert chart["max_load_kg"] == [
        [c["max_load_kg"] for c in cells[row * len(radii) : (row + 1) * len(radii)]]
        for row in range(len(booms))
    ]
    for c in cells:
        if c["error"] is None:
            assert c["max_load_kg"] is not None and c["max_load_kg"] >= 0
            assert c["limit"] in ("lift-off", "capacity", "unstable")
        else:
            assert c["max_load_kg"] is None and c["limit"] is None
    assert chart["versions"]["crane_id"] == "ad16-class"


@pytest.mark.slow
def test_small_chart_answered_directly_with_unreachable_cell(client: httpx.Client) -> None:
    radii, booms = [6.0, 25.0], [8.5, 14.0]
    response = client.post(CHART, json={**BASE, "radii_m": radii, "boom_lengths_m": booms})
    assert response.status_code == 200, response.text
    chart = response.json()
    check_grid(chart, radii, booms)
    unreachable = chart["cells"][1]  # 25 m with the shortest boom
    assert unreachable["error"] and "not reachable" in unreachable["error"]
    reachable = chart["cells"][0]
    assert reachable["max_load_kg"] > 0 and reachable["governing_support"] in (
        "S0",
        "S1",
        "S2",
        "S3",
    )


@pytest.mark.slow
def test_larger_chart_is_a_job_with_progress_and_csv(client: httpx.Client) -> None:
    radii, booms = [5.0, 7.0, 9.0], [10.0, 14.0]
    response = client.post(CHART, json={**BASE, "radii_m": radii, "boom_lengths_m": booms})
    assert response.status_code == 202, response.text
    location = response.headers["location"]
    started = response.json()
    assert location == f"/v1/jobs/{started['id']}"
    assert started["kind"] == "load-chart" and started["progress"]["total"] == 6
    early = client.get(location + "/result.csv")  # six fresh searches take seconds
    assert early.status_code == 409 and early.json()["error"] == "conflict"
    view = poll_job(client, location)
    assert view["status"] == "done", view
    assert view["progress"] == {"done": 6, "total": 6}
    chart = view["result"]
    check_grid(chart, radii, booms)
    for row in chart["max_load_kg"]:  # farther out, less load
        assert all(x is not None for x in row) and row == sorted(row, reverse=True)
    # a cell is the same answer /v1/max-load gives for that radius and boom
    paper_cell = chart["cells"][5]
    assert (paper_cell["radius_m"], paper_cell["boom_length_m"]) == (9.0, 14.0)
    single = client.post("/v1/max-load", json=PAPER_SLEWING).json()
    assert paper_cell["max_load_kg"] == single["max_load_kg"]
    assert paper_cell["governing_support"] == single["governing_support"]

    as_csv = client.get(location + "/result.csv")
    assert as_csv.status_code == 200, as_csv.text
    assert as_csv.headers["content-type"].startswith("text/csv")
    rows = list(csv.DictReader(io.StringIO(as_csv.text)))
    assert len(rows) == 6
    assert [(float(r["boom_length_m"]), float(r["radius_m"])) for r in rows] == [
        (b, r) for b in booms for r in radii
    ]
    assert [r["governing_support"] for r in rows] == [
        c["governing_support_position"] for c in chart["cells"]
    ]


def test_csv_of_unknown_or_other_jobs_is_404(client: httpx.Client) -> None:
    assert client.get("/v1/jobs/nope/result.csv").status_code == 404
    job = client.post("/v1/_test/job", json={"x": 0.01, "steps": 1})
    assert job.status_code == 202
    response = client.get(job.headers["location"] + "/result.csv")
    assert response.status_code == 404
    assert response.json()["error"] == "not_found"


@pytest.mark.parametrize(
    ("changes", "field"),
    [
        ({"radii_m": []}, "body.radii_m"),
        ({"radii_m": [float(r) for r in range(3, 16)]}, "body.radii_m"),
        ({"radii_m": [5.0, 5.0]}, "body.radii_m"),
        ({"radii_m": [1.0]}, "body.radii_m[0]"),
        ({"boom_lengths_m": [10.0] * 2}, "body.boom_lengths_m"),
        ({"boom_lengths_m": [10.0, 99.0]}, "body.boom_lengths_m[1]"),
        ({"boom_lengths_m": [float(b) for b in range(9, 18)]}, "body.boom_lengths_m"),
        ({"radius_m": 9.0}, "body.radius_m"),
    ],
)
def test_bad_chart_inputs(client: httpx.Client, changes: dict[str, Any], field: str) -> None:
    body = {**BASE, "radii_m": [6.0], "boom_lengths_m": [10.0], **changes}
    items = assert_invalid_input(client.post(CHART, json=body))
    assert field in [item["field"] for item in items], items


@pytest.mark.parametrize("distance_m", [-2.2250738585e-313, 5e-324])
def test_a_subnormal_hoisting_distance_is_no_500(client: httpx.Client, distance_m: float) -> None:
    """schemathesis: the slowest allowed speed over a subnormal travel overflowed (a 500)."""
    op = {"type": "hoisting", "distance_m": distance_m, "start_s": 0.5}
    body = {**BASE, "radii_m": [9.0], "boom_lengths_m": [14.0], "operation": op}
    response = client.post(CHART, json=body)
    assert response.status_code in (200, 422), response.text
