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
from collections.abc import Callable, Sequence
from dataclasses import replace

import numpy as np

from model.errors import IntegrationError
from model.evidence import answer_from
from model.layout import SUPPORT_NAMES
from model.operations import load_on_ground
from model.probe import Probe, bearing_applies, bearing_capacity_n, probe, probe_many
from model.reach import query_reach_kg
from model.static_limits import (
    StaticSweep,
    capacity_kg,
    empty_hook_forces_n,
    empty_hook_poses,
    hoisting_factor_en13001,
    static_limits_of,
    static_screen,
    structural_kg,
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


def stands_empty_hook(q: LiftQuery, forces_n: np.ndarray) -> bool:
    """Whether the crane stands with an empty hook, from its static support forces (rows, 4)
    along the operation (model.static_limits.empty_hook_poses): empty_hook_failure finds none."""
    return empty_hook_failure(q, forces_n) is None


def empty_hook_failure(
    q: LiftQuery, forces_n: np.ndarray, where: list[str] | None = None
) -> Probe | None:
    """Where the crane does not stand with an empty hook, the static evidence as a failed probe
    at no load (no simulation: result None), else None. Standing means every support at or
    above the reserve and, where the bearing applies, every pad within it, at every pose of
    forces_n (rows; where: their descriptions). Every lift starts and ends with an empty hook;
    static forces are affine in the load, so with this and the load itself kept, every load
    between is kept statically. A case that fails here may still keep a heavier load (the load
    relieves the counterweight's pads), which is why a check at the answer alone cannot clear
    it, and why its answer is 0 kg whatever a simulation at a load would show."""
    reserve = q.reserve.force_n
    shortfall = reserve - forces_n  # > 0: below the reserve (reported first: the crane tips)
    if np.max(shortfall) > 0.0:
        row, i = (int(k) for k in np.unravel_index(int(np.argmax(shortfall)), shortfall.shape))
        reason = (
            f"with an empty hook{_pose(where, row)}, support S{i} ({SUPPORT_NAMES[i]}) carries "
            f"{forces_n[row, i] / 1e3:.1f} kN, below the reserve {reserve / 1e3:.1f} kN (static)"
        )
        return Probe(0.0, False, -float(shortfall[row, i]), reason, None, "lift-off")
    if not bearing_applies(q):
        return None
    capacity = bearing_capacity_n(q)
    excess = forces_n - capacity  # >= 0: the pad's ground does not bear it
    if np.max(excess) < 0.0:
        return None
    row, i = (int(k) for k in np.unravel_index(int(np.argmax(excess / capacity)), excess.shape))
    reason = (
        f"with an empty hook{_pose(where, row)}, the pad under S{i} ({SUPPORT_NAMES[i]}) carries "
        f"{forces_n[row, i] / 1e3:.1f} kN, more than its ground bears ({capacity[i] / 1e3:.1f} "
        "kN, static)"
    )
    return Probe(0.0, False, -float(excess[row, i]), reason, None, "ground-bearing")


def _pose(where: list[str] | None, row: int) -> str:
    return f" {where[row]}" if where is not None else ""


def case_screen_kg(q: LiftQuery) -> float:
    """The value the envelope ranks a case by (model/search.py), kg: its lowest static limit
    (model.static_limits.static_screen, and the static bearing where it applies), or 0 where
    the crane does not stand with an empty hook, so that such a case ranks first (its search
    answers 0 kg) and is never only checked at the answer."""
    kg, sw = static_screen(q)
    if not stands_empty_hook(q, empty_hook_forces_n(q, sw)):
        return 0.0
    # where the bearing applies, the load at which a static pad pressure reaches the allowable
    # is a static limit too: the cases whose pads give first rank first
    return min(kg, static_bearing_kg(q, sw)) if bearing_applies(q) else kg


def static_cap_or_empty_kg(q: LiftQuery) -> float:
    """static_cap_kg, or 0 where the crane does not stand with an empty hook (a check of a load
    at every case, model.search.kept_at_every_case, then never clears the case)."""
    return static_cap_kg(q) if stands_empty_hook(q, empty_hook_forces_n(q)) else 0.0


def static_bearing_kg(q: LiftQuery, sw: StaticSweep) -> float:
    """Load (kg) at which a static pad pressure reaches the allowable along the operation (0 when
    the crane's own weight already exceeds it): where the search starts, not an answer."""
    room = bearing_capacity_n(q) - sw.forces_unloaded_n
    if np.any(room <= 0.0):
        return 0.0
    with np.errstate(divide="ignore", invalid="ignore"):
        loads = np.where(sw.slope_n_per_kg > 0, room / sw.slope_n_per_kg, np.inf)
    return float(np.min(loads))


def _tolerance(q: LiftQuery, load: float) -> float:
    if q.tolerance_kg is not None:
        return q.tolerance_kg
    return max(TOLERANCE_KG, TOLERANCE_FRACTION * load)


def static_cap(q: LiftQuery) -> tuple[float, str, StaticLimits, StaticSweep]:
    """The highest load the search may answer before any simulation (kg, on the 0.1 kg grid,
    rounded down), what sets it ('capacity', 'structure', 'reach' or 'hoisting-factor'), and
    the static limits and sweep it came from."""
    limits, sw = static_limits_of(q)
    cap, cap_limit = _cap(q, limits.capacity_kg, limits.structural_kg, lambda: limits.lift_off_kg)
    return cap, cap_limit, limits, sw


def static_cap_kg(q: LiftQuery) -> float:
    """static_cap's load alone, the same number, without the static limits it does not use:
    the static lift-off (its continuous worst angle and exact solves, most of their cost) only
    for a lift off the ground, where the EN 13001 floor takes it in."""
    return _cap(
        q, capacity_kg(q.config), structural_kg(q), lambda: static_limits_of(q)[0].lift_off_kg
    )[0]


def _cap(
    q: LiftQuery, capacity: float, structural: float, lift_off_kg: Callable[[], float]
) -> tuple[float, str]:
    cap, cap_limit = capacity, "capacity"
    if structural < cap:
        cap, cap_limit = structural, "structure"
    # the boom deflects with the load: above its reach it cannot hold the radius at all (a
    # load lifted off the ground too: once it hangs, the statics of the answer are solved)
    reach = query_reach_kg(q, cap)
    if reach < cap:
        cap, cap_limit = reach, "reach"
    phi_2 = hoisting_factor_en13001(q.config, q.operations, q.hoisting_class)
    # EN 13001-2 is the floor for a lift off the ground: at most static lift-off / phi_2
    if load_on_ground(q.operations) is not None and phi_2 is not None:
        floor_kg = lift_off_kg() / phi_2
        if floor_kg < cap:
            cap, cap_limit = floor_kg, "hoisting-factor"
    return math.floor(cap * 10.0) / 10.0, cap_limit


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
    "case_screen_kg",
    "empty_hook_failure",
    "probe",
    "search_case",
    "search_case_checked",
    "stands_empty_hook",
    "static_cap",
    "static_cap_kg",
    "static_cap_or_empty_kg",
]
