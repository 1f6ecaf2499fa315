"""Bounded LRU cache of computation results: the key is the sha256 of the canonical JSON of
the normalised request and the version (compiled model inputs, parameter sets: a new model
never serves stale answers). Concurrent identical requests share one computation (single
flight). Meant for one event loop; the lock only guards the dictionary against threads.
"""

from __future__ import annotations

import asyncio
import hashlib
import json
import threading
from collections import OrderedDict
from collections.abc import Awaitable, Callable, Mapping
from typing import Any, TypeVar, TypeVarTuple, Unpack, cast

from app.core.compute_pool import Submitter

T = TypeVar("T")
R = TypeVar("R")
Ts = TypeVarTuple("Ts")

_MISSING = object()


def canonical_json(payload: Any) -> str:
    """Deterministic JSON: sorted keys, no whitespace, UTF-8, NaN/Infinity refused."""
    return json.dumps(
        payload, sort_keys=True, separators=(",", ":"), ensure_ascii=False, allow_nan=False
    )


def cache_key(version: str, request: Mapping[str, Any]) -> str:
    """sha256 (hex) of the canonical JSON of the normalised request plus the version."""
    document = canonical_json({"request": dict(request), "version": version})
    return hashlib.sha256(document.encode("utf-8")).hexdigest()


class ResultCache:
    """LRU of at most ``max_size`` entries (0 disables storing; single flight still applies)."""

    def __init__(self, max_size: int, version: str = "") -> None:
        self.max_size, self.version = max_size, version
        self._data: OrderedDict[str, object] = OrderedDict()
        self._lock = threading.Lock()
        self._inflight: dict[str, asyncio.Future[object]] = {}

    def __len__(self) -> int:
        return len(self._data)

    def get(self, key: str) -> object | None:
        """The cached value, or ``None`` (``None`` itself is never stored)."""
        value = self._lookup(key)
        return None if value is _MISSING else value

    def put(self, key: str, value: object) -> None:
        if self.max_size <= 0 or value is None:
            return
        with self._lock:
            self._data[key] = value
            self._data.move_to_end(key)
            while len(self._data) > self.max_size:
                self._data.popitem(last=False)

    async def get_or_compute(self, key: str, compute: Callable[[], Awaitable[T]]) -> tuple[T, bool]:
        """Return ``(value, from_cache)``; compute at most once per key at a time.

        Exceptions are not cached; concurrent waiters for the same key receive the same one.
        """
        while True:
            value = self._lookup(key)
            if value is not _MISSING:
                return cast(T, value), True
            pending = self._inflight.get(key)
            if pending is None:
                break
            try:
                return cast(T, await asyncio.shield(pending)), True
            except asyncio.CancelledError:
                if pending.cancelled():  # the computing request went away: take over
                    continue
                raise
        future: asyncio.Future[object] = asyncio.get_running_loop().create_future()
        future.add_done_callback(_mark_retrieved)
        self._inflight[key] = future
        try:
            result = await compute()
        except asyncio.CancelledError:
            future.cancel()
            raise
        except BaseException as exc:
            future.set_exception(exc)
            raise
        finally:
            self._inflight.pop(key, None)
        self.put(key, result)
        future.set_result(result)
        return result, False

    async def computed(
        self,
        pool: Submitter,
        fn: Callable[[Unpack[Ts]], R],
        *args: *Ts,
        key: Mapping[str, Any],
        timeout_s: float,
        wait_for_capacity: bool = False,
    ) -> tuple[R, bool]:
        """``(result, from_cache)`` for ``fn(*args)`` run in a worker of ``pool``, cached under
        ``key`` (the *normalised* request, a schema's ``echo()``: equivalent requests share one
        entry) and the cache's version. ``wait_for_capacity``: :meth:`ComputePool.submit`."""

        async def run() -> R:
            return await pool.submit(
                fn, *args, timeout_s=timeout_s, wait_for_capacity=wait_for_capacity
            )

        return await self.get_or_compute(cache_key(self.version, key), run)

    def _lookup(self, key: str) -> object:
        with self._lock:
            if key in self._data:
                self._data.move_to_end(key)
                return self._data[key]
        return _MISSING


def _mark_retrieved(future: asyncio.Future[object]) -> None:
    """Avoid 'exception was never retrieved' warnings when nobody else was waiting."""
    if not future.cancelled():
        future.exception()
