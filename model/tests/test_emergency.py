"""Emergency stops: the brake profile, and the worst moment never allows more load."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from model.configuration import GRAVITY_M_PER_S2, Configuration
from model.crane import get_crane
from model.emergency import EmergencyStop, state_at
from model.layout import ROPE
from model.native.loader import FFI, LIB
from model.operations import Slewing, profiles
from model.search import max_load
from model.simulation import initial_static, simulate
from model.types import LiftQuery, Scenario

SLEW = Slewing(angle_deg=120.0, speed_rad_per_s=0.1, ramp_s=2.0)


def _reference(p: object, t: float) -> tuple[float, float]:
    d = FFI.new("Drive *")
    d.start, d.travel, d.v_max, d.t0 = 0.0, p.travel, p.speed, p.start_s  # type: ignore[attr-defined]
    d.t_acc = p.ramp_s  # type: ignore[attr-defined]
    d.t_dec = p.stop_ramp_s or p.ramp_s  # type: ignore[attr-defined]
    r, rd, rdd = FFI.new("double *"), FFI.new("double *"), FFI.new("double *")
    LIB.crane_profile(d, t, r, rd, rdd)
    return float(r[0]), float(rd[0])


@pytest.mark.parametrize("at_s", [1.0, 8.0])  # while accelerating, at full speed
def test_the_brake_stops_the_reference_within_its_ramp(at_s: float) -> None:
    crane = get_crane()
    plain = profiles((SLEW,), crane)[0]
    braked = profiles((replace(SLEW, emergency_stop=EmergencyStop(at_s, 0.2)),), crane)[0]
    covered, speed = state_at(plain, at_s)
    # up to the stop the braked reference follows the planned one, then stops within 0.2 s
    for t in np.linspace(0.0, at_s, 7):
        assert _reference(braked, float(t))[0] == pytest.approx(
            _reference(plain, float(t))[0], abs=1e-9
        )
    r_end, v_end = _reference(braked, at_s + 0.2 + 1e-9)
    assert v_end == pytest.approx(0.0, abs=1e-9)
    assert r_end == pytest.approx(covered + 0.5 * speed * 0.2, rel=1e-9)
    assert braked.duration_s == pytest.approx(at_s + 0.2, rel=1e-9)


def test_a_hard_stop_leaves_the_load_swinging_with_its_kinetic_energy() -> None:
    """Closed form: ramps of one sway period leave (almost) no sway; a brake stop far shorter
    than the period leaves the load its kinetic energy 1/2 m (R omega)^2 as sway."""
    cfg = Configuration(
        compressibility_mn_per_m3=(50.0,) * 4, mat_area_m2=(1.0,) * 4, load_kg=2000.0
    )
    base = Scenario(config=cfg, boom_length_m=14.0, radius_m=9.0, elevation_deg=None)
    rope = initial_static(base).q[ROPE]
    period = 2 * math.pi * math.sqrt(rope / GRAVITY_M_PER_S2)
    gentle = Slewing(angle_deg=120.0, speed_rad_per_s=0.1, ramp_s=period)
    braked = replace(gentle, emergency_stop=EmergencyStop(12.0, 0.2))
    energy = []
    for op in (gentle, braked):
        sc = replace(base, operations=(op,))
        res = simulate(sc, duration_s=45.0, sample_dt_s=0.0, stop_on_liftoff=False)
        assert res.hold is not None
        energy.append(res.hold.energy_j)
    kinetic = 0.5 * cfg.suspended_mass_kg * (9.0 * 0.1) ** 2
    assert energy[0] < 0.1 * kinetic
    assert energy[1] == pytest.approx(kinetic, rel=0.3)


@pytest.mark.slow
def test_a_stop_at_the_worst_moment_never_allows_more() -> None:
    base = LiftQuery(
        config=Configuration(compressibility_mn_per_m3=(50.0,) * 4, mat_area_m2=(1.0,) * 4),
        radius_m=10.0,
        boom_length_m=14.0,
        operations=(SLEW,),
        slew_start_deg=0.0,
        envelope=False,
    )
    plain = max_load(base)
    stop = replace(SLEW, emergency_stop=EmergencyStop(None, 0.2))
    worst = max_load(replace(base, operations=(stop,)))
    assert worst.max_load_kg <= plain.max_load_kg
    assert any("emergency stop" in c.case.label for c in worst.cases)
    assert worst.governing_case is not None
