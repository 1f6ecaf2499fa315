"""Typed dependency aliases for route signatures."""

from __future__ import annotations

from typing import Annotated, TypeVar

from fastapi import Depends, Request

from app.core.cache import ResultCache
from app.core.compute_pool import ComputePool
from app.core.config import Settings, get_settings
from app.core.jobs import JobStore

T = TypeVar("T")


def _state(request: Request, name: str, kind: type[T]) -> T:
    value = getattr(request.app.state, name, None)
    if isinstance(value, kind):
        return value
    raise RuntimeError(f"app.state.{name} is not set: the app's lifespan did not run")


def get_pool(request: Request) -> ComputePool:
    return _state(request, "pool", ComputePool)


def get_cache(request: Request) -> ResultCache:
    return _state(request, "cache", ResultCache)


def get_jobs(request: Request) -> JobStore:
    return _state(request, "jobs", JobStore)


SettingsDep = Annotated[Settings, Depends(get_settings)]
PoolDep = Annotated[ComputePool, Depends(get_pool)]
CacheDep = Annotated[ResultCache, Depends(get_cache)]
JobsDep = Annotated[JobStore, Depends(get_jobs)]
