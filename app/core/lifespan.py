"""Start-up and shut-down of the shared resources: compute pool, result cache, job store, and
the Dask client when ``CRANE_DASK_SCHEDULER`` is set (chart jobs' cells then run there)."""

from __future__ import annotations

import logging
from collections.abc import AsyncIterator, Callable, Sequence
from contextlib import AbstractAsyncContextManager, AsyncExitStack, asynccontextmanager

from fastapi import FastAPI

from app.core.cache import ResultCache
from app.core.compute_pool import ComputePool
from app.core.config import Settings
from app.core.dask_cells import DaskCells
from app.core.jobs import JobStore

log = logging.getLogger("app.lifespan")

STARTUP_WARM_UP_S = 60.0

Lifespan = Callable[[FastAPI], AbstractAsyncContextManager[None]]


def lifespan_with(
    preload: Sequence[str], cache_version: str, hooks: Sequence[Lifespan] = ()
) -> Lifespan:
    """The app's lifespan; every worker imports ``preload`` when it starts; cached answers are
    keyed with ``cache_version``. ``hooks`` run inside, in order, once pool, cache and job
    store exist (the database: app.services)."""

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        settings: Settings = app.state.settings
        pool = ComputePool(
            settings.workers,
            settings.max_queue,
            preload=tuple(preload),
            interactive_workers=settings.interactive_workers,
        )
        async with AsyncExitStack() as stack:  # closed in reverse order
            await pool.start()
            stack.callback(log.info, "compute pool stopped")
            stack.push_async_callback(pool.shutdown)
            healthy = await pool.warm_up(timeout_s=STARTUP_WARM_UP_S)
            log.info(
                "compute pool started",
                extra={
                    "workers": settings.workers,
                    "healthy": healthy,
                    "max_queue": settings.max_queue,
                    "interactive_workers": pool.interactive_workers,
                },
            )
            dask: DaskCells | None = None
            if settings.dask_scheduler:
                dask = await DaskCells.connect(settings.dask_scheduler)
                stack.push_async_callback(dask.close)
            app.state.pool = pool
            app.state.chart_cells = dask or pool  # where chart jobs' cells run
            app.state.cache = ResultCache(settings.cache_size, cache_version)
            app.state.jobs = jobs = JobStore(settings.jobs_max_finished, settings.jobs_max_active)
            stack.push_async_callback(jobs.cancel_all)
            for hook in hooks:
                await stack.enter_async_context(hook(app))
            yield

    return lifespan
