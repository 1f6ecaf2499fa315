"""A case's banded values tried at one load, each alone and together (model/confirm.py).

worse_ends flips each value to its other end; worse_values also samples inside its band
(model/band_points.py) and looks closer at the worst (closer_look). Both compare whole runs'
margins with the case's own, less half the integration allowance (model/probe.py).
"""

from __future__ import annotations

import math
from dataclasses import replace

from model.band_points import (
    CLOSER_ROUNDS,
    closer_values,
    dip_edge,
    inside_values,
    least_of,
    nearby_values,
    other_ends,
)
from model.bracket import Probe
from model.envelope import case_query
from model.ledger import Ledger
from model.operations import Slewing
from model.probe import integration_allowance_n
from model.types import EnvelopeCase, LiftQuery


def worse_ends(
    q: LiftQuery, case: EnvelopeCase, load_kg: float, names: list[str], ledger: Ledger
) -> tuple[dict[str, float], int]:
    """Those of the case's banded values (names) whose other end (band_points.other_ends: both,
    for a value inside its band; the lower margin's) lowers its margin at load_kg (each flipped
    alone, all in one batch, with the case itself; checks in the ledger stand) by more than half
    the integration allowance, and the simulations run.

    Why half: every margin already keeps the integration allowance (model.probe, 2e-4 of the
    largest static support force, ten times the integration's own error) on the safe side, so a
    value whose other end costs less than half of it leaves the exact solution's supports down
    and pads within their bearing there all the same; such values (a slewing drive that only
    holds still while hoisting: a few newtons either way) would otherwise double the box."""
    bands = q.config.crane.bands
    other = [(n, v) for n in names for v in other_ends(case.parameters[n], *bands[n][:2])]
    flipped = [replace(case, parameters={**case.parameters, n: v}) for n, v in other]
    trial_cases = [case, *flipped]
    (base, *trials), run = ledger.checks([(c, case_query(q, c)) for c in trial_cases], load_kg)
    if base.permitted and base.margin_n is not None and base.result is not None:
        kept = base.margin_n - 0.5 * integration_allowance_n(base.result)
    else:
        kept = math.inf  # not kept at its own answer (cannot happen): every end is worse
    worse: dict[str, tuple[float, float]] = {}  # name: (value, its margin), the least kept
    for (n, v), trial in zip(other, trials, strict=True):
        margin = margin_of(trial) if trial.permitted else -math.inf
        if margin < kept and margin < worse.get(n, (v, math.inf))[1]:
            worse[n] = (v, margin)
    return {n: v for n, (v, _) in worse.items()}, run


def worse_values(
    q: LiftQuery,
    case: EnvelopeCase,
    load_kg: float,
    names: list[str],
    ledger: Ledger,
) -> tuple[list[dict[str, float]], int, dict[str, float]]:
    """Like worse_ends, for values whose effect through the motion need not be monotone in the
    value: each also inside its band (band_points.inside_values: the middle, or FREQUENCY_STEPS'
    steps; one batch with the ends). A mass shifts the frequencies, and what is left swinging after
    a motion is not monotone in a frequency: a slew with a luff kept S1 down in the hold with the
    boom's mass at either end of its band (margins +284 and +23 N at the answer) but not at
    3200-3320 kg (-38 N at 3240). A value whose worst of its margins lowers the margin by more
    than half the integration allowance is looked at closer (closer_look: CLOSER_ROUNDS batches
    between its worst point and each neighbour). Returns the changes to try as cases, each value
    alone (its worst simulated value and, where lower, the least of the parabola there: a
    prediction, the case it gives is then simulated) and, where they lower the margin so, every
    value that lowered it at all together (each at its least sampled point), the simulations
    run, and what each value cost at its least sampled point (N: the case's margin less that
    point's; negative for a value that only raised it).

    The margins compared are whole runs' (ledger.checks full): a check stopped at a lift-off
    keeps only the least force before the stop, a few newtons below the reserve whatever the
    value, so where several values lift at the load their order was arbitrary (seed 211,
    query 684: the slewing drive at 2.625e7, 3.75e7 and 4.875e7 N m/rad all lifted at 2762.3
    kg, 4.875e7 was taken as the worst, and the answer 2755.3 kg still lifted S1 by 9.3 N at
    2.8e7, the bottom of a dip 1.1e7 N m/rad wide), and where the case's own margin keeps less
    than half the allowance, a stopped trial could pass as no worse.

    A value the case took inside its band (a twin's) is also tried next to it (nearby_values):
    the dip it was taken from was found at another load, and a dip moves with the load."""
    bands = q.config.crane.bands
    now = {n: case.parameters[n] for n in names}
    other = [(n, v) for n, value in now.items() for v in other_ends(value, *bands[n][:2])]
    ramp_s = slew_ramp_s(q)
    inside = [(n, v) for n in names for v in inside_values(n, *bands[n][:2], ramp_s)]
    nearby = [
        (n, v)
        for n, value in now.items()
        if bands[n][0] < value < bands[n][1]
        for v in nearby_values(n, value, *bands[n][:2], ramp_s)
    ]
    asked = [*other, *inside, *nearby]
    trial_cases = [case] + [replace(case, parameters={**case.parameters, n: v}) for n, v in asked]
    items = [(c, case_query(q, c)) for c in trial_cases]
    (base, *trials), run = ledger.checks(items, load_kg, full=True)
    if not (base.permitted and base.margin_n is not None and base.result is not None):
        return [{n: v} for n, v in asked], run, {}  # not kept at its own answer (cannot happen)
    kept = base.margin_n - 0.5 * integration_allowance_n(base.result)
    margins: dict[str, dict[float, float]] = {n: {now[n]: base.margin_n} for n in names}
    for (n, v), trial in zip(asked, trials, strict=True):
        margins[n].setdefault(v, margin_of(trial))
    points = {n: sorted(m.items()) for n, m in margins.items()}
    worse = [n for n in names if least_of(points[n])[1] < kept]
    # every value that lowered the margin at all, each at its least sampled point, together:
    # costs each within half the allowance can add up (seed 292, query 106: the slewing drive,
    # the drive's and the boom's damping 1.9, 1.3 and 4.6 N lower alone, together 24.5 N, S1
    # lifting in the hold by 23.8 N with a half allowance of 11.0 N)
    lowered = {
        n: v for n in names for v, m in [min(points[n], key=lambda p: p[1])] if m < base.margin_n
    }
    together = replace(case, parameters={**case.parameters, **lowered})
    beside = [together] if len(lowered) > 1 else []
    # a dip's edge: looked at closer about it, though no sampled point lowered the margin
    edges = {
        n: edge for n in names if n not in worse for edge in [dip_edge(points[n], kept)] if edge
    }
    worst = {n: points[n] for n in worse} | edges
    closer, checked, more = closer_look(q, case, load_kg, worst, ledger, beside)
    changes: list[dict[str, float]] = []
    for n in worst:
        sampled = min(closer[n], key=lambda p: p[1])
        value, margin = least_of(closer[n])
        if sampled[1] < kept and sampled[0] != now[n]:
            changes.append({n: sampled[0]})
        if margin < min(kept, sampled[1]) and value != now[n]:
            changes.append({n: value})
    if checked and margin_of(checked[0]) < kept:
        changes.append(lowered)
    least = {n: min(m for _, m in [*points[n], *closer.get(n, [])]) for n in names}
    return changes, run + more, {n: base.margin_n - m for n, m in least.items()}


def closer_look(
    q: LiftQuery,
    case: EnvelopeCase,
    load_kg: float,
    points: dict[str, list[tuple[float, float]]],
    ledger: Ledger,
    beside: list[EnvelopeCase],
) -> tuple[dict[str, list[tuple[float, float]]], list[Probe], int]:
    """Each value's points (ascending) with the margins a quarter and half of the way from its worst
    point to each neighbour added (band_points.closer_values), CLOSER_ROUNDS times (one batch each),
    so the bracket around the worst narrows to a sixteenth: a dip between three points is rarely
    where their parabola puts it (a fast long slew: the slewing drive's band sampled at 1.5e7,
    3.75e7 and 6e7 N m/rad gave +637, -10 and +317 N, the parabola's least 4.1e7, the least -126 N
    at 2.75e7), and a dip can be a cusp no parabola fits (seed 234, query 18: +40.4 N at 2.115e7,
    -20.1 N at 2.228e7, +34.4 N at 2.344e7; one round took 2.121e7). The beside cases are
    checked in the first round's batch (its lanes). Returns the points, the beside checks and
    the simulations run."""
    out = {n: sorted(pts) for n, pts in points.items()}
    run = 0
    beside_checks: list[Probe] = []
    for round_ in range(CLOSER_ROUNDS):
        asked: list[tuple[str, float]] = []
        for n, pts in out.items():
            asked += [(n, v) for v in closer_values(pts)]
        cases = [replace(case, parameters={**case.parameters, n: v}) for n, v in asked]
        extra = beside if round_ == 0 else []
        items = [(c, case_query(q, c)) for c in [*cases, *extra]]
        checks, more = ledger.checks(items, load_kg, full=True)
        run += more
        for (n, v), check in zip(asked, checks[: len(asked)], strict=True):
            out[n].append((v, margin_of(check)))
        beside_checks += checks[len(asked) :]
        out = {n: sorted(pts) for n, pts in out.items()}
    return out, beside_checks, run


def slew_ramp_s(q: LiftQuery) -> float:
    """The longest ramp of the query's slews, s (0 without one): long ramps narrow the slewing
    drive's dips, and its band is sampled finer (band_points.frequency_steps)."""
    default_s = q.config.crane["slewing_ramp_default_s"]
    return max(
        (
            op.ramp_s if op.ramp_s is not None else default_s
            for op in q.operations
            if isinstance(op, Slewing)
        ),
        default=0.0,
    )


def margin_of(p: Probe) -> float:
    return -math.inf if p.margin_n is None else p.margin_n


__all__ = ["closer_look", "margin_of", "worse_ends", "worse_values"]
