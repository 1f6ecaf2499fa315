"""Many simulations in one compiled batch (model/native/src/integrate.c, CRANE_LANES side by
side) give each exactly what it gives alone, whatever runs beside it and in which lane."""

from __future__ import annotations

import numpy as np
import pytest

from model.configuration import Configuration
from model.errors import IntegrationError
from model.operations import Hoisting, Luffing, Slewing
from model.simulation import SimulationResult, prepare, simulate, simulate_many
from model.types import Scenario

GROUND = (50.0, 30.0, 80.0, 50.0)  # MN/m3: unequal, so the lanes' parameters differ too


def _slew(load_kg: float, **changes: object) -> Scenario:
    fields: dict[str, object] = {
        "config": Configuration(compressibility_mn_per_m3=GROUND, load_kg=load_kg),
        "boom_length_m": 14.0,
        "radius_m": 9.0,
        "operations": (Slewing(angle_deg=90.0, speed_rad_per_s=0.2, ramp_s=0.3),),
    }
    fields.update(changes)
    return Scenario(**fields)  # type: ignore[arg-type]


# (scenario, simulate() settings): a full run with samples, runs stopped at a lift-off (their
# lanes take the next job early), reduced models with frozen and prescribed coordinates, the
# load's ground contact, the engine drive law (a release re-evaluates mid-run) and a run that
# leaves the validated range.
JOBS: list[tuple[Scenario, dict[str, object]]] = [
    (_slew(3000.0), {"sample_dt_s": 0.05, "stop_on_liftoff": False}),
    (_slew(5000.0), {"sample_dt_s": 0.0}),  # lifts off at about 4.4 s
    (_slew(9000.0), {"sample_dt_s": 0.0, "force_threshold_n": (500.0,) * 4}),  # at once
    (_slew(2500.0, variant="rigid-drives"), {"sample_dt_s": 0.0, "stop_on_liftoff": False}),
    (_slew(2500.0, variant="III"), {"sample_dt_s": 0.1, "stop_on_liftoff": False}),
    (
        _slew(
            2000.0,
            radius_m=None,
            elevation_deg=50.0,
            boom_length_m=12.0,
            operations=(Hoisting(distance_m=0.6, load_on_ground=True, slack_m=0.05),),
        ),
        {"sample_dt_s": 0.02, "stop_on_liftoff": False},
    ),
    (
        _slew(2000.0, operations=(Slewing(angle_deg=60.0, drive_law="engine"),)),
        {"sample_dt_s": 0.0, "stop_on_liftoff": False},
    ),
    (
        _slew(1000.0, radius_m=None, elevation_deg=45.0, initial_sway_deg=(26.0, 0.0)),
        {"stop_on_liftoff": False},
    ),
    (_slew(4000.0, operations=(Luffing(angle_deg=-8.0, speed_rad_per_s=0.05),)), {}),
]


def _alone(sc: Scenario, settings: dict[str, object]) -> SimulationResult | IntegrationError:
    try:
        return simulate(sc, **settings)  # type: ignore[arg-type]
    except IntegrationError as exc:
        return exc


def _same(a: SimulationResult | IntegrationError, b: SimulationResult | IntegrationError) -> None:
    if isinstance(a, IntegrationError) or isinstance(b, IntegrationError):
        assert isinstance(a, IntegrationError) and isinstance(b, IntegrationError)
        assert (a.status, a.reason, a.t_s) == (b.status, b.reason, b.t_s)
        return
    for name in ("time_s", "q", "u", "support_forces_n", "kinetic_j", "rope_force_n"):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name
    for name in (
        "min_support_force_n",
        "min_support_force_time_s",
        "max_support_force_n",
        "monitoring_allowance_n",
    ):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name
    assert (a.ended, a.t_final_s, a.n_rhs, a.n_steps, a.n_rejected) == (
        b.ended,
        b.t_final_s,
        b.n_rhs,
        b.n_steps,
        b.n_rejected,
    )
    assert (a.hold is None) == (b.hold is None)
    if a.hold is not None and b.hold is not None:
        assert np.array_equal(a.hold.min_support_force_n, b.hold.min_support_force_n)


@pytest.fixture(scope="module")
def alone() -> list[SimulationResult | IntegrationError]:
    return [_alone(sc, settings) for sc, settings in JOBS]


def test_the_jobs_cover_what_the_batch_must_handle(alone) -> None:  # type: ignore[no-untyped-def]
    ok = [r for r in alone if isinstance(r, SimulationResult)]
    assert any(r.ended == "lift-off" and r.n_steps > 100 for r in ok)  # a lane freed mid-run
    assert any(r.ended == "end" and len(r.time_s) > 1 for r in ok)  # samples written
    assert any(np.max(r.load_contact_force_n, initial=0.0) > 0 for r in ok)  # ground contact
    assert sum(isinstance(r, IntegrationError) for r in alone) == 1
    assert len(JOBS) > 4  # more jobs than lanes: lanes are refilled


@pytest.mark.parametrize("order", ["as given", "reversed"])
def test_a_batch_gives_every_job_what_it_gives_alone(alone, order: str) -> None:  # type: ignore[no-untyped-def]
    index = list(range(len(JOBS)))
    if order == "reversed":
        index.reverse()
    runs = [prepare(JOBS[k][0], **JOBS[k][1]) for k in index]  # type: ignore[arg-type]
    for k, got in zip(index, simulate_many(runs), strict=True):
        _same(got, alone[k])


def test_a_batch_smaller_than_the_lanes_and_a_batch_of_one(alone) -> None:  # type: ignore[no-untyped-def]
    for picked in ([1], [0, 6]):
        runs = [prepare(JOBS[k][0], **JOBS[k][1]) for k in picked]  # type: ignore[arg-type]
        for k, got in zip(picked, simulate_many(runs), strict=True):
            _same(got, alone[k])
