"""What the statics allow a case before any simulation: the rank its screen gives it in the
box, and the cap on its search (capacity, strength, the boom's reach, the EN 13001 floor)."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from model.empty_hook import empty_hook_forces_n, stands_empty_hook
from model.en13001 import hoisting_factor_en13001
from model.operations import load_on_ground
from model.probe import bearing_applies, bearing_capacity_n
from model.reach import query_reach_kg
from model.static_limits import (
    StaticSweep,
    capacity_kg,
    static_limits_of,
    static_screen,
    structural_kg,
)
from model.types import LiftQuery, StaticLimits


def case_screen_kg(q: LiftQuery) -> float:
    """The value the envelope ranks a case by (model/search.py), kg: its lowest static limit
    (model.static_limits.static_screen, and the static bearing where it applies), or 0 where
    the crane does not stand with an empty hook, so that such a case ranks first (its search
    answers 0 kg) and is never only checked at the answer."""
    kg, sw = static_screen(q)
    if not stands_empty_hook(q, empty_hook_forces_n(q, sw)):
        return 0.0
    # where the bearing applies, the load at which a static pad pressure reaches the allowable
    # is a static limit too: the cases whose pads give first rank first
    return min(kg, static_bearing_kg(q, sw)) if bearing_applies(q) else kg


def static_cap_or_empty_kg(q: LiftQuery) -> float:
    """static_cap_kg, or 0 where the crane does not stand with an empty hook (a check of a load
    at every case, model.search.kept_at_every_case, then never clears the case)."""
    return static_cap_kg(q) if stands_empty_hook(q, empty_hook_forces_n(q)) else 0.0


def static_bearing_kg(q: LiftQuery, sw: StaticSweep) -> float:
    """Load (kg) at which a static pad pressure reaches the allowable along the operation (0 when
    the crane's own weight already exceeds it): where the search starts, not an answer."""
    room = bearing_capacity_n(q) - sw.forces_unloaded_n
    if np.any(room <= 0.0):
        return 0.0
    with np.errstate(divide="ignore", invalid="ignore"):
        loads = np.where(sw.slope_n_per_kg > 0, room / sw.slope_n_per_kg, np.inf)
    return float(np.min(loads))


def static_cap(q: LiftQuery) -> tuple[float, str, StaticLimits, StaticSweep]:
    """The highest load the search may answer before any simulation (kg, on the 0.1 kg grid,
    rounded down), what sets it ('capacity', 'structure', 'reach' or 'hoisting-factor'), and
    the static limits and sweep it came from."""
    limits, sw = static_limits_of(q)
    cap, cap_limit = _cap(q, limits.capacity_kg, limits.structural_kg, lambda: limits.lift_off_kg)
    return cap, cap_limit, limits, sw


def static_cap_kg(q: LiftQuery) -> float:
    """static_cap's load alone, the same number, without the static limits it does not use:
    the static lift-off (its continuous worst angle and exact solves, most of their cost) only
    for a lift off the ground, where the EN 13001 floor takes it in."""
    return _cap(
        q, capacity_kg(q.config), structural_kg(q), lambda: static_limits_of(q)[0].lift_off_kg
    )[0]


def _cap(
    q: LiftQuery, capacity: float, structural: float, lift_off_kg: Callable[[], float]
) -> tuple[float, str]:
    cap, cap_limit = capacity, "capacity"
    if structural < cap:
        cap, cap_limit = structural, "structure"
    # the boom deflects with the load: above its reach it cannot hold the radius at all (a
    # load lifted off the ground too: once it hangs, the statics of the answer are solved)
    reach = query_reach_kg(q, cap)
    if reach < cap:
        cap, cap_limit = reach, "reach"
    phi_2 = hoisting_factor_en13001(q.config, q.operations, q.hoisting_class)
    # EN 13001-2 is the floor for a lift off the ground: at most static lift-off / phi_2
    if load_on_ground(q.operations) is not None and phi_2 is not None:
        floor_kg = lift_off_kg() / phi_2
        if floor_kg < cap:
            cap, cap_limit = floor_kg, "hoisting-factor"
    return math.floor(cap * 10.0) / 10.0, cap_limit


__all__ = [
    "case_screen_kg",
    "static_bearing_kg",
    "static_cap",
    "static_cap_kg",
    "static_cap_or_empty_kg",
]
