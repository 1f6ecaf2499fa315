"""One simulation = one call into compiled code: statics, drives, integration, monitoring."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from model.configuration import GRAVITY_M_PER_S2
from model.drives import build_drives
from model.errors import InputRangeError, IntegrationError
from model.evaluate import points
from model.hold import SWAY_HINT, HoldBound, hold_bound
from model.layout import (
    COORDINATES,
    LENGTH,
    NY,
    ROPE,
    SAMPLE_STRIDE,
    SWAY_ACROSS,
    SWAY_IN_PLANE,
    N,
    Sample,
)
from model.native.loader import FFI, LIB
from model.operations import Profile, load_on_ground, profiles
from model.statics import (
    StaticState,
    check_boom_length,
    default_rope_length_m,
    solve_for_radius,
    solve_static,
)
from model.types import Scenario
from model.validated_range import (
    DURATION_RANGE_S,
    check_configuration,
    check_operation_range,
    coordinate_bounds,
)
from model.variants import MODE_PRESCRIBED

_STATUS = {
    -1: "the step size fell below its minimum (stiff or singular dynamics)",
    -2: "too many integration steps",
    -3: "the state became non-finite (diverged)",
    -4: "a coordinate left the model's validated range",
    -5: "the mass matrix is not positive definite (singular configuration)",
    -6: "invalid integrator settings",
    -7: "an engine drive had not reached its target by its time limit",
}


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


def initial_static(scenario: Scenario) -> StaticState:
    cfg = scenario.config
    check_configuration(cfg)
    ops = scenario.operations
    on_ground = load_on_ground(ops) is not None
    slew = math.radians(scenario.slew_start_deg)
    if scenario.radius_m is not None:
        return solve_for_radius(
            cfg, scenario.radius_m, scenario.boom_length_m, slew, scenario.rope_length_m, on_ground
        )
    if scenario.elevation_deg is None:
        raise InputRangeError("radius_m", None, "a radius or an elevation", "give one of them")
    check_boom_length(cfg, scenario.boom_length_m)
    e = math.radians(scenario.elevation_deg)
    rope = scenario.rope_length_m or default_rope_length_m(cfg, scenario.boom_length_m, e)
    return solve_static(cfg, scenario.boom_length_m, e, rope, slew, on_ground)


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


def _tolerances(rtol: float) -> np.ndarray:
    atol = np.empty(NY)
    atol[:N] = 1e-3 * rtol  # m or rad: deflections are ~1e-3..1e-2
    atol[N : 2 * N] = 1e-2 * rtol
    atol[2 * N :] = 1.0 * rtol * 1e3  # J
    return atol


def simulate(
    scenario: Scenario,
    duration_s: float | None = None,
    sample_dt_s: float = 0.02,
    stop_on_liftoff: bool = True,
    force_threshold_n: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0),
    rtol: float = 1e-6,
    h_max_s: float = 0.02,
    static: StaticState | None = None,
) -> SimulationResult:
    """Simulate the scenario from static equilibrium. Failure raises IntegrationError."""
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
    y0 = np.zeros(NY)
    y0[:N] = st.q
    for j in range(N):
        if drives[j].mode == MODE_PRESCRIBED:  # type: ignore[index]
            y0[j] = st.q[j]
    y0[SWAY_IN_PLANE] += math.radians(scenario.initial_sway_deg[0])
    y0[SWAY_ACROSS] += math.radians(scenario.initial_sway_deg[1])
    for j, offset in scenario.initial_offset:
        y0[j] += offset
    cfg_c = FFI.new("SimConfig *")
    cfg_c.t_end = t_end
    cfg_c.rtol = rtol
    for i, a in enumerate(_tolerances(rtol)):
        cfg_c.atol[i] = a
    cfg_c.h_init = 1e-3
    cfg_c.h_max = h_max_s
    cfg_c.h_min = 1e-10
    cfg_c.max_steps = 2_000_000
    n_max = int(t_end / sample_dt_s) + 2 if sample_dt_s > 0 else 0
    cfg_c.sample_dt = sample_dt_s
    cfg_c.max_samples = n_max
    cfg_c.stop_on_liftoff = int(stop_on_liftoff)
    for i in range(4):
        cfg_c.force_threshold[i] = force_threshold_n[i]
    lo, hi = coordinate_bounds(cfg, scenario.boom_length_m)
    for j in range(N):
        cfg_c.q_min[j], cfg_c.q_max[j] = lo[j], hi[j]
    samples = np.zeros(max(n_max, 1) * SAMPLE_STRIDE)
    res = FFI.new("SimResult *")
    y0c = np.ascontiguousarray(y0)
    LIB.crane_simulate(
        FFI.cast("double *", FFI.from_buffer(p)),
        FFI.cast("double *", FFI.from_buffer(y0c)),
        drives,
        contact,
        cfg_c,
        res,
        FFI.cast("double *", FFI.from_buffer(samples)),
    )
    if res.status < 0:
        reason = _STATUS.get(res.status, f"status {res.status}")
        if res.status == -4:
            j = res.detail
            reason += (
                f": xi_{j} ({COORDINATES[j][2]}) = {res.y_final[j]:.6g} {COORDINATES[j][1]}"
                f" outside [{lo[j]:.6g}, {hi[j]:.6g}]"
            )
            if j in (SWAY_IN_PLANE, SWAY_ACROSS):
                reason += f"; {SWAY_HINT}"
        raise IntegrationError(int(res.status), reason, float(res.t_final))
    motion_end = max((pr.start_s + pr.duration_s for pr in profs), default=0.0)
    hold = None
    if res.status == 0 and res.t_final >= motion_end:
        hold = hold_bound(
            float(res.t_final),
            np.array(list(res.y_final)),
            p,
            drives,
            contact,
            cfg.ground_stiffness_n_per_m(),
            (lo, hi),
        )
    rows = samples[: res.n_samples * SAMPLE_STRIDE].reshape(res.n_samples, SAMPLE_STRIDE)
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
        scenario=scenario,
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
        hold=hold,
    )
