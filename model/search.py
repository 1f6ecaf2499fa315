"""The maximum permitted load: the minimum of the bracketed search over the uncertainty box.

1. Every case of the box (model/envelope.py: ground corners and centre x parameter bands) is
   screened by its static lift-off load, which is cheap.
2. The statically worst case is searched (model/bracket.py): its answer was simulated and kept
   every support down through the motion and, by the hold bound, for any hold after it. The
   values with no static effect (damping, the slewing drive) are flipped there one at a time,
   and the box takes every end that lowers the margin (confirmed again at the governing case).
3. The answer is simulated at every other case; a case where a support lifts is searched in turn
   and the lower answer kept. No case is skipped on statics alone: the dynamic share of the
   limit differs between cases by up to 40 points for fast motions (docs/model.md, 8.2). The
   masses' and centres of gravity's ends (chosen by a static sign) are flipped at the governing
   case too (on boxes of CONFIRM_BEFORE_COVER_CASES or more, at the first case before the
   cover), and a worse end adds that case with it to the box; where such a case governs, its
   values are confirmed at it in turn, at its answer (model.confirm.with_twins_confirmed).
   So are the governing case's sibling (other values with no static effect) and, for each
   other place where some case's margin is least (the limit, the support, in the motion or
   the hold), the case with the least margin there (with_other_supports_confirmed).
4. The nominal parameter set is searched at the governing ground for comparison (on a point
   ground, beside steps 1-3 from the start, since the governing ground is known then).

Steps 1-3 are model/box_minimum.py; the cover of step 3 is model/cover.py; the confirmations by
simulation (steps 2 and 3) are model/confirm.py, the cases they add model/twins.py. Independent
simulations run side by side in threads (model/parallel.py); the answer does not depend on how
many.
"""

from __future__ import annotations

import math
import time
from dataclasses import replace
from functools import partial

import numpy as np

from model.box_minimum import box_of, kept_at_every_case, least_over_box
from model.bracket import Probe, search_case
from model.confirm import (
    dynamic_of,
)
from model.cover import BoxMinimum
from model.empty_hook import empty_hook_forces_n
from model.envelope import case_query, nominal_case
from model.ledger import checks_in_batches
from model.native_job import LANES, run_jobs_now
from model.parallel import map_in_threads, side_by_side
from model.probe import allowable_kpa, peak_support_force_n
from model.static_caps import case_screen_kg
from model.types import CaseAnswer, EnvelopeCase, LiftQuery, MaxLoadAnswer


def max_load(
    q: LiftQuery, start_kg: float | None = None, with_nominal: bool = True
) -> MaxLoadAnswer:
    """The maximum permitted load (kg) over the query's uncertainty box, with its evidence.

    start_kg: where the worst case's search starts (a neighbouring answer; never evidence).
    with_nominal: also search the nominal parameter set for comparison (nominal_max_load_kg;
    None without it)."""
    started = time.perf_counter()
    box = box_of(q)  # geometry errors surface here, or in search_case
    envelope = partial(_box_minimum_with_mats, q, box, start_kg)
    if with_nominal and q.envelope and len({c.compressibility_mn_per_m3 for c in box}) == 1:
        # one ground: the nominal comparison is known before the envelope and runs beside it
        # (on one core in the lanes the envelope's first rounds leave idle)
        nominal_q = case_query(q, nominal_case(q, box[0].compressibility_mn_per_m3))
        (box, least, best, simulations), beside = side_by_side(
            envelope, partial(search_case, nominal_q, start_kg), run_jobs_now, LANES
        )
        simulations += beside.simulations
        return _with_envelope(best, box[least.case], beside, least.table, simulations, started)
    box, least, best, simulations = envelope()
    governing = box[least.case]
    nominal: MaxLoadAnswer | None = best
    if not with_nominal:
        nominal = None
    elif governing.parameters:
        nominal_q = case_query(q, nominal_case(q, governing.compressibility_mn_per_m3))
        # start where the governing answer scaled by the static limits points (a hint only)
        at = least.screens[least.case]
        scale = case_screen_kg(nominal_q) / at if at > 0 else 1.0
        hint = best.max_load_kg * scale if math.isfinite(scale) and best.max_load_kg > 0 else None
        nominal = search_case(nominal_q, start_kg=hint)
        simulations += nominal.simulations
    return _with_envelope(best, governing, nominal, least.table, simulations, started)


def _box_minimum_with_mats(
    q: LiftQuery, box: list[EnvelopeCase], start_kg: float | None
) -> tuple[list[EnvelopeCase], BoxMinimum, MaxLoadAnswer, int]:
    """The least answer over the box (steps 1-3 of the module's docstring; the box with the
    cases the confirmations added), with the mat advice where the bearing governs, and the
    simulations run."""
    queries = [case_query(q, c) for c in box]
    box, queries, least = least_over_box(box, queries, start_kg, q if q.envelope else None)
    best, simulations = least.answer, least.simulations
    if best.limit == "ground-bearing":
        best, more = _with_mat_advice(best, q, box, queries, dynamic_of(box[least.case]))
        simulations += more
    return box, least, best, simulations


def _with_mat_advice(
    answer: MaxLoadAnswer,
    q: LiftQuery,
    box: list[EnvelopeCase],
    queries: list[LiftQuery],
    dynamic: dict[str, float],
) -> tuple[MaxLoadAnswer, int]:
    """Ground bearing governs: the lift-off answer without it over the whole box, and the mat
    area per support (m^2) that keeps the peak pressure at the allowable at the planned load
    (or, without one or above the lift-off answer, at the lift-off answer) at every case of the
    box (box, queries), and with an empty hook there (statically, model.bracket.
    empty_hook_failure). A mat also stiffens the ground: the advice is to re-run with the mats
    (mat_area_m2), not an answer. At the lift-off answer, the checks that kept it are the
    simulations the peaks come from (the same runs: a case's probe is the same in any batch).

    dynamic: the governing case's values with no static effect. The lift-off box starts from
    them (its search flips each at its own first case all the same, so either start is as
    safe), so that where its flips keep them its cases are the box's own and their checks
    serve the peaks (where lift-off finds other ends worse, every case is simulated for them)."""
    free_q = replace(q, bearing_limit=False)
    free_box = box_of(free_q, dynamic if q.envelope else None)
    free_queries = [case_query(free_q, c) for c in free_box]
    free_box, _, least = least_over_box(
        free_box, free_queries, None, free_q if q.envelope else None
    )
    lift_only, simulations = least.answer, least.simulations
    target = lift_only.max_load_kg
    if q.planned_load_kg is not None and q.planned_load_kg < target:
        target = q.planned_load_kg
    reuse: dict[int, Probe] = {}
    if target == lift_only.max_load_kg:  # the same case (label and values) kept at the target
        index = {c.label: k for k, c in enumerate(free_box)}
        for k, c in enumerate(box):
            j = index.get(c.label)
            if j is not None and j in least.kept and free_box[j] == c:
                reuse[k] = least.kept[j]
    frees = [replace(cq, bearing_limit=False) for cq in queries]
    todo = [k for k in range(len(box)) if k not in reuse]
    checks = reuse | dict(
        zip(todo, checks_in_batches([(frees[k], target) for k in todo]), strict=True)
    )
    simulations += len(todo)
    needed_per_case = []
    for k in range(len(box)):
        p = checks[k]
        if p.result is not None:
            needed_per_case.append(peak_support_force_n(p.result) / (allowable_kpa(frees[k]) * 1e3))
    # the crane stands on them with an empty hook too (the load relieves some pads)
    needed_per_case += map_in_threads(_empty_hook_mats_m2, queries)
    needed = [float(a) for a in np.max(needed_per_case, axis=0)] if needed_per_case else []
    advised = replace(
        answer,
        lift_off_only_max_load_kg=lift_only.max_load_kg,
        mat_area_needed_m2=needed,
        mat_area_load_kg=target,
        warnings=[
            *answer.warnings,
            f"ground bearing governs: the outriggers alone would hold {lift_only.max_load_kg:.0f} "
            f"kg; mats of the advised area per support (mat_area_needed_m2) bear {target:.0f} kg "
            "- re-run with them (ground.mat_area_m2)",
        ],
    )
    return advised, simulations


MAT_ROUNDS = 5


def _empty_hook_mats_m2(q: LiftQuery) -> np.ndarray:
    """Mat area per support (m^2) on which every pad bears the crane with an empty hook along
    the operation, statically. A mat stiffens the ground under it (c_t = c_p A) and draws force
    to it, so the area is taken to a fixed point, A = F(A) / q_a with the ground under each pad
    at least as large as now (A_pad), in a few rounds of static solves; what they leave is for
    the re-run."""
    pads = np.array(q.config.pad_areas_m2())
    capacity_n_per_m2 = allowable_kpa(q) * 1e3
    area = pads
    for _ in range(MAT_ROUNDS):
        mats = tuple(float(a) for a in area)
        forces = empty_hook_forces_n(replace(q, config=q.config.with_(mat_area_m2=mats)))
        needed = np.max(forces, axis=0) / capacity_n_per_m2
        grown = np.maximum(area, needed)
        if np.all(grown <= area * (1 + 1e-3)):
            break
        area = grown
    return np.asarray(needed)


def _with_envelope(  # what the envelope cost is nominal_max_load_kg, not a warning
    best: MaxLoadAnswer,
    governing: EnvelopeCase,
    nominal: MaxLoadAnswer | None,
    table: list[CaseAnswer],
    simulations: int,
    started: float,
) -> MaxLoadAnswer:
    return replace(
        best,
        simulations=simulations,
        elapsed_s=time.perf_counter() - started,
        governing_case=governing,
        nominal_max_load_kg=None if nominal is None else nominal.max_load_kg,
        cases=table,
    )


__all__ = ["box_of", "kept_at_every_case", "max_load"]
