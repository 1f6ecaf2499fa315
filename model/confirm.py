"""Values the statics cannot choose, confirmed by simulation at a case (model/search.py).

The envelope takes each banded value at the end a static sign says is worse (model/envelope.py).
The values with no static effect (damping, the slewing drive's stiffness) have no sign, and for
the masses and centres of gravity the governing support and moment come with the motion. So at
the first searched case and at the governing case each is simulated at the answer at its other
end (model/band_trials.py: worse_ends) or, where the margin need not be monotone in the value,
also inside its band (worse_values: the middle, or the frequency steps of model/band_points.py,
and a closer look at the worst); a value that lowers the margin by more than half the
integration allowance makes a case of its own (its label ends MASS_TWIN), and the box is covered
again with it (model/cover.py). Where such a case governs, it is confirmed in turn at its own
answer (with_twins_confirmed), with the values next to those it took inside a band: a dip moves
with the load.
"""

from __future__ import annotations

from dataclasses import replace

from model.band_trials import worse_values
from model.bracket import Probe, case_screen_kg
from model.cover import BoxMinimum, covered_again
from model.envelope import DYNAMIC_ONLY, GRID, OUTRIGGER, case_query, label_words, names_value
from model.errors import IntegrationError
from model.ledger import Ledger, case_key
from model.probe import integration_allowance_n
from model.types import EnvelopeCase, LiftQuery

MASS_TWIN = " (confirmed worse in the motion)"  # the label's ending of such a case


def with_mass_ends_confirmed(
    q: LiftQuery,
    box: list[EnvelopeCase],
    queries: list[LiftQuery],
    least: BoxMinimum,
    ledger: Ledger,
    covered: bool = True,
) -> tuple[list[EnvelopeCase], list[LiftQuery], BoxMinimum]:
    """The ends of the masses and centres of gravity were chosen by a static sign, for the
    support that lifts first or the pad with the least room, at its static worst pose
    (model.envelope), but the governing support and moment come with the motion. Two random
    searches found the sign wrong: a fast slew answered 5684.8 kg, governed by S0 in the hold
    while the statics chose the ends for S2 (the carrier's centre of gravity and the boom's
    mass moved to their nominal values lowered S0's margin by 1.06 kN); a slew with a luff,
    bearing-governed, where the counterweight's other end overloaded S3 by 74 N. At the
    governing case each is tried alone at the answer (one batch, worse_values); where one
    lowers the margin by more than half the integration allowance, that case with the worse
    value (its twin) joins the box, and the box is covered again from the answer: a twin tried
    alone stands on its trial, any other is simulated at the answer and, where a support
    lifts, searched (the box's checks stand while the answer does).

    covered: whether least's box was covered at its answer already; if not (the confirmation
    before the cover: CONFIRM_BEFORE_COVER_CASES), it is covered here with or without twins."""
    case = box[least.case]
    changes, tried, costs = _value_changes(q, case, least.answer.max_load_kg, ledger)
    if not changes and covered:
        return box, queries, replace(least, simulations=least.simulations + tried)
    if not changes:
        return covered_again(box, queries, least.screens, least, ledger, tried)
    return _covered_with_twins(q, box, queries, least, ledger, case, changes, tried, costs)


def _value_changes(
    q: LiftQuery, case: EnvelopeCase, load_kg: float, ledger: Ledger
) -> tuple[list[dict[str, float]], int, dict[str, float]]:
    """The case's banded values tried at load_kg (worse_values): the changes to add as twins,
    each worse value alone and, where there are several, all of them together (each at its
    first value: its worst simulated one; a frequency moved by one value shifts where another's
    dip lies, so together is not always worse), the simulations run and what each value cost
    at its least sampled point (N; negative where it only raised the margin)."""
    bands = q.config.crane.bands
    # every banded value but k_tor's and the twist's (their ends and k_tor's nominal are cases of
    # their own, and the twist is a preload): the masses, the outriggers' stiffness (its ends are
    # cases, its middle is not) and the values with no static effect, the damping too. Their
    # ends were confirmed one at a time (worse_ends) at another case: a band audit found the
    # governing case with the slewing drive at 1.5e7 and the drive damping at 0.2, each worse
    # alone at the case before, while with the damping at 0.1 and the drive at 1.5e7 S2 lifted
    # in the hold by 196 N (seed 291, query 93); and with the slewing drive at 3.11e7 (kept,
    # 14 N) and the damping at 0.2 (kept, 99.6 N) together, by 34 N (query 62)
    names = [n for n in case.parameters if n in bands and (n not in GRID or n == OUTRIGGER)]
    alone, tried, costs = worse_values(q, case, load_kg, names, ledger)
    ledger.note_costs(costs)
    together: dict[str, float] = {}
    for change in alone:
        if len(change) == 1:
            for n, v in change.items():
                together.setdefault(n, v)
    changes = alone + ([together] if len(together) > 1 and together not in alone else [])
    return changes, tried, costs


MAX_NEW_CASE_ROUNDS = 4


def with_twins_confirmed(
    q: LiftQuery,
    box: list[EnvelopeCase],
    queries: list[LiftQuery],
    least: BoxMinimum,
    ledger: Ledger,
) -> tuple[list[EnvelopeCase], list[LiftQuery], BoxMinimum]:
    """Where a case a confirmation added (MASS_TWIN) governs, it is confirmed at its own answer
    as the case it came from was at its: every banded value, those with no static effect too, at
    its other end (both ends, for a value it took inside its band), inside its band and next to
    a value it took inside (_value_changes), in one batch. Its changed values move the
    frequencies and the pads' loads, and its answer is lower than the load the values were
    tried at, and a dip moves with the load. A worse value adds that case with it (a new case
    again), and the box is covered again from the answer; where that case lowers the answer, it
    is confirmed in turn (at most MAX_NEW_CASE_ROUNDS rounds, else an error: never an answer).

    What random searches and band audits found before each step was there: the case with the
    outriggers' stiff end governing at 6973.4 kg with the drive damping at 0.1, while at 0.2 S1
    lifts in the hold by 199 N (seed 181, query 464); the slewing drive sampled inside its band
    only at the first case, with the drive damping at 0.1, where the case that governed took
    0.2 and a dip from 1.6e7 to 3.1e7 N m/rad left a pad 61.1 N over its bearing (seed 234,
    query 36); a cusp found at 2.149e7 N m/rad at 1550.2 kg that lies at 2.225e7 at the answer
    of the case with it, 1469.9 kg, lifting S2 in the hold by 13.3 N (seed 234, query 18); and
    the two mass ends together governing for the pads at 4403.0 kg, 17 % below the load at
    which the values had been tried, where the outriggers' other end left a pad 21.8 N over its
    bearing (seed 251, query 144). And a first batch of the drives' ends alone, whose worse end
    skipped the rest, let a dip inside the slewing drive's band pass: the end's twin kept the
    answer, and at the governing twin 2.836e7 N m/rad left a pad 36.2 N over its bearing (seed
    282, query 103)."""
    for _ in range(MAX_NEW_CASE_ROUNDS):
        case = box[least.case]
        if least.answer.max_load_kg <= 0.0 or not case.label.endswith(MASS_TWIN):
            return box, queries, least
        changes, tried, costs = _value_changes(q, case, least.answer.max_load_kg, ledger)
        if not changes:
            return box, queries, replace(least, simulations=least.simulations + tried)
        known = len(box)
        box, queries, least = _covered_with_twins(
            q, box, queries, least, ledger, case, changes, tried, costs
        )
        if least.case < known:  # the new cases kept the answer
            return box, queries, least
    raise IntegrationError(
        -2, "the envelope's confirmations did not settle on a governing case: no answer", 0.0
    )


def with_sibling_confirmed(
    q: LiftQuery,
    box: list[EnvelopeCase],
    queries: list[LiftQuery],
    least: BoxMinimum,
    ledger: Ledger,
) -> tuple[list[EnvelopeCase], list[LiftQuery], BoxMinimum]:
    """The governing case's sibling (the same statics, other values with no static effect: the
    box taken again with other drive ends) that keeps the answer with the least margin
    confirmed at the answer as the governing case is (_value_changes: every banded value
    at its other end(s) and inside its band, the worse ones together); a worse value adds that
    case with it, and the box is covered again from the answer; where such a case then governs
    it is confirmed in turn (with_twins_confirmed).

    The values are confirmed where they were found (the first case, the governing case and its
    twins), but what a mass does through the motion depends on the drives: a combinations audit
    of the next case (seed 302, query 21: an 85 deg slew at 0.147 rad/s with 0.39 s ramps at
    10.04 m on the 18.79 m boom) found the governing case (the slewing drive at 1.5e7 N m/rad)
    answering 2554.9 kg, no mass's other end worse there, while at its sibling with the drive at
    6e7 (kept with 244.7 N) the middle boom section's mass fraction at 0.36 lifted S0 in the hold
    by 868 N, and that case answers 2493.4 kg (2.5 % lower)."""
    answer_kg = least.answer.max_load_kg
    if answer_kg <= 0.0 or len(box) < 2:
        return box, queries, least
    governing = box[least.case]
    margins = {
        k: check.margin_n
        for k, case in enumerate(box)
        if k != least.case
        and _sibling(case, governing)
        and (check := ledger.get(case, answer_kg)) is not None
        and check.permitted
        and check.margin_n is not None
    }
    if not margins:
        return box, queries, least
    nearest = min(margins, key=lambda k: margins[k])
    case = box[nearest]
    changes, tried, costs = _value_changes(q, case, answer_kg, ledger)
    if not changes:
        return box, queries, replace(least, simulations=least.simulations + tried)
    box, queries, least = _covered_with_twins(
        q, box, queries, least, ledger, case, changes, tried, costs
    )
    return with_twins_confirmed(q, box, queries, least, ledger)


def _sibling(case: EnvelopeCase, other: EnvelopeCase) -> bool:
    """Whether two cases differ only in values with no static effect (the same statics: the box
    taken again with other drive ends, model.search)."""
    if case_key(replace(case, parameters={})) != case_key(replace(other, parameters={})):
        return False
    names = set(case.parameters) | set(other.parameters)
    return all(
        case.parameters.get(n) == other.parameters.get(n) for n in names if n not in DYNAMIC_ONLY
    )


def _covered_with_twins(
    q: LiftQuery,
    box: list[EnvelopeCase],
    queries: list[LiftQuery],
    least: BoxMinimum,
    ledger: Ledger,
    base: EnvelopeCase,
    changes: list[dict[str, float]],
    tried: int,
    costs: dict[str, float],
) -> tuple[list[EnvelopeCase], list[LiftQuery], BoxMinimum]:
    """The box with the base case's twins (the governing case's, or its sibling's: one per
    change, labelled as the base without MASS_TWIN, with the changed values and MASS_TWIN)
    added, covered again from the answer (tried: the simulations the confirmation ran), the
    twins that do not govern then tried in turn in the values that lowered, or nearly lowered,
    the base case's margin (costs, each value's there: _beside_twins_confirmed), and the changes
    taken by the box's other cases that keep the answer with little margin
    (_near_cases_with_changes)."""
    known = len(box)
    twins = _twins(base, base.label.removesuffix(MASS_TWIN), changes)
    box, queries, least = _with_cases(q, box, queries, least, ledger, twins, tried)
    box, queries, least = _beside_twins_confirmed(
        q, box, queries, least, ledger, base, known, costs
    )
    return _near_cases_with_changes(q, box, queries, least, ledger, changes, costs)


def _near_cases_with_changes(
    q: LiftQuery,
    box: list[EnvelopeCase],
    queries: list[LiftQuery],
    least: BoxMinimum,
    ledger: Ledger,
    changes: list[dict[str, float]],
    costs: dict[str, float],
) -> tuple[list[EnvelopeCase], list[LiftQuery], BoxMinimum]:
    """Each change a confirmation found worse at a case (a twin's values) taken by every other
    case of the box that keeps the answer with less margin than it could cost there
    (BESIDE_COST_FACTOR times its cost at that case, the sum of its values' costs, less half
    the allowance: _far), as a twin of that case; the box is covered again from the answer, and
    a twin that then governs is confirmed in full (with_twins_confirmed).

    A value's dip lies where the motion puts it, so much the same at every case of a box, while
    the case it shows at first is only the one the confirmations looked at: a band audit (seed
    401, query 204: a 20.5 deg slew at 0.204 rad/s on ground given as ranges, 7.5 m on the 13.4
    m boom) found the governing ground corner's twin with the slewing drive at 4.57e7 N m/rad
    (102 N below the drive at 6e7) kept 3982.6 kg, while at another ground corner, kept there
    with 29.1 N and never tried inside the drive's band, 4.3e7-4.9e7 N m/rad lifted S3 in the
    hold by up to 65.2 N."""
    answer_kg = least.answer.max_load_kg
    if answer_kg <= 0.0 or not changes:
        return box, queries, least
    seen, fresh = {case_key(c) for c in box}, []
    for k, case in enumerate(box):
        if k == least.case:
            continue
        check = ledger.get(case, answer_kg)
        for change in changes:
            if not all(n in case.parameters for n in change):
                continue
            if _far(check, sum(max(0.0, costs.get(n, 0.0)) for n in change)):
                continue
            twin = _twins(case, case.label.removesuffix(MASS_TWIN), [change])[0]
            if case_key(twin) not in seen:
                seen.add(case_key(twin))
                fresh.append(twin)
    if not fresh:
        return box, queries, least
    return _with_cases(q, box, queries, least, ledger, fresh, 0)


def _twins(case: EnvelopeCase, stem: str, changes: list[dict[str, float]]) -> list[EnvelopeCase]:
    """The case with each change (labelled stem, the changed values and MASS_TWIN)."""
    return [
        replace(case, label=_twin_label(stem, c), parameters={**case.parameters, **c})
        for c in changes
    ]


def _with_cases(
    q: LiftQuery,
    box: list[EnvelopeCase],
    queries: list[LiftQuery],
    least: BoxMinimum,
    ledger: Ledger,
    cases: list[EnvelopeCase],
    tried: int,
) -> tuple[list[EnvelopeCase], list[LiftQuery], BoxMinimum]:
    """The box with cases added, covered again from the answer."""
    both, both_queries = [*box, *cases], [*queries, *(case_query(q, c) for c in cases)]
    screens = [*least.screens, *(case_screen_kg(cq) for cq in both_queries[len(box) :])]
    return covered_again(both, both_queries, screens, least, ledger, tried)


def _beside_twins_confirmed(
    q: LiftQuery,
    box: list[EnvelopeCase],
    queries: list[LiftQuery],
    least: BoxMinimum,
    ledger: Ledger,
    base: EnvelopeCase,
    first_new: int,
    costs: dict[str, float],
) -> tuple[list[EnvelopeCase], list[LiftQuery], BoxMinimum]:
    """Each twin added (box[first_new:]) that does not govern, tried at the answer in the
    values that lowered the margin of the case it came from (base; costs: each value's cost
    there, worse_values) or came within BESIDE_COST_FACTOR times the twin's own loss of margin
    against it of lowering it (worse_values: their other ends, inside their bands, a closer look
    at the worst); a worse value adds that twin with it (a twin of the twin), and the box is
    covered again from the answer, and each twin of a twin is tried in turn the same way
    against the twin it came from (BESIDE_ROUNDS rounds). A governing twin is confirmed in full
    instead (with_twins_confirmed).

    A twin keeps the answer with less margin than the case it came from (it is a twin because
    its value cost more than half the allowance there), and a value it changed moves where
    another value's dip lies: a combinations audit found the governing case of a slew on
    ground ranges (seed 301, query 236: 3024.5 kg) kept with 38.8 N, its twin with the boom's
    damping at 0.005 s with 23.8 N, and that twin with the slewing drive at 2.836e7 N m/rad
    (26.5 N the worst of the drive's band at the governing case, at 1.5e7) lifted S1 in the
    hold by 13.5 N, with the drive damping at 0.1 as well by 38.6 N. And a dip can deepen at
    the twin where it did not lower the margin at its origin: a band audit (seed 401, query 304:
    2342.2 kg) found the outriggers' stiffness at 2.1e7 N/m 12.5 N above the governing case's
    margin (42.6 N), while at a twin beside it, kept with 15.0 N, 34 N below it (S1, -19.1 N);
    and a twin of a twin (seed 402, query 289: 3321.0 kg, the boom's mass at 3299 kg, the
    slewing drive at 3.96e7 N m/rad, from a twin's values together), never tried itself, lifted
    S1 in the hold by 33.0 N with the boom's mass at its end 3360 kg."""
    pending = [(k, base, costs) for k in range(first_new, len(box))]
    tried = 0
    for _ in range(BESIDE_ROUNDS):
        answer_kg = least.answer.max_load_kg
        if answer_kg <= 0.0 or not pending:
            break
        added: list[tuple[EnvelopeCase, EnvelopeCase, dict[str, float]]] = []
        for k, origin, origin_costs in pending:
            twin = box[k]
            check = ledger.get(twin, answer_kg)
            # the ledger has noted every cost seen so far, origin_costs among them
            if k == least.case or _far(check, ledger.largest_cost_n):
                continue
            slack = BESIDE_COST_FACTOR * _loss(ledger.get(origin, answer_kg), check)
            names = [n for n, c in origin_costs.items() if n in twin.parameters and c > -slack]
            if not names:
                continue
            changes, run, seen_costs = worse_values(q, twin, answer_kg, names, ledger)
            ledger.note_costs(seen_costs)
            tried += run
            stem = twin.label.removesuffix(MASS_TWIN)
            added += [(c, twin, seen_costs) for c in _twins(twin, stem, changes)]
        seen, fresh = {case_key(c) for c in box}, []  # a twin's twin can be in the box already
        for case, origin, origin_costs in added:
            if case_key(case) not in seen:
                seen.add(case_key(case))
                fresh.append((case, origin, origin_costs))
        if not fresh:
            break
        known = len(box)
        box, queries, least = _with_cases(
            q, box, queries, least, ledger, [c for c, _, _ in fresh], tried
        )
        tried = 0
        # a twin of a twin keeps the answer with less margin still: the one with the least is
        # tried in turn the same way (all of them: 12,653 simulations on seed 401's query 304)
        pending = _least_margin_first(box, ledger, least, known, fresh)
    return box, queries, replace(least, simulations=least.simulations + tried)


def _least_margin_first(
    box: list[EnvelopeCase],
    ledger: Ledger,
    least: BoxMinimum,
    known: int,
    fresh: list[tuple[EnvelopeCase, EnvelopeCase, dict[str, float]]],
) -> list[tuple[int, EnvelopeCase, dict[str, float]]]:
    """Of the twins just added (box[known:], with their origins and costs), the one that keeps
    the answer with the least margin (none where none was checked there)."""
    answer_kg = least.answer.max_load_kg
    margins = {
        i: check.margin_n
        for i in range(len(fresh))
        if (check := ledger.get(box[known + i], answer_kg)) is not None
        and check.margin_n is not None
    }
    if not margins:
        return []
    i = min(margins, key=lambda j: margins[j])
    return [(known + i, fresh[i][1], fresh[i][2])]


# Rounds of twins beside tried in turn (a twin of a twin, ...); what the last round adds is
# covered at the answer but not tried in turn
BESIDE_ROUNDS = 3


def _twin_label(stem: str, change: dict[str, float]) -> str:
    """stem with the changed values (a value stem names already: its new one) and MASS_TWIN."""
    kept = [p for p in stem.split(", ") if not any(names_value(p, n) for n in change)]
    return ", ".join([*kept, *(label_words(n, v) for n, v in change.items())]) + MASS_TWIN


# A twin is tried in turn where its margin at the answer is below this many times the largest
# cost of a value at the case it came from or any case confirmed before in the query, plus half
# the allowance: measured, the costs at a twin were up to 1.4 times those at its origin (seed
# 301, query 236: 37.2 N against 26.5 N), and up to 6 times (seed 402, query 217: the slewing
# drive's end 6e7 N m/rad cost a twin with the boom's mass at 3040 kg 117 N where its origin's
# largest cost was 19 N), within 2 times the first case's largest, 61 N
BESIDE_COST_FACTOR = 2.0


def _loss(origin: Probe | None, twin: Probe | None) -> float:
    """How much less margin the twin keeps than the case it came from at the same load, N (0
    where either was not checked there)."""
    if origin is None or twin is None or origin.margin_n is None or twin.margin_n is None:
        return 0.0
    return max(0.0, origin.margin_n - twin.margin_n)


def _far(check: Probe | None, cost_n: float) -> bool:
    """Whether a case's check at the answer keeps so much margin that no value change costing
    BESIDE_COST_FACTOR times cost_n (N) brings it below minus half the allowance; never for a
    case not checked there, or not kept."""
    if check is None or not check.permitted or check.margin_n is None or check.result is None:
        return False
    reach = BESIDE_COST_FACTOR * max(0.0, cost_n)
    return check.margin_n - reach > -0.5 * integration_allowance_n(check.result)


def dynamic_of(case: EnvelopeCase) -> dict[str, float]:
    """A case's values with no static effect."""
    return {n: v for n, v in case.parameters.items() if n in DYNAMIC_ONLY}


__all__ = [
    "MASS_TWIN",
    "dynamic_of",
    "with_mass_ends_confirmed",
    "with_sibling_confirmed",
    "with_twins_confirmed",
]
