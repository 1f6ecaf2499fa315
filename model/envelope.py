"""The uncertainty box of a query: ground corners and documented parameter bands as cases.

What the model cannot know enters as a band (the parameter set's ``band`` entries, the ground as
ranges). The answer is the minimum over the box; docs/model.md, section 8.2, gives the argument:

- Frame torsion k_tor and the levelling twist tau_0 redistribute the support forces along the
  diagonals, in either direction depending on the ground: both ends of their bands and the
  nominal k_tor are cases of their own (the answer is not monotone in k_tor).
- The outrigger stiffness c_h (in series with the ground under each pad) redistributes them
  too, and its static effect is too small to pick its worse end (0.1-0.3 % of the static
  lift-off against up to 3.3 % of the answer, mostly through the hold after the motion): both
  ends of its band are cases of their own.
- Every other banded value (masses, centres of gravity, stiffnesses) moves the static support
  forces nearly linearly: the end that lowers the governing support's static force (a signed
  static sensitivity at the nominal worst pose of each ground point) is taken. A band with no
  static effect (damping, the slewing drive's stiffness) is first taken at its lower end; the
  search flips each at the governing case by simulation and, where that lowers the margin,
  takes the box again with the worse ends too (model/search.py).
- The ground: every corner of the compressibility box, and its centre.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import replace

import numpy as np

from model.configuration import GRAVITY_M_PER_S2
from model.emergency import EmergencyStop
from model.operations import Luffing, Slewing
from model.parallel import map_in_threads
from model.probe import bearing_applies, bearing_capacity_n
from model.reach import reach_bands_of
from model.static_limits import static_limits_of
from model.statics import reach_kg, solve_for_radius, solve_static
from model.types import EnvelopeCase, LiftQuery, Quad

TORSION = "chassis_torsion_stiffness_n_m_per_rad"
TWIST = "levelling_twist_rad"
OUTRIGGER = "outrigger_stiffness_n_per_m"
GRID = (TORSION, TWIST, OUTRIGGER)  # both ends (and the nominal k_tor) are cases of their own
FOR_PADS = ", masses worst for the pads"  # the label's ending of the second parameter set
DAMPING = ("drive_damping_ratio", "ground_damping_ratio", "chassis_damping_s", "boom_damping_s")
SLEWING_DRIVE = "slewing_drive_stiffness_n_m_per_rad"
# sets the boom's and the slewing inertia's frequencies (model/band_points.py)
BOOM_MASS = "boom_mass_kg"
# No static effect: first taken at the lower end (damping: no credit for it; the slewing drive:
# the end the sensitivity table, docs/sensitivity.md, shows lowers the reference answer); which
# end is worse depends on the motion (a stiffer or better damped drive passes more of a fast
# stop to the crane), so model/search.py confirms each at the governing case by simulation.
DYNAMIC_ONLY = (*DAMPING, SLEWING_DRIVE)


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


def _static_worst_ends(q: LiftQuery, cp: Quad, bearing: bool = False) -> dict[str, float]:
    """For each banded mass, centre of gravity or stiffness: the end that moves the governing
    support's static force the unsafe way at the nominal worst pose, at the nominal static
    lift-off load or the capacity, whichever is lower (no answer exceeds the capacity, and far
    above it, e.g. 60 t at 2.5 m, the radius cannot be held and no equilibrium is solved).

    bearing False: the support that lifts off first, its force lowered. bearing True: the pad
    with the least room under its allowable (at no load or at that load, whichever is less),
    its force raised: a heavier crane presses its pads harder but lifts off later, so ground
    bearing needs ends of its own."""
    crane = q.config.crane
    cfg = q.config.with_(compressibility_mn_per_m3=cp)
    case_q = replace(q, config=cfg)
    limits, sw = static_limits_of(case_q, refine=False)
    load = min(limits.lift_off_kg, limits.capacity_kg)
    slew_deg, i = limits.lift_off_slew_deg, limits.lift_off_support
    if bearing:
        bears_n = bearing_capacity_n(case_q)
        room = np.stack([bears_n - sw.forces_n(0.0), bears_n - sw.forces_n(load)])
        at_load, k, pad = np.unravel_index(int(np.argmin(room)), room.shape)
        load, slew_deg, i = (load if at_load else 0.0), float(sw.angles_deg[k]), int(pad)
    slew = math.radians(slew_deg)
    # near the smallest radius the boom does not reach it with that load: at its reach, then
    load = min(load, reach_kg(cfg, q.radius_m, q.boom_length_m, load, slew, q.rope_length_m))
    ref = solve_for_radius(
        cfg.with_(load_kg=load), q.radius_m, q.boom_length_m, slew, q.rope_length_m
    )
    ends: dict[str, float] = {}
    for name, (lo, hi, _) in crane.bands.items():
        if name in GRID or name in DYNAMIC_ONLY:
            continue
        forces = []
        for value in (lo, hi):
            c = cfg.with_(crane=crane.with_values(**{name: value}), load_kg=load)
            st = solve_static(c, q.boom_length_m, ref.elevation_rad, float(ref.q[13]), slew)
            forces.append(float(st.support_forces_n[i]))
        lower_is_worse = not bearing
        ends[name] = lo if (forces[0] <= forces[1]) == lower_is_worse else hi
    return ends


_KEPT_SETS = 512  # (query, ground point) pairs whose parameter sets are kept, per crane set


def _parameter_sets(q: LiftQuery, cp: Quad) -> list[tuple[str, dict[str, float]]]:
    """(label, banded values) the grid of k_tor, twist and c_h is taken with at this ground
    point: the ends worst for lift-off and, where a pad may reach its bearing here
    (_pads_may_fail), those worst for the pads. Found at each point: which support lifts first
    and which pad has the least room change across a ground box, and with them the ends.

    Statics only (about 30 ms a point), and the same each time one query's box is built again
    (with other values of no static effect, for the mat advice, per estimate of capacity
    around): kept per crane parameter set, like its parameter vectors, keyed by everything
    else in the query (the parameter set's object stands for its values: a changed set is a
    new object, CraneParameters.with_values)."""
    key = (replace(q, config=replace(q.config, crane=None)), cp)  # type: ignore[arg-type]
    kept: dict[object, list[tuple[str, dict[str, float]]]] = q.config.crane.__dict__.setdefault(
        "_parameter_sets", {}
    )
    found = kept.get(key)
    if found is None:
        if len(kept) >= _KEPT_SETS:
            kept.clear()
        found = kept[key] = _parameter_sets_now(q, cp)
    return [(label, dict(values)) for label, values in found]


def _parameter_sets_now(q: LiftQuery, cp: Quad) -> list[tuple[str, dict[str, float]]]:
    sets = [("", _static_worst_ends(q, cp))]
    if bearing_applies(q):
        for_pads = _static_worst_ends(q, cp, bearing=True)
        if for_pads != sets[0][1] and _pads_may_fail(q, cp, for_pads):
            sets.append((FOR_PADS, for_pads))
    return sets


def _pads_may_fail(q: LiftQuery, cp: Quad, values: dict[str, float]) -> bool:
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
    allowance = 2.0 * top_kg * GRAVITY_M_PER_S2 + 0.1 * float(statics.max())
    bears_n = bearing_capacity_n(case_q)
    return bool(np.any(statics + allowance > bears_n))


def dynamic_ends(q: LiftQuery) -> dict[str, float]:
    """The first ends of the values with no static effect (DYNAMIC_ONLY): their lower ends."""
    bands = q.config.crane.bands
    return {name: bands[name][0] for name in DYNAMIC_ONLY if name in bands}


# How a case's label names a value with no static effect away from its first end.
DYNAMIC_WORDS = {
    "drive_damping_ratio": "drive damping {:.3g}",
    "ground_damping_ratio": "ground damping {:.3g}",
    "chassis_damping_s": "chassis damping {:.3g} s",
    "boom_damping_s": "boom damping {:.3g} s",
    SLEWING_DRIVE: "slewing drive {:.3g} N m/rad",
}
# How a case's label names each value it names (the grid's, the dynamic ones'; any other by
# its parameter name)
LABEL_WORDS = {
    TORSION: "k_tor {:.3g} N m/rad",
    TWIST: "twist {:+.1e} rad",
    OUTRIGGER: "outrigger {:.3g} N/m",
    **DYNAMIC_WORDS,
}


def _label_template(name: str) -> str:
    """The words a case's label names this parameter's value with (LABEL_WORDS, else 'name
    value'), its value as a format field."""
    return LABEL_WORDS.get(name, name + " {:.4g}")


def label_words(name: str, value: float) -> str:
    """How a case's label names a parameter's value."""
    return _label_template(name).format(value)


def names_value(part: str, name: str) -> bool:
    """Whether a part of a case's label (between commas) names this parameter's value."""
    return part.startswith(_label_template(name).split("{")[0])


def dynamic_label(q: LiftQuery, dynamic: dict[str, float]) -> str:
    """A case label's ending naming the values with no static effect not at their first ends."""
    first = dynamic_ends(q)
    moved = [
        label_words(name, value) for name, value in dynamic.items() if first.get(name) != value
    ]
    return (", " + ", ".join(moved)) if moved else ""


def cases(q: LiftQuery, dynamic: dict[str, float] | None = None) -> list[EnvelopeCase]:
    """Every case the answer is the minimum over (the nominal set alone without the envelope).

    dynamic: the values with no static effect in every case (default: dynamic_ends)."""
    crane = q.config.crane
    points = ground_points(q)
    if not q.envelope:
        return [EnvelopeCase(f"{label}, nominal parameters", cp) for label, cp in points]
    dynamic = dynamic_ends(q) if dynamic is None else dynamic
    ending = dynamic_label(q, dynamic)
    out: list[EnvelopeCase] = []
    # the signs of the mass and centre-of-gravity effects, at each ground point (statics only)
    sets_at = map_in_threads(lambda point: _parameter_sets(q, point[1]), points)
    k_lo, k_hi, _ = crane.bands.get(TORSION, (crane[TORSION], crane[TORSION], ""))
    t_lo, t_hi, _ = crane.bands.get(TWIST, (0.0, 0.0, ""))
    c_lo, c_hi, _ = crane.bands.get(OUTRIGGER, (crane[OUTRIGGER], crane[OUTRIGGER], ""))
    for (label, cp), sets in zip(points, sets_at, strict=True):
        for suffix, base in sets:
            for k_tor in sorted({k_lo, crane[TORSION], k_hi}):
                for twist in sorted({0.0} if k_tor == 0.0 else {t_lo, t_hi}):
                    for c_h in sorted({c_lo, c_hi}):
                        grid = {TORSION: k_tor, TWIST: twist, OUTRIGGER: c_h}
                        params = base | dynamic | grid
                        name = ", ".join([label, *(label_words(n, v) for n, v in grid.items())])
                        name += f"{suffix}{ending}"
                        out.append(EnvelopeCase(name, cp, params))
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
    return replace(
        q,
        config=cfg,
        ground_ranges=None,
        envelope=False,
        operations=operations,
        # the nominal comparison (no parameters): its own reach
        reach_bands=reach_bands_of(q) if case.parameters else (),
    )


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
