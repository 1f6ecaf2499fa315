"""The answer of one search and its evidence, from the bracket's ends."""

from __future__ import annotations

import math
import time

import numpy as np

from model.configuration import GRAVITY_M_PER_S2
from model.en13001 import hoisting_factor_en13001
from model.layout import BOOM_VERTICAL, LENGTH, SUPPORT_NAMES
from model.operations import Hoisting
from model.probe import Probe, allowable_kpa, bearing_applies, peak_support_force_n, reserve_n
from model.static_limits import StaticSweep
from model.statics import solve_for_radius
from model.types import LiftQuery, MaxLoadAnswer, StaticLimits
from model.version import versions


def _message(
    limit: str,
    gov: int,
    limits: StaticLimits,
    upper: Probe | None,
    allowable: np.ndarray,
    cap_kg: float,
) -> str:
    """What governs, in words a site supervisor understands."""
    above = f"{upper.load_kg:.0f} kg" if upper is not None else "the next load"
    pad = f"S{gov} ({SUPPORT_NAMES[gov]})"
    if limit == "capacity":
        return (
            f"the crane's capacity governs: {cap_kg:.0f} kg (rated capacity, winch "
            "line pull x falls); no support lifts off and the ground bears it"
        )
    if limit == "structure":
        return (
            f"the crane's strength governs: {cap_kg:.0f} kg at this radius and boom length "
            "(the strength table: a published 22 t chart scaled to 16 t); no support lifts off "
            "and the ground bears it"
        )
    if limit == "reach":
        return (
            f"the boom's reach governs: with more than {cap_kg:.0f} kg it deflects so far that "
            "even at its highest elevation it does not reach this radius; no support lifts off "
            "and the ground bears it"
        )
    if limit == "hoisting-factor":
        return (
            f"lifting off the ground: at most the static lift-off load {limits.lift_off_kg:.0f} kg "
            f"/ phi_2 (EN 13001-2) = {cap_kg:.0f} kg; no support lifts off"
        )
    if limit == "ground-bearing":
        return (
            f"the ground under {pad} governs: at {above} the pad pressure would exceed the "
            f"allowable {allowable[gov]:.0f} kPa (the pad punches in before any support lifts)"
        )
    if limit == "validated-range":
        return f"above this load the simulation leaves the model's validated range (at {above})"
    return f"outrigger {pad} governs: it lifts off at {above}"


def answer_from(
    q: LiftQuery,
    limits: StaticLimits,
    sw: StaticSweep,
    lower: Probe | None,
    upper: Probe | None,
    probes: list[Probe],
    limit: str,
    started: float,
    cap_kg: float = math.inf,
    iterations: int = 0,
) -> MaxLoadAnswer:
    """The answer and its evidence from the search's last bracket (lower may be None)."""
    cfg = q.config
    stamp = versions(cfg.crane.crane_id, cfg.crane.version, q.variant)
    trail = [(p.load_kg, p.permitted, p.reason) for p in probes]
    warnings: list[str] = []
    if lower is None or lower.result is None:
        assert upper is not None
        message = (
            "the ground cannot bear the crane's own weight on these pads: the pad pressure "
            "exceeds the allowable even with no load; do not lift without mats (see "
            "mat_area_needed_m2)"
            if limit == "ground-bearing"
            else "a support lifts off, or falls below its reserve, even with no load: the crane "
            "is unstable at this configuration and operation; do not lift"
        )
        return MaxLoadAnswer(
            max_load_kg=0.0,
            limit=limit,
            message=message,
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
            dynamic_factor_support_paper=None,
            dynamic_factor_boom=None,
            hoisting_factor_simulated=None,
            hoisting_factor_en13001_hc2=hoisting_factor_en13001(cfg, q.operations),
            hoisting_class=q.hoisting_class,
            hoisting_factor_en13001=hoisting_factor_en13001(cfg, q.operations, q.hoisting_class),
            static_limits=limits,
            pad_pressure_kpa=[],
            allowable_pressure_kpa=allowable_kpa(q).tolist() if bearing_applies(q) else [],
            ground_allowable_kpa=q.ground_allowable_kpa,
            warnings=[upper.reason],
            upper_end_reason=upper.reason,
            elapsed_s=time.perf_counter() - started,
            versions=stamp,
            probes=trail,
        )
    res = lower.result
    static_f = res.static.support_forces_n
    reserve = np.array(reserve_n(q, static_f))
    lift = np.minimum(res.min_support_force_n, res.hold.min_support_force_n if res.hold else np.inf)
    peak = peak_support_force_n(res)
    pads = np.array(cfg.pad_areas_m2())
    pressure = (peak / pads / 1e3).tolist()
    allowable = allowable_kpa(q)
    bearing_use = peak / (allowable * 1e3 * pads)
    gov = (
        int(np.argmax(bearing_use)) if limit == "ground-bearing" else int(np.argmin(lift - reserve))
    )
    if not bearing_applies(q) and q.ground_allowable_kpa is not None:
        for i, pk in enumerate(pressure):
            if pk > allowable[i]:
                warnings.append(
                    f"pad pressure under S{i} ({SUPPORT_NAMES[i]}) {pk:.0f} kPa exceeds the "
                    f"allowable {allowable[i]:.0f} kPa: use larger mats"
                )
    # Boom: peak vertical tip deflection over the static one with the load hanging.
    loaded = solve_for_radius(
        cfg.with_(load_kg=lower.load_kg),
        q.radius_m,
        q.boom_length_m,
        math.radians(q.slew_start_deg),
        q.rope_length_m,
    )
    static_tip = abs(loaded.q[BOOM_VERTICAL] * loaded.q[LENGTH])
    df_boom = res.max_abs_tip_deflection_vertical_m / static_tip if static_tip > 0 else None
    rope_static = cfg.with_(load_kg=lower.load_kg).suspended_mass_kg * GRAVITY_M_PER_S2
    hoist_sim = None
    if any(isinstance(op, Hoisting) for op in q.operations):
        hoist_sim = res.max_rope_force_n / rope_static
    # Dynamic factor: the largest dynamic support force over the largest static support force
    # along the operation's path (quasi-static envelope, load hanging).
    df_support = float(np.max(res.max_support_force_n) / np.max(sw.forces_n(lower.load_kg)))
    message = _message(limit, gov, limits, upper, allowable, cap_kg)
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
        allowable_pressure_kpa=allowable.tolist() if bearing_applies(q) else [],
        mat_area_needed_m2=(peak / (allowable * 1e3)).tolist(),
        static_support_force_n=static_f.tolist(),
        reserve_n=reserve.tolist(),
        dynamic_factor_support=df_support,
        dynamic_factor_support_paper=float(
            np.max(res.max_support_force_n / np.maximum(static_f, 1.0))
        ),
        dynamic_factor_boom=df_boom,
        hoisting_factor_simulated=hoist_sim,
        hoisting_factor_en13001_hc2=hoisting_factor_en13001(cfg, q.operations),
        hoisting_class=q.hoisting_class,
        hoisting_factor_en13001=hoisting_factor_en13001(cfg, q.operations, q.hoisting_class),
        static_limits=limits,
        pad_pressure_kpa=pressure,
        ground_allowable_kpa=q.ground_allowable_kpa,
        warnings=warnings,
        upper_end_reason=upper.reason if upper else None,
        elapsed_s=time.perf_counter() - started,
        versions=stamp,
        probes=trail,
    )
