"""The boom's reach over the uncertainty box: the heaviest load every parameter set in the bands
still holds at the radius (docs/model.md 5).

The smallest loaded radius (model.statics.smallest_radius_m) grows with the load as the boom
deflects, and moves with every banded value that deflects the boom or tilts the carrier: the
boom's and hook block's masses and how the boom's mass is spread over its sections (up to 13 mm
on the 20 m boom), the carrier's and superstructure's masses and centres of gravity, the frame's
torsion stiffness, the levelling twist and the outriggers' stiffness (up to 10 mm on mixed
ground; measured, docs/model.md 5). Each enters nearly linearly, so its worse end for the reach
is the one with the larger smallest radius, taken for all together: the worst corner. Its
reach is the query's, with model.statics.REACH_MARGIN_M for what the linear sum leaves out.
"""

from __future__ import annotations

import math

from model.configuration import Configuration
from model.statics import reach_kg, smallest_radius_m
from model.types import LiftQuery

# Far from the smallest radius no value of the bands can bring the reach below the load: the
# measured effects add up to at most about 60 mm (every value at its worse end)
REACH_SCREEN_M = 0.25


def query_reach_kg(q: LiftQuery, up_to_kg: float) -> float:
    """The query's reach (kg, 0.1 kg grid, rounded down; math.inf at or above up_to_kg): over
    its bands (reach_bands_of: an envelope query's or its case's), else at its
    own parameter values. The radius is that at the operation's start."""
    slew_rad = math.radians(q.slew_start_deg)
    config = _worst_for_reach(q, reach_bands_of(q), up_to_kg, slew_rad)
    return reach_kg(config, q.radius_m, q.boom_length_m, up_to_kg, slew_rad, q.rope_length_m)


def reach_bands_of(q: LiftQuery) -> tuple[tuple[str, float, float], ...]:
    """The bands the boom's reach of q is taken over (LiftQuery.reach_bands)."""
    if q.reach_bands:
        return q.reach_bands
    if not q.envelope:
        return ()
    return tuple((n, lo, hi) for n, (lo, hi, _) in sorted(q.config.crane.bands.items()))


def _worst_for_reach(
    q: LiftQuery, bands: tuple[tuple[str, float, float], ...], load_kg: float, slew_rad: float
) -> Configuration:
    """q's configuration with every banded value at the end with the larger smallest radius (at
    load_kg), or as it is where the radius is far from the smallest or there are no bands."""
    config, boom, rope = q.config, q.boom_length_m, q.rope_length_m
    if not bands:
        return config
    loaded = config.with_(load_kg=load_kg)
    if smallest_radius_m(loaded, boom, slew_rad, rope) <= q.radius_m - REACH_SCREEN_M:
        return config
    crane = config.crane
    worst: dict[str, float] = {}
    for name, low, high in bands:
        at_low, at_high = (
            smallest_radius_m(at, boom, slew_rad, rope)
            for at in (loaded.with_(crane=crane.with_values(**{name: v})) for v in (low, high))
        )
        if at_low != at_high:
            worst[name] = low if at_low > at_high else high
    return config.with_(crane=crane.with_values(**worst)) if worst else config
