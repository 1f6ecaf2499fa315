"""Where the confirmation samples a band (model/band_points.py): pure functions, checked by hand."""

from __future__ import annotations

import itertools
import math

import pytest

from model.band_points import (
    CLOSER_FRACTIONS,
    FREQUENCY_STEPS,
    closer_values,
    inside_values,
    least_of,
    nearby_values,
    other_ends,
    parabola_minimum,
)
from model.case_labels import BOOM_MASS, SLEWING_DRIVE


def test_the_least_of_a_parabola_through_three_margins() -> None:
    """y = 2 (x - 3)^2 - 5 through x = 1, 2, 4 (any order): its least, (3, -5)."""
    x, y = parabola_minimum([(4.0, -3.0), (1.0, 3.0), (2.0, -3.0)])  # type: ignore[misc]
    assert x == pytest.approx(3.0) and y == pytest.approx(-5.0)
    assert parabola_minimum([(1.0, -3.0), (2.0, 3.0), (4.0, -3.0)]) is None  # opens downwards
    assert parabola_minimum([(1.0, 3.0), (2.0, 1.0), (3.0, 0.0)]) is None  # least beyond 3
    assert parabola_minimum([(1.0, 3.0), (2.0, float("-inf")), (3.0, 0.0)]) is None


def test_the_least_of_points_is_the_parabolas_where_that_is_lower() -> None:
    assert least_of([(1.0, 3.0), (2.0, -3.0), (4.0, -3.0)]) == pytest.approx((3.0, -5.0))
    assert least_of([(1.0, 3.0), (2.0, 1.0), (3.0, 0.0)]) == (3.0, 0.0)  # the end: no vertex


def test_frequency_steps_are_equal_in_the_square_root() -> None:
    """The slewing drive's band 1.5e7-6e7 N m/rad in eighths of its frequency; the boom's mass
    3040-3360 kg in eighths too, which puts a point at 3320 kg (inside the dip of seed 233,
    query 46, at 3300-3350 kg); other values at the middle."""
    drive = inside_values(SLEWING_DRIVE, 1.5e7, 6e7)
    assert len(drive) == FREQUENCY_STEPS[SLEWING_DRIVE] - 1
    roots = [math.sqrt(v) for v in [1.5e7, *drive, 6e7]]
    steps = [b - a for a, b in itertools.pairwise(roots)]
    assert steps == pytest.approx([steps[0]] * len(steps))
    assert drive[0] == pytest.approx(1.898e7, rel=1e-3)
    mass = inside_values(BOOM_MASS, 3040.0, 3360.0)
    assert len(mass) == 7 and any(abs(v - 3320.0) < 5.0 for v in mass)
    assert inside_values("counterweight_mass_kg", 2450.0, 2550.0) == [2500.0]


def test_nearby_values_lie_a_quarter_and_a_half_step_either_side_inside_the_band() -> None:
    low, high = 1.5e7, 6e7
    step = (math.sqrt(high) - math.sqrt(low)) / FREQUENCY_STEPS[SLEWING_DRIVE]
    value = 2.149e7
    near = nearby_values(SLEWING_DRIVE, value, low, high)
    offsets = sorted(math.sqrt(v) - math.sqrt(value) for v in near)
    expected = sorted(s * f * step for s in (-1, 1) for f in CLOSER_FRACTIONS)
    assert offsets == pytest.approx(expected)
    # a value sampled at the middle of its band: steps of half the band
    mass = nearby_values("counterweight_mass_kg", 2500.0, 2450.0, 2550.0)
    half = (math.sqrt(2550.0) - math.sqrt(2450.0)) / 2
    assert sorted(math.sqrt(v) - math.sqrt(2500.0) for v in mass) == pytest.approx(
        sorted(s * f * half for s in (-1, 1) for f in CLOSER_FRACTIONS)
    )
    # next to the band's end only the values inside it
    at_end = nearby_values(SLEWING_DRIVE, (math.sqrt(low) + 0.3 * step) ** 2, low, high)
    assert len(at_end) == 3 and all(low <= v <= high for v in at_end)


def test_the_closer_look_goes_from_the_worst_point_towards_each_neighbour() -> None:
    points = [(1.0, 5.0), (2.0, -1.0), (4.0, 3.0)]
    assert sorted(closer_values(points)) == pytest.approx([1.5, 1.75, 2.5, 3.0])
    assert sorted(closer_values([(1.0, -2.0), (3.0, 1.0)])) == pytest.approx([1.5, 2.0])


def test_the_other_ends_of_a_band_are_both_ends_for_a_value_inside_it() -> None:
    assert other_ends(1.5e7, 1.5e7, 6e7) == [6e7]
    assert other_ends(6e7, 1.5e7, 6e7) == [1.5e7]
    assert other_ends(2.5e7, 1.5e7, 6e7) == [1.5e7, 6e7]
