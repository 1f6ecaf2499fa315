"""The naive baseline: sympy lambdify of the same equations under scipy's solve_ivp (rtol 1e-6).

Build-time tooling (imports sympy); used by the benchmarks only. Drive forces follow the same
servo law and profiles as the compiled simulator (re-implemented here in Python).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

from model.derivation.equations import derive
from model.derivation.symbols import p_vector, q, u
from model.drives import build_drives
from model.layout import N
from model.simulation import initial_static
from model.types import Scenario

Array = np.ndarray


def lambdified() -> tuple[Callable[..., Any], Callable[..., Any]]:
    eqs = derive()
    args = [*q, *u, *p_vector]
    mass = sp.lambdify(args, eqs.mass_matrix, modules="numpy", cse=True)
    force = sp.lambdify(args, eqs.forcing, modules="numpy", cse=True)
    return mass, force


def _profile(d: Any, t: float) -> tuple[float, float]:
    tau, dist = t - d.t0, abs(d.travel)
    sgn = -1.0 if d.travel < 0 else 1.0
    if dist == 0 or d.v_max <= 0 or tau <= 0:
        return d.start, 0.0
    a1, a2, vp = d.v_max / d.t_acc, d.v_max / d.t_dec, d.v_max
    if vp * vp / (2 * a1) + vp * vp / (2 * a2) > dist:
        vp = math.sqrt(2 * dist / (1 / a1 + 1 / a2))
    t1, t3 = vp / a1, vp / a2
    d1, d3 = 0.5 * a1 * t1 * t1, 0.5 * a2 * t3 * t3
    tc = max(0.0, (dist - d1 - d3) / vp)
    if tau < t1:
        pos, vel = 0.5 * a1 * tau * tau, a1 * tau
    elif tau < t1 + tc:
        pos, vel = d1 + vp * (tau - t1), vp
    elif tau < t1 + tc + t3:
        s = tau - t1 - tc
        pos, vel = d1 + vp * tc + vp * s - 0.5 * a2 * s * s, vp - a2 * s
    else:
        pos, vel = dist, 0.0
    return d.start + sgn * pos, sgn * vel


def simulate_naive(
    scenario: Scenario, t_end: float, fns: tuple[Callable[..., Any], Callable[..., Any]]
) -> tuple[Any, int]:
    """Full model, compliant drives, no contact; returns (solve_ivp result, rhs evaluations)."""
    mass_fn, force_fn = fns
    st = initial_static(scenario)
    p = scenario.config.parameter_vector()
    drives, _ = build_drives(scenario, st, p)
    servo = [j for j in range(N) if drives[j].mode == 1]  # type: ignore[index]
    count = [0]

    def rhs(t: float, y: Array) -> Array:
        count[0] += 1
        qq, uu = y[:N], y[N:]
        m = np.array(mass_fn(*qq, *uu, *p), dtype=float)
        f = np.array(force_fn(*qq, *uu, *p), dtype=float).ravel()
        for j in servo:
            d = drives[j]  # type: ignore[index]
            r, rd = _profile(d, t)
            k = d.stiffness / (d.rope_falls * qq[j] + d.rope_extra_m) if d.rope else d.stiffness
            force = d.hold + k * (r - qq[j]) + d.damping * (rd - uu[j])
            if d.unilateral and force > 0:
                force = 0.0
            f[j] += force
        return np.concatenate([uu, np.linalg.solve(m, f)])

    y0 = np.concatenate([st.q, np.zeros(N)])
    res = solve_ivp(rhs, (0.0, t_end), y0, rtol=1e-6, atol=1e-9, max_step=0.02)
    return res, count[0]
