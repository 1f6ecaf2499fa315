"""The one pattern every computing route uses: cache lookup, else run in the pool."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any, TypeVar, TypeVarTuple, Unpack

from pydantic import BaseModel

from app.core.cache import ResultCache, cache_key
from app.core.compute_pool import DEFAULT_TIMEOUT_SETTING, ComputePool

R = TypeVar("R")
Ts = TypeVarTuple("Ts")


async def cached_compute(
    pool: ComputePool,
    cache: ResultCache,
    *,
    version: str,
    request: BaseModel | Mapping[str, Any],
    fn: Callable[[Unpack[Ts]], R],
    args: tuple[*Ts],
    timeout_s: float,
    timeout_setting: str = DEFAULT_TIMEOUT_SETTING,
    wait_for_capacity: bool = False,
) -> tuple[R, bool]:
    """``(result, from_cache)`` for ``fn(*args)`` run in a worker, cached under
    sha256(canonical JSON of ``request`` + ``version``).

    ``request`` must be the *normalised* request (defaults filled, units converted, scalars
    expanded), so that equivalent requests share one entry; ``version`` must change whenever the
    answer could (model version, parameter-set hash, ...). Identical concurrent requests run once.
    ``wait_for_capacity``: see :meth:`ComputePool.submit` (background jobs only).
    """

    async def run() -> R:
        return await pool.submit(
            fn,
            *args,
            timeout_s=timeout_s,
            timeout_setting=timeout_setting,
            wait_for_capacity=wait_for_capacity,
        )

    return await cache.get_or_compute(cache_key(version, request), run)
