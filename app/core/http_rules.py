"""HTTP rules every route keeps, checked in this order before any parsing, all with the service's
error body and request id: a request body that is not JSON gets 415; a computing request that
the pool would refuse gets its 503 before its body is read (a storm of refusals costs the event
loop little and /healthz stays fast); a body larger than ``CRANE_MAX_BODY_BYTES`` gets 413 (by
its Content-Length, or counted as it streams in), one slower than ``CRANE_BODY_TIMEOUT_S``
between chunks 408 (a truncated body is not held forever). HEAD answers like GET, no body."""

from __future__ import annotations

import asyncio

from starlette.datastructures import Headers
from starlette.exceptions import HTTPException
from starlette.requests import Request
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from app.core.errors import error_response, service_error_response

_BODY_METHODS = {"POST", "PUT", "PATCH"}
# interactive computing routes: refused early when every worker is busy and the queue is full
_COMPUTING = {"/v1/max-load", "/v1/simulate", "/v1/simulate/plot", "/v1/capacity-around"}


def _is_json(content_type: str) -> bool:
    media = content_type.split(";", 1)[0].strip().lower()
    return media == "application/json" or (
        media.startswith("application/") and media.endswith("+json")
    )


class HttpRulesMiddleware:
    def __init__(self, app: ASGIApp, max_bytes: int, timeout_s: float = 30.0) -> None:
        self.app, self.max_bytes, self.timeout_s = app, max_bytes, timeout_s

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        method = scope["method"]
        headers = Headers(scope=scope)
        if method in _BODY_METHODS and scope["path"].startswith("/v1/"):
            has_body = headers.get("content-length", "0") != "0" or "transfer-encoding" in headers
            if has_body and not _is_json(headers.get("content-type", "")):
                response = error_response(
                    Request(scope),
                    415,
                    "unsupported_media_type",
                    "send the request body as JSON with 'Content-Type: application/json'",
                )
                await response(scope, receive, send)
                return
        if method == "POST" and scope["path"] in _COMPUTING:
            pool = getattr(scope["app"].state, "pool", None) if "app" in scope else None
            refusal = pool.busy() if pool is not None else None
            if refusal is not None:
                await service_error_response(Request(scope), refusal)(scope, receive, send)
                return
        declared = headers.get("content-length", "")
        if declared.isdigit() and int(declared) > self.max_bytes:
            response = error_response(Request(scope), 413, "payload_too_large",
                                      self._too_large(), {"Connection": "close"})  # fmt: skip
            await response(scope, receive, send)
            return
        seen = 0

        async def limited_receive() -> Message:
            nonlocal seen
            try:
                message = await asyncio.wait_for(receive(), self.timeout_s)
            except TimeoutError:
                detail = f"request body not received within {self.timeout_s:g} s"
                raise HTTPException(408, detail + " (CRANE_BODY_TIMEOUT_S)") from None
            if message["type"] == "http.request":
                seen += len(message.get("body", b""))
                if seen > self.max_bytes:  # re-raised by FastAPI's body reader -> handler
                    raise HTTPException(413, self._too_large())
            return message

        if method != "HEAD":
            await self.app(scope, limited_receive, send)
            return

        async def without_body(message: Message) -> None:
            if message["type"] == "http.response.body":
                message = {**message, "body": b""}
            await send(message)

        await self.app({**scope, "method": "GET"}, limited_receive, without_body)

    def _too_large(self) -> str:
        return f"request body larger than {self.max_bytes} bytes (CRANE_MAX_BODY_BYTES)"
