"""The hold after the motion: the answer stays valid however long the load is held."""

from __future__ import annotations

import numpy as np
import pytest

from model.configuration import Configuration
from model.errors import IntegrationError
from model.operations import Luffing, Operation, Slewing, Static, profiles
from model.probe import scenario_at
from model.search import max_load
from model.simulation import simulate
from model.types import LiftQuery, Scenario

HOLD_S = 200.0

OPERATIONS: dict[str, tuple[Operation, ...]] = {
    # issue 7's worked example: it overstated by 11 % with a run-out of 1.5 sway periods
    "fast slew 90 deg": (Slewing(angle_deg=90.0, speed_rad_per_s=0.2, ramp_s=0.3),),
    "paper slew 120 deg": (Slewing(angle_deg=120.0, speed_rad_per_s=0.0675),),
    "slow slew 60 deg": (Slewing(angle_deg=60.0, speed_rad_per_s=0.03, ramp_s=4.0),),
    "fast luff down": (Luffing(angle_deg=-8.0, speed_rad_per_s=0.05, ramp_s=0.3),),
    "slew and luff": (
        Slewing(angle_deg=90.0, speed_rad_per_s=0.1, ramp_s=0.5),
        Luffing(angle_deg=-5.0, speed_rad_per_s=0.03, ramp_s=0.5, start_s=2.0),
    ),
}


def _held(q: LiftQuery, load_kg: float, hold_s: float) -> np.ndarray:
    """Smallest support force (N, safe side of the monitoring allowance) with a long hold."""
    sc = scenario_at(q, load_kg)  # the scenario the search's probes simulate
    motion = max(p.start_s + p.duration_s for p in profiles(q.operations, q.config.crane))
    res = simulate(sc, duration_s=motion + hold_s, sample_dt_s=0.0, stop_on_liftoff=False)
    return np.asarray(res.min_support_force_n - res.monitoring_allowance_n)


# Where each motion starts (deg from over the rear): over the side, where lift-off governs
# rather than the strength table.
START_DEG = {"slow slew 60 deg": 60.0, "fast luff down": 90.0}


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(OPERATIONS))
def test_answer_holds_for_200_s_after_the_motion(name: str) -> None:
    q = LiftQuery(
        bearing_limit=False,
        config=Configuration(compressibility_mn_per_m3=(50.0, 50.0, 50.0, 50.0)),
        radius_m=9.0,
        boom_length_m=14.0,
        operations=OPERATIONS[name],
        envelope=False,
        slew_start_deg=START_DEG.get(name, 0.0),
    )
    a = max_load(q)
    assert a.limit == "lift-off"
    assert np.all(_held(q, a.max_load_kg, HOLD_S) >= 0.0)
    assert np.all(np.array(a.hold_min_support_force_n) >= 0.0)


def test_worked_example_no_longer_overstates() -> None:
    """Issue 7: 4229 kg answered, S1 lifted at 46 s of hold; 3808 kg held 150 s."""
    q = LiftQuery(
        bearing_limit=False,
        config=Configuration(compressibility_mn_per_m3=(50.0, 50.0, 50.0, 50.0)),
        radius_m=9.0,
        boom_length_m=14.0,
        operations=OPERATIONS["fast slew 90 deg"],
        envelope=False,
    )
    a = max_load(q)
    assert 0.75 * 3808.0 < a.max_load_kg <= 3808.0


def _free_sway(sway_deg: tuple[float, float]) -> Scenario:
    """2.5 t held still at 8 m, released at a sway [in the luffing plane, across it], no damping."""
    cfg = Configuration(compressibility_mn_per_m3=(60.0,) * 4, damping=False)
    return Scenario(
        config=cfg.with_(load_kg=2500.0),
        boom_length_m=14.0,
        radius_m=8.0,
        elevation_deg=None,
        slew_start_deg=45.0,
        operations=(Static(),),
        initial_sway_deg=sway_deg,
    )


def test_bound_contains_an_undamped_free_sway_and_is_not_loose() -> None:
    """A load released at a sway in both planes, no damping: the swing plane turns and the
    radial and tangential components beat. The bound at t = 5 s must contain every later
    support force of a 300 s run and not exceed the largest swing seen by more than 60 %."""
    sc = _free_sway((2.0, 1.5))
    short = simulate(sc, duration_s=5.0, sample_dt_s=0.0, stop_on_liftoff=False)
    long = simulate(sc, duration_s=300.0, sample_dt_s=0.05, stop_on_liftoff=False)
    assert short.hold is not None
    bound = short.hold.min_support_force_n
    rest = short.hold.rest_support_force_n
    seen = long.support_forces_n.min(axis=0)
    assert np.all(seen >= bound)
    assert np.all(rest - bound <= 1.6 * (rest - seen))
    # energy is conserved without damping: the bound is the same an hour later
    assert long.hold is not None
    assert long.hold.energy_j == pytest.approx(short.hold.energy_j, rel=0.02)


@pytest.mark.parametrize(("sway_deg", "leaves"), [((10.0, 10.0), False), ((18.0, 18.0), True)])
def test_a_hold_that_may_swing_past_the_validated_range_is_no_evidence(
    sway_deg: tuple[float, float], leaves: bool
) -> None:
    """A load released at 18 deg in both planes: its swing plane turns and the undamped sway can
    reach about sqrt(18^2 + 18^2) = 25.5 deg in one plane, past the validated 25 deg; at
    10 + 10 deg it stays within 14 deg. The bound says so, and a probe never counts it safe."""
    sc = _free_sway(sway_deg)
    res = simulate(sc, duration_s=5.0, sample_dt_s=0.0, stop_on_liftoff=False)
    assert res.hold is not None
    words = res.hold.leaves_range
    assert (words is not None) == leaves
    if words is not None:
        assert "xi_9" in words or "xi_10" in words


def test_an_answer_whose_hold_may_swing_past_the_range_is_an_error() -> None:
    """Found by a randomised long-hold sweep: 347.9 kg was answered for a fast slew and luff at
    11.8 m, and a 200 s hold then swung the load past 25 deg at t = 20 s. Now no load passes."""
    q = LiftQuery(
        config=Configuration(compressibility_mn_per_m3=(80.0, 15.0, 30.0, 15.0)),
        radius_m=11.8,
        boom_length_m=17.0,
        operations=(
            Slewing(angle_deg=90.0, speed_rad_per_s=0.25, ramp_s=1.0),
            Luffing(angle_deg=-4.0, speed_rad_per_s=0.02, ramp_s=0.5, start_s=1.0),
        ),
        bearing_limit=False,
        envelope=False,
    )
    with pytest.raises(IntegrationError) as failed:
        max_load(q)
    assert "during the hold" in failed.value.reason


def test_the_bound_does_not_depend_on_when_the_run_ends() -> None:
    """Linearised about the rest state, the bound evaluated at different end times of one run
    (different phases of the sway) moves by less than its 5 % nonlinearity allowance of the
    swing, and never above the smallest force seen after 40 s. Evaluated about the
    swinging end state it moved by 6.6 %."""
    sc = Scenario(
        config=Configuration(
            compressibility_mn_per_m3=(30.0, 80.0, 80.0, 80.0), mat_area_m2=(1.0,) * 4
        ).with_(load_kg=2200.0),
        boom_length_m=14.0,
        radius_m=9.0,
        operations=(Slewing(angle_deg=120.0, speed_rad_per_s=0.0675),),
    )
    runs = [
        simulate(sc, duration_s=d, sample_dt_s=0.0, stop_on_liftoff=False)
        for d in (40.0, 45.0, 50.0, 60.0, 80.0, 120.0)
    ]
    bounds = np.array([r.hold.min_support_force_n for r in runs if r.hold is not None])
    rest = runs[0].hold.rest_support_force_n if runs[0].hold is not None else None
    assert rest is not None and len(bounds) == len(runs)
    swing = rest - bounds.min(axis=0)
    assert np.all(bounds.max(axis=0) - bounds.min(axis=0) <= 0.05 * swing)
    sampled = simulate(sc, duration_s=120.0, sample_dt_s=0.02, stop_on_liftoff=False)
    held = sampled.support_forces_n[sampled.time_s >= 40.0].min(axis=0)  # after the run-out
    assert np.all(bounds.max(axis=0) <= held)
