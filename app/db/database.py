"""One engine, its migrations, and one thread that runs every statement.

Every call goes through :meth:`Database.call` on a single thread: the event loop never blocks
on the database, statements run in the order they were issued (a job's progress never
overtakes its final state), and SQLite sees one writer.
"""

from __future__ import annotations

import asyncio
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any, TypeVar

from alembic import command
from alembic.config import Config
from sqlalchemy import Engine, create_engine, event
from sqlalchemy.orm import Session, sessionmaker

R = TypeVar("R")
MIGRATIONS = Path(__file__).resolve().parent / "migrations"


def _sqlite_pragmas(dbapi_connection: Any, _record: Any) -> None:
    cursor = dbapi_connection.cursor()
    cursor.execute("PRAGMA journal_mode=WAL")  # readers never wait for the writer
    cursor.execute("PRAGMA busy_timeout=5000")
    cursor.execute("PRAGMA synchronous=NORMAL")
    cursor.close()


def make_engine(url: str) -> Engine:
    if url.startswith("sqlite"):
        path = url.split("///", 1)[-1]
        if path and path != ":memory:":
            Path(path).parent.mkdir(parents=True, exist_ok=True)
        engine = create_engine(url, connect_args={"check_same_thread": False})
        event.listen(engine, "connect", _sqlite_pragmas)
        return engine
    return create_engine(url, pool_pre_ping=True, pool_size=2, max_overflow=2)


class Database:
    def __init__(self, url: str) -> None:
        self.engine = make_engine(url)
        self.sessions = sessionmaker(self.engine, expire_on_commit=False)
        self._thread = ThreadPoolExecutor(max_workers=1, thread_name_prefix="db")

    @property
    def dialect(self) -> str:
        return self.engine.dialect.name

    def migrate(self) -> None:
        """Apply every Alembic migration not yet applied (blocking; run at start-up)."""
        config = Config()
        config.set_main_option("script_location", str(MIGRATIONS))
        with self.engine.begin() as connection:
            config.attributes["connection"] = connection
            command.upgrade(config, "head")

    def run(self, fn: Callable[[Session], R]) -> R:
        """``fn(session)`` in one transaction, on the calling thread (committed on return)."""
        with self.sessions.begin() as session:
            return fn(session)

    async def call(self, fn: Callable[[Session], R]) -> R:
        """``fn(session)`` in one transaction on the database thread."""
        loop = asyncio.get_running_loop()
        return await loop.run_in_executor(self._thread, self.run, fn)

    def submit(self, fn: Callable[[Session], Any]) -> None:
        """Queue ``fn(session)`` on the database thread without waiting (ordered writes)."""
        self._thread.submit(self.run, fn)

    def close(self) -> None:
        """Finish the queued statements, then release the connections."""
        self._thread.shutdown(wait=True)
        self.engine.dispose()
