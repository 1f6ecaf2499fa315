"""An audit of the envelope's answers: each banded value tried at the answer, alone and together.

The search confirms by simulation where the statics cannot choose an end (model/confirm.py),
but only at some cases of the box. This audit asks the question from outside, on random
queries: at the answer, does any value inside its documented band, alone or with the others
that lowered the margin, lift a support (or overload a pad) by more than half the integration
allowance, the search's own tolerance (model/band_trials.py)? It tries, at the governing case
and at the box's next case (the other case with the least margin at the answer), every banded
value at both ends of its band and at INSIDE_POINTS evenly spaced points inside it, then the
worst points of the values that lowered the margin most two at a time (PAIRED), and of every
value that lowered it, all together. A finding prints the query and the case, so it can become
a regression test (model/tests/test_mass_ends.py holds those of sessions 8-20).

Not a test: random queries in bounded time, and a run that finds nothing is evidence, not a
proof. It prints what it tried (answers probed, trials run, the least margin over the half
allowance) and every finding. docs/model.md 8.2 lists the runs and what they found.
Run: python -m benchmarks.audit_bands --seed 401 --minutes 30 [--others 1]
(--others N: audit the N other cases with the least margin besides the governing one; 0: none)
"""

from __future__ import annotations

import argparse
import itertools
import math
import random
import time
from collections.abc import Callable
from dataclasses import dataclass, replace

from model.configuration import Configuration
from model.envelope import candidate_sets, case_query
from model.errors import CraneModelError
from model.ledger import checks_in_batches
from model.operations import Hoisting, Luffing, Operation, Slewing
from model.probe import Probe, integration_allowance_n
from model.search import max_load
from model.types import EnvelopeCase, GroundRange, LiftQuery, Quad

INSIDE_POINTS = 7  # evenly spaced inside each band, besides its two ends
PAIRED = 4  # the values that lowered the margin most, tried two at a time


@dataclass(frozen=True)
class Trial:
    """One value set tried at the answer: what was changed and how it came out."""

    change: dict[str, float]
    margin_n: float | None  # None: the integration failed
    half_allowance_n: float
    reason: str

    @property
    def found(self) -> bool:
        """Below the search's tolerance: lower than minus half the integration allowance."""
        return self.margin_n is None or self.margin_n < -self.half_allowance_n


def random_query(rng: random.Random) -> LiftQuery:
    """A lift in the validated range: ground as one value, four, or ranges; mats or not; a
    slew, a luff, both, or a hoist."""
    crane = Configuration().crane
    values = crane.values
    kind = rng.random()
    ranges = None
    if kind < 0.35:
        ground = _four(lambda: rng.uniform(15.0, 200.0))
        ground = (ground[0],) * 4
    else:
        ground = _four(lambda: rng.uniform(15.0, 200.0))
        if kind > 0.7:
            ranges = tuple(GroundRange(c, min(250.0, c * rng.uniform(1.2, 2.0))) for c in ground)
    mats = _four(lambda: rng.uniform(0.5, 1.6)) if rng.random() < 0.5 else None
    config = Configuration(compressibility_mn_per_m3=ground, mat_area_m2=mats)
    slew = Slewing(
        angle_deg=rng.choice((-1, 1)) * rng.uniform(20.0, 180.0),
        speed_rad_per_s=rng.uniform(0.3, 1.0) * values["slewing_speed_max_rad_per_s"],
        ramp_s=rng.uniform(0.3, 3.0),
    )
    luff = Luffing(
        angle_deg=rng.uniform(-12.0, 12.0),
        speed_rad_per_s=rng.uniform(0.3, 1.0) * values["luffing_speed_max_rad_per_s"],
        ramp_s=rng.uniform(0.3, 3.0),
    )
    hoist = Hoisting(
        distance_m=rng.uniform(0.5, 4.0),
        speed_m_per_s=rng.uniform(0.3, 1.0) * values["hoisting_speed_max_m_per_s"],
        ramp_s=rng.uniform(0.3, 2.0),
    )
    pick = rng.random()
    operations: tuple[Operation, ...] = (
        (slew,)
        if pick < 0.5
        else (luff,)
        if pick < 0.65
        else (slew, luff)
        if pick < 0.85
        else (hoist,)
    )
    return LiftQuery(
        config=config,
        radius_m=rng.uniform(3.5, 14.0),
        boom_length_m=rng.uniform(values["boom_length_min_m"], values["boom_length_max_m"]),
        operations=operations,
        slew_start_deg=rng.uniform(-180.0, 180.0),
        ground_ranges=ranges,  # type: ignore[arg-type]  # four ranges by construction
    )


def _four(draw: Callable[[], float]) -> Quad:
    return (draw(), draw(), draw(), draw())


def band_points(lo: float, hi: float) -> list[float]:
    """Both ends of a band and INSIDE_POINTS evenly inside it."""
    step = (hi - lo) / (INSIDE_POINTS + 1)
    return [lo + k * step for k in range(INSIDE_POINTS + 2)]


def _trial(change: dict[str, float], check: Probe) -> Trial:
    half = 0.5 * integration_allowance_n(check.result) if check.result is not None else 0.0
    return Trial(change, check.margin_n, half, check.reason)


def audit_case(q: LiftQuery, case: EnvelopeCase, load_kg: float) -> list[Trial]:
    """Every banded value of the case alone at band_points and every candidate set of the
    masses at the case's ground (model.envelope.candidate_sets: each support's worst) in place
    of its own, then the worst points of the PAIRED values that lowered the margin most, two at
    a time, and of every value that lowered it, all together (one batch each); the case itself
    first."""
    bands = q.config.crane.bands
    nominal = q.config.crane.values
    asked: list[dict[str, float]] = [{}] + [
        {name: v} for name, (lo, hi, _) in bands.items() for v in band_points(lo, hi)
    ]
    # every other support's worst set in place of the case's (the motion decides which support
    # governs: a set the statics put more than NEAR_FRACTION above the cell's worst is no case)
    for _, values in candidate_sets(q, case.compressibility_mn_per_m3):
        change = {n: v for n, v in values.items() if case.parameters.get(n) != v}
        if change and change not in asked:
            asked.append(change)
    cases = [replace(case, parameters={**case.parameters, **c}) for c in asked]
    checks = checks_in_batches([(case_query(q, c), load_kg) for c in cases], stop=False)
    trials = [_trial(c, p) for c, p in zip(asked, checks, strict=True)]
    base = trials[0].margin_n
    if base is None:
        return trials
    worst: dict[str, tuple[float, float]] = {}
    for t in trials[1:]:
        if len(t.change) != 1:  # a candidate set: no one value's worst point
            continue
        for name, v in t.change.items():
            m = -math.inf if t.margin_n is None else t.margin_n
            now = case.parameters.get(name, nominal[name])
            if m < base and v != now and m < worst.get(name, (v, math.inf))[1]:
                worst[name] = (v, m)
    ranked = sorted(worst, key=lambda name: worst[name][1])[:PAIRED]
    combined = [{a: worst[a][0], b: worst[b][0]} for a, b in itertools.combinations(ranked, 2)]
    if len(worst) > 2:
        combined.append({name: v for name, (v, _) in worst.items()})
    combos = [replace(case, parameters={**case.parameters, **c}) for c in combined]
    checks = checks_in_batches([(case_query(q, c), load_kg) for c in combos], stop=False)
    return trials + [_trial(c, p) for c, p in zip(combined, checks, strict=True)]


def next_cases(
    q: LiftQuery, cases: list[EnvelopeCase], load_kg: float, count: int
) -> list[EnvelopeCase]:
    """The count cases (other than the governing one) that keep the answer with the least
    margin, least first."""
    if not cases or count <= 0:
        return []
    checks = checks_in_batches([(case_query(q, c), load_kg) for c in cases], stop=False)
    kept = sorted((p.margin_n, k) for k, p in enumerate(checks) if p.margin_n is not None)
    return [cases[k] for _, k in kept[:count]]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=401)
    parser.add_argument("--minutes", type=float, default=30.0)
    parser.add_argument("--queries", type=int, default=10_000)
    parser.add_argument("--others", type=int, default=1, help="other least-margin cases")
    args = parser.parse_args()
    rng = random.Random(args.seed)
    deadline = time.monotonic() + 60.0 * args.minutes
    probed = trials_run = found = 0
    least_ratio = math.inf
    for index in range(args.queries):
        if time.monotonic() > deadline:
            break
        q = random_query(rng)
        try:
            a = max_load(q, with_nominal=False)
        except (ValueError, CraneModelError) as exc:
            print(f"q{index}: refused or failed ({type(exc).__name__}: {exc})", flush=True)
            continue
        governing = a.governing_case
        if a.max_load_kg <= 0.0 or governing is None:
            print(f"q{index}: answer {a.max_load_kg} kg ({a.limit}), not audited", flush=True)
            continue
        others = [row.case for row in a.cases if row.case != governing]
        targets = [("governing", governing)] + [
            (f"next {k + 1}", c)
            for k, c in enumerate(next_cases(q, others, a.max_load_kg, args.others))
        ]
        probed += 1
        for role, case in targets:
            trials = audit_case(q, case, a.max_load_kg)
            trials_run += len(trials)
            for t in trials:
                if t.margin_n is not None and t.half_allowance_n > 0:
                    least_ratio = min(least_ratio, t.margin_n / t.half_allowance_n)
            bad = [t for t in trials if t.found]
            found += len(bad)
            least = min((t.margin_n for t in trials if t.margin_n is not None), default=None)
            print(
                f"q{index} {role}: {a.max_load_kg} kg ({a.limit}, {a.simulations} sims, "
                f"{a.elapsed_s:.1f} s) least margin {least} N over {len(trials)} trials, "
                f"{len(bad)} found; case {case.label!r}",
                flush=True,
            )
            for t in bad:
                print(
                    f"  FOUND {t.change}: {t.margin_n} N ({t.reason}); half allowance "
                    f"{t.half_allowance_n:.1f} N\n  query {q!r}\n  case {case!r}",
                    flush=True,
                )
    print(
        f"seed {args.seed}: {probed} answers probed, {trials_run} trials, {found} found; least "
        f"margin over the half allowance {least_ratio:.2f}"
    )


if __name__ == "__main__":
    main()
