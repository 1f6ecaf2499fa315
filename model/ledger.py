"""The checks one envelope query has run, by case and load: none is run twice.

A check is one case simulated at one load and judged against every limit (model/probe.py). It
is the same simulation whichever batch runs it (the integrator's lanes are independent, docs/
model.md section 7), so a check run once, in a search, a trial of the confirmations or the
cover of the box, stands wherever the same case is asked at the same load again (model/
search.py). A case is what its simulations depend on: its ground, its parameter values and its
emergency stop, not its label. One ledger serves one query's judgement (the same limits):
the mat advice's lift-off box, judged without the bearing, keeps its own.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from model.parallel import map_in_threads, model_threads
from model.probe import Probe, probe_many
from model.types import EnvelopeCase, LiftQuery, Quad

CaseKey = tuple[Quad, tuple[tuple[str, float], ...], float | None]


def case_key(case: EnvelopeCase) -> CaseKey:
    """What a case's simulations depend on (its label aside): ground, values, stop."""
    return (
        case.compressibility_mn_per_m3,
        tuple(sorted(case.parameters.items())),
        case.emergency_stop_s,
    )


@dataclass
class Ledger:
    """Every check run so far in one query, by case and load (kg, on the search's 0.1 kg grid)."""

    by: dict[tuple[CaseKey, float], Probe] = field(default_factory=dict)
    # the most margin one banded value has cost at any case the confirmations tried (N): how
    # far a value can move a margin in this motion (model.confirm: which twins are tried)
    largest_cost_n: float = 0.0

    def note_costs(self, costs: dict[str, float]) -> None:
        """Keep the largest of a confirmation's costs per value (N; negative: it raised)."""
        self.largest_cost_n = max([self.largest_cost_n, *costs.values()])

    def add(self, case: EnvelopeCase, check: Probe | None) -> None:
        """Keep a check of this case run elsewhere (a search's lower end); None: nothing."""
        if check is not None:
            self.by[(case_key(case), check.load_kg)] = check

    def get(self, case: EnvelopeCase, load_kg: float) -> Probe | None:
        return self.by.get((case_key(case), load_kg))

    def of(self, case: EnvelopeCase) -> list[Probe]:
        """Every check of this case run so far, at any load (a search goes on from them)."""
        key = case_key(case)
        return [p for (k, _), p in self.by.items() if k == key]

    def checks(
        self,
        items: Sequence[tuple[EnvelopeCase, LiftQuery]],
        load_kg: float,
        full: bool = False,
    ) -> tuple[list[Probe], int]:
        """Each (case, its query)'s check at load_kg: one run before stands, the others are
        simulated (checks_in_batches). Returns them in order and how many were simulated.

        full: every margin is its whole run's, to be ranked (the confirmations, model/
        confirm.py): the simulations do not stop at a lift-off, and a check run before that
        stopped at one is run again to the end. A stopped run's margin is only an upper bound
        of the whole run's (model/probe.py); the verdict is the same either way."""
        todo: dict[tuple[CaseKey, float], LiftQuery] = {}
        for case, query in items:
            key = (case_key(case), load_kg)
            if key not in self.by or (full and stopped_at_liftoff(self.by[key])):
                todo.setdefault(key, query)
        run = checks_in_batches([(query, load_kg) for query in todo.values()], stop=not full)
        self.by.update(zip(todo, run, strict=True))
        return [self.by[(case_key(case), load_kg)] for case, _ in items], len(todo)


def stopped_at_liftoff(p: Probe) -> bool:
    """Whether the check's simulation ended at a lift-off (its margin the least force before)."""
    return p.result is not None and p.result.ended == "lift-off"


def checks_in_batches(items: list[tuple[LiftQuery, float]], stop: bool = True) -> list[Probe]:
    """Each (query, load) simulated (stop: ending at a lift-off): one batch of the compiled
    integrator per thread (model/native_job.py), the same probes as one by one."""
    if not items:
        return []
    threads = min(model_threads(), len(items))
    share = -(-len(items) // threads)
    parts = [items[i : i + share] for i in range(0, len(items), share)]
    done = map_in_threads(lambda part: probe_many(part, stop_at_liftoff=stop), parts)
    return [p for part in done for p in part]


__all__ = ["CaseKey", "Ledger", "case_key", "checks_in_batches", "stopped_at_liftoff"]
