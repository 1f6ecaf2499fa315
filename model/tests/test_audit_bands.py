"""The band audit (benchmarks/audit_bands.py) finds what it was written to find.

An audit that finds nothing is evidence only if it can find something: at the load session 20's
search answered for seed 401's query 204 (3982.6 kg), the ground corner the audit flagged, with
the slewing drive inside its band, lifts S3 in the hold by 65 N. The audit's trials of that case
must show it; at a light load they must not.
"""

from __future__ import annotations

import random

import numpy as np
import pytest

from benchmarks.audit_bands import INSIDE_POINTS, audit_case, band_points, random_query
from model.tests.test_mass_ends import SHORT_FAST_SLEW_ON_RANGES
from model.types import EnvelopeCase

# the corner as the audit printed it (its static worst ends, the drives' ends session 20 took)
FLAGGED = EnvelopeCase(
    label="ground corner +-+-, k_tor 2.4e+07 N m/rad, twist +2.0e-03 rad, outrigger 2.6e+07 N/m",
    compressibility_mn_per_m3=(250.0, 178.1192323003945, 61.83886887333533, 151.93634177129695),
    parameters={
        "carrier_mass_kg": 11400.0,
        "carrier_cg_x_m": -1.45,
        "superstructure_mass_kg": 3800.0,
        "superstructure_cg_x_m": 0.7,
        "counterweight_mass_kg": 2450.0,
        "boom_mass_kg": 3360.0,
        "boom_section_mass_fraction_base": 0.4,
        "boom_section_mass_fraction_middle": 0.3,
        "hook_block_mass_kg": 210.0,
        "drive_damping_ratio": 0.2,
        "ground_damping_ratio": 0.02,
        "chassis_damping_s": 0.001,
        "boom_damping_s": 0.005,
        "slewing_drive_stiffness_n_m_per_rad": 6e7,
        "chassis_torsion_stiffness_n_m_per_rad": 2.4e7,
        "levelling_twist_rad": 0.002,
        "outrigger_stiffness_n_per_m": 2.6e7,
    },
)
SLEWING_DRIVE = "slewing_drive_stiffness_n_m_per_rad"


def test_band_points_are_both_ends_and_evenly_inside() -> None:
    points = band_points(1.5e7, 6e7)
    assert len(points) == INSIDE_POINTS + 2
    assert points[0] == 1.5e7 and points[-1] == pytest.approx(6e7)
    steps = np.diff(points)
    np.testing.assert_allclose(steps, (6e7 - 1.5e7) / (INSIDE_POINTS + 1))


@pytest.mark.slow
def test_the_audit_finds_the_dip_session_20_missed_and_nothing_at_a_light_load() -> None:
    at_old_answer = audit_case(SHORT_FAST_SLEW_ON_RANGES, FLAGGED, 3982.6)
    found = [t for t in at_old_answer if t.found]
    assert found, "the audit no longer finds the slewing drive's dip"
    assert any(SLEWING_DRIVE in t.change for t in found)
    worst = min(t.margin_n for t in found if t.margin_n is not None)
    assert worst < -40.0, worst  # S3 about 65 N under the reserve with the allowance kept
    light = audit_case(SHORT_FAST_SLEW_ON_RANGES, FLAGGED, 2000.0)
    assert not [t for t in light if t.found]


def test_the_random_queries_are_reproducible_and_varied() -> None:
    first = [random_query(random.Random(7)) for _ in range(2)]
    assert first[0] == first[1]  # a seed gives the same query: a finding can be re-run
    many = [random_query(random.Random(k)) for k in range(40)]
    kinds = {tuple(type(op).__name__ for op in q.operations) for q in many}
    assert len(kinds) >= 3, kinds
    assert any(q.ground_ranges is not None for q in many)
    assert any(q.ground_ranges is None for q in many)
