"""The database of advice records and jobs (SQLAlchemy 2, Alembic migrations), used by the
services only (the API layer never imports it)."""
