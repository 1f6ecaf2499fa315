"""Optional API-key protection of every ``/v1/*`` path (``CRANE_API_KEYS`` empty: off): the
request must carry ``X-API-Key`` equal to one of the keys (constant-time comparison); the rest
(``/``, ``/healthz``, ``/readyz``, ``/docs``, ``/openapi.json``, ``/static/*``) stays open. An
ASGI middleware, so no route can forget it, unknown ``/v1`` paths included (401, not 404);
CORS preflights are answered by the CORS middleware outside this one.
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


def is_protected(scope: Scope) -> bool:
    """``/v1`` or below, the proxy's ``root_path`` prefix removed (Starlette keeps it in
    ``path``)."""
    path: str = scope["path"]
    root: str = scope.get("root_path", "")
    path = path[len(root) :] if root and path.startswith(root) else path
    return path == PROTECTED_PREFIX or path.startswith(PROTECTED_PREFIX + "/")


class ApiKeyMiddleware:
    def __init__(self, app: ASGIApp, api_keys: Sequence[str]) -> None:
        self.app = app
        self._keys = [key.encode("utf-8") for key in api_keys]

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or not self._keys or not is_protected(scope):
            await self.app(scope, receive, send)
            return
        supplied = [v for k, v in scope.get("headers", []) if k == b"x-api-key"]
        key = matching_key(supplied[0], self._keys) if len(supplied) == 1 else None
        if key is not None:
            scope.setdefault("state", {})["api_key_id"] = key_id(key)  # request.state.api_key_id
            await self.app(scope, receive, send)
            return
        detail = f"missing {API_KEY_HEADER} header" if not supplied else f"invalid {API_KEY_HEADER}"
        headers = {"WWW-Authenticate": API_KEY_HEADER}
        response = error_response(Request(scope), 401, "unauthorized", detail, headers)
        await response(scope, receive, send)
