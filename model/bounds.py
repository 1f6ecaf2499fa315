"""Every bound on a request's inputs, declared once, with its unit.

The numbers the model checks with stay where the model checks (validated_range, operations,
crane data); this module names them as ``Bound``s, and adds the envelopes only the request
schemas enforce. A ``Bound`` is annotated-types metadata (``Annotated[float, RADIUS_M]``), so the
request schemas, and from them the OpenAPI document and its 422 bodies, inherit it unchanged;
``python -m model.bounds`` prints the table in docs/architecture.md. Light: no compiled model.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

from annotated_types import Ge, GroupedMetadata, Gt, Le

from model.crane import catalogue
from model.emergency import STOP_RAMP_RANGE_S
from model.operations import MAX_MOTION_S, RAMP_RANGE_S, START_RANGE_S
from model.parameter_spec import SPEC
from model.validated_range import (
    COMPRESSIBILITY_MN_PER_M3,
    DURATION_RANGE_S,
    MAT_AREA_M2,
    SLOPE_DEG,
)


@dataclass(frozen=True)
class Bound(GroupedMetadata):
    """``lo <= value <= hi`` (``above``: ``lo < value``), in ``unit``."""

    lo: float
    hi: float
    unit: str
    above: bool = False
    source: str = "model.bounds"  # where the number is written (the model checks it there)

    def __iter__(self) -> Iterator[object]:
        yield Gt(self.lo) if self.above else Ge(self.lo)
        yield Le(self.hi)

    @property
    def range(self) -> tuple[float, float]:
        return self.lo, self.hi

    def __str__(self) -> str:
        """As the schemas' descriptions quote it, unit first: ``m, 2.5 to 30``."""
        return f"{self.unit}, {self.numbers}" if self.unit else self.numbers

    @property
    def numbers(self) -> str:
        low = f"> {self.lo:g} and at most" if self.above else f"{self.lo:g} to"
        return f"{low} {self.hi:g}"

    @property
    def span(self) -> str:
        """Unit last: ``2.5 to 30 m``."""
        return f"{self.numbers} {self.unit}".rstrip()


def _speed(parameter: str) -> Bound:
    """Above 0, up to the highest maximum a crane's parameter set may declare."""
    unit, _, hi = SPEC[parameter]
    return Bound(0.0, hi, unit, above=True, source=f"model.crane.SPEC: {parameter}")


_CRANES = catalogue().values()

# Envelopes over the shipped cranes; each crane's own range is checked by the model.
_DATA = "the shipped cranes' data"
BOOM_LENGTH_M = Bound(
    min(c["boom_length_min_m"] for c in _CRANES),
    max(c["boom_length_max_m"] for c in _CRANES),
    "m",
    source=_DATA,
)
LOAD_KG = Bound(0.0, max(c["rated_capacity_kg"] for c in _CRANES), "kg", source=_DATA)
RADIUS_M = Bound(2.5, 30.0, "m")  # reachability is the model's (statics)
ROPE_LENGTH_M = Bound(0.5, 60.0, "m")
# A rope length not given puts the load centre this far above the ground (model.statics reads
# it from here; the request's description quotes it)
LOAD_CLEARANCE_M = 1.5

# The validated range (model/validated_range.py) and the drives (model/operations.py)
_RANGE, _OPS = "model.validated_range", "model.operations"
COMPRESSIBILITY = Bound(*COMPRESSIBILITY_MN_PER_M3, "MN/m3", source=_RANGE)
MAT_AREA = Bound(*MAT_AREA_M2, "m2", source=_RANGE)
SLOPE = Bound(-SLOPE_DEG, SLOPE_DEG, "deg", source=_RANGE)
DURATION_S = Bound(*DURATION_RANGE_S, "s", source=_RANGE)
RAMP_S = Bound(*RAMP_RANGE_S, "s", source=_OPS)
START_S = Bound(*START_RANGE_S, "s", source=_OPS)
# a brake during the longest motion simulated
STOP_AT_S = Bound(0.0, MAX_MOTION_S, "s", source=f"{_OPS}.MAX_MOTION_S")
STOP_RAMP_S = Bound(*STOP_RAMP_RANGE_S, "s", source="model.emergency")

# The ground and the reserve
ALLOWABLE_KPA = Bound(20.0, 5000.0, "kPa")
RESERVE_FORCE_N = Bound(0.0, 2e5, "N")
RESERVE_FRACTION = Bound(0.0, 0.9, "")

# Operations: travel per drive, speeds up to the crane data's own bounds (model/crane.py)
SLEW_ANGLE_DEG = Bound(-360.0, 360.0, "deg")  # also the slewing angle at the start
LUFF_ANGLE_DEG = Bound(-80.0, 80.0, "deg")
HOIST_DISTANCE_M = Bound(-30.0, 30.0, "m")
_SPAN = BOOM_LENGTH_M.hi - BOOM_LENGTH_M.lo  # the shipped cranes' boom span
TELESCOPE_DISTANCE_M = Bound(-_SPAN, _SPAN, "m", source=_DATA)
DRIVE_DISTANCE_M = Bound(-50.0, 50.0, "m")
SLACK_M = Bound(0.0, 1.0, "m")
SLEW_SPEED = _speed("slewing_speed_max_rad_per_s")
LUFF_SPEED = _speed("luffing_speed_max_rad_per_s")
HOIST_SPEED = _speed("hoisting_speed_max_m_per_s")
TELESCOPE_SPEED = _speed("telescoping_speed_max_m_per_s")
TRAVEL_SPEED = _speed("travel_speed_max_m_per_s")

# A simulation's output
SWAY_DEG = Bound(-20.0, 20.0, "deg")  # initial sway (the validated range allows 25 deg)
SAMPLE_INTERVAL_S = Bound(0.005, 1.0, "s")
MAX_SAMPLES = 20_000  # samples (duration / interval + 1) of one simulation answer


def table() -> str:
    """The bounds as a Markdown table (docs/architecture.md)."""
    rows = [
        f"| `{name}` | {bound} | {bound.source} |"
        for name, bound in globals().items()
        if isinstance(bound, Bound) and not name.startswith("_")
    ]
    head = ["| bound | unit, range | written in |", "| --- | --- | --- |"]
    return "\n".join([*head, *rows, f"\nAt most {MAX_SAMPLES} samples per simulation answer."])


if __name__ == "__main__":
    print(table())
