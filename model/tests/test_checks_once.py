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

import model.bracket as bracket
import model.ledger as ledger
import model.search as search
from benchmarks.bench_search import README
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
    assert any(row.case.label.endswith(search.MASS_TWIN) for row in a.cases)
    twice = {k: n for k, n in simulated.items() if n > 1}
    assert twice == {}
    assert sum(simulated.values()) == a.simulations  # every simulation counted, once
