"""Alembic migrations (applied at start-up by ``app.db.database.Database.migrate``)."""
