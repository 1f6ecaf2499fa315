"""The planned motion around the crane: every point of its band was simulated.

The estimate between two motion samples used to be shown as it was, and on a fast slew over
mixed ground it stood above loads that a direct search had simulated and seen lift (310 deg:
4617 kg shown, a lift-off at 4587 kg). Checked here against physics, not against the checks:
every point of the band held with the motion and 200 s of hold after it, the check refuses a
load a search saw fail, and the band stays below every such load.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from model.capacity_around import capacity_around
from model.capacity_types import AngleLoad, MotionSample
from model.configuration import Configuration
from model.envelope import case_query
from model.motion_band import CHECKED, ESTIMATE, REPLACED, SAMPLE, checked_band
from model.operations import Slewing, profiles
from model.probe import scenario_at
from model.search import box_of, kept_at_every_case, max_load
from model.simulation import SimulationResult, prepare, simulate_many
from model.types import LiftQuery

FAST_SLEW = LiftQuery(
    # 1 m x 1 m mats: the outriggers' lift-off governs, not the ground
    config=Configuration(
        compressibility_mn_per_m3=(30.0, 80.0, 80.0, 80.0), mat_area_m2=(1.0,) * 4
    ),
    radius_m=9.0,
    boom_length_m=14.0,
    operations=(Slewing(angle_deg=90.0, speed_rad_per_s=0.15),),
    envelope=False,
)
HOLD_S = 200.0


@pytest.fixture(scope="module")
def around():  # type: ignore[no-untyped-def]
    return capacity_around(FAST_SLEW, motion_step_deg=30.0)


def _sample(angle: float, kg: float) -> MotionSample:
    return MotionSample(angle, REPLACED, kg, "lift-off", 1, (kg, kg + 10), None, None, kg, 3, 0.1)


def test_only_simulated_points_are_shown() -> None:
    band = [
        AngleLoad(0.0, 3000.0, "lift-off", 1, SAMPLE),
        AngleLoad(10.0, 2900.0, "lift-off", 1, ESTIMATE),  # kept at every case
        AngleLoad(20.0, 2950.0, "lift-off", 1, ESTIMATE),  # broke a limit: searched
        AngleLoad(30.0, 2980.0, "lift-off", 1, ESTIMATE),  # not simulated in time
    ]
    motion = [_sample(0.0, 3000.0), _sample(20.0, 2801.5), _sample(43.6, 2700.0)]
    shown = checked_band(band, {10.0: True, 20.0: False}, motion)
    assert [(a.slew_deg, a.max_load_kg, a.source) for a in shown] == [
        (0.0, 3000.0, SAMPLE),
        (10.0, 2900.0, CHECKED),
        (20.0, 2801.5, SAMPLE),
        (43.6, 2700.0, SAMPLE),  # a sample off the static angles is shown too
    ]


@pytest.mark.slow
def test_every_point_of_the_band_holds_through_a_long_hold(around) -> None:  # type: ignore[no-untyped-def]
    assert {a.source for a in around.motion_band} <= {SAMPLE, CHECKED}
    shown = {a.slew_deg for a in around.motion_band}  # nothing left out here
    assert {a.slew_deg for a in around.static_hold} <= shown and not around.warnings
    runs = []
    for a in around.motion_band:
        q = replace(FAST_SLEW, slew_start_deg=a.slew_deg)
        (case,) = box_of(q)
        cq = case_query(q, case)
        motion_s = max(p.start_s + p.duration_s for p in profiles(cq.operations, cq.config.crane))
        sc = scenario_at(cq, a.max_load_kg)
        runs.append(
            prepare(sc, duration_s=motion_s + HOLD_S, sample_dt_s=0.0, stop_on_liftoff=False)
        )
    for a, res in zip(around.motion_band, simulate_many(runs), strict=True):
        assert isinstance(res, SimulationResult), (a, res)
        lowest = res.min_support_force_n - res.monitoring_allowance_n
        assert np.all(lowest >= 0.0), (a, lowest)


@pytest.mark.slow
def test_the_band_stays_below_what_a_search_saw_fail(around) -> None:  # type: ignore[no-untyped-def]
    band = around.motion_band
    chosen = [a for a in band if a.slew_deg == 310.0] + band[1::3]  # 310 deg: the worked example
    assert chosen[0].slew_deg == 310.0
    for a in chosen:
        direct = max_load(replace(FAST_SLEW, slew_start_deg=a.slew_deg), with_nominal=False)
        failed = direct.bracket_kg[1]
        assert a.max_load_kg > 0.0
        if failed is not None:
            assert a.max_load_kg < failed, (a, direct.bracket_kg)


@pytest.mark.slow
def test_the_check_refuses_a_load_a_search_saw_fail() -> None:
    q = replace(FAST_SLEW, slew_start_deg=310.0)
    direct = max_load(q, with_nominal=False)
    safe, failed = direct.bracket_kg
    assert failed is not None
    # one call, all in one batch; a load above a case's static cap needs no simulation
    verdicts = kept_at_every_case([(q, safe), (q, failed), (q, 1e6)])
    assert verdicts == [(True, 1), (False, 1), (False, 0)]


@pytest.mark.slow
def test_checks_of_many_loads_equal_the_checks_one_by_one() -> None:
    """Over the envelope's cases: a load refused by a static cap at its first case must not
    shift the next load's caps or probes."""
    far = replace(FAST_SLEW, envelope=True, slew_start_deg=310.0)
    near = replace(far, radius_m=5.0)  # a higher strength cap than at 9 m
    asked = [(far, 1e6), (near, 5000.0), (far, 2000.0)]
    together = kept_at_every_case(asked)
    assert together == [kept_at_every_case([item])[0] for item in asked]
    assert together[0] == (False, 0)
    assert together[1][1] == len(box_of(near)) and together[2][1] == len(box_of(far)) > 1
