"""The real components the tests and the benchmarks both start, set up in one place: Debian's
chromium for Playwright (never a downloaded browser) and a Dask LocalCluster on loopback."""

from __future__ import annotations

import shutil
from typing import Any

from distributed import LocalCluster

CHROMIUM = shutil.which("chromium")
CHROMIUM_ARGS = [
    "--headless=new",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--no-first-run",
]


def loopback_cluster(workers: int, **options: Any) -> LocalCluster:
    """Separate worker processes on 127.0.0.1, one thread each, no dashboards, the model
    preloaded (app.services.dask_worker), as the service's cells expect."""
    return LocalCluster(  # type: ignore[no-untyped-call]
        n_workers=workers,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address=None,
        worker_dashboard_address=None,
        preload=["app.services.dask_worker"],
        **options,
    )
