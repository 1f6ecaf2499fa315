"""The crane's strength as a table: the load moment its boom and outriggers may carry.

No section properties of an AD-16-class boom are published, so the strength enters as a
published chart of a comparable crane (issue 8's second way): the KATO KR-22H's rated loads in
its strength-limited range (crane-data.md: 22 t at 3.0 m on the 6.7 m boom, 12 t at 6.0 m on
11.0 m, 8 t at 6.5 m on 21.6 m) scaled by 16/22 to a 16 t crane give a structural load moment
(rated load + hook block) x radius of about 48 t m on the retracted boom (crane-data.md: 16 t at
about 3 m) falling to about 38 t m on the fully extended boom. Between them it is interpolated
linearly in the boom length. Charts are printed with their partial factors (EN 13001) applied,
so the table is used as it is.
"""

from __future__ import annotations

import math

from model.configuration import Configuration
from model.operations import Luffing, Operation, Telescoping


def load_moment_kg_m(cfg: Configuration, boom_length_m: float) -> float:
    """Structural load moment (suspended mass x radius) allowed at this boom length, kg m."""
    c = cfg.crane
    lo, hi = c["boom_length_min_m"], c["boom_length_max_m"]
    f = min(1.0, max(0.0, (boom_length_m - lo) / (hi - lo)))
    retracted = c["structural_load_moment_retracted_kg_m"]
    return retracted + f * (c["structural_load_moment_extended_kg_m"] - retracted)


def structural_capacity_kg(cfg: Configuration, radius_m: float, boom_length_m: float) -> float:
    """Payload (kg) the strength table allows at this radius and boom length (hook deducted)."""
    moment = load_moment_kg_m(cfg, boom_length_m)
    return max(0.0, moment / radius_m - cfg.crane["hook_block_mass_kg"])


def structural_capacity_along_kg(
    cfg: Configuration,
    radius_m: float,
    boom_length_m: float,
    elevation_rad: float,
    operations: tuple[Operation, ...],
) -> float:
    """The strength limit at the start and at the end of the operation, whichever is lower:
    luffing down and telescoping move the load out (radius from the boom geometry)."""
    e_end = elevation_rad + sum(
        math.radians(op.angle_deg) for op in operations if isinstance(op, Luffing)
    )
    l_end = boom_length_m + sum(op.distance_m for op in operations if isinstance(op, Telescoping))
    r_end = max(0.5, radius_m + l_end * math.cos(e_end) - boom_length_m * math.cos(elevation_rad))
    return min(
        structural_capacity_kg(cfg, radius_m, boom_length_m),
        structural_capacity_kg(cfg, r_end, l_end),
    )
