"""Operations as the client writes them; each converts itself into the model's operation."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import Discriminator, Field, Tag
from typing_extensions import TypeAliasType

from app.api.schemas.fields import Bounded, Items, StrictInput, shape_tag
from model import bounds
from model.emergency import STOP_RAMP_DEFAULT_S, EmergencyStop
from model.operations import (
    Driving,
    Hoisting,
    Luffing,
    Operation,
    Slewing,
    Static,
    Telescoping,
)

Angle360 = Annotated[float, Bounded.of(bounds.SLEW_ANGLE_DEG)]
Ramp = Annotated[float, Bounded.of(bounds.RAMP_S)]
StartTime = Annotated[float, Bounded.of(bounds.START_S)]
RAMP_TEXT = f"Acceleration (= deceleration) ramp time, {bounds.RAMP_S}; null: the crane's default."
START_TEXT = f"Time the drive starts, s after t = 0, {bounds.START_S.numbers}."
DriveLawIn = Literal["profile", "engine"]
DRIVE_LAW_TEXT = (
    "'profile' (default): the drive follows a ramped speed profile. 'engine': the paper's drive "
    "law, its motor characteristic minus friction (docs/model.md 4.1): the speed is then the "
    "no-load speed the lever sets, ramp_s the start-up time, and the operator releases at the "
    "target onto the brake."
)


class EmergencyStopIn(StrictInput):
    """The brake stops this drive during its motion (docs/model.md 8.3)."""

    at_s: Annotated[float, Bounded.of(bounds.STOP_AT_S)] | Literal["worst"] = Field(
        default="worst",
        description="When the brake is applied, s after the operation starts, "
        f"{bounds.STOP_AT_S.numbers}; "
        "'worst': at the worst moment (the answer is then the minimum over the candidate "
        "moments and the motion without a stop).",
    )
    ramp_s: Annotated[float, Bounded.of(bounds.STOP_RAMP_S)] = Field(
        default=STOP_RAMP_DEFAULT_S,
        description=f"Time the brake takes to stop the drive from full speed, "
        f"{bounds.STOP_RAMP_S}.",
    )

    def model(self) -> EmergencyStop:
        return EmergencyStop(None if self.at_s == "worst" else float(self.at_s), self.ramp_s)


def _speed_text(what: str, unit: str, parameter: str) -> str:
    return (
        f"{what} speed, {unit}, > 0 and at most the crane's {parameter} "
        "(GET /v1/cranes/{id}); null: the crane's default."
    )


class OperationIn(StrictInput):
    type: str

    def model(self) -> Operation:
        fields = self.model_dump(exclude={"type", "emergency_stop"})
        stop = getattr(self, "emergency_stop", None)
        if stop is not None:
            fields["emergency_stop"] = stop.model()
        operation: Operation = MODEL_TYPES[self.type](**fields)
        return operation


class StaticOp(OperationIn):
    """No motion: the crane holds the load."""

    type: Literal["static"] = Field(description="Operation type.")


class SlewingOp(OperationIn):
    """Slew the superstructure (+: from over the rear towards the right)."""

    type: Literal["slewing"] = Field(description="Operation type.")
    angle_deg: Angle360 = Field(
        default=120.0, description=f"Slewing angle, {bounds.SLEW_ANGLE_DEG}."
    )
    speed_rad_per_s: Annotated[float, Bounded.of(bounds.SLEW_SPEED)] | None = Field(
        default=None,
        description=_speed_text("Slewing", "rad/s", "slewing_speed_max_rad_per_s")
        + " The paper's speed is 0.0675.",
    )
    ramp_s: Ramp | None = Field(default=None, description=RAMP_TEXT)
    start_s: StartTime = Field(default=0.0, description=START_TEXT)
    drive_law: DriveLawIn = Field(default="profile", description=DRIVE_LAW_TEXT)
    emergency_stop: EmergencyStopIn | None = Field(
        default=None, description="An emergency stop of this drive (null: none)."
    )


class LuffingOp(OperationIn):
    """Change the boom elevation (+: raise the boom, the radius shrinks)."""

    type: Literal["luffing"] = Field(description="Operation type.")
    angle_deg: Annotated[float, Bounded.of(bounds.LUFF_ANGLE_DEG)] = Field(
        default=-10.0, description=f"Elevation change, {bounds.LUFF_ANGLE_DEG} (+: raise)."
    )
    speed_rad_per_s: Annotated[float, Bounded.of(bounds.LUFF_SPEED)] | None = Field(
        default=None, description=_speed_text("Luffing", "rad/s", "luffing_speed_max_rad_per_s")
    )
    ramp_s: Ramp | None = Field(default=None, description=RAMP_TEXT)
    start_s: StartTime = Field(default=0.0, description=START_TEXT)
    drive_law: DriveLawIn = Field(default="profile", description=DRIVE_LAW_TEXT)
    emergency_stop: EmergencyStopIn | None = Field(
        default=None, description="An emergency stop of this drive (null: none)."
    )


class HoistingOp(OperationIn):
    """Hoist (+) or lower (-) the hook; optionally lift a load resting on the ground."""

    type: Literal["hoisting"] = Field(description="Operation type.")
    distance_m: Annotated[float, Bounded.of(bounds.HOIST_DISTANCE_M)] = Field(
        default=1.0, description=f"Hook travel, {bounds.HOIST_DISTANCE_M} (+: up)."
    )
    speed_m_per_s: Annotated[float, Bounded.of(bounds.HOIST_SPEED)] | None = Field(
        default=None, description=_speed_text("Hoisting", "m/s", "hoisting_speed_max_m_per_s")
    )
    ramp_s: Ramp | None = Field(default=None, description=RAMP_TEXT)
    start_s: StartTime = Field(default=0.0, description=START_TEXT)
    drive_law: DriveLawIn = Field(default="profile", description=DRIVE_LAW_TEXT)
    load_on_ground: bool = Field(
        default=False,
        strict=True,
        description="true: the load starts on the ground with a slack rope and is lifted off; "
        "false: it hangs on a tight rope from the start.",
    )
    slack_m: Annotated[float, Bounded.of(bounds.SLACK_M)] = Field(
        default=0.05, description=f"Slack rope taken in before the load lifts, {bounds.SLACK_M}."
    )


class TelescopingOp(OperationIn):
    """Extend (+) or retract (-) the telescopic boom."""

    type: Literal["telescoping"] = Field(description="Operation type.")
    distance_m: Annotated[float, Bounded.of(bounds.TELESCOPE_DISTANCE_M)] = Field(
        default=1.0, description=f"Boom length change, {bounds.TELESCOPE_DISTANCE_M} (+: extend)."
    )
    speed_m_per_s: Annotated[float, Bounded.of(bounds.TELESCOPE_SPEED)] | None = Field(
        default=None,
        description=_speed_text("Telescoping", "m/s", "telescoping_speed_max_m_per_s"),
    )
    ramp_s: Ramp | None = Field(default=None, description=RAMP_TEXT)
    start_s: StartTime = Field(default=0.0, description=START_TEXT)
    drive_law: DriveLawIn = Field(default="profile", description=DRIVE_LAW_TEXT)


class DrivingOp(OperationIn):
    """Drive the carrier on its tyres (pick and carry): needs support 'tyres'."""

    type: Literal["driving"] = Field(description="Operation type.")
    distance_m: Annotated[float, Bounded.of(bounds.DRIVE_DISTANCE_M)] = Field(
        default=5.0, description=f"Travel distance, {bounds.DRIVE_DISTANCE_M} (+: forwards)."
    )
    speed_m_per_s: Annotated[float, Bounded.of(bounds.TRAVEL_SPEED)] | None = Field(
        default=None, description=_speed_text("Travel", "m/s", "travel_speed_max_m_per_s")
    )
    ramp_s: Ramp | None = Field(default=None, description=RAMP_TEXT)
    start_s: StartTime = Field(default=0.0, description=START_TEXT)
    drive_law: DriveLawIn = Field(default="profile", description=DRIVE_LAW_TEXT)


SCHEMAS: dict[str, type[OperationIn]] = {
    "static": StaticOp,
    "slewing": SlewingOp,
    "luffing": LuffingOp,
    "hoisting": HoistingOp,
    "telescoping": TelescopingOp,
    "driving": DrivingOp,
}
MODEL_TYPES: dict[str, Any] = {
    "static": Static,
    "slewing": Slewing,
    "luffing": Luffing,
    "hoisting": Hoisting,
    "telescoping": Telescoping,
    "driving": Driving,
}


def _type_tag(value: Any) -> str | None:
    kind = value.get("type") if isinstance(value, dict) else None
    return f"<{kind}>" if isinstance(kind, str) and kind in SCHEMAS else None


TYPES_TEXT = ", ".join(SCHEMAS)
AnyOperation = TypeAliasType(
    "AnyOperation",
    Annotated[
        Annotated[StaticOp, Tag("<static>")]
        | Annotated[SlewingOp, Tag("<slewing>")]
        | Annotated[LuffingOp, Tag("<luffing>")]
        | Annotated[HoistingOp, Tag("<hoisting>")]
        | Annotated[TelescopingOp, Tag("<telescoping>")]
        | Annotated[DrivingOp, Tag("<driving>")],
        Discriminator(
            _type_tag,
            custom_error_type="operation_type",
            custom_error_message=f"Input should be an object whose type is one of: {TYPES_TEXT}",
            custom_error_context={"field": "type", "allowed": f"type one of: {TYPES_TEXT}"},
        ),
    ],
)
OperationInput = Annotated[
    Annotated[AnyOperation, Tag("<one>")]
    | Annotated[Annotated[list[AnyOperation], Items(1, 6, "an operation")], Tag("<many>")],
    Discriminator(shape_tag({list: "<many>"}, "<one>")),
]
