"""Builds the FastAPI application: ``app = create_app()`` (run: ``python -m app``)."""

from __future__ import annotations

from fastapi import APIRouter, FastAPI, Security
from fastapi.middleware.cors import CORSMiddleware
from fastapi.staticfiles import StaticFiles
from starlette.middleware.gzip import GZipMiddleware

from app.api.routes import advice, catalogue, docs, health, jobs, load_chart, max_load, simulate
from app.api.schemas.errors import COMMON_ERROR_RESPONSES
from app.core.config import Settings, get_settings
from app.core.errors import install_error_handlers
from app.core.http_rules import HttpRulesMiddleware
from app.core.lifespan import lifespan_with
from app.core.logging import RequestLogMiddleware, setup_logging
from app.core.security import ApiKeyMiddleware, api_key_scheme
from app.services.catalogue import CACHE_VERSION
from app.services.storage import storage
from app.services.tasks import PRELOAD

API_VERSION = "0.1.0"


def create_app(
    settings: Settings | None = None,
    *,
    extra_routers: tuple[APIRouter, ...] = (),
    preload: tuple[str, ...] = (),
) -> FastAPI:
    """Build the app (no global side effects: logging is configured by the module below).

    ``extra_routers`` are mounted under ``/v1`` and ``preload`` adds modules every worker
    imports: the tests' app uses both; the service uses neither.
    """
    settings = settings or get_settings()
    app = FastAPI(
        title="Truck-crane dynamic load service",
        version=API_VERSION,
        summary="Maximum load without outrigger lift-off, from a dynamic simulation.",
        docs_url=None,
        redoc_url=None,
        swagger_ui_oauth2_redirect_url=None,
        lifespan=lifespan_with(PRELOAD + preload, CACHE_VERSION, hooks=(storage,)),
    )
    app.state.settings = settings
    app.dependency_overrides[get_settings] = lambda: settings
    install_error_handlers(app)
    app.include_router(health.router)
    app.include_router(docs.router)
    v1 = APIRouter(
        prefix="/v1",
        # The key is enforced by ApiKeyMiddleware; this only documents it in OpenAPI.
        dependencies=[Security(api_key_scheme)] if settings.auth_enabled else [],
        responses=COMMON_ERROR_RESPONSES,
    )
    for router in (max_load.router, simulate.router, load_chart.router,
                   jobs.router, catalogue.router, advice.router, *extra_routers):  # fmt: skip
        v1.include_router(router)
    app.include_router(v1)
    app.mount("/static", StaticFiles(directory=docs.STATIC_DIR), name="static")
    # Middleware: the last added is the outermost. Order: log -> gzip -> CORS -> key -> HTTP
    # rules (415, a busy pool's 503, body size and time; HEAD as GET without a body).
    app.add_middleware(
        HttpRulesMiddleware, max_bytes=settings.max_body_bytes, timeout_s=settings.body_timeout_s
    )
    app.add_middleware(ApiKeyMiddleware, api_keys=settings.api_keys)
    if settings.cors_origins:
        app.add_middleware(
            CORSMiddleware,
            allow_origins=settings.cors_origins,
            allow_methods=["GET", "POST", "DELETE", "OPTIONS"],
            allow_headers=["Content-Type", "X-API-Key", "X-Request-ID"],
            expose_headers=["Location", "Retry-After", "X-Request-ID"],
        )
    app.add_middleware(GZipMiddleware, minimum_size=1024)
    app.add_middleware(RequestLogMiddleware)
    return app


def serve() -> FastAPI:
    """The service as ``uvicorn`` runs it: JSON logs, then the app from the environment."""
    setup_logging(get_settings().log_level)  # before uvicorn's start-up lines, so all are JSON
    return create_app()
