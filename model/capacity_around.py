"""Capacity around the crane: the permitted load as a function of the slew position, 0-360 deg.

Two curves, each read on the safe side between its samples (docs/capacity_around.md):

- Static hold (no motion): model/static_hold.py (exact static solves every few degrees plus
  every trough, the minimum over the uncertainty box; the lower neighbour is a safe reading).
- Planned motion: model.search.max_load with the motion starting at each sampled angle (for a
  slewing operation the angle is where the slew starts; the motion then passes
  [start, start + travel]); samples every ``motion_step_deg`` plus the angle asked, the static
  minimum and, for a slew, the start whose slew ends at the static minimum. Between samples the
  reading is the lower of the lower neighbour and the static hold capacity along the path times
  the lower of the neighbours' dynamic ratios (answer / static along its path): troughs of the
  static curve between dynamic samples are followed, not skipped.

Reuse between angles: one static scan serves every angle (the troughs, where to put dynamic
samples, the shape between them). Each dynamic sample is its own search (with the envelope as
asked), started from its nearest done neighbour's answer scaled by the static hold along the two
paths (a start only, never evidence). The searches of a round run at once, their simulations
sharing the compiled integrator's lanes (a batch pool, model/parallel.py); a sample's start
depends on the first round only, never on timing or threads.
The first searches (the static minimum, the angle asked and the 90 deg grid) run first; their cost
sets the dynamic step (30, 45, 60, 90 deg) that stays within the time budget, else refused.
"""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np

from model.capacity_types import AngleLoad, CapacityAround, MotionSample
from model.errors import InputRangeError
from model.native_job import LANES, run_jobs_now
from model.operations import Slewing
from model.parallel import BatchPool, model_threads
from model.search import max_load
from model.static_hold import STATIC_STEP_DEG, norm_deg, static_along_path, static_hold
from model.static_limits import capacity_kg
from model.types import LiftQuery, MaxLoadAnswer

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
    )
    return sample, a.versions


def _grid(step: float) -> list[float]:
    return [float(x) for x in np.arange(0.0, 360.0, step)]


def _is_new(angle: float, taken: list[float]) -> bool:
    return all(abs((angle - t + 180.0) % 360.0 - 180.0) >= SAME_ANGLE_DEG for t in taken)


def motion_band(
    curve: list[AngleLoad], motion: list[MotionSample], travel: float
) -> list[AngleLoad]:
    """The planned motion's safe reading at every static sample angle (see the module text)."""
    pts = sorted(motion, key=lambda m: m.slew_start_deg)
    out = []
    for s in curve:
        exact = [m for m in pts if abs(m.slew_start_deg - s.slew_deg) < 1e-9]
        if exact:
            m = exact[0]
            out.append(AngleLoad(s.slew_deg, m.max_load_kg, m.limit, m.governing_support, "sample"))
            continue
        after = next((i for i, m in enumerate(pts) if m.slew_start_deg > s.slew_deg), 0)
        a, b = pts[after - 1], pts[after]
        low = a if a.max_load_kg <= b.max_load_kg else b

        def ratio(m: MotionSample) -> float:
            return m.max_load_kg / m.static_along_path_kg if m.static_along_path_kg > 0 else 0.0

        shaped = min(ratio(a), ratio(b)) * static_along_path(curve, s.slew_deg, travel)
        value = min(low.max_load_kg, shaped)
        limit = low.limit if value >= low.max_load_kg else "lift-off"
        out.append(
            AngleLoad(s.slew_deg, value, limit, low.governing_support, "read between samples")
        )
    return out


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
    # what one search costs when its simulations share the lanes with the others'
    per_s = (time.perf_counter() - started) / len(motion)
    rest_first = first[2:]
    warnings: list[str] = []
    steps = [s for s in MOTION_STEPS_DEG if s >= motion_step_deg]
    chosen = None
    for step in steps:
        taken = [m.slew_start_deg for m in motion] + [a for a, _ in rest_first]
        todo = len(rest_first) + sum(1 for g in _grid(step) if _is_new(g, taken))
        if budget_s is None or time.perf_counter() - started + 1.2 * per_s * todo <= budget_s:
            chosen = step
            break
    if chosen is None:
        assert budget_s is not None
        raise _over_budget(q, len(_grid(steps[-1])) + len(first), per_s, budget_s)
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

    def later(sample: tuple[float, str]) -> MotionSample:
        """A sample after the first round: it starts from the nearest first-round answer."""
        if budget_s is not None and time.perf_counter() - started > budget_s:
            raise _over_budget(q, len(todo_list) + len(opening), per_s, budget_s)
        return _sample(q, sample[0], sample[1], curve, travel, first_done)[0]

    motion.extend(pool.map(later, todo_list))
    motion.sort(key=lambda m: m.slew_start_deg)
    return CapacityAround(
        static_hold=curve,
        static_minimum=minimum,
        motion=motion,
        motion_band=motion_band(curve, motion, travel),
        angle_is_slew_start=bool(travel),
        slew_travel_deg=travel,
        static_step_deg=STATIC_STEP_DEG,
        motion_step_deg=chosen,
        capacity_kg=capacity_kg(q.config),
        simulations=sum(m.simulations for m in motion),
        elapsed_s=time.perf_counter() - started,
        versions=versions,
        warnings=warnings,
    )


__all__ = ["AngleLoad", "CapacityAround", "MotionSample", "capacity_around"]
