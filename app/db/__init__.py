"""The database of advice records and jobs (SQLAlchemy 2, Alembic migrations).

Between the services and the core: the services use it (``app.services.advice``,
``app.services.storage``); the API layer never imports it.
"""
