"""What a simulation refuses before it integrates: the simulated time and (given one) the sample
budget, named by the fields of the request that asks for them (/v1/simulate)."""

from __future__ import annotations

import math

import pytest

from model.bounds import MAX_SAMPLES
from model.errors import InputRangeError
from model.simulation import MAX_DURATION_S, simulate
from model.types import Scenario


def test_too_many_samples_names_the_interval_and_the_smallest_allowed(
    paper_slewing: Scenario,
) -> None:
    duration = 300.0
    dt = duration / MAX_SAMPLES  # one sample more than the budget
    with pytest.raises(InputRangeError) as err:
        simulate(paper_slewing, duration_s=duration, sample_dt_s=dt, max_samples=MAX_SAMPLES)
    assert err.value.field == "sample_interval_s"
    assert f"{MAX_SAMPLES + 1} samples" in str(err.value)
    smallest = float(str(err.value.allowed).split()[1])
    assert smallest == pytest.approx(duration / (MAX_SAMPLES - 1), rel=1e-5)


def test_the_budget_itself_is_accepted_and_the_duration_reported(paper_slewing: Scenario) -> None:
    duration = 2.0
    dt = duration / (MAX_SAMPLES - 1)  # exactly the budget
    res = simulate(
        paper_slewing,
        duration_s=duration,
        sample_dt_s=dt,
        stop_on_liftoff=False,
        max_samples=MAX_SAMPLES,
    )
    assert len(res.time_s) == MAX_SAMPLES
    assert res.duration_s == duration == pytest.approx(res.t_final_s)


def test_a_library_caller_without_a_budget_gets_every_sample(paper_slewing: Scenario) -> None:
    duration = 2.0
    dt = duration / MAX_SAMPLES  # one more than the service's answers may carry
    res = simulate(paper_slewing, duration_s=duration, sample_dt_s=dt, stop_on_liftoff=False)
    assert len(res.time_s) == MAX_SAMPLES + 1


def test_a_duration_outside_the_range_names_the_duration(paper_slewing: Scenario) -> None:
    with pytest.raises(InputRangeError) as err:
        simulate(paper_slewing, duration_s=math.nextafter(MAX_DURATION_S, math.inf))
    assert err.value.field == "duration_s"
