"""Advice records: insert, read, list (newest first, keyset paging), prune by age.

No update function exists, and the table's trigger refuses UPDATE: a record is written once.
"""

from __future__ import annotations

from dataclasses import dataclass
from datetime import datetime
from typing import Any

from sqlalchemy import delete, select
from sqlalchemy.orm import Session

from app.db.tables import AdviceRow


@dataclass(frozen=True)
class AdviceFilter:
    since: datetime | None = None
    until: datetime | None = None
    crane_id: str | None = None
    kind: str | None = None
    before_seq: int | None = None  # the cursor: records older than this one


def insert(session: Session, row: AdviceRow) -> None:
    session.add(row)


def get(session: Session, advice_id: str) -> AdviceRow | None:
    return session.scalars(select(AdviceRow).where(AdviceRow.advice_id == advice_id)).first()


def page(session: Session, where: AdviceFilter, limit: int) -> list[AdviceRow]:
    """Up to ``limit`` records matching ``where``, newest first."""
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
    return list(session.scalars(query.order_by(AdviceRow.seq.desc()).limit(limit)))


def prune(session: Session, older_than: datetime) -> int:
    """Delete records created before ``older_than`` (retention: the only deletion)."""
    result: Any = session.execute(delete(AdviceRow).where(AdviceRow.created_at < older_than))
    return int(result.rowcount or 0)
