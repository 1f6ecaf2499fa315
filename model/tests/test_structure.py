"""The strength table: short radii are strength-limited and fall as the boom extends."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from model.boom import cg_fraction, mass_taper
from model.configuration import Configuration
from model.crane import get_crane
from model.operations import Luffing
from model.search import max_load
from model.structure import structural_capacity_along_kg, structural_capacity_kg
from model.types import LiftQuery

CFG = Configuration(compressibility_mn_per_m3=(100.0,) * 4, mat_area_m2=(1.0,) * 4)


def test_table_reproduces_its_published_anchor() -> None:
    """16 t class: 48 t m on the retracted boom, so 16 t (with the hook block) at 3.0 m."""
    c = get_crane()
    hook = c["hook_block_mass_kg"]
    at_3m = structural_capacity_kg(CFG, 3.0, c["boom_length_min_m"])
    assert (at_3m + hook) * 3.0 == pytest.approx(48000.0)
    extended = structural_capacity_kg(CFG, 6.5, c["boom_length_max_m"])
    assert (extended + hook) * 6.5 == pytest.approx(38000.0)


def test_short_radius_is_strength_limited_and_falls_with_boom_length() -> None:
    loads = []
    for boom in (8.5, 11.0, 14.0, 17.0):  # the 21 m boom cannot reach 4 m
        a = max_load(LiftQuery(config=CFG, radius_m=4.0, boom_length_m=boom))
        assert a.limit == "structure", (boom, a.limit, a.message)
        assert a.max_load_kg <= structural_capacity_kg(CFG, 4.0, boom)
        loads.append(a.max_load_kg)
    assert all(a > b for a, b in itertools.pairwise(loads)), loads


def test_luffing_down_moves_the_load_out_and_lowers_the_strength_limit() -> None:
    start = structural_capacity_kg(CFG, 6.0, 14.0)
    along = structural_capacity_along_kg(CFG, 6.0, 14.0, 1.0, (Luffing(angle_deg=-10.0),))
    assert along < start


def test_the_boom_centre_of_gravity_follows_the_sections() -> None:
    """Retracted: the nested sections' centre at half the length; extending moves the middle
    and tip sections out, so the centre moves out in metres but falls as a fraction."""
    crane = get_crane()
    lengths = np.linspace(crane["boom_length_min_m"], crane["boom_length_max_m"], 6)
    fractions = [cg_fraction(crane, float(b)) for b in lengths]
    assert fractions[0] == pytest.approx(0.5)
    assert all(a > b for a, b in itertools.pairwise(fractions))
    metres = [f * b for f, b in zip(fractions, lengths, strict=True)]
    assert all(a < b for a, b in itertools.pairwise(metres))
    for b, c in zip(lengths, fractions, strict=True):  # the generated taper has that centre
        g = mass_taper(crane, float(b))
        assert -1e-12 <= g < 1.0  # a uniform boom (gamma 0) when retracted
        assert (0.5 - g / 3.0) / (1.0 - g / 2.0) == pytest.approx(c, rel=1e-12)
