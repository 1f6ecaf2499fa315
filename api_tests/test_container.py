"""Build the container image and answer one max-load query from it (loopback, host network).

Needs a Docker engine: `bash ../shared/tools/container-base.sh` provides one on machines that
cannot pull images (.ci/run calls it). Skips only when no engine can be had, saying why; under CI
(CI=true) a missing engine is a failure.
"""

from __future__ import annotations

import os
import shutil
import socket
import subprocess
import time
import uuid
from pathlib import Path

import httpx
import pytest

from model.native.loader import cpu_has_x86_64_v3

ROOT = Path(__file__).resolve().parents[1]
pytestmark = [pytest.mark.slow, pytest.mark.container]


def _engine_problem() -> str | None:
    if shutil.which("docker") is None:
        return "no docker client on this machine"
    probe = subprocess.run(["docker", "info"], capture_output=True, text=True, timeout=60)
    if probe.returncode != 0:
        return "no Docker engine answers (run bash ../shared/tools/container-base.sh)"
    return None


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@pytest.fixture(scope="module")
def image() -> str:
    problem = _engine_problem()
    if problem:
        if os.environ.get("CI"):
            pytest.fail(f"container test must run in CI: {problem}")
        pytest.skip(problem)
    tag = "crane-loadchart:test"
    build = subprocess.run(
        ["docker", "build", "--network", "host", "-t", tag, str(ROOT)],
        capture_output=True,
        text=True,
        timeout=1500,
    )
    assert build.returncode == 0, build.stdout[-3000:] + build.stderr[-3000:]
    return tag


def test_runtime_image_has_no_sympy_or_compiler(image: str) -> None:
    out = subprocess.run(
        [
            "docker",
            "run",
            "--rm",
            "--network",
            "host",
            image,
            "python",
            "-c",
            "import importlib.util as u, os, shutil; "
            "print(u.find_spec('sympy') is None, shutil.which('gcc') is None, os.getuid() != 0); "
            "from model.native import _crane, _crane_v3; "
            "print(_crane.lib.crane_lane_count(), _crane_v3.lib.crane_lane_count())",
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    # both builds are in the image: the portable one (two lanes) and the x86-64-v3 one (four)
    assert out.stdout.split() == ["True", "True", "True", "2", "4"], out.stderr


def test_container_answers_a_max_load_query(image: str) -> None:
    port = _free_port()
    name = f"crane-test-{uuid.uuid4().hex[:8]}"
    subprocess.run(
        [
            "docker",
            "run",
            "-d",
            "--rm",
            "--name",
            name,
            "--network",
            "host",
            "-e",
            "CRANE_HOST=127.0.0.1",
            "-e",
            f"CRANE_PORT={port}",
            "-e",
            "CRANE_WORKERS=1",
            image,
        ],
        check=True,
        capture_output=True,
        timeout=120,
    )
    try:
        base = f"http://127.0.0.1:{port}"
        deadline = time.monotonic() + 90
        while time.monotonic() < deadline:
            try:
                if httpx.get(f"{base}/readyz", timeout=5).status_code == 200:
                    break
            except httpx.HTTPError:
                pass
            time.sleep(0.5)
        else:
            logs = subprocess.run(["docker", "logs", name], capture_output=True, text=True)
            pytest.fail(f"container not ready in 90 s: {logs.stdout[-2000:]}{logs.stderr[-2000:]}")
        body = {
            "radius_m": 9.0,
            "boom_length_m": 14.0,
            # on 1 m2 mats: bare pads on c_p 50 cannot bear the crane (ground bearing: 0 kg)
            "ground": {"compressibility_mn_per_m3": 50.0, "mat_area_m2": 1.0},
            "operation": {"type": "slewing", "angle_deg": 120.0, "speed_rad_per_s": 0.0675},
        }
        model = httpx.get(f"{base}/readyz", timeout=5).json()["model"]
        # the loader picks the x86-64-v3 build where this processor has it
        expected = ("_crane_v3", 4) if cpu_has_x86_64_v3() else ("_crane", 2)
        assert (model["native_build"], model["lanes"]) == expected
        r = httpx.post(f"{base}/v1/max-load", json=body, timeout=60)
        assert r.status_code == 200, r.text
        answer = r.json()
        assert answer["bracket_kg"][0] == answer["max_load_kg"]
        assert answer["bracket_kg"][1] > answer["max_load_kg"] > 0
        assert answer["versions"]["crane_id"] == "ad16-class"
        inspect = subprocess.run(
            ["docker", "inspect", "--format", "{{json .Config.Healthcheck}}", image],
            capture_output=True,
            text=True,
            timeout=30,
        )
        assert "healthz" in inspect.stdout
    finally:
        subprocess.run(["docker", "rm", "-f", name], capture_output=True, timeout=60)
