"""``/v1/capacity-around``: the max-load request plus the motion's angular step, and the answer
validated straight from the model's ``CapacityAround`` (model/capacity_around.py).

Angles: slew position, deg, 0 over the rear, 90 over the right side, 180 over the front. For a
slewing operation the angle of the motion curve is where the slew STARTS.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BeforeValidator, Field

from app.api.schemas.answers import Answer, Finite, Support, Versions, _bracket
from app.api.schemas.requests import MaxLoadIn

MotionStep = Literal[30, 45, 60, 90]
READING = (
    "Between two samples read the LOWER neighbour (static hold: every trough is a sample, so "
    "the curve is monotone between samples); motion_band gives the motion's safe reading."
)


class CapacityAroundIn(MaxLoadIn):
    """A max-load request; its slew_start_deg is the position asked (always sampled)."""

    motion_step_deg: MotionStep = Field(
        default=30,
        description="Finest step of the planned-motion samples, deg: 30, 45, 60 or 90. The "
        "service coarsens it (and says so in warnings) to stay within its time limit.",
    )


class AngleLoadOut(Answer):
    slew_deg: float = Field(description="Slew position, deg (0 rear, 90 right, 180 front).")
    max_load_kg: float = Field(description="Permitted load there, kg.")
    limit: str = Field(description="What limits it ('lift-off', 'capacity', 'unstable', ...).")
    governing_support: Support = Field(description="The support that governs (null: none).")
    source: str = Field(description="'sample', 'trough (refined)' or 'read between samples'.")


class MotionSampleOut(Answer):
    slew_start_deg: float = Field(description="Where the motion starts, deg.")
    source: str = Field(
        description="Why sampled: 'grid', 'asked', 'static minimum', 'slew ends at the static "
        "minimum'."
    )
    max_load_kg: float = Field(description="max-load's answer with the motion starting here, kg.")
    limit: str = Field(description="What limits it (as in /v1/max-load).")
    governing_support: Support = Field(description="The support that governs.")
    bracket_kg: Annotated[tuple[float, float | None], BeforeValidator(_bracket)] = Field(
        description="[safe, lifting] loads of that search, kg."
    )
    nominal_max_load_kg: Finite = Field(
        default=None, description="With nominal parameters at the governing ground, kg."
    )
    governing_case_label: str | None = Field(
        default=None, description="The envelope case that governs there."
    )
    static_along_path_kg: float = Field(
        description="The static hold capacity along the motion's path, kg."
    )
    simulations: int = Field(description="Simulations of that search.")
    elapsed_s: float = Field(description="Time of that search, s.")


class CapacityAroundOut(Answer):
    """The permitted load as a function of the slew position."""

    static_hold: list[AngleLoadOut] = Field(
        description=f"Static hold (no motion), every static_step_deg plus its troughs. {READING}"
    )
    static_minimum: AngleLoadOut = Field(description="The static hold's minimum over 360 deg.")
    motion: list[MotionSampleOut] = Field(
        description="The planned motion: one max-load search per sampled start angle."
    )
    motion_band: list[AngleLoadOut] = Field(
        description="The planned motion read safely at every static_hold angle: a sample, or "
        "the lower of the lower neighbour and the static capacity along the path times the "
        "neighbours' lower dynamic ratio."
    )
    angle_is_slew_start: bool = Field(
        description="True (a slewing operation): the motion curve's angle is where it starts."
    )
    slew_travel_deg: float = Field(description="Slewing travel of the operation, deg (signed).")
    static_step_deg: float = Field(description="Step of the static samples, deg.")
    motion_step_deg: float = Field(description="Step of the motion samples used, deg.")
    capacity_kg: float = Field(description="Structural capacity, kg.")
    simulations: int = Field(description="Simulations run in all.")
    elapsed_s: float = Field(description="Computation time, s.")
    warnings: list[str] = Field(description="E.g. the motion step was coarsened.")
    versions: Versions = Field(description="What the answer was computed with.")
    inputs: dict[str, Any] = Field(default_factory=dict, description="The normalised request.")
    cached: bool = Field(default=False, description="True: served from the result cache.")

    @classmethod
    def of(cls, answer: object, inputs: dict[str, Any], cached: bool) -> CapacityAroundOut:
        return cls.model_validate(answer).model_copy(update={"inputs": inputs, "cached": cached})
