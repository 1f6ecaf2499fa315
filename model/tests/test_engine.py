"""drive_law "engine": the motor characteristic minus friction drives (model/engine.py)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from model.configuration import Configuration
from model.crane import get_crane
from model.emergency import EmergencyStop
from model.engine import FRICTION_SPEED_FRACTION
from model.errors import InputRangeError
from model.evaluate import mass_forcing
from model.layout import SLEW, N
from model.operations import Driving, Hoisting, Luffing, Operation, Slewing, Telescoping, profiles
from model.probe import scenario_at
from model.search import max_load
from model.simulation import SimulationResult, simulate
from model.types import LiftQuery, Scenario

SLEW_ANGLE_DEG = 90.0


def _slew(crane_changes: dict[str, float], variant: str, load_kg: float) -> Scenario:
    crane = get_crane().with_values(**crane_changes)
    return Scenario(
        config=Configuration(load_kg=load_kg, crane=crane, compressibility_mn_per_m3=(100.0,) * 4),
        elevation_deg=45.0,
        operations=(Slewing(angle_deg=SLEW_ANGLE_DEG, drive_law="engine"),),
        variant=variant,
    )


def _inertia(sc: Scenario, res: SimulationResult) -> float:
    p = sc.config.parameter_vector(suspended=True, boom_length_m=sc.boom_length_m)
    mass, _ = mass_forcing(res.static.q, np.zeros(N), p)
    return float(mass[SLEW, SLEW])


def _before_release(res: SimulationResult, travel_rad: float) -> np.ndarray:
    return np.asarray(res.q[:, SLEW] - res.q[0, SLEW] < travel_rad - 1e-3)


def test_slew_reaches_the_no_load_speed_with_the_characteristics_time_constant() -> None:
    """Rigid crane on stiff ground, no load, no friction, no start-up: J omega' = M_s (1 -
    omega / omega_0), so omega = omega_0 (1 - exp(-t / tau)) with tau = J omega_0 / M_s."""
    sc = _slew({"slewing_engine_friction_n_m": 0.0, "slewing_engine_startup_s": 0.0}, "II", 0.0)
    engine = profiles(sc.operations, sc.config.crane)[0].engine
    assert engine is not None
    res = simulate(sc, sample_dt_s=0.005)
    tau = _inertia(sc, res) * engine.no_load_speed / engine.stall
    t, u = res.time_s, res.u[:, SLEW]
    w0 = engine.no_load_speed
    # the speed at one and three time constants (the ground's rocking decays within 0.3 s)
    for k, expected in ((1.0, 1 - math.exp(-1.0)), (3.0, 1 - math.exp(-3.0))):
        assert np.interp(k * tau, t, u) == pytest.approx(w0 * expected, rel=0.01)
    # the lag behind the no-load speed, integral of (omega_0 - omega) dt = omega_0 tau
    window = t <= 10 * tau
    lag = np.trapezoid(w0 - u[window], t[window])
    assert lag == pytest.approx(w0 * tau, rel=0.02)
    # asymptotically the no-load speed, never beyond it by more than the ground's tilt allows
    late = (t > 10 * tau) & _before_release(res, math.radians(SLEW_ANGLE_DEG))
    assert np.all(np.abs(u[late] / w0 - 1.0) < 0.01)


def test_drive_work_minus_friction_is_the_change_of_energy() -> None:
    """All elastic coordinates, 3 t, with friction and start-up: over the motor-driven phase the
    motor's work minus the friction's work (and the holding torque's, zero on level ground)
    equals the change of kinetic and potential energy plus what the structure dissipated. The
    other drives are rigid (no work at rest): a servo's spring energy is not in E_p."""
    sc = _slew({}, "rigid-drives", 3000.0)
    pr = profiles(sc.operations, sc.config.crane)[0]
    e = pr.engine
    assert e is not None
    res = simulate(sc, sample_dt_s=0.002)
    t, u = res.time_s, res.u[:, SLEW]
    phase = _before_release(res, math.radians(SLEW_ANGLE_DEG))
    t, u = t[phase], u[phase]
    lam = np.minimum(1.0, t / e.startup_s)
    motor = (lam * e.stall - e.stall / e.no_load_speed * u) * u
    friction = e.friction * np.tanh(u / (FRICTION_SPEED_FRACTION * e.no_load_speed)) * u
    base = float(res.static.hold[SLEW]) * u
    w_motor = np.trapezoid(motor, t)
    w_friction = np.trapezoid(friction, t)
    w_base = np.trapezoid(base, t)
    k = len(t) - 1
    change = (
        res.kinetic_j[k] + res.potential_gravity_j[k] + res.potential_elastic_j[k]
    ) + res.dissipated_j[k]
    assert w_friction > 0.02 * w_motor  # the friction is there and costs work
    # the terms cancel nearly (slewing down the static tilt releases potential energy): the
    # tolerance is on the scale of the motor's work
    assert abs(w_motor - w_friction + w_base - change) < 1e-3 * w_motor
    assert abs(res.drive_work_j[k] - (w_motor - w_friction + w_base)) < 1e-3 * w_motor
    # and the whole run, brake and hold included, balances to integration tolerance
    assert np.ptp(res.energy_balance_j) < 1e-4 * np.max(np.abs(res.drive_work_j))


def test_the_operator_releases_at_the_target_and_the_brake_holds() -> None:
    sc = _slew({}, "full", 3000.0)
    pr = profiles(sc.operations, sc.config.crane)[0]
    assert pr.engine is not None
    res = simulate(sc, sample_dt_s=0.02)
    travel = math.radians(SLEW_ANGLE_DEG)
    reached = np.argmax(res.q[:, SLEW] - res.q[0, SLEW] >= travel)
    assert reached > 0 and res.time_s[reached] < pr.engine.latest_s
    # the brake stops within about its time at the speed at release: v t_b / 2 past the target
    overshoot = res.q[-1, SLEW] - res.q[0, SLEW] - travel
    speed = res.u[reached, SLEW]
    assert 0.0 < overshoot < speed * pr.engine.brake_s + 0.02 * speed
    assert abs(res.u[-1, SLEW]) < 0.02 * speed
    assert res.hold is not None  # the hold bound applies after the brake


def test_engine_laws_of_the_other_drives_run_and_reach_their_targets() -> None:
    ops: list[tuple[Operation, int, float]] = [
        (Luffing(angle_deg=-5.0, drive_law="engine"), 12, math.radians(-5.0)),
        (Luffing(angle_deg=5.0, drive_law="engine"), 12, math.radians(5.0)),
        (Hoisting(distance_m=1.0, drive_law="engine"), 13, -1.0),
        (Telescoping(distance_m=1.0, drive_law="engine"), 15, 1.0),
        (Driving(distance_m=3.0, drive_law="engine"), 16, 3.0),
    ]
    for op, j, travel in ops:
        tyres = isinstance(op, Driving)
        config = Configuration(
            load_kg=1000.0 if tyres else 3000.0, support="tyres" if tyres else "outriggers"
        )
        sc = Scenario(config=config, radius_m=9.0, elevation_deg=None, operations=(op,))
        res = simulate(sc, sample_dt_s=0.02)
        moved = res.q[-1, j] - res.q[0, j]
        assert math.copysign(1.0, travel) * moved >= abs(travel), op
        assert abs(moved - travel) < 0.05 * abs(travel) + 0.01, op
        assert res.hold is not None
        assert np.ptp(res.energy_balance_j) < 1e-4 * max(1.0, np.max(np.abs(res.drive_work_j)))


def test_an_emergency_stop_releases_the_engine_drive_early() -> None:
    op = Slewing(angle_deg=SLEW_ANGLE_DEG, drive_law="engine", emergency_stop=EmergencyStop(5.0))
    sc = Scenario(config=Configuration(load_kg=3000.0), elevation_deg=45.0, operations=(op,))
    res = simulate(sc, sample_dt_s=0.02)
    moved = res.q[-1, SLEW] - res.q[0, SLEW]
    assert 0.0 < moved < math.radians(SLEW_ANGLE_DEG) / 2


def test_refusals_name_the_field() -> None:
    crane = get_crane()
    with pytest.raises(InputRangeError) as err:
        profiles((Hoisting(load_on_ground=True, drive_law="engine"),), crane)
    assert err.value.field == "operation.drive_law"
    weak = crane.with_values(slewing_engine_friction_n_m=crane["slewing_engine_stall_n_m"])
    with pytest.raises(InputRangeError):
        profiles((Slewing(drive_law="engine"),), weak)
    with pytest.raises(InputRangeError) as err:
        profiles((Slewing(drive_law="engine", ramp_s=50.0),), crane)
    assert err.value.field == "operation.ramp_s"


def test_an_engine_with_no_travel_holds_like_a_zero_profile() -> None:
    """Nothing to travel: the engine is never started, the crane stands still as with a
    profile of zero travel (schema-valid input, answered rather than refused)."""
    crane = get_crane()
    for engine, profile in (
        (Slewing(angle_deg=0.0, drive_law="engine"), Slewing(angle_deg=0.0)),
        (Luffing(angle_deg=0.0, drive_law="engine"), Luffing(angle_deg=0.0)),
    ):
        assert profiles((engine,), crane) == profiles((profile,), crane)
    base = _slew({}, "full", 2000.0)
    still = simulate(replace(base, operations=(Slewing(angle_deg=0.0, drive_law="engine"),)))
    # at rest on its static equilibrium: the support forces stay at their static values
    swing = np.ptp(still.support_forces_n, axis=0)
    assert np.all(swing < 1e-3 * np.max(np.abs(still.static.support_forces_n)))


@pytest.mark.slow
def test_the_engine_answer_holds_for_200_s() -> None:
    """The search with the engine law: its answer, re-simulated with a 200 s hold after the
    motion, keeps every support down (as test_hold does for the profile law)."""
    op = Slewing(angle_deg=120.0, drive_law="engine")
    q = LiftQuery(
        bearing_limit=False,
        config=Configuration(compressibility_mn_per_m3=(50.0,) * 4),
        radius_m=9.0,
        boom_length_m=14.0,
        operations=(op,),
        envelope=False,
    )
    a = max_load(q)
    assert a.limit == "lift-off"
    sc = scenario_at(q, a.max_load_kg)
    motion = max(p.start_s + p.duration_s for p in profiles(q.operations, q.config.crane))
    res = simulate(sc, duration_s=motion + 200.0, sample_dt_s=0.0, stop_on_liftoff=False)
    assert np.all(res.min_support_force_n - res.monitoring_allowance_n >= 0.0)
    assert np.all(np.array(a.hold_min_support_force_n) >= 0.0)
