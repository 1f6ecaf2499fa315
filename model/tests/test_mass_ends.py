"""The masses' and centres of gravity's ends are confirmed by simulation at the governing case.

The envelope picks each banded mass, centre of gravity or stiffness at the end a static sign
says is worse (model.envelope._static_worst_ends): for the support that lifts first, or for the
pad with the least room, at its static worst pose. The governing support and moment come with
the motion, so the sign can be wrong. A random search found a fast slew answered 5684.8 kg whose
governing case, with the carrier's centre of gravity and the boom's mass moved to about their
nominal values, lifts S0 in the hold by 957 N: the statics had chosen those ends for S2. Another
found a bearing-governed slew with a luff where the counterweight's other end overloaded S3 by
74 N. model.confirm.with_mass_ends_confirmed flips each at the governing case. The tests below
fail on the envelope before; two of them make the static sign wrong on purpose (every end for
the pads reversed).
"""

from __future__ import annotations

from dataclasses import replace

import pytest

from model import envelope
from model.capacity_around import _neighbours_twins
from model.capacity_types import MotionSample
from model.case_labels import BOOM_MASS, DYNAMIC_ONLY, GRID, OUTRIGGER
from model.configuration import Configuration
from model.confirm import MASS_TWIN
from model.envelope import case_query
from model.ledger import checks_in_batches
from model.operations import Luffing, Slewing
from model.probe import integration_allowance_n, probe
from model.search import kept_at_every_case, max_load
from model.types import EnvelopeCase, GroundRange, LiftQuery, Quad

# Found by a random scan (seed 5, query 43): bearing-governed, luffing up on mixed ground.
LUFF_ON_MATS = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(18.9, 88.4, 17.5, 58.3), mat_area_m2=(1.46, 0.87, 0.66, 0.73)
    ),
    radius_m=5.11,
    boom_length_m=11.0,
    operations=(Luffing(angle_deg=3.76),),
)


# Found by a random search (seed 82, query 257): a fast slew on mixed ground and mats.
FAST_SLEW = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(65.8, 133.6, 33.5, 106.0), mat_area_m2=(0.68, 0.5, 0.55, 1.58)
    ),
    radius_m=6.48,
    boom_length_m=19.53,
    operations=(Slewing(angle_deg=135.446, speed_rad_per_s=0.10956, ramp_s=0.50937),),
    slew_start_deg=-90.2,
)


@pytest.mark.slow
def test_the_answer_holds_with_masses_inside_their_bands_where_the_static_sign_was_wrong() -> None:
    """The trial that failed: the governing case's grid (k_tor near its upper end) with the
    carrier's centre of gravity and the boom's mass near their nominal values, at the answer."""
    a = max_load(FAST_SLEW, with_nominal=False)
    case = a.governing_case
    assert a.limit == "lift-off" and case is not None
    inside = replace(
        case,
        parameters={
            **case.parameters,
            "carrier_cg_x_m": -1.600661794851424,
            "boom_mass_kg": 3203.00110616749,
            "chassis_torsion_stiffness_n_m_per_rad": 23886128.062841807,
        },
    )
    check = probe(case_query(FAST_SLEW, inside), a.max_load_kg)
    assert check.permitted, check.reason


# Found by a random search (seed 91, query 93): a slew with a small luff at 9.4 m.
SLEW_AND_LUFF = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(82.9, 197.7, 138.8, 97.7), mat_area_m2=(0.57, 1.1, 0.83, 1.52)
    ),
    radius_m=9.4,
    boom_length_m=18.98,
    operations=(
        Slewing(angle_deg=33.60952849674584, speed_rad_per_s=0.1407044134311743),
        Luffing(angle_deg=0.5805030474804633),
    ),
    slew_start_deg=102.4,
)


@pytest.mark.slow
def test_the_answer_holds_with_a_mass_inside_its_band_where_the_hold_is_not_monotone() -> None:
    """With the boom's mass at either end of its band the old answer (1293.8 kg) kept S1 down
    in the hold, at 3224 kg inside it not (-36 N): what is left swinging after the motion is
    not monotone in a mass. The answer now holds there, at the governing case's grid."""
    a = max_load(SLEW_AND_LUFF, with_nominal=False)
    case = a.governing_case
    assert a.limit == "lift-off" and case is not None
    inside = replace(case, parameters={**case.parameters, "boom_mass_kg": 3223.8094348701275})
    check = probe(case_query(SLEW_AND_LUFF, inside), a.max_load_kg)
    assert check.permitted, check.reason


# Found by a random search (seed 102, query 8): a long fast slew at 9.36 m.
LONG_SLEW = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(196.3, 50.4, 86.7, 194.9), mat_area_m2=(0.79, 0.58, 1.4, 0.79)
    ),
    radius_m=9.36,
    boom_length_m=19.49,
    operations=(
        Slewing(
            angle_deg=-164.08339372370756,
            speed_rad_per_s=0.1572850987153142,
            ramp_s=1.9236964809614017,
        ),
    ),
    slew_start_deg=91.4,
)


@pytest.mark.slow
def test_the_answer_holds_with_the_slewing_drive_inside_its_band() -> None:
    """The old answer (2421.6 kg, its governing case with the slewing drive at 6e7 N m/rad)
    lifted S2 in the hold by 121 N with the drive at 4.85e7: a stiffness moves frequencies too.
    Each worse value is now a case alone as well as with the others (together, the boom's mass
    and the drive's middle were less bad than the mass alone)."""
    _holds_with_the_slewing_drive_at(LONG_SLEW, "lift-off", 48522815.55)


# A random search (seed 212, query 212): a slew over a ground range, governed by a pad's bearing
SLEW_ON_A_RANGE = LiftQuery(
    config=Configuration(compressibility_mn_per_m3=(123.9, 183.9, 99.0, 177.1)),
    radius_m=6.48,
    boom_length_m=8.65,
    operations=(
        Slewing(
            angle_deg=-51.89798404638522,
            speed_rad_per_s=0.11233958285350581,
            ramp_s=0.7006630346423351,
        ),
    ),
    ground_ranges=(
        GroundRange(92.10213971471842, 166.67593225900694),
        GroundRange(136.70366015768133, 247.3906694304389),
        GroundRange(73.59250873088881, 133.1793163328627),
        GroundRange(131.64882117414552, 238.24299921767658),
    ),
    slew_start_deg=83.5,
)


@pytest.mark.slow
def test_the_answer_holds_with_the_slewing_drive_between_its_end_and_middle() -> None:
    """The old answer (659.3 kg, its governing case with the slewing drive at 6e7 N m/rad) left
    S2's pad 38.3 N over its bearing with the drive at 2.23e7, between the end 1.5e7 and the
    middle 3.75e7 that the confirmation sampled (that case's own answer: 651.2 kg). The
    slewing drive's band is now sampled inside in steps of its frequency (FREQUENCY_STEPS)."""
    _holds_with_the_slewing_drive_at(SLEW_ON_A_RANGE, "ground-bearing", 22339072.0)


# A random search (seed 211, query 684): a fast slew on mixed ground and mats
FAST_SLEW_ON_MATS = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(108.4, 97.7, 172.6, 77.0),
        mat_area_m2=(1.46, 1.43, 1.35, 1.27),
    ),
    radius_m=7.04,
    boom_length_m=16.85,
    operations=(
        Slewing(
            angle_deg=-108.64147843959982,
            speed_rad_per_s=0.1795373731852877,
            ramp_s=0.7265700992066814,
        ),
    ),
    slew_start_deg=-153.7,
)


@pytest.mark.slow
def test_the_answer_holds_where_several_values_of_a_band_lift_in_the_confirmation() -> None:
    """At the first governing case's answer (2762.3 kg) the slewing drive's band lifted S1 at
    2.625e7, 3.75e7 and 4.875e7 N m/rad; the confirmation compared the margins of checks that
    stopped at the lift-off (a few newtons below the reserve whatever the value), took 4.875e7
    as the worst, and the answer 2755.3 kg lifted S1 by 9.3 N at 2.8e7, the bottom of the dip.
    Compared by their whole runs, the dip is found."""
    _holds_with_the_slewing_drive_at(FAST_SLEW_ON_MATS, "lift-off", 2.8e7)


# A band audit (seed 231, query 15): a fast slew on mixed ground and mats
SLEW_AT_LONG_RADIUS = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(102.9, 83.2, 25.3, 169.9),
        mat_area_m2=(1.55, 1.39, 0.94, 0.58),
    ),
    radius_m=10.38,
    boom_length_m=14.89,
    operations=(
        Slewing(
            angle_deg=111.56836523752789,
            speed_rad_per_s=0.1843777346691265,
            ramp_s=1.5287068810949658,
        ),
    ),
    slew_start_deg=125.3,
)


@pytest.mark.slow
def test_the_answer_holds_in_a_narrow_dip_of_the_slewing_drives_band() -> None:
    """The old answer (1052.2 kg, its governing case with the slewing drive at 1.5e7 N m/rad)
    lifted S2 in the hold by 145.9 N with the drive at 1.875e7: a dip from 1.6e7 to 2.35e7,
    between the end and the quarter point 2.625e7 (+23.8 and +221 N), so no sampled point
    showed it. Sampled in eighths of the frequency, 1.898e7 lies in it."""
    _holds_with_the_slewing_drive_at(SLEW_AT_LONG_RADIUS, "lift-off", 1.875e7)


# A band audit (seed 234, query 36): a long slew on bare pads, their bearing governing
LONG_SLEW_ON_PADS = LiftQuery(
    config=Configuration(compressibility_mn_per_m3=(84.6, 148.8, 82.3, 151.7)),
    radius_m=8.04,
    boom_length_m=20.89,
    operations=(
        Slewing(
            angle_deg=150.35033945996733,
            speed_rad_per_s=0.11925746640861812,
            ramp_s=1.2995068181662173,
        ),
    ),
    slew_start_deg=14.7,
)


@pytest.mark.slow
def test_the_inside_of_a_band_is_confirmed_at_a_case_added_with_other_drive_ends() -> None:
    """The old answer (854.7 kg) left a pad 61.1 N over its bearing with the slewing drive at
    2.25e7 N m/rad: the band's inside was sampled at the first governing case (drive damping
    0.1), the case that governed took 0.2 from the ends confirmed at it, and at 0.2 a dip lies
    from 1.6e7 to 3.1e7."""
    _holds_with_the_slewing_drive_at(LONG_SLEW_ON_PADS, "ground-bearing", 2.25e7)


# Found by a band audit (seed 234, query 18): a short slew with short ramps.
SHORT_SLEW_ON_MATS = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(171.3, 103.8, 50.9, 151.5), mat_area_m2=(0.71, 0.7, 1.04, 0.67)
    ),
    radius_m=9.59,
    boom_length_m=13.55,
    operations=(
        Slewing(
            angle_deg=35.20267787456392,
            speed_rad_per_s=0.13261870134763737,
            ramp_s=0.42294937063746474,
        ),
    ),
    slew_start_deg=-133.7,
)


@pytest.mark.slow
@pytest.mark.parametrize("stiffness", [2.2e7, 2.228e7, 2.25e7])
def test_the_answer_holds_at_the_bottom_of_a_cusp_in_the_slewing_drives_band(
    stiffness: float,
) -> None:
    """The old answer (1470.5 kg) lifted S2 in the hold by 20.1 N with the slewing drive at
    2.228e7 N m/rad, the bottom of a cusp 0.23e7 wide (+40.4 N at 2.115e7, +34.4 N at
    2.344e7): one round of the closer look took 2.121e7, and no parabola fits a cusp. Closer
    rounds alone found it at 2.149e7 at the first case's answer (1550.2 kg), but that case
    answered 1469.9 kg, where the cusp lies at 2.225e7 (-13.3 N; -9.3 N at 2.2e7, -11.7 N at
    2.25e7): the case taken from a dip is confirmed at its own answer (with_twins_confirmed)."""
    _holds_with_the_slewing_drive_at(SHORT_SLEW_ON_MATS, "lift-off", stiffness)


# Found by a band audit (seed 233, query 46): a long slew with short ramps at 8.96 m.
LONG_SLEW_SHORT_RAMPS = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(120.6, 191.2, 127.9, 30.6), mat_area_m2=(1.03, 1.3, 0.57, 1.56)
    ),
    radius_m=8.96,
    boom_length_m=17.18,
    operations=(
        Slewing(
            angle_deg=159.37347096727254,
            speed_rad_per_s=0.11970832254505737,
            ramp_s=0.33100859190980847,
        ),
    ),
    slew_start_deg=118.8,
)


@pytest.mark.slow
@pytest.mark.parametrize("boom_mass_kg", [3320.0, 3330.0])
def test_the_answer_holds_with_the_boom_mass_just_inside_its_worse_end(boom_mass_kg: float) -> None:
    """The old answer (1913.8 kg) had the boom's mass at the end 3360 kg (+3.2 N), while at
    3300-3350 kg S2 lifts in the hold (-49.6 N at 3320, -52.9 N at 3330): the swing the motion
    leaves grows inside the band faster than the statics gain there. The band's middle
    (3200 kg, +653 N) and the other end (+1471 N) showed nothing."""
    _holds_with_at(LONG_SLEW_SHORT_RAMPS, "lift-off", "boom_mass_kg", boom_mass_kg)


# Found by a band audit (seed 251, query 144): a slew with a luff down, bare pads at 6.68 m.
SLEW_AND_LUFF_ON_PADS = LiftQuery(
    config=Configuration(compressibility_mn_per_m3=(89.9, 145.2, 139.8, 126.7)),
    radius_m=6.68,
    boom_length_m=9.56,
    operations=(
        Slewing(angle_deg=54.51627998369021, speed_rad_per_s=0.06462274025958262),
        Luffing(angle_deg=-3.279787906695061),
    ),
    slew_start_deg=-58.4,
)


@pytest.mark.slow
@pytest.mark.parametrize(
    ("name", "value"),
    [("outrigger_stiffness_n_per_m", 2.6e7), ("slewing_drive_stiffness_n_m_per_rad", 2.115e7)],
)
def test_a_case_the_confirmation_added_is_confirmed_at_its_own_answer(
    name: str, value: float
) -> None:
    """The two mass ends together (carrier's centre of gravity -1.75 m, counterweight 2550 kg)
    governed for the pads at 4403.0 kg, 17 % below the first case's answer 5284.8 kg, where the
    values had been tried; at 4403.0 kg that case with the outriggers' other end left a pad
    21.8 N over its bearing, with the slewing drive at 2.115e7 N m/rad 14.1 N."""
    _holds_with_at(SLEW_AND_LUFF_ON_PADS, "ground-bearing", name, value)


def _holds_with_the_slewing_drive_at(q: LiftQuery, limit: str, stiffness: float) -> None:
    """The answer (limited by limit) is permitted at its governing case with the slewing
    drive's stiffness (N m/rad) moved to a value inside its band."""
    _holds_with_at(q, limit, "slewing_drive_stiffness_n_m_per_rad", stiffness)


def _holds_with_at(q: LiftQuery, limit: str, name: str, value: float) -> None:
    """The answer (limited by limit) is permitted at its governing case with the banded value
    name moved to value, inside its band."""
    a = max_load(q, with_nominal=False)
    case = a.governing_case
    assert a.limit == limit and case is not None
    low, high, _ = q.config.crane.bands[name]
    assert low <= value <= high
    inside = replace(case, parameters={**case.parameters, name: value})
    check = probe(case_query(q, inside), a.max_load_kg)
    assert check.permitted, check.reason


@pytest.fixture
def wrong_pad_signs(monkeypatch: pytest.MonkeyPatch) -> None:
    """Every end the statics choose for the pads replaced by its other end."""
    solve = envelope._static_worst_ends

    def reversed_for_pads(
        q: LiftQuery, cp: Quad, bearing: bool = False, grid: dict[str, float] | None = None
    ) -> dict[str, float]:
        ends = solve(q, cp, bearing, grid)
        if not bearing:
            return ends
        bands = q.config.crane.bands
        return {n: bands[n][1] if v == bands[n][0] else bands[n][0] for n, v in ends.items()}

    monkeypatch.setattr(envelope, "_static_worst_ends", reversed_for_pads)
    # the sets kept from earlier boxes of this parameter set are the statics' own: not these
    monkeypatch.setitem(LUFF_ON_MATS.config.crane.__dict__, "_parameter_sets", {})


def _true_pad_ends(q: LiftQuery, case: EnvelopeCase) -> dict[str, float]:
    """The ends the statics find worst for the pads at the case's ground and grid cell."""
    grid = {n: v for n, v in case.parameters.items() if n in GRID}
    return envelope._static_worst_ends(q, case.compressibility_mn_per_m3, True, grid)


@pytest.mark.slow
def test_bearing_governs_this_query_and_its_ends_are_confirmed() -> None:
    """The premise: bearing governs, and with the statics' own signs no flip is worse, so the
    governing case is one of the box's own cases."""
    a = max_load(LUFF_ON_MATS, with_nominal=False)
    assert a.limit == "ground-bearing"
    assert a.max_load_kg > 0.0
    assert a.governing_case is not None
    assert not a.governing_case.label.endswith(MASS_TWIN)


@pytest.mark.slow
def test_a_wrong_static_sign_for_the_pads_is_found_by_simulation(wrong_pad_signs: None) -> None:
    a = max_load(LUFF_ON_MATS, with_nominal=False)
    case = a.governing_case
    assert a.limit == "ground-bearing" and case is not None
    assert case.label.endswith(MASS_TWIN)
    # the answer holds at the governing ground and grid with the ends that are really worse
    true_ends = _true_pad_ends(LUFF_ON_MATS, case)
    grid_and_dynamic = {n: v for n, v in case.parameters.items() if n in (*GRID, *DYNAMIC_ONLY)}
    honest = replace(case, parameters={**case.parameters, **true_ends, **grid_and_dynamic})
    check = probe(case_query(LUFF_ON_MATS, honest), a.max_load_kg)
    assert check.permitted, check.reason


@pytest.mark.slow
def test_a_check_beside_a_search_takes_its_case_worse_for_the_pads(wrong_pad_signs: None) -> None:
    """Capacity around checks its estimates at every case of their boxes; a neighbouring
    search's case with ends confirmed worse for the pads is one of them (extra). Just above the
    answer its search found, the box alone passes and that case does not."""
    a = max_load(LUFF_ON_MATS, with_nominal=False)
    twin = a.governing_case
    assert twin is not None and twin.label.endswith(MASS_TWIN)
    lifting_kg = a.bracket_kg[1]
    assert lifting_kg is not None
    ((box_alone, _),) = kept_at_every_case([(LUFF_ON_MATS, lifting_kg)])
    ((with_twin, _),) = kept_at_every_case([(LUFF_ON_MATS, lifting_kg)], None, [[twin]])
    assert box_alone and not with_twin


def test_an_estimate_takes_the_cases_worse_for_the_pads_of_its_two_nearest_samples() -> None:
    def sample(angle: float, twin: EnvelopeCase | None) -> MotionSample:
        return MotionSample(angle, "grid", 1.0, "ground-bearing", 0, (1.0, 2.0), None, None,
                            1.0, 1, 0.1, mass_twin=twin)  # fmt: skip

    far, near = (EnvelopeCase(f"case {k}{MASS_TWIN}", (50.0,) * 4) for k in range(2))
    motion = [sample(0.0, far), sample(90.0, near), sample(120.0, None), sample(270.0, near)]
    assert _neighbours_twins(motion, 100.0) == [near]  # 90 and 120 deg; 0 deg is farther
    assert _neighbours_twins(motion, 300.0) == [near, far]  # 270 and 0 (= 360) deg
    assert _neighbours_twins(motion[2:3], 100.0) == []


# Found by a random search (seed 162, query 104): a long fast slew over a ground range.
LONG_SLEW_OVER_RANGE = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(143.3, 114.2, 172.0, 96.3), mat_area_m2=(0.62, 1.59, 0.96, 1.19)
    ),
    radius_m=10.02,
    boom_length_m=20.93,
    operations=(
        Slewing(
            angle_deg=139.3023067917681,
            speed_rad_per_s=0.15846519617395133,
            ramp_s=2.0954677600346248,
        ),
    ),
    slew_start_deg=-17.2,
    ground_ranges=(
        GroundRange(102.31968511553201, 200.69344405051174),
        GroundRange(81.54157739144281, 159.93852973181046),
        GroundRange(122.81218311145503, 240.8881533613958),
        GroundRange(68.7605420560065, 134.86935563199077),
    ),
)


@pytest.mark.slow
def test_a_dip_between_the_bands_three_points_is_looked_at_closer() -> None:
    """The slewing drive's band sampled at 1.5e7, 3.75e7 and 6e7 N m/rad: the parabola's least
    lay at 4.1e7 and that case answered 877.6 kg, but the dip is at 2.75e7 (-126 N there), and
    the trial at 2.91e7 lifted S1 by 111 N. Halfway between the worst point and its neighbours
    finds it (now 867.2 kg)."""
    a = max_load(LONG_SLEW_OVER_RANGE, with_nominal=False)
    case = a.governing_case
    assert a.limit == "lift-off" and case is not None
    inside = replace(
        case, parameters={**case.parameters, "slewing_drive_stiffness_n_m_per_rad": 29083745.7828}
    )
    check = probe(case_query(LONG_SLEW_OVER_RANGE, inside), a.max_load_kg)
    assert check.permitted, check.reason


# Found by an audit of combinations (seed 291): at the answer, the governing case with each
# banded value alone at its ends and inside its band, then those that lowered the margin together.
# Query 93, a slew with a luff down: the first case's drive ends were confirmed one at a time
# (the slewing drive flipped to 6e7), the governing case's two worse ends (drive damping 0.2,
# slewing drive 1.5e7) were taken together, and with the damping at 0.1 and the drive at 1.5e7
# S2 lifted in the hold by 196 N at the answer 2530.2 kg.
SLEW_AND_LUFF_DRIVE_ENDS = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(148.8, 165.9, 118.5, 188.7), mat_area_m2=(0.61, 0.68, 0.6, 0.96)
    ),
    radius_m=8.37,
    boom_length_m=17.66,
    operations=(
        Slewing(angle_deg=42.899995306087916, speed_rad_per_s=0.08489372865688716),
        Luffing(angle_deg=-3.76084745632058),
    ),
    slew_start_deg=152.0,
)
# Query 62, a fast long slew: the first case governed (slewing drive 6e7, damping 0.1); its twin
# with the slewing drive at 3.11e7 was kept at the answer 4645.7 kg (14 N), the damping at 0.2
# alone too (99.6 N), and the two together lifted S1 by 34 N.
FAST_LONG_SLEW_DAMPING = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(106.7, 100.0, 168.7, 193.0), mat_area_m2=(0.76, 0.42, 1.6, 0.89)
    ),
    radius_m=5.6,
    boom_length_m=12.55,
    operations=(
        Slewing(
            angle_deg=-149.15084319297395,
            speed_rad_per_s=0.11684916677744972,
            ramp_s=0.34288354907179097,
        ),
    ),
    slew_start_deg=-101.6,
)
DAMPING, SLEWING_DRIVE = "drive_damping_ratio", "slewing_drive_stiffness_n_m_per_rad"


@pytest.mark.slow
@pytest.mark.parametrize(
    ("q", "drives"),
    [(SLEW_AND_LUFF_DRIVE_ENDS, (1.5e7,)), (FAST_LONG_SLEW_DAMPING, (3.1055e7, 3.107e7))],
    ids=["drive-ends-taken-together", "damping-with-a-twins-drive"],
)
def test_the_answer_holds_with_the_drive_damping_at_either_end_beside_the_slewing_drive(
    q: LiftQuery, drives: tuple[float, ...]
) -> None:
    """The governing case keeps the answer with the drive damping at either end of its band,
    with the slewing drive at its own value and at the values the audit found worse together
    with the damping (the damping is confirmed like every banded value now, model.confirm
    _value_changes, and a worse value's twin together with the others')."""
    a = max_load(q, with_nominal=False)
    case = a.governing_case
    assert a.limit == "lift-off" and case is not None
    low, high, _ = q.config.crane.bands[DAMPING]
    own = case.parameters[SLEWING_DRIVE]
    trials = [
        replace(case, parameters={**case.parameters, DAMPING: damping, SLEWING_DRIVE: drive})
        for damping in (low, high)
        for drive in (own, *drives)
    ]
    checks = checks_in_batches([(case_query(q, t), a.max_load_kg) for t in trials], stop=False)
    for trial, check in zip(trials, checks, strict=True):
        assert check.permitted, (trial.parameters, check.margin_n, check.reason)


# Query 106 of seed 292, a 97 deg slew at 0.057 rad/s with 2.2 s ramps, at 6.63 m on the
# 15.72 m boom, on mats: at the answer 4217.5 kg the slewing drive at 2.836e7 and the drive's,
# the ground's, the chassis' and the boom's damping at their other ends each lowered S1's margin
# by 0-4.6 N alone, within the half allowance (11.0 N); together S1 lifted in the hold by 23.8 N.
SLOW_SLEW_SMALL_COSTS = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(90.2, 101.6, 192.5, 128.6), mat_area_m2=(0.96, 0.81, 1.51, 0.84)
    ),
    radius_m=6.63,
    boom_length_m=15.72,
    operations=(
        Slewing(
            angle_deg=97.21354364640247,
            speed_rad_per_s=0.05692397790693343,
            ramp_s=2.2060418853844888,
        ),
    ),
    slew_start_deg=86.6,
)


@pytest.mark.slow
def test_the_answer_holds_with_values_whose_small_costs_add_up() -> None:
    """Every value that lowered the margin at all, together (model.band_trials.worse_values): the
    answer is kept at the governing case with the values the audit found, and with its own."""
    a = max_load(SLOW_SLEW_SMALL_COSTS, with_nominal=False)
    case = a.governing_case
    assert a.limit == "lift-off" and case is not None
    found = {
        SLEWING_DRIVE: 2.8359375e7,
        DAMPING: 0.1,
        "ground_damping_ratio": 0.08,
        "chassis_damping_s": 0.003,
        "boom_damping_s": 0.005,
    }
    trials = [case, replace(case, parameters={**case.parameters, **found})]
    items = [(case_query(SLOW_SLEW_SMALL_COSTS, t), a.max_load_kg) for t in trials]
    for trial, check in zip(trials, checks_in_batches(items, stop=False), strict=True):
        assert check.permitted, (trial.parameters, check.margin_n, check.reason)


# Query 103 of a band audit (seed 282): a 167 deg slew at 0.16 rad/s with 0.52 s ramps at 4.03 m
# on the 10.19 m boom, bare pads. The governing case was a twin (the carrier's centre of gravity
# at -1.75 m, masses worst for the pads) at 3539.7 kg; its confirmation tried the drives' ends
# first, found the slewing drive's other end worse, and that twin kept the answer, so the band's
# inside was not tried there: at 2.836e7 N m/rad a pad was 36.2 N over its bearing.
LONG_FAST_SLEW_ON_PADS = LiftQuery(
    config=Configuration(compressibility_mn_per_m3=(112.6, 108.6, 97.9, 99.1)),
    radius_m=4.03,
    boom_length_m=10.19,
    operations=(
        Slewing(
            angle_deg=167.20388873202205,
            speed_rad_per_s=0.1599693638048017,
            ramp_s=0.5235781846710756,
        ),
    ),
    slew_start_deg=-74.7,
)


@pytest.mark.slow
def test_a_governing_twin_has_its_bands_inside_tried_even_where_a_drive_end_is_worse() -> None:
    _holds_with_at(LONG_FAST_SLEW_ON_PADS, "ground-bearing", SLEWING_DRIVE, 2.8359375e7)


# Query 236 of a combinations audit at the box's next case (seed 301): a 147 deg slew at 0.092
# rad/s on ground given as ranges, mats. The governing case kept 3024.5 kg with 38.8 N; its twin
# with the boom's damping at 0.005 s with 23.8 N, and that twin with the slewing drive at
# 2.836e7 N m/rad (inside its band) lifted S1 in the hold by 13.5 N, with the drive damping at
# 0.1 as well by 38.6 N: a twin that does not govern was not tried in turn.
SLEW_ON_RANGES_BESIDE_TWIN = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(192.5, 168.0, 85.4, 152.5), mat_area_m2=(0.61, 1.59, 1.19, 1.38)
    ),
    radius_m=7.42,
    boom_length_m=16.17,
    operations=(
        Slewing(
            angle_deg=-146.626895278191,
            speed_rad_per_s=0.09198658710773952,
            ramp_s=1.6583729587681164,
        ),
    ),
    slew_start_deg=-37.5,
    ground_ranges=(
        GroundRange(134.6072106935316, 250.0),
        GroundRange(117.47538387799123, 240.2545883937112),
        GroundRange(59.71665347131221, 122.1294157668032),
        GroundRange(106.6368811987718, 218.08824244072),
    ),
)


@pytest.mark.slow
def test_a_twin_beside_the_governing_case_is_tried_in_turn() -> None:
    """The twin's values the audit found, alone and together, keep the answer (model.confirm.
    _beside_twins_confirmed)."""
    q = SLEW_ON_RANGES_BESIDE_TWIN
    a = max_load(q, with_nominal=False)
    case = a.governing_case
    assert a.limit == "lift-off" and case is not None
    twin = {"boom_damping_s": 0.005, SLEWING_DRIVE: 2.8359375e7}
    trials = [
        replace(case, parameters={**case.parameters, **c}) for c in (twin, {**twin, DAMPING: 0.1})
    ]
    items = [(case_query(q, t), a.max_load_kg) for t in trials]
    for trial, check in zip(trials, checks_in_batches(items, stop=False), strict=True):
        assert check.permitted, (trial.parameters, check.margin_n, check.reason)


# Query 21 of a combinations audit at the box's next case (seed 302): an 85 deg slew at 0.147
# rad/s with 0.39 s ramps at 10.04 m on the 18.79 m boom, mats. The governing case (the slewing
# drive at 1.5e7 N m/rad) answered 2554.9 kg with no mass's other end worse there; its sibling
# with the drive at 6e7 kept that load with 244.7 N, and with the middle boom section's mass
# fraction at 0.36 (its other end) S0 lifted in the hold by 868 N (that case: 2493.4 kg).
FAST_SLEW_STIFF_DRIVE_MASSES = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(82.0, 118.3, 26.5, 169.0), mat_area_m2=(0.52, 0.77, 1.37, 1.03)
    ),
    radius_m=10.04,
    boom_length_m=18.79,
    operations=(
        Slewing(
            angle_deg=85.26409944454167,
            speed_rad_per_s=0.1474488409269631,
            ramp_s=0.3912032958812071,
        ),
    ),
    slew_start_deg=-70.0,
)


@pytest.mark.slow
def test_the_governing_cases_sibling_is_confirmed_as_it_is() -> None:
    """At the answer, the sibling the audit found (the stiff slewing drive) with the middle
    section's other end keeps every support down (model.confirm.with_sibling_confirmed)."""
    q = FAST_SLEW_STIFF_DRIVE_MASSES
    a = max_load(q, with_nominal=False)
    case = a.governing_case
    assert a.limit == "lift-off" and case is not None
    found = {SLEWING_DRIVE: 6e7, "boom_section_mass_fraction_middle": 0.36}
    trial = replace(case, parameters={**case.parameters, **found})
    check = probe(case_query(q, trial), a.max_load_kg)
    assert check.permitted, (check.margin_n, check.reason)


# Query 204 of a band audit (benchmarks/audit_bands.py, seed 401): a 20.5 deg slew at 0.204
# rad/s with 1.18 s ramps at 7.51 m on the 13.39 m boom, on ground given as ranges, mats. The
# governing ground corner's twin with the slewing drive at 4.57e7 N m/rad kept 3982.6 kg, while
# the corner +-+- (kept there with 29.1 N, the drive at 6e7) with the drive at 4.3e7-4.9e7
# lifted S3 in the hold by up to 65.2 N.
SHORT_FAST_SLEW_ON_RANGES = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(
            165.2990381850923,
            178.1192323003945,
            46.3899694051849,
            151.93634177129695,
        ),
        mat_area_m2=(
            0.8034581390508063,
            1.1443349710304607,
            1.4988521862291107,
            0.6588280777755708,
        ),
    ),
    radius_m=7.50581441791569,
    boom_length_m=13.38833656181788,
    operations=(
        Slewing(
            angle_deg=-20.535909963499073,
            speed_rad_per_s=0.2042333960382622,
            ramp_s=1.1775670775130658,
        ),
    ),
    slew_start_deg=-24.959909624518076,
    ground_ranges=(
        GroundRange(165.2990381850923, 250.0),
        GroundRange(178.1192323003945, 250.0),
        GroundRange(46.3899694051849, 61.83886887333533),
        GroundRange(151.93634177129695, 250.0),
    ),
)


# the corner's values the audit tried the drive's band at (the rest: the static worst ends)
AUDITED_CORNER = {
    "chassis_torsion_stiffness_n_m_per_rad": 2.4e7,
    "levelling_twist_rad": 0.002,
    "outrigger_stiffness_n_per_m": 2.6e7,
    DAMPING: 0.2,
    SLEWING_DRIVE: 6e7,
}


@pytest.mark.slow
def test_a_change_found_worse_at_one_case_is_taken_by_the_near_cases() -> None:
    """At the answer, the other ground corner with the slewing drive inside its band, where the
    audit found the dip, keeps every support down (model.twins._near_cases_with_changes)."""
    q = SHORT_FAST_SLEW_ON_RANGES
    a = max_load(q, with_nominal=False)
    assert a.limit == "lift-off" and a.governing_case is not None
    corner = next(
        row.case
        for row in a.cases
        if row.case.label.startswith("ground corner +-+-")
        and row.case.parameters.items() >= AUDITED_CORNER.items()
    )
    trials = [
        replace(corner, parameters={**corner.parameters, SLEWING_DRIVE: v})
        for v in (4.3125e7, 4.575e7, 4.875e7, 5.4375e7)
    ]
    items = [(case_query(q, t), a.max_load_kg) for t in trials]
    for trial, check in zip(trials, checks_in_batches(items, stop=False), strict=True):
        assert check.permitted, (trial.parameters[SLEWING_DRIVE], check.margin_n, check.reason)


# Query 304 of the same band audit: a 32.8 deg slew at 0.275 rad/s with 1.79 s ramps at 7.12 m
# on the 20.56 m boom, one ground value, mats. At 2342.2 kg the governing case kept 42.6 N, the
# outriggers' stiffness at 2.1e7 N/m 12.5 N more (it lowered nothing there); at a twin beside it
# (the slewing drive at 5.02e7 N m/rad, the boom's mass at 3251 kg), kept with 15.0 N, the same
# stiffness lifted S1 in the hold by 19.1 N (half the allowance: 8.9 N).
STEEP_SLEW_LONG_BOOM = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(88.91722479850367,) * 4,
        mat_area_m2=(1.5134317209883996, 1.139810995904603, 0.8777540901407541, 1.3609190430391966),
    ),
    radius_m=7.116355679912241,
    boom_length_m=20.55751156382722,
    operations=(
        Slewing(
            angle_deg=32.84131782103928,
            speed_rad_per_s=0.27472510730260197,
            ramp_s=1.7945473373464313,
        ),
    ),
    slew_start_deg=136.22819774345044,
)
AUDITED_TWIN = {
    "carrier_mass_kg": 11400.0,
    "carrier_cg_x_m": -1.75,
    "superstructure_mass_kg": 3800.0,
    "superstructure_cg_x_m": 0.7,
    "counterweight_mass_kg": 2450.0,
    "boom_mass_kg": 3251.0753276591363,
    "boom_section_mass_fraction_base": 0.4,
    "boom_section_mass_fraction_middle": 0.3,
    "hook_block_mass_kg": 210.0,
    DAMPING: 0.2,
    "ground_damping_ratio": 0.02,
    "chassis_damping_s": 0.003,
    "boom_damping_s": 0.005,
    SLEWING_DRIVE: 50185546.87500001,
    "chassis_torsion_stiffness_n_m_per_rad": 2.4e7,
    "levelling_twist_rad": 0.002,
}


@pytest.mark.slow
def test_a_twin_beside_has_the_values_that_nearly_lowered_its_origin_tried() -> None:
    """At the answer, the twin the audit found with the outriggers' stiffness where its dip lies
    keeps every support down (model.twins._beside_twins_confirmed: a value that came within
    twice the twin's loss of margin of lowering its origin's is tried at the twin; the
    outriggers' band in eighths, model.band_points.FREQUENCY_STEPS)."""
    q = STEEP_SLEW_LONG_BOOM
    a = max_load(q, with_nominal=False)
    assert a.limit == "lift-off" and a.governing_case is not None
    ground = a.governing_case.compressibility_mn_per_m3
    trials = [
        EnvelopeCase("audited twin", ground, {**AUDITED_TWIN, OUTRIGGER: v})
        for v in (2.05e7, 2.1e7, 2.15e7, 2.2e7)
    ]
    items = [(case_query(q, t), a.max_load_kg) for t in trials]
    for trial, check in zip(trials, checks_in_batches(items, stop=False), strict=True):
        assert check.margin_n is not None and check.result is not None, check.reason
        half = 0.5 * integration_allowance_n(check.result)
        assert check.margin_n > -half, (trial.parameters[OUTRIGGER], check.margin_n, half)


# Query 217 of a band audit (seed 402): a 44.9 deg slew at 0.232 rad/s with 2.88 s ramps at
# 8.06 m on the 19.81 m boom, mixed ground, mats. The governing twin (the slewing drive at
# 3.41e7 N m/rad) kept 1580.9 kg with 74.3 N, its largest cost 19 N; its twin beside with the
# boom's mass at 3040 kg and the drive at 3.55e7, kept with 61.6 N, was skipped as far, and there
# the drive's end 6e7 lifted S1 in the hold by 55.7 N (the first case's largest cost: 61 N).
SLOW_RAMP_SLEW_MIXED_GROUND = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(
            94.45095621203694,
            27.908574463514114,
            33.12626746534188,
            111.42004317857526,
        ),
        mat_area_m2=(1.5459409188244655, 0.940593152403508, 1.1343666065053124, 1.218936257657007),
    ),
    radius_m=8.055766567965716,
    boom_length_m=19.81121625374026,
    operations=(
        Slewing(
            angle_deg=-44.93694757812085,
            speed_rad_per_s=0.23209864892540755,
            ramp_s=2.88092582553446,
        ),
    ),
    slew_start_deg=165.11404974370515,
)


@pytest.mark.slow
def test_a_twin_beside_is_far_only_beyond_the_largest_cost_seen_in_the_query() -> None:
    """At the answer, the twin the audit found (the boom's mass at its lower end, the slewing
    drive inside its band) with the drive at its stiff end keeps every support down (model.
    twins._far: the reach is twice the largest cost any confirmation of the query saw)."""
    q = SLOW_RAMP_SLEW_MIXED_GROUND
    a = max_load(q, with_nominal=False)
    assert a.limit == "lift-off" and a.governing_case is not None
    ground = a.governing_case.compressibility_mn_per_m3
    twin = {
        "carrier_mass_kg": 11400.0,
        "carrier_cg_x_m": -1.75,
        "superstructure_mass_kg": 3800.0,
        "superstructure_cg_x_m": 0.7,
        "counterweight_mass_kg": 2450.0,
        "boom_mass_kg": 3040.0,
        "boom_section_mass_fraction_base": 0.4,
        "boom_section_mass_fraction_middle": 0.3,
        "hook_block_mass_kg": 210.0,
        DAMPING: 0.1,
        "ground_damping_ratio": 0.02,
        "chassis_damping_s": 0.001,
        "boom_damping_s": 0.005,
        "chassis_torsion_stiffness_n_m_per_rad": 2.4e7,
        "levelling_twist_rad": 0.002,
        OUTRIGGER: 2.6e7,
    }
    trials = [
        EnvelopeCase("audited twin", ground, {**twin, SLEWING_DRIVE: v})
        for v in (4.875e7, 5.4375e7, 6e7)
    ]
    items = [(case_query(q, t), a.max_load_kg) for t in trials]
    for trial, check in zip(trials, checks_in_batches(items, stop=False), strict=True):
        assert check.permitted, (trial.parameters[SLEWING_DRIVE], check.margin_n, check.reason)


# Query 289 of the same audit (seed 402): a 153.8 deg slew at 0.175 rad/s with 1.69 s ramps at
# 5.72 m on the 15.92 m boom, ground given as ranges, mats. A twin of a twin (the boom's mass at
# 3299 kg, the slewing drive at 3.96e7 N m/rad: a twin's worse values together), kept at 3321.0
# kg and never tried itself, lifted S1 in the hold by 33.0 N with the boom's mass at 3360 kg.
LONG_SLEW_ON_RANGES = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(
            140.78063584555548,
            71.9952532651753,
            162.15527897643727,
            165.9409540379815,
        ),
        mat_area_m2=(1.5812876922718977, 0.8733262481162221, 0.9936660515282947, 1.202633525853816),
    ),
    radius_m=5.724513758159162,
    boom_length_m=15.924577077259553,
    operations=(
        Slewing(
            angle_deg=153.80114872351425,
            speed_rad_per_s=0.17461068947628475,
            ramp_s=1.6858910032236798,
        ),
    ),
    slew_start_deg=-39.79668870547761,
    ground_ranges=(
        GroundRange(140.78063584555548, 250.0),
        GroundRange(71.9952532651753, 92.72643183128159),
        GroundRange(162.15527897643727, 205.61026265538584),
        GroundRange(165.9409540379815, 217.50425473658498),
    ),
)


@pytest.mark.slow
def test_a_twin_of_a_twin_is_tried_in_turn() -> None:
    """At the answer, the twin of a twin the audit found with the boom's mass at its upper end
    keeps every support down (model.twins._beside_twins_confirmed, BESIDE_ROUNDS)."""
    q = LONG_SLEW_ON_RANGES
    a = max_load(q, with_nominal=False)
    assert a.limit == "lift-off" and a.governing_case is not None
    twin = {
        "carrier_mass_kg": 11400.0,
        "carrier_cg_x_m": -1.75,
        "superstructure_mass_kg": 3800.0,
        "superstructure_cg_x_m": 0.7,
        "counterweight_mass_kg": 2450.0,
        "boom_section_mass_fraction_base": 0.4,
        "boom_section_mass_fraction_middle": 0.3,
        "hook_block_mass_kg": 210.0,
        DAMPING: 0.2,
        "ground_damping_ratio": 0.02,
        "chassis_damping_s": 0.003,
        "boom_damping_s": 0.005,
        SLEWING_DRIVE: 39609375.00000001,
        "chassis_torsion_stiffness_n_m_per_rad": 2.4e7,
        "levelling_twist_rad": 0.002,
        OUTRIGGER: 2.6e7,
    }
    ground = (250.0, 71.9952532651753, 205.61026265538584, 165.9409540379815)
    trials = [
        EnvelopeCase("audited twin of a twin", ground, {**twin, BOOM_MASS: v})
        for v in (3320.0, 3340.0, 3360.0)
    ]
    items = [(case_query(q, t), a.max_load_kg) for t in trials]
    for trial, check in zip(trials, checks_in_batches(items, stop=False), strict=True):
        assert check.permitted, (trial.parameters[BOOM_MASS], check.margin_n, check.reason)
