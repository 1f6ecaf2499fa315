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
import scipy.optimize

from model.configuration import GRAVITY_M_PER_S2, Configuration
from model.en13001 import phi_2_en13001
from model.errors import InputRangeError
from model.layout import ROPE
from model.operations import Operation, Slewing
from model.statics import StaticState, reach_kg, solve_for_radius, support_forces_along_n
from model.structure import structural_capacity_along_kg
from model.tipping import static_tipping
from model.types import LiftQuery, StaticLimits, lowest_static_kg

ASME_FRACTION = {"outriggers": 0.85, "tyres": 0.75}
SLEW_SAMPLE_DEG = 10.0
ANGLE_TOLERANCE_DEG = 0.05  # the continuous worst slew angle, to this
# Above this multiple of the rated capacity (or of the largest phi_2, if higher) a static
# lift-off load is not refined by exact solves: no limit can take it in (the caps are at most
# the capacity, and the EN 13001 floor divides it by phi_2: at most 1.2 + 0.68 x 0.3 m/s = 1.40
# for the AD-16 class), and at such loads (38-160 t at 2-3 m) the boom's deflection leaves the
# range the model was built for, so that a radius solve failed and the query was refused with
# a wrong reachable range.
LIFT_OFF_CEILING = 2.0


def capacity_kg(cfg: Configuration) -> float:
    c = cfg.crane
    winch = c["winch_line_pull_n"] * c["rope_falls"] / GRAVITY_M_PER_S2 - c["hook_block_mass_kg"]
    return min(c["rated_capacity_kg"], winch)


def lift_off_ceiling_kg(cfg: Configuration) -> float:
    """The load above which a static lift-off is not refined (LIFT_OFF_CEILING): one that
    neither the capacity nor any EN 13001 floor at the crane's fastest hoisting can reach."""
    phi_2_max = phi_2_en13001("HC4", cfg.crane["hoisting_speed_max_m_per_s"])  # highest class
    return max(LIFT_OFF_CEILING, phi_2_max) * capacity_kg(cfg)


def slew_angles_deg(operations: tuple[Operation, ...], start_deg: float) -> np.ndarray:
    """Slew angles the operation passes (sampled every 10 deg, ends included)."""
    travel = sum(op.angle_deg for op in operations if isinstance(op, Slewing))
    n = max(1, math.ceil(abs(travel) / SLEW_SAMPLE_DEG))
    return np.asarray(start_deg + np.linspace(0.0, travel, n + 1))


def _state(
    cfg: Configuration, load: float, radius: float, boom: float, slew_deg: float, rope: float | None
) -> StaticState:
    return solve_for_radius(cfg.with_(load_kg=load), radius, boom, math.radians(slew_deg), rope)


@dataclass(frozen=True)
class StaticSweep:
    """Static support forces over the slew angles of an operation, affine in the load.

    Support forces are affine in the load to within the small change of boom deflection; the
    elevation that gives the radius is solved at the first angle for two loads and kept for the
    other angles (the radius changes with the slew angle only through the chassis tilt).
    """

    angles_deg: np.ndarray
    forces_unloaded_n: np.ndarray  # (angles, 4)
    slope_n_per_kg: np.ndarray  # (angles, 4)
    # (load kg, elevation rad, rope m) of the two reference states: more angles on demand
    references: tuple[tuple[float, float, float], ...] = ()

    def forces_n(self, load_kg: float) -> np.ndarray:
        return np.asarray(self.forces_unloaded_n + load_kg * self.slope_n_per_kg)


def sweep(
    cfg: Configuration,
    radius_m: float,
    boom_length_m: float,
    slew_deg: np.ndarray,
    rope_length_m: float | None = None,
) -> StaticSweep:
    m_b = min(1000.0, 0.5 * capacity_kg(cfg))  # a modest second load keeps the boom in range
    # and within its reach (near the smallest radius the boom deflects beyond it)
    reach = reach_kg(cfg, radius_m, boom_length_m, m_b, math.radians(slew_deg[0]), rope_length_m)
    if reach < m_b:
        m_b = max(1.0, 0.5 * reach)
    rows = []
    refs = []
    for load in (0.0, m_b):
        forces, ref = forces_along(cfg, load, radius_m, boom_length_m, slew_deg, rope_length_m)
        refs.append(ref)
        rows.append(forces)
    f0, fb = rows
    return StaticSweep(np.asarray(slew_deg), f0, (fb - f0) / m_b, tuple(refs))


def forces_along(
    cfg: Configuration,
    load_kg: float,
    radius_m: float,
    boom_length_m: float,
    slew_deg: np.ndarray,
    rope_length_m: float | None,
) -> tuple[np.ndarray, tuple[float, float, float]]:
    """Static support forces (angles, 4), N, at the elevation that gives the radius at the
    first angle, and that reference (load kg, elevation rad, rope m)."""
    ref = _state(cfg, load_kg, radius_m, boom_length_m, float(slew_deg[0]), rope_length_m)
    forces = support_forces_along_n(
        cfg.with_(load_kg=load_kg),
        boom_length_m,
        ref.elevation_rad,
        float(ref.q[ROPE]),
        [math.radians(a) for a in slew_deg],
    )
    return forces, (load_kg, ref.elevation_rad, float(ref.q[ROPE]))


def affine_lift_off_kg(sw: StaticSweep, reserve_n: float) -> np.ndarray:
    """(angles, 4): the load (kg) at which each support's static force falls to reserve_n, from
    the affine sweep; 0 where it is below the reserve with an empty hook already, whichever way
    the load moves it (a support on the boom's side lifts with no load: the crane tips
    backwards; the search then starts at no load and says so)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        roots = np.where(
            sw.slope_n_per_kg < 0, (reserve_n - sw.forces_unloaded_n) / sw.slope_n_per_kg, np.inf
        )
    return np.asarray(np.where(sw.forces_unloaded_n < reserve_n, 0.0, roots))


def _roots_at(
    cfg: Configuration, boom_length_m: float, sw: StaticSweep, angle_deg: float, reserve_n: float
) -> np.ndarray:
    """Per support, the load (kg) at which its static force falls to reserve_n at this angle."""
    (l0, e0, r0), (l1, e1, r1) = sw.references
    slew = [math.radians(angle_deg)]
    a = support_forces_along_n(cfg.with_(load_kg=l0), boom_length_m, e0, r0, slew)[0]
    b = support_forces_along_n(cfg.with_(load_kg=l1), boom_length_m, e1, r1, slew)[0]
    slope = (b - a) / (l1 - l0)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.asarray(np.where(slope < 0, (reserve_n - a) / slope, np.inf))


def _lowest_root_kg(
    cfg: Configuration, boom_length_m: float, sw: StaticSweep, angle_deg: float, reserve_n: float
) -> float:
    return float(np.min(_roots_at(cfg, boom_length_m, sw, angle_deg, reserve_n)))


def _worst_angle_deg(
    cfg: Configuration, boom_length_m: float, sw: StaticSweep, k: int, reserve_n: float
) -> float:
    """The sampled worst angle refined to a continuous minimum between its grid neighbours."""
    angles = sw.angles_deg
    if len(angles) < 2:
        return float(angles[k])
    lo = float(angles[max(k - 1, 0)])
    hi = float(angles[min(k + 1, len(angles) - 1)])
    lo, hi = min(lo, hi), max(lo, hi)
    found = scipy.optimize.minimize_scalar(
        lambda a: _lowest_root_kg(cfg, boom_length_m, sw, float(a), reserve_n),
        bounds=(lo, hi),
        method="bounded",
        options={"xatol": ANGLE_TOLERANCE_DEG},
    )
    best = float(found.x)
    sampled = float(angles[k])
    # bounded Brent finds a local minimum: never report one above the sampled value
    if _lowest_root_kg(cfg, boom_length_m, sw, best, reserve_n) > _lowest_root_kg(
        cfg, boom_length_m, sw, sampled, reserve_n
    ):
        return sampled
    return best


def static_liftoff(
    cfg: Configuration,
    radius_m: float,
    boom_length_m: float,
    sw: StaticSweep,
    reserve_n: float,
    rope_length_m: float | None = None,
    refine: bool = True,
) -> tuple[float, float, int]:
    """(load kg, slew deg, support) at which the smallest static support force hits reserve_n.

    From the affine sweep; refine: the worst angle as a continuous minimum (not the 10 deg
    grid), then secant steps with exact radius solves at that angle, up to LIFT_OFF_CEILING
    times the capacity (beyond it the sweep's estimate stands). 0 when a support is below the
    reserve with an empty hook (the sweep's unloaded forces are exact solves).
    """
    roots = affine_lift_off_kg(sw, reserve_n)
    k, i = np.unravel_index(int(np.argmin(roots)), roots.shape)
    m, angle = float(roots[k, i]), float(sw.angles_deg[k])
    if not math.isfinite(m):
        return math.inf, angle, int(i)
    if sw.forces_unloaded_n[k, i] < reserve_n:
        return 0.0, angle, int(i)
    if refine and sw.references:
        angle = _worst_angle_deg(cfg, boom_length_m, sw, int(k), reserve_n)
        i = np.int64(np.argmin(_roots_at(cfg, boom_length_m, sw, angle, reserve_n)))
    ceiling_kg = lift_off_ceiling_kg(cfg)
    for _ in range(3):
        m = max(0.0, m)
        if m > ceiling_kg:  # the sweep's estimate: never a limit there, and no equilibrium
            break  # is solved at loads the boom model was not built for
        try:
            f1 = _state(cfg, m, radius_m, boom_length_m, angle, rope_length_m).support_forces_n[i]
            m2 = m * 1.01 + 1.0
            f2 = _state(cfg, m2, radius_m, boom_length_m, angle, rope_length_m).support_forces_n[i]
        except InputRangeError:  # the boom does not reach the radius with that load (its reach,
            break  # model.statics.reach_kg, caps the answer): the sweep's estimate stands
        if f2 == f1:
            break
        step = (reserve_n - f1) * (m2 - m) / (f2 - f1)
        m += step
        if abs(step) < 0.01:
            break
    return max(0.0, m), angle, int(i)


def _lift_off_and_strength(
    q: LiftQuery, refine: bool
) -> tuple[StaticSweep, tuple[float, float, int], float]:
    """The sweep, the static lift-off (load kg, slew deg, support) and the strength limit, kg."""
    cfg = q.config
    angles = slew_angles_deg(q.operations, q.slew_start_deg)
    sw = sweep(cfg, q.radius_m, q.boom_length_m, angles, q.rope_length_m)
    lift = static_liftoff(
        cfg, q.radius_m, q.boom_length_m, sw, q.reserve.force_n, q.rope_length_m, refine
    )
    elevation = sw.references[0][1] if sw.references else math.radians(45.0)
    return sw, lift, _strength_kg(q, elevation)


def _strength_kg(q: LiftQuery, elevation_rad: float) -> float:
    return structural_capacity_along_kg(
        q.config, q.radius_m, q.boom_length_m, elevation_rad, q.operations
    )


def structural_kg(q: LiftQuery) -> float:
    """The strength limit alone (kg), the same number static_limits_of gives: at the elevation
    of the unloaded crane at the operation's first slew angle (its sweep's first reference)."""
    first_deg = float(slew_angles_deg(q.operations, q.slew_start_deg)[0])
    ref = _state(q.config, 0.0, q.radius_m, q.boom_length_m, first_deg, q.rope_length_m)
    return _strength_kg(q, ref.elevation_rad)


def static_screen(q: LiftQuery) -> tuple[float, StaticSweep]:
    """The lowest static limit of a query (lift-off on the 10 deg grid, capacity, strength), kg,
    and its sweep: the value the envelope ranks its cases by (model.bracket.case_screen_kg). The
    same number as the lowest of those three in static_limits_of(q, refine=False), without the
    tipping statics it does not need."""
    sw, (lift, _, _), strength = _lift_off_and_strength(q, refine=False)
    return lowest_static_kg(lift, capacity_kg(q.config), strength), sw


def static_limits_of(q: LiftQuery, refine: bool = True) -> tuple[StaticLimits, StaticSweep]:
    """Static lift-off, tipping and rated loads of a query, and the sweep they came from."""
    cfg = q.config
    sw, (lift, lift_angle, support), strength = _lift_off_and_strength(q, refine)
    tip, tip_angle = static_tipping(cfg, q.radius_m, sw.angles_deg, sw.forces_unloaded_n)
    fraction = ASME_FRACTION[cfg.support]
    cap = capacity_kg(cfg)
    return StaticLimits(
        lift_off_kg=lift,
        lift_off_slew_deg=lift_angle,
        lift_off_support=support,
        tipping_kg=tip,
        tipping_slew_deg=tip_angle,
        rated_asme_kg=min(cap, strength, fraction * tip),
        asme_fraction=fraction,
        capacity_kg=cap,
        structural_kg=strength,
    ), sw
