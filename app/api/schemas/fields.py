"""Building blocks of the request schemas: strict objects and numbers that carry their range.

Every bound is the model's (``model.bounds``), applied by ``Bounded.of`` as ``Field``
constraints (so the OpenAPI document shows it); the same numbers travel in pydantic's error
context as ``allowed`` (so a 422 names the range without reading the OpenAPI document back).
Union members are tagged ``<name>``: the 422 handler drops such parts from an error's location,
so the field path is the one the client wrote.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any

from annotated_types import Ge, GroupedMetadata, Gt, Le, MaxLen, MinLen
from pydantic import (
    AfterValidator,
    BaseModel,
    ConfigDict,
    Field,
    Strict,
    ValidationError,
    ValidatorFunctionWrapHandler,
    WithJsonSchema,
    WrapValidator,
    model_validator,
)
from pydantic.types import AllowInfNan
from pydantic_core import InitErrorDetails, PydanticCustomError, PydanticUndefined

from model.bounds import Bound
from model.inputs import Count, In


def _with_allowed(text: str) -> WrapValidator:
    """Re-raise the inner validator's single error with ``allowed`` added to its context."""

    def wrap(value: Any, handler: ValidatorFunctionWrapHandler) -> Any:
        try:
            return handler(value)
        except ValidationError as exc:
            errors = exc.errors()
            if len(errors) != 1 or errors[0]["loc"]:
                raise
            err = errors[0]
            context = {**err.get("ctx", {}), "allowed": text}
            raise PydanticCustomError(err["type"], err["msg"], context) from None

    return WrapValidator(wrap)


def _fmt(x: float) -> str:
    return f"{x:g}"


@dataclass(frozen=True)
class Bounded(GroupedMetadata):
    """A strict, finite JSON number in [lo, hi] (``above``: lo excluded):
    ``Annotated[float, Bounded(0, 30)]`` (or ``int``: then described as an integer)."""

    lo: float
    hi: float
    above: bool = False
    integer: bool = False

    def __iter__(self) -> Iterator[object]:
        low = f"{_fmt(self.lo)} < value" if self.above else f"{_fmt(self.lo)} <= value"
        noun = "an integer" if self.integer else "a finite number"
        yield Strict()
        yield Gt(self.lo) if self.above else Ge(self.lo)
        yield Le(self.hi)
        if not self.integer:
            yield AllowInfNan(False)
        yield _with_allowed(f"{noun}, {low} <= {_fmt(self.hi)}")

    @classmethod
    def of(cls, bound: Bound) -> Bounded:
        """The model's bound (``model.bounds``) as a strict request number."""
        return cls(bound.lo, bound.hi, above=bound.above)


@dataclass(frozen=True)
class Items(GroupedMetadata):
    """A list of ``lo``..``hi`` items (``what``: how one item is described)."""

    lo: int
    hi: int
    what: str

    def __iter__(self) -> Iterator[object]:
        size = f"exactly {self.lo}" if self.lo == self.hi else f"{self.lo} to {self.hi}"
        yield MinLen(self.lo)
        yield MaxLen(self.hi)
        yield _with_allowed(f"a list of {size} items, each {self.what}")

    @classmethod
    def of(cls, count: Count, bound: Bound) -> Items:
        return cls(count.lo, count.hi, bound.span)


def described(spec: In, default: Any = PydanticUndefined, **extra: Any) -> Any:
    """A ``Field`` described by the input's declaration in the model (``model.inputs``)."""
    return Field(default, description=str(spec), **extra)


def distinct(values: list[float]) -> list[float]:
    if len(set(values)) != len(values):
        raise PydanticCustomError(
            "not_distinct", "the values must be distinct", {"allowed": "distinct values"}
        )
    return values


@dataclass(frozen=True)
class OneOf(GroupedMetadata):
    """A string naming one of ``names`` (an ``enum`` in the OpenAPI document)."""

    names: tuple[str, ...]
    what: str

    def __iter__(self) -> Iterator[object]:
        known = ", ".join(self.names)

        def check(value: str) -> str:
            if value not in self.names:
                raise PydanticCustomError(
                    "unknown_name",
                    f"unknown {self.what} '{{value}}'; known: {known}",
                    {"value": value, "allowed": f"one of: {known}"},
                )
            return value

        yield Strict()
        yield AfterValidator(check)
        yield WithJsonSchema({"type": "string", "enum": list(self.names)})


def shape_tag(tags: dict[type, str], default: str) -> Callable[[Any], str]:
    """A callable discriminator choosing a union member by the JSON type of the input."""

    def tag(value: Any) -> str:
        for kind, name in tags.items():
            if isinstance(value, kind) and not isinstance(value, bool):
                return name
        return default

    return tag


class StrictInput(BaseModel):
    """A request object: unknown fields, NaN and Infinity refused; an unknown field's 422 lists
    the known ones."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True)

    @model_validator(mode="wrap")
    @classmethod
    def _known_fields(cls, data: Any, handler: ValidatorFunctionWrapHandler) -> Any:
        try:
            return handler(data)
        except ValidationError as exc:
            errors = exc.errors()
            if not any(_unknown_here(e) for e in errors):
                raise
            known = "known fields: " + ", ".join(cls.model_fields)
            lines = [_again(e, known if _unknown_here(e) else None) for e in errors]
            raise ValidationError.from_exception_data(exc.title, lines) from None


def _unknown_here(err: Any) -> bool:
    return bool(err["type"] == "extra_forbidden" and len(err["loc"]) == 1)


def _again(err: Any, known: str | None) -> InitErrorDetails:
    """The error as it was (type, message, context), plus the known fields when given."""
    context = dict(err.get("ctx") or {})
    if known is not None:
        context["allowed"] = known
    error = PydanticCustomError(err["type"], err["msg"], context or None)
    return {"type": error, "loc": err["loc"], "input": err["input"]}
