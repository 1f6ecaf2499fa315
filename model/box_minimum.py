"""The least answer over an uncertainty box: steps 1-3 of model/search.py.

Screen every case by its static limit, search the worst (model/bracket.py), flip the values with
no static effect there, cover the box at the answer (model/cover.py), and confirm the banded
values by simulation where the answer rests (model/confirm.py), with one ledger of checks per
box (model/ledger.py). Also the box itself (model/envelope.py, with an emergency stop's
candidate moments) and a check of loads at every case of a box (kept_at_every_case).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import replace

from model.band_trials import worse_ends
from model.bracket import search_case_checked
from model.confirm import (
    dynamic_of,
    with_mass_ends_confirmed,
    with_other_supports_confirmed,
    with_sibling_confirmed,
    with_twins_confirmed,
)
from model.cover import BoxMinimum, cover_box, covered_again
from model.emergency import stop_candidates_s
from model.envelope import case_query, cases, worst_stop_asked
from model.ledger import Ledger, checks_in_batches
from model.operations import Slewing, profiles
from model.parallel import map_in_threads
from model.static_caps import case_screen_kg, static_cap_or_empty_kg
from model.static_limits import static_limits_of
from model.types import EnvelopeCase, LiftQuery


def least_over_box(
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
    box, queries, least = with_sibling_confirmed(q, box, queries, least, ledger)
    return with_other_supports_confirmed(q, box, queries, least, ledger)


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


__all__ = ["CONFIRM_BEFORE_COVER_CASES", "box_of", "kept_at_every_case", "least_over_box"]
