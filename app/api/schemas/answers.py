"""The ``/v1/max-load`` answer, validated straight from the model's ``MaxLoadAnswer``; every
field's description is the model's declaration of it (``model.meanings``), by name.

Support order everywhere: S0 front-left, S1 rear-left, S2 rear-right, S3 front-right. Values
that are infinite in the model (e.g. no static lift-off at any load) are null. Loads are the
loads the search simulated.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Annotated, Any, Literal, Self, TypeVar

from pydantic import AliasChoices, BaseModel, BeforeValidator, ConfigDict, Field, computed_field

from model import meanings
from model.types import Limit

SupportId = Literal["S0", "S1", "S2", "S3"]
SupportPosition = Literal["front-left", "rear-left", "rear-right", "front-right"]
POSITIONS: tuple[SupportPosition, ...] = ("front-left", "rear-left", "rear-right", "front-right")
POSITION = "Position of the support on the carrier."
M = TypeVar("M", bound=BaseModel)


def _finite(value: Any) -> Any:
    return None if isinstance(value, float) and not math.isfinite(value) else value


def _support(value: Any) -> Any:
    return f"S{value}" if isinstance(value, int) and not isinstance(value, bool) else value


Finite = Annotated[float | None, BeforeValidator(_finite)]  # inf, NaN -> null
Support = Annotated[SupportId | None, BeforeValidator(_support)]
Bracket = tuple[float, float | None]
GoverningPosition = Annotated[
    SupportPosition | None,
    Field(
        validation_alias=AliasChoices("governing_support_position", "governing_support_name"),
        description=POSITION,
    ),
]
AdviceId = Annotated[
    str | None, Field(description="Id of the kept record of this answer: GET /v1/advice/{id}.")
]


def meant(declared: Mapping[str, str]) -> Callable[[type[M]], type[M]]:
    """Every field without a description gets the model's (``declared``, by field name); a
    field neither describes is an error, so no answer field goes undocumented."""

    def describe(cls: type[M]) -> type[M]:
        for name, info in cls.model_fields.items():
            if info.description is None:
                info.description = declared[name]
        cls.model_rebuild(force=True)
        return cls

    return describe


class Answer(BaseModel):
    model_config = ConfigDict(from_attributes=True)

    @classmethod
    def of(cls, answer: object, inputs: dict[str, Any], cached: bool) -> Self:
        """The model's answer (by its attributes) with the request it answers."""
        return cls.model_validate(answer).model_copy(update={"inputs": inputs, "cached": cached})


class Versions(Answer):
    """What the answer was computed with."""

    crane_id: str = Field(description="Crane parameter set id.")
    parameter_set_version: str = Field(description="Version of that parameter set.")
    model_variant: str = Field(description="Model variant ('full' or a reduced model).")
    model_inputs_sha256: str = Field(description="sha256 of the compiled model's inputs.")
    code_version: str = Field(description="Version of the model code.")


@meant(meanings.STATIC_LIMITS)
class StaticLimitsOut(Answer):
    """Static limits beside the dynamic answer (along the operation's slewing path)."""

    lift_off_kg: Finite
    lift_off_slew_deg: float
    lift_off_support: Annotated[SupportId, BeforeValidator(_support)]
    tipping_kg: Finite
    tipping_slew_deg: float
    rated_asme_kg: float
    asme_fraction: float
    capacity_kg: float
    structural_kg: Finite = None

    @computed_field(description=POSITION)  # type: ignore[prop-decorator]
    @property
    def lift_off_support_position(self) -> SupportPosition:
        return POSITIONS[int(self.lift_off_support[1:])]


class Probe(BaseModel):
    load_kg: float = Field(description="Simulated load, kg.")
    permitted: bool = Field(description="True: every support stayed down (above its reserve).")
    reason: str = Field(description="Why the load was (not) permitted.")


def _probes(value: Any) -> Any:
    """The model's (load, permitted, reason) triples as objects, loads to the safe side."""
    if not isinstance(value, list | tuple):
        return value
    return [
        {"load_kg": p[0], "permitted": p[1], "reason": p[2]}
        if isinstance(p, tuple) else p
        for p in value
    ]  # fmt: skip


@meant(meanings.ENVELOPE_CASE)
class EnvelopeCaseOut(Answer):
    """One point of the uncertainty box: re-run it with /v1/simulate."""

    label: str
    compressibility_mn_per_m3: list[float]
    parameters: dict[str, float]
    emergency_stop_s: Finite = None


@meant(meanings.CASE)
class CaseOut(Answer):
    case: EnvelopeCaseOut
    status: str
    static_lift_off_kg: Finite
    max_load_kg: Finite = None
    limit: Limit | None = None
    simulations: int = 0


@meant(meanings.MAX_LOAD)
class MaxLoadOut(Answer):
    """The maximum permitted load and the evidence for it."""

    # as simulated: rounding would state a load the search did not simulate
    max_load_kg: float
    limit: Limit
    message: str
    governing_support: Support
    governing_support_position: GoverningPosition
    bracket_kg: Bracket
    iterations: int
    simulations: int
    min_support_force_n: list[float]
    min_support_force_time_s: list[float]
    min_support_force_slew_deg: list[float]
    hold_min_support_force_n: list[float]
    peak_support_force_n: list[float]
    static_support_force_n: list[float]
    reserve_n: list[float]
    dynamic_factor_support: Finite
    dynamic_factor_support_paper: Finite = None
    dynamic_factor_boom: Finite
    hoisting_factor_simulated: Finite
    hoisting_factor_en13001_hc2: Finite
    hoisting_class: str = "HC2"
    hoisting_factor_en13001: Finite = None
    static_limits: StaticLimitsOut
    pad_pressure_kpa: list[float]
    ground_allowable_kpa: float | None
    allowable_pressure_kpa: list[float] = Field(default_factory=list)
    lift_off_only_max_load_kg: Finite = None
    mat_area_needed_m2: list[float] = Field(default_factory=list)
    mat_area_load_kg: Finite = None
    warnings: list[str]
    upper_end_reason: str | None
    probes: Annotated[list[Probe], BeforeValidator(_probes)]
    nominal_max_load_kg: Finite = None
    governing_case: EnvelopeCaseOut | None = None
    cases: list[CaseOut] = Field(default_factory=list)
    versions: Versions
    inputs: dict[str, Any] = Field(
        default_factory=dict,
        description="The normalised request answered (defaults filled, ground class "
        "resolved, compressibility as four items, operations as a list).",
    )
    elapsed_s: float
    cached: bool = Field(default=False, description="True: served from the result cache.")
    advice_id: AdviceId = None
