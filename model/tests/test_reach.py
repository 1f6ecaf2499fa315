"""The boom's reach (model.statics): the loaded radius grows with the load as the boom deflects.

An unreachable radius is refused with the reachable range stated inwards (solve_for_radius): a
radius the message names as allowed is never one it refused (fails on the rounding to the
nearest 0.01 m before session 15: a random search asked 3.6 m on the 18.74 m boom and was told
"allowed: 3.60 to 17.75 m"). A reachable radius that a heavier load no longer reaches caps the
answer at the reach (limit "reach"), instead of refusing the query."""

from __future__ import annotations

import itertools
import math
import random
import re
from dataclasses import replace

import pytest

from model.bracket import probe, search_case
from model.configuration import Configuration
from model.envelope import case_query
from model.errors import InputRangeError
from model.operations import Slewing
from model.search import max_load
from model.statics import (
    REACH_MARGIN_M,
    default_rope_length_m,
    smallest_radius_m,
    solve_for_radius,
    solve_static,
)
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
    far that even fully raised it hangs farther out. The answer (nominal parameters) is the
    heaviest load that still reaches REACH_MARGIN_M inside the radius (statically solved,
    independently of the search: with a bit more, the boom at its highest elevation hangs
    beyond that), simulated and kept down. Before session 15 the query was refused: the static
    lift-off load could not be solved at that radius."""
    q = replace(_near_the_smallest_radius(), envelope=False)
    a = search_case(q)
    assert a.limit == "reach"
    assert 0.0 < a.max_load_kg < a.static_limits.lift_off_kg
    inside = q.radius_m - REACH_MARGIN_M
    assert smallest_radius_m(FIRM.with_(load_kg=a.max_load_kg), BOOM_M) <= inside
    reached = solve_for_radius(FIRM.with_(load_kg=a.max_load_kg), q.radius_m, BOOM_M)
    assert reached.radius_m == pytest.approx(q.radius_m, abs=2e-4)
    heavier = FIRM.with_(load_kg=a.max_load_kg * 1.002 + 1.0)
    assert smallest_radius_m(heavier, BOOM_M) > inside


def test_the_envelope_takes_the_reach_at_the_bands_worst_values() -> None:
    """With the envelope on, the reach is that of the bands' worst values for it (the heaviest
    boom and hook block, the boom's mass farthest out, the carrier tilted outwards): lower than
    the nominal set's."""
    q = _near_the_smallest_radius()
    own = search_case(replace(q, envelope=False)).max_load_kg
    over_bands = search_case(q)
    assert over_bands.limit == "reach"
    assert over_bands.max_load_kg < own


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


@pytest.mark.parametrize("name", ["boom_mass_kg", "hook_block_mass_kg"])
def test_the_envelope_s_reach_is_the_least_over_the_masses_bands(name: str) -> None:
    """A heavier boom or hook block deflects the boom more: its reach is lower. The envelope's
    answer is within the reach at every value of their bands (its end, its middle, a point
    near the end), with the governing case's other values. Fails where a failed reach check
    had no margin to rank by: a random search (seed 191, query 1) found the boom's mass band
    sampled at 3040 / 3200 / 3360 kg with the two heavier out of reach, the lighter of them
    taken (3120 kg after the closer look), and the trial at 3355 kg out of reach at the answer."""
    q = _near_the_smallest_radius()
    a = max_load(q, with_nominal=False)
    assert a.governing_case is not None
    lo, hi, _ = q.config.crane.bands[name]
    for value in (hi, 0.5 * (lo + hi), lo + 0.97 * (hi - lo)):
        trial = replace(a.governing_case, parameters={**a.governing_case.parameters, name: value})
        check = probe(case_query(q, trial), a.max_load_kg)
        assert check.limit != "reach", (value, check.reason)


def test_every_parameter_set_in_the_bands_reaches_the_radius_with_the_answer() -> None:
    """The worst corner is found one value at a time (each enters nearly linearly): 60 random
    sets inside every band, and the corners of the six values that move the smallest radius
    most, all reach the radius with the envelope's answer (statics: the boom at its highest
    elevation hangs at or inside it)."""
    q = replace(_near_the_smallest_radius(), slew_start_deg=35.0)
    a = max_load(q, with_nominal=False)
    assert a.limit == "reach"
    bands = q.config.crane.bands
    rng = random.Random(15)
    sets = [{n: rng.uniform(lo, hi) for n, (lo, hi, _) in bands.items()} for _ in range(60)]
    most = [
        "boom_section_mass_fraction_base",
        "carrier_cg_x_m",
        "carrier_mass_kg",
        "chassis_torsion_stiffness_n_m_per_rad",
        "boom_mass_kg",
        "outrigger_stiffness_n_per_m",
    ]
    sets += [
        {n: float(bands[n][k]) for n, k in zip(most, corner, strict=True)}
        for corner in itertools.product((0, 1), repeat=len(most))
    ]
    slew = math.radians(q.slew_start_deg)
    for values in sets:
        config = q.config.with_(crane=q.config.crane.with_values(**values), load_kg=a.max_load_kg)
        assert smallest_radius_m(config, BOOM_M, slew) <= q.radius_m, values
