"""Assembles the ``/v1`` API."""

from __future__ import annotations

from fastapi import APIRouter, Security

from app.api.routes import capacity, catalogue, jobs, load_chart, max_load, simulate
from app.api.schemas.errors import COMMON_ERROR_RESPONSES
from app.core.config import Settings
from app.core.security import api_key_scheme


def build_v1_router(settings: Settings, *extra: APIRouter) -> APIRouter:
    """``/v1`` with every route; ``extra`` routers are mounted under it too (tests add theirs)."""
    v1 = APIRouter(
        prefix="/v1",
        # The key is enforced by ApiKeyMiddleware; this only documents it in OpenAPI.
        dependencies=[Security(api_key_scheme)] if settings.auth_enabled else [],
        responses=COMMON_ERROR_RESPONSES,
    )
    for router in (max_load.router, capacity.router, simulate.router, load_chart.router,
                   jobs.router, catalogue.router, *extra):  # fmt: skip
        v1.include_router(router)
    return v1
