"""The envelope's final answer is simulated at every case (model/cover.py, cover_box).

The orchestration alone, with stand-in probes and searches whose limits are known: which loads
were simulated at which case. The physics of the same loop is tested in test_envelope.py."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

import model.cover as cover
import model.ledger as ledger_module
from model.errors import IntegrationError
from model.ledger import Ledger
from model.types import EnvelopeCase

LIMIT_KG = {0: 1000.0, 1: 1200.0, 2: 800.0, 3: 1100.0}  # case 2 governs; 0 is searched first


def _answer(load_kg: float) -> SimpleNamespace:
    return SimpleNamespace(max_load_kg=load_kg, limit="lift-off", simulations=3)


def _check(permitted: bool, load_kg: float, **more: object) -> SimpleNamespace:
    return SimpleNamespace(permitted=permitted, load_kg=load_kg, **more)


def _box(n: int) -> list[EnvelopeCase]:
    """n cases of one ground, told apart by a value (the ledger knows a case by its values)."""
    return [EnvelopeCase(f"case {k}", (50.0,) * 4, {"case": float(k)}) for k in range(n)]


@pytest.fixture
def record(monkeypatch: pytest.MonkeyPatch) -> list[tuple[int, float]]:
    simulated: list[tuple[int, float]] = []

    def fake_probes(
        items: list[tuple[int, float]], stop_at_liftoff: bool = False
    ) -> list[SimpleNamespace]:
        simulated.extend(items)
        return [_check(kg <= LIMIT_KG[k], kg) for k, kg in items]

    def fake_search(k: int, known: list[object] = ()) -> tuple[SimpleNamespace, None]:  # type: ignore[assignment]
        simulated.append((k, LIMIT_KG[k]))
        return _answer(LIMIT_KG[k]), None

    monkeypatch.setattr(ledger_module, "probe_many", fake_probes)
    monkeypatch.setattr(cover, "search_case_checked", fake_search)
    return simulated


def _cover(
    searched_first: SimpleNamespace, ledger: Ledger | None = None
) -> tuple[object, int, int, list[object], dict[int, object]]:
    return cover.cover_box(  # type: ignore[return-value]
        _box(4),
        list(range(4)),  # type: ignore[arg-type]
        [0.0] * 4,
        [0, 1, 2, 3],
        searched_first,  # type: ignore[arg-type]
        ledger or Ledger(),
    )


def test_a_lower_answer_found_later_is_simulated_again_at_every_case(record) -> None:  # type: ignore[no-untyped-def]
    best, best_k, _, table, kept_checks = _cover(_answer(1000.0))
    assert (best.max_load_kg, best_k) == (800.0, 2)  # type: ignore[attr-defined]
    # the checks handed on (the mat advice's peaks) are those at the final answer (the
    # governing case's too where its search handed one back: not here)
    assert sorted(kept_checks) == [0, 1, 3]
    assert all(c.permitted for c in kept_checks.values())  # type: ignore[attr-defined]
    for k in range(4):  # cases 0, 1 and 3 were first shown safe at 1000 kg only
        assert (k, 800.0) in record, f"case {k} never simulated at the final answer"
    statuses = [row.status for row in table]  # type: ignore[attr-defined]
    kept = "kept down at the answer"
    assert statuses == ["searched", kept, "searched", kept]


def test_a_margin_not_monotone_in_the_load_is_an_error(monkeypatch, record) -> None:  # type: ignore[no-untyped-def]
    # lifts at 1000 kg
    monkeypatch.setattr(cover, "search_case_checked", lambda k, known=(): (_answer(1050.0), None))
    with pytest.raises(IntegrationError, match="not monotone"):
        _cover(_answer(1000.0))


def test_checks_a_first_cover_ran_at_the_same_answer_are_not_run_again(record) -> None:  # type: ignore[no-untyped-def]
    """The box taken again with other ends beside the first: the first box's checks at the
    answer (in the ledger) and their rows stand while the answer does; only the other cases
    are simulated."""
    box = _box(4)
    ledger = Ledger()
    ledger.add(box[0], _check(True, 800.0))  # type: ignore[arg-type]
    ledger.add(box[1], _check(True, 800.0))  # type: ignore[arg-type]
    rows = [SimpleNamespace(status="kept down at the answer", first=True) for _ in range(4)]
    best, best_k, _, table, kept_checks = cover.cover_box(
        box,
        list(range(4)),  # type: ignore[arg-type]
        [0.0] * 4,
        [2, 0, 1, 3],
        _answer(800.0),  # type: ignore[arg-type]
        ledger,
        rows=dict(enumerate(rows)),  # type: ignore[arg-type]
    )
    assert (best.max_load_kg, best_k) == (800.0, 2)
    assert record == [(3, 800.0)]  # cases 0 and 1 not again, 2 is the searched one
    assert table[0] is rows[0] and table[1] is rows[1]  # type: ignore[comparison-overlap]
    assert sorted(kept_checks) == [0, 1, 3]


def test_the_checks_run_worst_first_in_stages(monkeypatch: pytest.MonkeyPatch) -> None:
    """A case that lifts at the answer among the first (statically worst) cases lowers the
    answer before the rest of the box is simulated at the higher load; without a failure every
    case is simulated once, in stages of 8, 32, ... (the last up to twice as large)."""
    n = 60
    limits = {k: 1000.0 for k in range(n)} | {0: 900.0, 3: 850.0}  # case 3 lifts at 900 kg
    simulated: list[tuple[int, float]] = []
    batches: list[int] = []

    def fake_probes(
        items: list[tuple[int, float]], stop_at_liftoff: bool = False
    ) -> list[SimpleNamespace]:
        simulated.extend(items)
        batches.append(len(items))
        return [_check(kg <= limits[k], kg) for k, kg in items]

    monkeypatch.setattr(ledger_module, "probe_many", fake_probes)
    monkeypatch.setattr(
        cover, "search_case_checked", lambda k, known=(): (_answer(limits[k]), None)
    )
    monkeypatch.setattr(ledger_module, "model_threads", lambda: 1)
    best, best_k, _, _, kept_checks = cover.cover_box(
        _box(n),
        list(range(n)),  # type: ignore[arg-type]
        [0.0] * n,
        list(range(n)),
        _answer(900.0),  # type: ignore[arg-type]
        Ledger(),
    )
    assert (best.max_load_kg, best_k) == (850.0, 3)
    at_900 = [k for k, kg in simulated if kg == 900.0]
    assert at_900 == list(range(1, 9))  # the first stage only, then case 3 was searched
    assert sorted(k for k, kg in simulated if kg == 850.0) == [k for k in range(n) if k != 3]
    assert batches == [8, 8, 51]  # at 850 kg: 8, then the last 51 (< 2 x 32: no short stage)
    assert sorted(kept_checks) == [k for k in range(n) if k != 3]


def test_a_known_check_that_failed_is_searched_from_it_without_running_it_again(
    record: list[tuple[int, float]], monkeypatch: pytest.MonkeyPatch
) -> None:
    """A check at the answer run before (a trial of the same case) stands: one that lifts is
    handed to the case's search as its own evidence, not simulated again, and searched before
    any other check at the answer it lowers; the governing case's own check (its search's
    lower end) is handed on with the others."""
    handed: dict[int, list[object]] = {}

    def fake_search(k: int, known: list[object] = ()) -> tuple[SimpleNamespace, object]:  # type: ignore[assignment]
        handed[k] = list(known)
        record.append((k, LIMIT_KG[k]))
        return _answer(LIMIT_KG[k]), _check(True, LIMIT_KG[k], case=k)

    monkeypatch.setattr(cover, "search_case_checked", fake_search)
    box = _box(4)
    lifts = _check(False, 1000.0)
    ledger = Ledger()
    ledger.add(box[0], _check(True, 1000.0))  # type: ignore[arg-type]  # its search's own
    ledger.add(box[2], lifts)  # type: ignore[arg-type]  # a trial of case 2
    best, best_k, simulations, _, kept_checks = cover.cover_box(
        box,
        list(range(4)),  # type: ignore[arg-type]
        [0.0] * 4,
        [0, 1, 2, 3],
        _answer(1000.0),  # type: ignore[arg-type]
        ledger,
    )
    assert (best.max_load_kg, best_k) == (800.0, 2)
    assert handed == {2: [lifts]}  # the ledger's checks of that case
    # its known failure was searched at once: nothing simulated at 1000 kg, which it lowers
    assert [kg for _, kg in record if kg == 1000.0] == []
    assert sorted(k for k, kg in record if kg == 800.0) == [0, 1, 2, 3]  # 2: its search
    assert kept_checks[2].case == 2  # type: ignore[attr-defined]  # the governing one's own
    assert ledger.get(box[2], 800.0) is kept_checks[2]  # kept in the ledger too
    assert sorted(kept_checks) == [0, 1, 2, 3]
    # 3 (the first search) + 3 (case 2's search) + 3 checks at 800 kg
    assert simulations == 9
