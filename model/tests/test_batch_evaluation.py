"""The compiled loops that replace Python ones: the static Newton (native/src/statics.c) against
the same algorithm in numpy, and the hold bound's batched rest forces against one call each."""

from __future__ import annotations

import math

import numpy as np
import pytest

from model.configuration import Configuration
from model.evaluate import forcing, mass_forcing, static_newton
from model.layout import BEARING, ELASTIC, LENGTH, LUFF, NY, ROPE, SLEW, N
from model.native.loader import FFI, LIB


def _numpy_newton(
    q0: np.ndarray, p: np.ndarray, unknowns: list[int], elevation: float
) -> np.ndarray:
    """The chord Newton of model/statics.py written in numpy with one evaluation per state."""
    zero, h = np.zeros(N), 1e-7

    def state(x: np.ndarray) -> np.ndarray:
        q = q0.copy()
        q[unknowns] = x
        q[LUFF] = elevation + q[BEARING]
        return q

    def jac(x: np.ndarray) -> np.ndarray:
        cols = []
        for j in range(len(x)):
            up, down = x.copy(), x.copy()
            up[j] += h
            down[j] -= h
            cols.append((forcing(state(up), zero, p) - forcing(state(down), zero, p))[unknowns])
        return np.array(cols).T / (2 * h)

    x = np.zeros(len(unknowns))
    j, previous = jac(x), np.inf
    for _ in range(60):
        step = np.linalg.solve(j, -forcing(state(x), zero, p)[unknowns])
        x = x + step
        size = float(np.max(np.abs(step)))
        if size < 1e-15 + 1e-12 * np.max(np.abs(x)):
            return state(x)
        if size > 0.3 * previous:
            j = jac(x)
        previous = size
    raise AssertionError("the reference Newton did not converge")


@pytest.mark.parametrize(
    ("load_kg", "slew_deg", "ground"), [(0.0, 0.0, 50.0), (3000.0, 130.0, 20.0)]
)
def test_the_compiled_static_newton_is_the_numpy_one(
    load_kg: float, slew_deg: float, ground: float
) -> None:
    cfg = Configuration(load_kg=load_kg, compressibility_mn_per_m3=(ground, 80.0, ground, 60.0))
    p = cfg.parameter_vector(suspended=True, boom_length_m=14.0)
    q0 = np.zeros(N)
    elevation = 0.8
    q0[SLEW], q0[LUFF], q0[ROPE], q0[LENGTH] = math.radians(slew_deg), elevation, 8.0, 14.0
    unknowns = list(ELASTIC)
    status, compiled = static_newton(q0, p, unknowns, LUFF, BEARING, elevation, 1e-7, 60)
    assert status == 0
    reference = _numpy_newton(q0, p, unknowns, elevation)
    scale = np.abs(reference[unknowns]).max()
    np.testing.assert_allclose(compiled[unknowns], reference[unknowns], rtol=0, atol=1e-9 * scale)
    residual = forcing(compiled, np.zeros(N), p)[unknowns]
    weight = cfg.total_mass_kg(True) * 9.80665
    assert np.max(np.abs(residual)) < 1e-6 * weight  # N or N m: in equilibrium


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
