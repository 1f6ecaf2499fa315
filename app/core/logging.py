"""Structured JSON logs: one line per log record, and one ``request`` line per HTTP request.

The request line carries method, path, status, duration_ms, the sha256 of the request body
(``inputs_sha256``, so an answer can be traced to its exact inputs without logging them), the
request id (also returned as the ``X-Request-ID`` header) and, if the route set
``request.state.log_summary``, a short summary of the result.
"""

from __future__ import annotations

import hashlib
import json
import logging
import re
import sys
import time
import uuid
from typing import Any

from starlette.datastructures import Headers
from starlette.types import ASGIApp, Message, Receive, Scope, Send

request_log = logging.getLogger("app.request")

_REQUEST_ID_RE = re.compile(r"^[A-Za-z0-9._-]{1,64}$")
_STANDARD_ATTRS = set(vars(logging.makeLogRecord({}))) | {"message", "asctime", "color_message"}


class JsonFormatter(logging.Formatter):
    def format(self, record: logging.LogRecord) -> str:
        entry: dict[str, Any] = {
            "ts": round(record.created, 3),
            "level": record.levelname,
            "logger": record.name,
            "msg": record.getMessage(),
        }
        for key, value in vars(record).items():
            if key not in _STANDARD_ATTRS and not key.startswith("_"):
                entry[key] = value
        if record.exc_info:
            entry["exc"] = self.formatException(record.exc_info)
        return json.dumps(entry, default=str, ensure_ascii=False)


def setup_logging(level: str) -> None:
    """JSON lines on stderr for the root logger; uvicorn's access log is replaced by ours."""
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(JsonFormatter())
    root = logging.getLogger()
    root.handlers[:] = [handler]
    root.setLevel(level)
    for name in ("uvicorn", "uvicorn.error"):
        logging.getLogger(name).handlers[:] = []
        logging.getLogger(name).propagate = True
    access = logging.getLogger("uvicorn.access")
    access.handlers[:] = []
    access.propagate = False
    access.disabled = True


class RequestLogMiddleware:
    """Pure ASGI middleware (does not buffer bodies; hashes them as they stream in)."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        started = time.perf_counter()
        state = scope.setdefault("state", {})
        request_id = _incoming_request_id(scope) or uuid.uuid4().hex
        state["request_id"] = request_id
        digest = hashlib.sha256()
        body_bytes = 0
        status = 500

        async def receive_hashing() -> Message:
            nonlocal body_bytes
            message = await receive()
            if message["type"] == "http.request":
                chunk = message.get("body", b"")
                digest.update(chunk)
                body_bytes += len(chunk)
            return message

        async def send_with_id(message: Message) -> None:
            nonlocal status
            if message["type"] == "http.response.start":
                status = int(message["status"])
                headers = list(message.get("headers", []))
                headers.append((b"x-request-id", request_id.encode("ascii")))
                message = {**message, "headers": headers}
            await send(message)

        try:
            await self.app(scope, receive_hashing, send_with_id)
        finally:
            extra: dict[str, Any] = {
                "event": "request",
                "request_id": request_id,
                "method": scope.get("method"),
                "path": scope.get("path"),
                "status": status,
                "duration_ms": round((time.perf_counter() - started) * 1000.0, 2),
                "inputs_sha256": digest.hexdigest() if body_bytes else None,
                "body_bytes": body_bytes,
            }
            summary = state.get("log_summary")
            if summary is not None:
                extra["summary"] = summary
            request_log.info("request", extra=extra)


def _incoming_request_id(scope: Scope) -> str | None:
    text = Headers(scope=scope).get("x-request-id", "")
    return text if _REQUEST_ID_RE.match(text) else None
