"""Response bodies of the /v1 computing and catalogue endpoints.

Support order everywhere: S0 front-left, S1 rear-left, S2 rear-right, S3 front-right. Values
that are infinite in the model (e.g. no static lift-off at any load) are null.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, Field

SupportId = Literal["S0", "S1", "S2", "S3"]
SupportPosition = Literal["front-left", "rear-left", "rear-right", "front-right"]
POSITION = "Position of the support on the carrier."
PER_SUPPORT = "per support [S0 front-left, S1 rear-left, S2 rear-right, S3 front-right]"


class Versions(BaseModel):
    """What the answer was computed with."""

    crane_id: str = Field(description="Crane parameter set id.")
    parameter_set_version: str = Field(description="Version of that parameter set.")
    model_variant: str = Field(description="Model variant ('full' or a reduced model).")
    model_inputs_sha256: str = Field(description="sha256 of the compiled model's inputs.")
    code_version: str = Field(description="Version of the model code.")


class StaticLimitsOut(BaseModel):
    """Static limits beside the dynamic answer (along the operation's slewing path)."""

    lift_off_kg: float | None = Field(
        description="Static load at which the least loaded support reaches the reserve, kg; "
        "null: none at any load."
    )
    lift_off_slew_deg: float = Field(description="Slewing angle of that static lift-off, deg.")
    lift_off_support: SupportId = Field(description="Support that lifts off statically.")
    lift_off_support_position: SupportPosition = Field(description=POSITION)
    tipping_kg: float | None = Field(
        description="Rigid-body tipping load about the support polygon, kg; null: none."
    )
    tipping_slew_deg: float = Field(description="Slewing angle of the tipping load, deg.")
    rated_asme_kg: float = Field(
        description="ASME B30.5 rating: asme_fraction x tipping load, capped at capacity, kg."
    )
    asme_fraction: float = Field(description="0.85 on outriggers, 0.75 on tyres.")
    capacity_kg: float = Field(
        description="Structural capacity: rated capacity or winch pull x falls, kg."
    )


class Probe(BaseModel):
    load_kg: float = Field(description="Simulated load, kg.")
    permitted: bool = Field(description="True: every support stayed down (above its reserve).")
    reason: str = Field(description="Why the load was (not) permitted.")


class MaxLoadOut(BaseModel):
    """The maximum permitted load and the evidence for it."""

    max_load_kg: float = Field(
        description="Maximum permitted load, kg: the largest load SIMULATED and shown to keep "
        "every support down (never interpolated). 0 when limit is 'unstable'."
    )
    limit: Literal["lift-off", "capacity", "unstable"] = Field(
        description="What limits the load: a support's lift-off, the crane's capacity, or "
        "'unstable' (a support lifts off even without load: do not lift)."
    )
    message: str = Field(description="Plain-words summary.")
    governing_support: SupportId | None = Field(description="The support that governs.")
    governing_support_position: SupportPosition | None = Field(description=POSITION)
    bracket_kg: tuple[float, float | None] = Field(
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
    peak_support_force_n: list[float] = Field(description=f"Peak support force, N, {PER_SUPPORT}.")
    static_support_force_n: list[float] = Field(
        description=f"Static support force at the start, N, {PER_SUPPORT}."
    )
    reserve_n: list[float] = Field(description=f"Force kept in reserve, N, {PER_SUPPORT}.")
    dynamic_factor_support: float | None = Field(
        description="Peak dynamic over peak static support force along the path."
    )
    dynamic_factor_boom: float | None = Field(
        description="Peak over static vertical boom-tip deflection."
    )
    hoisting_factor_simulated: float | None = Field(
        description="Peak over static rope force (hoisting only)."
    )
    hoisting_factor_en13001_hc2: float | None = Field(
        description="EN 13001-2 phi_2 for hoisting class HC2 (hoisting only)."
    )
    static_limits: StaticLimitsOut = Field(description="Static limits beside the answer.")
    pad_pressure_kpa: list[float] = Field(
        description=f"Peak pad (ground) pressure, kPa, {PER_SUPPORT}."
    )
    ground_allowable_kpa: float | None = Field(
        description="Allowable bearing pressure of the named ground class, kPa (null: none)."
    )
    warnings: list[str] = Field(description="E.g. pad pressure above the allowable.")
    upper_end_reason: str | None = Field(description="Why the bracket's upper end failed.")
    probes: list[Probe] = Field(description="Every simulated load, in order.")
    versions: Versions = Field(description="What the answer was computed with.")
    inputs: dict[str, Any] = Field(
        description="The normalised request answered (defaults filled, ground class "
        "resolved, compressibility as four values, operations as a list)."
    )
    elapsed_s: float = Field(description="Computation time, s (of the original computation).")
    cached: bool = Field(description="True: served from the result cache.")


class Series(BaseModel):
    unit: str = Field(description="Unit of the values.")
    description: str = Field(description="What the series is, in plain words.")
    values: list[float | None] = Field(description="One value per sample (time_s).")


class SupportSeries(Series):
    position: SupportPosition = Field(description=POSITION)


class LiftOffOutcome(BaseModel):
    ended: Literal["end", "lift-off"] = Field(
        description="'lift-off': the simulation stopped at the first lift-off."
    )
    lifted_off: bool = Field(description="True: a support force fell below zero.")
    liftoff_support: SupportId | None = Field(description="The support that lifted off.")
    liftoff_support_position: SupportPosition | None = Field(description=POSITION)
    liftoff_time_s: float | None = Field(description="When the support lifted off, s.")
    t_final_s: float = Field(description="Last simulated time, s.")
    min_support_force_n: list[float] = Field(
        description=f"Minimum support force, N, {PER_SUPPORT}."
    )
    min_support_force_time_s: list[float] = Field(description="When each minimum occurred, s.")
    max_support_force_n: list[float] = Field(
        description=f"Maximum support force, N, {PER_SUPPORT}."
    )
    max_rope_force_n: float = Field(description="Maximum rope force, N.")
    note: str = Field(description="Why the output ends at a lift-off.")


class StaticStateOut(BaseModel):
    support_forces_n: list[float] = Field(description=f"Static support forces, N, {PER_SUPPORT}.")
    radius_m: float = Field(description="Loaded radius in the static state, m.")
    elevation_deg: float = Field(description="Boom elevation in the static state, deg.")
    coordinates: dict[str, float] = Field(description="xi_0..xi_17 at rest (units as above).")


class SimulationOut(BaseModel):
    """Time histories of one simulation (from the static equilibrium)."""

    time_s: list[float] = Field(description="Sample times, s.")
    coordinates: dict[str, Series] = Field(
        description="The paper's generalized coordinates xi_0..xi_17, each with unit and meaning."
    )
    support_forces: dict[SupportId, SupportSeries] = Field(description="Ground reactions, N.")
    energy: dict[str, Series] = Field(description="Energy terms and their balance, J.")
    rope_force_n: Series = Field(description="Rope force at the load, N.")
    load_contact_force_n: Series = Field(description="Ground reaction on a grounded load, N.")
    outcome: LiftOffOutcome = Field(description="Whether, where and when a support lifted off.")
    static: StaticStateOut = Field(description="The static equilibrium the simulation starts from.")
    duration_s: float = Field(description="Requested (or default) simulated time, s.")
    sample_interval_s: float = Field(description="Output sample interval, s.")
    n_samples: int = Field(description="Number of samples (length of every series).")
    n_steps: int = Field(description="Integrator steps.")
    n_rhs: int = Field(description="Right-hand-side evaluations.")
    versions: Versions = Field(description="What the simulation was computed with.")
    inputs: dict[str, Any] = Field(description="The normalised request answered.")


class ChartCellOut(BaseModel):
    radius_m: float = Field(description="Radius of the cell, m.")
    boom_length_m: float = Field(description="Boom length of the cell, m.")
    max_load_kg: float | None = Field(description="Maximum permitted load, kg; null: error.")
    limit: Literal["lift-off", "capacity", "unstable"] | None = Field(
        description="What limits the load (as in /v1/max-load); null: error."
    )
    governing_support: SupportId | None = Field(description="The support that governs.")
    governing_support_position: SupportPosition | None = Field(description=POSITION)
    error: str | None = Field(description="Why the cell has no value (e.g. radius unreachable).")


class LoadChartOut(BaseModel):
    """A load chart: cells row-major by boom length, then radius."""

    radii_m: list[float] = Field(description="The chart's radii, m (columns).")
    boom_lengths_m: list[float] = Field(description="The chart's boom lengths, m (rows).")
    cells: list[ChartCellOut] = Field(description="Every cell, row-major by boom length.")
    max_load_kg: list[list[float | None]] = Field(
        description="The grid: one row per boom length, one column per radius, kg."
    )
    versions: Versions = Field(description="What the chart was computed with.")
    inputs: dict[str, Any] = Field(description="The normalised chart request.")


class CraneSummary(BaseModel):
    id: str = Field(description="Crane id (the `crane` field of the computing endpoints).")
    name: str = Field(description="Plain-words name.")
    version: str = Field(description="Parameter set version.")
    description: str = Field(description="What the parameter set is and where it comes from.")


class Parameter(BaseModel):
    value: float = Field(description="The value, in `unit` (SI).")
    unit: str = Field(description="Unit of the value.")
    source: str = Field(description="Where the value comes from, or the reasoning.")


class CraneDetail(CraneSummary):
    parameters: dict[str, Parameter] = Field(description="Every parameter, SI units.")


class GroundClassOut(BaseModel):
    name: str = Field(description="Class name (the `ground.ground_class` field).")
    allowable_kpa: float = Field(description="Allowable bearing pressure, kPa.")
    compressibility_mn_per_m3: float = Field(description="Estimated c_p, MN/m3.")
    within_validated_range: bool = Field(
        description="Whether the compressibility is inside the model's validated range."
    )
    source: str = Field(description="Where the values come from.")


class VariantOut(BaseModel):
    name: str = Field(description="Variant name (the `model` field).")
    description: str = Field(description="What the variant keeps and freezes.")
    free_coordinates: list[str] = Field(description="Elastic coordinates that move.")
    compliant_drives: bool = Field(
        description="True: drives are compliant servos; false: they follow their profile."
    )
