"""Retention (``CRANE_RETENTION_DAYS``): advice records and finished jobs older than it are
deleted, never a job that has not finished however old, nothing younger; on SQLite and on a real
PostgreSQL server (api_tests/postgres_server.py). Also end to end: a server
started with the setting prunes at start-up."""

from __future__ import annotations

import uuid
from collections.abc import Iterator
from datetime import UTC, datetime, timedelta
from pathlib import Path

import pytest
from sqlalchemy import select
from sqlalchemy.orm import Session

from api_tests.conftest import start_server, stop
from api_tests.postgres_server import scratch_database
from app.core.config import Settings
from app.db.database import Database
from app.db.jobs import JobRecords
from app.db.tables import AdviceRow, JobRow
from app.services.advice import AdviceLog
from app.services.storage import prune

NOW = datetime.now(UTC)
VERSIONS = {"crane_id": "ad16-class", "parameter_set_version": "p", "model_inputs_sha256": "h",
            "code_version": "c"}  # fmt: skip


def advice(age_days: float) -> AdviceRow:
    return AdviceRow(advice_id=uuid.uuid4().hex, kind="max-load",
                     created_at=NOW - timedelta(days=age_days), **VERSIONS, versions=VERSIONS,
                     inputs={}, answer={"age_days": age_days})  # fmt: skip


def job(status: str, created_days: float, finished_days: float | None) -> JobRow:
    finished = None if finished_days is None else NOW - timedelta(days=finished_days)
    return JobRow(id=uuid.uuid4().hex, kind="load-chart", status=status, total=5, done=1,
                  created_at=NOW - timedelta(days=created_days), finished_at=finished)  # fmt: skip


@pytest.fixture(params=["sqlite", "postgresql"])
def database_url(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[str]:
    if request.param == "sqlite":
        yield f"sqlite:///{tmp_path / 'crane.sqlite3'}"
        return
    server_url = request.getfixturevalue("postgres_url")  # skips without a server
    with scratch_database(server_url, "crane_retention") as url:
        yield url


def filled(url: str) -> tuple[Database, dict[str, str]]:
    """A migrated database with records and jobs of known ages; their ids by name."""
    db = Database(Settings(database_url=url).database)
    db.migrate()
    records = {"advice_old": advice(40), "advice_new": advice(20)}
    jobs = {
        "done_old": job("done", 45, 40), "failed_old": job("failed", 41, 40.5),
        "done_new": job("done", 45, 20),  # created long ago, finished within the retention
        "running_old": job("running", 400, None), "queued_old": job("queued", 400, None),
    }  # fmt: skip
    db.run(lambda session: session.add_all([*records.values(), *jobs.values()]))
    ids = {name: r.advice_id for name, r in records.items()}
    return db, ids | {name: j.id for name, j in jobs.items()}


def left(db: Database) -> set[str]:
    def read(session: Session) -> set[str]:
        found = set(session.scalars(select(AdviceRow.advice_id)))
        return found | set(session.scalars(select(JobRow.id)))

    return db.run(read)


def test_retention_prunes_old_advice_and_finished_jobs_only(database_url: str) -> None:
    db, ids = filled(database_url)
    try:
        prune(Settings(retention_days=None), AdviceLog(db), JobRecords(db))  # keep forever
        assert left(db) == set(ids.values())
        prune(Settings(retention_days=30), AdviceLog(db), JobRecords(db))
        kept = {name for name, i in ids.items() if i in left(db)}
        assert kept == {"advice_new", "done_new", "running_old", "queued_old"}
        prune(Settings(retention_days=1e-6), AdviceLog(db), JobRecords(db))  # 0.09 s
        kept = {name for name, i in ids.items() if i in left(db)}
        assert kept == {"running_old", "queued_old"}  # unfinished: never pruned
    finally:
        db.close()


def test_a_server_with_retention_prunes_at_start_up(log_dir: Path, tmp_path: Path) -> None:
    db, ids = filled(f"sqlite:///{tmp_path / 'crane.sqlite3'}")
    db.close()
    server = start_server({"CRANE_DATA_DIR": str(tmp_path), "CRANE_WORKERS": "1",
                           "CRANE_RETENTION_DAYS": "30"}, log_dir, "retention")  # fmt: skip
    try:
        with server.client() as client:
            assert client.get(f"/v1/advice/{ids['advice_old']}").status_code == 404
            assert client.get(f"/v1/advice/{ids['advice_new']}").status_code == 200
            assert client.get(f"/v1/jobs/{ids['done_old']}").status_code == 404
            assert client.get(f"/v1/jobs/{ids['done_new']}").json()["status"] == "done"
            # left running by a 'previous process': interrupted now, so kept (counted from now)
            view = client.get(f"/v1/jobs/{ids['running_old']}").json()
            assert view["status"] == "interrupted", view
    finally:
        stop(server.process)
    logged = [r for r in server.log_records() if r.get("msg") == "retention"]
    assert logged and logged[0]["advice_deleted"] == 1 and logged[0]["jobs_deleted"] == 2
