"""POST /v1/max-load over HTTP: the paper's slewing case, cache, bad inputs, concurrency."""

from __future__ import annotations

import asyncio
import copy
import json
import math
import re
from typing import Any

import httpx
import pytest

from api_tests.conftest import PAPER_SLEWING, Server
from api_tests.test_validation import assert_invalid_input

MAX_LOAD = "/v1/max-load"
SUPPORTS = {"S0": "front-left", "S1": "rear-left", "S2": "rear-right", "S3": "front-right"}


def with_changes(**changes: Any) -> dict[str, Any]:
    body = copy.deepcopy(PAPER_SLEWING)
    body.update(changes)
    return body


@pytest.fixture(scope="module")
def paper(server: Server) -> dict[str, Any]:
    with server.client() as client:
        response = client.post(MAX_LOAD, json=PAPER_SLEWING)
    assert response.status_code == 200, response.text
    return dict(response.json())


def test_paper_slewing_case_answer_and_evidence(paper: dict[str, Any]) -> None:
    # the minimum over the parameter bands (docs/model.md 8.2) lies below the nominal answer
    assert 1500.0 <= paper["max_load_kg"] <= paper["nominal_max_load_kg"] <= 4500.0
    assert paper["limit"] == "lift-off"
    assert paper["governing_support"] == "S1"
    assert paper["governing_support_position"] == "rear-left"
    low, high = paper["bracket_kg"]
    assert low == paper["max_load_kg"]
    assert high is not None and high > low
    assert paper["simulations"] >= 2 and paper["iterations"] >= 0
    assert len(paper["min_support_force_n"]) == 4
    assert all(f >= 0.0 for f in paper["min_support_force_n"])
    assert min(paper["min_support_force_n"]) == paper["min_support_force_n"][1]  # S1 governs
    assert len(paper["pad_pressure_kpa"]) == 4 and all(p > 0 for p in paper["pad_pressure_kpa"])
    assert paper["ground_allowable_kpa"] is None and isinstance(paper["warnings"], list)
    assert paper["dynamic_factor_support"] >= 1.0
    # the dynamic answer never exceeds the static limits beside it
    limits = paper["static_limits"]
    assert limits["lift_off_support"] in SUPPORTS
    assert SUPPORTS[limits["lift_off_support"]] == limits["lift_off_support_position"]
    assert paper["max_load_kg"] <= limits["capacity_kg"]
    assert limits["tipping_kg"] is None or paper["max_load_kg"] < limits["tipping_kg"]
    # the bracket is backed by the probes: the safe end permitted, the lifting end not
    probes = {p["load_kg"]: p["permitted"] for p in paper["probes"]}
    assert probes[low] is True and probes[high] is False
    assert not any(ok and load > low for load, ok in probes.items())
    versions = paper["versions"]
    assert versions["crane_id"] == "ad16-class" and versions["model_variant"] == "full"
    assert len(versions["model_inputs_sha256"]) == 64
    assert versions["parameter_set_version"] and versions["code_version"]
    inputs = paper["inputs"]
    assert inputs["ground"]["compressibility_mn_per_m3"] == [50.0] * 4
    assert inputs["operations"][0]["type"] == "slewing"


def test_four_equal_values_equal_the_single_value(
    client: httpx.Client, paper: dict[str, Any]
) -> None:
    body = with_changes(ground={"compressibility_mn_per_m3": [50, 50, 50, 50], "mat_area_m2": 1})
    body["operation"] = [body["operation"]]  # a list of one operation: the same request
    response = client.post(MAX_LOAD, json=body)
    assert response.status_code == 200, response.text
    answer = response.json()
    assert answer["max_load_kg"] == paper["max_load_kg"]
    assert answer["cached"] is True  # normalised before hashing: the same cache entry


def test_identical_requests_identical_answers_second_cached(client: httpx.Client) -> None:
    body = with_changes(radius_m=8.75)  # used by no other test
    first = client.post(MAX_LOAD, json=body)
    second = client.post(MAX_LOAD, json=body)
    assert first.status_code == second.status_code == 200, first.text
    a, b = first.json(), second.json()
    assert a["cached"] is False and b["cached"] is True
    # every answer given is its own advice record; the advice itself is identical
    assert a["advice_id"] != b["advice_id"]
    own = ("cached", "advice_id")
    assert {k: v for k, v in a.items() if k not in own} == {
        k: v for k, v in b.items() if k not in own
    }


def test_per_support_ground_is_used(client: httpx.Client, paper: dict[str, Any]) -> None:
    response = client.post(
        MAX_LOAD,
        json=with_changes(
            ground={"compressibility_mn_per_m3": [50, 20, 50, 50], "mat_area_m2": 1},
            envelope=False,  # with the envelope, k_tor = 0 can govern: then the ground does not
        ),
    )
    assert response.status_code == 200, response.text
    answer = response.json()
    assert answer["inputs"]["ground"]["compressibility_mn_per_m3"] == [50, 20, 50, 50]
    assert answer["max_load_kg"] > 0 and answer["bracket_kg"][0] == answer["max_load_kg"]
    uniform = client.post(MAX_LOAD, json=with_changes(envelope=False)).json()
    # the soft pad sheds static load through the frame's torsion to its diagonal (the answers
    # may still agree within the 10 kg bracket)
    soft, even = answer["static_support_force_n"], uniform["static_support_force_n"]
    assert soft[1] < even[1] and soft[0] > even[0] and soft[2] > even[2]


@pytest.mark.parametrize(
    "operation",
    [
        {"type": "hoisting", "distance_m": 1.0, "speed_m_per_s": 0.3, "load_on_ground": True},
        {"type": "luffing", "angle_deg": -5},
    ],
)
def test_a_short_reachable_radius_is_answered(
    client: httpx.Client, operation: dict[str, Any]
) -> None:
    """2.5 m on the shortest boom: the static lift-off lies near 60 t, far above the capacity;
    it was refused as 'radius not reachable' with an inverted range (6.02 to 5.75 m)."""
    body = with_changes(
        radius_m=2.5,
        boom_length_m=8.5,
        ground={"compressibility_mn_per_m3": 50, "mat_area_m2": 1.0},
        operation=operation,
    )
    response = client.post(MAX_LOAD, json=body)
    assert response.status_code == 200, response.text
    answer = response.json()
    assert 0.0 < answer["max_load_kg"] <= answer["static_limits"]["capacity_kg"]
    assert answer["limit"] in ("capacity", "structure", "lift-off", "hoisting-factor")


def test_ground_class_sets_compressibility_and_allowable(client: httpx.Client) -> None:
    classes = {g["name"]: g for g in client.get("/v1/ground-classes").json()}
    # envelope off: its own warning (which case governs) is not about the pads
    clay = classes["stiff clay"]
    c_min, c_max = clay["compressibility_range_mn_per_m3"]
    for mats in (None, 2.0):  # bare pads: the clay cannot bear the crane; on 2 m2 mats it can
        ground = {"ground_class": "stiff clay", "mat_area_m2": mats}
        response = client.post(MAX_LOAD, json=with_changes(ground=ground, envelope=False))
        assert response.status_code == 200, response.text
        answer = response.json()
        # the class stands for its range at every support (issue 7), not one number
        assert (
            answer["inputs"]["ground"]["compressibility_mn_per_m3"]
            == [{"min": c_min, "max": c_max}] * 4
        )
        assert all(
            c in (c_min, c_max, (c_min + c_max) / 2)
            for c in answer["governing_case"]["compressibility_mn_per_m3"]
        )
        assert answer["ground_allowable_kpa"] == clay["allowable_kpa"]
        assert answer["allowable_pressure_kpa"] == [clay["allowable_kpa"]] * 4
        if mats is None:
            assert answer["limit"] == "ground-bearing" and answer["max_load_kg"] == 0.0
            assert min(answer["mat_area_needed_m2"]) > 0.126  # more than the bare pad
        else:
            assert answer["max_load_kg"] > 0.0
            assert max(answer["pad_pressure_kpa"]) <= clay["allowable_kpa"]


def test_a_class_alone_is_the_minimum_over_its_range(client: httpx.Client) -> None:
    """A named class stands for its documented range (estimate / 2 to x 2, model/ground.py):
    the answer is the one for that range given as numbers, and never above the answer at the
    class's own estimate or at any point inside the range."""
    clay = {g["name"]: g for g in client.get("/v1/ground-classes").json()}["stiff clay"]
    c_min, c_max = clay["compressibility_range_mn_per_m3"]
    assert c_min < clay["compressibility_mn_per_m3"] < c_max
    assert c_max / c_min == pytest.approx(4.0)  # / 2 to x 2
    radius = {"radius_m": 9.0, "boom_length_m": 14.0, "envelope": False}
    op = {"type": "slewing", "angle_deg": 90.0, "speed_rad_per_s": 0.15, "ramp_s": 0.5}

    def answer(compressibility: object) -> dict[str, Any]:
        ground: dict[str, Any] = {"ground_class": "stiff clay", "mat_area_m2": 1.0}
        if compressibility is not None:
            ground["compressibility_mn_per_m3"] = compressibility
        response = client.post(MAX_LOAD, json={**radius, "ground": ground, "operation": op})
        assert response.status_code == 200, response.text
        body: dict[str, Any] = response.json()
        return body

    alone = answer(None)
    as_range = answer({"min": c_min, "max": c_max})
    assert alone["max_load_kg"] == as_range["max_load_kg"]
    assert alone["governing_case"] == as_range["governing_case"]
    for point in (
        clay["compressibility_mn_per_m3"],
        [c_min, c_max, c_max, c_min],
        [30, 15, 40, 20],
    ):
        assert alone["max_load_kg"] <= answer(point)["max_load_kg"], point


def test_a_class_whose_range_leaves_the_validated_range_needs_a_value(
    client: httpx.Client,
) -> None:
    classes = {g["name"]: g for g in client.get("/v1/ground-classes").json()}
    rock = classes["hard rock"]
    assert (
        rock["within_validated_range"] is False and rock["compressibility_range_mn_per_m3"][1] > 250
    )
    response = client.post(MAX_LOAD, json=with_changes(ground={"ground_class": "hard rock"}))
    assert response.status_code == 422
    (error,) = response.json()["detail"]
    assert error["field"] == "body.ground.ground_class" and error["value"] == "hard rock"
    assert "117.7 to 470.8 MN/m3" in error["message"] and "10 to 250 MN/m3" in error["message"]
    assert "stiff clay" in error["allowed"] and "hard rock" not in error["allowed"]
    # with a measured compressibility beside it the class sets the allowable pressure only
    ground = {"ground_class": "hard rock", "compressibility_mn_per_m3": 200.0}
    response = client.post(MAX_LOAD, json=with_changes(ground=ground, envelope=False))
    assert response.status_code == 200, response.text
    assert response.json()["ground_allowable_kpa"] == rock["allowable_kpa"]


def _speed_max(client: httpx.Client) -> float:
    crane = client.get("/v1/cranes/ad16-class").json()
    return float(crane["parameters"]["slewing_speed_max_rad_per_s"]["value"])


BAD_INPUTS: list[tuple[str, dict[str, Any], str, str | None]] = [
    ("radius-above-range", {"radius_m": 31}, "body.radius_m", "2.5 <= value <= 30"),
    ("radius-unreachable", {"radius_m": 25, "boom_length_m": 8.5}, "body.radius_m", "8.5"),
    ("boom-above-range", {"boom_length_m": 40}, "body.boom_length_m", "<="),
    (
        "negative-compressibility",
        {"ground": {"compressibility_mn_per_m3": -5}},
        "body.ground.compressibility_mn_per_m3",
        "10 <= value <= 250",
    ),
    (
        "three-compressibilities",
        {"ground": {"compressibility_mn_per_m3": [50, 50, 50]}},
        "body.ground.compressibility_mn_per_m3",
        "4 items",
    ),
    (
        "soft-pad",
        {"ground": {"compressibility_mn_per_m3": [50, 5, 50, 50]}},
        "body.ground.compressibility_mn_per_m3[1]",
        "10 <= value <= 250",
    ),
    ("no-ground", {"ground": {}}, "body.ground", None),
    (
        "unknown-ground-class",
        {"ground": {"ground_class": "quicksand"}},
        "body.ground.ground_class",
        "stiff clay",
    ),
    ("unknown-operation", {"operation": {"type": "juggling"}}, "body.operation.type", "slewing"),
    (
        "unknown-operation-in-list",
        {"operation": [{"type": "static"}, {"type": "juggling"}]},
        "body.operation[1].type",
        "hoisting",
    ),
    ("operation-without-type", {"operation": {}}, "body.operation.type", "static"),
    (
        "slewing-angle",
        {"operation": {"type": "slewing", "angle_deg": 400}},
        "body.operation.angle_deg",
        "-360 <= value <= 360",
    ),
    (
        "unknown-operation-field",
        {"operation": {"type": "slewing", "angel_deg": 90}},
        "body.operation.angel_deg",
        "angle_deg",
    ),
    ("unknown-crane", {"crane": "tower-9000"}, "body.crane", "ad16-class"),
    ("unknown-model", {"model": "V"}, "body.model", "full"),
    ("driving-on-outriggers", {"operation": {"type": "driving"}}, "body.operation.type", "tyres"),
    (
        "driving-on-outriggers-in-list",
        {"operation": [{"type": "slewing"}, {"type": "driving"}]},
        "body.operation[1].type",
        "tyres",
    ),
    (
        "duplicated-operation",
        {"operation": [{"type": "slewing"}, {"type": "slewing", "angle_deg": 30}]},
        "body.operation",
        "one operation per drive",
    ),
    ("slope", {"slope": {"longitudinal_deg": 3}}, "body.slope.longitudinal_deg", "-2 <= value"),
    ("string-radius", {"radius_m": "9"}, "body.radius_m", None),
    ("unknown-field", {"radius": 9}, "body.radius", "known fields"),
]


@pytest.mark.parametrize(
    ("changes", "field", "allowed"),
    [case[1:] for case in BAD_INPUTS],
    ids=[case[0] for case in BAD_INPUTS],
)
def test_bad_inputs_name_the_field_and_range(
    client: httpx.Client, changes: dict[str, Any], field: str, allowed: str | None
) -> None:
    items = assert_invalid_input(client.post(MAX_LOAD, json=with_changes(**changes)))
    fields = [item["field"] for item in items]
    assert field in fields, items
    item = items[fields.index(field)]
    if allowed is not None:
        assert item["allowed"] is not None and allowed in item["allowed"], item
    assert not any(label in f for f in fields for label in ("one.", "many.", ".number"))


def test_unreachable_radius_quotes_the_reachable_range(client: httpx.Client) -> None:
    [item] = assert_invalid_input(
        client.post(MAX_LOAD, json=with_changes(radius_m=25, boom_length_m=8.5))
    )
    assert item["value"] == 25
    assert "not reachable" in item["message"]
    low, high = (float(x) for x in re.findall(r"\d+(?:\.\d+)?", item["allowed"])[:2])
    assert 0 < low < high < 25


def test_speed_above_the_crane_maximum(client: httpx.Client) -> None:
    maximum = _speed_max(client)
    body = with_changes(operation={"type": "slewing", "speed_rad_per_s": min(1.0, 2 * maximum)})
    [item] = assert_invalid_input(client.post(MAX_LOAD, json=body))
    assert item["field"] == "body.operation.speed_rad_per_s"
    assert f"{maximum:g}" in item["allowed"]


@pytest.mark.parametrize("token", ["NaN", "Infinity", "-Infinity"])
def test_non_finite_numbers_refused(client: httpx.Client, token: str) -> None:
    text = json.dumps(with_changes(ground={"compressibility_mn_per_m3": 1.0}))
    raw = text.replace('"compressibility_mn_per_m3": 1.0', f'"compressibility_mn_per_m3": {token}')
    response = client.post(MAX_LOAD, content=raw, headers={"content-type": "application/json"})
    [item] = assert_invalid_input(response)
    assert item["field"] == "body.ground.compressibility_mn_per_m3"
    assert item["value"] == token


@pytest.mark.slow
def test_four_simultaneous_requests_all_answered_correctly(server: Server) -> None:
    radii = [6.25, 7.25, 8.25, 10.25]  # distinct, used by no other test: four computations

    async def run() -> list[httpx.Response]:
        async with server.async_client() as client:
            calls = (client.post(MAX_LOAD, json=with_changes(radius_m=r)) for r in radii)
            return list(await asyncio.gather(*calls))

    responses = asyncio.run(run())
    assert [r.status_code for r in responses] == [200] * 4, [r.text for r in responses]
    answers = [r.json() for r in responses]
    for radius, answer in zip(radii, answers, strict=True):
        assert answer["inputs"]["radius_m"] == radius
        assert answer["cached"] is False
        assert answer["bracket_kg"][0] == answer["max_load_kg"] > 0
        assert all(f >= 0 for f in answer["min_support_force_n"])
    loads = [a["max_load_kg"] for a in answers]
    assert loads == sorted(loads, reverse=True)  # farther out, less load
    assert all(math.isfinite(x) for x in loads)


@pytest.mark.slow
def test_documented_examples_are_answered(client: httpx.Client) -> None:
    spec = client.get("/openapi.json").json()
    examples = spec["paths"][MAX_LOAD]["post"]["requestBody"]["content"]["application/json"]
    assert len(examples["examples"]) >= 3
    for name, example in examples["examples"].items():
        response = client.post(MAX_LOAD, json=example["value"])
        assert response.status_code == 200, (name, response.text)
        assert response.json()["max_load_kg"] > 0, name


def test_an_emergency_stop_at_the_worst_moment_never_allows_more(client: httpx.Client) -> None:
    body = with_changes(envelope=False)
    body["operation"] = {**body["operation"], "speed_rad_per_s": 0.1, "ramp_s": 2.0}
    plain = client.post(MAX_LOAD, json=body)
    body["operation"]["emergency_stop"] = {"at_s": "worst", "ramp_s": 0.2}
    braked = client.post(MAX_LOAD, json=body)
    assert plain.status_code == braked.status_code == 200, braked.text
    assert braked.json()["max_load_kg"] <= plain.json()["max_load_kg"]
    labels = [c["case"]["label"] for c in braked.json()["cases"]]
    assert any("emergency stop at" in label for label in labels)
    for row in braked.json()["cases"]:  # the moment is a field, not only words in the label
        at_s = row["case"]["emergency_stop_s"]
        assert (at_s is None) == ("emergency stop at" not in row["case"]["label"])
        assert at_s is None or f"emergency stop at {at_s:g} s" in row["case"]["label"]
    # a braked case re-runs from its fields alone, and at the answer keeps every support down
    answer = braked.json()
    case = next(c["case"] for c in answer["cases"] if c["case"]["emergency_stop_s"] is not None)
    stop = {"at_s": case["emergency_stop_s"], "ramp_s": 0.2}
    rerun = {k: v for k, v in body.items() if k != "envelope"}  # /v1/simulate: one point
    rerun["operation"] = {**body["operation"], "emergency_stop": stop}
    rerun["ground"] = {
        **body["ground"],
        "compressibility_mn_per_m3": case["compressibility_mn_per_m3"],
    }
    same = client.post("/v1/simulate", json={**rerun, "load_kg": answer["max_load_kg"]})
    assert same.status_code == 200, same.text
    assert same.json()["outcome"]["lifted_off"] is False
    assert min(same.json()["outcome"]["min_support_force_n"]) > 0.0
    bad = {**body, "operation": {**body["operation"], "emergency_stop": {"ramp_s": 9}}}
    refused = client.post(MAX_LOAD, json=bad)
    assert refused.status_code == 422
    assert "emergency_stop.ramp_s" in refused.text


def test_near_the_smallest_radius_the_boom_s_reach_governs(client: httpx.Client) -> None:
    """5 cm above the smallest radius the 20 m boom reaches with an empty hook, a heavier load
    deflects it beyond the radius: the answer is the reach (limit 'reach', said in words), not
    a refusal. The radius the boom reaches is the model's statics, computed here directly."""
    from model.configuration import Configuration
    from model.statics import smallest_radius_m

    ground = PAPER_SLEWING["ground"]
    config = Configuration(
        compressibility_mn_per_m3=(ground["compressibility_mn_per_m3"],) * 4,
        mat_area_m2=(ground["mat_area_m2"],) * 4,
    )
    radius = math.ceil((smallest_radius_m(config, 20.0) + 0.05) * 100) / 100
    response = client.post(
        MAX_LOAD, json=with_changes(radius_m=radius, boom_length_m=20.0, envelope=False)
    )
    assert response.status_code == 200, response.text
    answer = response.json()
    assert answer["limit"] == "reach"
    assert 0 < answer["max_load_kg"] < answer["static_limits"]["lift_off_kg"]
    assert "reach" in answer["message"]
