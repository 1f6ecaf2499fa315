"""Operations as the client writes them; each converts itself into the model's operation."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import Discriminator, Field, Tag
from typing_extensions import TypeAliasType

from app.api.schemas.fields import Bounded, Items, StrictInput, shape_tag
from model.emergency import STOP_RAMP_DEFAULT_S, EmergencyStop
from model.operations import (
    RAMP_RANGE_S,
    START_RANGE_S,
    Driving,
    Hoisting,
    Luffing,
    Operation,
    Slewing,
    Static,
    Telescoping,
)

Angle360 = Annotated[float, Bounded(-360.0, 360.0)]
Ramp = Annotated[float, Bounded(*RAMP_RANGE_S)]
StartTime = Annotated[float, Bounded(*START_RANGE_S)]
RAMP_TEXT = (
    f"Acceleration (= deceleration) ramp time, s, {RAMP_RANGE_S[0]:g} to {RAMP_RANGE_S[1]:g}; "
    "null: the crane's default."
)
START_TEXT = f"Time the drive starts, s after t = 0, {START_RANGE_S[0]:g} to {START_RANGE_S[1]:g}."


class EmergencyStopIn(StrictInput):
    """The brake stops this drive during its motion (docs/model.md 8.3)."""

    at_s: Annotated[float, Bounded(0.0, 300.0)] | Literal["worst"] = Field(
        default="worst",
        description="When the brake is applied, s after the operation starts, 0 to 300; "
        "'worst': at the worst moment (the answer is then the minimum over the candidate "
        "moments and the motion without a stop).",
    )
    ramp_s: Annotated[float, Bounded(0.05, 5.0)] = Field(
        default=STOP_RAMP_DEFAULT_S,
        description="Time the brake takes to stop the drive from full speed, s, 0.05 to 5.",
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
    angle_deg: Angle360 = Field(default=120.0, description="Slewing angle, deg, -360 to 360.")
    speed_rad_per_s: Annotated[float, Bounded(0.0, 1.0, above=True)] | None = Field(
        default=None,
        description=_speed_text("Slewing", "rad/s", "slewing_speed_max_rad_per_s")
        + " The paper's speed is 0.0675.",
    )
    ramp_s: Ramp | None = Field(default=None, description=RAMP_TEXT)
    start_s: StartTime = Field(default=0.0, description=START_TEXT)
    emergency_stop: EmergencyStopIn | None = Field(
        default=None, description="An emergency stop of this drive (null: none)."
    )


class LuffingOp(OperationIn):
    """Change the boom elevation (+: raise the boom, the radius shrinks)."""

    type: Literal["luffing"] = Field(description="Operation type.")
    angle_deg: Annotated[float, Bounded(-80.0, 80.0)] = Field(
        default=-10.0, description="Elevation change, deg, -80 to 80 (+: raise)."
    )
    speed_rad_per_s: Annotated[float, Bounded(0.0, 1.0, above=True)] | None = Field(
        default=None, description=_speed_text("Luffing", "rad/s", "luffing_speed_max_rad_per_s")
    )
    ramp_s: Ramp | None = Field(default=None, description=RAMP_TEXT)
    start_s: StartTime = Field(default=0.0, description=START_TEXT)
    emergency_stop: EmergencyStopIn | None = Field(
        default=None, description="An emergency stop of this drive (null: none)."
    )


class HoistingOp(OperationIn):
    """Hoist (+) or lower (-) the hook; optionally lift a load resting on the ground."""

    type: Literal["hoisting"] = Field(description="Operation type.")
    distance_m: Annotated[float, Bounded(-30.0, 30.0)] = Field(
        default=1.0, description="Hook travel, m, -30 to 30 (+: up)."
    )
    speed_m_per_s: Annotated[float, Bounded(0.0, 3.0, above=True)] | None = Field(
        default=None, description=_speed_text("Hoisting", "m/s", "hoisting_speed_max_m_per_s")
    )
    ramp_s: Ramp | None = Field(default=None, description=RAMP_TEXT)
    start_s: StartTime = Field(default=0.0, description=START_TEXT)
    load_on_ground: bool = Field(
        default=False,
        strict=True,
        description="true: the load starts on the ground with a slack rope and is lifted off; "
        "false: it hangs on a tight rope from the start.",
    )
    slack_m: Annotated[float, Bounded(0.0, 1.0)] = Field(
        default=0.05, description="Slack rope taken in before the load lifts, m, 0 to 1."
    )


class TelescopingOp(OperationIn):
    """Extend (+) or retract (-) the telescopic boom."""

    type: Literal["telescoping"] = Field(description="Operation type.")
    distance_m: Annotated[float, Bounded(-12.5, 12.5)] = Field(
        default=1.0, description="Boom length change, m, -12.5 to 12.5 (+: extend)."
    )
    speed_m_per_s: Annotated[float, Bounded(0.0, 3.0, above=True)] | None = Field(
        default=None,
        description=_speed_text("Telescoping", "m/s", "telescoping_speed_max_m_per_s"),
    )
    ramp_s: Ramp | None = Field(default=None, description=RAMP_TEXT)
    start_s: StartTime = Field(default=0.0, description=START_TEXT)


class DrivingOp(OperationIn):
    """Drive the carrier on its tyres (pick and carry): needs support 'tyres'."""

    type: Literal["driving"] = Field(description="Operation type.")
    distance_m: Annotated[float, Bounded(-50.0, 50.0)] = Field(
        default=5.0, description="Travel distance, m, -50 to 50 (+: forwards)."
    )
    speed_m_per_s: Annotated[float, Bounded(0.0, 10.0, above=True)] | None = Field(
        default=None, description=_speed_text("Travel", "m/s", "travel_speed_max_m_per_s")
    )
    ramp_s: Ramp | None = Field(default=None, description=RAMP_TEXT)
    start_s: StartTime = Field(default=0.0, description=START_TEXT)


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
