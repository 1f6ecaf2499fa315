"""The service started on loopback for a benchmark: a free port, its own data directory."""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def serve(port: int, data: Path, **settings: str) -> subprocess.Popen[bytes]:
    """`python -m app` on 127.0.0.1:port with CRANE_* settings (others cleared), once ready."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("CRANE_")}
    env.update(CRANE_PORT=str(port), CRANE_DATA_DIR=str(data), **settings)
    proc = subprocess.Popen(
        [sys.executable, "-m", "app"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
    )
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        try:
            if httpx.get(f"http://127.0.0.1:{port}/readyz", timeout=2).status_code == 200:
                return proc
        except httpx.HTTPError:
            time.sleep(0.3)
    proc.terminate()
    raise SystemExit("the service did not start in 60 s")
