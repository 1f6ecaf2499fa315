"""A lower bound on every support force over an unlimited hold after the motion.

Once every drive reference is constant the crane is an autonomous, passive system: the drives are
springs and dampers to fixed references, the ground, chassis, boom and rope are springs and
dampers, and gravity is conservative. Its mechanical energy about the rest state q* can only fall.
In the linear range about q* (stiffness K, mass M) the energy at the end of the simulation,

    E = 1/2 u^T M u + 1/2 (q - q*)^T K (q - q*),

bounds every later state to the ellipsoid 1/2 d^T K d <= E, and over that ellipsoid a support
force F_i = c_t,i xi_i cannot fall below

    F_i* - sqrt(2 E c_t,i^2 (K^-1)_ii)                    (Cauchy-Schwarz in the K metric).

This covers any phase between the sway's radial and tangential components (the turning swing
plane), any beat, and any transfer of energy between modes; damping is not counted (it only
lowers E). docs/model.md, section 8.1, gives the argument and the allowance for nonlinearity.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from model.errors import IntegrationError
from model.evaluate import mass_forcing
from model.layout import SWAY_ACROSS, SWAY_IN_PLANE, N
from model.native.loader import FFI, LIB
from model.variants import MODE_FREE, MODE_SERVO

# The dynamic amplitude is raised by this fraction: it covers the pendulum's softening (for the
# same energy a sway of 10 deg swings 0.2 % wider than its linearisation), the quadratic
# approximation of the potential and finite-difference error in K (docs/model.md, 8.1).
NONLINEAR_ALLOWANCE = 0.05
_STEP = 1e-7
# Modes this close in frequency (ratio of neighbours) may trade energy through small
# nonlinearities (the spherical pendulum's turning swing plane): their energy is pooled.
CLUSTER_RATIO = 1.10
# Between CLUSTER_RATIO and this ratio a pair of neighbours is pooled in part, its weight
# falling linearly to 0: the bound is then continuous in the parameters. With a sharp edge a
# pair at ratio 1.0996 / 1.1004 either side of it moved a support's bound by 600 N, and the
# envelope's trials of a band (its ends and middle) missed the pooled side inside it
# (docs/model.md 8.1).
CLUSTER_RATIO_FREE = 1.15
# More pairs than this in part: those pooled in full (safe side), not weighted
MAX_PARTIAL_PAIRS = 8
SWAY_HINT = "the load would swing too far: move more slowly, with longer ramps, or closer in"


@dataclass(frozen=True)
class HoldBound:
    min_support_force_n: np.ndarray  # (4) lower bound for all t >= the end of the simulation
    max_support_force_n: np.ndarray  # (4) upper bound for all t >= the end (pad pressure)
    rest_support_force_n: np.ndarray  # (4) at the rest state q* the motion leads to
    energy_j: float  # mechanical energy about q* at the end of the simulation
    # A coordinate the bound lets swing beyond the validated range during the hold (e.g. the
    # load's sway past 25 deg), in words; None: every coordinate stays inside. The bound is then
    # no evidence (outside the range the model was built for): never counted safe.
    leaves_range: str | None = None


def _rest_forces(
    t: float, qs: np.ndarray, p: np.ndarray, drives: object, contact: object, moving: list[int]
) -> np.ndarray:
    """Generalized force at rest (u = 0) on the moving coordinates, drives and contact included,
    at each row of qs (states x 18): one compiled call for all of them."""
    qs = np.ascontiguousarray(np.atleast_2d(qs), dtype=np.float64)
    used = np.zeros(N, dtype=np.intc)
    used[moving] = 1
    out = np.empty_like(qs)
    status = LIB.crane_rest_forces(
        t,
        FFI.cast("double *", FFI.from_buffer(qs)),
        FFI.cast("double *", FFI.from_buffer(p)),
        drives,
        contact,
        FFI.cast("int *", FFI.from_buffer(used)),
        FFI.cast("double *", FFI.from_buffer(out)),
        qs.shape[0],
    )
    if status != 0:
        raise IntegrationError(int(status), "the rest state after the motion is singular", t)
    return out[:, moving]


def _stiffness(
    t: float, q: np.ndarray, p: np.ndarray, drives: object, contact: object, moving: list[int]
) -> np.ndarray:
    n = len(moving)
    states = np.tile(q, (2 * n, 1))
    rows = np.arange(n)
    states[2 * rows, moving] += _STEP
    states[2 * rows + 1, moving] -= _STEP
    f = _rest_forces(t, states, p, drives, contact, moving)
    k = -(f[0::2] - f[1::2]).T / (2 * _STEP)  # central differences, column j: d/dq_moving[j]
    return np.asarray(0.5 * (k + k.T))  # the conservative part


def hold_bound(
    t_end_s: float,
    y_end: np.ndarray,
    p: np.ndarray,
    drives: object,
    contact: object,
    ground_stiffness_n_per_m: list[float],
    coordinate_range: tuple[np.ndarray, np.ndarray] | None = None,
) -> HoldBound:
    """The bound at the end of a simulation whose drive references no longer move."""
    moving = [j for j in range(N) if drives[j].mode in (MODE_FREE, MODE_SERVO)]  # type: ignore[index]
    q_end = np.asarray(y_end[:N], dtype=float)
    u_end = np.asarray(y_end[N : 2 * N], dtype=float)
    k = _stiffness(t_end_s, q_end, p, drives, contact, moving)
    try:
        factor = np.linalg.cholesky(k)
    except np.linalg.LinAlgError as exc:  # no stable rest state: never counted safe
        raise IntegrationError(
            -5, "the rest state after the motion is not stable", t_end_s
        ) from exc

    def solve(b: np.ndarray) -> np.ndarray:
        return np.asarray(np.linalg.solve(factor.T, np.linalg.solve(factor, b)))

    q_rest = q_end.copy()
    for _ in range(3):  # Newton with the fixed K: the rest state is within mm of q_end
        q_rest[moving] += solve(_rest_forces(t_end_s, q_rest, p, drives, contact, moving)[0])
    # K and M about the rest state itself, not the swinging end state: the bound then does not
    # depend on the phase at which the simulation ended (evaluated at q_end it moved by 6.6 % of
    # the swing between end times 40 s and 240 s of one run; docs/model.md 8.1)
    k = _stiffness(t_end_s, q_rest, p, drives, contact, moving)
    mass, _ = mass_forcing(q_rest, np.zeros(N), p)
    m = mass[np.ix_(moving, moving)]
    omega2, phi = scipy.linalg.eigh(k, m)  # mass-normalised: phi^T M phi = I
    omega = np.sqrt(np.clip(omega2, 1e-12, None))
    eta = phi.T @ m @ (q_end[moving] - q_rest[moving])
    eta_dot = phi.T @ m @ u_end[moving]
    amplitude2 = eta**2 + (eta_dot / omega) ** 2
    energy = 0.5 * float(np.sum(omega2 * amplitude2))
    reach = _reach(phi, amplitude2, omega) * (1.0 + NONLINEAR_ALLOWANCE)
    ct = np.asarray(ground_stiffness_n_per_m)
    rest, swing = ct * q_rest[:4], np.zeros(4)
    for i in range(4):
        if i in moving:  # F_i = c_t,i xi_i: its swing is c_t,i times the reach of xi_i
            swing[i] = ct[i] * reach[moving.index(i)]
        else:  # a frozen support (reduced models) does not move
            rest[i] = ct[i] * q_end[i]
    leaves = None
    if coordinate_range is not None:
        leaves = _leaves_range(q_rest, moving, reach, coordinate_range)
    return HoldBound(rest - swing, rest + swing, rest, energy, leaves)


def _reach(phi: np.ndarray, amplitude2: np.ndarray, omega: np.ndarray) -> np.ndarray:
    """Largest deviation of each moving coordinate from q* over the hold: per cluster C of
    modes, sqrt(sum_C phi_jk^2) sqrt(sum_C a_k^2) (the cluster's pooled energy in its worst
    direction), summed over the clusters; where neighbours are pooled in part (pooling_weights),
    the mean over which of those pairs are pooled, each with its weight (pooling only raises
    the reach, by Cauchy-Schwarz, so the mean lies between the sharp edges' reaches).

    The mean is taken segment by segment: each run of neighbouring modes i..j is a cluster with
    the chance that every pair inside it is pooled and the pairs at its two edges are not, so
    the sum over the runs (at most n (n + 1) / 2) equals the mean over every choice of the
    partly pooled pairs (2^pairs of them) without listing the choices."""
    weights = pooling_weights(omega)
    if sum(1 for w in weights if 0.0 < w < 1.0) > MAX_PARTIAL_PAIRS:  # the safe side: all pooled
        weights = [1.0 if w > 0.0 else 0.0 for w in weights]
    n = phi.shape[1]
    reach = np.zeros(phi.shape[0])
    for i in range(n):
        chance = 1.0 if i == 0 else 1.0 - weights[i - 1]  # the pair before the run is apart
        for j in range(i, n):
            if chance <= 0.0:
                break
            apart = 1.0 if j == n - 1 else 1.0 - weights[j]  # and the pair after it
            if apart > 0.0:
                a = math.sqrt(float(np.sum(amplitude2[i : j + 1])))
                reach += chance * apart * np.sqrt(np.sum(phi[:, i : j + 1] ** 2, axis=1)) * a
            if j < n - 1:
                chance *= weights[j]  # the run goes on only where the pair is pooled
    return reach


def pooling_weights(omega: np.ndarray) -> list[float]:
    """Per pair of neighbouring modes (ascending frequency), how far their energy is pooled: 1
    within CLUSTER_RATIO, 0 beyond CLUSTER_RATIO_FREE, linear between."""
    ratios = omega[1:] / np.maximum(omega[:-1], 1e-300)
    span = CLUSTER_RATIO_FREE - CLUSTER_RATIO
    return [float(np.clip((CLUSTER_RATIO_FREE - r) / span, 0.0, 1.0)) for r in ratios]


def _leaves_range(
    q_rest: np.ndarray,
    moving: list[int],
    reach: np.ndarray,
    coordinate_range: tuple[np.ndarray, np.ndarray],
) -> str | None:
    """The first coordinate whose bounded swing about q* reaches outside its validated range."""
    lo, hi = coordinate_range
    for row, j in enumerate(moving):
        low, high = q_rest[j] - reach[row], q_rest[j] + reach[row]
        if low < lo[j] or high > hi[j]:
            words = (
                f"xi_{j} may swing to [{low:.4g}, {high:.4g}] during the hold, outside its "
                f"validated range [{lo[j]:.4g}, {hi[j]:.4g}]"
            )
            sway = j in (SWAY_IN_PLANE, SWAY_ACROSS)
            return words + (f"; {SWAY_HINT}" if sway else "")
    return None
