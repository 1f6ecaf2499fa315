"""Exception handlers: each error class maps to one stable JSON body.

Body shape everywhere: ``{"error": <code>, "detail": <str | list[FieldError]>, "request_id": ...}``
plus a few class-specific fields (``limit_s``, ``retry_after_s``, ...). Four kinds:
the request does not fit the schema (422), the model refuses it (422, ``CraneModelError``
raised in the web process or in a worker), the service could not answer (``ServiceError``),
and anything unexpected (500).
"""

from __future__ import annotations

import logging
import re
from collections.abc import Mapping
from http import HTTPStatus
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from app.core.failures import ServiceError
from app.core.validation import field_error, json_safe
from model.errors import CraneModelError, InputRangeError, IntegrationError

log = logging.getLogger("app.errors")

_BODY_PARSE_DETAIL = "There was an error parsing the body"
# the named statuses' codes: their HTTP phrase in snake case (413: the older name)
_NAMED = {400, 401, 403, 404, 405, 406, 408, 409, 415, 429}


def _code(status: int) -> str:
    if status == 413:
        return "payload_too_large"
    return (
        HTTPStatus(status).phrase.lower().replace(" ", "_")
        if status in _NAMED
        else f"http_{status}"
    )


def error_response(
    request: Request,
    status: int,
    error: str,
    detail: Any,
    headers: Mapping[str, str] | None = None,
    **extra: Any,
) -> JSONResponse:
    request_id = getattr(request.state, "request_id", None)
    body = {"error": error, "detail": detail, **extra, "request_id": request_id}
    return JSONResponse(status_code=status, content=body, headers=dict(headers or {}))


def refused_input(exc: CraneModelError) -> dict[str, Any]:
    """The 422 item for an input the model refuses (field paths are the request's)."""
    if isinstance(exc, InputRangeError):
        return {
            "field": "body." + exc.field,
            "value": json_safe(exc.value),
            "message": exc.message,
            "allowed": exc.allowed,
        }
    if isinstance(exc, IntegrationError):
        message = f"the simulation failed at t = {exc.t_s:.2f} s: {exc.reason}"
        allowed = "inputs whose simulation stays inside the model's validated range"
    else:  # e.g. no static equilibrium: the crane tips statically
        message, allowed = str(exc), "a configuration with a static equilibrium"
    return {"field": "body", "value": None, "message": message, "allowed": allowed}


def error_body(exc: BaseException) -> dict[str, Any]:
    """The ``error`` of a failed background job: the body the request would have got."""
    if isinstance(exc, ServiceError):
        return exc.body()
    if isinstance(exc, CraneModelError):
        return {"error": "invalid_input", "detail": [refused_input(exc)]}
    log.error("background job failed unexpectedly", exc_info=exc)
    return {"error": "internal_error", "detail": "unexpected server error"}


async def _validation(request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, RequestValidationError)
    items = [field_error(err) for err in exc.errors()]
    return error_response(request, 422, "invalid_input", items)


async def _model_refused(request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, CraneModelError)
    return error_response(request, 422, "invalid_input", [refused_input(exc)])


def service_error_response(request: Request, exc: ServiceError) -> JSONResponse:
    """The stable body and headers (e.g. Retry-After) of a service failure."""
    if exc.status >= 504 or exc.code == "worker_died":
        log.warning("%s: %s", exc.code, exc.detail())
    body = exc.body()
    return error_response(
        request, exc.status, body.pop("error"), body.pop("detail"), exc.headers(), **body
    )


async def _service(request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, ServiceError)
    return service_error_response(request, exc)


async def _http(request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, StarletteHTTPException)
    if exc.status_code == 400 and exc.detail == _BODY_PARSE_DETAIL:  # e.g. body not UTF-8
        item = {
            "field": "body",
            "value": None,
            "message": "the body could not be parsed",
            "allowed": "a UTF-8 encoded JSON object",
        }
        return error_response(request, 422, "invalid_input", [item])
    code = _code(exc.status_code)
    headers = dict(exc.headers or {})
    if exc.status_code == 405:  # Starlette's Allow names the first route at the path only
        headers["Allow"] = _allowed(request) or headers.get("Allow", "")
    return error_response(request, exc.status_code, code, exc.detail, headers)


def _allowed(request: Request) -> str | None:
    """Every method the OpenAPI documents at this path (HEAD with GET)."""
    for template, operations in request.app.openapi().get("paths", {}).items():
        if re.fullmatch(re.sub(r"\{[^}]+\}", "[^/]+", template), request.url.path):
            methods = {m.upper() for m in operations}
            return ", ".join(sorted(methods | ({"HEAD"} if "GET" in methods else set())))
    return None


async def _unexpected(request: Request, exc: Exception) -> JSONResponse:
    request_id = getattr(request.state, "request_id", None)
    log.error("unhandled error (request_id=%s)", request_id, exc_info=exc)
    detail = "unexpected server error; quote the request_id when reporting it"
    headers = {"X-Request-ID": request_id} if isinstance(request_id, str) else None
    return error_response(request, 500, "internal_error", detail, headers)


def install_error_handlers(app: FastAPI) -> None:
    app.add_exception_handler(RequestValidationError, _validation)
    app.add_exception_handler(CraneModelError, _model_refused)
    app.add_exception_handler(ServiceError, _service)
    app.add_exception_handler(StarletteHTTPException, _http)
    app.add_exception_handler(Exception, _unexpected)
