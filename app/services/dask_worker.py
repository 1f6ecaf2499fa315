"""Preload of a Dask worker that computes chart cells (``dask worker ... --preload
app.services.dask_worker``, docs/architecture.md): it imports what the pool's workers import
(``tasks.PRELOAD``: the compiled model) before its first cell."""

from __future__ import annotations

import importlib
from typing import Any

from app.services.tasks import PRELOAD


def dask_setup(worker: Any) -> None:
    """Called by ``dask worker --preload`` in each worker process."""
    for module in PRELOAD:
        importlib.import_module(module)
