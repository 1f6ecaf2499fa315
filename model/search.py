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
4. The nominal parameter set is searched at the governing ground for comparison (on a point
   ground, beside steps 1-3 from the start, since the governing ground is known then).

The cover of step 3 is model/cover.py; the confirmations by simulation (steps 2 and 3) are
model/confirm.py. Independent simulations run side by side in threads (model/parallel.py); the
answer does not depend on how many.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import replace
from functools import partial

import numpy as np

from model.band_trials import worse_ends
from model.bracket import (
    Probe,
    case_screen_kg,
    search_case,
    search_case_checked,
    static_cap_or_empty_kg,
)
from model.confirm import (
    dynamic_of,
    with_mass_ends_confirmed,
    with_sibling_confirmed,
    with_twins_confirmed,
)
from model.cover import BoxMinimum, cover_box, covered_again
from model.emergency import stop_candidates_s
from model.envelope import case_query, cases, nominal_case, worst_stop_asked
from model.ledger import Ledger, checks_in_batches
from model.native_job import LANES, run_jobs_now
from model.operations import Slewing, profiles
from model.parallel import map_in_threads, side_by_side
from model.probe import allowable_kpa, peak_support_force_n
from model.static_limits import empty_hook_forces_n, static_limits_of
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
    box, queries, least = _least_over_box(box, queries, start_kg, q if q.envelope else None)
    best, simulations = least.answer, least.simulations
    if best.limit == "ground-bearing":
        best, more = _with_mat_advice(best, q, box, queries, dynamic_of(box[least.case]))
        simulations += more
    return box, least, best, simulations


def _least_over_box(
    box: list[EnvelopeCase],
    queries: list[LiftQuery],
    start_kg: float | None,
    q: LiftQuery | None = None,
) -> tuple[list[EnvelopeCase], list[LiftQuery], BoxMinimum]:
    """Steps 1-3 of the module's docstring (_least_with_dynamic_ends) and, for an envelope, the
    masses' ends confirmed at the governing case (with_mass_ends_confirmed), with one ledger
    of checks (model/ledger.py: none run twice). Returns the box, its queries, the least."""
    ledger = Ledger()
    first = q is not None and len(box) >= CONFIRM_BEFORE_COVER_CASES
    box, queries, least, confirmed = _least_with_dynamic_ends(
        box, queries, start_kg, ledger, q, confirm_first=first
    )
    if q is None or least.answer.max_load_kg <= 0.0:
        return box, queries, least
    if not confirmed:
        box, queries, least = with_mass_ends_confirmed(q, box, queries, least, ledger)
    box, queries, least = with_twins_confirmed(q, box, queries, least, ledger)
    return with_sibling_confirmed(q, box, queries, least, ledger)


# Boxes of at least this many cases confirm the masses at the first searched case before the
# cover, not at the governing case after it. Measured on 86 random queries (seeds 151-152): the
# confirmation lowered the answer (its case governs) in 15 % of the ground ranges (boxes of
# 170-341 cases) and 3 % of the point grounds (10-20), another case governed after the cover in
# 30 % and 15 %. Confirming first saves the cover at the higher answer (one simulation per case)
# where the confirmation lowers it, and costs the confirmation again (about 22 simulations)
# where another case governs: worth it above about 44 cases for ground ranges, 110 for points.
CONFIRM_BEFORE_COVER_CASES = 44


def _least_with_dynamic_ends(
    box: list[EnvelopeCase],
    queries: list[LiftQuery],
    start_kg: float | None,
    ledger: Ledger,
    q: LiftQuery | None = None,
    confirm_first: bool = False,
) -> tuple[list[EnvelopeCase], list[LiftQuery], BoxMinimum, bool]:
    """Steps 1-3 of the module's docstring: screen, search the worst case, cover the box.

    q (the query of an envelope): the values with no static effect (damping, the slewing
    drive's stiffness: model.envelope.DYNAMIC_ONLY) are confirmed by simulation: at the first
    searched case, each flipped to its other end at its answer, one at a time (one batch);
    where that lowers the margin, the whole box takes the worse end, and that case is searched
    again (from its checks in the ledger). Which end is worse depends on the motion: a stiffer
    or better damped drive passes more of a fast stop to the crane (a fast slew at 13 m lost
    2.2 kN of margin with the slewing drive at 6e7 instead of 1.5e7 N m/rad, and its answer
    22 %). At the governing case of the covered box they are confirmed again; a worse end
    there adds the box with it beside the first, covered again from the answer.

    confirm_first: the masses are confirmed at the first searched case before the cover
    (with_mass_ends_confirmed, which covers the box with its twins). Returns the box, its
    queries, the least, and whether the governing case's masses were confirmed so (it is the
    first case or one of its twins)."""
    if len(box) == 1:  # nothing to rank: the search's own static limits stand for the screen
        best, check = search_case_checked(queries[0], start_kg=start_kg)
        screens = [best.static_limits.lowest_kg]
        order = [0]
    else:
        screens = map_in_threads(case_screen_kg, queries)
        order = sorted(range(len(box)), key=lambda k: screens[k])
        best, check = search_case_checked(queries[order[0]], start_kg=start_kg)
    ledger.add(box[order[0]], check)
    spent = 0  # simulations cover_box does not count (it counts best's)
    if q is not None and best.max_load_kg > 0.0:
        first = box[order[0]]
        worse, spent = worse_ends(q, first, best.max_load_kg, list(dynamic_of(first)), ledger)
        if worse:  # the same cases (the same statics, screens and order) with the worse ends
            spent += best.simulations  # the search before its case took them
            box = box_of(q, dynamic_of(first) | worse)
            queries = [case_query(q, c) for c in box]
            best, check = search_case_checked(
                queries[order[0]], start_kg=best.max_load_kg, known=ledger.of(box[order[0]])
            )
            ledger.add(box[order[0]], check)
    base = len(box)
    if q is not None and confirm_first and best.max_load_kg > 0.0:
        searched = BoxMinimum(best, order[0], spent + best.simulations, [], screens, {})
        box, queries, least = with_mass_ends_confirmed(
            q, box, queries, searched, ledger, covered=False
        )
        if least.answer.max_load_kg <= 0.0 or least.case == order[0] or least.case >= base:
            return box, queries, least, True  # the first case or its twin governs
    else:
        best, best_k, simulations, table, kept = cover_box(
            box, queries, screens, order, best, ledger
        )
        least = BoxMinimum(best, best_k, spent + simulations, table, screens, kept)
        if q is None or best.max_load_kg <= 0.0 or best_k == order[0]:
            return box, queries, least, False
    governing = box[least.case]
    answer_kg = least.answer.max_load_kg
    worse, tried = worse_ends(q, governing, answer_kg, list(dynamic_of(governing)), ledger)
    if not worse:
        return box, queries, replace(least, simulations=least.simulations + tried), False
    # the same cases again with the governing case's worse ends, beside the first box (and the
    # first case's twins, where the masses were confirmed there)
    more = box_of(q, dynamic_of(governing) | worse)
    both, both_queries = box + more, queries + [case_query(q, c) for c in more]
    both_screens = least.screens + screens[:base]
    return *covered_again(both, both_queries, both_screens, least, ledger, tried), False


def box_of(q: LiftQuery, dynamic: dict[str, float] | None = None) -> list[EnvelopeCase]:
    """The cases the answer is the minimum over: the uncertainty box (model/envelope.py; dynamic:
    its values with no static effect), with an emergency stop asked at the worst moment as one
    case per candidate moment."""
    return _with_stop_moments(q, cases(q, dynamic))


def kept_at_every_case(
    asked: Sequence[tuple[LiftQuery, float]],
    dynamics: Sequence[Sequence[dict[str, float] | None]] | None = None,
    extra: Sequence[Sequence[EnvelopeCase]] | None = None,
) -> list[tuple[bool, int]]:
    """For each (query, load_kg): whether the load stays within every limit at every case of
    the query's box: with the crane standing with an empty hook there (model.bracket.
    stands_empty_hook), at or under each case's static cap (capacity, strength, the EN 13001
    hoisting floor) and, simulated, with every support down and every pad within its bearing
    through the motion and any hold after it (the same judgement as the search's probes). A
    check, not a search: a False says only that some case breaks a limit there. Every
    simulation of every item runs in one batch per model thread (lanes kept full).

    dynamics: per item, the values with no static effect its box is taken with, one box for
    each (e.g. those the neighbouring searches found worse; default: the first ends). extra:
    per item, cases added to its box (e.g. a neighbouring search's case with ends confirmed
    worse, MASS_TWIN). Returns (kept, simulations run) per item."""
    per_item = dynamics if dynamics is not None else [[None]] * len(asked)
    added = extra if extra is not None else [[]] * len(asked)
    boxes = [
        [case_query(q, c) for d in ends for c in box_of(q, d)] + [case_query(q, c) for c in more]
        for (q, _), ends, more in zip(asked, per_item, added, strict=True)
    ]
    flat = [(cq, kg) for cqs, (_, kg) in zip(boxes, asked, strict=True) for cq in cqs]
    caps = map_in_threads(lambda item: static_cap_or_empty_kg(item[0]), flat)
    under, at = [], 0
    for cqs, (_, kg) in zip(boxes, asked, strict=True):
        under.append(all(kg <= cap for cap in caps[at : at + len(cqs)]))
        at += len(cqs)
    todo = [
        (cq, kg) for ok, cqs, (_, kg) in zip(under, boxes, asked, strict=True) if ok for cq in cqs
    ]
    probes = iter(checks_in_batches(todo))
    out = []
    for ok, cqs in zip(under, boxes, strict=True):
        kept = [next(probes).permitted for _ in cqs] if ok else [False]
        out.append((all(kept), len(cqs) if ok else 0))
    return out


def _with_stop_moments(q: LiftQuery, box: list[EnvelopeCase]) -> list[EnvelopeCase]:
    """An emergency stop asked at the worst moment: every case with the motion unbraked and
    braked at each candidate moment (model/emergency.py), so the answer is never above the
    motion without the stop."""
    op = worst_stop_asked(q)
    if op is None:
        return box
    prof = profiles((replace(op, emergency_stop=None),), q.config.crane)[0]
    worst = None
    if isinstance(op, Slewing):
        limits, _ = static_limits_of(case_query(q, box[0]), refine=False)
        worst = abs(math.radians(limits.lift_off_slew_deg - q.slew_start_deg))
    moments = stop_candidates_s(prof, worst)
    return [
        replace(c, label=f"{c.label}, emergency stop at {t:g} s", emergency_stop_s=t)
        for c in box
        for t in moments
    ] + box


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
    free_box, _, least = _least_over_box(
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
