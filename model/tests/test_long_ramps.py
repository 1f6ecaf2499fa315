"""A slew with long ramps: the slewing drive's dips narrow, and a dip's edge is looked at closer.

Seed 403's query 243 of the band audit (benchmarks/audit_bands.py): a 22.6 deg slew at 0.165
rad/s with 2.96 s ramps and a 3.0 deg luff, at 10.78 m on the 19.08 m boom, one ground value,
bare pads. Session 21's search sampled the slewing drive's band in eighths of its root and
answered 1981.9 kg; the dip between 2.40e7 and 2.80e7 N m/rad (S1 lifting in the hold by 97 N
at 2.625e7, half the allowance 11.2 N) lay between two eighths, and the one at its edge,
2.836e7 (+22 N), was no lower than the case's own margin (+8.6 N at 1.5e7). docs/model.md 8.2.
"""

from __future__ import annotations

from dataclasses import replace

import pytest

from model.band_points import SLEWING_STEPS_PER_RAMP_S, dip_edge, frequency_steps, inside_values
from model.case_labels import SLEWING_DRIVE
from model.configuration import Configuration
from model.envelope import case_query
from model.operations import Luffing, Slewing
from model.probe import probe
from model.search import max_load
from model.types import EnvelopeCase, LiftQuery

LONG_RAMPS = LiftQuery(
    config=Configuration(compressibility_mn_per_m3=(185.1395979541721,) * 4),
    radius_m=10.778180880388433,
    boom_length_m=19.084213878833033,
    operations=(
        Slewing(
            angle_deg=22.55144063699081,
            speed_rad_per_s=0.16545427081883668,
            ramp_s=2.9602598927366643,
        ),
        Luffing(
            angle_deg=3.0126167591710917,
            speed_rad_per_s=0.043772546118486924,
            ramp_s=2.1787110329604777,
        ),
    ),
    slew_start_deg=61.73091556700382,
)
OLD_ANSWER_KG = 1981.9
# the governing case as the audit printed it
GOVERNING = EnvelopeCase(
    label="given ground, k_tor 2.4e+07 N m/rad, twist +2.0e-03 rad, outrigger 2.6e+07 N/m",
    compressibility_mn_per_m3=(185.1395979541721,) * 4,
    parameters={
        "carrier_mass_kg": 11400.0,
        "carrier_cg_x_m": -1.75,
        "superstructure_mass_kg": 3800.0,
        "superstructure_cg_x_m": 0.7,
        "counterweight_mass_kg": 2450.0,
        "boom_mass_kg": 3360.0,
        "boom_section_mass_fraction_base": 0.4,
        "boom_section_mass_fraction_middle": 0.3,
        "hook_block_mass_kg": 210.0,
        "drive_damping_ratio": 0.1,
        "ground_damping_ratio": 0.02,
        "chassis_damping_s": 0.001,
        "boom_damping_s": 0.005,
        SLEWING_DRIVE: 1.5e7,
        "chassis_torsion_stiffness_n_m_per_rad": 2.4e7,
        "levelling_twist_rad": 0.002,
        "outrigger_stiffness_n_per_m": 2.6e7,
    },
)
# that case's margins (N) at the old answer at the eighths of the band's root, as simulated
EIGHTHS = [
    (1.5e7, 8.6),
    (1.898e7, 46.7),
    (2.344e7, 120.9),
    (2.836e7, 22.3),
    (3.375e7, 157.1),
    (3.961e7, 210.3),
    (4.594e7, 257.7),
    (5.273e7, 304.5),
    (6e7, 321.4),
]


def test_long_ramps_sample_the_slewing_drive_finer() -> None:
    assert frequency_steps(SLEWING_DRIVE, 1.0) == 8
    steps = frequency_steps(SLEWING_DRIVE, 2.96)
    assert steps is not None and steps >= SLEWING_STEPS_PER_RAMP_S * 2.96
    assert frequency_steps("boom_mass_kg", 2.96) == 8  # not the slew's: the boom's frequency
    points = inside_values(SLEWING_DRIVE, 1.5e7, 6e7, 2.96)
    assert any(2.40e7 < v < 2.80e7 for v in points)  # a point inside the dip
    assert not any(2.40e7 < v < 2.80e7 for v in inside_values(SLEWING_DRIVE, 1.5e7, 6e7))


def test_a_dip_edge_is_found_where_no_point_lowered_the_margin() -> None:
    kept = 8.6 - 11.2  # the case's margin less half the allowance
    assert min(m for _, m in EIGHTHS) == 8.6  # no sampled point lowered it
    assert dip_edge(EIGHTHS, kept) == EIGHTHS[2:5]
    shallow = [(v, m + 40.0 if k == 3 else m) for k, (v, m) in enumerate(EIGHTHS)]
    assert dip_edge(shallow, kept) == []  # 62 N between 121 and 157: not as deep again


@pytest.mark.slow
def test_the_answer_keeps_s1_down_at_the_dip() -> None:
    q = LONG_RAMPS
    at_dip = replace(GOVERNING, parameters={**GOVERNING.parameters, SLEWING_DRIVE: 2.625e7})
    old = probe(case_query(q, at_dip), OLD_ANSWER_KG)
    assert not old.permitted and "S1" in old.reason
    a = max_load(q, with_nominal=False)
    assert 0.0 < a.max_load_kg < OLD_ANSWER_KG
    for v in (2.5e7, 2.584e7, 2.625e7, 2.708e7):
        inside = replace(GOVERNING, parameters={**GOVERNING.parameters, SLEWING_DRIVE: v})
        check = probe(case_query(q, inside), a.max_load_kg)
        assert check.permitted, (v, check.reason)
