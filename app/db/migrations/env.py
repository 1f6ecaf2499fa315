"""Alembic environment: the service passes its connection (``config.attributes``); the CLI
(``alembic -c app/db/alembic.ini upgrade head``) builds one from the service's settings."""

from __future__ import annotations

from alembic import context
from sqlalchemy import Connection, create_engine

from app.db.tables import Base

config = context.config


def _migrate(connection: Connection) -> None:
    context.configure(connection=connection, target_metadata=Base.metadata, render_as_batch=True)
    with context.begin_transaction():
        context.run_migrations()


def run() -> None:
    connection = config.attributes.get("connection")
    if connection is not None:
        _migrate(connection)
        return
    from app.core.config import get_settings

    engine = create_engine(get_settings().database)
    with engine.connect() as conn:
        _migrate(conn)
    engine.dispose()


run()
