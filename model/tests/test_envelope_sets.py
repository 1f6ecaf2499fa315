"""The envelope's parameter sets: the outrigger stiffness at both ends, and masses worst for the
pads where a pad may reach its bearing. Both cases were found by a random search over queries
(docs/model.md 8.2 and 8.3); each test fails on the envelope before (one set of masses, chosen
for lift-off, and the outrigger stiffness at its statically worse end).
"""

from __future__ import annotations

from dataclasses import replace

import pytest

from benchmarks.bench_search import README
from model.case_labels import FOR_PADS, OUTRIGGER
from model.configuration import Configuration
from model.envelope import case_query, cases
from model.operations import Hoisting, Luffing
from model.probe import probe
from model.search import max_load
from model.types import GroundRange, LiftQuery

# Luffing down 3.1 deg at 12 m on the 18.4 m boom, a ground range of about +-2 %: the box's
# centre picked the soft outrigger end (its static effect is 0.2 %), at which the answer is
# 3.3 % higher than at the stiff end (1766 against 1709 kg), through the hold bound.
NARROW_RANGE = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(
            45.66981614856596,
            78.7092630691599,
            18.047705646248442,
            51.657681874770965,
        ),
        mat_area_m2=(0.5, 1.5, 1.0, 0.5),
    ),
    radius_m=11.954009791173334,
    boom_length_m=18.368825407112208,
    operations=(Luffing(angle_deg=-3.127672622920061),),
    slew_start_deg=167.92071672713598,
    ground_ranges=(
        GroundRange(44.699892150721574, 46.660786115792604),
        GroundRange(77.0376556588064, 80.41714197960583),
        GroundRange(17.664413041010363, 18.439315155132803),
        GroundRange(50.56058909996406, 52.77858000030576),
    ),
)
# a point of that range (as the random search drew it)
INSIDE = (46.09187383829614, 78.10598322233517, 18.095059369165707, 51.78645741833088)

# Lifting 1.2 m off the ground over the front, the pad under S2 on 10 MN/m^3 with a 0.5 m2 mat
# near its allowable: the nominal answer is 233 kg ("ground-bearing"), the envelope answered
# 4615 kg because its masses (chosen to lower the support that lifts) also unload S2.
SOFT_PAD = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(19.006, 195.263, 10.0, 119.025), mat_area_m2=(1.5, 1.5, 0.5, 0.5)
    ),
    radius_m=9.216,
    boom_length_m=12.918,
    operations=(Hoisting(distance_m=1.193, load_on_ground=True),),
    slew_start_deg=177.342,
)


def test_both_outrigger_stiffness_ends_are_cases() -> None:
    lo, hi, _ = README.config.crane.bands[OUTRIGGER]
    box = cases(README)
    assert {c.parameters[OUTRIGGER] for c in box} == {lo, hi}
    grid = {tuple(sorted((k, v) for k, v in c.parameters.items() if k != OUTRIGGER)) for c in box}
    assert len(box) == 2 * len(grid)  # every other combination with each end


def test_masses_worst_for_the_pads_only_where_a_pad_may_reach_its_bearing() -> None:
    assert not any("worst for the pads" in c.label for c in cases(README))  # 1 m2 mats
    twins = [c for c in cases(SOFT_PAD) if "worst for the pads" in c.label]
    assert len(twins) == len(cases(SOFT_PAD)) // 2
    # heavier where the lift-off set is lighter: the pads' worst is a heavier crane
    lift = next(c for c in cases(SOFT_PAD) if "worst for the pads" not in c.label)
    assert twins[0].parameters["carrier_mass_kg"] > lift.parameters["carrier_mass_kg"]


@pytest.mark.slow
def test_a_pad_near_its_bearing_is_enveloped_too() -> None:
    answer = max_load(SOFT_PAD)
    assert answer.nominal_max_load_kg is not None
    assert answer.max_load_kg <= answer.nominal_max_load_kg
    assert answer.limit == "ground-bearing"


@pytest.mark.slow
def test_a_narrow_ground_range_is_kept_at_a_point_inside_it() -> None:
    ranged = max_load(NARROW_RANGE, with_nominal=False)
    point = replace(
        NARROW_RANGE,
        ground_ranges=None,
        config=NARROW_RANGE.config.with_(compressibility_mn_per_m3=INSIDE),
    )
    inside = max_load(point, with_nominal=False)
    assert inside.governing_case is not None
    at_inside = probe(case_query(point, inside.governing_case), ranged.max_load_kg)
    assert at_inside.permitted, at_inside.reason


# Luffing down 5.1 deg at 5 m on the 15.7 m boom over a wide, mixed ground box (1 m2 mats): the
# pad with the least room is S2 at the corner +--- (S0 firm, the others soft), another pad at
# the box's centre. With the masses worst for the centre's pad at every point, the envelope
# answered 2818.1 kg (found by a random search; the query as drawn, rounded here).
MIXED_BOX = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(60.0, 15.0, 30.0, 30.0), mat_area_m2=(1.0,) * 4
    ),
    radius_m=4.988,
    boom_length_m=15.677,
    operations=(Luffing(angle_deg=-5.111),),
    slew_start_deg=78.65,
    ground_ranges=(
        GroundRange(25.2, 142.8),
        GroundRange(10.0, 35.7),
        GroundRange(12.6, 71.4),
        GroundRange(12.6, 71.4),
    ),
)
PADS_CORNER = (
    "ground corner +---, k_tor 2.4e+07 N m/rad, twist +2.0e-03 rad, outrigger 2.6e+07 N/m"
    + FOR_PADS
)


def test_the_masses_worst_for_the_pads_are_those_of_each_ground_point() -> None:
    """At 2700 kg the corner's case with the masses worst for its own pad (S2) overloads S2;
    with the centre's masses the same case kept it (margin +1.5 kN), so the box answered more."""
    (corner,) = [c for c in cases(MIXED_BOX) if c.label == PADS_CORNER]
    at = probe(case_query(MIXED_BOX, corner), 2700.0)
    assert not at.permitted and at.limit == "ground-bearing"
    assert "S2" in at.reason


def test_a_box_built_again_takes_its_parameter_sets_from_the_first_build(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """The per-point ends are statics of the query alone: built again (the flipped box, the
    mat advice), the same cases without solving them again; a changed parameter set (a new
    object) and a changed query solve their own."""
    from model import envelope

    calls: list[object] = []
    solve = envelope._static_worst_ends

    def counted(
        q: LiftQuery, cp: object, bearing: bool = False, grid: dict[str, float] | None = None
    ) -> dict[str, float]:
        calls.append(cp)
        return solve(q, cp, bearing, grid)  # type: ignore[arg-type]

    monkeypatch.setattr(envelope, "_static_worst_ends", counted)
    q = replace(README, radius_m=8.7)
    first = cases(q)
    solved = len(calls)
    assert solved >= 1
    assert cases(q) == first
    assert len(calls) == solved
    heavier = q.config.crane.with_values(
        counterweight_mass_kg=q.config.crane["counterweight_mass_kg"]
    )
    cases(replace(q, config=q.config.with_(crane=heavier)))
    assert len(calls) == 2 * solved
    cases(replace(q, radius_m=8.8))
    assert len(calls) == 3 * solved
