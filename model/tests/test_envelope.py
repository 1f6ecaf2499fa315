"""The uncertainty envelope: ground ranges, parameter bands, continuous static limits."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from benchmarks.bench_search import README
from model.boom import cg_fraction
from model.bracket import probe
from model.case_labels import OUTRIGGER, SLEWING_DRIVE, TORSION, label_words, names_value
from model.configuration import Configuration
from model.confirm import MASS_TWIN
from model.crane import get_crane
from model.envelope import case_query, cases
from model.operations import Slewing
from model.probe import bearing_capacity_n
from model.search import max_load
from model.static_caps import case_screen_kg
from model.static_limits import static_limits_of, static_screen, sweep
from model.twins import _twin_label
from model.types import GroundRange, LiftQuery, MaxLoadAnswer

SLEW = (Slewing(angle_deg=120.0, speed_rad_per_s=0.0675),)


def _query(s0: GroundRange, rest: float = 80.0) -> LiftQuery:
    return LiftQuery(
        bearing_limit=False,
        config=Configuration(),
        radius_m=9.0,
        boom_length_m=14.0,
        operations=SLEW,
        ground_ranges=(
            s0,
            GroundRange(rest, rest),
            GroundRange(rest, rest),
            GroundRange(rest, rest),
        ),
    )


def _point(cp: tuple[float, float, float, float], envelope: bool = True) -> LiftQuery:
    return LiftQuery(
        bearing_limit=False,
        config=Configuration(compressibility_mn_per_m3=cp),
        radius_m=9.0,
        boom_length_m=14.0,
        operations=SLEW,
        envelope=envelope,
    )


@pytest.fixture(scope="module")
def ranged():  # type: ignore[no-untyped-def]
    q = _query(GroundRange(25.0, 60.0))
    return q, max_load(q)


def test_zero_width_range_is_the_point_answer() -> None:
    ranged = max_load(_query(GroundRange(40.0, 40.0)))
    point = max_load(_point((40.0, 80.0, 80.0, 80.0)))
    assert ranged.max_load_kg == point.max_load_kg


@pytest.mark.slow
def test_range_answer_is_below_every_point_inside(ranged) -> None:  # type: ignore[no-untyped-def]
    _, a = ranged
    rng = np.random.default_rng(7)
    for cp0 in rng.uniform(25.0, 60.0, size=3):
        inside = max_load(_point((float(cp0), 80.0, 80.0, 80.0)))
        assert a.max_load_kg <= inside.max_load_kg, cp0


@pytest.mark.slow
def test_widening_the_range_never_raises_the_answer(ranged) -> None:  # type: ignore[no-untyped-def]
    _, wide = ranged
    narrow = max_load(_query(GroundRange(35.0, 50.0)))
    assert wide.max_load_kg <= narrow.max_load_kg


def test_envelope_answer_is_below_nominal_and_names_its_case(ranged) -> None:  # type: ignore[no-untyped-def]
    q, a = ranged
    assert a.governing_case is not None and a.nominal_max_load_kg is not None
    assert a.max_load_kg <= a.nominal_max_load_kg
    nominal = max_load(replace(_point(a.governing_case.compressibility_mn_per_m3), envelope=False))
    # the same limit, found from another start: equal within the search's bracket tolerance
    tol = max(10.0, 0.005 * nominal.max_load_kg)
    assert a.nominal_max_load_kg == pytest.approx(nominal.max_load_kg, abs=tol)
    # the evidence: the governing case, re-run at the answer, keeps every support down
    again = probe(case_query(q, a.governing_case), a.max_load_kg)
    assert again.permitted
    # the box's cases, then those the masses' confirmation added (model.confirm.MASS_TWIN)
    labels = [row.case.label for row in a.cases]
    box = len(cases(q))
    assert not any(label.endswith(MASS_TWIN) for label in labels[:box])
    assert all(label.endswith(MASS_TWIN) for label in labels[box:])
    # every case was simulated at the answer, or searched
    assert {c.status for c in a.cases} <= {"searched", "kept down at the answer"}
    _assert_labels_name_their_values(a)


def _assert_labels_name_their_values(a: MaxLoadAnswer) -> None:
    """Each value a case's label names is the case's own, named once."""
    for row in a.cases:
        parts = row.case.label.removesuffix(MASS_TWIN).split(", ")
        for name, value in row.case.parameters.items():
            named = [part for part in parts if names_value(part, name)]
            assert named in ([], [label_words(name, value)]), (row.case.label, name, value)


def test_the_readme_examples_labels_name_their_values_once() -> None:
    """The README example's governing twin took the slewing drive inside its band, from a case
    that named its end: its label had named both (6e+07 and 3.521e+07 N m/rad)."""
    a = max_load(README)
    assert a.governing_case is not None and a.governing_case.label.endswith(MASS_TWIN)
    drive = a.governing_case.parameters[SLEWING_DRIVE]
    assert a.governing_case.label.count("slewing") == 1
    assert label_words(SLEWING_DRIVE, drive) in a.governing_case.label
    _assert_labels_name_their_values(a)


def test_a_twins_label_names_its_changed_value_once() -> None:
    """A twin of a case that named the slewing drive at its end names the value it took instead
    (it had named both: 'slewing drive 6e+07 N m/rad, slewing_drive_... 3.521e+07')."""
    stem = "given ground, k_tor 2.4e+07 N m/rad, outrigger 2.6e+07 N/m, slewing drive 6e+07 N m/rad"
    label = _twin_label(stem, {SLEWING_DRIVE: 3.521e7, "boom_mass_kg": 3320.0})
    assert label == (
        "given ground, k_tor 2.4e+07 N m/rad, outrigger 2.6e+07 N/m, "
        "slewing drive 3.52e+07 N m/rad, boom_mass_kg 3320" + MASS_TWIN
    )
    assert _twin_label(label.removesuffix(MASS_TWIN), {OUTRIGGER: 1.4e7}).count("outrigger") == 1


@pytest.mark.parametrize("ground", ["range", "point"])
def test_the_answer_does_not_depend_on_how_many_threads_run_it(
    monkeypatch: pytest.MonkeyPatch, ground: str
) -> None:
    """model/parallel.py: cases run side by side, yet every number is the one-thread number.
    On a point ground the nominal comparison runs beside the envelope: in a thread of its own
    with two threads, sharing the integrator's lanes with it with one (side_by_side)."""
    q = _query(GroundRange(30.0, 45.0)) if ground == "range" else _point((30.0, 80.0, 80.0, 80.0))
    monkeypatch.setenv("CRANE_MODEL_THREADS", "2")
    two = max_load(q)
    monkeypatch.setenv("CRANE_MODEL_THREADS", "1")
    one = max_load(q)
    assert (one.max_load_kg, one.nominal_max_load_kg, one.simulations) == (
        two.max_load_kg,
        two.nominal_max_load_kg,
        two.simulations,
    )
    assert one.min_support_force_n == two.min_support_force_n
    assert [(c.status, c.simulations) for c in one.cases] == [
        (c.status, c.simulations) for c in two.cases
    ]


def test_envelope_covers_each_torsion_stiffness_of_the_band() -> None:
    """Issue 7: on mixed ground the answer swings with k_tor in both directions; the envelope
    answer lies at or below the nominal-parameter answer at each k_tor of the band."""
    cp = (250.0, 250.0, 250.0, 30.0)
    a = max_load(_point(cp))
    lo, hi, _ = get_crane().bands[TORSION]
    for k_tor in (lo, get_crane()[TORSION], hi):
        crane = get_crane().with_values(**{TORSION: k_tor})
        q = replace(
            _point(cp, envelope=False),
            config=Configuration(crane=crane, compressibility_mn_per_m3=cp),
        )
        assert a.max_load_kg <= max_load(q).max_load_kg + 1e-9, k_tor


@pytest.mark.parametrize(
    ("k_tor", "independent_kg"), [(0.0, 7750.0), (8e6, 6936.0), (2.5e7, 6054.0)]
)
def test_static_lift_off_with_a_soft_pad_matches_the_independent_code(
    k_tor: float, independent_kg: float
) -> None:
    """Issue 7's figures from an independent elastostatic code (four supports, frame torsion
    spring): one soft pad under S0 (30 against 80), radius 6 m, boom 14 m, any slew angle."""
    # the independent code's boom has its centre of gravity at 4/9 of its length (the earlier
    # fixed taper 0.5): give the sections the base share that puts it there at 14 m
    crane = get_crane()
    lo, hi = (crane.with_values(boom_section_mass_fraction_base=f) for f in (0.3, 0.6))
    c_lo, c_hi = cg_fraction(lo, 14.0), cg_fraction(hi, 14.0)
    base = 0.3 + (4.0 / 9.0 - c_lo) * (0.6 - 0.3) / (c_hi - c_lo)  # cg is linear in it
    cfg = Configuration(
        crane=crane.with_values(**{TORSION: k_tor, "boom_section_mass_fraction_base": base}),
        compressibility_mn_per_m3=(30.0, 80.0, 80.0, 80.0),
    )
    assert cg_fraction(cfg.crane, 14.0) == pytest.approx(4.0 / 9.0, rel=1e-12)
    q = LiftQuery(
        config=cfg,
        radius_m=6.0,
        boom_length_m=14.0,
        operations=(Slewing(360.0),),
        bearing_limit=False,
    )
    limits, _ = static_limits_of(q)
    assert limits.lift_off_kg == pytest.approx(independent_kg, rel=2e-3)


def test_static_lift_off_is_the_continuous_minimum() -> None:
    """Not the 10 deg grid: no angle on a 0.25 deg grid gives a lower static lift-off."""
    cfg = Configuration(compressibility_mn_per_m3=(30.0, 80.0, 80.0, 80.0))
    q = LiftQuery(
        config=cfg,
        radius_m=6.0,
        boom_length_m=14.0,
        operations=(Slewing(360.0),),
        bearing_limit=False,
    )
    limits, _ = static_limits_of(q)
    fine = np.arange(200.0, 260.0, 0.25)
    sw = sweep(cfg, 6.0, 14.0, fine)
    with np.errstate(divide="ignore", invalid="ignore"):
        roots = np.where(sw.slope_n_per_kg < 0, -sw.forces_unloaded_n / sw.slope_n_per_kg, np.inf)
    assert limits.lift_off_kg <= float(np.min(roots)) * (1 + 2e-4)
    coarse, _ = static_limits_of(replace(q), refine=False)
    assert limits.lift_off_kg <= coarse.lift_off_kg


def test_the_screen_is_the_lowest_static_limit_of_each_case() -> None:
    """The envelope ranks its cases by static_screen: for every case of a ground box (and a
    strength-limited short radius), the lowest of the static lift-off, capacity and strength
    that static_limits_of reports."""
    for q in (
        _query(GroundRange(25.0, 60.0)),
        replace(_query(GroundRange(25.0, 60.0)), radius_m=3.0),
    ):
        for case in cases(q)[::7]:
            cq = case_query(q, case)
            limits, _ = static_limits_of(cq, refine=False)
            lowest = min(limits.lift_off_kg, limits.capacity_kg, limits.structural_kg)
            assert static_screen(cq)[0] == lowest, case.label


def test_a_pad_that_reaches_its_bearing_first_ranks_its_case_by_that_load() -> None:
    """Where the bearing applies, the screen is also the load at which a static pad force
    reaches what its ground bears (the case whose pads give first is searched first: ranked by
    lift-off alone, a hoist over soft ground searched 150 of its 340 cases, 6131 simulations)."""
    q = replace(
        _query(GroundRange(18.0, 30.0), rest=30.0),
        bearing_limit=True,
        config=Configuration(mat_area_m2=(0.5,) * 4),
    )
    by_bearing, by_lift_off = 0, 0
    for case in cases(q)[::3]:
        cq = case_query(q, case)
        screen = case_screen_kg(cq)
        lowest, sw = static_screen(cq)
        assert 0.0 < screen <= lowest, case.label
        if screen < lowest:  # a pad reaches its bearing statically at the screen, none before
            use = sw.forces_n(screen) / bearing_capacity_n(cq)
            assert float(np.max(use)) == pytest.approx(1.0, abs=1e-9), case.label
            assert float(np.max(sw.forces_n(0.99 * screen) / bearing_capacity_n(cq))) < 1.0
            by_bearing += 1
        else:
            by_lift_off += 1
    assert by_bearing > 0 and by_lift_off > 0  # the premise: a box where either comes first
