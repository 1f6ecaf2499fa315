"""Values with no static effect (damping, the slewing drive's stiffness) at their worse ends.

Found by a random search that moved single parameters of the governing case inside their bands:
a fast slew at 13.2 m on the 20 m boom was answered 524.4 kg with the slewing drive at the lower
end of its band (1.5e7 N m/rad, the end the sensitivity table shows worse for the paper's slow
slew); with the drive at 6e7 the same case lifts S1 in the hold at that load (margin -2.2 kN).
A stiffer drive passes more of the stop to the crane. Each end is now confirmed by simulation
(model/box_minimum.py, least_over_box); the first test shows the premise, the others fail on the
envelope before.
"""

from __future__ import annotations

from dataclasses import replace

import pytest

from model.band_trials import worse_ends
from model.capacity_around import _neighbours_ends
from model.capacity_types import MotionSample
from model.case_labels import DYNAMIC_ONLY, SLEWING_DRIVE, dynamic_ends
from model.configuration import Configuration
from model.envelope import case_query, cases
from model.ledger import Ledger
from model.operations import Luffing, Slewing
from model.probe import probe
from model.search import kept_at_every_case, max_load
from model.types import EnvelopeCase, GroundRange, LiftQuery

FAST_SLEW = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(21.78, 77.23, 51.71, 19.03), mat_area_m2=(0.5, 0.5, 1.5, 1.5)
    ),
    radius_m=13.19,
    boom_length_m=19.97,
    operations=(Slewing(angle_deg=36.4, speed_rad_per_s=0.1267, ramp_s=1.643),),
    slew_start_deg=97.3,
)
OLD_ANSWER_KG = 524.4


def _with(case: EnvelopeCase, **values: float) -> EnvelopeCase:
    return replace(case, parameters={**case.parameters, **values})


def test_the_first_box_takes_the_lower_ends_and_names_no_other() -> None:
    first = dynamic_ends(FAST_SLEW)
    bands = FAST_SLEW.config.crane.bands
    assert set(first) == set(DYNAMIC_ONLY)
    assert all(first[name] == bands[name][0] for name in first)
    assert all(all(c.parameters[name] == first[name] for name in first) for c in cases(FAST_SLEW))


@pytest.mark.slow
def test_the_stiffer_slewing_drive_lifts_a_support_at_the_old_answer() -> None:
    """The premise, at the case the old envelope found governing (k_tor 2.4e7, twist +2e-3,
    outrigger 2.6e7): kept with the slewing drive at 1.5e7, lifted at 6e7."""
    (governing,) = [
        c
        for c in cases(FAST_SLEW)
        if c.label
        == "given ground, k_tor 2.4e+07 N m/rad, twist +2.0e-03 rad, outrigger 2.6e+07 N/m"
    ]
    lo, hi, _ = FAST_SLEW.config.crane.bands[SLEWING_DRIVE]
    soft = probe(case_query(FAST_SLEW, _with(governing, **{SLEWING_DRIVE: lo})), OLD_ANSWER_KG)
    stiff = probe(case_query(FAST_SLEW, _with(governing, **{SLEWING_DRIVE: hi})), OLD_ANSWER_KG)
    assert soft.permitted
    assert not stiff.permitted and "S1" in stiff.reason


@pytest.mark.slow
def test_the_answer_holds_with_the_worse_slewing_drive() -> None:
    answer = max_load(FAST_SLEW)
    governing = answer.governing_case
    assert governing is not None
    hi = FAST_SLEW.config.crane.bands[SLEWING_DRIVE][1]
    assert governing.parameters[SLEWING_DRIVE] == hi  # found worse, and named in the label
    assert f"slewing drive {hi:.3g} N m/rad" in governing.label
    assert answer.max_load_kg < OLD_ANSWER_KG
    # every value with no static effect, at either end, keeps the answer at the governing case
    bands = FAST_SLEW.config.crane.bands
    for name in DYNAMIC_ONLY:
        for end in bands[name][:2]:
            at = probe(case_query(FAST_SLEW, _with(governing, **{name: end})), answer.max_load_kg)
            assert at.permitted, (name, end, at.reason)


@pytest.mark.slow
def test_a_check_at_every_case_takes_the_ends_it_is_given() -> None:
    """Capacity around checks its estimates with the ends its neighbouring searches found:
    the old answer is kept over the box with the first ends and not with the stiff drive."""
    first = dynamic_ends(FAST_SLEW)
    stiff = first | {SLEWING_DRIVE: FAST_SLEW.config.crane.bands[SLEWING_DRIVE][1]}
    n = len(cases(FAST_SLEW))
    (kept_first, runs_first), (kept_stiff, _), (kept_both, runs_both) = kept_at_every_case(
        [(FAST_SLEW, OLD_ANSWER_KG)] * 3, [[None], [stiff], [first, stiff]]
    )
    assert kept_first and runs_first == n
    assert not kept_stiff and not kept_both and runs_both == 2 * n


def test_an_estimate_takes_the_ends_of_its_two_nearest_samples() -> None:
    def sample(angle: float, ends: tuple[tuple[str, float], ...]) -> MotionSample:
        return MotionSample(
            angle, "grid", 1000.0, "lift-off", 1, (1000.0, 1010.0), None, None, 2000.0, 5, 0.1, ends
        )

    soft, stiff = ((SLEWING_DRIVE, 1.5e7),), ((SLEWING_DRIVE, 6e7),)
    motion = [sample(0.0, soft), sample(90.0, stiff), sample(180.0, soft), sample(270.0, ())]
    assert _neighbours_ends(motion, 45.0) == [{SLEWING_DRIVE: 1.5e7}, {SLEWING_DRIVE: 6e7}]
    assert _neighbours_ends(motion, 10.0) == [{SLEWING_DRIVE: 1.5e7}, {SLEWING_DRIVE: 6e7}]
    assert _neighbours_ends(motion, 350.0) == [{SLEWING_DRIVE: 1.5e7}]  # 0 and 270 (no ends)
    assert _neighbours_ends([sample(0.0, ())], 10.0) == [None]  # the first ends


# A random search (seed 181, query 464): a slew with a luff over a ground range, governed by a
# case the masses' confirmation added (the outriggers' stiff end), answered 6973.4 kg with the
# drive damping at 0.1, the first case's end; at 0.1445 S1 lifted in the hold by 79.7 N.
SLEW_LUFF_OVER_A_RANGE = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(131.9, 113.4, 115.6, 199.7), mat_area_m2=(1.39, 0.78, 0.98, 1.08)
    ),
    radius_m=5.72,
    boom_length_m=10.68,
    operations=(
        Slewing(angle_deg=43.84204830805699, speed_rad_per_s=0.06176824435731327),
        Luffing(angle_deg=-3.11920882502556),
    ),
    slew_start_deg=42.1,
    ground_ranges=(
        GroundRange(90.02609947088163, 193.25073620041871),
        GroundRange(77.39923942379058, 166.1458186893668),
        GroundRange(78.90081196993113, 169.36910617716757),
        GroundRange(136.30183521103154, 250.0),
    ),
)


def test_a_new_case_that_governs_has_its_drives_ends_confirmed() -> None:
    """The case a confirmation added governs; its damping and slewing drive are confirmed at it
    (model.confirm.with_twins_confirmed): the trial point inside the bands and the
    drive damping's other end both keep the answer."""
    a = max_load(SLEW_LUFF_OVER_A_RANGE, with_nominal=False)
    assert a.max_load_kg < 6973.4 and a.governing_case is not None
    governing = a.governing_case
    trials = [
        _with(governing, drive_damping_ratio=0.1445, outrigger_stiffness_n_per_m=25869793.8),
        _with(governing, drive_damping_ratio=0.2),
    ]
    for trial in trials:
        check = probe(case_query(SLEW_LUFF_OVER_A_RANGE, trial), a.max_load_kg)
        assert check.permitted, (trial.parameters, check.margin_n, check.reason)


def test_a_value_inside_its_band_has_both_ends_tried() -> None:
    """A twin takes a value from inside a band (a dip found at another load); at its own
    answer both ends of that band are tried (band_points.other_ends), not only the lower: the
    ledger holds the case's checks at each end after worse_ends, and at neither before it."""
    first = cases(FAST_SLEW)[0]
    lo, hi, _ = FAST_SLEW.config.crane.bands[SLEWING_DRIVE]
    twin = _with(first, **{SLEWING_DRIVE: 2.5e7})
    ledger = Ledger()
    load_kg = 300.0
    _, run = worse_ends(FAST_SLEW, twin, load_kg, [SLEWING_DRIVE], ledger)
    assert run == 3  # the twin itself and both ends
    for end in (lo, hi):
        assert ledger.get(_with(twin, **{SLEWING_DRIVE: end}), load_kg) is not None, end
