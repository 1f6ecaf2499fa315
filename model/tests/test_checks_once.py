"""No check is run twice in one query (model/search.py): a case's check at a load is the same
simulation in any batch (the integrator's lanes are independent), so a check run before, a
trial of the confirmations or a search's own lower end stands for it (docs/model.md 8.2).

The simulations of whole envelope queries are recorded where they are run (model.probe's
probe_many, called by the bracket search and the ledger): no (parameter set, ground, operations,
load) is simulated twice. Fails on the envelope before session 14, which simulated the
governing case's answer again for its confirmations and the twins' trials again in their
searches."""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from typing import Any

import pytest

import model.box_minimum as box_minimum
import model.bracket as bracket
import model.ledger as ledger
import model.search as search
from benchmarks.bench_search import README
from model.confirm import MASS_TWIN
from model.envelope import case_query
from model.probe import Probe, probe_many
from model.types import LiftQuery

Key = tuple[Any, ...]


def _key(q: LiftQuery, load_kg: float) -> Key:
    crane = q.config.crane
    return (
        q.config.compressibility_mn_per_m3,
        tuple(sorted(crane.values.items())),
        repr(q.operations),
        q.bearing_limit,
        q.slew_start_deg,
        load_kg,
    )


@pytest.fixture
def simulated(monkeypatch: pytest.MonkeyPatch) -> Counter[Key]:
    seen: Counter[Key] = Counter()

    def recording(
        items: Sequence[tuple[LiftQuery, float]], stop_at_liftoff: bool | Sequence[bool] = False
    ) -> list[Probe]:
        seen.update(_key(q, kg) for q, kg in items)
        return probe_many(items, stop_at_liftoff)

    monkeypatch.setattr(ledger, "probe_many", recording)
    monkeypatch.setattr(bracket, "probe_many", recording)
    return seen


def test_the_readme_example_simulates_no_check_twice(simulated: Counter[Key]) -> None:
    """The README example takes the worse drive ends at its first case and adds a case with
    the slewing drive inside its band (a parabola's vertex): every path that hands checks on."""
    a = search.max_load(README)
    assert any(row.case.label.endswith(MASS_TWIN) for row in a.cases)
    twice = {k: n for k, n in simulated.items() if n > 1}
    assert twice == {}
    assert sum(simulated.values()) == a.simulations  # every simulation counted, once


def test_confirming_the_masses_before_the_cover_saves_the_cover_at_the_higher_answer(
    simulated: Counter[Key], monkeypatch: pytest.MonkeyPatch
) -> None:
    """The README example's twin (the slewing drive inside its band) lowers the answer; with
    the masses confirmed at the first case before the cover (as boxes of ground ranges are),
    the box is covered once, at the lower answer: the same answer and governing case, fewer
    simulations, none twice, every one counted."""
    after = search.max_load(README, with_nominal=False)
    simulated.clear()
    monkeypatch.setattr(box_minimum, "CONFIRM_BEFORE_COVER_CASES", 1)
    first = search.max_load(README, with_nominal=False)
    assert first.max_load_kg == after.max_load_kg
    assert first.governing_case == after.governing_case
    assert first.governing_case is not None
    assert first.governing_case.label.endswith(MASS_TWIN)
    twice = {k: n for k, n in simulated.items() if n > 1}
    assert twice == {}
    assert sum(simulated.values()) == first.simulations
    # the cover at the higher answer is what is saved (56 -> 48 simulations: of its 9 checks,
    # one is the confirmation's trial of the slewing drive's other end, run either way)
    assert first.simulations < after.simulations


def test_a_check_stopped_at_a_lift_off_is_run_to_the_end_where_margins_are_ranked() -> None:
    """A check that stopped at a lift-off keeps the least force before the stop, an upper
    bound of the whole run's; where the confirmations rank margins (ledger.checks full), it is
    run again to the end: the same verdict, a margin at most the stopped one, one simulation;
    asked again, it stands."""
    book = ledger.Ledger()
    case = search.box_of(README)[0]
    q = case_query(README, case)
    (stopped,), run = book.checks([(case, q)], 6000.0)
    assert run == 1 and not stopped.permitted and ledger.stopped_at_liftoff(stopped)
    (whole,), run = book.checks([(case, q)], 6000.0, full=True)
    assert run == 1 and not whole.permitted and not ledger.stopped_at_liftoff(whole)
    assert whole.margin_n is not None and stopped.margin_n is not None
    assert whole.margin_n <= stopped.margin_n
    assert whole.result is not None and stopped.result is not None
    assert whole.result.t_final_s > stopped.result.t_final_s
    (again,), run = book.checks([(case, q)], 6000.0, full=True)
    assert run == 0 and again is whole
