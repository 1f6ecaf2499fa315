"""Response bodies of ``/v1/simulate``, ``/v1/load-chart`` and the catalogue endpoints."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, Field

from app.api.schemas.answers import (
    POSITION,
    AdviceId,
    Answer,
    GoverningPosition,
    Support,
    SupportId,
    SupportPosition,
    Versions,
)
from app.services.charts import CellError
from model.inputs import PER_SUPPORT
from model.types import Limit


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
    hold_min_support_force_n: list[float] | None = Field(
        description=f"Lower bound of each support force, N, {PER_SUPPORT}, for a hold of any "
        "length after the end of the simulation (modal bound, docs/model.md 8.1); null when "
        "the motion had not ended or the simulation stopped at a lift-off."
    )
    hold_leaves_validated_range: str | None = Field(
        default=None,
        description="Set when the bound lets a coordinate (above all the load's sway) swing "
        "outside the model's validated range during the hold: the hold bound is then no "
        "evidence, and max-load never counts such a load safe; null: every coordinate stays in.",
    )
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
    advice_id: AdviceId = None


class ChartCellOut(Answer):
    radius_m: float = Field(description="Radius of the cell, m.")
    boom_length_m: float = Field(description="Boom length of the cell, m.")
    max_load_kg: float | None = Field(description="Maximum permitted load, kg; null: error.")
    limit: Limit | None = Field(
        description="What limits the load (as in /v1/max-load); null: error."
    )
    governing_support: Support = Field(description="The support that governs.")
    governing_support_position: GoverningPosition
    error: str | None = Field(description="Why the cell has no value (e.g. radius unreachable).")

    @classmethod
    def cell(cls, radius_m: float, boom_length_m: float, answer: Any) -> ChartCellOut:
        """The cell from a max-load answer (its own fields, by name), or from why it has none
        (a ``CellError``: every answer field null)."""
        failed = isinstance(answer, CellError)
        cell = {name: None if failed else getattr(answer, name) for name in _FROM_ANSWER}
        error = answer.message if failed else None
        place = {"radius_m": radius_m, "boom_length_m": boom_length_m, "error": error}
        return cls.model_validate({**cell, **place})


_FROM_ANSWER = ("max_load_kg", "limit", "governing_support", "governing_support_name")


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
    advice_id: str | None = Field(
        default=None, description="Id of the kept record of this chart: GET /v1/advice/{id}."
    )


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
    compressibility_mn_per_m3: float = Field(description="Estimated c_p, MN/m3 (nominal).")
    compressibility_range_mn_per_m3: tuple[float, float] = Field(
        description="The range the class stands for, MN/m3 (min, max: the estimate / 2 to x 2): "
        "a max-load answer with the class alone is the minimum over it at every support."
    )
    within_validated_range: bool = Field(
        description="Whether that whole range is inside the model's validated range; if not, "
        "the class alone is refused and needs a measured compressibility beside it."
    )
    source: str = Field(description="Where the values come from.")


class VariantOut(BaseModel):
    name: str = Field(description="Variant name (the `model` field).")
    description: str = Field(description="What the variant keeps and freezes.")
    free_coordinates: list[str] = Field(description="Elastic coordinates that move.")
    compliant_drives: bool = Field(
        description="True: drives are compliant servos; false: they follow their profile."
    )
