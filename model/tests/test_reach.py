"""The boom's reach (model.statics): the loaded radius grows with the load as the boom deflects.

An unreachable radius is refused with the reachable range stated inwards (solve_for_radius): a
radius the message names as allowed is never one it refused (fails on the rounding to the
nearest 0.01 m before session 15: a random search asked 3.6 m on the 18.74 m boom and was told
"allowed: 3.60 to 17.75 m"). A reachable radius that a heavier load no longer reaches caps the
answer at the reach (limit "reach"), instead of refusing the query."""

from __future__ import annotations

import math
import re

import pytest

from model.bracket import probe, search_case
from model.configuration import Configuration
from model.envelope import case_query
from model.errors import InputRangeError
from model.operations import Slewing
from model.search import max_load
from model.statics import default_rope_length_m, smallest_radius_m, solve_for_radius, solve_static
from model.types import LiftQuery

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


FIRM = Configuration(compressibility_mn_per_m3=(200.0,) * 4, mat_area_m2=(2.0,) * 4)
BOOM_M = 14.0


def _near_the_smallest_radius() -> LiftQuery:
    radius = round(smallest_radius_m(FIRM, BOOM_M) + 0.05, 2)
    return LiftQuery(
        config=FIRM, radius_m=radius, boom_length_m=BOOM_M, operations=(Slewing(angle_deg=60.0),)
    )


def test_near_the_smallest_radius_the_boom_s_reach_caps_the_answer() -> None:
    """5 cm above the smallest radius the boom reaches unloaded, a heavier load deflects it so
    far that even fully raised it hangs farther out. The answer is the heaviest load that
    still reaches the radius (statically solved, independently of the search: the boom at its
    highest elevation with a bit more hangs beyond it), simulated and kept down. Before session
    15 the query was refused: the static lift-off load could not be solved at that radius."""
    q = _near_the_smallest_radius()
    a = search_case(q)
    assert a.limit == "reach"
    assert 0.0 < a.max_load_kg < a.static_limits.lift_off_kg
    reached = solve_for_radius(FIRM.with_(load_kg=a.max_load_kg), q.radius_m, BOOM_M)
    assert reached.radius_m == pytest.approx(q.radius_m, abs=2e-4)
    heavier = FIRM.with_(load_kg=a.max_load_kg * 1.002 + 1.0)
    assert smallest_radius_m(heavier, BOOM_M) > q.radius_m
    with pytest.raises(InputRangeError):
        solve_for_radius(heavier, q.radius_m, BOOM_M)


def test_a_load_beyond_the_reach_is_a_failed_probe_not_a_refused_query() -> None:
    """Another case of the box (a heavier boom) may not reach the radius at the first case's
    answer: its check fails (no simulation) and its own search answers at its reach."""
    q = _near_the_smallest_radius()
    beyond = probe(q, search_case(q).max_load_kg + 200.0)
    assert not beyond.permitted and beyond.limit == "reach" and beyond.result is None


def test_the_envelope_near_the_smallest_radius_is_answered_by_the_reach() -> None:
    """With the uncertainty box: the cases' reaches differ (the boom's mass deflects it), and
    the least governs; it is no more than the nominal parameter set's answer."""
    q = _near_the_smallest_radius()
    a = max_load(q)
    assert a.limit == "reach" and a.governing_case is not None
    assert a.nominal_max_load_kg is not None and a.max_load_kg <= a.nominal_max_load_kg
    governing = case_query(q, a.governing_case)
    solve_for_radius(governing.config.with_(load_kg=a.max_load_kg), q.radius_m, BOOM_M)
