"""Advice records: insert, read, list (newest first, keyset paging), prune by age. Every answer
of max-load, load-chart and simulate is kept with its normalised inputs, the answer, the
versions it came from, the time (UTC) and the id of the API key that asked (a hash, never the
key). No update exists, and the table's trigger refuses UPDATE: a record is written once."""

from __future__ import annotations

import uuid
from collections.abc import Mapping
from dataclasses import dataclass, fields
from datetime import UTC, datetime
from typing import Any, TypeVar

from pydantic import BaseModel
from sqlalchemy import delete, select
from sqlalchemy.orm import Session

from app.db.database import Database
from app.db.tables import AdviceRow

M = TypeVar("M", bound=BaseModel)
MAX_PAGE = 500


@dataclass(frozen=True)
class AdviceFilter:
    since: datetime | None = None
    until: datetime | None = None
    crane_id: str | None = None
    kind: str | None = None
    before_seq: int | None = None  # the cursor: records older than this one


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
        advice_id = advice_id or uuid.uuid4().hex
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
        await self.db.call(lambda session: session.add(row))
        return advice_id

    async def kept(self, kind: str, out: M, *, api_key_id: str | None) -> M:
        """``out`` (a response with ``advice_id``, ``inputs``, ``versions``) with its id set,
        after its record was written."""
        advice_id = uuid.uuid4().hex
        out = out.model_copy(update={"advice_id": advice_id})
        answer = out.model_dump(mode="json")
        await self.keep(kind, answer, api_key_id=api_key_id, advice_id=advice_id)
        return out

    async def get(self, advice_id: str) -> AdviceRecord | None:
        def read(session: Session) -> AdviceRecord | None:
            query = select(AdviceRow).where(AdviceRow.advice_id == advice_id)
            row = session.scalars(query).first()
            return None if row is None else AdviceRecord.of(row)

        return await self.db.call(read)

    async def page(self, where: AdviceFilter, limit: int) -> tuple[list[AdviceRecord], int | None]:
        """Up to ``limit`` records, newest first, and the cursor of the next page (or None)."""
        limit = max(1, min(limit, MAX_PAGE))
        query = select(AdviceRow)
        if where.since is not None:
            query = query.where(AdviceRow.created_at >= where.since)
        if where.until is not None:
            query = query.where(AdviceRow.created_at < where.until)
        if where.crane_id is not None:
            query = query.where(AdviceRow.crane_id == where.crane_id)
        if where.kind is not None:
            query = query.where(AdviceRow.kind == where.kind)
        if where.before_seq is not None:
            query = query.where(AdviceRow.seq < where.before_seq)
        query = query.order_by(AdviceRow.seq.desc()).limit(limit + 1)
        found = await self.db.call(lambda s: [AdviceRecord.of(r) for r in s.scalars(query)])
        more = len(found) > limit
        found = found[:limit]
        return found, (found[-1].seq if more and found else None)

    def prune(self, older_than: datetime) -> int:
        """Blocking: delete records created before ``older_than`` (retention: the only
        deletion)."""

        def remove(session: Session) -> int:
            result: Any = session.execute(
                delete(AdviceRow).where(AdviceRow.created_at < older_than)
            )
            return int(result.rowcount or 0)

        return self.db.run(remove)
