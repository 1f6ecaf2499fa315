"""``/v1/capacity-around``: the max-load request plus the motion's angular step, and the answer
validated straight from the model's ``CapacityAround`` (model/capacity_around.py).

Angles: slew position, deg, 0 over the rear, 90 over the right side, 180 over the front. For a
slewing operation the angle of the motion curve is where the slew STARTS.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import Field

from app.api.schemas.answers import Answer, Bracket, Finite, Support, Versions, meant
from app.api.schemas.requests import MaxLoadIn
from model import meanings

MotionStep = Literal[30, 45, 60, 90]


class CapacityAroundIn(MaxLoadIn):
    """A max-load request; its slew_start_deg is the position asked (always sampled)."""

    motion_step_deg: MotionStep = Field(
        default=30,
        description="Finest step of the planned-motion samples, deg: 30, 45, 60 or 90. The "
        "service coarsens it (and says so in warnings) to stay within its time limit.",
    )


@meant(meanings.ANGLE_LOAD)
class AngleLoadOut(Answer):
    slew_deg: float
    max_load_kg: float
    limit: str
    governing_support: Support
    source: str


@meant(meanings.MOTION_SAMPLE)
class MotionSampleOut(Answer):
    slew_start_deg: float
    source: str
    max_load_kg: float
    limit: str
    governing_support: Support
    bracket_kg: Bracket
    nominal_max_load_kg: Finite = None
    governing_case_label: str | None = None
    static_along_path_kg: float
    simulations: int
    elapsed_s: float


@meant(meanings.CAPACITY_AROUND)
class CapacityAroundOut(Answer):
    """The permitted load as a function of the slew position."""

    static_hold: list[AngleLoadOut]
    static_minimum: AngleLoadOut
    motion: list[MotionSampleOut]
    motion_band: list[AngleLoadOut]
    angle_is_slew_start: bool
    slew_travel_deg: float
    static_step_deg: float
    motion_step_deg: float
    capacity_kg: float
    simulations: int
    elapsed_s: float
    warnings: list[str]
    versions: Versions
    inputs: dict[str, Any] = Field(default_factory=dict, description="The normalised request.")
    cached: bool = Field(default=False, description="True: served from the result cache.")
