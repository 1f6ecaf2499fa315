"""Static limits beside the dynamic answer: static lift-off, static tipping, rated loads.

- Static lift-off load: the load at which the smallest static support force c_t,i xi_i,st falls
  to the reserve, at the least favourable slew angle the operation passes.
- Static tipping load: rigid-body statics about the edges of the support rectangle, with the
  crane's centre of gravity (from the static support forces without load) and the hook position.
- Rated load per ASME B30.5: 85 % (outriggers) or 75 % (tyres) of the tipping load.
- EN 13001-2 phi_2 = phi_2,min + beta_2 v_h (hoisting class HC2 by default).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from model.configuration import GRAVITY_M_PER_S2, Configuration
from model.operations import Hoisting, Operation, Slewing
from model.statics import StaticState, solve_for_radius

ASME_FRACTION = {"outriggers": 0.85, "tyres": 0.75}
EN13001_HC = {"HC1": (1.05, 0.17), "HC2": (1.10, 0.34), "HC3": (1.15, 0.51), "HC4": (1.20, 0.68)}
SLEW_SAMPLE_DEG = 10.0


@dataclass(frozen=True)
class StaticLimits:
    lift_off_kg: float
    lift_off_slew_deg: float
    lift_off_support: int
    tipping_kg: float
    tipping_slew_deg: float
    rated_asme_kg: float
    asme_fraction: float
    capacity_kg: float  # structural: rated capacity, winch line pull x falls


def capacity_kg(cfg: Configuration) -> float:
    c = cfg.crane
    winch = c["winch_line_pull_n"] * c["rope_falls"] / GRAVITY_M_PER_S2 - c["hook_block_mass_kg"]
    return min(c["rated_capacity_kg"], winch)


def slew_angles_deg(operations: tuple[Operation, ...], start_deg: float) -> np.ndarray:
    """Slew angles the operation passes (sampled every 10 deg, ends included)."""
    travel = sum(op.angle_deg for op in operations if isinstance(op, Slewing))
    n = max(1, math.ceil(abs(travel) / SLEW_SAMPLE_DEG))
    return np.asarray(start_deg + np.linspace(0.0, travel, n + 1))


def _state(cfg: Configuration, load: float, radius: float, boom: float, slew_deg: float,
           rope: float | None) -> StaticState:
    return solve_for_radius(cfg.with_(load_kg=load), radius, boom, math.radians(slew_deg), rope)


def static_liftoff(
    cfg: Configuration,
    radius_m: float,
    boom_length_m: float,
    slew_deg: np.ndarray,
    reserve_n: float,
    rope_length_m: float | None = None,
) -> tuple[float, float, int]:
    """(load kg, slew deg, support) at which the smallest static support force hits reserve_n.

    Support forces are affine in the load to within the small change of boom deflection; two
    loads per angle give the estimate, which is refined by a secant step at the worst angle.
    """
    cap = capacity_kg(cfg)
    m_a, m_b = 0.0, 0.5 * cap
    best = (math.inf, float(slew_deg[0]), 0)
    for angle in slew_deg:
        fa = _state(cfg, m_a, radius_m, boom_length_m, angle, rope_length_m).support_forces_n
        fb = _state(cfg, m_b, radius_m, boom_length_m, angle, rope_length_m).support_forces_n
        slope = (fb - fa) / (m_b - m_a)
        with np.errstate(divide="ignore"):
            roots = np.where(slope < 0, (reserve_n - fa) / slope, np.inf)
        i = int(np.argmin(roots))
        if roots[i] < best[0]:
            best = (float(roots[i]), float(angle), i)
    m, angle, i = best
    if not math.isfinite(m):
        return math.inf, angle, i
    for _ in range(3):  # secant refinement at the worst angle (deflection makes it non-affine)
        m = max(0.0, m)
        f1 = _state(cfg, m, radius_m, boom_length_m, angle, rope_length_m).support_forces_n[i]
        m2 = m * 1.01 + 1.0
        f2 = _state(cfg, m2, radius_m, boom_length_m, angle, rope_length_m).support_forces_n[i]
        if f2 == f1:
            break
        step = (reserve_n - f1) * (m2 - m) / (f2 - f1)
        m += step
        if abs(step) < 0.01:
            break
    return max(0.0, m), angle, i


def support_polygon(cfg: Configuration) -> np.ndarray:
    """Support points (x, y) in frame 2 at rest, S0..S3, m."""
    g = cfg.support_geometry()
    return np.array(
        [[-g["L4"], -g["L1"] / 2], [g["L5"], -g["L2"] / 2], [g["L5"], g["L2"] / 2], [-g["L4"], g["L1"] / 2]]
    )


def static_tipping(
    cfg: Configuration,
    radius_m: float,
    boom_length_m: float,
    slew_deg: np.ndarray,
    rope_length_m: float | None = None,
) -> tuple[float, float]:
    """(tipping load kg, slew deg): the smallest over the sampled slew angles and the 4 edges."""
    corners = support_polygon(cfg)
    best = (math.inf, float(slew_deg[0]))
    for angle in slew_deg:
        st = _state(cfg, 0.0, radius_m, boom_length_m, angle, rope_length_m)
        forces = st.support_forces_n
        weight = float(forces.sum())  # crane with its hook block
        cg = (forces[:, None] * corners).sum(axis=0) / weight
        a = math.radians(angle)
        hook = np.array([radius_m * math.cos(a), radius_m * math.sin(a)])
        for k in range(4):
            p0, p1 = corners[k], corners[(k + 1) % 4]
            edge = p1 - p0
            outward = np.array([edge[1], -edge[0]]) / np.linalg.norm(edge)
            if outward @ (corners.mean(axis=0) - p0) > 0:
                outward = -outward
            arm_load = outward @ (hook - p0)
            arm_crane = -(outward @ (cg - p0))
            if arm_load > 0 and arm_crane > 0:
                m = weight * arm_crane / arm_load / GRAVITY_M_PER_S2
                if m < best[0]:
                    best = (m, float(angle))
    return best


def hoisting_factor_en13001(
    cfg: Configuration, operations: tuple[Operation, ...], hc: str = "HC2"
) -> float | None:
    """phi_2 of EN 13001-2 for the hoisting speed of the operation (None without hoisting)."""
    hoists = [op for op in operations if isinstance(op, Hoisting)]
    if not hoists:
        return None
    phi_min, beta = EN13001_HC[hc]
    speed = hoists[0].speed_m_per_s
    if speed is None:
        speed = cfg.crane["hoisting_speed_default_m_per_s"]
    return phi_min + beta * speed
