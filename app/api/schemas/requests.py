"""Request bodies of ``/v1/max-load``, ``/v1/simulate`` and ``/v1/load-chart``; each converts
itself into the model's types (``to_query``, ``to_run``) and into its normalised echo.

The checks the model can make without simulating (validated range, variant, drive speeds, ramps
and start times against the crane's data) run in ``to_query``, in the web process, so a bad
input is refused before anything is queued; they raise the model's ``InputRangeError``.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Annotated, Any

from pydantic import AfterValidator, Field

from app.api.schemas.fields import Bounded, Items, OneOf, StrictInput, distinct
from app.api.schemas.ground import GroundIn
from app.api.schemas.operations import TYPES_TEXT, Angle360, OperationIn, OperationInput
from app.services.catalogue import CRANE_IDS, DEFAULT_CRANE, VARIANT_NAMES
from model import bounds
from model.configuration import Configuration, SupportKind
from model.crane import catalogue, get_crane
from model.operations import Operation, profiles
from model.types import HoistingClass, LiftQuery, Reserve, Scenario
from model.validated_range import check_configuration
from model.variants import get_variant

Radius = Annotated[float, Bounded.of(bounds.RADIUS_M)]
BoomLength = Annotated[float, Bounded.of(bounds.BOOM_LENGTH_M)]
Load = Annotated[float, Bounded.of(bounds.LOAD_KG)]
SlopeAngle = Annotated[float, Bounded.of(bounds.SLOPE)]
SwayAngle = Annotated[float, Bounded.of(bounds.SWAY_DEG)]
RADIUS_TEXT = f"Loaded radius (slewing axis to hook), {bounds.RADIUS_M}; must be reachable."
BOOM_TEXT = (
    f"Telescopic boom length, {bounds.BOOM_LENGTH_M} over the shipped cranes, within the "
    "crane's own range (GET /v1/cranes/{id})."
)


class SlopeIn(StrictInput):
    longitudinal_deg: SlopeAngle = Field(
        default=0.0,
        description=f"Ground slope along the carrier (paper alpha_1), {bounds.SLOPE}.",
    )
    transverse_deg: SlopeAngle = Field(
        default=0.0,
        description=f"Ground slope across the carrier (paper alpha_2), {bounds.SLOPE}.",
    )


class ReserveIn(StrictInput):
    """Minimum support force kept: max(force_n, fraction_of_static x static force)."""

    force_n: Annotated[float, Bounded.of(bounds.RESERVE_FORCE_N)] = Field(
        default=0.0, description=f"Minimum force kept on every support, {bounds.RESERVE_FORCE_N}."
    )
    fraction_of_static: Annotated[float, Bounded.of(bounds.RESERVE_FRACTION)] = Field(
        default=0.0,
        description="Minimum force kept, as a fraction of each support's static force, "
        f"{bounds.RESERVE_FRACTION}.",
    )


class CommonIn(StrictInput):
    """Inputs shared by max-load, simulate and load-chart."""

    ground: GroundIn = Field(description="The ground under the supports.")
    operation: OperationInput = Field(
        description=f"The operation: one object with a `type` ({TYPES_TEXT}) and its "
        "parameters, or a list of 1 to 6 of them performed together (at most one per drive).",
    )
    crane: Annotated[str, OneOf(CRANE_IDS, "crane")] = Field(
        default=DEFAULT_CRANE, description="Crane id (GET /v1/cranes)."
    )
    model: Annotated[str, OneOf(VARIANT_NAMES, "model variant")] = Field(
        default="full",
        description="Model variant (GET /v1/models): 'full' or a reduced model of the paper.",
    )
    support: SupportKind = Field(
        default="outriggers", description="What the crane stands on: outriggers or tyres."
    )
    slope: SlopeIn = Field(default_factory=SlopeIn, description="Ground slope, deg.")
    reserve: ReserveIn = Field(
        default_factory=ReserveIn, description="Support force to keep in reserve, N."
    )
    slew_start_deg: Angle360 = Field(
        default=0.0,
        description=f"Slewing angle at the start, {bounds.SLEW_ANGLE_DEG} (0: boom over the rear).",
    )
    rope_length_m: Annotated[float, Bounded.of(bounds.ROPE_LENGTH_M)] | None = Field(
        default=None,
        description=f"Rope length, boom tip to load centre, {bounds.ROPE_LENGTH_M}; null: the "
        "load centre 1.5 m above the ground.",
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

    def lift_query(
        self,
        radius_m: float,
        boom_length_m: float,
        envelope: bool,
        planned_load_kg: float | None = None,
    ) -> LiftQuery:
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
            envelope=envelope,
            planned_load_kg=planned_load_kg,
        )

    def echo(self) -> dict[str, Any]:
        """The normalised request: every field with defaults filled, ground as four items,
        operations as a list. Equal requests give equal echoes: the cache key, and the
        ``inputs`` of an answer."""
        own = self.model_dump(mode="json", exclude={"ground", "operation"})
        operations = [op.model_dump(mode="json") for op in self.operations_in()]
        return {**own, "ground": self.ground.echo(), "operations": operations}


class MaxLoadIn(CommonIn):
    radius_m: Radius = Field(description=RADIUS_TEXT)
    boom_length_m: BoomLength = Field(description=BOOM_TEXT)
    envelope: bool = Field(
        default=True,
        strict=True,
        description="true: the answer is the minimum over the documented parameter bands "
        "(docs/model.md); false: the nominal parameter set only.",
    )

    planned_load_kg: Load | None = Field(
        default=None,
        description="The load you mean to lift, kg: when ground bearing governs, the advised "
        "mat area (mat_area_needed_m2) is for this load. null: for the lift-off limit.",
    )

    hoisting_class: HoistingClass = Field(
        default="HC2",
        description="EN 13001-2 hoisting class for phi_2 of a lift off the ground: HC1 (1.05 + "
        "0.17 v) to HC4 (1.20 + 0.68 v); mobile cranes are usually HC1-HC2.",
    )

    def to_query(self) -> LiftQuery:
        query = self.lift_query(
            self.radius_m, self.boom_length_m, self.envelope, self.planned_load_kg
        )
        return replace(query, hoisting_class=self.hoisting_class)


def _band_schema() -> dict[str, Any]:
    """The banded parameters of the shipped cranes with their bands, for the OpenAPI."""
    bands: dict[str, tuple[float, float]] = {}
    for crane in catalogue().values():
        for name, (lo, hi, _) in crane.bands.items():
            old = bands.get(name, (lo, hi))
            bands[name] = (min(lo, old[0]), max(hi, old[1]))
    properties = {
        name: {"type": "number", "minimum": lo, "maximum": hi}
        for name, (lo, hi) in sorted(bands.items())
    }
    return {"properties": properties, "additionalProperties": False}


class SimulateIn(CommonIn):
    radius_m: Radius = Field(description=RADIUS_TEXT)
    boom_length_m: BoomLength = Field(description=BOOM_TEXT)
    load_kg: Load = Field(
        description="Payload (the model adds the hook block), kg, 0 to the crane's rated "
        f"capacity ({bounds.LOAD_KG.hi:g} kg over the shipped cranes)."
    )
    duration_s: Annotated[float, Bounded.of(bounds.DURATION_S)] | None = Field(
        default=None,
        description=f"Simulated time, {bounds.DURATION_S}; null: the motion plus a run-out of "
        "one load-sway period (at least 5 s), the run-out the max-load search simulates before "
        "its hold bound.",
    )
    initial_sway_deg: tuple[SwayAngle, SwayAngle] = Field(
        default=(0.0, 0.0),
        description=f"Initial load sway [in the luffing plane, across it], {bounds.SWAY_DEG} each.",
    )
    sample_interval_s: Annotated[float, Bounded.of(bounds.SAMPLE_INTERVAL_S)] = Field(
        default=0.05,
        description=f"Output sample interval, {bounds.SAMPLE_INTERVAL_S}; at most "
        f"{bounds.MAX_SAMPLES} samples (duration / interval + 1) per answer.",
    )
    parameters: dict[str, Annotated[float, Field(allow_inf_nan=False)]] = Field(
        default_factory=dict,
        description="Banded parameter values to simulate instead of the nominal ones: one case "
        "of the uncertainty envelope, e.g. a max-load answer's `governing_case.parameters` "
        "(with its `compressibility_mn_per_m3` as the ground) to re-run the governing "
        "simulation. Each name must carry a band in the crane's parameter set "
        "(GET /v1/cranes/{id}) and its value lie inside it.",
        json_schema_extra=_band_schema(),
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


class LoadChartIn(CommonIn):
    radii_m: Annotated[Annotated[list[Radius], Items.of(1, 12, bounds.RADIUS_M)], Distinct] = Field(
        description=f"Radii, 1 to 12 distinct values, each {bounds.RADIUS_M.span}.",
        json_schema_extra={"uniqueItems": True},
    )
    boom_lengths_m: Annotated[
        Annotated[list[BoomLength], Items.of(1, 8, bounds.BOOM_LENGTH_M)], Distinct
    ] = Field(
        description=f"Boom lengths, 1 to 8 distinct values, each {bounds.BOOM_LENGTH_M.span}.",
        json_schema_extra={"uniqueItems": True},
    )

    def cells(self) -> list[tuple[LiftQuery, dict[str, Any]]]:
        """One max-load query and its echo per cell, row-major by boom length, then radius."""
        first = self.lift_query(self.radii_m[0], self.boom_lengths_m[0], envelope=True)
        common = {k: v for k, v in self.echo().items() if k not in ("radii_m", "boom_lengths_m")}
        return [
            (
                replace(first, radius_m=r, boom_length_m=b),
                {**common, "radius_m": r, "boom_length_m": b, "envelope": True},
            )
            for b in self.boom_lengths_m
            for r in self.radii_m
        ]
