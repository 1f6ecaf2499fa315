"""The ground under the supports: compressibility as numbers or ranges, or a named class."""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import (
    ConfigDict,
    Discriminator,
    Field,
    Tag,
    ValidationInfo,
    field_validator,
    model_validator,
)
from pydantic_core import PydanticCustomError

from app.api.schemas.fields import Bounded, Items, OneOf, StrictInput, described, shape_tag
from app.services.catalogue import GROUND_CLASS_NAMES
from model import inputs as i
from model.bounds import ALLOWABLE_KPA, COMPRESSIBILITY, MAT_AREA
from model.ground import GROUND_CLASSES
from model.types import GroundRange

Compressibility = Annotated[float, Bounded.of(COMPRESSIBILITY)]
Quad = tuple[float, float, float, float]
MatArea = Annotated[float, Bounded.of(MAT_AREA)]
FOUR = i.Count(4, 4)  # one item per support, S0..S3


class RangeIn(StrictInput):
    """A compressibility known only within a range (min <= max)."""

    min: Compressibility = described(i.RANGE_MIN)
    max: Compressibility = described(i.RANGE_MAX)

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
    | Annotated[
        Annotated[list[OneSupport], Items(FOUR.lo, FOUR.hi, "a number or a range")], Tag("<list>")
    ],
    Discriminator(shape_tag({list: "<list>", dict: "<range>"}, "<number>")),
]


# The classes that may stand alone: their whole range lies inside the validated range.
ALONE = [n for n, g in GROUND_CLASSES.items() if g.may_stand_alone]


def _one_required(schema: dict[str, Any]) -> None:
    """The OpenAPI rule the validators enforce: a compressibility, given and not null, or a
    class that may stand alone (the other may be null, as every optional field)."""
    either = []
    for name in ("compressibility_mn_per_m3", "ground_class"):
        prop = schema["properties"][name]
        prop.pop("default", None)
        kept = [b for b in prop.get("anyOf", [prop]) if b != {"type": "null"}]
        given = kept[0] if len(kept) == 1 else {"anyOf": kept}
        if name == "ground_class":
            given = {**given, "enum": ALONE}
        either.append({"required": [name], "properties": {name: given}})
    schema["anyOf"] = either


MatAreaInput = Annotated[
    Annotated[MatArea, Tag("<number>")]
    | Annotated[Annotated[list[MatArea], Items.of(FOUR, MAT_AREA)], Tag("<list>")],
    Discriminator(shape_tag({list: "<list>"}, "<number>")),
]


class GroundIn(StrictInput):
    """The ground under the supports: a compressibility, a named class, or both."""

    model_config = ConfigDict(json_schema_extra=_one_required)

    compressibility_mn_per_m3: CompressibilityInput | None = described(i.COMPRESSIBILITY, None)
    ground_class: Annotated[str, OneOf(GROUND_CLASS_NAMES, "ground class")] | None = Field(
        default=None,
        description="Named ground class (GET /v1/ground-classes): sets the allowable bearing "
        "pressure (kPa) and, unless compressibility_mn_per_m3 is given, the compressibility: "
        "the class's range (its estimate / 2 to x 2) at every support, the answer being the "
        "minimum over it. A class whose range leaves the validated range may not stand alone.",
    )
    allowable_bearing_kpa: Annotated[float, Bounded.of(ALLOWABLE_KPA)] | None = described(
        i.ALLOWABLE, None
    )
    mat_area_m2: MatAreaInput | None = described(i.MAT_AREA, None)

    @field_validator("ground_class")
    @classmethod
    def _class_range_validated(cls, name: str | None, info: ValidationInfo) -> str | None:
        """A class alone sets the compressibility to its whole range: that range must be one
        the model was validated for (a compressibility given beside it takes its place)."""
        given = info.data.get("compressibility_mn_per_m3", "failed")  # failed: its own error
        if name is None or given is not None:
            return name
        g = GROUND_CLASSES[name]
        if not g.may_stand_alone:
            c_min, c_max = g.compressibility_range_mn_per_m3
            ok = ", ".join(ALONE)
            raise PydanticCustomError(
                "ground_class_range",
                f"{name} stands for {c_min:g} to {c_max:g} MN/m3, beyond the validated range "
                f"{COMPRESSIBILITY.span}: give compressibility_mn_per_m3 (a measured value or "
                "range) beside the class",
                {"allowed": f"alone: {ok}; any class with compressibility_mn_per_m3"},
            )
        return name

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
        """Four items, S0..S3: a number or a range each. A class alone stands for its range
        at every support, as if that range had been given for all (model/ground.py)."""
        given = self.compressibility_mn_per_m3
        if given is None:
            assert self.ground_class is not None  # _one_given
            c_min, c_max = GROUND_CLASSES[self.ground_class].compressibility_range_mn_per_m3
            return [RangeIn(min=c_min, max=c_max)] * 4
        return list(given) if isinstance(given, list) else [given] * 4

    def points(self) -> Quad:
        """The configuration's compressibility (what /v1/simulate runs): each range's midpoint,
        or a class's own estimate where the class alone sets it."""
        if self.compressibility_mn_per_m3 is None:
            assert self.ground_class is not None  # _one_given
            return (GROUND_CLASSES[self.ground_class].compressibility_mn_per_m3,) * 4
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
