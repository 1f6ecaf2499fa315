"""``POST /v1/max-load``: the maximum permitted load without support lift-off, and
``POST /v1/capacity-around``: the same at every slew position, static hold and motion."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Body, Request

from app.api.deps import AdviceDep, CacheDep, KeyIdDep, PoolDep, SettingsDep
from app.api.schemas.answers import MaxLoadOut
from app.api.schemas.capacity import CapacityAroundIn, CapacityAroundOut
from app.api.schemas.examples import MAX_LOAD_EXAMPLES
from app.api.schemas.requests import MaxLoadIn
from app.services import tasks

router = APIRouter(tags=["maximum load"])
BUDGET_FRACTION = 0.8  # of the request time limit: the worker stops itself before the pool does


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


@router.post(
    "/capacity-around",
    summary="Permitted load around the crane (0-360 deg): static hold and the planned motion",
    description=(
        "The max-load request, answered at every slew position: the static lift-off load every "
        "10 deg plus its refined troughs (cheap; a limit, not a permitted load), and the planned "
        "motion simulated by a max-load search per start angle, every `motion_step_deg` plus the "
        "angle asked, the static minimum and, for a slew, the start whose slew ends there. "
        "`motion_band` gives the permitted load at every 10 deg angle, each simulated: a sample, "
        "or a reading between samples simulated at every case of the uncertainty box. The motion "
        "step is coarsened to fit the time limit (`warnings`); a request that cannot fit is "
        "refused with 422."
    ),
)
async def capacity_around(
    body: Annotated[CapacityAroundIn, Body(openapi_examples=MAX_LOAD_EXAMPLES)],
    pool: PoolDep,
    cache: CacheDep,
    settings: SettingsDep,
    request: Request,
) -> CapacityAroundOut:
    query, inputs = body.to_query(), body.echo()
    budget_s = BUDGET_FRACTION * settings.request_timeout_s
    answer, cached = await cache.computed(
        pool,
        tasks.CAPACITY_AROUND,
        query,
        float(body.motion_step_deg),
        budget_s,
        key={"kind": "capacity-around", **inputs},
        timeout_s=settings.request_timeout_s,
    )
    out = CapacityAroundOut.of(answer, inputs, cached)
    request.state.log_summary = {
        "static_minimum_kg": out.static_minimum.max_load_kg,
        "motion_samples": len(out.motion),
        "cached": cached,
    }
    return out
