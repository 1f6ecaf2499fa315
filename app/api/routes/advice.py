"""``GET /v1/advice/{advice_id}`` and ``GET /v1/advice``: the kept answers (read-only: records
are append-only, no route changes or deletes one)."""

from __future__ import annotations

from datetime import datetime
from typing import Annotated, Literal

from fastapi import APIRouter, HTTPException, Query
from fastapi.responses import Response
from pydantic import BeforeValidator

from app.api.deps import AdviceDep
from app.api.schemas.advice import AdviceOut, AdvicePage, AdviceSummary
from app.api.schemas.errors import ErrorBody
from app.services.advice import MAX_PAGE, AdviceFilter, as_utc, record_csv

router = APIRouter(tags=["advice records"])


def _iso_only(value: object) -> object:
    """pydantic would read '0.5' as a Unix time; the OpenAPI says an ISO 8601 date-time."""
    if isinstance(value, str) and not any(c in value for c in "-:T"):
        raise ValueError("an ISO 8601 date-time, e.g. 2026-12-13T22:00:00Z")
    return value


IsoTime = Annotated[datetime, BeforeValidator(_iso_only)]


@router.get(
    "/advice/{advice_id}",
    summary="One kept answer with its inputs, versions, time and API key id",
    description="`?format=csv`: the CSV of a load chart, or of a simulation answered as CSV.",
    response_model=AdviceOut,
    responses={
        200: {"content": {"text/csv": {"schema": {"type": "string"}}}},
        404: {"model": ErrorBody, "description": "No such record (or pruned by retention)."},
        406: {"model": ErrorBody, "description": "This record has no CSV form."},
    },
)
async def get_advice(
    advice_id: str,
    advice: AdviceDep,
    format: Annotated[Literal["json", "csv"], Query(description="json (default) or csv.")] = "json",
) -> AdviceOut | Response:
    record = await advice.get(advice_id)
    if record is None:
        raise HTTPException(status_code=404, detail=f"no advice record with id {advice_id!r}")
    if format == "json":
        return AdviceOut.of(record)
    text = record_csv(record)
    if text is None:
        raise HTTPException(
            status_code=406,
            detail=f"a {record.kind} record has no CSV form (load-chart and simulate answered "
            "as CSV have one): ask for format=json",
        )
    return Response(content=text, media_type="text/csv; charset=utf-8")


@router.get(
    "/advice",
    summary="Kept answers, newest first, paged, filtered by time and crane",
    response_model=AdvicePage,
)
async def list_advice(
    advice: AdviceDep,
    limit: Annotated[int, Query(ge=1, le=MAX_PAGE, description="Records per page.")] = 50,
    cursor: Annotated[
        str | None, Query(pattern=r"^[0-9]{1,18}$", description="`next_cursor` of a page.")
    ] = None,
    since: Annotated[
        IsoTime | None, Query(description="Given at or after (ISO 8601; no zone: UTC).")
    ] = None,
    until: Annotated[IsoTime | None, Query(description="Given before (ISO 8601).")] = None,
    crane_id: Annotated[str | None, Query(max_length=64, description="Only this crane.")] = None,
    kind: Annotated[
        Literal["max-load", "load-chart", "simulate", "simulate-plot"] | None,
        Query(description="Only this kind of answer."),
    ] = None,
) -> AdvicePage:
    where = AdviceFilter(
        since=as_utc(since),
        until=as_utc(until),
        crane_id=crane_id,
        kind=kind,
        before_seq=None if cursor is None else int(cursor),
    )
    records, after = await advice.page(where, limit)
    return AdvicePage(
        items=[AdviceSummary.of(r) for r in records],
        next_cursor=None if after is None else str(after),
    )
