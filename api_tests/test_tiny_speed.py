"""Schema-valid but tiny speeds (5e-324 underflowed ``speed / ramp`` to a ZeroDivisionError, a
500): a 422 naming the speed field and the range actually accepted, for slewing and driving."""

from __future__ import annotations

from typing import Any

import httpx
import pytest

from api_tests.conftest import PAPER_SLEWING

SLEWING = {"type": "slewing", "angle_deg": 120.0}
DRIVING = {"type": "driving", "distance_m": 5.0}


@pytest.mark.parametrize(
    ("operation", "field"),
    [(SLEWING, "speed_rad_per_s"), (DRIVING, "speed_m_per_s")],
    ids=["slewing", "driving"],
)
@pytest.mark.parametrize("speed", [5e-324, 1e-300, 1e-6])
def test_tiny_speed_is_a_422_naming_the_field(
    client: httpx.Client, operation: dict[str, Any], field: str, speed: float
) -> None:
    body = {**PAPER_SLEWING, "operation": {**operation, field: speed}}
    response = client.post("/v1/max-load", json=body)
    assert response.status_code == 422, response.text
    (item,) = response.json()["detail"]
    assert item["field"] == f"body.operation.{field}"
    assert item["value"] == speed
    assert "too low" in item["message"]
    low, high = (float(x) for x in item["allowed"].split(" to "))
    assert 0 < low < high


def test_the_stated_lowest_speed_is_accepted(client: httpx.Client) -> None:
    """The bound the 422 states is itself accepted (the refusal does not lie)."""
    body = {**PAPER_SLEWING, "operation": {**SLEWING, "speed_rad_per_s": 1e-9}}
    allowed = client.post("/v1/max-load", json=body).json()["detail"][0]["allowed"]
    low = float(allowed.split(" to ")[0])
    ok = {**body, "operation": {**SLEWING, "speed_rad_per_s": low}}
    response = client.post("/v1/simulate", json={**ok, "load_kg": 1000.0, "duration_s": 1.0})
    assert response.status_code == 200, response.text
