"""Whether the crane stands with an empty hook: every lift starts and ends with one (statics).

The static support forces with the hook block alone along the operation (and at its end pose
after a luff or a telescoping motion), judged against the reserve and, where it applies, the
ground's bearing: a case that fails here answers 0 kg (model/bracket.py).
"""

from __future__ import annotations

import math

import numpy as np

from model.layout import SUPPORT_NAMES
from model.operations import Luffing, Telescoping
from model.probe import Probe, bearing_applies, bearing_capacity_n
from model.static_limits import StaticSweep, forces_along, slew_angles_deg
from model.statics import support_forces_along_n
from model.types import LiftQuery


def empty_hook_forces_n(q: LiftQuery, sw: StaticSweep | None = None) -> np.ndarray:
    """empty_hook_poses' forces alone (rows, 4), N."""
    return empty_hook_poses(q, sw)[0]


def empty_hook_poses(q: LiftQuery, sw: StaticSweep | None = None) -> tuple[np.ndarray, list[str]]:
    """Static support forces (rows, 4), N, with an empty hook (the hook block alone), and where
    each row stands: along the operation's slew angles at its start (the sweep's unloaded rows:
    sw's, when given) and, after a luffing or telescoping motion, at its end elevation and boom
    length along the same angles: the load is set down there, and the crane may slew back empty.
    Luffing or telescoping back empty passes the poses between: at each angle the static forces
    are monotone in the elevation (and in the boom length), so the two ends bound one such
    motion (docs/model.md 11)."""
    angles = slew_angles_deg(q.operations, q.slew_start_deg)
    if sw is not None and sw.references:
        forces, (_, elevation, rope) = sw.forces_unloaded_n, sw.references[0]
    else:
        forces, (_, elevation, rope) = forces_along(
            q.config, 0.0, q.radius_m, q.boom_length_m, angles, q.rope_length_m
        )
    where = [f"at slew angle {a:.0f} deg" for a in angles]
    luff_deg = sum(op.angle_deg for op in q.operations if isinstance(op, Luffing))
    extend_m = sum(op.distance_m for op in q.operations if isinstance(op, Telescoping))
    if luff_deg == 0.0 and extend_m == 0.0:
        return np.asarray(forces), where
    end_angles = np.unique(angles)
    end = support_forces_along_n(
        q.config.with_(load_kg=0.0),
        q.boom_length_m + extend_m,
        elevation + math.radians(luff_deg),
        rope,
        [math.radians(a) for a in end_angles],
    )
    where += [f"at the end of the motion, slew angle {a:.0f} deg" for a in end_angles]
    return np.vstack([forces, end]), where


def stands_empty_hook(q: LiftQuery, forces_n: np.ndarray) -> bool:
    """Whether the crane stands with an empty hook, from its static support forces (rows, 4)
    along the operation (model.static_limits.empty_hook_poses): empty_hook_failure finds none."""
    return empty_hook_failure(q, forces_n) is None


def empty_hook_failure(
    q: LiftQuery, forces_n: np.ndarray, where: list[str] | None = None
) -> Probe | None:
    """Where the crane does not stand with an empty hook, the static evidence as a failed probe
    at no load (no simulation: result None), else None. Standing means every support at or
    above the reserve and, where the bearing applies, every pad within it, at every pose of
    forces_n (rows; where: their descriptions). Every lift starts and ends with an empty hook;
    static forces are affine in the load, so with this and the load itself kept, every load
    between is kept statically. A case that fails here may still keep a heavier load (the load
    relieves the counterweight's pads), which is why a check at the answer alone cannot clear
    it, and why its answer is 0 kg whatever a simulation at a load would show."""
    reserve = q.reserve.force_n
    shortfall = reserve - forces_n  # > 0: below the reserve (reported first: the crane tips)
    if np.max(shortfall) > 0.0:
        row, i = (int(k) for k in np.unravel_index(int(np.argmax(shortfall)), shortfall.shape))
        reason = (
            f"with an empty hook{_pose(where, row)}, support S{i} ({SUPPORT_NAMES[i]}) carries "
            f"{forces_n[row, i] / 1e3:.1f} kN, below the reserve {reserve / 1e3:.1f} kN (static)"
        )
        return Probe(0.0, False, -float(shortfall[row, i]), reason, None, "lift-off")
    if not bearing_applies(q):
        return None
    capacity = bearing_capacity_n(q)
    excess = forces_n - capacity  # >= 0: the pad's ground does not bear it
    if np.max(excess) < 0.0:
        return None
    row, i = (int(k) for k in np.unravel_index(int(np.argmax(excess / capacity)), excess.shape))
    reason = (
        f"with an empty hook{_pose(where, row)}, the pad under S{i} ({SUPPORT_NAMES[i]}) carries "
        f"{forces_n[row, i] / 1e3:.1f} kN, more than its ground bears ({capacity[i] / 1e3:.1f} "
        "kN, static)"
    )
    return Probe(0.0, False, -float(excess[row, i]), reason, None, "ground-bearing")


def _pose(where: list[str] | None, row: int) -> str:
    return f" {where[row]}" if where is not None else ""


__all__ = ["empty_hook_failure", "empty_hook_forces_n", "empty_hook_poses", "stands_empty_hook"]
