"""Start-up and shut-down of the shared resources: compute pool, result cache, job store."""

from __future__ import annotations

import logging
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager

from fastapi import FastAPI

from app.core.cache import ResultCache
from app.core.compute_pool import ComputePool
from app.core.config import Settings
from app.core.jobs import JobStore

log = logging.getLogger("app.lifespan")

MODEL_BRIDGE = "app.services.model_bridge"  # imported by each worker at start
MODEL_RUNS = "app.services.model_runs"  # the compiled model: preloaded in workers only
STARTUP_WARM_UP_S = 60.0


def warn_if_exposed(settings: Settings) -> None:
    if not settings.auth_enabled and not settings.host_is_loopback:
        log.warning(
            "!!! SECURITY: CRANE_HOST=%s is not a loopback address and CRANE_API_KEYS is empty: "
            "the API is open to anyone who can reach this host. Set CRANE_API_KEYS. !!!",
            settings.host,
        )


@asynccontextmanager
async def lifespan(app: FastAPI) -> AsyncIterator[None]:
    settings: Settings = app.state.settings
    warn_if_exposed(settings)
    pool = ComputePool(settings.workers, settings.max_queue, preload=(MODEL_BRIDGE, MODEL_RUNS))
    await pool.start()
    healthy = await pool.warm_up(timeout_s=STARTUP_WARM_UP_S)
    log.info(
        "compute pool started",
        extra={
            "workers": settings.workers,
            "healthy": healthy,
            "max_queue": settings.max_queue,
        },
    )
    jobs = JobStore(settings.jobs_max_finished, settings.jobs_max_active)
    app.state.pool = pool
    app.state.cache = ResultCache(settings.cache_size)
    app.state.jobs = jobs
    try:
        yield
    finally:
        await jobs.cancel_all()
        await pool.shutdown()
        log.info("compute pool stopped")
