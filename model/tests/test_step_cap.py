"""The step at a stability bound (model/native/src/integrate.c; docs/model.md, section 7).

Where a lightly damped mode's stability sets the explicit step (the chassis modes, about 40 Hz,
10.7 ms for RK4), step control grows the step past the bound, the mode grows until the error
estimate rejects the step, and again a few steps later: the README's lift at drive damping 0.1
rejected 622 steps beside 4,085 accepted ones. Two rejections of about the same size cap the
next steps just under it (56 rejected, 13 % fewer evaluations). A cap only makes steps smaller,
so the support forces stay as close to a run ten thousand times tighter as without it.
"""

from __future__ import annotations

import numpy as np
import pytest

import model.native_job as native_job
from model.configuration import Configuration
from model.operations import Slewing
from model.probe import integration_allowance_n
from model.simulation import SimulationResult, simulate
from model.types import Scenario


def _readme_lift(damping: float) -> Scenario:
    """The README's lift (2.2 t at 9 m on the 14 m boom, a 120 deg slew, soft ground under S0)."""
    config = Configuration(
        compressibility_mn_per_m3=(30.0, 80.0, 80.0, 80.0), mat_area_m2=(1.0,) * 4, load_kg=2199.7
    )
    return Scenario(
        config=config.with_(crane=config.crane.with_values(drive_damping_ratio=damping)),
        boom_length_m=14.0,
        radius_m=9.0,
        operations=(Slewing(angle_deg=120.0, speed_rad_per_s=0.0675),),
    )


def _run(sc: Scenario, rtol: float = 1e-6) -> SimulationResult:
    return simulate(sc, sample_dt_s=0.0, stop_on_liftoff=False, rtol=rtol)


def _uncapped(sc: Scenario) -> SimulationResult:
    kept = native_job.STABILITY_CAP_STEPS
    native_job.STABILITY_CAP_STEPS = 0
    try:
        return _run(sc)
    finally:
        native_job.STABILITY_CAP_STEPS = kept


def _tight_classical(sc: Scenario) -> SimulationResult:
    kept = native_job.STABILITY_CAP_STEPS, native_job.DAMPER_COORDINATE
    native_job.STABILITY_CAP_STEPS, native_job.DAMPER_COORDINATE = 0, None
    try:
        return _run(sc, rtol=1e-10)
    finally:
        native_job.STABILITY_CAP_STEPS, native_job.DAMPER_COORDINATE = kept


# 0.1: classical RK4 at the chassis modes' bound; 0.2: the luffing drive's mode taken exactly
# (it relaxes at about 390 1/s), and then the chassis modes set the step
@pytest.mark.parametrize("damping", [0.1, 0.2])
def test_the_cap_spares_the_rejections_at_a_stability_bound_with_the_same_forces(
    damping: float,
) -> None:
    sc = _readme_lift(damping)
    capped, free, tight = _run(sc), _uncapped(sc), _tight_classical(sc)
    assert free.n_rejected > 0.1 * free.n_steps, (free.n_rejected, free.n_steps)
    assert capped.n_rejected < 0.25 * free.n_rejected, (capped.n_rejected, free.n_rejected)
    assert capped.n_rhs < 0.92 * free.n_rhs, (capped.n_rhs, free.n_rhs)
    assert capped.hold is not None and tight.hold is not None
    allowance = integration_allowance_n(capped)
    for a, b in (
        (capped.min_support_force_n, tight.min_support_force_n),
        (capped.max_support_force_n, tight.max_support_force_n),
        (capped.hold.min_support_force_n, tight.hold.min_support_force_n),
    ):
        assert np.max(np.abs(a - b)) <= 0.05 * allowance, (a - b, allowance)
