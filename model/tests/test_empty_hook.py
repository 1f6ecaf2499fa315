"""A crane that cannot stand with an empty hook is given no load, even where a load would help.

Every lift starts and ends with an empty hook. Static support forces are affine in the load, so
a load that relieves an overloaded pad (the counterweight's side) or presses down a support that
lifts backwards (the boom's side) can pass a check at that load while the crane, unloaded, sinks
or tips. Found by a random search over queries: the envelope answered 5577 kg where its nominal
answer was 0 (the ground under S2 and S3 cannot bear the unloaded crane in half the cases).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from model.configuration import Configuration
from model.empty_hook import empty_hook_forces_n, empty_hook_poses, stands_empty_hook
from model.envelope import case_query, nominal_case
from model.operations import Luffing, Slewing
from model.probe import allowable_kpa, bearing_capacity_n, peak_support_force_n, probe_many
from model.search import box_of, kept_at_every_case, max_load
from model.static_limits import slew_angles_deg, static_limits_of
from model.types import LiftQuery, Reserve

# Soft ground under S2 and S3 (10 MN/m^3, about 85 kPa allowable), the boom over the left side
SOFT_RIGHT = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(48.8, 129.0, 10.2, 10.0), mat_area_m2=(0.5, 0.5, 0.5, 1.0)
    ),
    radius_m=4.22,
    boom_length_m=16.6,
    operations=(Luffing(angle_deg=-5.65),),
    slew_start_deg=-90.0,
)
# The boom over the rear at a short radius with a 55 kN reserve: the rear supports S1 and S2
# carry about 50.9 kN unloaded (below the reserve) and 6.4 N more per kg of load.
BACKWARDS = LiftQuery(
    config=Configuration(compressibility_mn_per_m3=(50.0,) * 4, mat_area_m2=(1.0,) * 4),
    radius_m=4.0,
    boom_length_m=10.0,
    operations=(Slewing(angle_deg=20.0),),
    reserve=Reserve(force_n=55_000.0),
    envelope=False,
)


def test_the_soft_ground_example_has_cases_that_cannot_stand_unloaded() -> None:
    """The premise, from the statics alone: some cases of the box sink unloaded, some do not."""
    verdicts = [
        stands_empty_hook(cq, empty_hook_forces_n(cq))
        for cq in (case_query(SOFT_RIGHT, c) for c in box_of(SOFT_RIGHT))
    ]
    assert any(verdicts) and not all(verdicts)


@pytest.mark.slow
def test_the_envelope_never_answers_above_the_nominal_where_the_crane_sinks_unloaded() -> None:
    answer = max_load(SOFT_RIGHT)
    assert answer.nominal_max_load_kg is not None
    assert answer.max_load_kg <= answer.nominal_max_load_kg
    assert answer.max_load_kg == 0.0
    assert answer.limit == "ground-bearing"
    governing = case_query(SOFT_RIGHT, answer.governing_case)  # type: ignore[arg-type]
    assert not stands_empty_hook(governing, empty_hook_forces_n(governing))


@pytest.mark.slow
def test_a_check_at_a_load_never_clears_a_case_that_sinks_unloaded() -> None:
    """5577 kg kept every support down and every pad within its bearing at every case; the
    cases that sink unloaded make it not kept."""
    ((kept, _),) = kept_at_every_case([(SOFT_RIGHT, 5577.0)])
    assert not kept


def test_a_support_below_the_reserve_unloaded_is_a_static_lift_off_at_no_load() -> None:
    forces = empty_hook_forces_n(BACKWARDS)
    assert np.all(forces[:, 1:3] < BACKWARDS.reserve.force_n)  # the premise: S1, S2 unloaded
    limits, sweep = static_limits_of(BACKWARDS)
    # a load raises S1 and S2 (positive slope): the old affine rule saw no lift-off there
    assert np.all(sweep.slope_n_per_kg[:, 1:3] > 0)
    assert limits.lift_off_kg == 0.0
    assert limits.lift_off_support in (1, 2)


@pytest.mark.parametrize("start_kg", [None, 3000.0])
def test_the_static_evidence_answers_no_load_whatever_the_hint(start_kg: float | None) -> None:
    """A hint (a neighbour's answer) would start the search at a load that presses S1 and S2
    above the reserve and keeps everything; the crane tips backwards unloaded. The statics
    decide it, before any simulation (which, on a fast slew, may not even integrate with the
    empty hook), and the answer says which support, where, and by how much."""
    answer = max_load(BACKWARDS, start_kg=start_kg)
    assert answer.max_load_kg == 0.0
    assert answer.limit == "unstable"
    assert answer.simulations == 0 and answer.probes == []
    (reason,) = answer.warnings
    worst = empty_hook_forces_n(BACKWARDS)[:, 1:3].min() / 1e3
    assert "with an empty hook at slew angle" in reason and f"{worst:.1f} kN" in reason
    assert "below the reserve 55.0 kN" in reason
    nominal = case_query(BACKWARDS, nominal_case(BACKWARDS, (50.0,) * 4))
    assert stands_empty_hook(nominal, empty_hook_forces_n(nominal)) is False


# Luffing up 8 deg with the boom over the left: the pads under S2 and S3 (15 MN/m^3, 0.5 m2
# mats) bear the unloaded crane at the start (S3 at 0.99 of its allowable) but not at the end,
# where the boom is steeper (1.02); the load relieves them all the way.
LUFF_UP = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(48.8, 129.0, 15.0, 15.0), mat_area_m2=(0.5,) * 4
    ),
    radius_m=6.0,
    boom_length_m=12.0,
    operations=(Luffing(angle_deg=8.0),),
    slew_start_deg=-90.0,
    envelope=False,
)


@pytest.mark.slow
def test_the_empty_hook_where_a_luff_sets_the_load_down() -> None:
    forces = empty_hook_forces_n(LUFF_UP)
    # the start's sweep (one slew angle, sampled at both ends), then the end of the luff
    assert stands_empty_hook(LUFF_UP, forces[:-1])  # the premise: the start pose bears it
    assert not stands_empty_hook(LUFF_UP, forces)
    answer = max_load(LUFF_UP)
    assert answer.max_load_kg == 0.0
    assert answer.limit == "ground-bearing"
    # the advised mats (rounded up to 0.01 m2, as the page shows them) bear the empty hook too:
    # sized at the load alone, which relieves S3, they left it overloaded at the luff's end
    mats = tuple(
        max(now, math.ceil(need * 100) / 100)
        for now, need in zip(LUFF_UP.config.pad_areas_m2(), answer.mat_area_needed_m2, strict=True)
    )
    on_mats = replace(LUFF_UP, config=LUFF_UP.config.with_(mat_area_m2=mats))
    assert stands_empty_hook(on_mats, empty_hook_forces_n(on_mats))
    assert max_load(on_mats).max_load_kg > 0.0


# Slewing 50 deg from the left towards the front while luffing up 8 deg, S3 on a 0.51 m2 mat:
# with an empty hook at the luff's end elevation S3 bears 1.0045 of its allowable at the
# start's slew angle and 0.9987 at the end's; at the start elevation at most 0.967.
SLEW_AND_LUFF = replace(
    LUFF_UP,
    config=LUFF_UP.config.with_(mat_area_m2=(0.5, 0.5, 0.5, 0.51)),
    operations=(Slewing(angle_deg=50.0), Luffing(angle_deg=8.0)),
)


@pytest.mark.slow
def test_the_empty_hook_at_the_end_elevation_along_the_whole_slew() -> None:
    """The load is set down at the end pose; the crane then slews back empty along the path."""
    forces, where = empty_hook_poses(SLEW_AND_LUFF)
    angles = len(slew_angles_deg(SLEW_AND_LUFF.operations, SLEW_AND_LUFF.slew_start_deg))
    use = forces[:, 3] / bearing_capacity_n(SLEW_AND_LUFF)[3]
    assert np.all(use[:angles] < 1.0) and use[-1] < 1.0  # the premise: what was checked before
    assert use[angles] > 1.0 and where[angles] == "at the end of the motion, slew angle -90 deg"
    answer = max_load(SLEW_AND_LUFF)
    assert answer.max_load_kg == 0.0
    assert answer.limit == "ground-bearing"
    assert "at the end of the motion, slew angle -90 deg, the pad under S3" in answer.warnings[0]


@pytest.mark.slow
def test_mats_at_the_lift_off_answer_come_from_every_case_simulated_there() -> None:
    """The advice at the lift-off answer reuses the checks that kept it (one simulation per
    case fewer); each case simulated afresh at that load, bearing off, gives the same peaks."""
    answer = max_load(SOFT_RIGHT)
    target = answer.lift_off_only_max_load_kg
    assert target is not None and answer.mat_area_load_kg == target
    frees = [replace(case_query(SOFT_RIGHT, c), bearing_limit=False) for c in box_of(SOFT_RIGHT)]
    peaks = np.array(
        [
            peak_support_force_n(p.result) / (allowable_kpa(f) * 1e3)
            for f, p in zip(frees, probe_many([(f, target) for f in frees]), strict=True)
            if p.result is not None
        ]
    )
    assert len(peaks) == len(frees)
    needed = np.array(answer.mat_area_needed_m2)
    assert np.all(peaks.max(axis=0) <= needed)
    # S0 and S1 (firm ground, the load on the other side) are sized by the simulations alone
    assert list(peaks.max(axis=0)[:2]) == list(needed[:2])
