"""``cached_compute(pool, cache, ...)``: the chart cells' name for ``ResultCache.computed``."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any, TypeVar, TypeVarTuple, Unpack

from app.core.cache import ResultCache
from app.core.compute_pool import DEFAULT_TIMEOUT_SETTING, Submitter

__all__ = ["Submitter", "cached_compute"]
R = TypeVar("R")
Ts = TypeVarTuple("Ts")


async def cached_compute(
    pool: Submitter,
    cache: ResultCache,
    *,
    key: Mapping[str, Any],
    fn: Callable[[Unpack[Ts]], R],
    args: tuple[*Ts],
    timeout_s: float,
    timeout_setting: str = DEFAULT_TIMEOUT_SETTING,
    wait_for_capacity: bool = False,
) -> tuple[R, bool]:
    return await cache.computed(
        pool,
        fn,
        *args,
        key=key,
        timeout_s=timeout_s,
        timeout_setting=timeout_setting,
        wait_for_capacity=wait_for_capacity,
    )
