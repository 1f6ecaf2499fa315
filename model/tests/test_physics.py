"""Physics checks: static equilibrium, energy, closed forms, eigen-analysis, the paper's trends."""

from __future__ import annotations

import math

import numpy as np
import pytest

from model.configuration import GRAVITY_M_PER_S2, Configuration
from model.evaluate import energies
from model.linearize import linearise
from model.operations import Slewing, Static
from model.simulation import initial_static, simulate
from model.statics import solve_static, support_forces_along_n, total_weight_n
from model.types import Scenario


def _zero_crossing_period(t: np.ndarray, x: np.ndarray) -> float:
    x = x - x.mean()
    idx = np.where((x[:-1] < 0) & (x[1:] >= 0))[0]
    times = t[idx] - x[idx] * (t[idx + 1] - t[idx]) / (x[idx + 1] - x[idx])
    return float(np.mean(np.diff(times)))


def test_static_support_forces_add_up_to_the_weight() -> None:
    cfg = Configuration(load_kg=3000.0, compressibility_mn_per_m3=(30.0, 50.0, 80.0, 100.0))
    st = initial_static(
        Scenario(config=cfg, boom_length_m=16.0, elevation_deg=50.0, slew_start_deg=35)
    )
    total = st.support_forces_n.sum()
    assert abs(total - total_weight_n(cfg)) <= 1e-9 * total_weight_n(cfg)


def test_support_forces_along_the_slew_are_the_static_solves() -> None:
    """The static sweep's solves (statics.support_forces_along_n) give the support forces of
    solve_static exactly, and each row adds up to the weight."""
    cfg = Configuration(load_kg=2500.0, compressibility_mn_per_m3=(30.0, 80.0, 80.0, 80.0))
    slews = [math.radians(a) for a in range(0, 360, 25)]
    rope = 6.0
    rows = support_forces_along_n(cfg, 14.0, math.radians(50.0), rope, slews)
    for row, slew in zip(rows, slews, strict=True):
        st = solve_static(cfg, 14.0, math.radians(50.0), rope, slew)
        assert np.array_equal(row, st.support_forces_n)
        assert abs(row.sum() - total_weight_n(cfg)) <= 1e-9 * total_weight_n(cfg)
    assert np.ptp(rows[:, 1]) > 0.1 * np.max(rows[:, 1])  # the angles really differ


def test_static_equilibrium_is_a_fixed_point() -> None:
    sc = Scenario(config=Configuration(load_kg=3000.0), boom_length_m=14.0, elevation_deg=45.0)
    res = simulate(sc, duration_s=10.0, sample_dt_s=0.05, stop_on_liftoff=False, rtol=1e-8)
    # the integration's own error at rest: with the luffing drive's mode taken exactly (docs/
    # model.md 7) the chassis beams' velocities stay within 2e-9 m/s (1e-11 m of swing); a
    # start 1 um off the equilibrium in one beam (xi_4) moves the crane at 7e-6 m/s
    assert np.max(np.abs(res.u)) < 1e-8
    np.testing.assert_allclose(res.q[-1], res.q[0], rtol=0, atol=1e-10)


def test_energy_is_conserved_without_damping_and_drives() -> None:
    """Drives rigid and still (no work), dampers off, a disturbed start: E_k + E_p constant."""
    cfg = Configuration(load_kg=3000.0, damping=False)
    sc = Scenario(
        config=cfg,
        boom_length_m=14.0,
        elevation_deg=45.0,
        variant="rigid-drives",
        initial_sway_deg=(4.0, 3.0),
        initial_offset=((0, 2e-3), (8, 1e-3), (14, 2e-4)),
    )
    res = simulate(sc, duration_s=20.0, sample_dt_s=0.05, stop_on_liftoff=False, rtol=1e-10)
    st = res.static
    p = st.p  # the parameter vector the simulation used (boom taper of its length)
    e_static = energies(st.q, np.zeros(18), p)
    e_start = energies(res.q[0], res.u[0], p)
    disturbance = (
        e_start["kinetic_j"]
        + e_start["gravity_j"]
        - e_static["gravity_j"]
        + e_start["elastic_j"]
        - e_static["elastic_j"]
    )
    assert disturbance > 10.0  # a real disturbance, J
    total = res.kinetic_j + res.potential_gravity_j + res.potential_elastic_j
    assert np.max(np.abs(total - total[0])) <= 1e-6 * disturbance
    assert np.max(np.abs(res.drive_work_j)) < 1e-9 and np.max(res.dissipated_j) == 0.0


def test_energy_balance_with_drives_and_damping(paper_slewing: Scenario) -> None:
    res = simulate(
        paper_slewing, duration_s=40.0, sample_dt_s=0.05, stop_on_liftoff=False, rtol=1e-9
    )
    balance = res.energy_balance_j
    scale = max(np.max(np.abs(res.drive_work_j)), np.max(res.kinetic_j), np.max(res.dissipated_j))
    assert scale > 100.0
    assert np.max(np.abs(balance - balance[0])) <= 1e-6 * scale


def test_small_sway_pendulum_period() -> None:
    rope = 8.0
    sc = Scenario(
        config=Configuration(load_kg=2000.0),
        boom_length_m=14.0,
        elevation_deg=50.0,
        rope_length_m=rope,
        variant="pendulum",
        initial_sway_deg=(1.0, 0.0),
    )
    res = simulate(sc, duration_s=30.0, sample_dt_s=0.005, stop_on_liftoff=False, rtol=1e-9)
    period = _zero_crossing_period(res.time_s, res.q[:, 9])
    expected = 2 * math.pi * math.sqrt(rope / GRAVITY_M_PER_S2)
    assert abs(period - expected) <= 0.01 * expected


@pytest.mark.parametrize("variant", ["II", "full"])
def test_free_vibration_frequency_matches_eigen_analysis(variant: str) -> None:
    """Start along the mode shape with most support (vertical) motion: one frequency results."""
    base = Scenario(
        config=Configuration(load_kg=3000.0, damping=False),
        boom_length_m=14.0,
        elevation_deg=45.0,
        variant=variant,
    )
    lin = linearise(base)
    freqs, vecs = lin.modes()
    support_rows = [lin.coordinates.index(i) for i in range(4)]
    share = np.sum(vecs[support_rows] ** 2 * np.diag(lin.mass)[support_rows, None], axis=0)
    mode = int(np.argmax(share * (freqs > 1.0)))
    shape = vecs[:, mode] / np.max(np.abs(vecs[support_rows, mode])) * 1e-5
    offsets = tuple((j, float(shape[k])) for k, j in enumerate(lin.coordinates))
    sc = Scenario(**{**base.__dict__, "initial_offset": offsets})
    res = simulate(sc, duration_s=2.0, sample_dt_s=0.0005, stop_on_liftoff=False, rtol=1e-10)
    period = _zero_crossing_period(res.time_s, res.q[:, 0])
    assert abs(1.0 / period - freqs[mode]) <= 0.01 * freqs[mode]


def test_paper_slewing_amplitude_ratios(paper_slewing: Scenario) -> None:
    """Paper, 3.1: xi_0 amplitude for c_p 30 is ~1.6 x that for 50 and ~3.5 x that for 100."""
    amplitude = {}
    for cp in (30.0, 50.0, 100.0):
        cfg = paper_slewing.config.with_(compressibility_mn_per_m3=(cp,) * 4)
        sc = Scenario(**{**paper_slewing.__dict__, "config": cfg})
        res = simulate(sc, duration_s=40.0, sample_dt_s=0.02, stop_on_liftoff=False)
        amplitude[cp] = float(np.ptp(res.q[:, 0]))
    assert amplitude[30.0] / amplitude[50.0] == pytest.approx(1.6, rel=0.25)
    assert amplitude[30.0] / amplitude[100.0] == pytest.approx(3.5, rel=0.25)


def test_static_operation_keeps_support_forces(paper_slewing: Scenario) -> None:
    sc = Scenario(**{**paper_slewing.__dict__, "operations": (Static(),)})
    res = simulate(sc, duration_s=5.0, sample_dt_s=0.1)
    # within the integration's error at the search's rtol 1e-6 (2e-3 N with the exact luffing
    # mode; it falls a hundredfold per hundredfold tighter rtol), 1e-4 of the allowance
    np.testing.assert_allclose(res.max_support_force_n, res.static.support_forces_n, rtol=1e-7)
    assert not res.lifted_off


def test_slewing_moves_the_platform_by_the_requested_angle(paper_slewing: Scenario) -> None:
    res = simulate(paper_slewing, sample_dt_s=0.1, stop_on_liftoff=False)
    target = math.radians(120.0)
    assert res.q[-1, 11] == pytest.approx(target, abs=2e-3)
    assert np.max(res.u[:, 11]) == pytest.approx(0.0675, rel=0.02)
    assert isinstance(paper_slewing.operations[0], Slewing)
