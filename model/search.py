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
   drives' ends are confirmed at it in turn.
4. The nominal parameter set is searched at the governing ground for comparison (on a point
   ground, beside steps 1-3 from the start, since the governing ground is known then).

Independent simulations run side by side in threads (model/parallel.py); the answer does not
depend on how many.
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from functools import partial

import numpy as np

from model.bracket import (
    Probe,
    case_screen_kg,
    search_case,
    search_case_checked,
    static_cap_or_empty_kg,
)
from model.emergency import stop_candidates_s
from model.envelope import (
    DYNAMIC_ONLY,
    GRID,
    OUTRIGGER,
    SLEWING_DRIVE,
    case_query,
    cases,
    nominal_case,
    worst_stop_asked,
)
from model.errors import IntegrationError
from model.ledger import Ledger, checks_in_batches
from model.native_job import LANES, run_jobs_now
from model.operations import Slewing, profiles
from model.parallel import map_in_threads, side_by_side
from model.probe import allowable_kpa, integration_allowance_n, peak_support_force_n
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
) -> tuple[list[EnvelopeCase], _BoxMinimum, MaxLoadAnswer, int]:
    """The least answer over the box (steps 1-3 of the module's docstring; the box with the
    cases the confirmations added), with the mat advice where the bearing governs, and the
    simulations run."""
    queries = [case_query(q, c) for c in box]
    box, queries, least = _least_over_box(box, queries, start_kg, q if q.envelope else None)
    best, simulations = least.answer, least.simulations
    if best.limit == "ground-bearing":
        best, more = _with_mat_advice(best, q, box, queries, _dynamic_of(box[least.case]))
        simulations += more
    return box, least, best, simulations


@dataclass(frozen=True)
class _BoxMinimum:
    """The least answer over a box and how it was found (model.search._least_over_box)."""

    answer: MaxLoadAnswer
    case: int  # the governing case's index in the box
    simulations: int
    table: list[CaseAnswer]
    screens: list[float]  # each case's static screen, kg
    # case index -> its check at the answer that kept every limit (the governing case's too,
    # where its search's lower end is the answer)
    kept: dict[int, Probe]


def _least_over_box(
    box: list[EnvelopeCase],
    queries: list[LiftQuery],
    start_kg: float | None,
    q: LiftQuery | None = None,
) -> tuple[list[EnvelopeCase], list[LiftQuery], _BoxMinimum]:
    """Steps 1-3 of the module's docstring (_least_with_dynamic_ends) and, for an envelope, the
    masses' ends confirmed at the governing case (_with_mass_ends_confirmed), with one ledger
    of checks (model/ledger.py: none run twice). Returns the box, its queries, the least."""
    ledger = Ledger()
    first = q is not None and len(box) >= CONFIRM_BEFORE_COVER_CASES
    box, queries, least, confirmed = _least_with_dynamic_ends(
        box, queries, start_kg, ledger, q, confirm_first=first
    )
    if q is None or least.answer.max_load_kg <= 0.0:
        return box, queries, least
    if not confirmed:
        box, queries, least = _with_mass_ends_confirmed(q, box, queries, least, ledger)
    return _with_new_case_ends_confirmed(q, box, queries, least, ledger)


MAX_NEW_CASE_ROUNDS = 4


def _with_new_case_ends_confirmed(
    q: LiftQuery,
    box: list[EnvelopeCase],
    queries: list[LiftQuery],
    least: _BoxMinimum,
    ledger: Ledger,
) -> tuple[list[EnvelopeCase], list[LiftQuery], _BoxMinimum]:
    """Where a case a confirmation added (MASS_TWIN) governs, the values with no static effect
    (damping, the slewing drive) are confirmed at it too, at the answer (_worse_ends, one
    batch): its changed values move the frequencies, and with them which end is worse. A worse
    end adds that case with it (a new case again), and the box is covered again from the
    answer; where that case lowers the answer, its own ends are confirmed in turn (at most
    MAX_NEW_CASE_ROUNDS rounds, else an error: never an answer). A random search (seed 181,
    query 464: a slew with a luff over a ground range) found the case with the outriggers'
    stiff end governing at 6973.4 kg with the drive damping at 0.1 (the first case's worse
    end), while at 0.2 S1 lifts in the hold by 199 N: the first case, with the soft
    outriggers, had found 0.2 no worse."""
    for _ in range(MAX_NEW_CASE_ROUNDS):
        case = box[least.case]
        if least.answer.max_load_kg <= 0.0 or not case.label.endswith(MASS_TWIN):
            return box, queries, least
        answer_kg = least.answer.max_load_kg
        worse, tried = _worse_ends(q, case, answer_kg, list(_dynamic_of(case)), ledger)
        if not worse:
            return box, queries, replace(least, simulations=least.simulations + tried)
        stem = case.label.removesuffix(MASS_TWIN)
        changed = ", ".join(f"{n} {v:.4g}" for n, v in worse.items())
        new = replace(
            case,
            label=f"{stem}, {changed}{MASS_TWIN}",
            parameters={**case.parameters, **worse},
        )
        new_query = case_query(q, new)
        box, queries = [*box, new], [*queries, new_query]
        screens = [*least.screens, case_screen_kg(new_query)]
        box, queries, least = _covered_again(box, queries, screens, least, ledger, tried)
        if least.case != len(box) - 1:  # the new case kept the answer: its ends hold there
            return box, queries, least
    raise IntegrationError(
        -2, "the envelope's confirmations did not settle on a governing case: no answer", 0.0
    )


# Boxes of at least this many cases confirm the masses at the first searched case before the
# cover, not at the governing case after it. Measured on 86 random queries (seeds 151-152): the
# confirmation lowered the answer (its case governs) in 15 % of the ground ranges (boxes of
# 170-341 cases) and 3 % of the point grounds (10-20), another case governed after the cover in
# 30 % and 15 %. Confirming first saves the cover at the higher answer (one simulation per case)
# where the confirmation lowers it, and costs the confirmation again (about 22 simulations)
# where another case governs: worth it above about 44 cases for ground ranges, 110 for points.
CONFIRM_BEFORE_COVER_CASES = 44


MASS_TWIN = " (confirmed worse in the motion)"  # the label's ending of such a case

# Values whose band is also sampled at its quarter points in the confirmation (_worse_values).
# The slewing drive's band spans a factor of 4 in stiffness (2 in the slewing mode's frequency),
# and the margin dips where a stop's transient meets that mode: random searches found dips
# between the end 1.5e7 and the middle 3.75e7 N m/rad that the ends, the middle and the closer
# look missed: 2.53e7 (-6.9 N, within the half allowance) and 2.23e7 (a pad 38.3 N over its
# bearing at the answer: 8.1 kg, 1.2 %, too high; seed 212, query 212).
QUARTER_POINTS = (SLEWING_DRIVE,)


def _with_mass_ends_confirmed(
    q: LiftQuery,
    box: list[EnvelopeCase],
    queries: list[LiftQuery],
    least: _BoxMinimum,
    ledger: Ledger,
    covered: bool = True,
) -> tuple[list[EnvelopeCase], list[LiftQuery], _BoxMinimum]:
    """The ends of the masses and centres of gravity were chosen by a static sign, for the
    support that lifts first or the pad with the least room, at its static worst pose
    (model.envelope), but the governing support and moment come with the motion. Two random
    searches found the sign wrong: a fast slew answered 5684.8 kg, governed by S0 in the hold
    while the statics chose the ends for S2 (the carrier's centre of gravity and the boom's
    mass moved to their nominal values lowered S0's margin by 1.06 kN); a slew with a luff,
    bearing-governed, where the counterweight's other end overloaded S3 by 74 N. At the
    governing case each is tried alone at the answer (one batch, _worse_values); where one
    lowers the margin by more than half the integration allowance, that case with the worse
    value (its twin) joins the box, and the box is covered again from the answer: a twin tried
    alone stands on its trial, any other is simulated at the answer and, where a support
    lifts, searched (the box's checks stand while the answer does).

    covered: whether least's box was covered at its answer already; if not (the confirmation
    before the cover: CONFIRM_BEFORE_COVER_CASES), it is covered here with or without twins."""
    case = box[least.case]
    bands = q.config.crane.bands
    # with them the stiffnesses that move frequencies without a static sign to choose by: the
    # slewing drive's and the outriggers' (their ends are already cases or confirmed; their
    # middles are not); the damping values are confirmed at their ends (above), k_tor has its
    # nominal value as a case and the twist is a preload
    names = [
        n
        for n in case.parameters
        if n in bands and (n not in (*DYNAMIC_ONLY, *GRID) or n in (SLEWING_DRIVE, OUTRIGGER))
    ]
    alone, tried = _worse_values(q, case, least.answer.max_load_kg, names, ledger)
    if not alone and covered:
        return box, queries, replace(least, simulations=least.simulations + tried)
    if not alone:
        return _covered_again(box, queries, least.screens, least, ledger, tried)
    # each worse value alone and, where there are several, all of them together (each at its
    # first value: its worst simulated one): a frequency moved by one value shifts where
    # another's dip lies, so together is not always worse
    together: dict[str, float] = {}
    for change in alone:
        for n, v in change.items():
            together.setdefault(n, v)
    changes = alone + ([together] if len(together) > 1 else [])
    twins = [
        replace(
            case,
            label=case.label
            + ", "
            + ", ".join(f"{n} {v:.4g}" for n, v in change.items())
            + MASS_TWIN,
            parameters={**case.parameters, **change},
        )
        for change in changes
    ]
    both, both_queries = [*box, *twins], [*queries, *(case_query(q, t) for t in twins)]
    screens = [*least.screens, *(case_screen_kg(cq) for cq in both_queries[len(box) :])]
    return _covered_again(both, both_queries, screens, least, ledger, tried)


def _covered_again(
    both: list[EnvelopeCase],
    queries: list[LiftQuery],
    screens: list[float],
    least: _BoxMinimum,
    ledger: Ledger,
    tried: int,
) -> tuple[list[EnvelopeCase], list[LiftQuery], _BoxMinimum]:
    """A box covered at least's answer (its first cases) with more cases after them, covered
    again from that answer: the first cases' checks (in the ledger) and rows stand while it
    does; the others worst first by their screens (tried: simulations run since, not counted
    in least)."""
    rest = sorted((k for k in range(len(both)) if k != least.case), key=lambda k: screens[k])
    best, best_k, simulations, table, kept = _cover_box(
        both,
        queries,
        screens,
        [least.case, *rest],
        least.answer,
        ledger,
        rows=dict(enumerate(least.table)),
    )
    # the cover counts the answer's search again (least's simulations include it)
    spent = least.simulations + tried - least.answer.simulations
    return both, queries, _BoxMinimum(best, best_k, spent + simulations, table, screens, kept)


def _least_with_dynamic_ends(
    box: list[EnvelopeCase],
    queries: list[LiftQuery],
    start_kg: float | None,
    ledger: Ledger,
    q: LiftQuery | None = None,
    confirm_first: bool = False,
) -> tuple[list[EnvelopeCase], list[LiftQuery], _BoxMinimum, bool]:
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
    (_with_mass_ends_confirmed, which covers the box with its twins). Returns the box, its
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
    spent = 0  # simulations _cover_box does not count (it counts best's)
    if q is not None and best.max_load_kg > 0.0:
        first = box[order[0]]
        worse, spent = _worse_ends(q, first, best.max_load_kg, list(_dynamic_of(first)), ledger)
        if worse:  # the same cases (the same statics, screens and order) with the worse ends
            spent += best.simulations  # the search before its case took them
            box = box_of(q, _dynamic_of(first) | worse)
            queries = [case_query(q, c) for c in box]
            best, check = search_case_checked(
                queries[order[0]], start_kg=best.max_load_kg, known=ledger.of(box[order[0]])
            )
            ledger.add(box[order[0]], check)
    base = len(box)
    if q is not None and confirm_first and best.max_load_kg > 0.0:
        searched = _BoxMinimum(best, order[0], spent + best.simulations, [], screens, {})
        box, queries, least = _with_mass_ends_confirmed(
            q, box, queries, searched, ledger, covered=False
        )
        if least.answer.max_load_kg <= 0.0 or least.case == order[0] or least.case >= base:
            return box, queries, least, True  # the first case or its twin governs
    else:
        best, best_k, simulations, table, kept = _cover_box(
            box, queries, screens, order, best, ledger
        )
        least = _BoxMinimum(best, best_k, spent + simulations, table, screens, kept)
        if q is None or best.max_load_kg <= 0.0 or best_k == order[0]:
            return box, queries, least, False
    governing = box[least.case]
    answer_kg = least.answer.max_load_kg
    worse, tried = _worse_ends(q, governing, answer_kg, list(_dynamic_of(governing)), ledger)
    if not worse:
        return box, queries, replace(least, simulations=least.simulations + tried), False
    # the same cases again with the governing case's worse ends, beside the first box (and the
    # first case's twins, where the masses were confirmed there)
    more = box_of(q, _dynamic_of(governing) | worse)
    both, both_queries = box + more, queries + [case_query(q, c) for c in more]
    both_screens = least.screens + screens[:base]
    return *_covered_again(both, both_queries, both_screens, least, ledger, tried), False


def _dynamic_of(case: EnvelopeCase) -> dict[str, float]:
    """A case's values with no static effect."""
    return {n: v for n, v in case.parameters.items() if n in DYNAMIC_ONLY}


def _worse_ends(
    q: LiftQuery, case: EnvelopeCase, load_kg: float, names: list[str], ledger: Ledger
) -> tuple[dict[str, float], int]:
    """Those of the case's banded values (names) whose other end lowers its margin at load_kg
    (each flipped alone, all in one batch, with the case itself; checks in the ledger stand)
    by more than half the integration allowance, and the simulations run.

    Why half: every margin already keeps the integration allowance (model.probe, 2e-4 of the
    largest static support force, ten times the integration's own error) on the safe side, so a
    value whose other end costs less than half of it leaves the exact solution's supports down
    and pads within their bearing there all the same; such values (a slewing drive that only
    holds still while hoisting: a few newtons either way) would otherwise double the box."""
    bands = q.config.crane.bands
    now = {n: case.parameters[n] for n in names}
    other = {n: bands[n][1] if v == bands[n][0] else bands[n][0] for n, v in now.items()}
    flipped = [replace(case, parameters={**case.parameters, n: v}) for n, v in other.items()]
    trial_cases = [case, *flipped]
    (base, *trials), run = ledger.checks([(c, case_query(q, c)) for c in trial_cases], load_kg)
    if base.permitted and base.margin_n is not None and base.result is not None:
        kept = base.margin_n - 0.5 * integration_allowance_n(base.result)
    else:
        kept = math.inf  # not kept at its own answer (cannot happen): every end is worse
    worse = {
        n: v
        for (n, v), trial in zip(other.items(), trials, strict=True)
        if not trial.permitted or trial.margin_n is None or trial.margin_n < kept
    }
    return worse, run


def _worse_values(
    q: LiftQuery, case: EnvelopeCase, load_kg: float, names: list[str], ledger: Ledger
) -> tuple[list[dict[str, float]], int]:
    """Like _worse_ends, for values whose effect through the motion need not be monotone in the
    value: each also at the middle of its band, QUARTER_POINTS also at its quarters (one batch
    with the ends). A mass shifts the frequencies, and what is left swinging after a motion is
    not monotone in a frequency: a slew with a luff kept S1 down in the hold with the boom's
    mass at either end of its band (margins +284 and +23 N at the answer) but not at
    3200-3320 kg (-38 N at 3240). A value whose worst of its margins lowers the margin by more
    than half the integration allowance is looked at closer (_closer): halfway between its
    worst point and each neighbour, one more batch. Returns the changes to try as cases, each
    value alone (its worst simulated value and, where lower, the least of the parabola there:
    a prediction, the case it gives is then simulated), and the simulations run.

    The margins compared are whole runs' (ledger.checks full): a check stopped at a lift-off
    keeps only the least force before the stop, a few newtons below the reserve whatever the
    value, so where several values lift at the load their order was arbitrary (seed 211,
    query 684: the slewing drive at 2.625e7, 3.75e7 and 4.875e7 N m/rad all lifted at 2762.3
    kg, 4.875e7 was taken as the worst, and the answer 2755.3 kg still lifted S1 by 9.3 N at
    2.8e7, the bottom of a dip 1.1e7 N m/rad wide), and where the case's own margin keeps less
    than half the allowance, a stopped trial could pass as no worse."""
    bands = q.config.crane.bands
    now = {n: case.parameters[n] for n in names}
    other = {n: bands[n][1] if v == bands[n][0] else bands[n][0] for n, v in now.items()}
    middle = {n: 0.5 * (bands[n][0] + bands[n][1]) for n in names}
    quarters = [
        (n, bands[n][0] + f * (bands[n][1] - bands[n][0]))
        for n in names
        if n in QUARTER_POINTS
        for f in (0.25, 0.75)
    ]
    asked = [*other.items(), *middle.items(), *quarters]
    trial_cases = [case] + [replace(case, parameters={**case.parameters, n: v}) for n, v in asked]
    items = [(c, case_query(q, c)) for c in trial_cases]
    (base, *trials), run = ledger.checks(items, load_kg, full=True)
    if not (base.permitted and base.margin_n is not None and base.result is not None):
        return [{n: v} for n, v in other.items()], run  # not kept at its own answer (cannot happen)
    kept = base.margin_n - 0.5 * integration_allowance_n(base.result)
    margins: dict[str, dict[float, float]] = {n: {now[n]: base.margin_n} for n in names}
    for (n, v), trial in zip(asked, trials, strict=True):
        margins[n].setdefault(v, _margin(trial))
    points = {n: sorted(m.items()) for n, m in margins.items()}
    worse = [n for n in names if _least(points[n])[1] < kept]
    closer, more = _closer(q, case, load_kg, {n: points[n] for n in worse}, ledger)
    changes: list[dict[str, float]] = []
    for n in worse:
        sampled = min(closer[n], key=lambda p: p[1])
        value, margin = _least(closer[n])
        if sampled[1] < kept and sampled[0] != now[n]:
            changes.append({n: sampled[0]})
        if margin < min(kept, sampled[1]) and value != now[n]:
            changes.append({n: value})
    return changes, run + more


def _least(points: list[tuple[float, float]]) -> tuple[float, float]:
    """(value, margin) of the least of points (ascending), or of the parabola through the
    least and its neighbours where that lies between them and lower."""
    k = min(range(len(points)), key=lambda i: points[i][1])
    value, margin = points[k]
    around = points[max(0, min(k - 1, len(points) - 3)) :][:3]
    vertex = _parabola_minimum(around) if len(around) == 3 else None
    if vertex is not None and vertex[1] < margin:
        value, margin = vertex
    return value, margin


def _closer(
    q: LiftQuery,
    case: EnvelopeCase,
    load_kg: float,
    points: dict[str, list[tuple[float, float]]],
    ledger: Ledger,
) -> tuple[dict[str, list[tuple[float, float]]], int]:
    """Each value's points (ascending) with the margins halfway between its worst point and
    each neighbour added (one batch): a dip between three points is rarely where their
    parabola puts it (a fast long slew: the slewing drive's band sampled at 1.5e7, 3.75e7 and
    6e7 N m/rad gave +637, -10 and +317 N, the parabola's least 4.1e7, the least -126 N at
    2.75e7). Returns them and the simulations run."""
    asked: list[tuple[str, float]] = []
    for n, pts in points.items():
        k = min(range(len(pts)), key=lambda i: pts[i][1])
        asked += [(n, 0.5 * (pts[k][0] + pts[j][0])) for j in (k - 1, k + 1) if 0 <= j < len(pts)]
    cases = [replace(case, parameters={**case.parameters, n: v}) for n, v in asked]
    checks, run = ledger.checks([(c, case_query(q, c)) for c in cases], load_kg, full=True)
    out = {n: list(pts) for n, pts in points.items()}
    for (n, v), check in zip(asked, checks, strict=True):
        out[n].append((v, _margin(check)))
    return {n: sorted(pts) for n, pts in out.items()}, run


def _margin(p: Probe) -> float:
    return -math.inf if p.margin_n is None else p.margin_n


def _parabola_minimum(points: list[tuple[float, float]]) -> tuple[float, float] | None:
    """(x, y) of the least of the parabola through three points (x ascending or not) where it
    opens upwards and its vertex lies strictly between the outer two; None otherwise."""
    if not all(math.isfinite(y) for _, y in points):
        return None
    (x0, y0), (x1, y1), (x2, y2) = sorted(points)
    if not x0 < x1 < x2:
        return None
    a, b, c = np.polyfit([x0, x1, x2], [y0, y1, y2], 2)
    if a <= 0.0:
        return None
    x = -b / (2.0 * a)
    if not x0 < x < x2:
        return None
    return float(x), float(a * x * x + b * x + c)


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


FIRST_STAGE_CHECKS = 8  # two batches of four lanes on two threads: one simulation's time
STAGE_GROWTH = 4


def _stages(cases: int) -> int:
    """How many stages of _cover_box's checks cover this many cases at one answer."""
    stages, covered = 1, FIRST_STAGE_CHECKS
    while covered < cases:
        covered += FIRST_STAGE_CHECKS * STAGE_GROWTH**stages
        stages += 1
    return stages


def _cover_box(
    box: list[EnvelopeCase],
    queries: list[LiftQuery],
    screens: list[float],
    order: list[int],
    best: MaxLoadAnswer,
    ledger: Ledger,
    rows: Mapping[int, CaseAnswer] | None = None,
) -> tuple[MaxLoadAnswer, int, int, list[CaseAnswer], dict[int, Probe]]:
    """Simulate the answer at every case of the box (side by side, model/parallel.py; in
    stages of 8, 32, 128, ... cases, the statically worst first, the last one up to twice as
    large); search each case where a support lifts and keep the lowest answer, until the final
    answer has been simulated at every case and kept every support down (a case shown safe only
    at a higher load is simulated again at the lower answer: the margin is not assumed monotone
    in the load).

    best: the answer of the first case in order, searched. ledger: the query's checks (model/
    ledger.py); one run before at the answer stands, one that broke a limit there is searched
    at once, and each search goes on from its case's checks. rows: the table's rows of cases
    done before (a first cover of this box's first cases at best's answer), which stand with
    their checks and count on.

    Returns the answer, its case's index, the simulations run, the table of cases and, per case
    index, the check at the answer that kept every limit (the governing case's where its
    search's lower end is known)."""
    best_k = order[0]
    simulations = best.simulations
    first_kg = best.max_load_kg
    given = dict(rows or {})  # rows of the first answer's checks, counted there
    done = {best_k: _searched_row(box[best_k], screens[best_k], best, best.simulations)}
    shown_kg = {best_k: best.max_load_kg}  # the load each case was simulated at and kept down
    kept: dict[int, Probe] = {}  # the check behind shown_kg
    # The checks at one answer run in stages of growing size, the statically worst cases
    # first (order): a case that lifts at the answer is most often among them, and its search
    # lowers the answer before the rest of the box was simulated at the higher one only to be
    # simulated again (a mixed-ground slew with a luff: 339 + 339 checks -> 8 + 339). A round
    # that fails lowers the answer to a case searched in it (at most once per case), and the
    # stages start again; without a failure every case is simulated once either way.
    stage = 0
    for _ in range((len(box) + 1) * _stages(len(box))):
        if best.max_load_kg <= 0.0:  # "unstable" already: nothing can lower it
            for k in order:
                if k not in done:
                    done[k] = CaseAnswer(
                        box[k], "not needed: the answer is already zero", screens[k]
                    )
            return best, best_k, simulations, [done[k] for k in range(len(box))], {}
        answer_kg = best.max_load_kg
        # checks run before at this answer stand: a kept one needs no stage, a failed one is
        # searched at once (before any other check at a load it lowers)
        failed = []
        for k in order:
            check = ledger.get(box[k], answer_kg)
            if check is None or shown_kg.get(k) == answer_kg:
                continue
            if not check.permitted:
                failed.append(k)
                continue
            shown_kg[k], kept[k] = answer_kg, check
            counted = answer_kg == first_kg and k in given
            done[k] = _kept_row(box[k], screens[k], given[k] if counted else done.get(k), counted)
        pending = [k for k in order if shown_kg.get(k) != answer_kg and k not in failed]
        own = ledger.get(box[best_k], answer_kg)  # the governing case's: its search's lower end
        if own is not None and own.permitted:
            kept[best_k] = own
        if not failed:
            size = FIRST_STAGE_CHECKS * STAGE_GROWTH**stage
            todo = pending if len(pending) < 2 * size else pending[:size]  # no short last stage
            checks, run = ledger.checks([(box[k], queries[k]) for k in todo], answer_kg)
            simulations += run
            for k, check in zip(todo, checks, strict=True):
                if not check.permitted:
                    failed.append(k)
                    continue
                shown_kg[k], kept[k] = answer_kg, check
                done[k] = _kept_row(box[k], screens[k], done.get(k), counted=False)
            if not failed and len(todo) < len(pending):
                stage += 1
                continue
        if not failed:
            at_answer = {k: p for k, p in kept.items() if shown_kg[k] == answer_kg}
            return best, best_k, simulations, [done[k] for k in range(len(box))], at_answer
        stage = 0
        searches = map_in_threads(
            lambda k: search_case_checked(queries[k], known=ledger.of(box[k])), failed
        )
        for k, (other, its_check) in zip(failed, searches, strict=True):
            ledger.add(box[k], its_check)
            simulations += other.simulations
            so_far = done[k].simulations if k in done else 0
            done[k] = _searched_row(box[k], screens[k], other, so_far + 1 + other.simulations)
            shown_kg[k] = other.max_load_kg
            if other.max_load_kg >= answer_kg:  # it lifted at the answer, its search held more
                raise IntegrationError(
                    -2,
                    f"the support margin is not monotone in the load at {box[k].label}: a "
                    f"support lifts at {answer_kg:.1f} kg, but {other.max_load_kg:.1f} kg was "
                    "kept down; no answer is given",
                    0.0,
                )
            if other.max_load_kg < best.max_load_kg:
                best, best_k = other, k
    raise IntegrationError(-2, "the envelope did not settle on an answer", 0.0)


def _searched_row(case: EnvelopeCase, screen: float, a: MaxLoadAnswer, sims: int) -> CaseAnswer:
    return CaseAnswer(case, "searched", screen, a.max_load_kg, a.limit, sims)


def _kept_row(
    case: EnvelopeCase, screen: float, prior: CaseAnswer | None, counted: bool
) -> CaseAnswer:
    """A case's row once kept at the answer: its prior row with one more simulation (none more
    where that row counted this check already), or a new row."""
    if prior is None:
        return CaseAnswer(case, "kept down at the answer", screen, simulations=1)
    return prior if counted else replace(prior, simulations=prior.simulations + 1)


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


__all__ = ["MASS_TWIN", "box_of", "kept_at_every_case", "max_load"]
