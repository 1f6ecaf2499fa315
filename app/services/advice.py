"""Advice records as the API reads them (the records themselves: ``app.db.advice``)."""

from __future__ import annotations

from datetime import UTC, datetime

from app.db.advice import MAX_PAGE, AdviceFilter, AdviceLog, AdviceRecord
from app.services.charts import chart_csv

__all__ = ["MAX_PAGE", "AdviceFilter", "AdviceLog", "AdviceRecord", "as_utc", "record_csv"]


def as_utc(value: datetime | None) -> datetime | None:
    """A query time as an aware UTC datetime (no zone given: UTC)."""
    if value is None:
        return None
    return value.replace(tzinfo=UTC) if value.tzinfo is None else value.astimezone(UTC)


def record_csv(record: AdviceRecord) -> str | None:
    """The record's CSV form: a load chart's cells, or a simulation's CSV; None: none."""
    if record.kind == "load-chart":
        return chart_csv(record.answer["cells"])
    text = record.answer.get("csv")
    return text if isinstance(text, str) else None
