"""Capacity around the crane: the permitted load as a function of the slew position, 0-360 deg.

Two curves, each read on the safe side between its samples (docs/capacity_around.md):

- Static hold (no motion): the static lift-off load at each slew angle, capped by the crane's
  capacity, the minimum over the uncertainty box's cases (model/envelope.py). A cheap affine scan
  (model.static_limits.sweep, every SCAN_STEP_DEG, every case) locates the troughs and the cases
  that can govern; the values returned are exact static solves (model.static_limits
  .static_liftoff at that single angle) every STATIC_STEP_DEG, plus every trough refined to a
  continuous minimum (static_limits_of on the trough's neighbourhood). Between two samples the
  curve has no trough (they are all samples), so it is monotone there and the LOWER NEIGHBOUR is
  a safe reading.
- Planned motion: model.search.max_load with the motion starting at each sampled angle (for a
  slewing operation the angle is where the slew starts; the motion then passes
  [start, start + travel]); samples every ``motion_step_deg`` plus the angle asked, the static
  minimum and, for a slew, the start whose slew ends at the static minimum. Between samples the
  reading is the lower of the lower neighbour and the static hold capacity along the path times
  the lower of the neighbours' dynamic ratios (answer / static along its path): troughs of the
  static curve between dynamic samples are followed, not skipped.

Reuse between angles: one static scan serves every angle (the troughs, where to put dynamic
samples, the shape between them). model.search.max_load has no warm start in its public API, so
each dynamic sample is its own search (with the envelope as asked); the cost is measured after
the first two searches and the dynamic step coarsened (30, 45, 60, 90 deg) to stay within the
time budget, else refused.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace

import numpy as np

from model.envelope import case_query, cases
from model.errors import InputRangeError
from model.operations import Slewing
from model.search import max_load
from model.static_limits import capacity_kg, static_liftoff, static_limits_of, sweep
from model.types import LiftQuery, MaxLoadAnswer

SCAN_STEP_DEG = 5.0  # affine scan: troughs and governing cases
STATIC_STEP_DEG = 10.0  # exact static samples
MOTION_STEPS_DEG = (30.0, 45.0, 60.0, 90.0)  # dynamic samples: the finest that fits the budget
CANDIDATE_MARGIN = 0.03  # cases within 3 % of the lowest affine value are solved exactly
SAME_ANGLE_DEG = 0.5


@dataclass(frozen=True)
class AngleLoad:
    """The permitted load at one slew angle (deg, 0 over the rear, 90 over the right side)."""

    slew_deg: float
    max_load_kg: float
    limit: str
    governing_support: int | None
    source: str  # "sample", "trough (refined)", "read between samples"


@dataclass(frozen=True)
class MotionSample:
    """max_load with the motion starting at ``slew_start_deg``: the search's own answer."""

    slew_start_deg: float
    source: str  # "grid", "asked", "static minimum", "slew ends at the static minimum"
    max_load_kg: float
    limit: str
    governing_support: int | None
    bracket_kg: tuple[float, float | None]
    nominal_max_load_kg: float | None
    governing_case_label: str | None
    static_along_path_kg: float  # the static hold capacity along the motion's path
    simulations: int
    elapsed_s: float


@dataclass(frozen=True)
class CapacityAround:
    static_hold: list[AngleLoad]
    static_minimum: AngleLoad
    motion: list[MotionSample]
    motion_band: list[AngleLoad]  # the motion's safe reading at every static angle
    angle_is_slew_start: bool  # True for a slewing operation: the motion starts at the angle
    slew_travel_deg: float
    static_step_deg: float
    motion_step_deg: float
    capacity_kg: float
    simulations: int
    elapsed_s: float
    versions: dict[str, str]
    warnings: list[str] = field(default_factory=list)


def _norm(a: float) -> float:
    return float(a % 360.0)


def _travel_deg(q: LiftQuery) -> float:
    return float(sum(op.angle_deg for op in q.operations if isinstance(op, Slewing)))


# --- the static hold ------------------------------------------------------------------------


def _affine_lowest(q: LiftQuery, case_q: LiftQuery, angles: np.ndarray) -> np.ndarray:
    """(angles, 4): affine estimate of each support's static lift-off load, kg."""
    sw = sweep(case_q.config, q.radius_m, q.boom_length_m, angles, q.rope_length_m)
    with np.errstate(divide="ignore", invalid="ignore"):
        roots = np.where(
            sw.slope_n_per_kg < 0,
            (q.reserve.force_n - sw.forces_unloaded_n) / sw.slope_n_per_kg,
            np.inf,
        )
    return np.asarray(np.maximum(roots, 0.0))


def _exact_at(q: LiftQuery, case_q: LiftQuery, angle: float) -> tuple[float, int]:
    sw = sweep(case_q.config, q.radius_m, q.boom_length_m, np.array([angle]), q.rope_length_m)
    kg, _, support = static_liftoff(
        case_q.config, q.radius_m, q.boom_length_m, sw, q.reserve.force_n, q.rope_length_m
    )
    return float(kg), support


def _limited(angle: float, lift_kg: float, support: int, cap: float, source: str) -> AngleLoad:
    if lift_kg >= cap:
        return AngleLoad(angle, cap, "capacity", None, source)
    if lift_kg <= 0.0:
        return AngleLoad(angle, 0.0, "unstable", support, source)
    return AngleLoad(angle, lift_kg, "lift-off", support, source)


def static_hold(q: LiftQuery) -> tuple[list[AngleLoad], AngleLoad]:
    """The static hold capacity every STATIC_STEP_DEG plus its refined troughs, and its minimum."""
    full = replace(q, operations=(Slewing(angle_deg=360.0),), slew_start_deg=0.0)
    box = [case_query(full, c) for c in cases(full)]
    scan = np.arange(0.0, 360.0, SCAN_STEP_DEG)
    per_case = np.stack([_affine_lowest(q, cq, scan).min(axis=1) for cq in box])  # (cases, n)
    lowest = per_case.min(axis=0)
    cap = capacity_kg(q.config)

    def candidates(k: int) -> list[int]:
        return [c for c in range(len(box)) if per_case[c, k] <= lowest[k] * (1 + CANDIDATE_MARGIN)]

    samples: dict[float, AngleLoad] = {}
    every = round(STATIC_STEP_DEG / SCAN_STEP_DEG)
    for k in range(0, len(scan), every):
        found = [_exact_at(q, box[c], float(scan[k])) for c in candidates(k)]
        kg, support = min(found)
        samples[float(scan[k])] = _limited(float(scan[k]), kg, support, cap, "sample")
    n = len(scan)
    troughs = [
        k
        for k in range(n)
        if math.isfinite(lowest[k])
        and lowest[k] <= lowest[(k - 1) % n]
        and lowest[k] < lowest[(k + 1) % n]
    ]
    for k in troughs:
        start = float(scan[k]) - SCAN_STEP_DEG
        best: tuple[float, float, int] | None = None
        for c in candidates(k):
            window = replace(
                box[c], operations=(Slewing(angle_deg=2 * SCAN_STEP_DEG),), slew_start_deg=start
            )
            limits, _ = static_limits_of(window)
            kg_c = float(limits.lift_off_kg)
            if best is None or kg_c < best[0]:
                best = (kg_c, _norm(limits.lift_off_slew_deg), limits.lift_off_support)
        assert best is not None
        kg, angle, support = best
        key = round(angle, 3)
        if key in samples and samples[key].max_load_kg <= min(kg, cap):
            continue
        samples[key] = _limited(key, kg, support, cap, "trough (refined)")
    curve = sorted(samples.values(), key=lambda s: s.slew_deg)
    minimum = min(curve, key=lambda s: s.max_load_kg)
    return curve, minimum


def read_lower_neighbour(curve: list[AngleLoad], angle: float) -> AngleLoad:
    """The safe reading of a curve at ``angle``: the sample there, else the lower neighbour."""
    a = _norm(angle)
    angles = [s.slew_deg for s in curve]
    for s in curve:
        if abs(s.slew_deg - a) < 1e-9:
            return s
    after = next((i for i, x in enumerate(angles) if x > a), 0)
    lo, hi = curve[after - 1], curve[after]
    low = lo if lo.max_load_kg <= hi.max_load_kg else hi
    return replace(low, slew_deg=a, source="read between samples")


def static_along_path(curve: list[AngleLoad], start: float, travel: float) -> float:
    """The lowest safe reading of the static curve over the arc [start, start + travel]."""
    ends = [read_lower_neighbour(curve, start), read_lower_neighbour(curve, start + travel)]
    lo, hi = sorted((start, start + travel))
    inside = [
        s for s in curve if any(lo <= s.slew_deg + turn <= hi for turn in (-720, -360, 0, 360))
    ]
    return min(s.max_load_kg for s in ends + inside)


# --- the planned motion ---------------------------------------------------------------------


def _sample(
    q: LiftQuery, angle: float, source: str, curve: list[AngleLoad], travel: float
) -> tuple[MotionSample, dict[str, str]]:
    a: MaxLoadAnswer = max_load(replace(q, slew_start_deg=angle))
    sample = MotionSample(
        slew_start_deg=angle,
        source=source,
        max_load_kg=a.max_load_kg,
        limit=a.limit,
        governing_support=a.governing_support,
        bracket_kg=a.bracket_kg,
        nominal_max_load_kg=a.nominal_max_load_kg,
        governing_case_label=a.governing_case.label if a.governing_case else None,
        static_along_path_kg=static_along_path(curve, angle, travel),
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
    first = [(_norm(minimum.slew_deg), "static minimum")]
    asked = _norm(q.slew_start_deg)
    if _is_new(asked, [a for a, _ in first]):
        first.append((asked, "asked"))
    else:
        first[0] = (first[0][0], "asked; static minimum")
    if travel and _is_new(_norm(minimum.slew_deg - travel), [a for a, _ in first]):
        first.append((_norm(minimum.slew_deg - travel), "slew ends at the static minimum"))
    motion: list[MotionSample] = []
    versions: dict[str, str] = {}
    for angle, source in first[:2]:
        sample, versions = _sample(q, angle, source, curve, travel)
        motion.append(sample)
    per_s = sum(m.elapsed_s for m in motion) / len(motion)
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
    for angle, source in todo_list:
        if budget_s is not None and time.perf_counter() - started > budget_s:
            raise _over_budget(q, len(todo_list) + 2, per_s, budget_s)
        sample, _ = _sample(q, angle, source, curve, travel)
        motion.append(sample)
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
