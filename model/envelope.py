"""The uncertainty box of a query: ground corners and documented parameter bands as cases.

What the model cannot know enters as a band (the parameter set's ``band`` entries, the ground as
ranges). The answer is the minimum over the box; docs/model.md, section 8.2, gives the argument:

- Frame torsion k_tor and the levelling twist tau_0 redistribute the support forces along the
  diagonals, in either direction depending on the ground: both ends of their bands and the
  nominal k_tor are cases of their own (the answer is not monotone in k_tor).
- Every other banded value (masses, centres of gravity, stiffnesses) moves the static support
  forces nearly linearly: the end that lowers the governing support's static force (a signed
  static sensitivity at the nominal worst pose) is taken. A band with no static effect takes the
  end that the sensitivity table shows is worse. Damping always takes its lower end.
- The ground: every corner of the compressibility box, and its centre.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import replace

from model.emergency import EmergencyStop
from model.operations import Luffing, Slewing
from model.static_limits import static_limits_of
from model.statics import solve_for_radius, solve_static
from model.types import EnvelopeCase, LiftQuery, Quad

TORSION = "chassis_torsion_stiffness_n_m_per_rad"
TWIST = "levelling_twist_rad"
DAMPING = ("drive_damping_ratio", "ground_damping_ratio", "chassis_damping_s", "boom_damping_s")
# No static effect: the end the sensitivity table (docs/sensitivity.md) shows lowers the answer.
DYNAMIC_ONLY_WORST = {"slewing_drive_stiffness_n_m_per_rad": "min"}


def ground_points(q: LiftQuery) -> list[tuple[str, Quad]]:
    """(label, c_p per support, MN/m^3): every corner of the ground box, then its centre."""
    if q.ground_ranges is None:
        cp = q.config.compressibility_mn_per_m3
        return [("given ground", cp)]
    ends = [(r.min_mn_per_m3, r.max_mn_per_m3) for r in q.ground_ranges]
    seen: dict[Quad, str] = {}
    for choice in itertools.product((0, 1), repeat=4):
        corner: Quad = (
            ends[0][choice[0]],
            ends[1][choice[1]],
            ends[2][choice[2]],
            ends[3][choice[3]],
        )
        if corner not in seen:
            seen[corner] = "ground corner " + "".join("+" if c else "-" for c in choice)
    mid = [0.5 * (lo + hi) for lo, hi in ends]
    centre: Quad = (mid[0], mid[1], mid[2], mid[3])
    if centre not in seen:
        seen[centre] = "ground centre"
    return [(label, point) for point, label in seen.items()]


def _static_worst_ends(q: LiftQuery, cp: Quad) -> dict[str, float]:
    """For each banded mass, centre of gravity or stiffness: the end that lowers the governing
    support's static force at the nominal worst pose, at the nominal static lift-off load or
    the capacity, whichever is lower (no answer exceeds the capacity, and far above it, e.g.
    60 t at 2.5 m, the radius cannot be held and no equilibrium is solved)."""
    crane = q.config.crane
    cfg = q.config.with_(compressibility_mn_per_m3=cp)
    limits, _ = static_limits_of(replace(q, config=cfg), refine=False)
    load = min(limits.lift_off_kg, limits.capacity_kg)
    slew = math.radians(limits.lift_off_slew_deg)
    ref = solve_for_radius(
        cfg.with_(load_kg=load), q.radius_m, q.boom_length_m, slew, q.rope_length_m
    )
    i = limits.lift_off_support
    ends: dict[str, float] = {}
    for name, (lo, hi, _) in crane.bands.items():
        if name in (TORSION, TWIST) or name in DAMPING:
            continue
        if name in DYNAMIC_ONLY_WORST:
            ends[name] = lo if DYNAMIC_ONLY_WORST[name] == "min" else hi
            continue
        forces = []
        for value in (lo, hi):
            c = cfg.with_(crane=crane.with_values(**{name: value}), load_kg=load)
            st = solve_static(c, q.boom_length_m, ref.elevation_rad, float(ref.q[13]), slew)
            forces.append(float(st.support_forces_n[i]))
        ends[name] = lo if forces[0] <= forces[1] else hi
    return ends


def cases(q: LiftQuery) -> list[EnvelopeCase]:
    """Every case the answer is the minimum over (the nominal set alone without the envelope)."""
    crane = q.config.crane
    points = ground_points(q)
    if not q.envelope:
        return [EnvelopeCase(f"{label}, nominal parameters", cp) for label, cp in points]
    out: list[EnvelopeCase] = []
    # the signs of the mass and centre-of-gravity effects, found once at the box's centre
    base = _static_worst_ends(q, points[-1][1])
    base.update({name: crane.bands[name][0] for name in DAMPING if name in crane.bands})
    for label, cp in points:
        k_lo, k_hi, _ = crane.bands.get(TORSION, (crane[TORSION], crane[TORSION], ""))
        t_lo, t_hi, _ = crane.bands.get(TWIST, (0.0, 0.0, ""))
        for k_tor in sorted({k_lo, crane[TORSION], k_hi}):
            for twist in sorted({0.0} if k_tor == 0.0 else {t_lo, t_hi}):
                params = dict(base) | {TORSION: k_tor, TWIST: twist}
                out.append(
                    EnvelopeCase(
                        f"{label}, k_tor {k_tor:.3g} N m/rad, twist {twist:+.1e} rad", cp, params
                    )
                )
    return out


def nominal_case(q: LiftQuery, cp: Quad) -> EnvelopeCase:
    return EnvelopeCase("nominal parameters", cp)


def case_query(q: LiftQuery, case: EnvelopeCase) -> LiftQuery:
    """The point query of one case: its ground, its parameter values, its emergency stop."""
    crane = q.config.crane.with_values(**case.parameters) if case.parameters else q.config.crane
    cfg = q.config.with_(crane=crane, compressibility_mn_per_m3=case.compressibility_mn_per_m3)
    operations = tuple(
        replace(op, emergency_stop=_stop_of(op.emergency_stop, case.emergency_stop_s))
        if isinstance(op, Slewing | Luffing) and op.emergency_stop is not None
        else op
        for op in q.operations
    )
    return replace(q, config=cfg, ground_ranges=None, envelope=False, operations=operations)


def worst_stop_asked(q: LiftQuery) -> Slewing | Luffing | None:
    """The operation whose emergency stop is asked at the worst moment (at most one is)."""
    for op in q.operations:
        stop = op.emergency_stop if isinstance(op, Slewing | Luffing) else None
        if stop is not None and stop.at_s is None:
            return op  # type: ignore[return-value]
    return None


def _stop_of(stop: EmergencyStop, at_s: float | None) -> EmergencyStop | None:
    if stop.at_s is not None:  # a stop at a given moment stays as asked
        return stop
    return None if at_s is None else replace(stop, at_s=at_s)
