"""Each place where some case's margin is least is confirmed at the case with the least margin
there, not only the governing case's place (model.confirm.with_other_supports_confirmed).

Seed 410's query 70 of the band audit (benchmarks/audit_bands.py): a 138 deg slew at 0.218
rad/s with 1.5 s ramps at 11.3 m on the 16.2 m boom, soft uniform ground with mats. The
governing case (S2 least, during the motion, at a levelling twist of -2e-3 rad) answered 790.5
kg with the slewing drive's stiff end worst and its margin falling steadily towards it; at the
twist of +2e-3 (S1 least, in the hold, kept with 378 N) a dip of the slewing drive's band from
3.9e7 to 5e7 N m/rad lifted S1 in the hold by up to 93 N. And the governing case's place is
no proof for the other cases there: seed 412's query 81 (ground ranges) kept the governing
corner with 37.2 N, S2 least in the hold, while another corner's case kept with 11.6 N at the
same place lifted S2 in the hold by up to 163 N with the slewing drive anywhere from 2.1e7
N m/rad up. docs/model.md 8.2.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from model.case_labels import SLEWING_DRIVE
from model.configuration import Configuration
from model.confirm import least_unconfirmed_at_a_place
from model.envelope import case_query, cases
from model.ledger import Ledger, case_key
from model.operations import Slewing
from model.probe import Probe, integration_allowance_n, probe
from model.search import max_load
from model.types import EnvelopeCase, GroundRange, LiftQuery

SOFT = 23.683183108665254
# the query as the audit drew it
FAST_LONG_SLEW_WITH_MATS = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(SOFT, SOFT, SOFT, SOFT),
        mat_area_m2=(1.378219131963495, 0.9245263731144642, 1.2671256610968822, 1.0444612541049714),
    ),
    radius_m=11.34844100118865,
    boom_length_m=16.170835483171732,
    operations=(
        Slewing(
            angle_deg=-137.57624784851242,
            speed_rad_per_s=0.21837525434538457,
            ramp_s=1.5062285794229926,
        ),
    ),
    slew_start_deg=-75.868971970793,
)
OLD_ANSWER_KG = 790.5
TWIST_PLUS = "given ground, k_tor 2.4e+07 N m/rad, twist +2.0e-03 rad, outrigger 2.6e+07 N/m"


def test_a_probe_names_where_its_margin_is_least() -> None:
    """least_at: the support whose own margin (through the motion, and by the hold bound after
    it) is least, and which of the two it is, from the probe's own simulation."""
    q = replace(FAST_LONG_SLEW_WITH_MATS, envelope=False, bearing_limit=False)
    check = probe(q, 500.0)
    res = check.result
    assert check.permitted and res is not None and res.hold is not None
    numerical = integration_allowance_n(res)
    during = res.min_support_force_n - res.monitoring_allowance_n - numerical
    after = res.hold.min_support_force_n - numerical
    i = int(np.argmin(np.minimum(during, after)))
    assert check.least_at == ("lift-off", i, "motion" if during[i] <= after[i] else "hold")
    assert check.margin_n == pytest.approx(min(during[i], after[i]))


def _kept(margin_n: float, at: tuple[str, int, str]) -> Probe:
    return Probe(700.0, True, margin_n, "kept", None, least_at=at)


def test_the_least_margin_case_of_each_place_is_chosen() -> None:
    """Per place, the case with the least margin there; of those not confirmed yet, the least.
    The governing case's place counts too: another case can keep less margin there."""
    s2_motion, s1_hold = ("lift-off", 2, "motion"), ("lift-off", 1, "hold")
    box = [EnvelopeCase(f"case {k}", (SOFT,) * 4, {"x": float(k)}) for k in range(6)]
    ledger = Ledger()
    ledger.add(box[0], _kept(50.0, s2_motion))  # the governing case
    ledger.add(box[1], _kept(1183.0, s1_hold))
    ledger.add(box[2], _kept(378.0, s1_hold))
    ledger.add(box[3], _kept(20.0, s2_motion))  # less margin than the governing case, same place
    ledger.add(box[4], Probe(700.0, False, -5.0, "lifts", None, least_at=s1_hold))
    ledger.add(box[5], _kept(10.0, s2_motion))  # kept at another load only
    ledger.by = {key: p for key, p in ledger.by.items() if key[0] != case_key(box[5])}
    ledger.add(box[5], Probe(690.0, True, 10.0, "kept", None, least_at=s2_motion))
    done = {case_key(box[0])}
    assert least_unconfirmed_at_a_place(box, ledger, 700.0, done) == 3
    done.add(case_key(box[3]))
    assert least_unconfirmed_at_a_place(box, ledger, 700.0, done) == 2
    done.add(case_key(box[2]))
    assert least_unconfirmed_at_a_place(box, ledger, 700.0, done) is None
    assert least_unconfirmed_at_a_place(box, ledger, 680.0, set()) is None  # none checked there


@pytest.mark.slow
def test_the_slew_keeps_s1_down_across_the_slewing_drives_dip() -> None:
    q = FAST_LONG_SLEW_WITH_MATS
    cell = next(c for c in cases(q) if c.label == TWIST_PLUS)
    inside = replace(cell, parameters={**cell.parameters, SLEWING_DRIVE: 4.5e7})
    old = probe(case_query(q, inside), OLD_ANSWER_KG)
    assert not old.permitted and old.least_at == ("lift-off", 1, "hold"), old.reason
    a = max_load(q, with_nominal=False)
    assert 0.0 < a.max_load_kg < OLD_ANSWER_KG
    for drive in (4.3e7, 4.5e7, 4.7e7):
        at = replace(cell, parameters={**cell.parameters, SLEWING_DRIVE: drive})
        check = probe(case_query(q, at), a.max_load_kg)
        assert check.permitted, (drive, check.reason)


# seed 412's query 81 as the audit drew it: a 108 deg slew at 0.282 rad/s, 1.04 s ramps, on
# ground ranges with mats
FAST_SLEW_ON_RANGES = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(
            126.26341902789326,
            132.65653722958703,
            48.53228230136591,
            193.6198998646039,
        ),
        mat_area_m2=(0.904613152170954, 1.0927868540257837, 1.436713016355676, 0.9281706190991643),
    ),
    radius_m=6.147904428208827,
    boom_length_m=17.224751426098678,
    operations=(
        Slewing(
            angle_deg=108.30084930803729,
            speed_rad_per_s=0.28248248707011037,
            ramp_s=1.042580144375617,
        ),
    ),
    slew_start_deg=-178.6115249477758,
    ground_ranges=(
        GroundRange(126.26341902789326, 216.80551787294513),
        GroundRange(132.65653722958703, 243.0419362201769),
        GroundRange(48.53228230136591, 92.86654692258158),
        GroundRange(193.6198998646039, 250.0),
    ),
)
RANGES_OLD_KG = 2986.6
CORNER = (
    "ground corner -+++, k_tor 2.4e+07 N m/rad, twist -2.0e-03 rad, outrigger 2.6e+07 N/m, "
    "masses worst for S1 (rear-left) lifting"
)


@pytest.mark.slow
def test_the_least_margin_case_at_the_governing_place_is_confirmed_too() -> None:
    q = FAST_SLEW_ON_RANGES
    base = next(c for c in cases(q) if c.label == CORNER)

    def at(drive: float) -> EnvelopeCase:
        values = {"ground_damping_ratio": 0.08, "chassis_damping_s": 0.001, SLEWING_DRIVE: drive}
        return replace(base, parameters={**base.parameters, **values})

    old = probe(case_query(q, at(3.19e7)), RANGES_OLD_KG)
    assert not old.permitted and old.least_at == ("lift-off", 2, "hold"), old.reason
    a = max_load(q, with_nominal=False)
    assert 0.0 < a.max_load_kg < RANGES_OLD_KG
    for drive in (2.6e7, 3.2e7, 4.3e7):
        check = probe(case_query(q, at(drive)), a.max_load_kg)
        assert check.permitted, (drive, check.reason)
