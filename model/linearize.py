"""Linearisation about the static state: M, K, C and the natural frequencies (eigen-analysis)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from model.drives import build_drives, rope_stiffness_n_per_m
from model.evaluate import mass_forcing
from model.layout import N
from model.simulation import initial_static
from model.statics import StaticState
from model.types import Scenario
from model.variants import MODE_FREE, MODE_SERVO

_STEP = 1e-7


@dataclass(frozen=True)
class Linearisation:
    mass: np.ndarray  # over the moving coordinates
    stiffness: np.ndarray
    damping: np.ndarray
    coordinates: list[int]  # indices xi_j of the moving coordinates

    def natural_frequencies_hz(self) -> np.ndarray:
        """Undamped natural frequencies, ascending (Hz)."""
        eig = scipy.linalg.eigh(self.stiffness, self.mass, eigvals_only=True)
        return np.asarray(np.sqrt(np.clip(eig, 0.0, None)) / (2 * np.pi))

    def modes(self) -> tuple[np.ndarray, np.ndarray]:
        eig, vec = scipy.linalg.eigh(self.stiffness, self.mass)
        return np.asarray(np.sqrt(np.clip(eig, 0.0, None)) / (2 * np.pi)), vec


def linearise(scenario: Scenario, static: StaticState | None = None) -> Linearisation:
    st = static or initial_static(scenario)
    p = scenario.config.parameter_vector(
        suspended=not st.load_on_ground, boom_length_m=scenario.boom_length_m
    )
    drives, _ = build_drives(scenario, st, p)
    moving = [j for j in range(N) if drives[j].mode in (MODE_FREE, MODE_SERVO)]  # type: ignore[index]
    zero = np.zeros(N)
    mass, _ = mass_forcing(st.q, zero, p)
    k_full = np.empty((N, N))
    c_full = np.empty((N, N))
    for j in range(N):
        dq = np.zeros(N)
        dq[j] = _STEP
        k_full[:, j] = -(mass_forcing(st.q + dq, zero, p)[1] - mass_forcing(st.q - dq, zero, p)[1])
        c_full[:, j] = -(mass_forcing(st.q, dq, p)[1] - mass_forcing(st.q, -dq, p)[1])
    k_full /= 2 * _STEP
    c_full /= 2 * _STEP
    for j in moving:
        d = drives[j]  # type: ignore[index]
        if d.mode == MODE_SERVO:
            k = d.stiffness
            if d.rope:
                k = rope_stiffness_n_per_m(d, float(st.q[j]))
            k_full[j, j] += k
            c_full[j, j] += d.damping
    idx = np.ix_(moving, moving)
    stiffness = 0.5 * (k_full[idx] + k_full[idx].T)  # symmetric part: conservative stiffness
    return Linearisation(mass[idx], stiffness, c_full[idx], moving)
