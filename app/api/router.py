"""Assembles the ``/v1`` API."""

from __future__ import annotations

from fastapi import APIRouter, Security

from app.api.routes import catalogue, jobs, load_chart, max_load, simulate
from app.api.schemas.errors import COMMON_ERROR_RESPONSES
from app.core.config import Settings
from app.core.security import api_key_scheme


def build_v1_router(settings: Settings) -> APIRouter:
    v1 = APIRouter(
        prefix="/v1",
        # The key is enforced by ApiKeyMiddleware; this only documents it in OpenAPI.
        dependencies=[Security(api_key_scheme)] if settings.auth_enabled else [],
        responses=COMMON_ERROR_RESPONSES,
    )
    v1.include_router(max_load.router)
    v1.include_router(simulate.router)
    v1.include_router(load_chart.router)
    v1.include_router(jobs.router)
    v1.include_router(catalogue.router)
    if settings.enable_test_routes:
        from app.api.routes import testing_routes

        v1.include_router(testing_routes.router)
    return v1
