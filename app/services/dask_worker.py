"""Preload of a Dask worker that computes chart cells (``CRANE_DASK_SCHEDULER``).

The service's image is the worker image::

    dask worker tcp://scheduler:8786 --nworkers 4 --nthreads 1 \\
        --preload app.services.dask_worker

Every worker process imports what the compute pool's workers import (``tasks.PRELOAD``: the
compiled model) before its first cell; cells arrive as ``run_named("model.search",
"max_load", query)`` (``app.core.dask_cells``).
"""

from __future__ import annotations

import importlib
from typing import Any

from app.services.tasks import PRELOAD


def dask_setup(worker: Any) -> None:
    """Called by ``dask worker --preload`` in each worker process."""
    for module in PRELOAD:
        importlib.import_module(module)
