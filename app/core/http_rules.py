"""HTTP rules every route keeps: HEAD answers like GET without a body; a request body that is
not JSON gets 415 (before any parsing); a computing request that the pool would refuse gets its
503 before its body is read or parsed, so that a storm of refusals costs the event loop little
and /healthz stays fast. All with the service's error body and request id."""

from __future__ import annotations

from starlette.datastructures import Headers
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
    def __init__(self, app: ASGIApp) -> None:
        self.app = app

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
        if method != "HEAD":
            await self.app(scope, receive, send)
            return

        async def without_body(message: Message) -> None:
            if message["type"] == "http.response.body":
                message = {**message, "body": b""}
            await send(message)

        await self.app({**scope, "method": "GET"}, receive, without_body)
