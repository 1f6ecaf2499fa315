"""The maximum-load search: bracket honesty, statics, monotonicity, symmetry, edge cases."""

from __future__ import annotations

import itertools
import math
from dataclasses import replace

import numpy as np
import pytest

from model.bracket import probe, search_case, search_case_checked
from model.configuration import Configuration
from model.errors import IntegrationError
from model.operations import Luffing, Slewing, Static
from model.probe import integration_allowance_n
from model.search import max_load
from model.simulation import initial_static
from model.static_limits import slew_angles_deg, static_liftoff, sweep
from model.tests import rigid_body_reference
from model.types import LiftQuery, Reserve, Scenario

SLEW = (Slewing(angle_deg=120.0, speed_rad_per_s=0.0675),)


@pytest.fixture(scope="module")
def paper_answer():  # type: ignore[no-untyped-def]
    q = LiftQuery(
        bearing_limit=False,
        config=Configuration(),
        radius_m=9.0,
        boom_length_m=14.0,
        operations=SLEW,
        envelope=False,
    )
    return q, max_load(q)


def test_bracket_is_honest(paper_answer) -> None:  # type: ignore[no-untyped-def]
    q, a = paper_answer
    assert a.limit == "lift-off"
    low, high = a.bracket_kg
    assert low == a.max_load_kg
    assert high is not None and high - low <= max(10.0, 0.005 * low)
    at_answer = probe(q, a.max_load_kg)
    assert at_answer.permitted and at_answer.result is not None
    assert np.all(at_answer.result.min_support_force_n >= 0.0)
    assert at_answer.result.hold is not None
    assert np.all(at_answer.result.hold.min_support_force_n >= 0.0)
    above = probe(q, high)
    assert not above.permitted
    assert above.result is not None and above.result.hold is not None
    # the upper end lifts a support during the motion or, by the bound, during the hold after
    # it, on the safe side of the monitoring and integration allowances (model.probe)
    res = above.result
    assert res.hold is not None
    numerical = integration_allowance_n(res)
    during = res.min_support_force_n - res.monitoring_allowance_n - numerical
    worst = np.minimum(during, res.hold.min_support_force_n - numerical)
    assert np.min(worst) < 0.0
    assert above.margin_n is not None and above.margin_n == pytest.approx(np.min(worst))
    assert a.governing_support_name == "rear-left"
    assert a.simulations <= 12


def test_a_probe_stopped_at_lift_off_agrees_with_the_full_run(paper_answer) -> None:  # type: ignore[no-untyped-def]
    """A closing probe ends at the first lift-off: never permitted, shorter, and its margin is
    an upper bound of the full run's (the full run can only fall further)."""
    q, a = paper_answer
    load = a.max_load_kg * 1.3
    full, stopped = probe(q, load), probe(q, load, stop_at_liftoff=True)
    assert not full.permitted and not stopped.permitted
    assert full.result is not None and stopped.result is not None
    assert stopped.result.t_final_s < full.result.t_final_s
    assert (
        stopped.limit == "lift-off" and stopped.margin_n is not None and full.margin_n is not None
    )
    assert full.margin_n <= stopped.margin_n <= 0.0
    held = probe(q, a.max_load_kg, stop_at_liftoff=True)  # nothing lifts: the whole run
    assert held.permitted and held.result is not None and held.result.hold is not None


@pytest.mark.parametrize("factor", [0.5, 1.0, 1.6])
def test_a_start_hint_moves_where_the_search_starts_not_the_answer(paper_answer, factor) -> None:  # type: ignore[no-untyped-def]
    """A neighbour's answer as the start (capacity around the crane): the answer is still a
    bracketed search, so it lies within one bracket tolerance of the unhinted answer, and it
    was simulated at its load."""
    q, a = paper_answer
    hinted = max_load(q, start_kg=factor * a.max_load_kg, with_nominal=False)
    low, high = hinted.bracket_kg
    assert high is not None and low == hinted.max_load_kg
    assert abs(hinted.max_load_kg - a.max_load_kg) <= max(10.0, 0.005 * a.max_load_kg)
    assert any(load == low and ok for load, ok, _ in hinted.probes)
    assert hinted.nominal_max_load_kg is None


def test_a_good_hint_closes_the_bracket_in_its_first_round(paper_answer) -> None:  # type: ignore[no-untyped-def]
    """A hint (a neighbouring answer) is probed with the load a bracket's width above it, side
    by side: where the hint holds and that load does not, the search ends after one round of
    two simulations, with the hint as the answer."""
    q, a = paper_answer
    hinted = search_case(q, start_kg=a.max_load_kg)
    assert hinted.max_load_kg == a.max_load_kg
    assert hinted.simulations == 2
    low, high = hinted.bracket_kg
    assert high is not None and high - low <= max(10.0, 0.005 * low)


def test_a_motion_that_leaves_the_validated_range_at_any_load_is_an_error_with_its_time() -> None:
    """Slewing at 0.25 rad/s with 0.3 s ramps at 12.8 m swings even the empty hook beyond the
    validated 25 deg: no answer, an error naming the coordinate and when it left the range."""
    q = LiftQuery(
        config=Configuration(compressibility_mn_per_m3=(15.0, 150.0, 50.0, 150.0)),
        radius_m=12.8,
        boom_length_m=17.0,
        operations=(
            Slewing(angle_deg=90.0, speed_rad_per_s=0.25, ramp_s=0.3),
            Luffing(angle_deg=-4.0, speed_rad_per_s=0.02, ramp_s=0.5, start_s=1.0),
        ),
        envelope=False,
        bearing_limit=False,
    )
    with pytest.raises(IntegrationError) as failed:
        max_load(q)
    assert "validated range" in failed.value.reason and "xi_9" in failed.value.reason
    assert 1.0 < failed.value.t_s < 20.0  # when the sway left the range, not t = 0


@pytest.mark.parametrize("hint", [math.nan, math.inf, 0.0, -5.0])
def test_a_hint_that_is_no_load_is_ignored(paper_answer, hint: float) -> None:  # type: ignore[no-untyped-def]
    q, a = paper_answer
    assert max_load(q, start_kg=hint).probes == a.probes  # the search as without a hint


def test_reserve_lowers_the_answer(paper_answer) -> None:  # type: ignore[no-untyped-def]
    q, a = paper_answer
    with_reserve = max_load(replace(q, reserve=Reserve(force_n=5000.0)))
    assert with_reserve.max_load_kg < a.max_load_kg
    assert min(with_reserve.min_support_force_n) >= 5000.0


def test_slow_operation_approaches_the_static_limit() -> None:
    slow = (Slewing(angle_deg=30.0, speed_rad_per_s=0.01, ramp_s=25.0),)
    q = LiftQuery(
        bearing_limit=False,
        config=Configuration(damping=True),
        radius_m=9.0,
        boom_length_m=14.0,
        operations=slow,
        slew_start_deg=75.0,
    )
    a = max_load(q)
    assert a.max_load_kg == pytest.approx(a.static_limits.lift_off_kg, rel=0.01)
    assert a.max_load_kg <= a.static_limits.lift_off_kg * 1.001


def test_static_liftoff_of_model_II_matches_rigid_body_statics() -> None:
    """Support forces from generalized gravity forces written by hand (no derivation)."""
    cfg = Configuration(compressibility_mn_per_m3=(40.0, 60.0, 80.0, 100.0))
    radius, boom, slew = 9.0, 14.0, 135.0
    forces = []
    loads = (0.0, 2000.0)
    for load in loads:
        c = cfg.with_(load_kg=load)
        st = initial_static(
            Scenario(
                config=c, boom_length_m=boom, radius_m=radius, slew_start_deg=slew, variant="II"
            )
        )
        forces.append(rigid_body_reference.support_forces_n(c, st.q, math.radians(slew)))
        np.testing.assert_allclose(forces[-1], st.support_forces_n, rtol=1e-3)
    slope = (forces[1] - forces[0]) / (loads[1] - loads[0])
    reference_lift = float(np.min(np.where(slope < 0, -forces[0] / slope, np.inf)))
    angles = slew_angles_deg((Static(),), slew)
    ours, _, _ = static_liftoff(cfg, radius, boom, sweep(cfg, radius, boom, angles), 0.0)
    assert ours == pytest.approx(reference_lift, rel=0.01)


def test_max_load_does_not_rise_with_radius() -> None:
    base = LiftQuery(
        bearing_limit=False,
        config=Configuration(),
        boom_length_m=14.0,
        operations=(Slewing(angle_deg=45.0, speed_rad_per_s=0.1),),
        slew_start_deg=45,
    )
    loads = [max_load(replace(base, radius_m=r)).max_load_kg for r in (6.0, 8.0, 10.0, 12.0)]
    assert all(a >= b for a, b in itertools.pairwise(loads)), loads


def test_mirrored_slewing_gives_the_same_answer() -> None:
    base = LiftQuery(config=Configuration(), radius_m=10.0, boom_length_m=14.0, bearing_limit=False)
    right = max_load(replace(base, operations=(Slewing(angle_deg=90.0),)))
    left = max_load(replace(base, operations=(Slewing(angle_deg=-90.0),)))
    assert right.max_load_kg == pytest.approx(
        left.max_load_kg, abs=max(10.0, 0.005 * right.max_load_kg)
    )
    assert {right.governing_support_name, left.governing_support_name} == {
        "rear-left",
        "rear-right",
    }


def test_unstable_configuration_is_reported() -> None:
    q = LiftQuery(
        bearing_limit=False,
        config=Configuration(support="tyres"),
        radius_m=18.0,
        boom_length_m=21.0,
        slew_start_deg=90.0,
    )
    a = max_load(q)
    assert a.limit == "unstable" and a.max_load_kg == 0.0
    assert "unstable" in a.message


def test_capacity_governs_at_short_radius() -> None:
    q = LiftQuery(
        bearing_limit=False,
        config=Configuration(compressibility_mn_per_m3=(100.0,) * 4),
        radius_m=2.9,
        boom_length_m=8.5,
    )
    a = max_load(q)
    assert a.limit == "capacity"
    assert a.max_load_kg == pytest.approx(16000.0)


def test_a_known_safe_probe_is_evidence_and_is_not_simulated_again(paper_answer) -> None:  # type: ignore[no-untyped-def]
    """A check of a load at this case run before (a trial of the envelope) is the same
    simulation as the search's own: the search goes on from it, counts only its own runs and
    hands back its check at the answer."""
    q, a = paper_answer
    known = probe(q, a.max_load_kg, stop_at_liftoff=True)
    assert known.permitted
    seeded, check = search_case_checked(q, known=[known])
    loads = [load for load, _, _ in seeded.probes]
    assert loads.count(a.max_load_kg) == 1  # the known one, not run again
    assert seeded.simulations == len(loads) - 1
    assert a.max_load_kg <= seeded.max_load_kg <= a.max_load_kg + max(10.0, 0.005 * a.max_load_kg)
    assert check is not None and check.permitted and check.load_kg == seeded.max_load_kg
    assert seeded.bracket_kg[1] is not None
    assert not probe(q, seeded.bracket_kg[1], stop_at_liftoff=True).permitted


def test_a_known_failure_bounds_the_search_from_above(paper_answer) -> None:  # type: ignore[no-untyped-def]
    """A check that lifted (stopped at its lift-off: its margin says little) bounds the
    answer from above; the search's start still runs below it."""
    q, a = paper_answer
    lifted = probe(q, round(1.05 * a.max_load_kg, 1), stop_at_liftoff=True)
    assert not lifted.permitted
    seeded, check = search_case_checked(q, known=[lifted])
    assert seeded.max_load_kg < lifted.load_kg
    assert abs(seeded.max_load_kg - a.max_load_kg) <= max(10.0, 0.005 * a.max_load_kg)
    assert [load for load, _, _ in seeded.probes].count(lifted.load_kg) == 1
    assert check is not None and check.load_kg == seeded.max_load_kg


def test_a_known_load_above_the_cap_is_no_evidence() -> None:
    """A safe check above the crane's capacity (from another case's answer) never lifts the
    answer above the cap."""
    q = LiftQuery(
        bearing_limit=False,
        config=Configuration(compressibility_mn_per_m3=(100.0,) * 4),
        radius_m=2.9,
        boom_length_m=8.5,
        envelope=False,
    )
    # a load above the capacity cannot be simulated: a safe check below it, moved above
    above = replace(probe(q, 15000.0, stop_at_liftoff=True), load_kg=16500.0)
    assert above.permitted
    seeded, _ = search_case_checked(q, known=[above])
    assert seeded.limit == "capacity" and seeded.max_load_kg == pytest.approx(16000.0)
    assert 16500.0 not in [load for load, _, _ in seeded.probes]


def test_pad_pressure_and_allowable_warning(paper_answer) -> None:  # type: ignore[no-untyped-def]
    q, a = paper_answer
    area = math.pi * 0.40**2 / 4
    np.testing.assert_allclose(a.pad_pressure_kpa, np.array(a.peak_support_force_n) / area / 1e3)
    soft = max_load(replace(q, ground_allowable_kpa=98.0))
    assert any("exceeds the allowable 98 kPa" in w for w in soft.warnings)
