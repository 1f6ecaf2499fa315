"""Maximum permitted load at one point of the uncertainty box: a bracketed, safe-side search.

The bracket [lower, upper] always holds a lower end that was simulated and kept every support
force at or above its reserve for the whole operation and run-out, and an upper end that was
simulated and lifted a support off (or failed to integrate: never counted safe). The answer is
the lower end, never an interpolated value. Steps use regula falsi with the Illinois
modification on the continuous margin min_i min_t (F_i(t) - reserve_i), falling back to
bisection when it stalls; the search stops when upper - lower <= max(10 kg, 0.5 %).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from model.configuration import GRAVITY_M_PER_S2
from model.errors import IntegrationError
from model.layout import INPUTS_SHA256, SUPPORT_NAMES
from model.operations import Hoisting
from model.simulation import SimulationResult, initial_static, simulate
from model.static_limits import (
    StaticSweep,
    hoisting_factor_en13001,
    static_limits_of,
)
from model.statics import solve_for_radius
from model.types import LiftQuery, MaxLoadAnswer, Scenario, StaticLimits
from model.version import CODE_VERSION

TOLERANCE_KG = 10.0
TOLERANCE_FRACTION = 0.005
MAX_SIMULATIONS = 40


@dataclass(frozen=True)
class Probe:
    load_kg: float
    permitted: bool
    margin_n: float | None  # min over supports and time of (F - reserve); None: failed
    reason: str
    result: SimulationResult | None


def _scenario(q: LiftQuery, load_kg: float) -> Scenario:
    return Scenario(
        config=q.config.with_(load_kg=load_kg),
        boom_length_m=q.boom_length_m,
        radius_m=q.radius_m,
        elevation_deg=None,
        rope_length_m=q.rope_length_m,
        slew_start_deg=q.slew_start_deg,
        operations=q.operations,
        variant=q.variant,
    )


def _thresholds(q: LiftQuery, static_forces: np.ndarray) -> tuple[float, float, float, float]:
    r = q.reserve
    th = np.maximum(r.force_n, r.fraction_of_static * static_forces)
    return (float(th[0]), float(th[1]), float(th[2]), float(th[3]))


def probe(q: LiftQuery, load_kg: float) -> Probe:
    """Simulate one load through the motion and a short run-out, then bound the unlimited hold.

    Never raises for a failed integration (the load is simply not permitted)."""
    sc = _scenario(q, load_kg)
    try:
        st = initial_static(sc)
        res = simulate(
            sc,
            sample_dt_s=0.0,
            stop_on_liftoff=False,
            static=st,
            force_threshold_n=_thresholds(q, st.support_forces_n),
        )
    except IntegrationError as exc:
        return Probe(load_kg, False, None, f"integration failed: {exc.reason}", None)
    if res.hold is None:  # cannot happen with a run-out after the motion; never counted safe
        return Probe(load_kg, False, None, "the hold after the motion was not bounded", None)
    reserve = np.array(_thresholds(q, res.static.support_forces_n))
    # Safe side: a force may dip between monitored states by up to the monitoring allowance;
    # after the run-out the hold bound covers every later time.
    during = res.min_support_force_n - res.monitoring_allowance_n - reserve
    after = res.hold.min_support_force_n - reserve
    worst = np.minimum(during, after)
    margin = float(np.min(worst))
    if margin >= 0:
        return Probe(load_kg, True, margin, "all supports kept down", res)
    i = int(np.argmin(worst))
    when = "during the motion" if during[i] <= after[i] else "while the load is held afterwards"
    return Probe(load_kg, False, margin, f"support S{i} ({SUPPORT_NAMES[i]}) lifts off {when}", res)


def _static_slope(sw: StaticSweep, limits: StaticLimits) -> float:
    """d(static force)/d(load) of the governing support at its worst slew angle, N/kg."""
    k = int(np.argmin(np.abs(sw.angles_deg - limits.lift_off_slew_deg)))
    return float(sw.slope_n_per_kg[k, limits.lift_off_support])


def _tolerance(q: LiftQuery, load: float) -> float:
    if q.tolerance_kg is not None:
        return q.tolerance_kg
    return max(TOLERANCE_KG, TOLERANCE_FRACTION * load)


def search_case(q: LiftQuery) -> MaxLoadAnswer:
    """The maximum permitted load (kg) at this query's point values, with its evidence."""
    started = time.perf_counter()
    solve_for_radius(q.config, q.radius_m, q.boom_length_m)  # geometry errors first, clearly
    limits, sw = static_limits_of(q)
    cap = limits.capacity_kg
    probes: list[Probe] = []

    def run(load: float) -> Probe:
        if len(probes) >= MAX_SIMULATIONS:
            raise IntegrationError(
                -2, "the search did not converge within its simulation budget", 0
            )
        pr = probe(q, min(cap, max(0.0, load)))
        probes.append(pr)
        return pr

    guess = min(cap, limits.lift_off_kg) if math.isfinite(limits.lift_off_kg) else cap
    lower: Probe | None = None
    upper: Probe | None = None
    # The margin falls with the load about as fast as the governing static support force does:
    # that slope turns the first safe margin into an estimate of the limit (fewer probes).
    slope = _static_slope(sw, limits)
    first = run(0.9 * guess)
    if first.permitted:
        lower = first
        while upper is None:
            if lower.load_kg >= cap:
                return _answer(q, limits, sw, lower, None, probes, "capacity", started)
            tol = _tolerance(q, lower.load_kg)
            if slope < 0 and lower.margin_n is not None:
                estimate = lower.load_kg + lower.margin_n / -slope
                x = max(estimate - 0.4 * tol, lower.load_kg + 0.6 * tol)
            else:
                x = lower.load_kg * 1.25 + 50.0
            pr = run(min(cap, x))
            if pr.permitted:
                lower = pr
            else:
                upper = pr
    else:
        upper = first
        lo_try = 0.7 * first.load_kg
        while lower is None:
            pr = run(lo_try)
            if pr.permitted:
                lower = pr
            else:
                upper = pr
                if pr.load_kg <= 0.0 and pr.margin_n is None:
                    # an integration failure is never evidence of instability: an error
                    raise IntegrationError(-4, f"at zero load, {pr.reason}", 0.0)
                if pr.load_kg <= 0.0:
                    return _answer(q, limits, sw, None, upper, probes, "unstable", started)
                lo_try = 0.0 if pr.load_kg < 50.0 else 0.6 * pr.load_kg
    iterations = 0
    side = 0  # Illinois: which end was kept twice in a row
    m_lo = lower.margin_n or 0.0
    m_hi = upper.margin_n
    while upper.load_kg - lower.load_kg > _tolerance(q, lower.load_kg):
        iterations += 1
        width = upper.load_kg - lower.load_kg
        tol = _tolerance(q, lower.load_kg)
        if m_hi is not None and m_lo > m_hi and width > 3 * tol:
            x = lower.load_kg + width * m_lo / (m_lo - m_hi)
            # finish in two probes when the estimate is good: aim just inside the safe side
            x = min(max(x - 0.4 * tol, lower.load_kg + 0.05 * width), upper.load_kg - 0.05 * width)
        else:
            x = 0.5 * (lower.load_kg + upper.load_kg)
        pr = run(x)
        if pr.permitted:
            lower, m_lo = pr, pr.margin_n or 0.0
            if side == -1 and m_hi is not None:
                m_hi *= 0.5
            side = -1
            if upper.load_kg - lower.load_kg > _tolerance(q, lower.load_kg):
                nxt = run(
                    min(upper.load_kg - 1e-6, lower.load_kg + 0.8 * _tolerance(q, lower.load_kg))
                )
                if nxt.permitted:
                    lower, m_lo = nxt, nxt.margin_n or 0.0
                else:
                    upper, m_hi = nxt, nxt.margin_n
        else:
            upper, m_hi = pr, pr.margin_n
            if side == 1:
                m_lo *= 0.5
            side = 1
    return _answer(q, limits, sw, lower, upper, probes, "lift-off", started, iterations)


def _answer(
    q: LiftQuery,
    limits: StaticLimits,
    sw: StaticSweep,
    lower: Probe | None,
    upper: Probe | None,
    probes: list[Probe],
    limit: str,
    started: float,
    iterations: int = 0,
) -> MaxLoadAnswer:
    cfg = q.config
    versions = {
        "crane_id": cfg.crane.crane_id,
        "parameter_set_version": cfg.crane.version,
        "model_variant": q.variant,
        "model_inputs_sha256": INPUTS_SHA256,
        "code_version": CODE_VERSION,
    }
    trail = [(p.load_kg, p.permitted, p.reason) for p in probes]
    warnings: list[str] = []
    if lower is None or lower.result is None:
        assert upper is not None
        return MaxLoadAnswer(
            max_load_kg=0.0,
            limit="unstable",
            message="a support lifts off even with no load: the crane is unstable at this "
            "configuration and operation; do not lift",
            bracket_kg=(0.0, 0.0),
            iterations=iterations,
            simulations=len(probes),
            governing_support=None,
            governing_support_name=None,
            min_support_force_n=[],
            min_support_force_time_s=[],
            min_support_force_slew_deg=[],
            hold_min_support_force_n=[],
            peak_support_force_n=[],
            static_support_force_n=[],
            reserve_n=[],
            dynamic_factor_support=None,
            dynamic_factor_boom=None,
            hoisting_factor_simulated=None,
            hoisting_factor_en13001_hc2=hoisting_factor_en13001(cfg, q.operations),
            static_limits=limits,
            pad_pressure_kpa=[],
            ground_allowable_kpa=q.ground_allowable_kpa,
            warnings=[upper.reason],
            upper_end_reason=upper.reason,
            elapsed_s=time.perf_counter() - started,
            versions=versions,
            probes=trail,
        )
    res = lower.result
    static_f = res.static.support_forces_n
    reserve = np.array(_thresholds(q, static_f))
    gov = int(np.argmin(res.min_support_force_n - reserve))
    peak = res.max_support_force_n
    pads = cfg.pad_areas_m2()
    pressure = [float(f / a / 1e3) for f, a in zip(peak, pads, strict=True)]
    if q.ground_allowable_kpa is not None:
        for i, pk in enumerate(pressure):
            if pk > q.ground_allowable_kpa:
                warnings.append(
                    f"pad pressure under S{i} ({SUPPORT_NAMES[i]}) {pk:.0f} kPa exceeds the "
                    f"allowable {q.ground_allowable_kpa:.0f} kPa: use larger mats"
                )
    # Boom: peak vertical tip deflection over the static one with the load hanging.
    loaded = solve_for_radius(
        cfg.with_(load_kg=lower.load_kg),
        q.radius_m,
        q.boom_length_m,
        math.radians(q.slew_start_deg),
        q.rope_length_m,
    )
    static_tip = abs(loaded.q[8] * loaded.q[15])
    df_boom = res.max_abs_tip_deflection_vertical_m / static_tip if static_tip > 0 else None
    rope_static = cfg.with_(load_kg=lower.load_kg).suspended_mass_kg * GRAVITY_M_PER_S2
    hoist_sim = None
    if any(isinstance(op, Hoisting) for op in q.operations):
        hoist_sim = res.max_rope_force_n / rope_static
    # Dynamic factor: the largest dynamic support force over the largest static support force
    # along the operation's path (quasi-static envelope, load hanging).
    df_support = float(np.max(peak) / np.max(sw.forces_n(lower.load_kg)))
    if limit == "capacity":
        message = (
            f"no lift-off up to the crane's capacity: {limits.capacity_kg:.0f} kg "
            "(rated capacity / winch line pull x falls) governs"
        )
    else:
        message = (
            f"support S{gov} ({SUPPORT_NAMES[gov]}) governs: it lifts off at "
            f"{upper.load_kg if upper else float('nan'):.0f} kg"
        )
    return MaxLoadAnswer(
        max_load_kg=lower.load_kg,
        limit=limit,
        message=message,
        bracket_kg=(lower.load_kg, upper.load_kg if upper else None),
        iterations=iterations,
        simulations=len(probes),
        governing_support=gov,
        governing_support_name=SUPPORT_NAMES[gov],
        min_support_force_n=res.min_support_force_n.tolist(),
        min_support_force_time_s=res.min_support_force_time_s.tolist(),
        min_support_force_slew_deg=np.degrees(res.min_support_force_slew_rad).tolist(),
        hold_min_support_force_n=res.hold.min_support_force_n.tolist() if res.hold else [],
        peak_support_force_n=peak.tolist(),
        static_support_force_n=static_f.tolist(),
        reserve_n=reserve.tolist(),
        dynamic_factor_support=df_support,
        dynamic_factor_boom=df_boom,
        hoisting_factor_simulated=hoist_sim,
        hoisting_factor_en13001_hc2=hoisting_factor_en13001(cfg, q.operations),
        static_limits=limits,
        pad_pressure_kpa=pressure,
        ground_allowable_kpa=q.ground_allowable_kpa,
        warnings=warnings,
        upper_end_reason=upper.reason if upper else None,
        elapsed_s=time.perf_counter() - started,
        versions=versions,
        probes=trail,
    )


__all__ = ["Probe", "probe", "search_case"]
