"""Single evaluations of the compiled model from Python (statics, linearisation, tests)."""

from __future__ import annotations

import numpy as np

from model.layout import N
from model.native.loader import FFI, LIB


def _ptr(a: np.ndarray) -> object:
    return FFI.cast("double *", FFI.from_buffer(a))


def _c(a: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=np.float64)


def mass_forcing(q: np.ndarray, u: np.ndarray, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """M (18 x 18, symmetric) and f (18) without drive and contact forces."""
    out = np.zeros(N * N + N + 1)
    LIB.crane_mass_forcing(_ptr(_c(q)), _ptr(_c(u)), _ptr(_c(p)), _ptr(out))
    lower = out[: N * N].reshape(N, N)
    mass = np.tril(lower) + np.tril(lower, -1).T
    return mass, out[N * N : N * N + N].copy()


def forcing(q: np.ndarray, u: np.ndarray, p: np.ndarray) -> np.ndarray:
    """f alone (statics, linearisation): skips assembling the symmetric M in numpy."""
    out = np.zeros(N * N + N + 1)
    LIB.crane_mass_forcing(_ptr(_c(q)), _ptr(_c(u)), _ptr(_c(p)), _ptr(out))
    return out[N * N : N * N + N]


def static_newton(
    q0: np.ndarray,
    p: np.ndarray,
    unknowns: list[int],
    luff: int,
    bearing: int,
    elevation_rad: float,
    fd_step: float,
    max_iterations: int,
) -> tuple[int, np.ndarray]:
    """Chord Newton for f(q, 0) = 0 on the unknowns (native/src/statics.c): (status, q).

    status 0: solved; -1: singular static stiffness; -2: no convergence in max_iterations."""
    out = np.zeros(N)
    idx = np.ascontiguousarray(unknowns, dtype=np.intc)
    status = LIB.crane_solve_static(
        _ptr(_c(q0)),
        _ptr(_c(p)),
        FFI.cast("int *", FFI.from_buffer(idx)),
        len(idx),
        luff,
        bearing,
        elevation_rad,
        fd_step,
        max_iterations,
        _ptr(out),
    )
    return int(status), out


def energies(q: np.ndarray, u: np.ndarray, p: np.ndarray) -> dict[str, float]:
    """Kinetic, gravitational and elastic energy (J) and dissipation power (W)."""
    out = np.zeros(2)
    LIB.crane_energy(_ptr(_c(q)), _ptr(_c(u)), _ptr(_c(p)), _ptr(out))
    diss = np.zeros(1)
    LIB.crane_dissipation(_ptr(_c(q)), _ptr(_c(u)), _ptr(_c(p)), _ptr(diss))
    mass, _ = mass_forcing(q, u, p)
    return {
        "kinetic_j": float(0.5 * u @ mass @ u),
        "gravity_j": float(out[0]),
        "elastic_j": float(out[1]),
        "dissipation_w": float(diss[0]),
    }


def points(q: np.ndarray, p: np.ndarray) -> dict[str, np.ndarray]:
    """Load centre, boom tip and O3 in frame 2 (m), and the load's Jacobian (3 x 18)."""
    out = np.zeros(9 + 3 * N)
    LIB.crane_points(_ptr(_c(q)), _ptr(np.zeros(N)), _ptr(_c(p)), _ptr(out))
    return {
        "load": out[0:3].copy(),
        "tip": out[3:6].copy(),
        "o3": out[6:9].copy(),
        "load_jacobian": out[9:].reshape(3, N).copy(),
    }
