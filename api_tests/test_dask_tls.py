"""Chart jobs on a Dask cluster over mutual TLS, configured as docs/architecture.md says: a real
``distributed.LocalCluster`` on 127.0.0.1 that speaks only ``tls://``, with certificates
signed by a CA of the test's own (Debian's ``openssl`` makes them), always closed.

The service, given the scheduler's ``tls://`` address and its client certificate through
Dask's own configuration (the ``DASK_DISTRIBUTED__COMM__TLS__*`` environment), runs a chart
job there with the same cells as the local pool; a client whose certificate another CA signed
cannot connect, nor one that speaks plain TCP.
"""

from __future__ import annotations

import asyncio
import shutil
import subprocess
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import dask
import pytest
from distributed import LocalCluster
from distributed.security import Security

from api_tests.conftest import (
    PAPER_SLEWING,
    Server,
    assert_same_cells,
    finished_job,
    job_cells,
    start_server,
    stop,
    without,
)
from api_tests.real_components import loopback_cluster
from app.core.dask_cells import DaskCells

OPENSSL = shutil.which("openssl")
pytestmark = pytest.mark.skipif(OPENSSL is None, reason="openssl is not installed")

CHART = "/v1/load-chart"
BODY = {**without(PAPER_SLEWING, "radius_m", "boom_length_m"),
        "radii_m": [6.5, 9.5, 11.5], "boom_lengths_m": [12.5, 15.5]}  # fmt: skip
# a job (more cells than a direct chart's, which runs on the pool), at radii no other test asks
# for (the shared server caches cells)
CONNECT_TIMEOUT_S = 5.0
CLOSE_TIMEOUT_S = 30


def _openssl(*args: str, cwd: Path) -> None:
    subprocess.run([str(OPENSSL), *args], cwd=cwd, check=True, capture_output=True, timeout=60)


def make_ca(folder: Path, name: str) -> None:
    """A CA's key (name.key) and self-signed certificate (name.pem), valid two days."""
    _openssl("req", "-x509", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1",
             "-nodes", "-keyout", f"{name}.key", "-out", f"{name}.pem", "-days", "2",
             "-subj", f"/CN={name}", cwd=folder)  # fmt: skip


def make_party(folder: Path, ca: str, name: str) -> tuple[str, str]:
    """A party's certificate signed by ca and its key: (name.pem, name.key) as paths."""
    _openssl("req", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes",
             "-keyout", f"{name}.key", "-out", f"{name}.csr", "-subj", f"/CN={name}",
             cwd=folder)  # fmt: skip
    _openssl("x509", "-req", "-in", f"{name}.csr", "-CA", f"{ca}.pem", "-CAkey", f"{ca}.key",
             "-CAcreateserial", "-out", f"{name}.pem", "-days", "2", cwd=folder)  # fmt: skip
    return str(folder / f"{name}.pem"), str(folder / f"{name}.key")


@pytest.fixture(scope="module")
def certificates(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    """The cluster's CA and the certificates of its scheduler, workers and the service, and a
    client certificate from another CA."""
    folder = tmp_path_factory.mktemp("tls")
    make_ca(folder, "crane-ca")
    make_ca(folder, "other-ca")
    parties = {p: make_party(folder, "crane-ca", p) for p in ("scheduler", "worker", "client")}
    return {"ca": str(folder / "crane-ca.pem"), **parties,
            "stranger": make_party(folder, "other-ca", "stranger")}  # fmt: skip


@pytest.fixture(scope="module")
def tls_cluster(certificates: dict[str, Any]) -> Iterator[LocalCluster]:
    security = Security(  # type: ignore[no-untyped-call]
        tls_ca_file=certificates["ca"],
        tls_scheduler_cert=certificates["scheduler"][0],
        tls_scheduler_key=certificates["scheduler"][1],
        tls_worker_cert=certificates["worker"][0],
        tls_worker_key=certificates["worker"][1],
        tls_client_cert=certificates["client"][0],
        tls_client_key=certificates["client"][1],
        require_encryption=True,
    )
    local = loopback_cluster(2, protocol="tls://", security=security, timeout=60)
    try:
        yield local
    finally:
        local.close(timeout=CLOSE_TIMEOUT_S)


def client_environment(ca: str, cert: str, key: str) -> dict[str, str]:
    """The Dask configuration of docs/architecture.md's recipe, as environment variables."""
    return {
        "DASK_DISTRIBUTED__COMM__REQUIRE_ENCRYPTION": "True",
        "DASK_DISTRIBUTED__COMM__TLS__CA_FILE": ca,
        "DASK_DISTRIBUTED__COMM__TLS__CLIENT__CERT": cert,
        "DASK_DISTRIBUTED__COMM__TLS__CLIENT__KEY": key,
    }


@pytest.fixture(scope="module")
def tls_server(
    tls_cluster: LocalCluster, certificates: dict[str, Any], log_dir: Path
) -> Iterator[Server]:
    address = tls_cluster.scheduler_address
    assert address.startswith("tls://"), address
    overrides = {"CRANE_WORKERS": "1", "CRANE_DASK_SCHEDULER": address,
                 **client_environment(certificates["ca"], *certificates["client"])}  # fmt: skip
    server = start_server(overrides, log_dir, "dask-tls")
    try:
        yield server
    finally:
        stop(server.process)


@pytest.mark.slow
def test_a_chart_job_runs_on_a_tls_cluster_with_the_local_pools_cells(
    tls_cluster: LocalCluster, tls_server: Server, server: Server
) -> None:
    scheduler: Any = tls_cluster.scheduler
    with tls_server.client() as remote, server.client() as local:
        on_dask = finished_job(remote, CHART, BODY)
        on_pool = finished_job(local, CHART, BODY)
    assert_same_cells(on_dask, on_pool)
    # the cells ran on the cluster (a service that cannot connect does not start at all)
    done = scheduler.task_prefixes["crane-cell"].state_counts
    assert sum(done.values()) >= len(job_cells(on_dask)), dict(done)


def _connects(address: str, environment: dict[str, str]) -> bool:
    """Whether a client configured so (Dask's configuration, as the service reads it) reaches
    the scheduler within CONNECT_TIMEOUT_S."""

    async def attempt() -> None:
        cells = await DaskCells.connect(address, timeout_s=CONNECT_TIMEOUT_S)
        await cells.close()

    with dask.config.set(_flat(dask.config.collect_env(environment))):
        try:
            asyncio.run(asyncio.wait_for(attempt(), 4 * CONNECT_TIMEOUT_S))
        except (OSError, TimeoutError):
            return False
    return True


def _flat(nested: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    """Dotted keys (dask.config.set replaces a whole top-level key given a nested dict)."""
    out: dict[str, Any] = {}
    for key, value in nested.items():
        if isinstance(value, dict):
            out |= _flat(value, f"{prefix}{key}.")
        else:
            out[f"{prefix}{key}"] = value
    return out


@pytest.mark.slow
def test_only_a_client_with_the_clusters_certificate_connects(
    tls_cluster: LocalCluster, certificates: dict[str, Any]
) -> None:
    address = tls_cluster.scheduler_address
    ca = certificates["ca"]
    assert _connects(address, client_environment(ca, *certificates["client"]))
    assert not _connects(address, client_environment(ca, *certificates["stranger"]))
    port = address.rsplit(":", 1)[1]
    assert not _connects(f"tcp://127.0.0.1:{port}", {})
