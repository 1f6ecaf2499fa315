"""``POST /v1/max-load``: the maximum permitted load without support lift-off."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Body, Request

from app.api.deps import CacheDep, PoolDep, SettingsDep
from app.api.schemas.examples import MAX_LOAD_EXAMPLES
from app.api.schemas.inputs import MaxLoadIn
from app.api.schemas.results import MaxLoadOut
from app.services import model_bridge, normalise
from app.services.compute import cached_compute

router = APIRouter(tags=["maximum load"])


@router.post(
    "/max-load",
    summary="Maximum load that keeps every support on the ground during the operation",
    description=(
        "Simulates the operation with the dynamic model and searches the load (bracketing, "
        "safe side): the answer is the largest load simulated and shown to keep every support "
        "force at or above its reserve for the whole operation and run-out. Inputs outside "
        "the model's validated range are refused with 422 naming the field. Identical "
        "requests are answered from the cache (`cached: true`)."
    ),
)
async def max_load(
    body: Annotated[MaxLoadIn, Body(openapi_examples=MAX_LOAD_EXAMPLES)],
    pool: PoolDep,
    cache: CacheDep,
    settings: SettingsDep,
    request: Request,
) -> MaxLoadOut:
    norm = normalise.max_load(body)
    answer, cached = await cached_compute(
        pool,
        cache,
        version=model_bridge.CACHE_VERSION,
        request={"kind": "max-load", **norm},
        fn=model_bridge.compute_max_load,
        args=(norm,),
        timeout_s=settings.request_timeout_s,
    )
    request.state.log_summary = {
        "max_load_kg": answer["max_load_kg"],
        "limit": answer["limit"],
        "governing_support": answer["governing_support"],
        "cached": cached,
    }
    return MaxLoadOut.model_validate({**answer, "cached": cached})
