"""Advice records: every answer of max-load, load-chart and simulate is kept, append-only, with
its normalised inputs, the answer, the versions it came from, the time (UTC) and the id of the
API key that asked (a hash, never the key)."""

from __future__ import annotations

import uuid
from collections.abc import Mapping
from dataclasses import dataclass, fields
from datetime import UTC, datetime, timedelta
from typing import Any, TypeVar

from pydantic import BaseModel
from sqlalchemy.orm import Session

from app.db import advice as rows
from app.db.advice import AdviceFilter
from app.db.database import Database
from app.db.tables import AdviceRow
from app.services.charts import chart_csv

M = TypeVar("M", bound=BaseModel)
MAX_PAGE = 500

__all__ = ["MAX_PAGE", "AdviceFilter", "AdviceLog", "AdviceRecord", "as_utc", "record_csv"]


@dataclass(frozen=True)
class AdviceRecord:
    advice_id: str
    kind: str
    created_at: datetime
    crane_id: str
    api_key_id: str | None
    job_id: str | None
    versions: dict[str, Any]
    inputs: dict[str, Any]
    answer: dict[str, Any]
    seq: int

    @classmethod
    def of(cls, row: AdviceRow) -> AdviceRecord:
        return cls(**{f.name: getattr(row, f.name) for f in fields(cls)})


def new_advice_id() -> str:
    return uuid.uuid4().hex


class AdviceLog:
    def __init__(self, db: Database) -> None:
        self.db = db

    async def keep(
        self,
        kind: str,
        answer: Mapping[str, Any],
        *,
        api_key_id: str | None,
        advice_id: str | None = None,
        job_id: str | None = None,
    ) -> str:
        """Write the record (``answer`` carries ``inputs`` and ``versions``); its id."""
        advice_id = advice_id or new_advice_id()
        versions = dict(answer["versions"])
        row = AdviceRow(
            advice_id=advice_id,
            kind=kind,
            created_at=datetime.now(UTC),
            crane_id=versions["crane_id"],
            parameter_set_version=versions["parameter_set_version"],
            model_inputs_sha256=versions["model_inputs_sha256"],
            code_version=versions["code_version"],
            api_key_id=api_key_id,
            job_id=job_id,
            versions=versions,
            inputs=dict(answer["inputs"]),
            answer={**answer, "advice_id": advice_id},
        )
        await self.db.call(lambda session: rows.insert(session, row))
        return advice_id

    async def kept(self, kind: str, out: M, *, api_key_id: str | None) -> M:
        """``out`` (a response with ``advice_id``, ``inputs``, ``versions``) with its id set,
        after its record was written."""
        advice_id = new_advice_id()
        out = out.model_copy(update={"advice_id": advice_id})
        await self.keep(kind, out.model_dump(mode="json"), api_key_id=api_key_id,
                        advice_id=advice_id)  # fmt: skip
        return out

    async def get(self, advice_id: str) -> AdviceRecord | None:
        def read(session: Session) -> AdviceRecord | None:
            row = rows.get(session, advice_id)
            return None if row is None else AdviceRecord.of(row)

        return await self.db.call(read)

    async def page(self, where: AdviceFilter, limit: int) -> tuple[list[AdviceRecord], int | None]:
        """Up to ``limit`` records, newest first, and the cursor of the next page (or None)."""
        limit = max(1, min(limit, MAX_PAGE))

        def read(session: Session) -> list[AdviceRecord]:
            return [AdviceRecord.of(r) for r in rows.page(session, where, limit + 1)]

        found = await self.db.call(read)
        more = len(found) > limit
        found = found[:limit]
        return found, (found[-1].seq if more and found else None)

    def prune(self, retention_days: float | None) -> int:
        """Blocking: delete records older than the retention (None: keep forever)."""
        if retention_days is None:
            return 0
        cutoff = datetime.now(UTC) - timedelta(days=retention_days)
        return self.db.run(lambda session: rows.prune(session, cutoff))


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
