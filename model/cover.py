"""The answer simulated at every case of an uncertainty box (step 3 of model/search.py).

The answer of the first case searched is simulated at every other case of the box, in stages
of growing size, the statically worst first; a case where a support lifts or a pad breaks its
bearing is searched in turn (model/bracket.py) and the lower answer kept, until the final answer
has been simulated at every case and kept every limit there. A box grown by the confirmations
(model/confirm.py) is covered again from the answer it had: the checks of its first cases stand
(model/ledger.py).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace

from model.bracket import Probe, search_case_checked
from model.errors import IntegrationError
from model.ledger import Ledger
from model.parallel import map_in_threads
from model.types import CaseAnswer, EnvelopeCase, LiftQuery, MaxLoadAnswer


@dataclass(frozen=True)
class BoxMinimum:
    """The least answer over a box and how it was found (model.box_minimum.least_over_box)."""

    answer: MaxLoadAnswer
    case: int  # the governing case's index in the box
    simulations: int
    table: list[CaseAnswer]
    screens: list[float]  # each case's static screen, kg
    # case index -> its check at the answer that kept every limit (the governing case's too,
    # where its search's lower end is the answer)
    kept: dict[int, Probe]


FIRST_STAGE_CHECKS = 8  # two batches of four lanes on two threads: one simulation's time
STAGE_GROWTH = 4


def _stages(cases: int) -> int:
    """How many stages of cover_box's checks cover this many cases at one answer."""
    stages, covered = 1, FIRST_STAGE_CHECKS
    while covered < cases:
        covered += FIRST_STAGE_CHECKS * STAGE_GROWTH**stages
        stages += 1
    return stages


def cover_box(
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


def covered_again(
    both: list[EnvelopeCase],
    queries: list[LiftQuery],
    screens: list[float],
    least: BoxMinimum,
    ledger: Ledger,
    tried: int,
) -> tuple[list[EnvelopeCase], list[LiftQuery], BoxMinimum]:
    """A box covered at least's answer (its first cases) with more cases after them, covered
    again from that answer: the first cases' checks (in the ledger) and rows stand while it
    does; the others worst first by their screens (tried: simulations run since, not counted
    in least)."""
    rest = sorted((k for k in range(len(both)) if k != least.case), key=lambda k: screens[k])
    best, best_k, simulations, table, kept = cover_box(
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
    return both, queries, BoxMinimum(best, best_k, spent + simulations, table, screens, kept)


__all__ = ["BoxMinimum", "cover_box", "covered_again"]
