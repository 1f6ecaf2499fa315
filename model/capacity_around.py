"""Capacity around the crane: the permitted load as a function of the slew position, 0-360 deg.

Two curves (docs/capacity_around.md):

- Static lift-off (no motion; a limit to compare with, not a permitted load):
  model/static_hold.py (exact static solves every few degrees plus every trough, the minimum
  over the uncertainty box; the lower neighbour is a safe reading between samples).
- Planned motion: model.search.max_load with the motion starting at each sampled angle (for a
  slewing operation the angle is where the slew starts; the motion then passes
  [start, start + travel]); samples every ``motion_step_deg`` plus the angle asked, the static
  minimum and, for a slew, the start whose slew ends at the static minimum. At the static
  angles between samples an estimate (model/motion_band.py) is shown only once simulated at
  every case of the uncertainty box and kept within every limit; one that breaks a limit is
  replaced by a search there. Every point of the band was simulated.

Reuse between angles: one static scan serves every angle (the troughs, where to put dynamic
samples, the shape between them). Each dynamic sample is its own search (with the envelope as
asked), started from its nearest done neighbour's answer scaled by the static hold along the two
paths (a start only, never evidence). The searches of a round run at once, their simulations
sharing the compiled integrator's lanes (a batch pool, model/parallel.py); a sample's start
depends on the first round only, never on timing or threads.
The first searches (the static minimum, the angle asked and the 90 deg grid) run first; their cost
sets the dynamic step (30, 45, 60, 90 deg) that stays within the time budget with the estimates
simulated, else without them (the band is then the samples alone, and a warning says so), else
the request is refused.
"""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np

from model.capacity_types import AngleLoad, CapacityAround, MotionSample
from model.case_labels import DYNAMIC_ONLY
from model.confirm import MASS_TWIN
from model.errors import InputRangeError
from model.motion_band import ESTIMATE, REPLACED, checked_band, estimated_band
from model.native_job import LANES, run_jobs_now
from model.operations import Slewing
from model.parallel import BatchPool, model_threads
from model.search import box_of, kept_at_every_case, max_load
from model.static_hold import STATIC_STEP_DEG, norm_deg, static_along_path, static_hold
from model.static_limits import capacity_kg
from model.types import EnvelopeCase, LiftQuery, MaxLoadAnswer

MOTION_STEPS_DEG = (30.0, 45.0, 60.0, 90.0)  # dynamic samples: the finest that fits the budget
SAME_ANGLE_DEG = 0.5


def _travel_deg(q: LiftQuery) -> float:
    return float(sum(op.angle_deg for op in q.operations if isinstance(op, Slewing)))


def _start_hint_kg(done: list[MotionSample], angle: float, along_kg: float) -> float | None:
    """Where a sample's search starts: the nearest sample's answer scaled by the static hold
    along the two paths (a start only; every answer is its own bracketed search)."""
    near = [m for m in done if m.max_load_kg > 0 and m.static_along_path_kg > 0]
    if not near:  # a hint that is no load (e.g. from an infinite reading) the search ignores
        return None
    m = min(near, key=lambda m: abs(norm_deg(m.slew_start_deg - angle + 180.0) - 180.0))
    return m.max_load_kg * along_kg / m.static_along_path_kg


def _sample(
    q: LiftQuery,
    angle: float,
    source: str,
    curve: list[AngleLoad],
    travel: float,
    done: list[MotionSample],
) -> tuple[MotionSample, dict[str, str]]:
    along = static_along_path(curve, angle, travel)
    # the nominal comparison only where it is shown: at the angle asked
    a: MaxLoadAnswer = max_load(
        replace(q, slew_start_deg=angle),
        start_kg=_start_hint_kg(done, angle, along),
        with_nominal="asked" in source,
    )
    sample = MotionSample(
        slew_start_deg=angle,
        source=source,
        max_load_kg=a.max_load_kg,
        limit=a.limit,
        governing_support=a.governing_support,
        bracket_kg=a.bracket_kg,
        nominal_max_load_kg=a.nominal_max_load_kg,
        governing_case_label=a.governing_case.label if a.governing_case else None,
        static_along_path_kg=along,
        simulations=a.simulations,
        elapsed_s=a.elapsed_s,
        dynamic_ends=tuple(
            sorted(
                (name, value)
                for name, value in (a.governing_case.parameters if a.governing_case else {}).items()
                if name in DYNAMIC_ONLY
            )
        ),
        mass_twin=a.governing_case
        if a.governing_case and a.governing_case.label.endswith(MASS_TWIN)
        else None,
    )
    return sample, a.versions


def _nearest_two(motion: list[MotionSample], angle: float) -> list[MotionSample]:
    return sorted(motion, key=lambda m: abs(norm_deg(m.slew_start_deg - angle + 180.0) - 180.0))[:2]


def _neighbours_ends(motion: list[MotionSample], angle: float) -> list[dict[str, float] | None]:
    """The values with no static effect an estimate at this angle is checked with: those of the
    two samples nearest it (one box each where they differ; the first ends without samples)."""
    ends = {m.dynamic_ends for m in _nearest_two(motion, angle) if m.dynamic_ends}
    return [dict(e) for e in sorted(ends)] or [None]


def _neighbours_twins(motion: list[MotionSample], angle: float) -> list[EnvelopeCase]:
    """The cases with masses' ends confirmed worse (model.confirm.MASS_TWIN) of the two
    samples nearest this angle: an estimate there is checked with them too (the same parameter
    set and ground at the estimate's start angle)."""
    twins = [m.mass_twin for m in _nearest_two(motion, angle) if m.mass_twin is not None]
    return [c for k, c in enumerate(twins) if c not in twins[:k]]


def _grid(step: float) -> list[float]:
    return [float(x) for x in np.arange(0.0, 360.0, step)]


def _is_new(angle: float, taken: list[float]) -> bool:
    return all(abs((angle - t + 180.0) % 360.0 - 180.0) >= SAME_ANGLE_DEG for t in taken)


def _over_budget(q: LiftQuery, searches: int, per_s: float, budget_s: float) -> InputRangeError:
    field_name, advice = (
        ("envelope", "ask with envelope false, a point ground or a shorter motion")
        if q.envelope
        else ("operation", "ask with a shorter or faster motion, or use /v1/max-load per angle")
    )
    return InputRangeError(
        field_name,
        q.envelope if q.envelope else "operation",
        f"at most {budget_s:.0f} s of computation",
        f"capacity around the crane needs {searches} searches of about {per_s:.1f} s each "
        f"(the coarsest resolution, {MOTION_STEPS_DEG[-1]:g} deg): over the time limit; {advice}",
    )


def _estimates_left(curve: list[AngleLoad], sampled: list[float]) -> int:
    """How many static angles no motion sample covers: the band's estimates to simulate."""
    return sum(1 for s in curve if all(abs(s.slew_deg - a) >= 1e-9 for a in sampled))


def capacity_around(
    q: LiftQuery, motion_step_deg: float = MOTION_STEPS_DEG[0], budget_s: float | None = None
) -> CapacityAround:
    """Static hold and planned-motion capacity around the crane (see the module text)."""
    started = time.perf_counter()
    travel = _travel_deg(q)
    curve, minimum = static_hold(q)
    first = [(norm_deg(minimum.slew_deg), "static minimum")]
    asked = norm_deg(q.slew_start_deg)
    if _is_new(asked, [a for a, _ in first]):
        first.append((asked, "asked"))
    else:
        first[0] = (first[0][0], "asked; static minimum")
    if travel and _is_new(norm_deg(minimum.slew_deg - travel), [a for a, _ in first]):
        first.append((norm_deg(minimum.slew_deg - travel), "slew ends at the static minimum"))
    pool = BatchPool(run_jobs_now, model_threads(), LANES)
    # The first samples at once, with the 90 deg grid (samples at any resolution chosen: more
    # samples only add to the reading); none has a done neighbour to start from.
    opening = list(first[:2])
    for g in _grid(MOTION_STEPS_DEG[-1]):
        if _is_new(g, [a for a, _ in first + opening]):
            opening.append((g, "grid"))
    runs = pool.map(lambda a: _sample(q, a[0], a[1], curve, travel, []), opening)
    motion = [sample for sample, _ in runs]
    versions = runs[0][1]
    # what one search and one simulation cost when they share the lanes with the others'
    per_s = (time.perf_counter() - started) / len(motion)
    per_simulation_s = per_s * len(motion) / max(1, sum(m.simulations for m in motion))
    box_size = len(box_of(q))  # simulations that check one estimate between samples
    rest_first = first[2:]
    warnings: list[str] = []
    steps = [s for s in MOTION_STEPS_DEG if s >= motion_step_deg]
    plan: tuple[float, bool] | None = None
    for check in (True, False):  # any step with the estimates simulated, else samples only
        for step in steps:
            taken = [m.slew_start_deg for m in motion] + [a for a, _ in rest_first]
            new = [g for g in _grid(step) if _is_new(g, taken)]
            cost_s = per_s * (len(rest_first) + len(new))
            if check:  # a check's box and static cap: 0.08-0.10 of its simulation (measured)
                cost_s += 1.15 * per_simulation_s * box_size * _estimates_left(curve, taken + new)
            if budget_s is None or time.perf_counter() - started + 1.2 * cost_s <= budget_s:
                plan = (step, check)
                break
        if plan:
            break
    if plan is None:
        assert budget_s is not None
        raise _over_budget(q, len(_grid(steps[-1])) + len(first), per_s, budget_s)
    chosen, check = plan
    if chosen != motion_step_deg:
        warnings.append(
            f"the planned motion was sampled every {chosen:g} deg, not {motion_step_deg:g}: "
            f"a search takes about {per_s:.1f} s here and the time limit is {budget_s:.0f} s"
        )
    todo_list = list(rest_first)
    for g in _grid(chosen):
        if _is_new(g, [m.slew_start_deg for m in motion] + [a for a, _ in todo_list]):
            todo_list.append((g, "grid"))

    first_done = list(motion)

    def out_of_time() -> bool:
        return budget_s is not None and time.perf_counter() - started > budget_s

    def later(sample: tuple[float, str]) -> MotionSample:
        """A sample after the first round: it starts from the nearest first-round answer."""
        if out_of_time():
            raise _over_budget(q, len(todo_list) + len(opening), per_s, budget_s or 0.0)
        return _sample(q, sample[0], sample[1], curve, travel, first_done)[0]

    motion.extend(pool.map(later, todo_list))
    band = estimated_band(curve, motion, travel)
    # every estimate simulated at every case of its box, all in one batch per model thread
    pending = [a for a in band if a.source == ESTIMATE] if check else []
    late = bool(pending) and out_of_time()
    estimates = [] if late else pending
    verdicts = kept_at_every_case(
        [(replace(q, slew_start_deg=a.slew_deg), a.max_load_kg) for a in estimates],
        [_neighbours_ends(motion, a.slew_deg) for a in estimates],
        [_neighbours_twins(motion, a.slew_deg) for a in estimates],
    )
    kept = {a.slew_deg: ok for a, (ok, _) in zip(estimates, verdicts, strict=True)}

    def searched(a: AngleLoad) -> MotionSample | None:  # an estimate that broke a limit
        if out_of_time():
            return None
        return _sample(q, a.slew_deg, REPLACED, curve, travel, first_done)[0]

    failed = [a for a in estimates if kept.get(a.slew_deg) is False]
    replaced = [m for m in pool.map(searched, failed) if m is not None]
    motion.extend(replaced)
    motion.sort(key=lambda m: m.slew_start_deg)
    shown = checked_band(band, kept, motion)
    if not check:
        warnings.append(
            "between the motion samples the planned motion was not simulated (that would not "
            "fit the time limit): the band joins the samples only; for a start angle between "
            "them ask for the permitted load there (max-load with slew_start_deg)"
        )
    elif late:
        warnings.append(
            f"the {len(pending)} readings between the motion samples are left out: no time was "
            "left to simulate them"
        )
    if len(replaced) < len(failed):
        warnings.append(
            f"{len(failed) - len(replaced)} readings between the motion samples broke a limit "
            "when simulated and are left out: no time was left to search them"
        )
    return CapacityAround(
        static_hold=curve,
        static_minimum=minimum,
        motion=motion,
        motion_band=shown,
        angle_is_slew_start=bool(travel),
        slew_travel_deg=travel,
        static_step_deg=STATIC_STEP_DEG,
        motion_step_deg=chosen,
        capacity_kg=capacity_kg(q.config),
        simulations=sum(m.simulations for m in motion) + sum(n for _, n in verdicts),
        elapsed_s=time.perf_counter() - started,
        versions=versions,
        warnings=warnings,
    )


__all__ = ["AngleLoad", "CapacityAround", "MotionSample", "capacity_around"]
