"""The uncertainty box of a query: ground corners and documented parameter bands as cases.

What the model cannot know enters as a band (the parameter set's ``band`` entries, the ground as
ranges). The answer is the minimum over the box; docs/model.md, section 8.2, gives the argument:

- Frame torsion k_tor and the levelling twist tau_0 redistribute the support forces along the
  diagonals, in either direction depending on the ground: both ends of their bands and the
  nominal k_tor are cases of their own (the answer is not monotone in k_tor).
- The outrigger stiffness c_h (in series with the ground under each pad) redistributes them
  too, and its static effect is too small to pick its worse end (0.1-0.3 % of the static
  lift-off against up to 3.3 % of the answer, mostly through the hold after the motion): both
  ends of its band are cases of their own.
- Every other banded value (masses, centres of gravity, stiffnesses) moves the static support
  forces nearly linearly: the end that lowers the governing support's static force (a signed
  static sensitivity at the nominal worst pose of each ground point) is taken. A band with no
  static effect (damping, the slewing drive's stiffness) is first taken at its lower end; the
  search flips each at the governing case by simulation and, where that lowers the margin,
  takes the box again with the worse ends too (model/search.py).
- The ground: every corner of the compressibility box, and its centre.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import replace
from typing import TypeVar

from model.case_labels import (
    DYNAMIC_ONLY,
    FOR_PADS,
    GRID,
    OUTRIGGER,
    TORSION,
    TWIST,
    dynamic_ends,
    dynamic_label,
    label_words,
    near_label,
)
from model.emergency import EmergencyStop
from model.operations import Luffing, Slewing
from model.parallel import map_in_threads
from model.probe import bearing_applies
from model.reach import reach_bands_of
from model.static_ends import (
    PointStatics,
    grid_shift_n,
    pads_may_fail,
    point_statics,
    sweep_at,
    with_values,
    worst_sets,
)
from model.static_limits import StaticSweep
from model.types import EnvelopeCase, LiftQuery, Quad


def ground_points(q: LiftQuery) -> list[tuple[str, Quad]]:
    """(label, c_p per support, MN/m^3): every corner of the ground box, then its centre."""
    if q.ground_ranges is None:
        cp = q.config.compressibility_mn_per_m3
        return [("given ground", cp)]
    ends = [(r.min_mn_per_m3, r.max_mn_per_m3) for r in q.ground_ranges]
    seen: dict[Quad, str] = {}
    for choice in itertools.product((0, 1), repeat=4):
        corner: Quad = (
            ends[0][choice[0]],
            ends[1][choice[1]],
            ends[2][choice[2]],
            ends[3][choice[3]],
        )
        if corner not in seen:
            seen[corner] = "ground corner " + "".join("+" if c else "-" for c in choice)
    mid = [0.5 * (lo + hi) for lo, hi in ends]
    centre: Quad = (mid[0], mid[1], mid[2], mid[3])
    if centre not in seen:
        seen[centre] = "ground centre"
    return [(label, point) for point, label in seen.items()]


def _static_worst_ends(
    q: LiftQuery, cp: Quad, bearing: bool = False, grid: dict[str, float] | None = None
) -> dict[str, float]:
    """For each banded mass, centre of gravity or stiffness: its end in the set that gives the
    case's static limit lowest (model/static_ends.py). The candidate sets are the ends worst for
    each support that can govern at this ground point (found at the nominal grid); the grid
    cell's own values (k_tor, the levelling twist, c_h; None: nominal) decide which of them.

    bearing False: the static lift-off load. bearing True: the lower of it and the load at
    which a pad reaches its allowable: a heavier crane presses its pads harder but lifts off
    later, so ground bearing needs ends of its own."""
    return _static_sets(q, cp, bearing, grid)[0][1]


def _static_sets(
    q: LiftQuery, cp: Quad, bearing: bool, grid: dict[str, float] | None
) -> list[tuple[int, dict[str, float]]]:
    """(support, values): the cell's worst set, then the others near it (worst_sets)."""
    cell = grid or {}

    def now() -> list[tuple[int, dict[str, float]]]:
        statics = _point_statics(q, cp)
        cell_q = with_values(_point_query(q, cp), cell) if cell else _point_query(q, cp)
        return worst_sets(statics, cell_q, _cell_sweep(q, cp, cell), bearing)

    found = _kept(q, ("static sets", cp, bearing, *sorted(cell.items())), now)
    return [(j, dict(values)) for j, values in found]


def _point_query(q: LiftQuery, cp: Quad) -> LiftQuery:
    return replace(q, config=q.config.with_(compressibility_mn_per_m3=cp))


def _point_statics(q: LiftQuery, cp: Quad) -> PointStatics:
    """The targets and candidate sets of a ground point (model.static_ends.point_statics)."""
    skip = (*GRID, *DYNAMIC_ONLY)
    return _kept(
        q,
        ("point statics", cp),
        lambda: point_statics(q, _point_query(q, cp), bearing_applies(q), skip),
    )


def _cell_sweep(q: LiftQuery, cp: Quad, grid: dict[str, float]) -> StaticSweep:
    """A grid cell's static sweep at the point's targets' angles, nominal masses."""
    angles = _point_statics(q, cp).angles_deg
    point_q = _point_query(q, cp)
    cell_q = with_values(point_q, grid) if grid else point_q
    return _kept(q, ("cell sweep", cp, *sorted(grid.items())), lambda: sweep_at(cell_q, angles))


def candidate_sets(q: LiftQuery, cp: Quad) -> list[tuple[str, dict[str, float]]]:
    """(words, values): every set of banded masses, centres of gravity and stiffnesses the grid
    cells choose from at this ground point (model.static_ends.point_statics), each named by the
    support it is worst for (lift-off, or a pad's bearing). An audit tries each at a case."""
    statics = _point_statics(q, cp)
    found = [(statics.lift_off, False)]
    if statics.pads is not None:
        found.append((statics.pads, True))
    return [
        (near_label(j, bearing).removeprefix(", "), dict(values))
        for sets, bearing in found
        for j, values in zip(sets.supports, sets.sets, strict=True)
    ]


_KEPT_SETS = 8192  # statics kept per crane parameter set (_kept)
T = TypeVar("T")


def _kept(q: LiftQuery, key: tuple[object, ...], compute: Callable[[], T]) -> T:
    """What compute() gives for this query and key, computed once: the envelope's statics are
    the same each time one query's box is built again (with other values of no static effect,
    for the mat advice, per estimate of capacity around). Kept per crane parameter set, like its
    parameter vectors, keyed by everything else in the query (the parameter set's object
    stands for its values: a changed set is a new object, CraneParameters.with_values)."""
    full = (replace(q, config=replace(q.config, crane=None)), *key)  # type: ignore[arg-type]
    kept: dict[object, T] = q.config.crane.__dict__.setdefault("_parameter_sets", {})
    if full not in kept:
        if len(kept) >= _KEPT_SETS:
            kept.clear()
        kept[full] = compute()
    return kept[full]


def _parameter_sets(
    q: LiftQuery, cp: Quad, grid: dict[str, float]
) -> list[tuple[str, dict[str, float]]]:
    """(label, banded values) one grid cell of k_tor, twist and c_h is taken with at this
    ground point: the ends worst for lift-off and, where a pad may reach its bearing here
    (_pads_may_fail_here), those worst for the pads (statics only, a few ms a cell)."""
    key = ("parameter sets", cp, *sorted(grid.items()))
    found = _kept(q, key, lambda: _parameter_sets_now(q, cp, grid))
    return [(label, dict(values)) for label, values in found]


def _parameter_sets_now(
    q: LiftQuery, cp: Quad, grid: dict[str, float]
) -> list[tuple[str, dict[str, float]]]:
    lift = _static_sets(q, cp, False, grid)
    sets = [("", _static_worst_ends(q, cp, grid=grid))]
    sets += [(near_label(j, False), values) for j, values in lift[1:]]
    if bearing_applies(q) and _pads_may_fail_here(q, cp):
        pads = _static_sets(q, cp, True, grid)
        for_pads = _static_worst_ends(q, cp, bearing=True, grid=grid)
        if for_pads != sets[0][1]:
            sets.append((FOR_PADS, for_pads))
        sets += [
            (near_label(j, True), values)
            for j, values in pads[1:]
            if values not in [v for _, v in sets]
        ]
    return sets


def _pads_may_fail_here(q: LiftQuery, cp: Quad) -> bool:
    """Whether a pad may reach its bearing at this ground point with any candidate set worst
    for the pads, in any grid cell: at the nominal grid, with the most any cell moves a
    support's static force added to the allowance (static_ends.pads_may_fail)."""

    def now() -> bool:
        statics = _point_statics(q, cp)
        assert statics.pads is not None  # asked only where the bearing applies
        cells = [_cell_sweep(q, cp, grid) for grid in grid_cells(q)]
        shift_n = grid_shift_n(statics, cells)
        return any(pads_may_fail(q, cp, ends, shift_n) for ends in statics.pads.sets)

    return _kept(q, ("pads may fail", cp), now)


def cases(q: LiftQuery, dynamic: dict[str, float] | None = None) -> list[EnvelopeCase]:
    """Every case the answer is the minimum over (the nominal set alone without the envelope).

    dynamic: the values with no static effect in every case (default: dynamic_ends)."""
    points = ground_points(q)
    if not q.envelope:
        return [EnvelopeCase(f"{label}, nominal parameters", cp) for label, cp in points]
    dynamic = dynamic_ends(q) if dynamic is None else dynamic
    ending = dynamic_label(q, dynamic)
    out: list[EnvelopeCase] = []
    cells = grid_cells(q)
    # the signs of the mass and centre-of-gravity effects, at each ground point and grid cell
    # (statics only)
    pairs = [(point, grid) for point in points for grid in cells]
    sets_at = map_in_threads(lambda pair: _parameter_sets(q, pair[0][1], pair[1]), pairs)
    for k, (label, cp) in enumerate(points):
        at_point = list(zip(cells, sets_at[k * len(cells) : (k + 1) * len(cells)], strict=True))
        suffixes = ["", FOR_PADS]  # every cell's lift-off set first, then the pads', then near
        suffixes += sorted({one[0] for _, sets in at_point for one in sets} - set(suffixes))
        for suffix in suffixes:
            for grid, sets in at_point:
                for _, base in (one for one in sets if one[0] == suffix):
                    params = base | dynamic | grid
                    name = ", ".join([label, *(label_words(n, v) for n, v in grid.items())])
                    out.append(EnvelopeCase(f"{name}{suffix}{ending}", cp, params))
    return out


def grid_cells(q: LiftQuery) -> list[dict[str, float]]:
    """The grid's cells: k_tor at both ends of its band and nominal, each with the levelling
    twist at both ends (none on a torsion-free frame: no spring to preload), each with c_h at
    both ends."""
    crane = q.config.crane
    k_lo, k_hi, _ = crane.bands.get(TORSION, (crane[TORSION], crane[TORSION], ""))
    t_lo, t_hi, _ = crane.bands.get(TWIST, (0.0, 0.0, ""))
    c_lo, c_hi, _ = crane.bands.get(OUTRIGGER, (crane[OUTRIGGER], crane[OUTRIGGER], ""))
    return [
        {TORSION: k_tor, TWIST: twist, OUTRIGGER: c_h}
        for k_tor in sorted({k_lo, crane[TORSION], k_hi})
        for twist in sorted({0.0} if k_tor == 0.0 else {t_lo, t_hi})
        for c_h in sorted({c_lo, c_hi})
    ]


def nominal_case(q: LiftQuery, cp: Quad) -> EnvelopeCase:
    return EnvelopeCase("nominal parameters", cp)


def case_query(q: LiftQuery, case: EnvelopeCase) -> LiftQuery:
    """The point query of one case: its ground, its parameter values, its emergency stop."""
    crane = q.config.crane.with_values(**case.parameters) if case.parameters else q.config.crane
    cfg = q.config.with_(crane=crane, compressibility_mn_per_m3=case.compressibility_mn_per_m3)
    operations = tuple(
        replace(op, emergency_stop=_stop_of(op.emergency_stop, case.emergency_stop_s))
        if isinstance(op, Slewing | Luffing) and op.emergency_stop is not None
        else op
        for op in q.operations
    )
    return replace(
        q,
        config=cfg,
        ground_ranges=None,
        envelope=False,
        operations=operations,
        # the nominal comparison (no parameters): its own reach
        reach_bands=reach_bands_of(q) if case.parameters else (),
    )


def worst_stop_asked(q: LiftQuery) -> Slewing | Luffing | None:
    """The operation whose emergency stop is asked at the worst moment (at most one is)."""
    for op in q.operations:
        stop = op.emergency_stop if isinstance(op, Slewing | Luffing) else None
        if stop is not None and stop.at_s is None:
            return op  # type: ignore[return-value]
    return None


def _stop_of(stop: EmergencyStop, at_s: float | None) -> EmergencyStop | None:
    if stop.at_s is not None:  # a stop at a given moment stays as asked
        return stop
    return None if at_s is None else replace(stop, at_s=at_s)
