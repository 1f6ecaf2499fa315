"""Capacity around the crane runs its searches at once, their simulations batched together
(model/parallel.py, BatchPool): the curve must be the one a single thread computes, sample for
sample, in both rounds (the 90 deg grid with the first samples, then the rest)."""

from __future__ import annotations

import pytest

from model.capacity_around import capacity_around
from model.configuration import Configuration
from model.operations import Slewing
from model.types import LiftQuery

QUERY = LiftQuery(
    bearing_limit=False,
    config=Configuration(compressibility_mn_per_m3=(30.0, 80.0, 80.0, 80.0)),
    radius_m=9.0,
    boom_length_m=14.0,
    operations=(Slewing(angle_deg=60.0, speed_rad_per_s=0.15),),
    envelope=False,
    slew_start_deg=20.0,
)


def test_capacity_around_does_not_depend_on_the_thread_count(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    curves = []
    for threads in ("2", "1"):
        monkeypatch.setenv("CRANE_MODEL_THREADS", threads)
        result = capacity_around(QUERY, motion_step_deg=45.0)
        assert result.motion_step_deg == 45.0
        curves.append([(m.slew_start_deg, m.max_load_kg, m.simulations) for m in result.motion])
    second_round = {45.0, 135.0, 225.0, 315.0}
    assert second_round <= {angle for angle, _, _ in curves[0]}
    assert curves[0] == curves[1]
