"""An unreachable radius is refused with the reachable range stated inwards (model.statics.
solve_for_radius): a radius the message names as allowed is never one it refused. Fails on the
rounding to the nearest 0.01 m before session 15: a random search asked 3.6 m on the 18.74 m
boom and was told "allowed: 3.60 to 17.75 m"."""

from __future__ import annotations

import math
import re

import pytest

from model.configuration import Configuration
from model.errors import InputRangeError
from model.statics import default_rope_length_m, solve_for_radius, solve_static

BOOMS_M = [8.5 + 0.37 * k for k in range(34)]  # across the boom's range, 8.5-20.7 m


def _smallest_radius_m(config: Configuration, boom_m: float) -> float:
    elevation = math.radians(config.crane["boom_elevation_max_deg"])
    rope = default_rope_length_m(config, boom_m, elevation)
    return solve_static(config, boom_m, elevation, rope).radius_m


def test_the_stated_range_never_holds_a_refused_radius() -> None:
    config = Configuration()
    rounded_down = [(b, r) for b in BOOMS_M if round(r := _smallest_radius_m(config, b), 2) < r]
    assert rounded_down, "no boom whose smallest radius rounds down: widen BOOMS_M"
    for boom_m, smallest_m in rounded_down[:3]:
        asked = round(smallest_m, 2)  # just below the smallest reachable radius
        with pytest.raises(InputRangeError) as refused:
            solve_for_radius(config, asked, boom_m)
        low, high = (float(x) for x in re.findall(r"\d+\.\d+", refused.value.allowed)[:2])
        assert asked < low < high
        assert low - smallest_m < 0.01
        solve_for_radius(config, low, boom_m)  # the range's own end is reachable
