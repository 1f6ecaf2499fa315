"""Typed dependency aliases for route signatures."""

from __future__ import annotations

from typing import Annotated, TypeVar

from fastapi import Depends, Request

from app.core.cache import ResultCache
from app.core.compute_pool import ComputePool, Submitter
from app.core.config import Settings, get_settings
from app.core.jobs import JobStore
from app.services.advice import AdviceLog

T = TypeVar("T")


def _state(request: Request, name: str, kind: type[T]) -> T:
    value = getattr(request.app.state, name, None)
    if isinstance(value, kind):
        return value
    raise RuntimeError(f"app.state.{name} is not set: the app's lifespan did not run")


def get_pool(request: Request) -> ComputePool:
    return _state(request, "pool", ComputePool)


def get_chart_cells(request: Request) -> Submitter:
    """Where chart jobs' cells run: the Dask cluster (CRANE_DASK_SCHEDULER) or the pool."""
    cells = getattr(request.app.state, "chart_cells", None)
    return cells if cells is not None else get_pool(request)


def get_cache(request: Request) -> ResultCache:
    return _state(request, "cache", ResultCache)


def get_jobs(request: Request) -> JobStore:
    return _state(request, "jobs", JobStore)


def get_advice(request: Request) -> AdviceLog:
    return _state(request, "advice", AdviceLog)


def get_api_key_id(request: Request) -> str | None:
    """The id (a hash) of the API key that authenticated the request; None without keys."""
    value = getattr(request.state, "api_key_id", None)
    return value if isinstance(value, str) else None


SettingsDep = Annotated[Settings, Depends(get_settings)]
PoolDep = Annotated[ComputePool, Depends(get_pool)]
ChartCellsDep = Annotated[Submitter, Depends(get_chart_cells)]
CacheDep = Annotated[ResultCache, Depends(get_cache)]
JobsDep = Annotated[JobStore, Depends(get_jobs)]
AdviceDep = Annotated[AdviceLog, Depends(get_advice)]
KeyIdDep = Annotated[str | None, Depends(get_api_key_id)]
