"""Turn FastAPI's RequestValidationError into the stable ``FieldError`` list of a 422 body.

Each item: ``field`` (the location joined with dots, e.g. ``body.radius_m``), ``value`` (the
offending input, JSON-safe), ``message`` (pydantic's, which already names violated bounds) and
``allowed`` (from the operation's JSON Schema constraints when it has them).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from fastapi import Request
from fastapi.exceptions import RequestValidationError

from app.core.validation_hints import SchemaIndex

_MAX_VALUE_CHARS = 300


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


def _ctx_hint(ctx: Mapping[str, Any]) -> str | None:
    for key, op in (("ge", ">="), ("gt", ">"), ("le", "<="), ("lt", "<")):
        if key in ctx:
            return f"value {op} {ctx[key]}"
    if "expected" in ctx:
        return str(ctx["expected"])
    return None


def _schema_index(request: Request) -> SchemaIndex | None:
    try:
        return SchemaIndex(request.app.openapi())
    except Exception:  # hints are a nicety; never fail the 422 itself
        return None


def _schema_hint(index: SchemaIndex, request: Request, err: Mapping[str, Any]) -> str | None:
    """``allowed`` from the operation's JSON Schema (e.g. 'a finite number, 0 <= value <= 30')."""
    loc = tuple(err.get("loc", ()))
    if not loc:
        return None
    path = request.url.path.removeprefix(request.scope.get("root_path", "").rstrip("/"))
    name = str(loc[1]) if len(loc) > 1 else None
    root = index.root(path, request.method, str(loc[0]), name)
    if root is None:
        return None
    parts = loc[1:] if loc[0] == "body" else loc[2:]
    if err.get("type") == "extra_forbidden":
        parent = index.walk(root, parts[:-1])
        fields = index.known_fields(parent) if parent is not None else []
        return "known fields: " + ", ".join(fields) if fields else None
    node = index.walk(root, parts)
    return index.describe(node) if node is not None else None


def _field_error(
    index: SchemaIndex | None, request: Request, err: Mapping[str, Any]
) -> dict[str, Any]:
    loc = tuple(err.get("loc", ()))
    kind = str(err.get("type", ""))
    ctx = err.get("ctx") or {}
    message = str(err.get("msg", "invalid value"))
    if kind == "json_invalid":
        where = f" at position {loc[1]}" if len(loc) > 1 else ""
        message = f"Invalid JSON{where}: {ctx.get('error', message)}"
        return {"field": "body", "value": None, "message": message, "allowed": "a JSON object"}
    allowed = _schema_hint(index, request, err) if index is not None else None
    parts = _client_loc(index, request, loc) if index is not None else list(loc)
    value = None if kind == "missing" else json_safe(err.get("input"))
    if kind in ("union_tag_invalid", "union_tag_not_found") and "discriminator" in ctx:
        tag_name = str(ctx["discriminator"]).strip("'")  # point at the tag field itself
        parts.append(tag_name)
        value = value.get(tag_name) if isinstance(value, dict) else None
        tags = _tags(index, request, loc) or ctx.get("expected_tags")
        allowed = f"{tag_name} one of: {tags}" if tags else allowed
    return {
        "field": ".".join(str(p) for p in parts) or "body",
        "value": value,
        "message": message,
        "allowed": allowed or _ctx_hint(ctx),
    }


def _tags(index: SchemaIndex | None, request: Request, loc: tuple[Any, ...]) -> str | None:
    if index is None or len(loc) < 2:
        return None
    path = request.url.path.removeprefix(request.scope.get("root_path", "").rstrip("/"))
    root = index.root(path, request.method, str(loc[0]), str(loc[1]))
    node = index.walk(root, loc[1:] if loc[0] == "body" else loc[2:]) if root else None
    tags = index.discriminator_tags(node) if node is not None else []
    return ", ".join(tags) or None


def _client_loc(index: SchemaIndex, request: Request, loc: tuple[Any, ...]) -> list[Any]:
    """The location as the client wrote it: union labels and tags removed."""
    if len(loc) < 2:
        return list(loc)
    path = request.url.path.removeprefix(request.scope.get("root_path", "").rstrip("/"))
    root = index.root(path, request.method, str(loc[0]), str(loc[1]))
    if root is None:
        return list(loc)
    if loc[0] == "body":
        return ["body", *index.field_parts(root, loc[1:])]
    return [loc[0], loc[1], *index.field_parts(root, loc[2:])]


def field_errors(request: Request, exc: RequestValidationError) -> list[dict[str, Any]]:
    index = _schema_index(request)
    return [_field_error(index, request, err) for err in exc.errors()]
