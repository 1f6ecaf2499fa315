"""Offline API docs (Swagger UI from ``app/static/swagger-ui``, no CDN), the tablet page and its
icon. Every URL in /docs carries the proxy's ``root_path``, so the docs work behind a prefix."""

from __future__ import annotations

from pathlib import Path

from fastapi import APIRouter, Request
from fastapi.openapi.docs import get_swagger_ui_html
from fastapi.responses import FileResponse, HTMLResponse

STATIC_DIR = Path(__file__).resolve().parents[2] / "static"
TABLET_PAGE = STATIC_DIR / "tablet.html"
SWAGGER_DIR = "/static/swagger-ui"
FAVICON = STATIC_DIR / "swagger-ui" / "favicon-32x32.png"

router = APIRouter(include_in_schema=False)


@router.get("/docs")
async def swagger_ui(request: Request) -> HTMLResponse:
    root = request.scope.get("root_path", "").rstrip("/")
    return get_swagger_ui_html(
        openapi_url=root + (request.app.openapi_url or "/openapi.json"),
        title=f"{request.app.title} - API docs",
        swagger_js_url=f"{root}{SWAGGER_DIR}/swagger-ui-bundle.js",
        swagger_css_url=f"{root}{SWAGGER_DIR}/swagger-ui.css",
        swagger_favicon_url=f"{root}{SWAGGER_DIR}/favicon-32x32.png",
        swagger_ui_parameters={
            "validatorUrl": None,  # the default would fetch a badge from swagger.io
            "displayRequestDuration": True,
            "persistAuthorization": True,
        },
    )


@router.get("/favicon.ico")
async def favicon() -> FileResponse:
    return FileResponse(FAVICON, media_type="image/png")


@router.get("/")
async def index() -> FileResponse:
    """The page for site tablets (one self-contained HTML file, no external assets)."""
    return FileResponse(TABLET_PAGE, media_type="text/html; charset=utf-8")
