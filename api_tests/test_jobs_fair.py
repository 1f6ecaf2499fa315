"""Chart jobs that survive a restart, leave interactive traffic its workers, retry a cell whose
worker died, count a cell's running time only, and can be cancelled."""

from __future__ import annotations

import os
import signal
import time
from collections.abc import Iterator
from contextlib import suppress
from pathlib import Path
from typing import Any

import httpx
import pytest

from api_tests.conftest import PAPER_SLEWING, Server, _serve, poll_job, start_server, stop

pytestmark = pytest.mark.slow

FAST = {**PAPER_SLEWING, "envelope": False}


def chart(c_p: float, n: int = 5) -> dict[str, Any]:
    """A background chart (more than 4 cells); ``c_p`` keeps charts apart in the cache."""
    return {
        "radii_m": [6.0 + 0.5 * i for i in range(n)],
        "boom_lengths_m": [14.0],
        "ground": {"compressibility_mn_per_m3": c_p},
        "operation": {"type": "slewing", "angle_deg": 120.0, "speed_rad_per_s": 0.0675},
    }


def submit(client: httpx.Client, body: dict[str, Any]) -> str:
    response = client.post("/v1/load-chart", json=body)
    assert response.status_code == 202, response.text
    return str(response.headers["Location"])


def workers_of(server: Server) -> list[int]:
    """Pids of the server's compute workers (spawned children, not the resource tracker)."""
    pids = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            cmdline = (entry / "cmdline").read_bytes()
        except OSError:
            continue
        if int(stat[1]) == server.process.pid and b"spawn_main" in cmdline:
            pids.append(int(entry.name))
    return pids


@pytest.fixture(scope="module")
def busy(log_dir: Path) -> Iterator[Server]:
    """Two workers (one kept for interactive requests), a queue of two."""
    yield from _serve(
        {"CRANE_WORKERS": "2", "CRANE_MAX_QUEUE": "2", "CRANE_REQUEST_TIMEOUT_S": "30"},
        log_dir,
        "fair",
    )


def test_interactive_requests_are_answered_while_six_charts_run(busy: Server) -> None:
    with busy.client() as client:
        solo = []
        for radius in (8.0, 8.5):
            started = time.monotonic()
            response = client.post("/v1/max-load", json={**FAST, "radius_m": radius})
            assert response.status_code == 200, response.text
            solo.append(time.monotonic() - started)
        jobs = [submit(client, chart(40.0 + i)) for i in range(6)]
        loaded = []
        try:
            for radius in (7.0, 7.5, 9.5, 10.0, 10.5):
                started = time.monotonic()
                response = client.post("/v1/max-load", json={**FAST, "radius_m": radius})
                assert response.status_code == 200, response.text
                loaded.append(time.monotonic() - started)
            running = [client.get(j).json()["status"] for j in jobs]
            assert "running" in running  # the charts were really running meanwhile
        finally:
            for job in jobs:
                client.delete(job)
        print(f"max-load solo {solo} s; under 6 chart jobs {loaded} s")
        # its normal time: one search at most waits for one search ahead of it
        assert max(loaded) < 3 * max(solo) + 2.0, (solo, loaded)
        for job in jobs:  # cancelled by DELETE (410 Gone since), or done before it
            seen = client.get(job)
            assert (seen.status_code, seen.json()["status"]) in ((410, "cancelled"), (200, "done"))


def test_a_small_job_after_a_big_one_finishes_long_before_it(busy: Server) -> None:
    """Chart jobs take turns on the one chart worker: a 5-cell job submitted after a 24-cell
    one ends while the big one has done about 5 cells (first come, first served: all 24)."""
    big_body = {**chart(150.0, 12), "boom_lengths_m": [12.0, 14.0]}
    with busy.client() as client:
        big = submit(client, big_body)
        deadline = time.monotonic() + 30
        while client.get(big).json()["progress"]["done"] < 1:  # its cells fill the queue
            assert time.monotonic() < deadline
            time.sleep(0.05)
        small = submit(client, chart(160.0))
        try:
            assert poll_job(client, small, 60)["status"] == "done"
            progress = client.get(big).json()["progress"]
        finally:
            client.delete(big)
    print(f"small job done when the big one had {progress}")
    assert progress["done"] <= progress["total"] // 2, progress


def test_a_direct_chart_beside_a_job_does_not_refuse_itself(busy: Server) -> None:
    """Two workers, one running a job's cells, a queue of two: a direct chart of 4 cells is
    answered (it had all 4 in the pool at once: 1 running, 2 queued, the 4th refused, 503)."""
    with busy.client() as client:
        job = submit(client, chart(170.0, 10))
        try:
            direct = {**chart(180.0, 2), "boom_lengths_m": [12.0, 14.0]}
            with httpx.Client(base_url=busy.base_url, timeout=90.0) as patient:  # 4 searches
                response = patient.post("/v1/load-chart", json=direct)
            assert response.status_code == 200, response.text
            assert client.get(job).json()["status"] == "running"  # it was beside a job
        finally:
            client.delete(job)


def test_cancel_a_job(busy: Server) -> None:
    with busy.client() as client:
        job = submit(client, chart(70.0, 8))
        response = client.delete(job)
        assert response.status_code == 200, response.text
        assert response.json()["status"] == "cancelled"
        gone = client.get(job)  # deleted for HTTP (410), its last state kept
        assert gone.status_code == 410, gone.text
        view = gone.json()
        assert view["status"] == "cancelled" and view["error"]["error"] == "cancelled"
        assert client.delete(job).status_code == 409
        options = client.request("OPTIONS", job)  # each method at the path, not the first's
        assert (options.status_code, options.headers["Allow"]) == (405, "DELETE, GET, HEAD")
        assert client.get(job + "/result.csv").status_code == 409
        assert client.delete("/v1/jobs/" + "0" * 32).status_code == 404
        assert client.post("/v1/max-load", json=FAST).status_code == 200  # workers still serve


def test_a_cell_whose_worker_is_killed_is_retried(busy: Server) -> None:
    with busy.client() as client:
        job = submit(client, chart(90.0))
        deadline = time.monotonic() + 10
        while client.get(job).json()["status"] != "running" and time.monotonic() < deadline:
            time.sleep(0.05)
        time.sleep(0.3)  # the first cell is being computed
        for pid in workers_of(busy):
            os.kill(pid, signal.SIGKILL)
        view = poll_job(client, job, 60)
        assert view["status"] == "done", view
        for cell in view["result"]["cells"]:
            assert cell["max_load_kg"] is not None or not cell["error"].startswith("not comp")
    retries = [r for r in busy.log_records() if "retrying" in str(r.get("msg", ""))]
    assert retries, "no cell was retried (the kill did not hit a running cell)"


def test_a_chart_whose_workers_keep_dying_says_so_never_done_with_holes(busy: Server) -> None:
    """Every worker killed every 0.2 s for 6 s: cells die on each try. The job ends
    done_with_errors; every null cell says why, in the job, its error list and the CSV."""
    with busy.client() as client:
        job = submit(client, chart(95.0, 6))
        deadline = time.monotonic() + 6
        while time.monotonic() < deadline:
            for pid in workers_of(busy):
                with suppress(ProcessLookupError):
                    os.kill(pid, signal.SIGKILL)
            time.sleep(0.2)
        view = poll_job(client, job, 90)
        csv_text = client.get(job + "/result.csv").text
    cells = view["result"]["cells"]
    lost = [c for c in cells if c["max_load_kg"] is None and "not computed" in str(c["error"])]
    assert lost, f"no cell was lost: the kills missed ({view['status']})"
    assert view["status"] == "done_with_errors", view
    assert all(c["max_load_kg"] is not None or c["error"] for c in cells)  # no silent hole
    assert view["error"]["cells"] == lost
    assert csv_text.count("not computed") == len(lost)


def test_cell_time_limit_counts_running_time_not_the_wait(log_dir: Path) -> None:
    """One worker, a 2 s limit; six jobs of three steps (each well under the limit) make each
    step wait several seconds behind the others: every step still ends (before, the wait
    counted and the queued ones timed out)."""
    servers = _serve(
        {"CRANE_WORKERS": "1", "CRANE_MAX_QUEUE": "1", "CRANE_REQUEST_TIMEOUT_S": "2"},
        log_dir,
        "cell-limit",
    )
    server = next(servers)
    try:
        with server.client() as client:
            jobs = []
            for _ in range(6):
                response = client.post("/v1/_test/job", json={"x": 1.0, "steps": 3})
                assert response.status_code == 202, response.text
                jobs.append(response.headers["Location"])
            for job in jobs:
                view = poll_job(client, job, 45)
                assert view["status"] == "done", view
    finally:
        next(servers, None)


@pytest.mark.parametrize("how", ["crash", "sigterm"])
def test_jobs_and_advice_survive_a_restart(log_dir: Path, tmp_path: Path, how: str) -> None:
    """A real restart of the server process (a crash: SIGKILL of its process group; or
    SIGTERM): the advice from before reads the same, a finished job the same, a job that was
    running ends interrupted; none vanishes."""
    env = {"CRANE_WORKERS": "2", "CRANE_DATA_DIR": str(tmp_path)}
    first = start_server(env, log_dir, f"restart-{how}-1")
    try:
        with first.client() as client:
            answer = client.post("/v1/max-load", json=FAST).json()
            finished = submit(client, chart(120.0))
            done = poll_job(client, finished, 60)
            assert done["status"] == "done"
            running = submit(client, chart(130.0, 8))
            time.sleep(0.5)
    finally:
        if how == "crash":
            os.killpg(first.process.pid, signal.SIGKILL)  # no graceful shutdown
            first.process.wait(10)
        stop(first.process)
    second = start_server(env, log_dir, f"restart-{how}-2")
    try:
        with second.client() as client:
            assert client.get(finished).json() == done
            view = client.get(running).json()
            assert view["status"] == "interrupted" and view["error"]["error"] == "interrupted"
            kept = client.get(f"/v1/advice/{answer['advice_id']}").json()
            assert kept["answer"] == answer
            chart_id = done["result"]["advice_id"]
            assert client.get(f"/v1/advice/{chart_id}").json()["job_id"] == done["id"]
            csv = client.get(finished + "/result.csv")
            assert csv.status_code == 200 and csv.headers["X-Job-Status"] == "done"
    finally:
        stop(second.process)
    # SIGTERM: the first process wrote 'interrupted' itself; a crash: the next start-up did
    ready = [r for r in second.log_records() if r.get("msg") == "database ready"]
    assert ready and ready[0]["jobs_interrupted"] == (1 if how == "crash" else 0), ready
