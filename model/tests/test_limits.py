"""Limits met before an outrigger lifts: ground bearing (with mat advice), EN 13001 hoisting."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from model.bracket import probe
from model.configuration import Configuration
from model.en13001 import EN13001_HC, hoisting_factor_en13001
from model.operations import Hoisting, Luffing, Slewing
from model.probe import peak_support_force_n
from model.search import max_load
from model.static_limits import LIFT_OFF_CEILING, capacity_kg, lift_off_ceiling_kg, static_limits_of
from model.types import LiftQuery

SLEW = (Slewing(angle_deg=120.0, speed_rad_per_s=0.0675),)


def _query(**changes: object) -> LiftQuery:
    q = LiftQuery(
        config=Configuration(compressibility_mn_per_m3=(50.0, 50.0, 50.0, 50.0)),
        radius_m=9.0,
        boom_length_m=14.0,
        operations=SLEW,
        envelope=False,
    )
    return replace(q, **changes)  # type: ignore[arg-type]


@pytest.fixture(scope="module")
def bearing_governs():  # type: ignore[no-untyped-def]
    q = _query(ground_allowable_kpa=900.0)
    return q, max_load(q)


def test_ground_bearing_governs_with_the_peak_pressure_at_or_below_the_allowable(  # type: ignore[no-untyped-def]
    bearing_governs,
) -> None:
    q, a = bearing_governs
    assert a.limit == "ground-bearing"
    assert 0.0 < a.max_load_kg < a.lift_off_only_max_load_kg
    assert max(a.pad_pressure_kpa) <= 900.0
    # independently: the answer re-simulated; its peak force over the pad area
    again = probe(q, a.max_load_kg)
    assert again.permitted and again.result is not None
    area = math.pi * q.config.crane["outrigger_pad_diameter_m"] ** 2 / 4
    assert np.all(peak_support_force_n(again.result) / area / 1e3 <= 900.0)
    above = probe(q, a.bracket_kg[1])
    assert not above.permitted and above.limit == "ground-bearing"


def test_advised_mats_admit_the_planned_load(bearing_governs) -> None:  # type: ignore[no-untyped-def]
    q, a = bearing_governs
    planned = 0.9 * a.lift_off_only_max_load_kg
    advised = max_load(replace(q, planned_load_kg=planned))
    assert advised.mat_area_load_kg == planned  # what the advice says the mats bear
    mats = tuple(math.ceil(m * 100) / 100 for m in advised.mat_area_needed_m2)
    assert max(mats) > 0.126  # larger than the bare 0.4 m pad
    with_mats = max_load(replace(q, config=q.config.with_(mat_area_m2=mats)))
    assert with_mats.max_load_kg >= planned
    assert max(with_mats.pad_pressure_kpa) <= 900.0


def test_mats_for_a_plan_above_the_lift_off_answer_bear_that_answer(bearing_governs) -> None:  # type: ignore[no-untyped-def]
    """Mats cannot raise the lift-off limit: for a plan above it the advice is sized for the
    lift-off answer, and says so (mat_area_load_kg), never for the plan."""
    q, a = bearing_governs
    advised = max_load(replace(q, planned_load_kg=1.5 * a.lift_off_only_max_load_kg))
    assert advised.mat_area_load_kg == advised.lift_off_only_max_load_kg
    assert advised.mat_area_needed_m2 == a.mat_area_needed_m2


def test_derived_allowable_and_no_load_on_weak_ground() -> None:
    """Without an allowable, q_a = 1000 c_p / 120 (Bowles, SF 3); on c_p 30 ground the bare
    0.4 m pads already carry more than that from the crane's own weight."""
    a = max_load(_query(config=Configuration(compressibility_mn_per_m3=(30.0,) * 4)))
    assert a.allowable_pressure_kpa == pytest.approx([250.0] * 4)
    assert a.limit == "ground-bearing" and a.max_load_kg == 0.0
    assert "mats" in a.message
    assert a.mat_area_needed_m2 and min(a.mat_area_needed_m2) > 0.126


def test_bearing_off_gives_the_lift_off_answer(bearing_governs) -> None:  # type: ignore[no-untyped-def]
    q, a = bearing_governs
    free = max_load(replace(q, bearing_limit=False))
    assert free.limit == "lift-off"
    assert free.max_load_kg == a.lift_off_only_max_load_kg


def test_a_lift_off_the_ground_never_exceeds_static_lift_off_over_phi_2() -> None:
    lift = (Hoisting(distance_m=1.0, speed_m_per_s=0.3, ramp_s=0.2, load_on_ground=True),)
    q = _query(operations=lift, radius_m=7.0, bearing_limit=False)
    a = max_load(q)
    limits, _ = static_limits_of(q)
    phi_2 = hoisting_factor_en13001(q.config, lift)
    assert phi_2 is not None and phi_2 == pytest.approx(1.10 + 0.34 * 0.3)
    assert a.max_load_kg <= limits.lift_off_kg / phi_2
    assert a.limit in ("hoisting-factor", "lift-off", "structure")


def test_a_higher_hoisting_class_lowers_a_lift_off_the_ground() -> None:
    lift = (Hoisting(distance_m=1.0, speed_m_per_s=0.3, ramp_s=0.2, load_on_ground=True),)
    base = _query(operations=lift, radius_m=11.0, bearing_limit=False)
    gentle = max_load(replace(base, hoisting_class="HC1"))
    hard = max_load(replace(base, hoisting_class="HC4"))
    assert hard.hoisting_factor_en13001 == pytest.approx(1.20 + 0.68 * 0.3)
    assert gentle.hoisting_factor_en13001 == pytest.approx(1.05 + 0.17 * 0.3)
    limits, _ = static_limits_of(base)
    assert hard.hoisting_factor_en13001 is not None
    assert hard.max_load_kg <= limits.lift_off_kg / hard.hoisting_factor_en13001
    assert hard.max_load_kg <= gentle.max_load_kg


@pytest.mark.parametrize(
    ("radius_m", "boom_length_m"), [(2.5, 8.5), (2.5, 11.0), (2.5, 14.0), (3.0, 20.0)]
)
def test_a_short_radius_with_a_lift_off_far_above_the_capacity_is_answered(
    radius_m: float, boom_length_m: float
) -> None:
    """At 2.5-3 m the static lift-off lies at 38-160 t, where no equilibrium is solved any more:
    it stays the sweep's estimate (above LIFT_OFF_CEILING x capacity, never a limit) instead of
    refusing a reachable radius with an inverted 'allowed' range (6.02 to 5.75 m) or a failed
    static Newton, as it did for hoisting and luffing."""
    lift = (Hoisting(distance_m=1.0, speed_m_per_s=0.3, ramp_s=0.2, load_on_ground=True),)
    for ops in (lift, (Luffing(angle_deg=-5.0),)):
        q = _query(operations=ops, radius_m=radius_m, boom_length_m=boom_length_m)
        limits, _ = static_limits_of(q)
        assert limits.lift_off_kg > LIFT_OFF_CEILING * limits.capacity_kg
        assert limits.rated_asme_kg <= limits.capacity_kg


def test_the_lift_off_ceiling_lies_above_every_hoisting_floor() -> None:
    """Above the ceiling a static lift-off cannot set the EN 13001 cap (lift-off / phi_2 below
    the capacity) for any hoisting class at the crane's fastest hoisting speed, also for a crane
    that hoists faster than ours."""
    base = _query().config
    for fastest in (base.crane["hoisting_speed_max_m_per_s"], 2.5):
        crane = base.crane.with_values(
            hoisting_speed_max_m_per_s=fastest, hoisting_speed_default_m_per_s=0.1
        )
        cfg = base.with_(crane=crane)
        lift = (Hoisting(distance_m=1.0, speed_m_per_s=fastest, load_on_ground=True),)
        for hc in EN13001_HC:
            phi_2 = hoisting_factor_en13001(cfg, lift, hc)
            assert phi_2 is not None
            assert lift_off_ceiling_kg(cfg) / phi_2 >= capacity_kg(cfg)
    assert lift_off_ceiling_kg(base) == LIFT_OFF_CEILING * capacity_kg(base)


@pytest.mark.parametrize("envelope", [False, True])
def test_a_lift_off_the_ground_at_a_short_radius_keeps_every_support_down(envelope: bool) -> None:
    """Answered with and without the parameter envelope (whose band ends are chosen at the
    lower of the static lift-off and the capacity: at the lift-off of 60 t the radius could not
    be held and the query was refused)."""
    lift = (Hoisting(distance_m=1.0, speed_m_per_s=0.3, ramp_s=0.2, load_on_ground=True),)
    q = _query(
        operations=lift, radius_m=2.5, boom_length_m=8.5, bearing_limit=False, envelope=envelope
    )
    a = max_load(q)
    assert 0.0 < a.max_load_kg <= capacity_kg(q.config)
    case = replace(q, envelope=False)
    if a.governing_case is not None and a.governing_case.parameters:
        crane = q.config.crane.at_band_values(a.governing_case.parameters)
        case = replace(case, config=q.config.with_(crane=crane))
    assert probe(case, a.max_load_kg).permitted
