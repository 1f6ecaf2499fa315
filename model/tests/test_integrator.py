"""The compiled integrator alone (RK4 on a closed form), drive profiles, failures."""

from __future__ import annotations

import math

import numpy as np
import pytest

from model.configuration import Configuration
from model.errors import IntegrationError
from model.native.loader import FFI, LIB
from model.operations import Hoisting, Luffing, Profile, Slewing, profiles
from model.probe import integration_allowance_n
from model.simulation import simulate
from model.types import Scenario


@pytest.mark.parametrize("rtol", [1e-6, 1e-9])
def test_rk4_on_a_harmonic_oscillator(rtol: float) -> None:
    x, v, n = FFI.new("double *"), FFI.new("double *"), FFI.new("long *")
    omega, t_end = 2 * math.pi * 1.3, 10.0
    LIB.rk4_oscillator(omega, t_end, rtol, rtol * 1e-2, x, v, n)
    assert x[0] == pytest.approx(math.cos(omega * t_end), abs=100 * rtol)
    assert v[0] == pytest.approx(-omega * math.sin(omega * t_end), abs=100 * rtol * omega)


@pytest.mark.parametrize(
    ("travel", "speed", "ramp"), [(2.0, 0.1, 2.0), (-0.3, 0.2, 3.0), (0.05, 0.5, 1.0)]
)
def test_profile_covers_the_travel_within_its_duration(
    travel: float, speed: float, ramp: float
) -> None:
    prof = Profile(11, travel, speed, ramp, 0.5)
    d = FFI.new("Drive *")
    d.start, d.travel, d.v_max, d.t_acc, d.t_dec, d.t0 = 1.0, travel, speed, ramp, ramp, 0.5
    r, rd, rdd = FFI.new("double *"), FFI.new("double *"), FFI.new("double *")
    times = np.linspace(0.0, 0.5 + prof.duration_s + 1.0, 4001)
    pos, vel, acc = [], [], []
    for t in times:
        LIB.crane_profile(d, t, r, rd, rdd)
        pos.append(r[0])
        vel.append(rd[0])
        acc.append(rdd[0])
    assert pos[-1] == pytest.approx(1.0 + travel, abs=1e-12)
    assert max(abs(x) for x in vel) <= speed + 1e-12
    assert max(abs(a) for a in acc) <= speed / ramp + 1e-12
    # the speed integrates to the position (trapezoidal rule)
    assert np.trapezoid(vel, times) == pytest.approx(travel, rel=1e-4, abs=1e-6)
    end = 0.5 + prof.duration_s
    LIB.crane_profile(d, end + 1e-9, r, rd, rdd)
    assert abs(rd[0]) < 1e-6


def test_repeated_drive_is_refused() -> None:
    from model.crane import get_crane
    from model.errors import InputRangeError

    with pytest.raises(InputRangeError):
        profiles((Slewing(), Slewing()), get_crane())


def test_leaving_the_validated_range_is_an_error_not_a_result() -> None:
    sc = Scenario(
        config=Configuration(load_kg=1000.0),
        boom_length_m=14.0,
        elevation_deg=45.0,
        initial_sway_deg=(26.0, 0.0),  # the validated range ends at 25 deg
        operations=(Slewing(angle_deg=90.0),),
    )
    with pytest.raises(IntegrationError) as err:
        simulate(sc, stop_on_liftoff=False)
    assert "validated range" in err.value.reason and "xi_9" in err.value.reason


def test_slack_rope_lifts_the_load_off_the_ground() -> None:
    sc = Scenario(
        config=Configuration(load_kg=2000.0),
        boom_length_m=12.0,
        elevation_deg=50.0,
        operations=(Hoisting(distance_m=0.6, load_on_ground=True, slack_m=0.05),),
    )
    res = simulate(sc, sample_dt_s=0.005, stop_on_liftoff=False)
    weight = sc.config.suspended_mass_kg * 9.80665
    assert res.rope_force_n[0] == 0.0
    assert res.load_contact_force_n[0] == pytest.approx(weight, rel=1e-6)
    assert res.load_contact_force_n[-1] == 0.0  # lifted
    assert np.max(res.rope_force_n) > weight  # dynamic factor above 1
    # monitored at steps and midpoints: within 1e-4 of the densely sampled peak
    assert res.max_rope_force_n >= np.max(res.rope_force_n) * (1 - 1e-4)
    # energy bookkeeping holds with contact and drives
    bal = res.energy_balance_j
    assert np.max(np.abs(bal - bal[0])) < 1e-3 * np.max(np.abs(res.drive_work_j))


@pytest.mark.parametrize(
    ("operation", "slew_start_deg"),
    [
        (Slewing(angle_deg=90.0, speed_rad_per_s=0.2, ramp_s=0.3), 0.0),
        (Luffing(angle_deg=-8.0, speed_rad_per_s=0.05, ramp_s=0.3), 90.0),
        (Slewing(angle_deg=120.0, speed_rad_per_s=0.0675), 0.0),
    ],
)
def test_the_integration_allowance_covers_the_integration_error(
    operation: Slewing | Luffing, slew_start_deg: float
) -> None:
    """The search's support-force extremes (rtol 1e-6) lie within the integration allowance of
    a run a ten-thousand times tighter (the exact solution for this purpose)."""
    sc = Scenario(
        config=Configuration(compressibility_mn_per_m3=(50.0,) * 4, load_kg=3000.0),
        boom_length_m=14.0,
        radius_m=9.0,
        slew_start_deg=slew_start_deg,
        operations=(operation,),
    )
    search, tight = (
        simulate(sc, sample_dt_s=0.0, stop_on_liftoff=False, rtol=rtol) for rtol in (1e-6, 1e-10)
    )
    assert search.hold is not None and tight.hold is not None
    allowance = integration_allowance_n(search)
    assert 1.0 < allowance < 100.0  # N: a few kg of load, never the answer's size
    for a, b in (
        (search.min_support_force_n, tight.min_support_force_n),
        (search.max_support_force_n, tight.max_support_force_n),
        (search.hold.min_support_force_n, tight.hold.min_support_force_n),
    ):
        assert np.max(np.abs(a - b)) <= allowance


@pytest.mark.parametrize(
    "operation",
    [
        Slewing(angle_deg=90.0, speed_rad_per_s=0.2, ramp_s=0.3),
        Luffing(angle_deg=-8.0, speed_rad_per_s=0.05, ramp_s=0.3),
    ],
)
def test_the_integrator_agrees_with_an_independent_one(operation: Slewing | Luffing) -> None:
    """The support-force extremes of the compiled integrator (the search's rtol 1e-6) against
    scipy's DOP853 (another method, another step control, another code) at rtol 1e-10 on the
    same compiled right-hand side, sampled every millisecond: within the integration allowance.
    Fast motions with 0.3 s ramps excite the stiff modes that set the step."""
    from scipy.integrate import solve_ivp

    from model.layout import NY, PARAMETER_INDEX
    from model.simulation import prepare

    sc = Scenario(
        config=Configuration(compressibility_mn_per_m3=(50.0,) * 4, load_kg=3000.0),
        boom_length_m=14.0,
        radius_m=9.0,
        operations=(operation,),
    )
    ours = simulate(sc, sample_dt_s=0.0, stop_on_liftoff=False)
    job = prepare(sc, sample_dt_s=0.0, stop_on_liftoff=False).job
    p = FFI.cast("double *", FFI.from_buffer(job.p))
    dy = np.zeros(NY)
    dy_ptr = FFI.cast("double *", FFI.from_buffer(dy))

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        yc = np.ascontiguousarray(y)
        status = LIB.crane_rhs(
            t,
            FFI.cast("double *", FFI.from_buffer(yc)),
            p,
            job.drives,
            job.contact,
            dy_ptr,
            FFI.NULL,
        )
        assert status == 0
        return dy.copy()

    times = np.arange(0.0, ours.t_final_s, 1e-3)
    ref = solve_ivp(
        rhs, (0.0, ours.t_final_s), job.y0, method="DOP853", rtol=1e-10, atol=1e-12, t_eval=times
    )
    assert ref.success
    ct = [job.p[PARAMETER_INDEX[f"c_t{i}"]] for i in range(4)]  # support force c_t,i xi_i
    forces = ref.y[:4].T * np.array(ct)
    allowance = integration_allowance_n(ours)
    np.testing.assert_allclose(ours.min_support_force_n, forces.min(axis=0), rtol=0, atol=allowance)
    np.testing.assert_allclose(ours.max_support_force_n, forces.max(axis=0), rtol=0, atol=allowance)
