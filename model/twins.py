"""A confirmation's worse values made cases of the box, and the cases beside them tried in turn.

Where a confirmation (model/confirm.py) finds a value that lowers a case's margin at the answer
by more than half the integration allowance, that case with the value (its twin, its label
ending MASS_TWIN) joins the box and the box is covered again from the answer (model/cover.py).
The twins that do not govern are tried in turn in the values that lowered, or nearly lowered,
the margin of the case they came from, and the changes are taken by the other cases of the box
that keep the answer with little margin: a value's dip lies where the motion puts it.
"""

from __future__ import annotations

from dataclasses import replace

from model.band_trials import worse_values
from model.bracket import Probe
from model.case_labels import label_words, names_value
from model.cover import BoxMinimum, covered_again
from model.envelope import case_query
from model.ledger import Ledger, case_key
from model.probe import integration_allowance_n
from model.static_caps import case_screen_kg
from model.types import EnvelopeCase, LiftQuery

MASS_TWIN = " (confirmed worse in the motion)"  # the label's ending of such a case


def covered_with_twins(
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
    twins = twins_of(base, base.label.removesuffix(MASS_TWIN), changes)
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
            twin = twins_of(case, case.label.removesuffix(MASS_TWIN), [change])[0]
            if case_key(twin) not in seen:
                seen.add(case_key(twin))
                fresh.append(twin)
    if not fresh:
        return box, queries, least
    return _with_cases(q, box, queries, least, ledger, fresh, 0)


def twins_of(case: EnvelopeCase, stem: str, changes: list[dict[str, float]]) -> list[EnvelopeCase]:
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
            added += [(c, twin, seen_costs) for c in twins_of(twin, stem, changes)]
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


__all__ = ["BESIDE_COST_FACTOR", "BESIDE_ROUNDS", "MASS_TWIN", "covered_with_twins", "twins_of"]
