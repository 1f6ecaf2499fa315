"""Request bodies of ``/v1/max-load``, ``/v1/simulate`` and ``/v1/load-chart``.

Bounds are JSON Schema constraints (quoted back by the 422 handler). Ranges that depend on the
crane (boom length, capacity, drive speed maxima) are also checked against the chosen crane's
parameter set; the schema holds the envelope over the shipped cranes.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Annotated, Any, Literal

from pydantic import (
    AfterValidator,
    Discriminator,
    Field,
    Strict,
    Tag,
    WithJsonSchema,
    field_validator,
    model_validator,
)

from app.api.schemas.base import StrictInput
from app.services import model_bridge as mb

C_LO, C_HI = mb.COMPRESSIBILITY_RANGE
B_LO, B_HI = mb.BOOM_LENGTH_RANGE_M
SLOPE = mb.SLOPE_MAX_DEG


def _known(names: tuple[str, ...], what: str) -> Callable[[str], str]:
    def check(value: str) -> str:
        if value not in names:
            raise ValueError(f"unknown {what} {value!r}; known: {', '.join(names)}")
        return value

    return check


def _enum(names: tuple[str, ...]) -> WithJsonSchema:
    return WithJsonSchema({"type": "string", "enum": list(names)})


CraneId = Annotated[str, AfterValidator(_known(mb.CRANE_IDS, "crane")), _enum(mb.CRANE_IDS)]
GroundClassName = Annotated[
    str,
    AfterValidator(_known(mb.GROUND_CLASS_NAMES, "ground class")),
    _enum(mb.GROUND_CLASS_NAMES),
]
VariantName = Annotated[
    str, AfterValidator(_known(mb.VARIANT_NAMES, "model variant")), _enum(mb.VARIANT_NAMES)
]


def _bounded(lo: float, hi: float) -> Any:
    return Field(ge=lo, le=hi, allow_inf_nan=False)


Compressibility = Annotated[float, Strict(), _bounded(C_LO, C_HI)]
Radius = Annotated[float, Strict(), _bounded(2.5, 30.0)]
BoomLength = Annotated[float, Strict(), _bounded(B_LO, B_HI)]
Angle360 = Annotated[float, Strict(), _bounded(-360.0, 360.0)]
SlopeAngle = Annotated[float, Strict(), _bounded(-SLOPE, SLOPE)]
Ramp = Annotated[float, Strict(), _bounded(0.1, 30.0)]
StartTime = Annotated[float, Strict(), _bounded(0.0, 120.0)]
SwayAngle = Annotated[float, Strict(), _bounded(-20.0, 20.0)]
AngularSpeed = Annotated[float, Strict(), Field(gt=0.0, le=1.0, allow_inf_nan=False)]
HoistSpeed = Annotated[float, Strict(), Field(gt=0.0, le=3.0, allow_inf_nan=False)]
TravelSpeed = Annotated[float, Strict(), Field(gt=0.0, le=10.0, allow_inf_nan=False)]

C_TEXT = f"MN/m3, {C_LO:g} to {C_HI:g} (the range the model was validated for)"
RAMP_TEXT = "Acceleration (= deceleration) ramp time, s, 0.1 to 30; null: the crane's default."
START_TEXT = "Time the drive starts, s after t = 0, 0 to 120."


def _speed_text(what: str, unit: str, parameter: str) -> str:
    return (
        f"{what} speed, {unit}, > 0 and at most the crane's {parameter} "
        "(GET /v1/cranes/{id}); null: the crane's default."
    )


def _number_or_list(value: Any) -> str:
    return "list" if isinstance(value, list) else "number"


CompressibilityInput = Annotated[
    Annotated[Compressibility, Tag("number")]
    | Annotated[list[Compressibility], Tag("list"), Field(min_length=4, max_length=4)],
    Discriminator(_number_or_list),
]


class GroundIn(StrictInput):
    """The ground under the supports: a compressibility, a named class, or both."""

    compressibility_mn_per_m3: CompressibilityInput | None = Field(
        default=None,
        description=f"Ground compressibility (modulus of subgrade reaction) c_p, {C_TEXT}: one "
        "number for all four supports, or four numbers in support order [S0 front-left, "
        "S1 rear-left, S2 rear-right, S3 front-right]. Overrides the class's value.",
    )
    ground_class: GroundClassName | None = Field(
        default=None,
        description="Named ground class (GET /v1/ground-classes): sets the compressibility "
        "(unless given) and the allowable bearing pressure (kPa) for the pad-pressure warnings.",
    )

    @model_validator(mode="after")
    def _one_given(self) -> GroundIn:
        if self.compressibility_mn_per_m3 is None and self.ground_class is None:
            raise ValueError("give compressibility_mn_per_m3, ground_class, or both")
        return self


class SlopeIn(StrictInput):
    longitudinal_deg: SlopeAngle = Field(
        default=0.0,
        description=f"Ground slope along the carrier (paper alpha_1), deg, +-{SLOPE:g}.",
    )
    transverse_deg: SlopeAngle = Field(
        default=0.0,
        description=f"Ground slope across the carrier (paper alpha_2), deg, +-{SLOPE:g}.",
    )


class ReserveIn(StrictInput):
    """Minimum support force kept: max(force_n, fraction_of_static x static force)."""

    force_n: Annotated[float, Strict(), _bounded(0.0, 2e5)] = Field(
        default=0.0, description="Minimum force kept on every support, N, 0 to 200000."
    )
    fraction_of_static: Annotated[float, Strict(), _bounded(0.0, 0.9)] = Field(
        default=0.0,
        description="Minimum force kept, as a fraction of each support's static force, 0 to 0.9.",
    )


class StaticOp(StrictInput):
    """No motion: the crane holds the load."""

    type: Literal["static"] = Field(description="Operation type.")


class SlewingOp(StrictInput):
    """Slew the superstructure (+: from over the rear towards the right)."""

    type: Literal["slewing"] = Field(description="Operation type.")
    angle_deg: Angle360 = Field(default=120.0, description="Slewing angle, deg, -360 to 360.")
    speed_rad_per_s: AngularSpeed | None = Field(
        default=None,
        description=_speed_text("Slewing", "rad/s", "slewing_speed_max_rad_per_s")
        + " The paper's speed is 0.0675.",
    )
    ramp_s: Ramp | None = Field(default=None, description=RAMP_TEXT)
    start_s: StartTime = Field(default=0.0, description=START_TEXT)


class LuffingOp(StrictInput):
    """Change the boom elevation (+: raise the boom, the radius shrinks)."""

    type: Literal["luffing"] = Field(description="Operation type.")
    angle_deg: Annotated[float, Strict(), _bounded(-80.0, 80.0)] = Field(
        default=-10.0, description="Elevation change, deg, -80 to 80 (+: raise)."
    )
    speed_rad_per_s: AngularSpeed | None = Field(
        default=None, description=_speed_text("Luffing", "rad/s", "luffing_speed_max_rad_per_s")
    )
    ramp_s: Ramp | None = Field(default=None, description=RAMP_TEXT)
    start_s: StartTime = Field(default=0.0, description=START_TEXT)


class HoistingOp(StrictInput):
    """Hoist (+) or lower (-) the hook; optionally lift a load resting on the ground."""

    type: Literal["hoisting"] = Field(description="Operation type.")
    distance_m: Annotated[float, Strict(), _bounded(-30.0, 30.0)] = Field(
        default=1.0, description="Hook travel, m, -30 to 30 (+: up)."
    )
    speed_m_per_s: HoistSpeed | None = Field(
        default=None, description=_speed_text("Hoisting", "m/s", "hoisting_speed_max_m_per_s")
    )
    ramp_s: Ramp | None = Field(default=None, description=RAMP_TEXT)
    start_s: StartTime = Field(default=0.0, description=START_TEXT)
    load_on_ground: Annotated[bool, Strict()] = Field(
        default=False,
        description="true: the load starts on the ground with a slack rope and is lifted off; "
        "false: it hangs on a tight rope from the start.",
    )
    slack_m: Annotated[float, Strict(), _bounded(0.0, 1.0)] = Field(
        default=0.05, description="Slack rope taken in before the load lifts, m, 0 to 1."
    )


class TelescopingOp(StrictInput):
    """Extend (+) or retract (-) the telescopic boom."""

    type: Literal["telescoping"] = Field(description="Operation type.")
    distance_m: Annotated[float, Strict(), _bounded(-12.5, 12.5)] = Field(
        default=1.0, description="Boom length change, m, -12.5 to 12.5 (+: extend)."
    )
    speed_m_per_s: HoistSpeed | None = Field(
        default=None,
        description=_speed_text("Telescoping", "m/s", "telescoping_speed_max_m_per_s"),
    )
    ramp_s: Ramp | None = Field(default=None, description=RAMP_TEXT)
    start_s: StartTime = Field(default=0.0, description=START_TEXT)


class DrivingOp(StrictInput):
    """Drive the carrier on its tyres (pick and carry): needs support 'tyres'."""

    type: Literal["driving"] = Field(description="Operation type.")
    distance_m: Annotated[float, Strict(), _bounded(-50.0, 50.0)] = Field(
        default=5.0, description="Travel distance, m, -50 to 50 (+: forwards)."
    )
    speed_m_per_s: TravelSpeed | None = Field(
        default=None, description=_speed_text("Travel", "m/s", "travel_speed_max_m_per_s")
    )
    ramp_s: Ramp | None = Field(default=None, description=RAMP_TEXT)
    start_s: StartTime = Field(default=0.0, description=START_TEXT)


AnyOperation = Annotated[
    StaticOp | SlewingOp | LuffingOp | HoistingOp | TelescopingOp | DrivingOp,
    Field(discriminator="type"),
]


def _one_or_many(value: Any) -> str:
    return "many" if isinstance(value, list) else "one"


OperationInput = Annotated[
    Annotated[AnyOperation, Tag("one")]
    | Annotated[list[AnyOperation], Tag("many"), Field(min_length=1, max_length=6)],
    Discriminator(_one_or_many),
]


class CommonIn(StrictInput):
    """Inputs shared by max-load, simulate and load-chart."""

    ground: GroundIn = Field(description="The ground under the supports.")
    operation: OperationInput = Field(
        description="The operation: one object with a `type` (static, slewing, luffing, "
        "hoisting, telescoping, driving) and its parameters, or a list of 1 to 6 of them "
        "performed together (at most one per drive).",
    )
    crane: CraneId = Field(default=mb.DEFAULT_CRANE, description="Crane id (GET /v1/cranes).")
    model: VariantName = Field(
        default="full",
        description="Model variant (GET /v1/models): 'full' or a reduced model of the paper.",
    )
    support: Literal["outriggers", "tyres"] = Field(
        default="outriggers", description="What the crane stands on: outriggers or tyres."
    )
    slope: SlopeIn = Field(default_factory=SlopeIn, description="Ground slope, deg.")
    reserve: ReserveIn = Field(
        default_factory=ReserveIn, description="Support force to keep in reserve, N."
    )
    slew_start_deg: Angle360 = Field(
        default=0.0,
        description="Slewing angle at the start, deg, -360 to 360 (0: boom over the rear).",
    )
    rope_length_m: Annotated[float, Strict(), _bounded(0.5, 60.0)] | None = Field(
        default=None,
        description="Rope length, boom tip to load centre, m, 0.5 to 60; null: the load "
        "centre 1.5 m above the ground.",
    )


RADIUS_TEXT = "Loaded radius (slewing axis to hook), m, 2.5 to 30; must be reachable."
BOOM_TEXT = (
    f"Telescopic boom length, m, within the crane's range ({B_LO:g} to {B_HI:g} m over the "
    "shipped cranes; GET /v1/cranes/{id})."
)


class MaxLoadIn(CommonIn):
    radius_m: Radius = Field(description=RADIUS_TEXT)
    boom_length_m: BoomLength = Field(description=BOOM_TEXT)


class SimulateIn(MaxLoadIn):
    load_kg: Annotated[float, Strict(), _bounded(0.0, mb.LOAD_MAX_KG)] = Field(
        description="Payload (the model adds the hook block), kg, 0 to the crane's rated "
        f"capacity ({mb.LOAD_MAX_KG:g} kg over the shipped cranes)."
    )
    duration_s: Annotated[float, Strict(), _bounded(0.1, 600.0)] | None = Field(
        default=None,
        description="Simulated time, s, 0.1 to 600; null: the motion plus a run-out of 1.5 "
        "load-sway periods (at least 5 s).",
    )
    initial_sway_deg: tuple[SwayAngle, SwayAngle] = Field(
        default=(0.0, 0.0),
        description="Initial load sway [in the luffing plane, across it], deg, each -20 to 20.",
    )
    sample_interval_s: Annotated[float, Strict(), _bounded(0.005, 1.0)] = Field(
        default=0.05,
        description=f"Output sample interval, s, 0.005 to 1; at most {mb.MAX_SAMPLES} samples "
        "(duration / interval + 1) per answer.",
    )


class LoadChartIn(CommonIn):
    radii_m: list[Radius] = Field(
        min_length=1,
        max_length=12,
        description="Radii, m, 1 to 12 distinct values, each 2.5 to 30.",
    )
    boom_lengths_m: list[BoomLength] = Field(
        min_length=1,
        max_length=8,
        description=f"Boom lengths, m, 1 to 8 distinct values, each {B_LO:g} to {B_HI:g}.",
    )

    @field_validator("radii_m", "boom_lengths_m")
    @classmethod
    def _distinct(cls, values: list[float]) -> list[float]:
        if len(set(values)) != len(values):
            raise ValueError("the values must be distinct")
        return values
