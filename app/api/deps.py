"""Typed dependency aliases for route signatures: the shared resources the lifespan put on
``app.state``, the settings, and the id of the request's API key."""

from __future__ import annotations

from collections.abc import Callable
from typing import Annotated, TypeVar

from fastapi import Depends, Request

from app.core.cache import ResultCache
from app.core.compute_pool import ComputePool, Submitter
from app.core.config import Settings, get_settings
from app.core.jobs import JobStore
from app.services.advice import AdviceLog

T = TypeVar("T")


def _state(name: str, kind: type[T]) -> Callable[[Request], T]:
    def get(request: Request) -> T:
        value = getattr(request.app.state, name, None)
        if isinstance(value, kind):
            return value
        raise RuntimeError(f"app.state.{name} is not set: the app's lifespan did not run")

    return get


def get_chart_cells(request: Request) -> Submitter:
    """Where chart jobs' cells run: the Dask cluster (CRANE_DASK_SCHEDULER) or the pool."""
    cells = getattr(request.app.state, "chart_cells", None)
    return cells if cells is not None else _state("pool", ComputePool)(request)


def get_api_key_id(request: Request) -> str | None:
    """The id (a hash) of the API key that authenticated the request; None without keys."""
    value = getattr(request.state, "api_key_id", None)
    return value if isinstance(value, str) else None


SettingsDep = Annotated[Settings, Depends(get_settings)]
PoolDep = Annotated[ComputePool, Depends(_state("pool", ComputePool))]
ChartCellsDep = Annotated[Submitter, Depends(get_chart_cells)]
CacheDep = Annotated[ResultCache, Depends(_state("cache", ResultCache))]
JobsDep = Annotated[JobStore, Depends(_state("jobs", JobStore))]
AdviceDep = Annotated[AdviceLog, Depends(_state("advice", AdviceLog))]
KeyIdDep = Annotated[str | None, Depends(get_api_key_id)]
