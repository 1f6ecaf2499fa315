"""The ``/v1/max-load`` answer, validated straight from the model's ``MaxLoadAnswer``.

Support order everywhere: S0 front-left, S1 rear-left, S2 rear-right, S3 front-right. Values
that are infinite in the model (e.g. no static lift-off at any load) are null. Loads are the
loads the search simulated.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

from pydantic import AliasChoices, BaseModel, BeforeValidator, ConfigDict, Field, computed_field

from model.inputs import BOWLES, PER_SUPPORT
from model.types import Limit

SupportId = Literal["S0", "S1", "S2", "S3"]
SupportPosition = Literal["front-left", "rear-left", "rear-right", "front-right"]
POSITIONS: tuple[SupportPosition, ...] = ("front-left", "rear-left", "rear-right", "front-right")
POSITION = "Position of the support on the carrier."


def _finite(value: Any) -> Any:
    return None if isinstance(value, float) and not math.isfinite(value) else value


def _support(value: Any) -> Any:
    return f"S{value}" if isinstance(value, int) and not isinstance(value, bool) else value


Finite = Annotated[float | None, BeforeValidator(_finite)]  # inf, NaN -> null
Support = Annotated[SupportId | None, BeforeValidator(_support)]


def position(support: str | None) -> SupportPosition | None:
    return None if support is None else POSITIONS[int(support[1:])]


class Answer(BaseModel):
    model_config = ConfigDict(from_attributes=True)


class Versions(Answer):
    """What the answer was computed with."""

    crane_id: str = Field(description="Crane parameter set id.")
    parameter_set_version: str = Field(description="Version of that parameter set.")
    model_variant: str = Field(description="Model variant ('full' or a reduced model).")
    model_inputs_sha256: str = Field(description="sha256 of the compiled model's inputs.")
    code_version: str = Field(description="Version of the model code.")


class StaticLimitsOut(Answer):
    """Static limits beside the dynamic answer (along the operation's slewing path)."""

    lift_off_kg: Finite = Field(
        description="Static load at which the least loaded support reaches the reserve, kg; "
        "null: none at any load."
    )
    lift_off_slew_deg: float = Field(description="Slewing angle of that static lift-off, deg.")
    lift_off_support: Annotated[SupportId, BeforeValidator(_support)] = Field(
        description="Support that lifts off statically."
    )
    tipping_kg: Finite = Field(
        description="Rigid-body tipping load about the support polygon, kg; null: none."
    )
    tipping_slew_deg: float = Field(description="Slewing angle of the tipping load, deg.")
    rated_asme_kg: float = Field(
        description="ASME B30.5 rating: asme_fraction x tipping load, capped at capacity and "
        "strength, kg (for comparison)."
    )
    asme_fraction: float = Field(description="0.85 on outriggers, 0.75 on tyres.")
    capacity_kg: float = Field(
        description="Rated capacity or winch pull x falls (hook block deducted), kg."
    )
    structural_kg: Finite = Field(
        default=None,
        description="The strength table's limit at this radius and boom length, at the start "
        "and end of the operation, kg (a published 22 t chart scaled to 16 t; docs/model.md).",
    )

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


def _bracket(value: Any) -> Any:
    return tuple(value) if isinstance(value, list) else value


class EnvelopeCaseOut(Answer):
    """One point of the uncertainty box: re-run it with /v1/simulate."""

    label: str = Field(description="Name of the case, e.g. 'nominal' or 'soft S1'.")
    compressibility_mn_per_m3: list[float] = Field(
        description=f"Ground compressibility used, MN/m3, {PER_SUPPORT}."
    )
    parameters: dict[str, float] = Field(
        description="Crane parameters changed from the parameter set (name: value used); "
        "empty: the nominal set."
    )


class CaseOut(Answer):
    case: EnvelopeCaseOut = Field(description="The case.")
    status: str = Field(
        description="'searched' (max_load_kg is this case's own answer), 'kept down at the "
        "answer' (simulated at the answer: every support stayed down) or 'screened out' (its "
        "static lift-off load lies far above the governing case's)."
    )
    static_lift_off_kg: Finite = Field(description="Static lift-off load at this case, kg.")
    max_load_kg: Finite = Field(
        default=None, description="The search's answer at this case, kg (when searched)."
    )
    limit: Limit | None = Field(default=None, description="What limits the load (when searched).")
    simulations: int = Field(default=0, description="Simulations run for this case.")


class MaxLoadOut(Answer):
    """The maximum permitted load and the evidence for it."""

    # as simulated: rounding would state a load the search did not simulate
    max_load_kg: float = Field(
        description="Maximum permitted load, kg: the largest load SIMULATED and shown to keep "
        "every support down (never interpolated). 0 when limit is 'unstable'."
    )
    limit: Limit = Field(
        description="What limits the load: 'lift-off' (an outrigger lifts off), "
        "'ground-bearing' (a pad's peak pressure reaches the allowable), 'capacity' (rated "
        "capacity or winch), 'hoisting-factor' (a lift off the ground: static lift-off / EN "
        "13001-2 phi_2), 'validated-range' (above the answer the simulation leaves the model's "
        "validated range) or 'unstable' (a support lifts off even without load: do not lift)."
    )
    message: str = Field(description="Plain-words summary.")
    governing_support: Support = Field(description="The support that governs.")
    governing_support_position: SupportPosition | None = Field(
        validation_alias=AliasChoices("governing_support_position", "governing_support_name"),
        description=POSITION,
    )
    bracket_kg: Annotated[tuple[float, float | None], BeforeValidator(_bracket)] = Field(
        description="[safe, lifting]: the largest load simulated safe (= max_load_kg) and the "
        "smallest simulated to lift a support off, kg (null when capacity governs)."
    )
    iterations: int = Field(description="Bracket-narrowing iterations.")
    simulations: int = Field(description="Simulations run.")
    min_support_force_n: list[float] = Field(
        description=f"Minimum support force during the operation at max_load_kg, N, {PER_SUPPORT}."
    )
    min_support_force_time_s: list[float] = Field(description="When each minimum occurred, s.")
    min_support_force_slew_deg: list[float] = Field(
        description="Slewing angle at each minimum, deg."
    )
    hold_min_support_force_n: list[float] = Field(
        description="Lower bound of each support force over an unlimited hold after the "
        f"motion, N, {PER_SUPPORT} (empty when not computed)."
    )
    peak_support_force_n: list[float] = Field(description=f"Peak support force, N, {PER_SUPPORT}.")
    static_support_force_n: list[float] = Field(
        description=f"Static support force at the start, N, {PER_SUPPORT}."
    )
    reserve_n: list[float] = Field(description=f"Force kept in reserve, N, {PER_SUPPORT}.")
    dynamic_factor_support: Finite = Field(
        description="Peak dynamic over peak static support force along the path."
    )
    dynamic_factor_support_paper: Finite = Field(
        default=None,
        description="The paper's definition: the largest support force over its initial "
        "static value, for the most amplified support.",
    )
    dynamic_factor_boom: Finite = Field(
        description="Peak over static vertical boom-tip deflection."
    )
    hoisting_factor_simulated: Finite = Field(
        description="Peak over static rope force (hoisting only)."
    )
    hoisting_factor_en13001_hc2: Finite = Field(
        description="EN 13001-2 phi_2 for hoisting class HC2 (hoisting only)."
    )
    hoisting_class: str = Field(default="HC2", description="The EN 13001-2 hoisting class used.")
    hoisting_factor_en13001: Finite = Field(
        default=None,
        description="EN 13001-2 phi_2 for that class (hoisting only): a lift off the ground is "
        "at most the static lift-off load / phi_2.",
    )
    static_limits: StaticLimitsOut = Field(description="Static limits beside the answer.")
    pad_pressure_kpa: list[float] = Field(
        description=f"Peak pad (ground) pressure, kPa, {PER_SUPPORT}."
    )
    ground_allowable_kpa: float | None = Field(
        description="Allowable bearing pressure given or of the named ground class, kPa (null: "
        "derived from each support's compressibility, see allowable_pressure_kpa)."
    )
    allowable_pressure_kpa: list[float] = Field(
        default_factory=list,
        description=f"Allowable bearing pressure used per support, kPa, {PER_SUPPORT}: given, "
        f"of the ground class, or {BOWLES}.",
    )
    lift_off_only_max_load_kg: Finite = Field(
        default=None,
        description="When ground bearing governs: the answer the outriggers alone would allow, "
        "kg (null otherwise).",
    )
    mat_area_needed_m2: list[float] = Field(
        default_factory=list,
        description=f"Mat area per support, m2, {PER_SUPPORT}, that keeps the peak pressure at "
        "the allowable at the lift-off answer (when ground bearing governs) or at this answer. "
        "Mats stiffen the ground: re-run with ground.mat_area_m2.",
    )
    warnings: list[str] = Field(description="E.g. pad pressure above the allowable.")
    upper_end_reason: str | None = Field(description="Why the bracket's upper end failed.")
    probes: Annotated[list[Probe], BeforeValidator(_probes)] = Field(
        description="Every simulated load, in order."
    )
    nominal_max_load_kg: Finite = Field(
        default=None,
        description="The answer with the nominal parameter set at the governing ground, kg "
        "(null: no envelope was computed).",
    )
    governing_case: EnvelopeCaseOut | None = Field(
        default=None, description="The envelope case that gives the answer (null: none)."
    )
    cases: list[CaseOut] = Field(
        default_factory=list, description="Every envelope case with its own answer."
    )
    versions: Versions = Field(description="What the answer was computed with.")
    inputs: dict[str, Any] = Field(
        default_factory=dict,
        description="The normalised request answered (defaults filled, ground class "
        "resolved, compressibility as four items, operations as a list).",
    )
    elapsed_s: float = Field(description="Computation time, s (of the original computation).")
    cached: bool = Field(default=False, description="True: served from the result cache.")
    advice_id: str | None = Field(
        default=None, description="Id of the kept record of this answer: GET /v1/advice/{id}."
    )

    @classmethod
    def of(cls, answer: object, inputs: dict[str, Any], cached: bool) -> MaxLoadOut:
        return cls.model_validate(answer).model_copy(update={"inputs": inputs, "cached": cached})
