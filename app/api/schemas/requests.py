"""Request bodies of ``/v1/max-load``, ``/v1/simulate`` and ``/v1/load-chart``; each converts
itself into the model's types (``to_query``, ``to_scenario``, ``cells``) and into its echo.
Meanings and bounds are the model's declarations (``model.inputs``, ``model.bounds``).

The checks the model can make without simulating (validated range, variant, drive speeds, ramps
and start times against the crane's data) run here, in the web process, so a bad input is
refused before anything is queued; they raise the model's ``InputRangeError``.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Annotated, Any

from pydantic import AfterValidator, Field

from app.api.schemas.fields import Bounded, Items, OneOf, StrictInput, described, distinct
from app.api.schemas.ground import GroundIn
from app.api.schemas.operations import TYPES_TEXT, OperationIn, OperationInput
from app.services.catalogue import CRANE_IDS, VARIANT_NAMES, band_schema
from model import bounds as b
from model import inputs as i
from model.configuration import Configuration, SupportKind
from model.crane import DEFAULT_CRANE_ID, get_crane
from model.operations import Operation, profiles
from model.types import HoistingClass, LiftQuery, Reserve, Scenario
from model.validated_range import check_configuration
from model.variants import get_variant

Radius = Annotated[float, Bounded.of(b.RADIUS_M)]
BoomLength = Annotated[float, Bounded.of(b.BOOM_LENGTH_M)]
Load = Annotated[float, Bounded.of(b.LOAD_KG)]
Slope = Annotated[float, Bounded.of(b.SLOPE)]
Sway = Annotated[float, Bounded.of(b.SWAY_DEG)]


class SlopeIn(StrictInput):
    longitudinal_deg: Slope = described(i.SLOPE_ALONG, Configuration.slope_longitudinal_deg)
    transverse_deg: Slope = described(i.SLOPE_ACROSS, Configuration.slope_transverse_deg)


class ReserveIn(StrictInput):
    """Minimum support force kept: max(force_n, fraction_of_static x static force)."""

    force_n: Annotated[float, Bounded.of(b.RESERVE_FORCE_N)] = described(
        i.RESERVE_FORCE, Reserve.force_n
    )
    fraction_of_static: Annotated[float, Bounded.of(b.RESERVE_FRACTION)] = described(
        i.RESERVE_FRACTION, Reserve.fraction_of_static
    )


class CommonIn(StrictInput):
    """Inputs shared by max-load, simulate and load-chart."""

    ground: GroundIn = Field(description="The ground under the supports.")
    operation: OperationInput = Field(
        description=f"The operation: one object with a `type` ({TYPES_TEXT}) and its "
        f"parameters, or a list of {i.OPERATIONS} of them performed together (at most one per "
        "drive).",
    )
    crane: Annotated[str, OneOf(CRANE_IDS, "crane")] = Field(
        default=DEFAULT_CRANE_ID, description="Crane id (GET /v1/cranes)."
    )
    model: Annotated[str, OneOf(VARIANT_NAMES, "model variant")] = Field(
        default=LiftQuery.variant,
        description="Model variant (GET /v1/models): 'full' or a reduced model of the paper.",
    )
    support: SupportKind = Field(
        default=Configuration.support, description="What the crane stands on: outriggers or tyres."
    )
    slope: SlopeIn = Field(default_factory=SlopeIn, description="Ground slope, deg.")
    reserve: ReserveIn = Field(
        default_factory=ReserveIn, description="Support force to keep in reserve, N."
    )
    slew_start_deg: Annotated[float, Bounded.of(b.SLEW_ANGLE_DEG)] = described(
        i.SLEW_START, LiftQuery.slew_start_deg
    )
    rope_length_m: Annotated[float, Bounded.of(b.ROPE_LENGTH_M)] | None = described(
        i.ROPE_LENGTH, None
    )

    def operations_in(self) -> list[OperationIn]:
        given = self.operation
        return list(given) if isinstance(given, list) else [given]

    def operations(self) -> tuple[Operation, ...]:
        return tuple(op.model() for op in self.operations_in())

    def configuration(self, load_kg: float = 0.0) -> Configuration:
        """The configuration, checked against the model's validated range."""
        config = Configuration(
            crane=get_crane(self.crane),
            support=self.support,
            compressibility_mn_per_m3=self.ground.points(),
            slope_longitudinal_deg=self.slope.longitudinal_deg,
            slope_transverse_deg=self.slope.transverse_deg,
            load_kg=load_kg,
            mat_area_m2=self.ground.mats(),
        )
        check_configuration(config)
        get_variant(self.model)
        profiles(self.operations(), config.crane)
        return config

    def lift_query(self, radius_m: float, boom_length_m: float, **more: Any) -> LiftQuery:
        return LiftQuery(
            config=self.configuration(),
            radius_m=radius_m,
            boom_length_m=boom_length_m,
            operations=self.operations(),
            variant=self.model,
            reserve=Reserve(self.reserve.force_n, self.reserve.fraction_of_static),
            slew_start_deg=self.slew_start_deg,
            rope_length_m=self.rope_length_m,
            # on tyres only an allowable given explicitly limits the answer (docs/model.md 8.3)
            ground_allowable_kpa=(
                self.ground.allowable_kpa
                if self.support == "outriggers"
                else self.ground.allowable_bearing_kpa
            ),
            ground_ranges=self.ground.ranges(),
            **more,
        )

    def echo(self) -> dict[str, Any]:
        """The normalised request: every field with defaults filled, ground as four items,
        operations as a list. Equal requests give equal echoes: the cache key, and the
        ``inputs`` of an answer."""
        own = self.model_dump(mode="json", exclude={"ground", "operation"})
        operations = [op.model_dump(mode="json") for op in self.operations_in()]
        return {**own, "ground": self.ground.echo(), "operations": operations}


class MaxLoadIn(CommonIn):
    radius_m: Radius = described(i.RADIUS)
    boom_length_m: BoomLength = described(i.BOOM_LENGTH)
    envelope: bool = Field(
        default=LiftQuery.envelope,
        strict=True,
        description="true: the answer is the minimum over the documented parameter bands "
        "(docs/model.md); false: the nominal parameter set only.",
    )
    planned_load_kg: Load | None = described(i.PLANNED_LOAD, None)
    hoisting_class: HoistingClass = Field(
        default=LiftQuery.hoisting_class,
        description="EN 13001-2 hoisting class for phi_2 of a lift off the ground: HC1 (1.05 + "
        "0.17 v) to HC4 (1.20 + 0.68 v); mobile cranes are usually HC1-HC2.",
    )

    def to_query(self) -> LiftQuery:
        return self.lift_query(
            self.radius_m,
            self.boom_length_m,
            envelope=self.envelope,
            planned_load_kg=self.planned_load_kg,
            hoisting_class=self.hoisting_class,
        )


class SimulateIn(CommonIn):
    radius_m: Radius = described(i.RADIUS)
    boom_length_m: BoomLength = described(i.BOOM_LENGTH)
    load_kg: Load = described(i.LOAD)
    duration_s: Annotated[float, Bounded.of(b.DURATION_S)] | None = described(i.DURATION, None)
    initial_sway_deg: tuple[Sway, Sway] = described(i.SWAY, Scenario.initial_sway_deg)
    sample_interval_s: Annotated[float, Bounded.of(b.SAMPLE_INTERVAL_S)] = described(
        i.SAMPLE_INTERVAL, 0.05
    )
    parameters: dict[str, Annotated[float, Field(allow_inf_nan=False)]] = Field(
        default_factory=dict,
        description="Banded parameter values to simulate instead of the nominal ones: one case "
        "of the uncertainty envelope, e.g. a max-load answer's `governing_case.parameters` "
        "(with its `compressibility_mn_per_m3` as the ground) to re-run the governing "
        "simulation. Each name must carry a band in the crane's parameter set "
        "(GET /v1/cranes/{id}) and its value lie inside it.",
        json_schema_extra=band_schema(),
    )

    def to_scenario(self) -> Scenario:
        config = self.configuration(self.load_kg)
        if self.parameters:
            config = config.with_(crane=config.crane.at_band_values(self.parameters))
        return Scenario(
            config=config,
            boom_length_m=self.boom_length_m,
            radius_m=self.radius_m,
            elevation_deg=None,
            rope_length_m=self.rope_length_m,
            slew_start_deg=self.slew_start_deg,
            operations=self.operations(),
            variant=self.model,
            initial_sway_deg=self.initial_sway_deg,
        )


Distinct = AfterValidator(distinct)
UNIQUE: dict[str, Any] = {"uniqueItems": True}


class LoadChartIn(CommonIn):
    radii_m: Annotated[list[Radius], Items.of(i.RADII, b.RADIUS_M), Distinct] = Field(
        description=f"Radii, {i.RADII} distinct values, each {b.RADIUS_M.span}.",
        json_schema_extra=UNIQUE,
    )
    boom_lengths_m: Annotated[
        list[BoomLength], Items.of(i.BOOM_LENGTHS, b.BOOM_LENGTH_M), Distinct
    ] = Field(
        description=f"Boom lengths, {i.BOOM_LENGTHS} distinct values, each {b.BOOM_LENGTH_M.span}.",
        json_schema_extra=UNIQUE,
    )

    def cells(self) -> list[tuple[LiftQuery, dict[str, Any]]]:
        """One max-load query and its echo per cell, row-major by boom length, then radius."""
        first = self.lift_query(self.radii_m[0], self.boom_lengths_m[0], envelope=True)
        common = {k: v for k, v in self.echo().items() if k not in ("radii_m", "boom_lengths_m")}
        return [
            (
                replace(first, radius_m=r, boom_length_m=bl),
                {**common, "radius_m": r, "boom_length_m": bl, "envelope": True},
            )
            for bl in self.boom_lengths_m
            for r in self.radii_m
        ]
