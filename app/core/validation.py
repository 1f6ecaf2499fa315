"""422 items from pydantic's errors: the field as the client wrote it, the value, the message
and the allowed range, all from the error itself (its location, input and context).

Locations lose the union tags (parts written ``<name>``, see ``app.api.schemas.fields``);
list indices are written ``[i]``: ``body.operation[1].angle_deg``, the same shape as the
model's own field paths (``InputRangeError.field``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

_MAX_VALUE_CHARS = 300
_BOUNDS = (("gt", ">"), ("ge", ">="), ("lt", "<"), ("le", "<="))


def field_path(parts: Sequence[Any]) -> str:
    """``("body", "operation", "<many>", 1, "angle_deg")`` -> ``body.operation[1].angle_deg``."""
    path = ""
    for part in parts:
        if isinstance(part, int):
            path += f"[{part}]"
        elif not str(part).startswith("<"):
            path += f".{part}" if path else str(part)
    return path or "body"


def json_safe(value: Any, depth: int = 0) -> Any:
    """Make an offending input JSON-encodable: NaN/Infinity as strings, large values cut."""
    if isinstance(value, float) and not math.isfinite(value):
        return "NaN" if math.isnan(value) else ("Infinity" if value > 0 else "-Infinity")
    if isinstance(value, bytes):
        value = value.decode("utf-8", errors="replace")
    if isinstance(value, str):
        return value if len(value) <= _MAX_VALUE_CHARS else value[:_MAX_VALUE_CHARS] + "..."
    if value is None or isinstance(value, bool | int | float):
        return value
    if depth > 4:
        return "..."
    if isinstance(value, Mapping):
        safe: Any = {str(k): json_safe(v, depth + 1) for k, v in list(value.items())[:20]}
    elif isinstance(value, list | tuple):
        safe = [json_safe(v, depth + 1) for v in value[:20]]
    else:
        return json_safe(repr(value), depth + 1)
    return safe if len(repr(safe)) <= _MAX_VALUE_CHARS else json_safe(repr(safe), depth + 1)


def _allowed(kind: str, ctx: Mapping[str, Any]) -> str | None:
    if "allowed" in ctx:
        return str(ctx["allowed"])
    for key, op in _BOUNDS:
        if key in ctx:
            return f"value {op} {ctx[key]}"
    if "expected" in ctx:
        return str(ctx["expected"])
    if kind == "json_invalid":
        return "a JSON object"
    return None


def field_error(err: Mapping[str, Any]) -> dict[str, Any]:
    """One item of a 422 body from one pydantic (or FastAPI) error."""
    loc = list(err.get("loc", ()))
    kind = str(err.get("type", ""))
    ctx: Mapping[str, Any] = err.get("ctx") or {}
    message = str(err.get("msg", "invalid value"))
    value = None if kind == "missing" else json_safe(err.get("input"))
    if kind == "json_invalid":
        where = f" at position {loc[1]}" if len(loc) > 1 else ""
        message = f"Invalid JSON{where}: {ctx.get('error', message)}"
        loc, value = ["body"], None
    if "field" in ctx:  # an error about one field of the input object (an operation's type)
        loc.append(ctx["field"])
        value = value.get(ctx["field"]) if isinstance(value, dict) else None
    return {
        "field": field_path(loc),
        "value": value,
        "message": message,
        "allowed": _allowed(kind, ctx),
    }
