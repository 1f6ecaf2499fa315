"""The same advice records and jobs on a real PostgreSQL server (psycopg 3).

The server: ``CRANE_TEST_POSTGRES_URL``, or a throwaway cluster the session starts where
PostgreSQL is installed (api_tests/postgres_server.py); each test module gets a database of its
own on it (created and dropped).
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from api_tests.conftest import PAPER_SLEWING, poll_job, start_server, stop
from api_tests.postgres_server import scratch_database
from api_tests.test_jobs_fair import chart, submit

FAST = {**PAPER_SLEWING, "envelope": False}


@pytest.fixture(scope="module")
def database(postgres_url: str) -> Iterator[str]:
    with scratch_database(postgres_url, "crane_test") as url:
        yield url


def test_advice_and_jobs_on_postgresql(database: str, log_dir: Path) -> None:
    import psycopg

    env = {"CRANE_WORKERS": "2", "CRANE_DATABASE_URL": database}
    first = start_server(env, log_dir, "postgres-1")
    try:
        with first.client() as client:
            answer = client.post("/v1/max-load", json=FAST).json()
            kept = client.get(f"/v1/advice/{answer['advice_id']}").json()
            assert kept["answer"] == answer and kept["inputs"] == answer["inputs"]
            assert kept["versions"] == answer["versions"] and kept["api_key_id"] is None
            listed = client.get("/v1/advice", params={"crane_id": "ad16-class"}).json()
            assert [i["advice_id"] for i in listed["items"]] == [answer["advice_id"]]
            job = submit(client, chart(55.0))
            done = poll_job(client, job, 60)
            assert done["status"] == "done"
    finally:
        stop(first.process)
    with psycopg.connect(database) as db:
        row = db.execute("SELECT * FROM advice WHERE advice_id = %s", (answer["advice_id"],))
        before = row.fetchone()
        with pytest.raises(psycopg.Error, match="append-only"):
            db.execute("UPDATE advice SET kind = 'x' WHERE advice_id = %s", (answer["advice_id"],))
    second = start_server(env, log_dir, "postgres-2")  # migrations again: nothing to do
    try:
        with second.client() as client:
            assert client.get(job).json() == done
            again = client.get(f"/v1/advice/{answer['advice_id']}").json()
            assert again == kept
    finally:
        stop(second.process)
    with psycopg.connect(database) as db:
        row = db.execute("SELECT * FROM advice WHERE advice_id = %s", (answer["advice_id"],))
        assert row.fetchone() == before
