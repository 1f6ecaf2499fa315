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
from model.case_labels import DYNAMIC_ONLY, GRID, OUTRIGGER
from model.cover import BoxMinimum, covered_again
from model.errors import IntegrationError
from model.ledger import CaseKey, Ledger, case_key
from model.twins import MASS_TWIN, covered_with_twins, twins_of
from model.types import EnvelopeCase, LiftQuery

Place = tuple[str, int, str]  # where a margin is least (model.probe.Probe.least_at)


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
    return covered_with_twins(q, box, queries, least, ledger, case, changes, tried, costs)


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
        box, queries, least = covered_with_twins(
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
    box, queries, least = covered_with_twins(
        q, box, queries, least, ledger, case, changes, tried, costs
    )
    return with_twins_confirmed(q, box, queries, least, ledger)


def with_other_supports_confirmed(
    q: LiftQuery,
    box: list[EnvelopeCase],
    queries: list[LiftQuery],
    least: BoxMinimum,
    ledger: Ledger,
) -> tuple[list[EnvelopeCase], list[LiftQuery], BoxMinimum]:
    """For each place where the margin is least at some case of the box at the answer
    (Probe.least_at: the limit, the support and whether in the motion, the hold or at a pad's
    peak), the case that keeps the answer with the least margin there, confirmed as the
    governing case is (_value_changes) unless it is the governing case or was confirmed here
    already; a worse value adds that case with it, and the box is covered again from the
    answer; where such a case then governs it is confirmed in turn (with_twins_confirmed). The
    least margin first, at the answer as it stands when its turn comes, at most
    MAX_OTHER_CONFIRMATIONS cases.

    How a value with no static effect moves a margin depends on which support it is, on what
    lowers it there and on the case: band audits found the governing case (seed 410, query 70:
    a 138 deg slew at 0.218 rad/s with 1.5 s ramps at 11.3 m on the 16.2 m boom, soft ground
    with mats; S2 least, during the motion, at a twist of -2e-3 rad) answering 790.5 kg with the
    slewing drive's stiff end worst and its margin falling steadily towards it, while at the
    twist of +2e-3 (S1 least, in the hold, kept with 378 N) a dip from 3.9e7 to 5e7 N m/rad
    lifted S1 in the hold by up to 93 N; and (seed 412, query 81: ground ranges, 2986.6 kg)
    the governing ground corner kept with 37.2 N, S2 least in the hold, nothing of the slewing
    drive's band worse there, while at another corner's twin, kept with 11.6 N at the same
    place, the drive anywhere from 2.1e7 N m/rad up lifted S2 in the hold by up to 163 N."""
    done: set[CaseKey] = set()
    for _ in range(MAX_OTHER_CONFIRMATIONS):
        answer_kg = least.answer.max_load_kg
        if answer_kg <= 0.0:
            break
        done.add(case_key(box[least.case]))  # confirmed with the answer's own search
        k = least_unconfirmed_at_a_place(box, ledger, answer_kg, done)
        if k is None:
            break
        case = box[k]
        done.add(case_key(case))
        changes, tried, costs = _value_changes(q, case, answer_kg, ledger)
        known = {case_key(c) for c in box}  # a change it shares with a case confirmed before
        stem = case.label.removesuffix(MASS_TWIN)
        changes = [c for c in changes if case_key(twins_of(case, stem, [c])[0]) not in known]
        if not changes:
            least = replace(least, simulations=least.simulations + tried)
            continue
        box, queries, least = covered_with_twins(
            q, box, queries, least, ledger, case, changes, tried, costs
        )
        box, queries, least = with_twins_confirmed(q, box, queries, least, ledger)
    return box, queries, least


def least_unconfirmed_at_a_place(
    box: list[EnvelopeCase], ledger: Ledger, answer_kg: float, done: set[CaseKey]
) -> int | None:
    """Per place, the case kept at the answer with the least margin there; of those not done
    (by case_key), the index of the one with the least margin; None: every place's is done."""
    places: dict[Place, tuple[float, int]] = {}
    for k, case in enumerate(box):
        check = ledger.get(case, answer_kg)
        if check is None or not check.permitted or check.margin_n is None:
            continue
        at = check.least_at
        if at is None:
            continue
        if at not in places or check.margin_n < places[at][0]:
            places[at] = (check.margin_n, k)
    open_ = [(m, k) for m, k in places.values() if case_key(box[k]) not in done]
    return min(open_)[1] if open_ else None


# At most this many cases are confirmed so (one per place: four supports, each lifting in the
# motion or in the hold, or its pad at its peak; and again where a place's least case changes
# as twins join the box)
MAX_OTHER_CONFIRMATIONS = 12


def _sibling(case: EnvelopeCase, other: EnvelopeCase) -> bool:
    """Whether two cases differ only in values with no static effect (the same statics: the box
    taken again with other drive ends, model.search)."""
    if case_key(replace(case, parameters={})) != case_key(replace(other, parameters={})):
        return False
    names = set(case.parameters) | set(other.parameters)
    return all(
        case.parameters.get(n) == other.parameters.get(n) for n in names if n not in DYNAMIC_ONLY
    )


def dynamic_of(case: EnvelopeCase) -> dict[str, float]:
    """A case's values with no static effect."""
    return {n: v for n, v in case.parameters.items() if n in DYNAMIC_ONLY}


__all__ = [
    "MASS_TWIN",
    "dynamic_of",
    "with_mass_ends_confirmed",
    "with_other_supports_confirmed",
    "with_sibling_confirmed",
    "with_twins_confirmed",
]
