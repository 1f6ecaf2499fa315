"""POST /v1/simulate (JSON, CSV) and /v1/simulate/plot (PNG, SVG) over HTTP."""

from __future__ import annotations

import csv
import io
from typing import Any

import httpx
import pytest

from api_tests.conftest import PAPER_SLEWING, Server
from api_tests.test_validation import assert_invalid_input

SIMULATE = "/v1/simulate"
PLOT = "/v1/simulate/plot"
COORDINATES = [f"xi_{i}" for i in range(18)]
SUPPORTS = ["S0", "S1", "S2", "S3"]


@pytest.fixture(scope="module")
def answer(server: Server) -> dict[str, Any]:
    """The paper case's max-load answer with the nominal parameters (``envelope`` off, as
    /v1/simulate uses them): the simulations below are checked against it."""
    with server.client() as client:
        response = client.post("/v1/max-load", json={**PAPER_SLEWING, "envelope": False})
    assert response.status_code == 200, response.text
    return dict(response.json())


def assert_invalid_query(response: httpx.Response) -> list[dict[str, Any]]:
    assert response.status_code == 422, response.text
    assert response.json()["error"] == "invalid_input"
    return list(response.json()["detail"])


def simulate(client: httpx.Client, load_kg: float, **changes: Any) -> httpx.Response:
    return client.post(SIMULATE, json={**PAPER_SLEWING, "load_kg": load_kg, **changes})


def test_time_histories_keyed_by_the_papers_names(client: httpx.Client) -> None:
    response = simulate(client, 2000.0, sample_interval_s=0.1)
    assert response.status_code == 200, response.text
    body = response.json()
    n = body["n_samples"]
    assert n == len(body["time_s"]) >= 2
    assert body["time_s"][0] == 0.0 and body["time_s"] == sorted(body["time_s"])
    assert list(body["coordinates"]) == COORDINATES
    for series in body["coordinates"].values():
        assert series["unit"] in ("m", "rad") and series["description"]
        assert len(series["values"]) == n
    assert list(body["support_forces"]) == SUPPORTS
    positions = [s["position"] for s in body["support_forces"].values()]
    assert positions == ["front-left", "rear-left", "rear-right", "front-right"]
    assert all(len(s["values"]) == n and s["unit"] == "N" for s in body["support_forces"].values())
    for term in ("kinetic", "potential_gravity", "potential_elastic", "dissipated", "drive_work"):
        assert len(body["energy"][term]["values"]) == n and body["energy"][term]["unit"] == "J"
    assert len(body["rope_force_n"]["values"]) == n
    # the slewing angle xi_11 goes from 0 towards 120 deg
    slew = body["coordinates"]["xi_11"]["values"]
    assert slew[0] == pytest.approx(0.0, abs=1e-6) and slew[-1] > 1.5
    assert body["static"]["radius_m"] == pytest.approx(9.0, abs=1e-3)
    assert body["versions"]["crane_id"] == "ad16-class"


def test_at_the_max_load_no_support_lifts_off(client: httpx.Client, answer: dict[str, Any]) -> None:
    response = simulate(client, answer["max_load_kg"])
    assert response.status_code == 200, response.text
    outcome = response.json()["outcome"]
    assert outcome["lifted_off"] is False and outcome["ended"] == "end"
    assert outcome["liftoff_support"] is None and outcome["liftoff_time_s"] is None
    assert all(f >= 0 for f in outcome["min_support_force_n"])
    assert outcome["min_support_force_n"] == pytest.approx(answer["min_support_force_n"], rel=1e-6)


def test_above_the_bracket_the_governing_support_lifts_off(
    client: httpx.Client, answer: dict[str, Any]
) -> None:
    """The upper end lifts the governing support during the motion or, by the hold bound,
    while the load is held afterwards (docs/model.md 8.1): /simulate shows which."""
    response = simulate(client, answer["bracket_kg"][1])
    assert response.status_code == 200, response.text
    body = response.json()
    outcome = body["outcome"]
    if outcome["lifted_off"]:
        assert outcome["ended"] == "lift-off"
        assert outcome["liftoff_support"] == answer["governing_support"]
        assert outcome["liftoff_support_position"] == answer["governing_support_position"]
        assert outcome["liftoff_time_s"] == outcome["t_final_s"]
        assert body["time_s"][-1] <= outcome["t_final_s"] < body["duration_s"]
        assert "lift-off" in outcome["note"] and "no longer valid" in outcome["note"]
    else:
        held = outcome["hold_min_support_force_n"]
        governing = int(answer["governing_support"][1])
        assert held is not None and held[governing] < 0.0
        assert min(held) == held[governing]
        at_answer = simulate(client, answer["max_load_kg"]).json()["outcome"]
        assert min(at_answer["hold_min_support_force_n"]) >= 0.0


def test_csv_one_row_per_sample(client: httpx.Client) -> None:
    as_json = simulate(client, 1500.0, sample_interval_s=0.2).json()
    body = {**PAPER_SLEWING, "load_kg": 1500.0, "sample_interval_s": 0.2}
    response = client.post(SIMULATE, params={"format": "csv"}, json=body)
    assert response.status_code == 200, response.text
    assert response.headers["content-type"].startswith("text/csv")
    rows = list(csv.reader(io.StringIO(response.text)))
    header, data = rows[0], rows[1:]
    assert header[0] == "time_s" and "xi_17_m" in header and "support_force_S1_n" in header
    assert len(data) == as_json["n_samples"]
    assert all(len(row) == len(header) for row in data)
    s1 = header.index("support_force_S1_n")
    assert float(data[-1][s1]) == pytest.approx(
        as_json["support_forces"]["S1"]["values"][-1], rel=1e-6
    )


def test_png_plot(client: httpx.Client) -> None:
    response = client.post(PLOT, json={**PAPER_SLEWING, "load_kg": 2000.0})
    assert response.status_code == 200, response.text
    assert response.headers["content-type"] == "image/png"
    assert response.content.startswith(b"\x89PNG\r\n\x1a\n")


def test_svg_plot_of_chosen_coordinates(client: httpx.Client) -> None:
    response = client.post(
        PLOT,
        params={"format": "svg", "coordinates": "xi_0,xi_1,xi_9,S1"},
        json={**PAPER_SLEWING, "load_kg": 2000.0},
    )
    assert response.status_code == 200, response.text
    assert response.headers["content-type"].startswith("image/svg+xml")
    assert b"<svg" in response.content[:1000]


def test_plot_unknown_coordinate_is_422(client: httpx.Client) -> None:
    response = client.post(
        PLOT, params={"coordinates": "xi_0,xi_18"}, json={**PAPER_SLEWING, "load_kg": 1.0}
    )
    [item] = assert_invalid_query(response)
    assert item["field"] == "query.coordinates"
    assert item["value"] == "xi_0,xi_18"


def test_too_many_samples_names_the_interval(client: httpx.Client) -> None:
    [item] = assert_invalid_input(
        simulate(client, 1000.0, duration_s=300.0, sample_interval_s=0.005)
    )
    assert item["field"] == "body.sample_interval_s"
    assert "20000" in item["message"]


def test_too_many_samples_with_the_default_duration(client: httpx.Client) -> None:
    slow = {"type": "slewing", "angle_deg": 360.0, "speed_rad_per_s": 0.05}
    [item] = assert_invalid_input(simulate(client, 1000.0, operation=slow, sample_interval_s=0.005))
    assert item["field"] == "body.sample_interval_s"


@pytest.mark.parametrize(
    ("changes", "field"),
    [
        ({"load_kg": -1.0}, "body.load_kg"),
        ({"load_kg": 1e7}, "body.load_kg"),
        ({"duration_s": 0.0}, "body.duration_s"),
        ({"initial_sway_deg": [25.0, 0.0]}, "body.initial_sway_deg[0]"),
        ({"sample_interval_s": 0.001}, "body.sample_interval_s"),
    ],
)
def test_bad_simulation_inputs(client: httpx.Client, changes: dict[str, Any], field: str) -> None:
    body = {**PAPER_SLEWING, "load_kg": 1000.0, **changes}
    items = assert_invalid_input(client.post(SIMULATE, json=body))
    assert field in [item["field"] for item in items], items


def test_missing_load_is_422(client: httpx.Client) -> None:
    [item] = assert_invalid_input(client.post(SIMULATE, json=PAPER_SLEWING))
    assert item["field"] == "body.load_kg"


def test_documented_examples_are_answered(client: httpx.Client) -> None:
    spec = client.get("/openapi.json").json()
    media = spec["paths"][SIMULATE]["post"]["requestBody"]["content"]["application/json"]
    for name, example in media["examples"].items():
        response = client.post(SIMULATE, json=example["value"])
        assert response.status_code == 200, (name, response.text)


MIXED = {
    **PAPER_SLEWING,
    "ground": {"compressibility_mn_per_m3": [30.0, 80.0, 80.0, 80.0], "mat_area_m2": 1.0},
}


def test_the_envelopes_governing_case_re_runs_through_simulate(client: httpx.Client) -> None:
    """The answer with the envelope names its governing case (ground and banded parameters);
    /v1/simulate with them reproduces the search's minimum support forces exactly, and with a
    200 s hold after the motion no support lifts."""
    response = client.post("/v1/max-load", json=MIXED)
    assert response.status_code == 200, response.text
    answer = response.json()
    case = answer["governing_case"]
    assert case["parameters"], "the governing case is not the nominal set"
    rerun = {
        **MIXED,
        "ground": {
            **MIXED["ground"],
            "compressibility_mn_per_m3": case["compressibility_mn_per_m3"],
        },
        "parameters": case["parameters"],
        "load_kg": answer["max_load_kg"],
    }
    same = client.post(SIMULATE, json=rerun)
    assert same.status_code == 200, same.text
    outcome = same.json()["outcome"]
    assert outcome["min_support_force_n"] == pytest.approx(answer["min_support_force_n"], rel=1e-9)
    nominal = client.post(SIMULATE, json={k: v for k, v in rerun.items() if k != "parameters"})
    assert nominal.json()["outcome"]["min_support_force_n"] != outcome["min_support_force_n"]
    held = client.post(SIMULATE, json={**rerun, "duration_s": same.json()["duration_s"] + 200.0})
    assert held.status_code == 200, held.text
    assert held.json()["outcome"]["lifted_off"] is False
    assert min(held.json()["outcome"]["min_support_force_n"]) >= 0.0


@pytest.mark.parametrize(
    ("name", "value", "allowed"),
    [
        ("outrigger_pad_diameter_m", 0.5, "a banded parameter"),
        ("no_such_parameter_m", 1.0, "a banded parameter"),
        ("chassis_torsion_stiffness_n_m_per_rad", 9e7, "(its band)"),
    ],
)
def test_parameters_outside_the_envelope_are_refused_by_name(
    client: httpx.Client, name: str, value: float, allowed: str
) -> None:
    response = simulate(client, 1000.0, parameters={name: value})
    detail = assert_invalid_input(response)
    assert detail[0]["field"] == f"body.parameters.{name}"
    assert allowed in detail[0]["allowed"]


@pytest.mark.parametrize(("sway_deg", "leaves"), [([2.0, 1.5], False), ([18.0, 18.0], True)])
def test_simulate_says_when_the_hold_may_leave_the_validated_range(
    client: httpx.Client, sway_deg: list[float], leaves: bool
) -> None:
    """A load released at 18 deg in both planes may swing past 25 deg in one plane (its swing
    plane turns): the outcome says so beside the hold bound, which is then no evidence."""
    body = {**PAPER_SLEWING, "operation": {"type": "static"}, "initial_sway_deg": sway_deg}
    response = simulate(client, 2000.0, **{k: v for k, v in body.items() if k != "load_kg"})
    assert response.status_code == 200, response.text
    words = response.json()["outcome"]["hold_leaves_validated_range"]
    assert (words is not None) == leaves
    if words is not None:
        assert "validated range" in words and "swing too far" in words
