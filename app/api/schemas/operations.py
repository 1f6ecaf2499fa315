"""Operations as the client writes them: one schema per model operation, built from its
dataclass (``model.operations``: fields, types, defaults, docstring) and its inputs'
declarations (``model.inputs``: meaning, bounds); each converts itself into the model's."""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING, Annotated, Any, Literal, Union, get_args, get_type_hints

from pydantic import Discriminator, Field, Tag, create_model
from typing_extensions import TypeAliasType

from app.api.schemas.fields import Bounded, Items, StrictInput, described, shape_tag
from model import inputs
from model.emergency import EmergencyStop
from model.operations import Operation


class EmergencyStopIn(StrictInput):
    """The brake stops this drive during its motion (docs/model.md 8.3)."""

    at_s: Annotated[float, Bounded.of(inputs.STOP_AT.bound)] | Literal["worst"] = described(
        inputs.STOP_AT, "worst"
    )
    ramp_s: Annotated[float, Bounded.of(inputs.STOP_RAMP.bound)] = described(
        inputs.STOP_RAMP, EmergencyStop.ramp_s
    )

    def model(self) -> EmergencyStop:
        return EmergencyStop(None if self.at_s == "worst" else float(self.at_s), self.ramp_s)


class OperationIn(StrictInput):
    type: str

    def model(self) -> Operation:
        fields = self.model_dump(exclude={"type", "emergency_stop"})
        stop = getattr(self, "emergency_stop", None)
        if stop is not None:
            fields["emergency_stop"] = stop.model()
        operation: Operation = MODEL_TYPES[self.type](**fields)
        return operation


def _field(kind: str, name: str, hint: Any, default: Any) -> tuple[Any, Any]:
    """A schema field for the model's field ``name`` (its type ``hint``, its ``default``)."""
    spec = inputs.OPERATION_FIELDS.get(kind, {}).get(name) or inputs.DRIVE_FIELDS.get(name)
    if spec is None or (spec.bound is None and float in (hint, *get_args(hint))):
        raise TypeError(
            f"{kind}.{name}: declare its meaning (and a number's bound) in model.inputs"
        )
    if name == "type":  # required: it chooses the schema
        return hint, Field(description=str(spec))
    if name == "emergency_stop":
        return EmergencyStopIn | None, described(spec, None)
    if spec.bound is not None:
        number = Annotated[float, Bounded.of(spec.bound)]
        return (number | None if default is None else number), described(spec, default)
    return hint, described(spec, default, strict=True if hint is bool else None)


def _schema(model: type[Any]) -> type[OperationIn]:
    hints = get_type_hints(model)
    order = sorted(dataclasses.fields(model), key=lambda f: f.name != "type")
    fields: dict[str, Any] = {
        f.name: _field(model.type, f.name, hints[f.name], f.default) for f in order
    }
    doc = " ".join((model.__doc__ or "").split()) + inputs.OPERATION_NOTES.get(model.type, "")
    return create_model(f"{model.__name__}Op", __base__=OperationIn, __doc__=doc, **fields)


MODEL_TYPES: dict[str, type[Any]] = {op.type: op for op in get_args(Operation)}
SCHEMAS = {kind: _schema(op) for kind, op in MODEL_TYPES.items()}
TYPES_TEXT = ", ".join(SCHEMAS)
_TYPE_ERROR = f"Input should be an object whose type is one of: {TYPES_TEXT}"


def _type_tag(value: Any) -> str | None:
    kind = value.get("type") if isinstance(value, dict) else None
    return f"<{kind}>" if isinstance(kind, str) and kind in SCHEMAS else None


if TYPE_CHECKING:
    OperationInput = OperationIn | list[OperationIn]
else:
    _ONE = Union[tuple(Annotated[s, Tag(f"<{k}>")] for k, s in SCHEMAS.items())]  # noqa: UP007
    AnyOperation = TypeAliasType(
        "AnyOperation",
        Annotated[
            _ONE,
            Discriminator(
                _type_tag,
                custom_error_type="operation_type",
                custom_error_message=_TYPE_ERROR,
                custom_error_context={"field": "type", "allowed": f"type one of: {TYPES_TEXT}"},
            ),
        ],
    )
    _MANY = Items(inputs.OPERATIONS.lo, inputs.OPERATIONS.hi, "an operation")
    OperationInput = Annotated[
        Annotated[AnyOperation, Tag("<one>")]
        | Annotated[Annotated[list[AnyOperation], _MANY], Tag("<many>")],
        Discriminator(shape_tag({list: "<many>"}, "<one>")),
    ]
