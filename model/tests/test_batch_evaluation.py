"""The batched compiled evaluations (statics' and the hold bound's finite differences) give the
numbers that one call per state gives: the same C functions, only the loop moved into C."""

from __future__ import annotations

import numpy as np

from model.configuration import Configuration
from model.evaluate import forcing, forcing_at_rest, mass_forcing
from model.layout import NY, N
from model.native.loader import FFI, LIB
from model.statics import solve_for_radius


def _states(count: int) -> tuple[np.ndarray, np.ndarray]:
    st = solve_for_radius(Configuration().with_(load_kg=2000.0), 9.0, 14.0, 0.6)
    rng = np.random.default_rng(3)
    qs = st.q + 1e-3 * rng.standard_normal((count, N)) * (np.abs(st.q) + 1e-2)
    return qs, st.p


def test_forcing_at_rest_is_forcing_row_by_row() -> None:
    qs, p = _states(7)
    batched = forcing_at_rest(qs, p)
    for row, q in zip(batched, qs, strict=True):
        assert np.array_equal(row, forcing(q, np.zeros(N), p))


def _ptr(a: np.ndarray) -> object:
    return FFI.cast("double *", FFI.from_buffer(a))


def test_rest_forces_are_mass_times_acceleration_over_the_moving_coordinates() -> None:
    """crane_rest_forces against M a from crane_rhs, summed in numpy over the same coordinates."""
    from model.drives import build_drives
    from model.hold import _rest_forces
    from model.probe import scenario_at
    from model.simulation import initial_static
    from model.types import LiftQuery

    q = LiftQuery(config=Configuration(), radius_m=9.0, boom_length_m=14.0)
    scenario = scenario_at(q, 2000.0)
    static = initial_static(scenario)
    drives, contact = build_drives(scenario, static, static.p)
    moving = [j for j in range(N) if j not in (11, 12, 15)]
    qs = static.q + 1e-4 * np.random.default_rng(5).standard_normal((5, N))
    batched = _rest_forces(0.0, qs, static.p, drives, contact, moving)
    for row, qk in zip(batched, qs, strict=True):
        y = np.zeros(NY)
        y[:N] = qk
        dy = np.zeros_like(y)
        assert LIB.crane_rhs(0.0, _ptr(y), _ptr(static.p), drives, contact, _ptr(dy), FFI.NULL) == 0
        mass, _ = mass_forcing(qk, np.zeros(N), static.p)
        expected = mass[np.ix_(moving, moving)] @ dy[N : 2 * N][moving]
        np.testing.assert_allclose(row, expected, rtol=1e-12, atol=1e-9)
