"""Schemathesis ``run --checks all`` over the whole API of a live server on loopback (the
test-only ``/v1/_test`` routes excluded): all phases (examples, coverage, fuzzing, stateful:
links such as POST /v1/load-chart -> GET/DELETE /v1/jobs/{id} drive use_after_free and
ensure_resource_availability), a bounded number of cases per operation
(``api_tests/schemathesis.toml``), and zero failures. The few answers that are right for
schema-valid input but that a check would count (a rule joining fields, a documented busy or
timeout answer) are listed and narrowed in ``api_tests/schemathesis_hooks.py``.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from api_tests.conftest import ROOT, Server, _serve

RUN_LIMIT_S = 600.0  # the run takes a few minutes; a hang fails the test


@pytest.fixture(scope="module")
def fuzzed(log_dir: Path) -> Iterator[Server]:
    """Its own server; a 2 s compute limit keeps every answer, a direct chart's 4 cells too,
    within schemathesis' 10 s response time (longer computations answer 504, documented)."""
    yield from _serve(
        {"CRANE_WORKERS": "2", "CRANE_MAX_QUEUE": "4", "CRANE_REQUEST_TIMEOUT_S": "2",
         "CRANE_CHART_TIMEOUT_S": "60", "CRANE_MAX_BODY_BYTES": "65536"},
        log_dir,
        "fuzz",
    )  # fmt: skip


@pytest.mark.slow
def test_schemathesis_all_checks_find_nothing(fuzzed: Server, tmp_path: Path) -> None:
    command = [
        sys.executable, "-m", "schemathesis.cli",
        "--config-file", str(ROOT / "api_tests" / "schemathesis.toml"),
        "run", f"{fuzzed.base_url}/openapi.json",
        "--checks", "all",
        "--exclude-path-regex", "^/v1/_test",
        "--no-color",
    ]  # fmt: skip
    env = {**os.environ, "SCHEMATHESIS_HOOKS": "api_tests.schemathesis_hooks",
           "PYTHONPATH": str(ROOT)}  # fmt: skip
    started = time.monotonic()
    run = subprocess.run(command, cwd=tmp_path, env=env, capture_output=True, text=True,
                         timeout=RUN_LIMIT_S, check=False)  # fmt: skip
    elapsed = time.monotonic() - started
    output = run.stdout + run.stderr
    cases = re.search(r"(\d+) generated", output)
    print(f"schemathesis: {cases.group(1) if cases else '?'} cases in {elapsed:.0f} s")
    assert run.returncode == 0, output[-20000:]
    assert cases and int(cases.group(1)) > 1000, output[-3000:]
    scenarios = re.search(r"Scenarios:\s+(\d+)", output)  # the stateful phase really ran
    assert scenarios and int(scenarios.group(1)) > 0, output[-3000:]
