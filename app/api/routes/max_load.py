"""``POST /v1/max-load``: the maximum permitted load without support lift-off."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Body, Request

from app.api.deps import AdviceDep, CacheDep, KeyIdDep, PoolDep, SettingsDep
from app.api.schemas.answers import MaxLoadOut
from app.api.schemas.examples import MAX_LOAD_EXAMPLES
from app.api.schemas.requests import MaxLoadIn
from app.services import tasks

router = APIRouter(tags=["maximum load"])


@router.post(
    "/max-load",
    summary="Maximum load that keeps every support on the ground during the operation",
    description=(
        "Simulates the operation with the dynamic model and searches the load (bracketing, "
        "safe side): the answer is the largest load simulated and shown to keep every support "
        "force at or above its reserve for the whole operation and run-out. A compressibility "
        "given as a range, and the parameter envelope (`envelope`, on by default), make the "
        "answer the minimum over every case (`cases`, `governing_case`). Inputs outside "
        "the model's validated range are refused with 422 naming the field. Identical "
        "requests are answered from the cache (`cached: true`). Every answer is kept: "
        "`advice_id` names its record (`GET /v1/advice/{advice_id}`)."
    ),
)
async def max_load(
    body: Annotated[MaxLoadIn, Body(openapi_examples=MAX_LOAD_EXAMPLES)],
    pool: PoolDep,
    cache: CacheDep,
    settings: SettingsDep,
    advice: AdviceDep,
    key_id: KeyIdDep,
    request: Request,
) -> MaxLoadOut:
    query, inputs = body.to_query(), body.echo()
    answer, cached = await cache.computed(
        pool,
        tasks.MAX_LOAD,
        query,
        key={"kind": "max-load", **inputs},
        timeout_s=settings.request_timeout_s,
    )
    out = await advice.kept("max-load", MaxLoadOut.of(answer, inputs, cached), api_key_id=key_id)
    request.state.log_summary = {
        "max_load_kg": out.max_load_kg,
        "limit": out.limit,
        "governing_support": out.governing_support,
        "cached": cached,
        "advice_id": out.advice_id,
    }
    return out
