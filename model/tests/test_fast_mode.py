"""The luffing drive's fast overdamped mode integrated exactly (exponential RK4, model/native/
src/rk4.c and fastmode.c; docs/model.md, section 7).

A heavy load on a short boom at drive damping 0.2 makes the luffing drive's damper relax a real
mode at about -800 1/s, which capped classical RK4's step at about 3.3 ms where the chassis
modes allow 10.7. Where that mode is faster than FAST_MODE_MIN_RATE_PER_S the steps take it
exactly: fewer steps, the same support forces as a run ten thousand times tighter (classical
RK4 there: the reference), the energy balance kept. Where it is slower the steps are classical
RK4's, bit for bit, and a lane with the mode beside lanes without it gives what it gives alone.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import pytest

import model.native_job as native_job
from model.configuration import Configuration
from model.operations import Luffing, Operation, Slewing
from model.probe import integration_allowance_n
from model.simulation import SimulationResult, prepare, simulate, simulate_many
from model.types import Scenario


def _scenario(
    load_kg: float, damping: float, operation: Operation, boom_m: float, radius_m: float
) -> Scenario:
    config = Configuration(compressibility_mn_per_m3=(50.0,) * 4, load_kg=load_kg)
    crane = config.crane.with_values(drive_damping_ratio=damping)
    return Scenario(
        config=config.with_(crane=crane),
        boom_length_m=boom_m,
        radius_m=radius_m,
        operations=(operation,),
    )


PAPER_SLEW = Slewing(angle_deg=120.0, speed_rad_per_s=0.0675)
FAST_SLEW = Slewing(angle_deg=60.0, speed_rad_per_s=0.15, ramp_s=0.5)
FAST_LUFF = Luffing(angle_deg=-5.0, speed_rad_per_s=0.05, ramp_s=0.3)
# a short boom with a heavy load: the fast mode at about -800 1/s (drive damping 0.2)
HEAVY = [
    _scenario(11000.0, 0.2, PAPER_SLEW, 8.5, 4.0),
    _scenario(8000.0, 0.2, FAST_SLEW, 8.5, 4.0),
    _scenario(9000.0, 0.2, FAST_LUFF, 11.0, 4.5),
]
# the README's lift at drive damping 0.1: the luffing drive's mode is a pair, slower
LIGHT = _scenario(2000.0, 0.1, PAPER_SLEW, 14.0, 9.0)


@pytest.fixture
def classical_rk4() -> Iterator[None]:
    """The integrator without the exact part (the reference)."""
    kept = native_job.DAMPER_COORDINATE
    native_job.DAMPER_COORDINATE = None
    try:
        yield
    finally:
        native_job.DAMPER_COORDINATE = kept


def _run(sc: Scenario, rtol: float = 1e-6) -> SimulationResult:
    return simulate(sc, sample_dt_s=0.05, stop_on_liftoff=False, rtol=rtol)


def _classical(sc: Scenario, rtol: float = 1e-6) -> SimulationResult:
    kept = native_job.DAMPER_COORDINATE
    native_job.DAMPER_COORDINATE = None
    try:
        return _run(sc, rtol)
    finally:
        native_job.DAMPER_COORDINATE = kept


@pytest.mark.parametrize("sc", HEAVY, ids=["paper slew", "fast slew", "fast luff"])
def test_the_fast_mode_takes_far_fewer_steps_with_the_same_support_forces(sc: Scenario) -> None:
    ours, rk4, tight = _run(sc), _classical(sc), _classical(sc, rtol=1e-10)
    assert not ours.lifted_off and ours.hold is not None and tight.hold is not None
    assert ours.n_rhs < 0.7 * rk4.n_rhs, (ours.n_rhs, rk4.n_rhs)
    allowance = integration_allowance_n(ours)
    assert 1.0 < allowance < 100.0
    # the integration's own error stays well inside the allowance the search keeps for it
    for a, b in (
        (ours.min_support_force_n, tight.min_support_force_n),
        (ours.max_support_force_n, tight.max_support_force_n),
        (ours.hold.min_support_force_n, tight.hold.min_support_force_n),
    ):
        assert np.max(np.abs(a - b)) <= 0.2 * allowance, (a - b, allowance)
    np.testing.assert_allclose(ours.max_rope_force_n, tight.max_rope_force_n, rtol=1e-5)


@pytest.mark.parametrize("sc", HEAVY[::2], ids=["paper slew", "fast luff"])
def test_the_energy_balance_holds_with_the_fast_mode(sc: Scenario) -> None:
    res = _run(sc)
    assert res.n_rhs < 0.7 * _classical(sc).n_rhs  # the fast mode was taken
    work = max(1.0, float(np.max(np.abs(res.drive_work_j))))
    assert np.ptp(res.energy_balance_j) < 1e-4 * work, (np.ptp(res.energy_balance_j), work)


def test_where_the_mode_is_slower_the_steps_are_classical_rk4_bit_for_bit() -> None:
    ours, rk4 = _run(LIGHT), _classical(LIGHT)
    assert ours.n_rhs == rk4.n_rhs and ours.n_steps == rk4.n_steps
    assert np.array_equal(ours.q, rk4.q) and np.array_equal(ours.u, rk4.u)
    assert np.array_equal(ours.min_support_force_n, rk4.min_support_force_n)


def test_a_lane_with_the_fast_mode_gives_beside_others_what_it_gives_alone() -> None:
    scenarios = [HEAVY[0], LIGHT, HEAVY[2], LIGHT]
    alone = [_run(sc) for sc in scenarios]
    runs = [prepare(sc, sample_dt_s=0.05, stop_on_liftoff=False) for sc in scenarios]
    together = simulate_many(runs)
    for a, b in zip(alone, together, strict=True):
        assert isinstance(b, SimulationResult)
        assert a.n_rhs == b.n_rhs
        assert np.array_equal(a.q, b.q) and np.array_equal(
            a.min_support_force_n, b.min_support_force_n
        )


def test_the_rate_threshold_is_what_decides(classical_rk4: None) -> None:
    """With the exact part switched off (the fixture), the heavy case takes classical RK4's
    many steps; the threshold alone switches it on (FAST_MODE_MIN_RATE_PER_S above the mode's
    rate: classical again)."""
    rk4 = _run(HEAVY[0])
    native_job.DAMPER_COORDINATE = 12
    kept = native_job.FAST_MODE_MIN_RATE_PER_S
    try:
        native_job.FAST_MODE_MIN_RATE_PER_S = 1e6
        above = _run(HEAVY[0])
        native_job.FAST_MODE_MIN_RATE_PER_S = kept
        on = _run(HEAVY[0])
    finally:
        native_job.FAST_MODE_MIN_RATE_PER_S = kept
    assert above.n_rhs == rk4.n_rhs and np.array_equal(above.q, rk4.q)
    assert on.n_rhs < 0.7 * rk4.n_rhs
