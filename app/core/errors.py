"""Exception handlers: one per error class, each producing a stable JSON body.

Body shape everywhere: ``{"error": <code>, "detail": <str | list[FieldError]>, "request_id": ...}``
plus a few class-specific fields (``limit_s``, ``retry_after_s``, ...).
"""

from __future__ import annotations

import logging
import math
from collections.abc import Mapping
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from app.core.compute_pool import ComputeTimeout, PoolBusy, WorkerDied
from app.core.domain import DomainInputError
from app.core.jobs import JobsBusy
from app.core.validation_hints import SchemaIndex

__all__ = [
    "DomainInputError",
    "describe_exception",
    "error_response",
    "install_error_handlers",
]

log = logging.getLogger("app.errors")

_MAX_VALUE_CHARS = 300
_BODY_PARSE_DETAIL = "There was an error parsing the body"
_HTTP_CODES = {
    400: "bad_request",
    401: "unauthorized",
    403: "forbidden",
    404: "not_found",
    405: "method_not_allowed",
    406: "not_acceptable",
    413: "payload_too_large",
    415: "unsupported_media_type",
    429: "too_many_requests",
}


def request_id_of(request: Request) -> str | None:
    value = getattr(request.state, "request_id", None)
    return value if isinstance(value, str) else None


def error_response(
    request: Request,
    status: int,
    error: str,
    detail: Any,
    headers: Mapping[str, str] | None = None,
    **extra: Any,
) -> JSONResponse:
    body = {
        "error": error,
        "detail": detail,
        **extra,
        "request_id": request_id_of(request),
    }
    return JSONResponse(status_code=status, content=body, headers=dict(headers or {}))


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
    except Exception:  # noqa: BLE001 - hints are a nicety; never fail the 422 itself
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
    return {
        "field": ".".join(str(p) for p in loc) or "body",
        "value": None if kind == "missing" else json_safe(err.get("input")),
        "message": message,
        "allowed": allowed or _ctx_hint(ctx),
    }


def _field_errors(request: Request, exc: RequestValidationError) -> list[dict[str, Any]]:
    index = _schema_index(request)
    return [_field_error(index, request, err) for err in exc.errors()]


# -- errors that can also end a background job --------------------------------------------------


def describe_exception(
    exc: BaseException,
) -> tuple[int, dict[str, Any], dict[str, str]]:
    """(status, body, headers) for the service's own error classes; 500 for anything else.

    Shared by the HTTP handlers and by :class:`app.core.jobs.JobStore` for failed jobs.
    """
    if isinstance(exc, DomainInputError):
        item = {
            "field": exc.field,
            "value": json_safe(exc.value),
            "message": exc.message,
            "allowed": exc.allowed,
        }
        return 422, {"error": "invalid_input", "detail": [item]}, {}
    if isinstance(exc, PoolBusy):
        retry = str(exc.retry_after_s)
        detail = (
            f"All compute workers are busy and {exc.waiting} requests are waiting "
            f"(limit CRANE_MAX_QUEUE={exc.max_queue}). Retry after {retry} s."
        )
        return (
            503,
            {"error": "busy", "detail": detail, "retry_after_s": exc.retry_after_s},
            {"Retry-After": retry},
        )
    if isinstance(exc, JobsBusy):
        detail = f"{exc.active} jobs are still running (limit {exc.max_active}); retry later."
        return (
            503,
            {"error": "busy", "detail": detail, "retry_after_s": 10},
            {"Retry-After": "10"},
        )
    if isinstance(exc, WorkerDied):
        detail = (
            f"worker died, retry (exit code {exc.exitcode}); the worker was replaced and "
            "the next request will run on a fresh one."
        )
        return (
            503,
            {"error": "worker_died", "detail": detail, "retry_after_s": 1},
            {"Retry-After": "1"},
        )
    if isinstance(exc, ComputeTimeout):
        detail = (
            f"The computation did not finish within {exc.limit_s:g} s (it was {exc.phase} "
            f"when the limit passed) and was stopped. Simplify the request, or raise the "
            f"limit with {exc.setting} (seconds)."
        )
        body = {
            "error": "compute_timeout",
            "detail": detail,
            "limit_s": exc.limit_s,
            "setting": exc.setting,
            "phase": exc.phase,
        }
        return 504, body, {}
    return 500, {"error": "internal_error", "detail": "unexpected server error"}, {}


def _from_description(request: Request, exc: BaseException) -> JSONResponse:
    status, body, headers = describe_exception(exc)
    return error_response(request, status, body.pop("error"), body.pop("detail"), headers, **body)


# -- handlers -------------------------------------------------------------------------------------


async def validation_error_handler(request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, RequestValidationError)
    return error_response(request, 422, "invalid_input", _field_errors(request, exc))


async def domain_error_handler(request: Request, exc: Exception) -> JSONResponse:
    return _from_description(request, exc)


async def pool_busy_handler(request: Request, exc: Exception) -> JSONResponse:
    return _from_description(request, exc)


async def jobs_busy_handler(request: Request, exc: Exception) -> JSONResponse:
    return _from_description(request, exc)


async def worker_died_handler(request: Request, exc: Exception) -> JSONResponse:
    log.warning("compute worker died: %s", exc)
    return _from_description(request, exc)


async def timeout_handler(request: Request, exc: Exception) -> JSONResponse:
    log.warning("compute timeout: %s", exc)
    return _from_description(request, exc)


async def http_exception_handler(request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, StarletteHTTPException)
    if exc.status_code == 400 and exc.detail == _BODY_PARSE_DETAIL:  # e.g. body not UTF-8
        item = {
            "field": "body",
            "value": None,
            "message": "the body could not be parsed",
            "allowed": "a UTF-8 encoded JSON object",
        }
        return error_response(request, 422, "invalid_input", [item])
    code = _HTTP_CODES.get(exc.status_code, f"http_{exc.status_code}")
    return error_response(request, exc.status_code, code, exc.detail, exc.headers)


async def unhandled_exception_handler(request: Request, exc: Exception) -> JSONResponse:
    log.error("unhandled error (request_id=%s)", request_id_of(request), exc_info=exc)
    return error_response(
        request,
        500,
        "internal_error",
        "unexpected server error; quote the request_id when reporting it",
    )


def install_error_handlers(app: FastAPI) -> None:
    app.add_exception_handler(RequestValidationError, validation_error_handler)
    app.add_exception_handler(DomainInputError, domain_error_handler)
    app.add_exception_handler(PoolBusy, pool_busy_handler)
    app.add_exception_handler(JobsBusy, jobs_busy_handler)
    app.add_exception_handler(WorkerDied, worker_died_handler)
    app.add_exception_handler(ComputeTimeout, timeout_handler)
    app.add_exception_handler(StarletteHTTPException, http_exception_handler)
    app.add_exception_handler(Exception, unhandled_exception_handler)
