"""Exception handlers: one per error class, each producing a stable JSON body.

Body shape everywhere: ``{"error": <code>, "detail": <str | list[FieldError]>, "request_id": ...}``
plus a few class-specific fields (``limit_s``, ``retry_after_s``, ...).
"""

from __future__ import annotations

import logging
from collections.abc import Mapping
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from app.core.compute_pool import ComputeTimeout, PoolBusy, WorkerDied
from app.core.domain import DomainInputError
from app.core.jobs import JobsBusy
from app.core.validation_errors import field_errors, json_safe

__all__ = [
    "DomainInputError",
    "describe_exception",
    "error_response",
    "install_error_handlers",
    "job_error_body",
]

log = logging.getLogger("app.errors")

_BODY_PARSE_DETAIL = "There was an error parsing the body"
_HTTP_CODES = {
    400: "bad_request",
    401: "unauthorized",
    403: "forbidden",
    404: "not_found",
    405: "method_not_allowed",
    406: "not_acceptable",
    409: "conflict",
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


# -- errors that can also end a background job --------------------------------------------------

Described = tuple[int, dict[str, Any], dict[str, str]]


def _domain(exc: DomainInputError) -> Described:
    item = {
        "field": exc.field,
        "value": json_safe(exc.value),
        "message": exc.message,
        "allowed": exc.allowed,
    }
    return 422, {"error": "invalid_input", "detail": [item]}, {}


def _busy(exc: PoolBusy) -> Described:
    detail = (
        f"All compute workers are busy and {exc.waiting} requests are waiting "
        f"(limit CRANE_MAX_QUEUE={exc.max_queue}). Retry after {exc.retry_after_s} s."
    )
    body = {"error": "busy", "detail": detail, "retry_after_s": exc.retry_after_s}
    return 503, body, {"Retry-After": str(exc.retry_after_s)}


def _jobs_busy(exc: JobsBusy) -> Described:
    detail = f"{exc.active} jobs are unfinished (limit {exc.max_active}); retry later."
    return 503, {"error": "busy", "detail": detail, "retry_after_s": 10}, {"Retry-After": "10"}


def _died(exc: WorkerDied) -> Described:
    detail = (
        f"worker died, retry (exit code {exc.exitcode}); it was replaced, the next "
        "request runs on a fresh worker."
    )
    body = {"error": "worker_died", "detail": detail, "retry_after_s": 1}
    return 503, body, {"Retry-After": "1"}


def _timeout(exc: ComputeTimeout) -> Described:
    detail = (
        f"The computation did not finish within {exc.limit_s:g} s (it was {exc.phase} "
        "when the limit passed) and was stopped. Simplify the request, or raise the "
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


def describe_exception(exc: BaseException) -> Described:
    """(status, body, headers) for the service's own error classes; 500 for anything else.

    Shared by the HTTP handlers and by background jobs (see :func:`job_error_body`).
    """
    if isinstance(exc, DomainInputError):
        return _domain(exc)
    if isinstance(exc, PoolBusy):
        return _busy(exc)
    if isinstance(exc, JobsBusy):
        return _jobs_busy(exc)
    if isinstance(exc, WorkerDied):
        return _died(exc)
    if isinstance(exc, ComputeTimeout):
        return _timeout(exc)
    return 500, {"error": "internal_error", "detail": "unexpected server error"}, {}


def job_error_body(exc: BaseException) -> dict[str, Any]:
    """The ``error`` of a failed job: the same body the request would have got."""
    status, body, _ = describe_exception(exc)
    if status == 500:
        log.error("background job failed unexpectedly", exc_info=exc)
    return body


def _from_description(request: Request, exc: BaseException) -> JSONResponse:
    status, body, headers = describe_exception(exc)
    return error_response(request, status, body.pop("error"), body.pop("detail"), headers, **body)


# -- handlers -------------------------------------------------------------------------------------


async def validation_error_handler(request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, RequestValidationError)
    return error_response(request, 422, "invalid_input", field_errors(request, exc))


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
