"""Each case's masses are the static worst ends for the support that governs in its own grid cell.

Seed 404's query 29 of the band audit (benchmarks/audit_bands.py): luffing up 7.3 deg at 7.7 m
on the 15 m boom, bare pads on firm ground (108-146 MN/m^3), ground bearing governs. Session
21's envelope chose the masses worst for the pads once per ground point, at the nominal k_tor
and no twist, where S2 gives first. At a levelling twist of -2e-3 rad the twist loads the other
diagonal and S3 gives first; there the carrier's centre of gravity at its other end put S3
2.97 kN over its allowable at the answer, 5034.3 kg. The lift-off set had the same flaw: at
k_tor 2.4e7 with a twist of +2e-3, S1 lifts first, not S0. docs/model.md 8.2.
"""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from model.case_labels import DYNAMIC_ONLY, FOR_PADS, GRID, near_label
from model.configuration import Configuration
from model.envelope import candidate_sets, case_query, cases
from model.operations import Luffing, Slewing
from model.probe import probe
from model.search import max_load
from model.static_caps import static_bearing_kg
from model.static_limits import static_limits_of
from model.types import EnvelopeCase, LiftQuery

# the query as the audit drew it
LUFF_ON_FIRM_PADS = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(
            133.45972981527672,
            145.7922248363011,
            136.46771604159892,
            107.83351278941171,
        )
    ),
    radius_m=7.669888256172402,
    boom_length_m=14.951331997397663,
    operations=(
        Luffing(
            angle_deg=7.30329538489454,
            speed_rad_per_s=0.04719561612953956,
            ramp_s=2.550269803869479,
        ),
    ),
    slew_start_deg=73.60199419908002,
)
LUFF_CP = LUFF_ON_FIRM_PADS.config.compressibility_mn_per_m3
OLD_ANSWER_KG = 5034.3  # session 21's answer
# the case the audit flagged, with the carrier's centre of gravity where it overloaded S3
FLAGGED = EnvelopeCase(
    label="given ground, k_tor 2.4e+07 N m/rad, twist -2.0e-03 rad, outrigger 2.6e+07 N/m"
    + FOR_PADS,
    compressibility_mn_per_m3=LUFF_ON_FIRM_PADS.config.compressibility_mn_per_m3,
    parameters={
        "carrier_mass_kg": 12600.0,
        "carrier_cg_x_m": -1.75,
        "superstructure_mass_kg": 4200.0,
        "superstructure_cg_x_m": 0.7,
        "counterweight_mass_kg": 2550.0,
        "boom_mass_kg": 3360.0,
        "boom_section_mass_fraction_base": 0.4,
        "boom_section_mass_fraction_middle": 0.3,
        "hook_block_mass_kg": 210.0,
        "drive_damping_ratio": 0.1,
        "ground_damping_ratio": 0.02,
        "chassis_damping_s": 0.001,
        "boom_damping_s": 0.005,
        "slewing_drive_stiffness_n_m_per_rad": 1.5e7,
        "chassis_torsion_stiffness_n_m_per_rad": 2.4e7,
        "levelling_twist_rad": -0.002,
        "outrigger_stiffness_n_per_m": 2.6e7,
    },
)


def _static_limit_kg(q: LiftQuery, case: EnvelopeCase) -> float:
    """The static limit a case's set is the worst ends for: the load at which a pad reaches its
    allowable (the pads' set), or the static lift-off load (the lift-off set), kg."""
    cq = case_query(q, case)
    limits, sw = static_limits_of(cq, refine=False)
    if case.label.endswith(FOR_PADS):
        return min(limits.lift_off_kg, static_bearing_kg(cq, sw))
    return limits.lift_off_kg


def test_no_other_end_of_a_static_value_lowers_its_case_static_limit() -> None:
    """Statics only: at every case of the box, each banded mass, centre of gravity or stiffness
    moved to its other end leaves the case's own static limit where it was or raises it (to
    0.1 kg: values with no effect on the governing support may move another one by a trace).
    The sets near a cell's worst (another support's, static_ends.NEAR_FRACTION) are not the
    worst by construction and are left out."""
    q = LUFF_ON_FIRM_PADS
    bands = q.config.crane.bands
    box = cases(q)
    assert any(c.label.endswith(FOR_PADS) for c in box)
    lowered: list[tuple[str, str, float]] = []
    near = [near_label(j, b) for j in range(4) for b in (False, True)]
    for case in (c for c in box if not any(c.label.endswith(e) for e in near)):
        at_case = _static_limit_kg(q, case)
        for name, (lo, hi, _) in bands.items():
            if name in GRID or name in DYNAMIC_ONLY:
                continue
            other = hi if case.parameters[name] == lo else lo
            moved = replace(case, parameters={**case.parameters, name: other})
            drop = at_case - _static_limit_kg(q, moved)
            if drop > 0.1:
                lowered.append((case.label, name, drop))
    assert not lowered, lowered


def test_the_cells_find_their_own_governing_pad() -> None:
    """The premise: the two twists' pads set differ in the carrier's centre of gravity."""
    near = tuple(near_label(j, True) for j in range(4))
    pads = [
        c
        for c in cases(LUFF_ON_FIRM_PADS)
        if c.label.endswith(FOR_PADS) and not c.label.endswith(near)
    ]
    by_twist = {
        c.parameters["levelling_twist_rad"]: c.parameters["carrier_cg_x_m"]
        for c in pads
        if c.parameters["chassis_torsion_stiffness_n_m_per_rad"] == 2.4e7
    }
    assert by_twist[-0.002] == -1.75 and by_twist[0.002] == -1.45, by_twist


@pytest.mark.slow
def test_the_answer_keeps_the_pad_the_audit_overloaded() -> None:
    q = LUFF_ON_FIRM_PADS
    old = probe(case_query(q, FLAGGED), OLD_ANSWER_KG)
    assert not old.permitted and old.limit == "ground-bearing" and "S3" in old.reason
    a = max_load(q, with_nominal=False)
    assert a.limit == "ground-bearing"
    assert 0.0 < a.max_load_kg < OLD_ANSWER_KG
    check = probe(case_query(q, FLAGGED), a.max_load_kg)
    assert check.permitted, check.reason
    assert math.isfinite(check.margin_n or math.nan)


# Seed 405's query 39: an 88 deg slew at 0.173 rad/s with 0.88 s ramps, at 6.56 m on the 18.76 m
# boom, one ground value on mats. In the cell at k_tor 2.4e7, twist +2e-3, c_h 2.6e7 the statics
# find the carrier's centre of gravity worst at -1.75 m (for S2), S3's set (-1.45 m) 3.1 % above
# it; in the hold after the fast slew S3 lifted by 671 N with S3's set at the answer 4594.9 kg.
FAST_SLEW = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(127.53112541201818,) * 4,
        mat_area_m2=(
            1.5516881937025366,
            0.5280398098229038,
            0.5980406217111147,
            0.7046392374275823,
        ),
    ),
    radius_m=6.561619262717087,
    boom_length_m=18.759659336229475,
    operations=(
        Slewing(
            angle_deg=88.28038642766167,
            speed_rad_per_s=0.17347672440461864,
            ramp_s=0.8772362926609769,
        ),
    ),
    slew_start_deg=-135.09780549302016,
)
FAST_SLEW_OLD_KG = 4594.9
TWIST_PLUS = "given ground, k_tor 2.4e+07 N m/rad, twist +2.0e-03 rad, outrigger 2.6e+07 N/m"


def test_a_set_near_the_worst_is_a_case_of_its_own() -> None:
    box = {c.label: c for c in cases(FAST_SLEW)}
    worst = box[TWIST_PLUS]
    near = box[TWIST_PLUS + near_label(3, False)]
    assert worst.parameters["carrier_cg_x_m"] == -1.75
    assert near.parameters["carrier_cg_x_m"] == -1.45
    assert {n: v for n, v in near.parameters.items() if worst.parameters[n] != v}


def test_every_case_takes_one_of_its_points_candidate_sets() -> None:
    """The sets the audit tries in place of a case's own (benchmarks/audit_bands.py) are the
    ones the cells choose from: every case's static values are one of them, and they are
    worst for different supports (the pads' too, where the bearing applies)."""
    for q in (FAST_SLEW, LUFF_ON_FIRM_PADS):
        sets: dict[tuple[float, float, float, float], list[tuple[str, dict[str, float]]]] = {}
        for c in cases(q):
            cp = c.compressibility_mn_per_m3
            sets.setdefault(cp, candidate_sets(q, cp))
            static = {n: v for n, v in c.parameters.items() if n not in (*GRID, *DYNAMIC_ONLY)}
            assert static in [values for _, values in sets[cp]], c.label
        for found in sets.values():
            words = [w for w, _ in found]
            assert len(set(words)) == len(words) > 1
    pads = [w for w, _ in candidate_sets(LUFF_ON_FIRM_PADS, LUFF_CP)]
    assert any(w.startswith("pad S") for w in pads)


@pytest.mark.slow
def test_the_fast_slew_keeps_s3_down_with_its_own_set() -> None:
    q = FAST_SLEW
    near = next(c for c in cases(q) if c.label == TWIST_PLUS + near_label(3, False))
    old = probe(case_query(q, near), FAST_SLEW_OLD_KG)
    assert not old.permitted and "S3" in old.reason
    a = max_load(q, with_nominal=False)
    assert 0.0 < a.max_load_kg < FAST_SLEW_OLD_KG
    check = probe(case_query(q, near), a.max_load_kg)
    assert check.permitted, check.reason
