"""The static worst ends of the banded masses, centres of gravity and stiffnesses of a case.

Each such value moves the static support forces nearly linearly, so the end that lowers a
case's static limit most is, for each value, the end that moves the governing support's force
the unsafe way: lowers it for lift-off, raises it for ground bearing (docs/model.md 8.2). Which
support governs is the catch: the levelling twist loads one diagonal and relieves the other,
k_tor and the outrigger stiffness shift the shares, and the ends themselves move the forces
(seed 404's query 29: the masses worst for S2, found at the nominal grid, left S3 2.97 kN over
its allowable at a twist of -2e-3 rad). So:

- at each ground point, at the nominal grid: every support that can govern (targets), each at
  its own worst slew angle and its own limit, and the ends worst for each (candidate sets);
- in each grid cell: the set that gives the cell's static limit lowest, at the targets' slew
  angles, from the cell's own sweep with each set's shift of the forces added (statics are
  linear in these values to second order); where two sets come within TIE_FRACTION of each
  other, each is solved with its own values.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from model.configuration import GRAVITY_M_PER_S2
from model.probe import bearing_capacity_n
from model.static_caps import static_bearing_kg
from model.static_limits import StaticSweep, affine_lift_off_kg, static_limits_of, sweep
from model.statics import reach_kg, solve_for_radius, solve_static
from model.types import LiftQuery, Quad

TIE_FRACTION = 0.02  # predicted limits this close: each set solved with its own values
# Another support's set whose static limit in a cell comes within this fraction of the worst
# set's is a case of its own too: which support governs is then the motion's to decide (a band
# audit, seed 405 query 39: a fast slew whose cell at twist +2e-3 had the carrier's centre of
# gravity worst for S2, 3.1 % below S3's set statically, while S3 lifted in the hold by 671 N
# with S3's).
NEAR_FRACTION = 0.10


@dataclass(frozen=True)
class Target:
    """Where one support's static force decides a limit: the support (0..3), the slew angle
    (deg) and the load (kg) at which its ends are taken."""

    support: int
    slew_deg: float
    load_kg: float


@dataclass(frozen=True)
class Candidates:
    """The distinct sets of ends worst for each target support (the most critical first), and
    each set's shift of the static forces from the nominal values' at the point's angles:
    (unloaded, N; slope, N/kg), each (angles, 4)."""

    sets: list[dict[str, float]]
    shifts: list[tuple[np.ndarray, np.ndarray]]
    supports: list[int]  # the support each set is worst for (the first target it came from)


@dataclass(frozen=True)
class PointStatics:
    """What one ground point's cells choose their sets from (nominal grid)."""

    angles_deg: np.ndarray  # every target's slew angle
    nominal: StaticSweep  # at those angles, nominal values
    top_kg: float  # the highest target load
    lift_off: Candidates
    pads: Candidates | None  # None: the bearing does not apply


def point_statics(
    q: LiftQuery, point_q: LiftQuery, bearing: bool, skip: tuple[str, ...]
) -> PointStatics:
    """The targets and candidate sets of one ground point (point_q: the query at that point).

    q: the query whose crane holds the bands; skip: the banded values not chosen here."""
    lift_at = targets(point_q, bearing=False)
    pads_at = targets(point_q, bearing=True) if bearing else []
    at = lift_at + pads_at
    angles = np.array(sorted({t.slew_deg for t in at}))
    nominal = sweep_at(point_q, angles)

    def candidates(at: list[Target], bearing: bool) -> Candidates:
        sets: list[dict[str, float]] = []
        supports: list[int] = []
        for target in at:
            ends = ends_for(q, point_q, target, bearing, skip)
            if ends not in sets:
                sets.append(ends)
                supports.append(target.support)
        shifts = []
        for ends in sets:
            sw = sweep_at(with_values(point_q, ends), angles)
            shifts.append(
                (
                    sw.forces_unloaded_n - nominal.forces_unloaded_n,
                    sw.slope_n_per_kg - nominal.slope_n_per_kg,
                )
            )
        return Candidates(sets, shifts, supports)

    return PointStatics(
        angles_deg=angles,
        nominal=nominal,
        top_kg=max((t.load_kg for t in at), default=0.0),
        lift_off=candidates(lift_at, bearing=False),
        pads=candidates(pads_at, bearing=True) if bearing else None,
    )


def targets(case_q: LiftQuery, bearing: bool) -> list[Target]:
    """Every support that can govern the case's static limit, the most critical first.

    bearing False: each support that unloads as the load rises, at its own least static
    lift-off load along the operation (capped at the capacity). bearing True: each pad the load
    presses harder, at the load at which it reaches its allowable (capped at the lowest of the
    lift-off load and the capacity), and the pad with the least room with no load."""
    limits, sw = static_limits_of(case_q, refine=False)
    top_kg = min(limits.lift_off_kg, limits.capacity_kg)
    if bearing:
        room_n = bearing_capacity_n(case_q) - sw.forces_unloaded_n
        found = _first_reach(room_n, sw.slope_n_per_kg, sw, top_kg)
        k, pad = np.unravel_index(int(np.argmin(room_n)), room_n.shape)
        found.append(Target(int(pad), float(sw.angles_deg[k]), 0.0))
    else:
        reserve_n = case_q.reserve.force_n
        found = _first_reach(sw.forces_unloaded_n - reserve_n, -sw.slope_n_per_kg, sw, top_kg)
        if not found:  # no support unloads as the load rises (near the smallest radius):
            # the one the static lift-off names, at the capacity
            found = [Target(limits.lift_off_support, limits.lift_off_slew_deg, top_kg)]
    unique: list[Target] = []
    for t in found:
        if t not in unique:
            unique.append(t)
    return unique


def _first_reach(
    room_n: np.ndarray, closing_n_per_kg: np.ndarray, sw: StaticSweep, top_kg: float
) -> list[Target]:
    """Per support whose room (angles, 4) closes as the load rises: where it closes first."""
    found = []
    for i in range(room_n.shape[1]):
        closing = closing_n_per_kg[:, i] > 0.0
        if not np.any(closing):
            continue
        loads = np.where(
            closing,
            np.maximum(room_n[:, i], 0.0) / np.where(closing, closing_n_per_kg[:, i], 1.0),
            np.inf,
        )
        k = int(np.argmin(loads))
        found.append(
            (float(loads[k]), Target(i, float(sw.angles_deg[k]), min(float(loads[k]), top_kg)))
        )
    return [t for _, t in sorted(found, key=lambda pair: pair[0])]


def ends_for(
    q: LiftQuery, case_q: LiftQuery, target: Target, bearing: bool, skip: tuple[str, ...]
) -> dict[str, float]:
    """For each banded value not in skip: the end that moves the target support's static force
    the unsafe way (lower for lift-off, higher for bearing) at the target's pose and load.

    q: the query whose crane holds the bands; case_q: the case's point query (its values)."""
    cfg = case_q.config
    slew = math.radians(target.slew_deg)
    # near the smallest radius the boom does not reach it with that load: at its reach, then
    load = min(
        target.load_kg,
        reach_kg(cfg, q.radius_m, q.boom_length_m, target.load_kg, slew, q.rope_length_m),
    )
    ref = solve_for_radius(
        cfg.with_(load_kg=load), q.radius_m, q.boom_length_m, slew, q.rope_length_m
    )
    ends: dict[str, float] = {}
    for name, (lo, hi, _) in q.config.crane.bands.items():
        if name in skip:
            continue
        forces = []
        for value in (lo, hi):
            c = cfg.with_(crane=cfg.crane.with_values(**{name: value}), load_kg=load)
            st = solve_static(c, q.boom_length_m, ref.elevation_rad, float(ref.q[13]), slew)
            forces.append(float(st.support_forces_n[target.support]))
        lower_is_worse = not bearing
        ends[name] = lo if (forces[0] <= forces[1]) == lower_is_worse else hi
    return ends


def worst_sets(
    statics: PointStatics, cell_q: LiftQuery, cell: StaticSweep, bearing: bool
) -> list[tuple[int, dict[str, float]]]:
    """(support, values) of the candidate set that gives the cell's static limit lowest, then
    of every other whose limit comes within NEAR_FRACTION of it (cell: the cell's sweep at the
    point's angles with the nominal masses). Limits are predicted by superposition of each
    set's shift on the cell's sweep; those that may come within NEAR_FRACTION + TIE_FRACTION of
    the least are solved with their own values."""
    found = statics.pads if bearing else statics.lift_off
    assert found is not None  # a pads' set is asked only where the bearing applies
    pairs = list(zip(found.supports, found.sets, strict=True))
    if len(pairs) == 1:
        return [(pairs[0][0], dict(pairs[0][1]))]
    predicted = [
        _limit_kg(
            cell_q,
            replace(
                cell,
                forces_unloaded_n=cell.forces_unloaded_n + d0,
                slope_n_per_kg=cell.slope_n_per_kg + d1,
            ),
            bearing,
        )
        for d0, d1 in found.shifts
    ]
    predicted = [-math.inf if math.isnan(kg) else kg for kg in predicted]  # unknown: worst
    reach = 1.0 + NEAR_FRACTION + TIE_FRACTION
    close = [k for k, kg in enumerate(predicted) if kg <= min(predicted) * reach + 1.0]
    if len(close) == 1:
        return [(pairs[close[0]][0], dict(pairs[close[0]][1]))]
    angles = statics.angles_deg
    exact = {
        k: _limit_kg(cell_q, sweep_at(with_values(cell_q, found.sets[k]), angles), bearing)
        for k in close
    }
    order = sorted(exact, key=lambda k: -math.inf if math.isnan(exact[k]) else exact[k])
    least = exact[order[0]]
    return [
        (pairs[k][0], dict(pairs[k][1]))
        for k in order
        if k == order[0] or exact[k] <= least * (1.0 + NEAR_FRACTION) + 1.0
    ]


def _limit_kg(case_q: LiftQuery, sw: StaticSweep, bearing: bool) -> float:
    """The static limit of a sweep, kg (affine in the load): the lowest lift-off load of any
    support, or (bearing) the lower of it and the load at which a pad reaches its allowable."""
    lift_kg = float(np.min(affine_lift_off_kg(sw, case_q.reserve.force_n)))
    return min(lift_kg, static_bearing_kg(case_q, sw)) if bearing else lift_kg


def sweep_at(case_q: LiftQuery, angles_deg: np.ndarray) -> StaticSweep:
    """The static sweep at these slew angles alone (a few ms, not the operation's)."""
    cfg = case_q.config
    return sweep(cfg, case_q.radius_m, case_q.boom_length_m, angles_deg, case_q.rope_length_m)


def grid_shift_n(statics: PointStatics, cells: list[StaticSweep]) -> float:
    """The most any grid cell moves a support's static force from the nominal grid's, N, at the
    point's angles, with no load and at the highest target load (nominal masses)."""
    loads = (0.0, statics.top_kg)
    return max(
        (
            float(np.max(np.abs(sw.forces_n(kg) - statics.nominal.forces_n(kg))))
            for sw in cells
            for kg in loads
        ),
        default=0.0,
    )


def with_values(case_q: LiftQuery, values: dict[str, float]) -> LiftQuery:
    """The point query with these crane values."""
    crane = case_q.config.crane.with_values(**values)
    return replace(case_q, config=case_q.config.with_(crane=crane))


def pads_may_fail(
    q: LiftQuery, cp: Quad, values: dict[str, float], grid_shift_n: float = 0.0
) -> bool:
    """Whether a pad may reach its allowable with these banded values on this ground: its static
    force anywhere along the operation, with no load or at the highest load an answer can have
    (the lowest static limit L), plus a dynamic allowance of 2 L g + 0.1 x the largest static
    support force, exceeds what its ground bears. The allowance covers the load's sway (at most
    25 deg: a horizontal force of 0.47 L g at the boom tip, about 1.1 L g at a pad over the
    track), a snatch when hoisting (EN 13001 phi_2 - 1 <= 0.4) and the crane's own vibration;
    the largest dynamic increment over the static force at the start in 30 random searches was
    1.32 x the largest static support force, most of it the static change along the slew
    (docs/model.md 8.2). Below it, the lift-off set's cases stand for these values too."""
    crane = q.config.crane.with_values(**values)
    case_q = replace(q, config=q.config.with_(crane=crane, compressibility_mn_per_m3=cp))
    limits, sw = static_limits_of(case_q, refine=False)
    top_kg = limits.lowest_kg
    statics = np.stack([sw.forces_n(0.0), sw.forces_n(top_kg)])
    allowance = 2.0 * top_kg * GRAVITY_M_PER_S2 + 0.1 * float(statics.max()) + grid_shift_n
    bears_n = bearing_capacity_n(case_q)
    return bool(np.any(statics + allowance > bears_n))
