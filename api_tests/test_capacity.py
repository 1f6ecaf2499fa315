"""``POST /v1/capacity-around``: the permitted load around the crane (model/capacity_around.py).

Bounded: nominal parameters (``envelope: false``), coarse motion steps, short motions; each
request takes a few seconds on 2 cores. Independent checks: direct ``/v1/max-load`` answers at
the returned angles (sampled and read between samples), the static limits of a single-angle
max-load at the static minimum, mirror symmetry on symmetric ground.
"""

from __future__ import annotations

from typing import Any

import httpx
import pytest

from api_tests.test_validation import assert_invalid_input
from model.motion_band import CHECKED

ROCK_50 = {"compressibility_mn_per_m3": 50, "ground_class": "hard rock"}
MIXED = {"compressibility_mn_per_m3": [30, 80, 80, 80], "ground_class": "hard rock"}
HOLD: dict[str, Any] = {
    "radius_m": 9.0,
    "boom_length_m": 14.0,
    "ground": ROCK_50,
    "operation": {"type": "static"},
    "envelope": False,
    "motion_step_deg": 90,
}
SLEW = {**HOLD, "ground": MIXED, "operation": {"type": "slewing", "angle_deg": 90,
                                                "speed_rad_per_s": 0.15}}  # fmt: skip


def around(client: httpx.Client, body: dict[str, Any]) -> dict[str, Any]:
    response = client.post("/v1/capacity-around", json=body, timeout=30.0)
    assert response.status_code == 200, response.text
    out: dict[str, Any] = response.json()
    return out


def direct(client: httpx.Client, body: dict[str, Any], slew_deg: float) -> dict[str, Any]:
    one = {k: v for k, v in body.items() if k != "motion_step_deg"}
    response = client.post("/v1/max-load", json={**one, "slew_start_deg": slew_deg})
    assert response.status_code == 200, response.text
    out: dict[str, Any] = response.json()
    return out


def tolerance(kg: float) -> float:
    return max(10.0, 0.005 * kg)  # the search's bracket tolerance (model/bracket.py)


def by_angle(points: list[dict[str, Any]], key: str = "slew_deg") -> dict[float, dict[str, Any]]:
    return {round(p[key], 3): p for p in points}


@pytest.fixture(scope="module")
def hold(server: Any) -> dict[str, Any]:
    with server.client() as client:
        return around(client, HOLD)


@pytest.fixture(scope="module")
def slew(server: Any) -> dict[str, Any]:
    with server.client() as client:
        return around(client, SLEW)


def test_motion_capacity_never_above_a_direct_max_load(
    client: httpx.Client, slew: dict[str, Any]
) -> None:
    assert slew["angle_is_slew_start"] and slew["slew_travel_deg"] == 90
    sampled = by_angle(slew["motion"], "slew_start_deg")
    band = by_angle(slew["motion_band"])
    minimum = slew["static_minimum"]["slew_deg"]
    sources = {m["source"] for m in slew["motion"]}
    assert {"asked", "static minimum", "slew ends at the static minimum"} <= sources | {
        "asked; static minimum"
    }
    # every sample is max-load's own answer there; between samples every reading was simulated
    # at every case, so it stays below any load a direct search saw break a limit
    between = [a for a in band if a not in sampled]
    assert {band[a]["source"] for a in between} == {CHECKED}
    for angle in [round(minimum, 3), 90.0, *between[1::4]]:
        mine = sampled[angle]["max_load_kg"] if angle in sampled else band[angle]["max_load_kg"]
        theirs = direct(client, SLEW, angle)
        assert mine <= theirs["max_load_kg"] + tolerance(theirs["max_load_kg"]), (angle, mine)
        failed_kg = theirs["bracket_kg"][1]
        assert failed_kg is None or mine < failed_kg, (angle, mine, theirs["bracket_kg"])
    for angle, m in sampled.items():  # the band passes through the samples
        if angle in band:
            assert band[angle]["max_load_kg"] == m["max_load_kg"]
    # the motion never permits more than the static hold along its path
    for m in slew["motion"]:
        assert m["max_load_kg"] <= m["static_along_path_kg"] + tolerance(m["max_load_kg"])


def test_static_minimum_is_the_static_lift_off(client: httpx.Client, hold: dict[str, Any]) -> None:
    curve = hold["static_hold"]
    minimum = hold["static_minimum"]
    assert minimum["max_load_kg"] == min(p["max_load_kg"] for p in curve)
    assert minimum["source"] == "trough (refined)"
    at_min = direct(client, HOLD, minimum["slew_deg"])["static_limits"]
    assert at_min["lift_off_kg"] == pytest.approx(minimum["max_load_kg"], rel=2e-3)
    assert at_min["lift_off_support"] == minimum["governing_support"]
    for side in (-10.0, 10.0):  # a minimum: higher on either side (single-angle static limits)
        near = direct(client, HOLD, minimum["slew_deg"] + side)["static_limits"]
        assert near["lift_off_kg"] > minimum["max_load_kg"]
    # the samples agree with single-angle static limits; over the rear and the front differ
    points = by_angle(curve)
    for angle in (0.0, 180.0):
        lift = direct(client, HOLD, angle)["static_limits"]["lift_off_kg"]
        assert points[angle]["max_load_kg"] == pytest.approx(min(lift, 16000.0), rel=2e-3)
    assert abs(points[0.0]["max_load_kg"] / points[180.0]["max_load_kg"] - 1) > 0.05
    assert points[0.0]["max_load_kg"] > 1.5 * minimum["max_load_kg"]  # the corners govern


def test_symmetric_ground_gives_a_mirror_symmetric_curve(hold: dict[str, Any]) -> None:
    static = by_angle(hold["static_hold"])
    for angle, point in static.items():
        if point["source"] != "sample" or angle == 0.0:
            continue
        mirror = static[round((360.0 - angle) % 360.0, 3)]
        assert point["max_load_kg"] == pytest.approx(mirror["max_load_kg"], rel=1e-3), angle
        left, right = point["governing_support"], mirror["governing_support"]
        assert {left, right} in ({"S0", "S3"}, {"S1", "S2"}) or left == right == "S0"[:0] + left
    troughs = sorted(p["slew_deg"] for p in hold["static_hold"] if p["source"] != "sample")
    for t in troughs:
        assert any(abs(t + u - 360.0) < 0.5 for u in troughs), troughs
    motion = by_angle(hold["motion"], "slew_start_deg")
    assert motion[90.0]["max_load_kg"] == pytest.approx(motion[270.0]["max_load_kg"], rel=0.01)


@pytest.mark.parametrize(
    ("change", "field"),
    [
        ({"motion_step_deg": 20}, "body.motion_step_deg"),
        ({"radius_m": 40.0}, "body.radius_m"),
        ({"envelope": "yes"}, "body.envelope"),
    ],
)
def test_bad_input_is_422_naming_the_field(
    client: httpx.Client, change: dict[str, Any], field: str
) -> None:
    detail = assert_invalid_input(client.post("/v1/capacity-around", json={**HOLD, **change}))
    assert [d["field"] for d in detail] == [field]
