"""A real PostgreSQL server for the tests that need one, with nothing to set up by hand.

``CRANE_TEST_POSTGRES_URL`` names a server to use (an admin connection URL). Without it, if
PostgreSQL is installed (``initdb`` on the PATH or Debian's ``/usr/lib/postgresql/*/bin``), the
test session starts a throwaway cluster in a temporary directory, listening on 127.0.0.1 only
(as the ``postgres`` user when the tests run as root: the server refuses root), and stops and
removes it at the end. Neither: the tests skip, saying why. Each test gets a database of its own
on the server (``scratch_database``), dropped afterwards.
"""

from __future__ import annotations

import glob
import os
import shutil
import socket
import subprocess
import tempfile
import uuid
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

URL_SETTING = "CRANE_TEST_POSTGRES_URL"
NOT_AVAILABLE = (
    f"no PostgreSQL server: {URL_SETTING} is not set and PostgreSQL is not installed "
    "(Debian: apt-get install postgresql; .ci/run installs it)"
)


def _bin_dir() -> Path | None:
    found = shutil.which("initdb")
    if found:
        return Path(found).parent
    debian = sorted(glob.glob("/usr/lib/postgresql/*/bin/initdb"))
    return Path(debian[-1]).parent if debian else None


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@contextmanager
def postgres_server() -> Iterator[str | None]:
    """The admin URL of a PostgreSQL server for this test session, or None if there is none."""
    given = os.environ.get(URL_SETTING)
    if given:
        yield given
        return
    bin_dir = _bin_dir()
    if bin_dir is None:
        yield None
        return
    as_root = os.geteuid() == 0
    prefix = ["runuser", "-u", "postgres", "--"] if as_root else []
    work = Path(tempfile.mkdtemp(prefix="crane-test-pg."))
    if as_root:
        shutil.chown(work, user="postgres")
    data, port = work / "data", _free_port()

    def run(*args: str) -> None:
        subprocess.run([*prefix, *args], check=True, capture_output=True, timeout=120)

    try:
        run(str(bin_dir / "initdb"), "-D", str(data), "-A", "trust", "-U", "crane")
        server_options = f"-c listen_addresses=127.0.0.1 -p {port} -k {work}"
        run(str(bin_dir / "pg_ctl"), "-D", str(data), "-l", str(work / "server.log"), "-w",
            "-o", server_options, "start")  # fmt: skip
    except (subprocess.CalledProcessError, subprocess.TimeoutExpired, OSError) as exc:
        shutil.rmtree(work, ignore_errors=True)
        raise RuntimeError(f"the throwaway PostgreSQL server did not start: {exc}") from exc
    try:
        yield f"postgresql://crane@127.0.0.1:{port}/postgres"
    finally:
        subprocess.run([*prefix, str(bin_dir / "pg_ctl"), "-D", str(data), "-m", "fast", "stop"],
                       capture_output=True, timeout=120, check=False)  # fmt: skip
        shutil.rmtree(work, ignore_errors=True)


@contextmanager
def scratch_database(server_url: str, prefix: str) -> Iterator[str]:
    """A new, empty database on the server (its URL), dropped afterwards."""
    import psycopg

    name = f"{prefix}_{uuid.uuid4().hex[:12]}"
    with psycopg.connect(server_url, autocommit=True) as admin:
        admin.execute(f'CREATE DATABASE "{name}"')
    try:
        yield server_url.rpartition("/")[0] + f"/{name}"
    finally:
        with psycopg.connect(server_url, autocommit=True) as admin:
            admin.execute(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)')
