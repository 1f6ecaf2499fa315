"""The check's static cap (model.static_caps.static_cap_kg, without the static lift-off where
it does not enter) is the search's static cap (static_cap) to the bit, whichever limit sets it."""

from __future__ import annotations

from dataclasses import replace

from model.envelope import case_query
from model.operations import Hoisting, Luffing, Slewing
from model.search import box_of
from model.static_caps import static_cap, static_cap_kg
from model.tests.test_limits import _query
from model.types import GroundRange, LiftQuery

LIFT = (Hoisting(distance_m=1.0, speed_m_per_s=0.3, ramp_s=0.2, load_on_ground=True),)
LUFF = (Luffing(angle_deg=-8.0, speed_rad_per_s=0.05),)


def _queries() -> list[LiftQuery]:
    base = _query()
    crane = base.config.crane
    # strong enough that the structure does not cap: capacity, or the EN 13001 floor, does
    strong = base.config.with_(
        crane=crane.with_values(
            structural_load_moment_retracted_kg_m=1e6, structural_load_moment_extended_kg_m=1e6
        )
    )
    ranges = replace(
        base,
        ground_ranges=tuple(GroundRange(20.0, 80.0) for _ in range(4)),  # type: ignore[arg-type]
        envelope=True,
    )
    return [
        base,
        replace(base, radius_m=4.0, boom_length_m=8.5, slew_start_deg=200.0),
        replace(base, operations=LUFF, boom_length_m=17.0),
        replace(base, operations=LIFT, radius_m=7.0),
        replace(base, operations=LIFT, radius_m=11.0, hoisting_class="HC4"),
        replace(base, config=strong),
        replace(base, config=strong, operations=LIFT),
        replace(base, config=strong, operations=(*LIFT, Slewing(angle_deg=30.0))),
        *[case_query(ranges, c) for c in box_of(ranges)[::7]],
    ]


def test_the_light_cap_is_the_search_cap_for_every_limit_that_sets_it() -> None:
    limits_seen = set()
    for q in _queries():
        cap, limit, _, _ = static_cap(q)
        limits_seen.add(limit)
        assert static_cap_kg(q) == cap, (q, limit)
    assert limits_seen == {"structure", "capacity", "hoisting-factor"}
