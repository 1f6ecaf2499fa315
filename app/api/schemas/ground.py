"""The ground under the supports: compressibility as numbers or ranges, or a named class."""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import ConfigDict, Discriminator, Field, Tag, model_validator
from pydantic_core import PydanticCustomError

from app.api.schemas.fields import Bounded, Items, OneOf, StrictInput, shape_tag
from app.services.catalogue import GROUND_CLASS_NAMES
from model.bounds import ALLOWABLE_KPA, COMPRESSIBILITY, MAT_AREA
from model.crane import DEFAULT_CRANE_ID, get_crane
from model.ground import BOWLES_KS_PER_QA, GROUND_CLASSES
from model.types import GroundRange

Compressibility = Annotated[float, Bounded.of(COMPRESSIBILITY)]
C_TEXT = f"{COMPRESSIBILITY} (the range the model was validated for)"
Quad = tuple[float, float, float, float]
MatArea = Annotated[float, Bounded.of(MAT_AREA)]
Allowable = Annotated[float, Bounded.of(ALLOWABLE_KPA)]
BOWLES_TEXT = f"1000 c_p / {BOWLES_KS_PER_QA:g} (Bowles, safety factor 3)"
PAD_M = get_crane(DEFAULT_CRANE_ID)["outrigger_pad_diameter_m"]


class RangeIn(StrictInput):
    """A compressibility known only within a range (min <= max)."""

    min: Compressibility = Field(description=f"Lowest compressibility, {C_TEXT}.")
    max: Compressibility = Field(description=f"Highest compressibility, {C_TEXT}.")

    @model_validator(mode="after")
    def _ordered(self) -> RangeIn:
        if self.min > self.max:
            raise PydanticCustomError(
                "range_order", "min must not exceed max", {"allowed": "min <= max"}
            )
        return self

    def model(self) -> GroundRange:
        return GroundRange(self.min, self.max)


OneSupport = Annotated[
    Annotated[Compressibility, Tag("<number>")] | Annotated[RangeIn, Tag("<range>")],
    Discriminator(shape_tag({dict: "<range>"}, "<number>")),
]
CompressibilityInput = Annotated[
    Annotated[Compressibility, Tag("<number>")]
    | Annotated[RangeIn, Tag("<range>")]
    | Annotated[Annotated[list[OneSupport], Items(4, 4, "a number or a range")], Tag("<list>")],
    Discriminator(shape_tag({list: "<list>", dict: "<range>"}, "<number>")),
]


def _one_required(schema: dict[str, Any]) -> None:
    """The OpenAPI rule the validator enforces: a compressibility or a class, given and not
    null (the other may be null, as every optional field)."""
    either = []
    for name in ("compressibility_mn_per_m3", "ground_class"):
        prop = schema["properties"][name]
        prop.pop("default", None)
        kept = [b for b in prop.get("anyOf", [prop]) if b != {"type": "null"}]
        given = kept[0] if len(kept) == 1 else {"anyOf": kept}
        either.append({"required": [name], "properties": {name: given}})
    schema["anyOf"] = either


MatAreaInput = Annotated[
    Annotated[MatArea, Tag("<number>")]
    | Annotated[
        Annotated[list[MatArea], Items.of(4, 4, MAT_AREA)],
        Tag("<list>"),
    ],
    Discriminator(shape_tag({list: "<list>"}, "<number>")),
]


class GroundIn(StrictInput):
    """The ground under the supports: a compressibility, a named class, or both."""

    model_config = ConfigDict(json_schema_extra=_one_required)

    compressibility_mn_per_m3: CompressibilityInput | None = Field(
        default=None,
        description=f"Ground compressibility (modulus of subgrade reaction) c_p, {C_TEXT}: one "
        "number for all four supports, a range `{min, max}` for all four, or a list of four "
        "items (each a number or a range) in support order [S0 front-left, S1 rear-left, "
        "S2 rear-right, S3 front-right]. A range makes the answer the minimum over it. "
        "Overrides the class's value.",
    )
    ground_class: Annotated[str, OneOf(GROUND_CLASS_NAMES, "ground class")] | None = Field(
        default=None,
        description="Named ground class (GET /v1/ground-classes): sets the compressibility "
        "(unless given) and the allowable bearing pressure (kPa) for the pad-pressure warnings.",
    )

    allowable_bearing_kpa: Allowable | None = Field(
        default=None,
        description=f"Allowable bearing pressure of the ground, {ALLOWABLE_KPA} (a geotechnical "
        "figure for the site). Overrides the class's; without either it is derived from each "
        f"support's compressibility as {BOWLES_TEXT}.",
    )
    mat_area_m2: MatAreaInput | None = Field(
        default=None,
        description=f"Area of the mat (load spreader) under each support, {MAT_AREA}: one "
        "number for all four or a list [S0..S3]. It replaces the pad area in the ground "
        "stiffness (c_t = c_p x area) and the bearing pressure. null: the bare outrigger pads "
        f"({PAD_M:g} m across on {DEFAULT_CRANE_ID}) or tyres.",
    )

    @model_validator(mode="after")
    def _one_given(self) -> GroundIn:
        if self.compressibility_mn_per_m3 is None and self.ground_class is None:
            raise PydanticCustomError(
                "ground_missing",
                "give compressibility_mn_per_m3, ground_class, or both",
                {"allowed": "an object with compressibility_mn_per_m3 or ground_class"},
            )
        return self

    @property
    def allowable_kpa(self) -> float | None:
        """Given, or the class's; None: derived per support from c_p by the model."""
        if self.allowable_bearing_kpa is not None:
            return self.allowable_bearing_kpa
        return (
            None if self.ground_class is None else GROUND_CLASSES[self.ground_class].allowable_kpa
        )

    def mats(self) -> Quad | None:
        m = self.mat_area_m2
        if m is None:
            return None
        quad = m if isinstance(m, list) else [m] * 4
        return (quad[0], quad[1], quad[2], quad[3])

    def per_support(self) -> list[float | RangeIn]:
        """Four items, S0..S3: a number or a range each.

        A class alone gives its point value. The class really stands for a range of soils;
        when ``model/ground.py`` declares that range, return it here (as a ``RangeIn``).
        """
        given = self.compressibility_mn_per_m3
        if given is None:
            assert self.ground_class is not None  # _one_given
            return [GROUND_CLASSES[self.ground_class].compressibility_mn_per_m3] * 4
        return list(given) if isinstance(given, list) else [given] * 4

    def points(self) -> Quad:
        """The configuration's compressibility: each range's midpoint (its nominal value)."""
        c = [
            (x.min + x.max) / 2 if isinstance(x, RangeIn) else float(x) for x in self.per_support()
        ]
        return (c[0], c[1], c[2], c[3])

    def ranges(self) -> tuple[GroundRange, GroundRange, GroundRange, GroundRange] | None:
        """Per-support ranges when any support is given as a range (points as min == max)."""
        quad = self.per_support()
        if not any(isinstance(x, RangeIn) for x in quad):
            return None
        r = [x.model() if isinstance(x, RangeIn) else GroundRange(float(x), float(x)) for x in quad]
        return (r[0], r[1], r[2], r[3])

    def echo(self) -> dict[str, Any]:
        """The normalised ground: four items, the class and its allowable pressure."""
        quad = [x.model_dump() if isinstance(x, RangeIn) else x for x in self.per_support()]
        return {
            "compressibility_mn_per_m3": quad,
            "ground_class": self.ground_class,
            "allowable_kpa": self.allowable_kpa,
            "mat_area_m2": None if self.mats() is None else list(self.mats() or ()),
        }
