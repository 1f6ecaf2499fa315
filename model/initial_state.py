"""The static equilibrium a scenario starts from (initial conditions (32) of the paper)."""

from __future__ import annotations

import math

from model.errors import InputRangeError
from model.operations import load_on_ground
from model.statics import (
    StaticState,
    check_boom_length,
    default_rope_length_m,
    solve_for_radius,
    solve_static,
)
from model.types import Scenario
from model.validated_range import check_configuration


def initial_static(scenario: Scenario) -> StaticState:
    cfg = scenario.config
    check_configuration(cfg)
    ops = scenario.operations
    on_ground = load_on_ground(ops) is not None
    slew = math.radians(scenario.slew_start_deg)
    if scenario.radius_m is not None:
        return solve_for_radius(
            cfg, scenario.radius_m, scenario.boom_length_m, slew, scenario.rope_length_m, on_ground
        )
    if scenario.elevation_deg is None:
        raise InputRangeError("radius_m", None, "a radius or an elevation", "give one of them")
    check_boom_length(cfg, scenario.boom_length_m)
    e = math.radians(scenario.elevation_deg)
    rope = scenario.rope_length_m or default_rope_length_m(cfg, scenario.boom_length_m, e)
    return solve_static(cfg, scenario.boom_length_m, e, rope, slew, on_ground)
