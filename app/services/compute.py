"""The one pattern every computing route uses: cache lookup, else run in the pool."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any, Protocol, TypeVar, TypeVarTuple, Unpack

from app.core.cache import ResultCache, cache_key
from app.core.compute_pool import DEFAULT_TIMEOUT_SETTING
from app.services.catalogue import CACHE_VERSION

R = TypeVar("R")
Ts = TypeVarTuple("Ts")


class Submitter(Protocol):
    """Where computations run: the local :class:`ComputePool`, or for chart cells a Dask
    cluster (``app.core.dask_cells.DaskCells``), with the same ``submit``."""

    async def submit(
        self,
        fn: Callable[[Unpack[Ts]], R],
        *args: *Ts,
        timeout_s: float,
        timeout_setting: str = ...,
        wait_for_capacity: bool = ...,
    ) -> R: ...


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
    version: str = CACHE_VERSION,
) -> tuple[R, bool]:
    """``(result, from_cache)`` for ``fn(*args)`` run in a worker, cached under
    sha256(canonical JSON of ``key`` + ``version``).

    ``key`` must be the *normalised* request (a schema's ``echo()``), so that equivalent
    requests share one entry; ``version`` changes whenever the answer could (model inputs,
    parameter sets). Identical concurrent requests run once. ``wait_for_capacity``: see
    :meth:`ComputePool.submit` (background jobs only).
    """

    async def run() -> R:
        return await pool.submit(
            fn,
            *args,
            timeout_s=timeout_s,
            timeout_setting=timeout_setting,
            wait_for_capacity=wait_for_capacity,
        )

    return await cache.get_or_compute(cache_key(version, key), run)
