"""Static equilibrium (initial conditions (32)): xi_i,st, holding forces of the drives, radius."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import scipy.optimize

from model.bounds import LOAD_CLEARANCE_M  # the default rope: load centre this far up
from model.configuration import GRAVITY_M_PER_S2, Configuration
from model.errors import InputRangeError, StaticEquilibriumError
from model.evaluate import forcing, points, static_newton
from model.layout import BEARING, ELASTIC, LENGTH, LUFF, ROPE, SLEW, N

_FD_STEP = 1e-7  # central-difference step on the elastic coordinates (rad or m)
RADIUS_TOLERANCE_M = 1e-4
# The reach keeps the boom this much closer than the radius asked: the parameter values the
# envelope's confirmation leaves out as negligible (less than half the integration allowance,
# about 1 kg of reach) move the smallest radius by far less (docs/model.md 5)
REACH_MARGIN_M = 1e-3


@dataclass(frozen=True)
class StaticState:
    config: Configuration
    q: np.ndarray  # xi_st, all 18 coordinates
    p: np.ndarray  # parameter vector used for the solve
    hold: np.ndarray  # generalized forces the drives supply at rest (N or N m), 0 elsewhere
    rope_tension_n: float
    load_on_ground: bool

    @property
    def support_forces_n(self) -> np.ndarray:
        """c_t,i xi_i,st (N), S0..S3."""
        return np.asarray(np.array(self.config.ground_stiffness_n_per_m()) * self.q[:4])

    @property
    def radius_m(self) -> float:
        return radius_of(self.config, self.q, self.p)

    @property
    def elevation_rad(self) -> float:
        return float(self.q[LUFF] - self.q[14])


def radius_of(config: Configuration, q: np.ndarray, p: np.ndarray) -> float:
    """Horizontal distance (frame 0) from the slewing axis at O3 to the hook/load centre, m."""
    pts = points(q, p)
    d = config.rotation_02() @ (pts["load"] - pts["o3"])
    return float(math.hypot(d[0], d[1]))


def default_rope_length_m(
    config: Configuration, boom_length_m: float, elevation_rad: float
) -> float:
    """Rope (tip to load centre) leaving the load centre 1.5 m above the ground, at least 1 m."""
    c = config.crane
    tip_height = (
        c["support_height_m"]
        + c["slewing_ring_height_m"]
        + c["boom_foot_height_m"]
        + boom_length_m * math.sin(elevation_rad)
    )
    return max(1.0, tip_height - LOAD_CLEARANCE_M)


def solve_static(
    config: Configuration,
    boom_length_m: float,
    elevation_rad: float,
    rope_length_m: float,
    slew_rad: float = 0.0,
    load_on_ground: bool = False,
) -> StaticState:
    """Newton solve of f(xi_st, 0) = 0 for the elastic coordinates; drives hold the rest.

    The luffing angle xi_12 is set so that the boom's elevation xi_12 - xi_14 equals
    elevation_rad with the bearing deflected. A load resting on the ground has no influence on
    the static deformation (paper, section 2.3): it is solved without the load, sway angles 0.
    """
    p = config.parameter_vector(suspended=not load_on_ground, boom_length_m=boom_length_m)
    unknowns = [i for i in ELASTIC if not (load_on_ground and i in (9, 10))]
    q = _elastic_equilibrium(p, unknowns, boom_length_m, elevation_rad, rope_length_m, slew_rad)
    zero = np.zeros(N)
    f_static = forcing(q, zero, p)
    hold = np.zeros(N)
    for j in (SLEW, LUFF, LENGTH, 16, 17):
        hold[j] = -f_static[j]
    tension = float(f_static[ROPE]) if not load_on_ground else 0.0
    return StaticState(config, q, p, hold, tension, load_on_ground)


def _elastic_equilibrium(
    p: np.ndarray,
    unknowns: list[int],
    boom_length_m: float,
    elevation_rad: float,
    rope_length_m: float,
    slew_rad: float,
) -> np.ndarray:
    """q with the unknowns solved so that f(q, 0) = 0 there, the drives' coordinates as given."""
    q = np.zeros(N)
    q[SLEW], q[LUFF], q[ROPE], q[LENGTH] = slew_rad, elevation_rad, rope_length_m, boom_length_m
    # chord Newton in compiled code (native/src/statics.c): a central-difference Jacobian kept
    # while the steps shrink fast (by 0.3 or more), converged at |step| < 1e-15 + 1e-12 |x|
    status, q = static_newton(q, p, unknowns, LUFF, BEARING, elevation_rad, _FD_STEP, 60)
    if status == -1:
        raise StaticEquilibriumError("singular static stiffness: change the configuration")
    if status != 0:
        raise StaticEquilibriumError("static equilibrium did not converge in 60 Newton steps")
    return q


def support_forces_along_n(
    config: Configuration,
    boom_length_m: float,
    elevation_rad: float,
    rope_length_m: float,
    slews_rad: Sequence[float],
) -> np.ndarray:
    """Static support forces c_t,i xi_i,st (N, columns S0..S3) at each slew angle (rows): the
    same solves as solve_static with a suspended load, the same numbers, without what only a
    simulation needs (the drives' holding forces, one parameter vector per angle)."""
    p = config.parameter_vector(suspended=True, boom_length_m=boom_length_m)
    ct = np.array(config.ground_stiffness_n_per_m())
    unknowns = list(ELASTIC)
    rows = [
        ct
        * _elastic_equilibrium(p, unknowns, boom_length_m, elevation_rad, rope_length_m, slew)[:4]
        for slew in slews_rad
    ]
    return np.array(rows).reshape(len(slews_rad), 4)


def reachable_radius_m(
    config: Configuration, boom_length_m: float, rope_length_m: float | None = None
) -> tuple[float, float]:
    """Smallest and largest loaded radius at this boom length (elevation max and min)."""
    c = config.crane
    out = []
    for elev_deg in (c["boom_elevation_max_deg"], c["boom_elevation_min_deg"]):
        e = math.radians(elev_deg)
        rope = rope_length_m or default_rope_length_m(config, boom_length_m, e)
        out.append(solve_static(config, boom_length_m, e, rope).radius_m)
    return out[0], out[1]


def check_boom_length(config: Configuration, boom_length_m: float) -> None:
    c = config.crane
    lo, hi = c["boom_length_min_m"], c["boom_length_max_m"]
    if not lo <= boom_length_m <= hi:
        raise InputRangeError(
            "boom_length_m",
            boom_length_m,
            f"{lo} to {hi} m",
            "boom length outside the crane's range",
        )


def solve_for_radius(
    config: Configuration,
    radius_m: float,
    boom_length_m: float,
    slew_rad: float = 0.0,
    rope_length_m: float | None = None,
    load_on_ground: bool = False,
) -> StaticState:
    """Static state whose loaded radius (boom deflection included) is radius_m (to 0.1 mm)."""
    check_boom_length(config, boom_length_m)
    c = config.crane
    e_min, e_max = (
        math.radians(c["boom_elevation_min_deg"]),
        math.radians(c["boom_elevation_max_deg"]),
    )
    foot = c["boom_foot_behind_axis_m"]

    def state(e: float) -> StaticState:
        return _state_at(config, boom_length_m, e, slew_rad, rope_length_m, load_on_ground)

    cos_e = (radius_m + foot) / boom_length_m
    e = math.acos(min(1.0, max(0.0, cos_e)))
    e = min(e_max, max(e_min, e))
    s = state(e)
    e_prev, r_prev = e, s.radius_m
    if abs(r_prev - radius_m) < RADIUS_TOLERANCE_M:
        return s
    e = min(e_max, max(e_min, e + 0.01))
    for _ in range(8):  # secant on the elevation: radius falls as the boom rises
        s = state(e)
        r = s.radius_m
        if abs(r - radius_m) < RADIUS_TOLERANCE_M:
            return s
        if r == r_prev:
            break
        e_new = e - (r - radius_m) * (e - e_prev) / (r - r_prev)
        if not e_min <= e_new <= e_max:
            break
        e_prev, r_prev, e = e, r, e_new
    # Fallback: bracket the radius between the elevation limits (at this load) and use Brent.
    r_small, r_large = state(e_max).radius_m, state(e_min).radius_m
    if not r_small <= radius_m <= r_large:
        # the range stated inwards (to 0.01 m): a radius it names is never one refused here
        lo_m, hi_m = math.ceil(r_small * 100.0) / 100.0, math.floor(r_large * 100.0) / 100.0
        raise InputRangeError(
            "radius_m",
            radius_m,
            f"{lo_m:.2f} to {hi_m:.2f} m at boom_length_m={boom_length_m} with this load",
            "radius not reachable with this boom length",
        )
    if radius_m in (r_small, r_large):  # at an elevation limit exactly: no root to bracket
        return state(e_max if radius_m == r_small else e_min)
    e_root = scipy.optimize.brentq(
        lambda x: state(x).radius_m - radius_m, e_min, e_max, xtol=1e-9, rtol=1e-12
    )
    return state(e_root)


def _state_at(
    config: Configuration,
    boom_length_m: float,
    elevation_rad: float,
    slew_rad: float,
    rope_length_m: float | None,
    load_on_ground: bool,
) -> StaticState:
    rope = rope_length_m or default_rope_length_m(config, boom_length_m, elevation_rad)
    return solve_static(config, boom_length_m, elevation_rad, rope, slew_rad, load_on_ground)


def smallest_radius_m(
    config: Configuration,
    boom_length_m: float,
    slew_rad: float = 0.0,
    rope_length_m: float | None = None,
) -> float:
    """The smallest loaded radius the boom reaches (at its highest elevation, the load
    hanging), m: the one below which solve_for_radius refuses a radius."""
    e_max = math.radians(config.crane["boom_elevation_max_deg"])
    return _state_at(config, boom_length_m, e_max, slew_rad, rope_length_m, False).radius_m


def reach_kg(
    config: Configuration,
    radius_m: float,
    boom_length_m: float,
    up_to_kg: float,
    slew_rad: float = 0.0,
    rope_length_m: float | None = None,
) -> float:
    """The largest load (kg, on the 0.1 kg grid, rounded down) with which the boom still reaches
    REACH_MARGIN_M inside radius_m: the loaded radius grows with the load as the boom deflects,
    and at its highest elevation the boom reaches no closer (smallest_radius_m). math.inf where
    up_to_kg is reached; 0 where not even the empty hook is. Every load at or below it is
    reached (the deflection grows with the load), so solve_for_radius solves it."""

    def over_m(load_kg: float) -> float:  # > 0: radius_m not reached with this load
        cfg = config.with_(load_kg=load_kg)
        smallest = smallest_radius_m(cfg, boom_length_m, slew_rad, rope_length_m)
        return smallest - (radius_m - REACH_MARGIN_M)

    if over_m(up_to_kg) <= 0.0:
        return math.inf
    if over_m(0.0) > 0.0:
        return 0.0
    root = float(scipy.optimize.brentq(over_m, 0.0, up_to_kg, xtol=0.01))
    kg = math.floor(root * 10.0) / 10.0
    while kg > 0.0 and over_m(kg) > 0.0:  # the safe side of the root, on the grid
        kg = max(0.0, round(kg - 0.1, 1))
    return kg


def total_weight_n(config: Configuration, with_load: bool = True) -> float:
    return config.total_mass_kg(with_load) * GRAVITY_M_PER_S2
