"""Maximum permitted load at one point of the uncertainty box: a bracketed, safe-side search.

The bracket [lower, upper] always holds a lower end that was simulated and kept within every
limit (model/probe.py: lift-off and ground bearing) for the whole operation and any hold after
it, and an upper end that was simulated and broke one (or failed to integrate: never counted
safe). The answer is the lower end, never an interpolated value. Steps use regula falsi with the
Illinois modification on the continuous margin, falling back to bisection when it stalls; the
search stops when upper - lower <= max(10 kg, 0.5 %). Loads are probed on a 0.1 kg grid.

Each round probes its load together with the one a bracket's width above it (or, aiming at
the limit, both sides of the estimate): the compiled integrator runs them side by side in its
lanes for about the price of one, and a good estimate closes the bracket in that round. So does
the first round from a start hint (a neighbouring answer). A search may go on from probes of
its query already run (model/ledger.py: the same simulations), which are its evidence too.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from model.empty_hook import (
    empty_hook_failure,
    empty_hook_poses,
)
from model.errors import IntegrationError
from model.evidence import answer_from
from model.probe import Probe, bearing_applies, probe, probe_many
from model.static_caps import static_bearing_kg, static_cap
from model.static_limits import (
    StaticSweep,
)
from model.statics import solve_for_radius
from model.types import LiftQuery, MaxLoadAnswer, StaticLimits

TOLERANCE_KG = 10.0
TOLERANCE_FRACTION = 0.005
MAX_SIMULATIONS = 40


def _static_slope(sw: StaticSweep, limits: StaticLimits) -> float:
    """d(static force)/d(load) of the governing support at its worst slew angle, N/kg."""
    k = int(np.argmin(np.abs(sw.angles_deg - limits.lift_off_slew_deg)))
    return float(sw.slope_n_per_kg[k, limits.lift_off_support])


def _tolerance(q: LiftQuery, load: float) -> float:
    if q.tolerance_kg is not None:
        return q.tolerance_kg
    return max(TOLERANCE_KG, TOLERANCE_FRACTION * load)


def search_case(q: LiftQuery, start_kg: float | None = None) -> MaxLoadAnswer:
    """The maximum permitted load (kg) at this query's point values, with its evidence.

    start_kg: where to probe first (e.g. a neighbouring case's answer scaled by the static
    limits); only where the search starts, never evidence."""
    return search_case_checked(q, start_kg)[0]


def search_case_checked(
    q: LiftQuery, start_kg: float | None = None, known: Sequence[Probe] = ()
) -> tuple[MaxLoadAnswer, Probe | None]:
    """search_case's answer and the probe at it that kept every limit (the bracket's lower
    end: a check of the answer at this case, the same simulation as any other; None where the
    answer rests on no simulation, e.g. 0 kg from the statics).

    known: probes of this same query already simulated (a check of a load at this case, in any
    batch: the same simulation); the search starts from them instead of start_kg, they are its
    evidence as much as its own, and the answer's simulations count only its own."""
    answer, lower = _search(q, start_kg, known)
    kept = lower if lower is not None and lower.load_kg == answer.max_load_kg else None
    return answer, kept if kept is not None and kept.permitted else None


def _search(
    q: LiftQuery, start_kg: float | None, known: Sequence[Probe]
) -> tuple[MaxLoadAnswer, Probe | None]:
    """search_case from the known probes (simulations: its own), and its bracket's lower end
    (None without one)."""
    started = time.perf_counter()
    solve_for_radius(q.config, q.radius_m, q.boom_length_m)  # geometry errors first, clearly
    cap, cap_limit, limits, sw = static_cap(q)
    # a known load above the cap is no evidence here (the answer never exceeds the cap)
    probes: list[Probe] = [p for p in known if p.load_kg <= cap]
    seeded = len(probes)

    def own(answer: MaxLoadAnswer) -> MaxLoadAnswer:
        return replace(answer, simulations=answer.simulations - seeded) if seeded else answer

    def run(*asked: tuple[float, bool]) -> list[Probe]:
        """Probe (load, closing) pairs in one batch (model/probe.probe_many: side by side in
        the integrator's lanes). closing: the probe only closes the bracket (its margin is not
        needed): a lift-off ends its simulation early."""
        # loads on a 0.1 kg grid, rounded down: the answer is stated to 0.1 kg exactly
        todo: dict[float, bool] = {}
        for x, closing in asked:
            todo.setdefault(math.floor(min(cap, max(0.0, x)) * 10.0) / 10.0, closing)
        if len(probes) + len(todo) > MAX_SIMULATIONS:
            raise IntegrationError(
                -2, "the search did not converge within its simulation budget", 0
            )
        done = probe_many([(q, x) for x in todo], list(todo.values()))
        probes.extend(done)
        return done

    unloaded = empty_hook_failure(q, *empty_hook_poses(q, sw))
    if unloaded is not None:  # 0 kg, whatever a load would show: the static evidence decides
        limit = "ground-bearing" if unloaded.limit == "ground-bearing" else "unstable"
        return answer_from(q, limits, sw, None, unloaded, [], limit, started), None
    guess = min(cap, limits.lift_off_kg) if math.isfinite(limits.lift_off_kg) else cap
    if bearing_applies(q):
        guess = min(guess, static_bearing_kg(q, sw))
    # The margin falls with the load about as fast as the governing static support force does:
    # that slope turns a safe margin into an estimate of the limit (fewer rounds).
    slope = _static_slope(sw, limits)
    hinted = start_kg is not None and math.isfinite(start_kg) and start_kg > 0
    if start_kg is None or not hinted:  # no load: no hint
        start_kg = 0.9 * guess
    # known probes: the start still runs first unless one of them is safe or the start is at
    # or above the lowest known failure (a failure stopped at its lift-off tells how far)
    lowest_failed_kg = min((p.load_kg for p in probes if not p.permitted), default=math.inf)
    start = min(start_kg, cap)
    if not any(p.permitted for p in probes) and start < lowest_failed_kg:
        closer = start + _tolerance(q, start)
        if hinted and closer < min(cap, lowest_failed_kg):
            # a hint (a neighbouring answer) is often within a bracket's width of this one:
            # with the load a width above it the bracket can close in the first round
            run((start, False), (closer, True))
        else:
            run((start, False))
    lower, upper = _bracket(probes)
    while upper is None:  # only safe loads so far: aim above the highest
        assert lower is not None
        if lower.load_kg >= cap:
            return own(
                answer_from(q, limits, sw, lower, None, probes, cap_limit, started, cap)
            ), lower
        tol = _tolerance(q, lower.load_kg)
        if slope < 0 and lower.margin_n is not None:
            # both sides of the estimated limit in one round: a bracket if the estimate holds
            estimate = lower.load_kg + lower.margin_n / -slope
            x = max(estimate - 0.4 * tol, lower.load_kg + 0.6 * tol)
            run((min(cap, x), False), (min(cap, x + tol), True))
        else:
            run((min(cap, lower.load_kg * 1.25 + 50.0), False))
        lower, upper = _bracket(probes)
    first = upper  # where only failures are known: the lowest
    assert first is not None
    lo_try = 0.7 * first.load_kg
    if lower is None and slope < 0 and first.margin_n is not None and first.load_kg > 0:
        # the margin's static slope points below the failed probe: aim just under it
        tol = _tolerance(q, first.load_kg)
        estimate = first.load_kg + first.margin_n / -slope - 0.4 * tol
        lo_try = min(max(estimate, 0.5 * first.load_kg), first.load_kg - tol)
    while lower is None:  # only failed loads so far: aim below the lowest
        assert upper is not None
        if upper.load_kg <= 0.0:
            if upper.margin_n is None:
                # an integration failure is never evidence of instability: an error
                raise IntegrationError(
                    -4, f"with no load on the hook: {upper.reason}", upper.failed_at_s or 0.0
                )
            # the ground cannot bear the crane itself, or a support lifts off unloaded
            limit = "ground-bearing" if upper.limit == "ground-bearing" else "unstable"
            return own(answer_from(q, limits, sw, None, upper, probes, limit, started)), None
        tol = _tolerance(q, lo_try)
        if lo_try + tol < upper.load_kg:  # the try and a bracket's width above it
            run((lo_try, False), (lo_try + tol, True))
        else:
            run((lo_try, False))
        lower, upper = _bracket(probes)
        assert upper is not None
        lo_try = 0.0 if upper.load_kg < 50.0 else 0.6 * upper.load_kg
    assert lower is not None and upper is not None
    iterations = 0
    moved = ""  # Illinois: which end moved alone in the last round
    m_lo = lower.margin_n or 0.0
    m_hi = upper.margin_n
    while upper.load_kg - lower.load_kg > _tolerance(q, lower.load_kg):
        iterations += 1
        width = upper.load_kg - lower.load_kg
        tol = _tolerance(q, lower.load_kg)
        if m_hi is not None and m_lo > m_hi and width > 3 * tol:
            x = lower.load_kg + width * m_lo / (m_lo - m_hi)
            # finish in one round when the estimate is good: aim just inside the safe side
            x = min(max(x - 0.4 * tol, lower.load_kg + 0.05 * width), upper.load_kg - 0.05 * width)
        else:
            x = 0.5 * (lower.load_kg + upper.load_kg)
        closer = min(upper.load_kg - 0.1, x + 0.8 * _tolerance(q, x))
        if closer > x:  # with it: if x holds, the bracket closes above it in the same round
            run((x, False), (closer, True))
        else:
            run((x, False))
        was = (lower, upper)
        new_lower, new_upper = _bracket(probes)
        assert new_lower is not None and new_upper is not None  # ends only move inwards
        lower, upper = new_lower, new_upper
        now = ("lower" if lower is not was[0] else "") + ("upper" if upper is not was[1] else "")
        m_lo, m_hi = lower.margin_n or 0.0, upper.margin_n
        if now == moved == "lower" and m_hi is not None:
            m_hi *= 0.5
        elif now == moved == "upper":
            m_lo *= 0.5
        moved = now
    limit = {"integration": "validated-range"}.get(upper.limit or "", upper.limit or "lift-off")
    answer = answer_from(q, limits, sw, lower, upper, probes, limit, started, cap, iterations)
    return own(answer), lower


def _bracket(probes: list[Probe]) -> tuple[Probe | None, Probe | None]:
    """(lower, upper): the lowest load that broke a limit (or failed to integrate) and the
    highest load below it that was shown safe. A safe load above a failed one is never the
    lower end (the answer stays below every failure)."""
    failed = [p for p in probes if not p.permitted]
    upper = min(failed, key=lambda p: p.load_kg, default=None)
    safe = [p for p in probes if p.permitted and (upper is None or p.load_kg < upper.load_kg)]
    lower = max(safe, key=lambda p: p.load_kg, default=None)
    return lower, upper


__all__ = [
    "Probe",
    "probe",
    "search_case",
    "search_case_checked",
]
