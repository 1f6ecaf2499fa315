"""The database at start-up and shut-down: migrations, jobs a previous process left unfinished
(marked ``interrupted``), retention pruning (at start-up, then hourly), the advice log."""

from __future__ import annotations

import asyncio
import logging
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager, suppress
from datetime import UTC, datetime, timedelta

from fastapi import FastAPI

from app.core.config import Settings
from app.core.jobs import JobStore
from app.db.advice import AdviceLog
from app.db.database import Database
from app.db.jobs import JobRecords

log = logging.getLogger("app.storage")
PRUNE_EVERY_S = 3600.0


def prune(settings: Settings, advice: AdviceLog, jobs: JobRecords) -> None:
    """Blocking: delete advice and finished jobs older than CRANE_RETENTION_DAYS."""
    if settings.retention_days is None:
        return
    cutoff = datetime.now(UTC) - timedelta(days=settings.retention_days)
    removed = advice.prune(cutoff), jobs.prune(cutoff)
    log.info("retention", extra={"advice_deleted": removed[0], "jobs_deleted": removed[1]})


async def _prune_forever(db: Database, settings: Settings, advice: AdviceLog,
                         jobs: JobRecords) -> None:  # fmt: skip
    while True:
        await asyncio.sleep(PRUNE_EVERY_S)
        await db.call(lambda _: prune(settings, advice, jobs))


@asynccontextmanager
async def storage(app: FastAPI) -> AsyncIterator[None]:
    settings: Settings = app.state.settings
    store: JobStore = app.state.jobs
    db = Database(settings.database)
    await asyncio.to_thread(db.migrate)
    records, advice = JobRecords(db), AdviceLog(db)
    interrupted = await asyncio.to_thread(records.interrupt_unfinished)
    await asyncio.to_thread(prune, settings, advice, records)
    log.info("database ready", extra={"dialect": db.dialect, "jobs_interrupted": interrupted})
    store.sink = records
    app.state.advice = advice
    pruner = asyncio.get_running_loop().create_task(_prune_forever(db, settings, advice, records))
    try:
        yield
    finally:
        pruner.cancel()
        with suppress(asyncio.CancelledError):
            await pruner
        await store.cancel_all()  # running jobs end 'interrupted', written before closing
        await asyncio.to_thread(db.close)
