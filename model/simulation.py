"""One simulation = one call into compiled code: statics, drives, integration, monitoring."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TypedDict, Unpack

import numpy as np

from model.configuration import GRAVITY_M_PER_S2
from model.drives import build_drives
from model.errors import InputRangeError, IntegrationError
from model.evaluate import points
from model.hold import HoldBound, hold_bound
from model.initial_state import initial_static as initial_static  # re-exported
from model.layout import (
    LENGTH,
    NY,
    ROPE,
    SAMPLE_STRIDE,
    SWAY_ACROSS,
    SWAY_IN_PLANE,
    N,
    Sample,
)
from model.native_job import NativeJob, native_job, run_jobs
from model.operations import Profile, profiles
from model.statics import StaticState
from model.types import Scenario
from model.validated_range import (
    DURATION_RANGE_S,
    check_operation_range,
    coordinate_bounds,
)
from model.variants import MODE_PRESCRIBED


@dataclass(frozen=True)
class SimulationResult:
    """Labelled output. Arrays have one row per sample; coordinates keyed xi_0..xi_17."""

    scenario: Scenario
    static: StaticState
    time_s: np.ndarray
    q: np.ndarray  # (n, 18)
    u: np.ndarray  # (n, 18)
    support_forces_n: np.ndarray  # (n, 4): c_t,i xi_i
    kinetic_j: np.ndarray
    potential_gravity_j: np.ndarray  # relative to the static state
    potential_elastic_j: np.ndarray  # relative to the static state
    dissipated_j: np.ndarray
    drive_work_j: np.ndarray
    contact_work_j: np.ndarray
    rope_force_n: np.ndarray
    load_contact_force_n: np.ndarray
    ended: str  # "end", "lift-off"
    t_final_s: float
    lifted_off: bool
    liftoff_support: int | None
    liftoff_time_s: float | None
    min_support_force_n: np.ndarray  # (4) over every accepted step and step midpoint
    min_support_force_time_s: np.ndarray
    min_support_force_slew_rad: np.ndarray
    max_support_force_n: np.ndarray
    max_support_force_time_s: np.ndarray
    max_abs_tip_deflection_vertical_m: float
    max_abs_tip_deflection_horizontal_m: float
    max_abs_bearing_tilt_rad: float
    max_rope_force_n: float  # over every accepted step and midpoint
    # Bound on how far a support force can dip below its monitored values between two
    # monitored states: max|F''| gap^2 / 8 (quadratic interpolation), N, per support.
    monitoring_allowance_n: np.ndarray
    n_rhs: int
    n_steps: int
    n_rejected: int
    duration_s: float  # the simulated time asked for (t_final_s: where it ended), s
    # Lower bound on each support force for every t >= t_final_s if the crane then holds still
    # (None when the motion had not ended by t_final_s, or with stop_on_liftoff at a lift-off).
    hold: HoldBound | None = None

    @property
    def energy_balance_j(self) -> np.ndarray:
        """E_k + E_p + dissipated - drive work - contact work: constant when consistent."""
        return np.asarray(
            self.kinetic_j
            + self.potential_gravity_j
            + self.potential_elastic_j
            + self.dissipated_j
            - self.drive_work_j
            - self.contact_work_j
        )


# Simulated after the motion ends before the hold bound takes over (model/hold.py): the drive
# and chassis transients decay (at the damping of the parameter set in use); the bound covers
# every later time whatever the run-out. The search and /v1/simulate use the same run-out, so
# the answer re-simulated shows the bound the search saw.
MAX_DURATION_S = DURATION_RANGE_S[1]
RUN_OUT_MIN_S = 5.0
RUN_OUT_SWAY_PERIODS = 1.0


def default_duration_s(scenario: Scenario, profs: list[Profile], rope_m: float) -> float:
    """Motion plus a run-out of one load-sway period (at least 5 s) after it stops."""
    motion = max((p.start_s + p.duration_s for p in profs), default=0.0)
    sway_period = 2 * math.pi * math.sqrt(rope_m / GRAVITY_M_PER_S2)
    return motion + max(RUN_OUT_MIN_S, RUN_OUT_SWAY_PERIODS * sway_period)


@dataclass
class PreparedRun:
    """A simulation ready to run once (model/native_job.py; running writes its drives' engine
    releases into the job) and what its result is built from."""

    scenario: Scenario
    static: StaticState
    job: NativeJob
    motion_end_s: float
    force_threshold_n: tuple[float, float, float, float]


def prepare(
    scenario: Scenario,
    duration_s: float | None = None,
    sample_dt_s: float = 0.02,
    stop_on_liftoff: bool = True,
    force_threshold_n: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0),
    rtol: float = 1e-6,
    h_max_s: float = 0.02,
    static: StaticState | None = None,
    max_samples: int | None = None,
) -> PreparedRun:
    """Statics, drives and integrator settings of one simulation; input errors raise here.

    max_samples: refuse a sample interval that would give more samples (None: no budget; the
    service's answers have one, model.bounds.MAX_SAMPLES)."""
    st = static or initial_static(scenario)
    load_height_m = float(points(st.q, st.p)["load"][2])
    check_operation_range(
        scenario, st.elevation_rad, float(st.q[LENGTH]), float(st.q[ROPE]), load_height_m
    )
    cfg, c = scenario.config, scenario.config.crane
    p = cfg.parameter_vector(suspended=True, boom_length_m=scenario.boom_length_m)
    drives, contact = build_drives(scenario, st, p)
    profs = profiles(scenario.operations, c)
    t_end = (
        duration_s if duration_s is not None else default_duration_s(scenario, profs, st.q[ROPE])
    )
    shortest, longest = DURATION_RANGE_S
    if not shortest <= t_end <= longest:
        if duration_s is not None:
            allowed = f"{shortest:g} to {longest:g} s"
            raise InputRangeError("duration_s", t_end, allowed, "simulated time out of range")
        raise InputRangeError(  # the operation itself is too long (max-load has no duration)
            "operation",
            round(t_end, 1),
            f"a motion and its run-out of at most {MAX_DURATION_S:g} s",
            "the operation takes too long to simulate: raise its speeds or shorten it",
        )
    samples = math.floor(t_end / sample_dt_s + 1e-9) + 1 if sample_dt_s > 0 else 0
    if max_samples is not None and samples > max_samples:  # named as /v1/simulate names it
        raise InputRangeError(
            "sample_interval_s",
            sample_dt_s,
            f">= {t_end / (max_samples - 1):.6g} s for a duration of {t_end:.6g} s",
            f"{samples} samples requested; at most {max_samples} are returned",
        )
    y0 = np.zeros(NY)
    y0[:N] = st.q
    for j in range(N):
        if drives[j].mode == MODE_PRESCRIBED:  # type: ignore[index]
            y0[j] = st.q[j]
    y0[SWAY_IN_PLANE] += math.radians(scenario.initial_sway_deg[0])
    y0[SWAY_ACROSS] += math.radians(scenario.initial_sway_deg[1])
    for j, offset in scenario.initial_offset:
        y0[j] += offset
    bounds = coordinate_bounds(cfg, scenario.boom_length_m)
    job = native_job(
        p,
        y0,
        drives,
        contact,
        t_end,
        rtol,
        h_max_s,
        sample_dt_s,
        stop_on_liftoff,
        force_threshold_n,
        bounds,
    )
    motion_end = max((pr.start_s + pr.duration_s for pr in profs), default=0.0)
    return PreparedRun(scenario, st, job, motion_end, force_threshold_n)


class RunSettings(TypedDict, total=False):
    """The settings of prepare() (and so of simulate()), by name; defaults there."""

    duration_s: float | None
    sample_dt_s: float
    stop_on_liftoff: bool
    force_threshold_n: tuple[float, float, float, float]
    rtol: float
    h_max_s: float
    static: StaticState | None
    max_samples: int | None


def simulate(scenario: Scenario, **settings: Unpack[RunSettings]) -> SimulationResult:
    """Simulate the scenario from static equilibrium (settings: prepare()). Failure raises
    IntegrationError."""
    run = prepare(scenario, **settings)
    run_jobs([run.job])
    return result_of(run)


def simulate_many(runs: Sequence[PreparedRun]) -> list[SimulationResult | IntegrationError]:
    """Run prepared simulations in one batch of the compiled integrator (CRANE_LANES side by
    side); each result, or the IntegrationError of a failed run, equals that of `simulate`
    on the same inputs bit for bit."""
    run_jobs([r.job for r in runs])
    out: list[SimulationResult | IntegrationError] = []
    for r in runs:
        try:
            out.append(result_of(r))
        except IntegrationError as exc:
            out.append(exc)
    return out


def result_of(run: PreparedRun) -> SimulationResult:
    """The labelled result of a run that has been run; a failed one raises IntegrationError."""
    job, res, st = run.job, run.job.res, run.static
    failure = job.failure()
    if failure is not None:
        raise IntegrationError(int(res.status), failure, float(res.t_final))
    p, drives, contact = job.p, job.drives, job.contact
    cfg = run.scenario.config
    force_threshold_n = run.force_threshold_n
    hold = None
    if res.status == 0 and res.t_final >= run.motion_end_s:
        hold = hold_bound(
            float(res.t_final),
            np.array(list(res.y_final)),
            p,
            drives,
            contact,
            cfg.ground_stiffness_n_per_m(),
            job.bounds,
        )
    rows = job.sample_rows()
    first = rows[0] if len(rows) else np.zeros(SAMPLE_STRIDE)
    lifted = res.status == 1 or bool(
        np.any(np.array(list(res.min_force)) < np.array(force_threshold_n))
    )
    support: int | None = None
    t_lift: float | None = None
    if lifted:
        mins = np.array(list(res.min_force)) - np.array(force_threshold_n)
        support = int(res.detail) if res.status == 1 else int(np.argmin(mins))
        t_lift = float(res.t_final) if res.status == 1 else float(res.t_min_force[support])
    return SimulationResult(
        scenario=run.scenario,
        static=st,
        time_s=rows[:, Sample.TIME].copy(),
        q=rows[:, Sample.Q].copy(),
        u=rows[:, Sample.U].copy(),
        support_forces_n=rows[:, Sample.SUPPORT_FORCES].copy(),
        kinetic_j=rows[:, Sample.KINETIC].copy(),
        potential_gravity_j=rows[:, Sample.POTENTIAL_GRAVITY] - first[Sample.POTENTIAL_GRAVITY],
        potential_elastic_j=rows[:, Sample.POTENTIAL_ELASTIC] - first[Sample.POTENTIAL_ELASTIC],
        dissipated_j=rows[:, Sample.DISSIPATED].copy(),
        drive_work_j=rows[:, Sample.DRIVE_WORK].copy(),
        contact_work_j=rows[:, Sample.CONTACT_WORK].copy(),
        rope_force_n=rows[:, Sample.ROPE_FORCE].copy(),
        load_contact_force_n=rows[:, Sample.CONTACT_FORCE].copy(),
        ended="lift-off" if res.status == 1 else "end",
        t_final_s=float(res.t_final),
        lifted_off=lifted,
        liftoff_support=support,
        liftoff_time_s=t_lift,
        min_support_force_n=np.array(list(res.min_force)),
        min_support_force_time_s=np.array(list(res.t_min_force)),
        min_support_force_slew_rad=np.array(list(res.slew_at_min_force)),
        max_support_force_n=np.array(list(res.max_force)),
        max_support_force_time_s=np.array(list(res.t_max_force)),
        max_abs_tip_deflection_vertical_m=float(res.max_abs_boom_deflection_v),
        max_abs_tip_deflection_horizontal_m=float(res.max_abs_boom_deflection_h),
        max_abs_bearing_tilt_rad=float(res.max_abs_bearing),
        max_rope_force_n=float(res.max_rope_force),
        monitoring_allowance_n=np.array(list(res.max_abs_force_rate2))
        * float(res.max_monitor_gap_s) ** 2
        / 8.0,
        n_rhs=int(res.n_rhs),
        n_steps=int(res.n_steps),
        n_rejected=int(res.n_rejected),
        duration_s=float(job.cfg.t_end),
        hold=hold,
    )
