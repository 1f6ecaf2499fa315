"""The static hold around the crane: the static lift-off load at every slew angle, 0-360 deg.

A cheap affine scan (model.static_limits.sweep, every SCAN_STEP_DEG, every case of the
uncertainty box, model/envelope.py) locates the troughs and the cases that can govern; the values
returned are exact static solves (model.static_limits.static_liftoff at that single angle) every
STATIC_STEP_DEG, plus every trough refined to a continuous minimum (static_limits_of on the
trough's neighbourhood), capped by the crane's capacity (and near the smallest radius by its reach
at that angle: model/reach.py). Between two samples the curve has no trough (they are all
samples), so it is monotone there and the LOWER NEIGHBOUR is a safe reading
(docs/capacity_around.md).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from model.capacity_types import AngleLoad
from model.envelope import case_query, cases
from model.operations import Slewing
from model.reach import query_reach_kg
from model.static_limits import (
    affine_lift_off_kg,
    capacity_kg,
    static_liftoff,
    static_limits_of,
    sweep,
)
from model.types import LiftQuery

SCAN_STEP_DEG = 5.0  # affine scan: troughs and governing cases
STATIC_STEP_DEG = 10.0  # exact static samples
CANDIDATE_MARGIN = 0.03  # cases within 3 % of the lowest affine value are solved exactly


def norm_deg(a: float) -> float:
    """An angle in [0, 360) deg."""
    return float(a % 360.0)


def _affine_lowest(q: LiftQuery, case_q: LiftQuery, angles: np.ndarray) -> np.ndarray:
    """(angles, 4): affine estimate of each support's static lift-off load, kg."""
    sw = sweep(case_q.config, q.radius_m, q.boom_length_m, angles, q.rope_length_m)
    return affine_lift_off_kg(sw, q.reserve.force_n)


def _exact_at(q: LiftQuery, case_q: LiftQuery, angle: float) -> tuple[float, int]:
    sw = sweep(case_q.config, q.radius_m, q.boom_length_m, np.array([angle]), q.rope_length_m)
    kg, _, support = static_liftoff(
        case_q.config, q.radius_m, q.boom_length_m, sw, q.reserve.force_n, q.rope_length_m
    )
    return float(kg), support


def _limited(
    angle: float, lift_kg: float, support: int, cap: tuple[float, str], source: str
) -> AngleLoad:
    if lift_kg >= cap[0]:
        return AngleLoad(angle, cap[0], cap[1], None, source)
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
    capacity = capacity_kg(q.config)

    def cap(angle: float) -> tuple[float, str]:
        # near the smallest radius the boom deflects beyond it with more (the carrier's tilt,
        # and with it the smallest radius, changes with the slew angle)
        reach = query_reach_kg(replace(q, slew_start_deg=angle), capacity)
        return (reach, "reach") if reach < capacity else (capacity, "capacity")

    def candidates(k: int) -> list[int]:
        return [c for c in range(len(box)) if per_case[c, k] <= lowest[k] * (1 + CANDIDATE_MARGIN)]

    samples: dict[float, AngleLoad] = {}
    every = round(STATIC_STEP_DEG / SCAN_STEP_DEG)
    for k in range(0, len(scan), every):
        found = [_exact_at(q, box[c], float(scan[k])) for c in candidates(k)]
        kg, support = min(found)
        samples[float(scan[k])] = _limited(float(scan[k]), kg, support, cap(scan[k]), "sample")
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
                best = (kg_c, norm_deg(limits.lift_off_slew_deg), limits.lift_off_support)
        assert best is not None
        kg, angle, support = best
        key = round(angle, 3)
        if key in samples and samples[key].max_load_kg <= min(kg, cap(key)[0]):
            continue
        samples[key] = _limited(key, kg, support, cap(key), "trough (refined)")
    curve = sorted(samples.values(), key=lambda s: s.slew_deg)
    minimum = min(curve, key=lambda s: s.max_load_kg)
    return curve, minimum


def read_lower_neighbour(curve: list[AngleLoad], angle: float) -> AngleLoad:
    """The safe reading of a curve at ``angle``: the sample there, else the lower neighbour."""
    a = norm_deg(angle)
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
