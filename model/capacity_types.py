"""What capacity around the crane answers (model/capacity_around.py): loads per slew angle.

Light: no compiled model, so the web process can shape the answer. Angles: slew position, deg, 0
over the rear, 90 over the right side, 180 over the front.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from model.types import EnvelopeCase


@dataclass(frozen=True)
class AngleLoad:
    """The permitted load at one slew angle (deg, 0 over the rear, 90 over the right side)."""

    slew_deg: float
    max_load_kg: float
    limit: str
    governing_support: int | None
    source: str  # "sample", "trough (refined)", "read between samples"


@dataclass(frozen=True)
class MotionSample:
    """max_load with the motion starting at ``slew_start_deg``: the search's own answer."""

    slew_start_deg: float
    source: str  # "grid", "asked", "static minimum", "slew ends at the static minimum"
    max_load_kg: float
    limit: str
    governing_support: int | None
    bracket_kg: tuple[float, float | None]
    nominal_max_load_kg: float | None
    governing_case_label: str | None
    static_along_path_kg: float  # the static hold capacity along the motion's path
    simulations: int
    elapsed_s: float
    # the governing case's values with no static effect (model.envelope.DYNAMIC_ONLY): the ends
    # its search found worse, which the estimates beside it are checked with
    dynamic_ends: tuple[tuple[str, float], ...] = ()
    # where a mass's or centre of gravity's end was confirmed worse by simulation
    # (model.confirm.MASS_TWIN) and that case governs: the estimates beside it are checked
    # with it too
    mass_twin: EnvelopeCase | None = None


@dataclass(frozen=True)
class CapacityAround:
    static_hold: list[AngleLoad]
    static_minimum: AngleLoad
    motion: list[MotionSample]
    motion_band: list[AngleLoad]  # the motion's safe reading at every static angle
    angle_is_slew_start: bool  # True for a slewing operation: the motion starts at the angle
    slew_travel_deg: float
    static_step_deg: float
    motion_step_deg: float
    capacity_kg: float
    simulations: int
    elapsed_s: float
    versions: dict[str, str]
    warnings: list[str] = field(default_factory=list)
