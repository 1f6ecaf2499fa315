"""One probe of the search: simulate one load and judge it against every limit.

A load is permitted only if, through the motion and (by the hold bound, model/hold.py) for any
hold after it: every support force stays at or above its reserve (lift-off), and every peak pad
pressure stays at or below the allowable bearing pressure (ground bearing), and the boom reaches
the radius with the load (its reach, model.statics.reach_kg). A failed integration is never
permitted. The margin (N) is the smaller of the two limits' margins, so the bracket can
aim with it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from model.configuration import GRAVITY_M_PER_S2
from model.errors import IntegrationError
from model.ground import allowable_from_compressibility_kpa
from model.layout import SUPPORT_NAMES
from model.reach import query_reach_kg
from model.simulation import (
    PreparedRun,
    SimulationResult,
    initial_static,
    prepare,
    simulate_many,
)
from model.types import LiftQuery, Scenario


@dataclass(frozen=True)
class Probe:
    load_kg: float
    permitted: bool
    margin_n: float | None  # min over limits, supports and time; None: failed
    reason: str
    result: SimulationResult | None
    # what stopped it: "lift-off", "ground-bearing", "integration", "reach"
    limit: str | None = None
    failed_at_s: float | None = None  # simulated time at which an integration failed, s
    # where the margin was least, of a simulation judged in full: (the limit, "lift-off" or
    # "ground-bearing"; the support, 0..3; for lift-off "motion" or "hold", else "peak")
    least_at: tuple[str, int, str] | None = None


def scenario_at(q: LiftQuery, load_kg: float) -> Scenario:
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


def reserve_n(q: LiftQuery, static_forces: np.ndarray) -> tuple[float, float, float, float]:
    """Support force kept per support: max(force_n, fraction x static force), N."""
    r = q.reserve
    th = np.maximum(r.force_n, r.fraction_of_static * static_forces)
    return (float(th[0]), float(th[1]), float(th[2]), float(th[3]))


def bearing_applies(q: LiftQuery) -> bool:
    """Ground bearing limits the answer on outrigger pads (and mats); on tyres only with an
    allowable given: a tyre's contact pressure is its inflation pressure (about 0.8-1 MPa) at
    any load, which a road-grade surface is built for, and the ground classes and the value
    derived from c_p are for pads (docs/model.md 8.3)."""
    return q.bearing_limit and (
        q.config.support == "outriggers" or q.ground_allowable_kpa is not None
    )


def bearing_capacity_n(q: LiftQuery) -> np.ndarray:
    """The force each pad's ground may bear, N: the allowable pressure times the pad's area."""
    return np.asarray(allowable_kpa(q) * 1e3 * np.array(q.config.pad_areas_m2()))


def allowable_kpa(q: LiftQuery) -> np.ndarray:
    """Allowable bearing pressure under each support, kPa: given, or derived from its c_p."""
    if q.ground_allowable_kpa is not None:
        return np.full(4, q.ground_allowable_kpa)
    return np.array(
        [allowable_from_compressibility_kpa(cp) for cp in q.config.compressibility_mn_per_m3]
    )


# The integration's own error in a support force, as a fraction of the largest static support
# force: at rtol 1e-6 the minima differ from an rtol 1e-10 run by at most 0.9 N (2e-5 of the
# static force 50 kN; fast slew, docs/model.md 8), so 2e-4 covers it ten times over.
INTEGRATION_ALLOWANCE_FRACTION = 2e-4


def integration_allowance_n(res: SimulationResult) -> float:
    """How far the simulated support forces may be from the exact solution's, N (safe side)."""
    return INTEGRATION_ALLOWANCE_FRACTION * float(np.max(np.abs(res.static.support_forces_n)))


def peak_support_force_n(res: SimulationResult) -> np.ndarray:
    """Largest support force through the motion and any hold after it (safe side), N."""
    peak = res.max_support_force_n + res.monitoring_allowance_n
    if res.hold is not None:
        peak = np.maximum(peak, res.hold.max_support_force_n)
    return np.asarray(peak + integration_allowance_n(res))


def probe(q: LiftQuery, load_kg: float, stop_at_liftoff: bool = False) -> Probe:
    """Simulate one load through the motion and a run-out, then bound the unlimited hold.

    stop_at_liftoff: end the simulation when a support force first falls below its reserve
    (a probe whose margin nobody needs, only whether it holds); its margin is then the smallest
    force reached before the stop, an upper bound of the full run's."""
    return probe_many([(q, load_kg)], stop_at_liftoff)[0]


def probe_many(
    items: Sequence[tuple[LiftQuery, float]], stop_at_liftoff: bool | Sequence[bool] = False
) -> list[Probe]:
    """probe(q, load_kg, stop) for every item (stop_at_liftoff: one for all, or one each), the
    simulations in one batch of the compiled integrator (model/native_job.py); each Probe
    equals the one probe() gives."""
    stops = [stop_at_liftoff] * len(items) if isinstance(stop_at_liftoff, bool) else stop_at_liftoff
    runs: list[PreparedRun | Probe] = []
    for (q, load_kg), stop in zip(items, stops, strict=True):
        reach = query_reach_kg(q, load_kg)
        if reach < load_kg:
            runs.append(_out_of_reach(q, load_kg, reach))
            continue
        sc = scenario_at(q, load_kg)
        try:
            st = initial_static(sc)
            kept = reserve_n(q, st.support_forces_n)
            runs.append(
                prepare(
                    sc,
                    sample_dt_s=0.0,
                    stop_on_liftoff=stop,
                    static=st,
                    force_threshold_n=kept,
                )
            )
        except IntegrationError as exc:
            runs.append(_failed(load_kg, exc))

    prepared = [r for r in runs if isinstance(r, PreparedRun)]
    results = iter(simulate_many(prepared))
    probes = []
    for (q, load_kg), run in zip(items, runs, strict=True):
        if isinstance(run, Probe):
            probes.append(run)
            continue
        res = next(results)
        if isinstance(res, IntegrationError):
            probes.append(_failed(load_kg, res))
        else:
            probes.append(_judged(q, load_kg, res, run.force_threshold_n))
    return probes


def _out_of_reach(q: LiftQuery, load_kg: float, reach: float) -> Probe:
    """A load above the case's reach (the boom deflects too far to reach the radius): never
    permitted, no simulation. The search's cap keeps its own loads at or below it; another case
    of the box (a heavier boom) may not. Its margin, the weight above the reach (N), is
    continuous in the load and in the parameter values, so the confirmations (model/search.py)
    find the value that lowers the reach most, and a search aims at it."""
    reason = (
        f"with {load_kg:.0f} kg the boom does not reach {q.radius_m} m (it deflects): its reach "
        f"is {reach:.0f} kg"
    )
    margin = -(load_kg - reach) * GRAVITY_M_PER_S2
    return Probe(load_kg, False, margin, reason, None, "reach")


def _failed(load_kg: float, exc: IntegrationError) -> Probe:
    reason = f"integration failed at t = {exc.t_s:.2f} s: {exc.reason}"
    return Probe(load_kg, False, None, reason, None, "integration", exc.t_s)


def _judged(q: LiftQuery, load_kg: float, res: SimulationResult, kept: tuple[float, ...]) -> Probe:
    """The probe's verdict on a finished simulation against every limit (safe side)."""
    if res.ended == "lift-off":
        i = res.liftoff_support if res.liftoff_support is not None else 0
        margin = float(np.min(res.min_support_force_n - np.array(kept)))
        reason = f"support S{i} ({SUPPORT_NAMES[i]}) lifts off during the motion"
        return Probe(load_kg, False, min(margin, 0.0), reason, res, "lift-off")
    if res.hold is None:  # cannot happen with a run-out after the motion; never counted safe
        reason = "the hold after the motion was not bounded"
        return Probe(load_kg, False, None, reason, None, "integration")
    if res.hold.leaves_range is not None:  # no evidence outside the model's range
        reason = f"integration failed: {res.hold.leaves_range}"
        return Probe(load_kg, False, None, reason, None, "integration", res.t_final_s)
    reserve = np.array(kept)
    # Safe side: a force may dip (or peak) between monitored states by up to the monitoring
    # allowance, and differ from the exact solution by the integration allowance; after the
    # run-out the hold bound covers every later time.
    numerical = integration_allowance_n(res)
    during = res.min_support_force_n - res.monitoring_allowance_n - numerical - reserve
    after = res.hold.min_support_force_n - numerical - reserve
    lift = np.minimum(during, after)
    margins = [("lift-off", lift)]
    if bearing_applies(q):
        margins.append(("ground-bearing", bearing_capacity_n(q) - peak_support_force_n(res)))
    name, worst = min(margins, key=lambda m: float(np.min(m[1])))
    margin = float(np.min(worst))
    i = int(np.argmin(worst))
    phase = "peak" if name == "ground-bearing" else "motion" if during[i] <= after[i] else "hold"
    least_at = (name, i, phase)
    if margin >= 0:
        reason = "all supports kept down within the bearing"
        return Probe(load_kg, True, margin, reason, res, least_at=least_at)
    if name == "ground-bearing":
        reason = f"the pad pressure under S{i} ({SUPPORT_NAMES[i]}) exceeds the allowable"
    else:
        when = "during the motion" if phase == "motion" else "while the load is held after it"
        reason = f"support S{i} ({SUPPORT_NAMES[i]}) lifts off {when}"
    return Probe(load_kg, False, margin, reason, res, name, least_at=least_at)
