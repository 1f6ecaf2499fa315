"""Optional API-key protection of every ``/v1/*`` path.

With ``CRANE_API_KEYS`` empty, authentication is off. Otherwise a request to ``/v1`` or below
must carry ``X-API-Key`` equal to one of the keys (constant-time comparison). Everything else
(``/``, ``/healthz``, ``/readyz``, ``/docs``, ``/openapi.json``, ``/static/*``) stays open.
Enforcement is an ASGI middleware so that no route can forget it, including unknown ``/v1``
paths (which answer 401, not 404, to an anonymous caller). CORS preflights pass (the CORS
middleware sits outside this one and answers them).
"""

from __future__ import annotations

import hashlib
import hmac
from collections.abc import Sequence

from fastapi.security import APIKeyHeader
from starlette.requests import Request
from starlette.types import ASGIApp, Receive, Scope, Send

from app.core.errors import error_response

API_KEY_HEADER = "X-API-Key"
PROTECTED_PREFIX = "/v1"

api_key_scheme = APIKeyHeader(
    name=API_KEY_HEADER,
    auto_error=False,
    description="Required on /v1/* when the service is configured with CRANE_API_KEYS.",
)
"""Documents the header in OpenAPI (Swagger's Authorize button); the check is the middleware."""


def matching_key(candidate: bytes, keys: Sequence[bytes]) -> bytes | None:
    """The key equal to ``candidate`` (every key is compared: no early exit), or None."""
    found = None
    for key in keys:
        if hmac.compare_digest(candidate, key):
            found = key
    return found


def key_id(key: bytes) -> str:
    """What records name a key by: ``key-`` and 16 hex digits of its sha256, never the key."""
    return "key-" + hashlib.sha256(key).hexdigest()[:16]


def is_protected(path: str) -> bool:
    return path == PROTECTED_PREFIX or path.startswith(PROTECTED_PREFIX + "/")


class ApiKeyMiddleware:
    def __init__(self, app: ASGIApp, api_keys: Sequence[str]) -> None:
        self.app = app
        self._keys = [key.encode("utf-8") for key in api_keys]

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or not self._keys or not is_protected(_route_path(scope)):
            await self.app(scope, receive, send)
            return
        supplied = [v for k, v in scope.get("headers", []) if k == b"x-api-key"]
        key = matching_key(supplied[0], self._keys) if len(supplied) == 1 else None
        if key is not None:
            scope.setdefault("state", {})["api_key_id"] = key_id(key)  # request.state.api_key_id
            await self.app(scope, receive, send)
            return
        detail = f"missing {API_KEY_HEADER} header" if not supplied else f"invalid {API_KEY_HEADER}"
        await _send_unauthorized(scope, receive, send, detail)


def _route_path(scope: Scope) -> str:
    """The path without the proxy's ``root_path`` prefix (Starlette keeps it in ``path``)."""
    path: str = scope["path"]
    root: str = scope.get("root_path", "")
    return path[len(root) :] if root and path.startswith(root) else path


async def _send_unauthorized(scope: Scope, receive: Receive, send: Send, detail: str) -> None:
    headers = {"WWW-Authenticate": API_KEY_HEADER}
    response = error_response(Request(scope), 401, "unauthorized", detail, headers)
    await response(scope, receive, send)
