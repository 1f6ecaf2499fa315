"""Liveness and readiness probes (always open, never behind the API key)."""

from __future__ import annotations

from fastapi import APIRouter
from fastapi.responses import JSONResponse

from app.api.deps import PoolDep
from app.services import tasks

router = APIRouter(tags=["health"])

READY_TIMEOUT_S = 5.0


@router.get("/healthz", summary="Liveness: the web process answers")
async def healthz() -> dict[str, str]:
    return {"status": "ok"}


@router.get(
    "/readyz",
    summary="Readiness: every compute worker answers and the compiled model loads in them",
    responses={503: {"description": "Not ready (workers or model unavailable)."}},
)
async def readyz(pool: PoolDep) -> JSONResponse:
    try:
        model = await pool.submit(tasks.MODEL_INFO, timeout_s=READY_TIMEOUT_S)
    except Exception as exc:  # reported, not raised
        return _not_ready(f"model unavailable: {type(exc).__name__}: {exc}")
    healthy = await pool.warm_up(timeout_s=READY_TIMEOUT_S)
    if healthy < pool.size:
        return _not_ready(f"{healthy} of {pool.size} compute workers answered")
    return JSONResponse({"status": "ready", "workers": healthy, "model": model})


def _not_ready(detail: str) -> JSONResponse:
    return JSONResponse(status_code=503, content={"status": "not_ready", "detail": detail})
