"""Test-only routes under ``/v1/_test`` (mounted only with CRANE_ENABLE_TEST_ROUTES=1).

They let ``api_tests`` exercise the infrastructure (pool, overload, timeout, worker death,
cache, jobs, errors, API key) without the physics.
"""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Request
from fastapi.responses import JSONResponse
from pydantic import BaseModel, Field, Strict

from app.api.deps import CacheDep, JobsDep, PoolDep, SettingsDep
from app.api.schemas.base import StrictInput
from app.api.schemas.jobs import JobView, job_location
from app.core.errors import job_error_body
from app.core.jobs import Progress
from app.services import model_bridge
from app.services.compute import cached_compute

router = APIRouter(prefix="/_test", tags=["test-only"])

TestX = Annotated[float, Strict(), Field(ge=-10, le=10, allow_inf_nan=False)]


class ComputeIn(StrictInput):
    x: TestX = Field(description="Input; duration about 0.3 s per unit; x < 0 is a domain error.")
    use_cache: bool = False


class ComputeOut(BaseModel):
    x: float
    y: float
    cached: bool


class HangIn(StrictInput):
    timeout_s: Annotated[float, Strict(), Field(gt=0, le=30, allow_inf_nan=False)] = 1.0


class JobIn(StrictInput):
    x: TestX = 0.1
    steps: Annotated[int, Strict(), Field(ge=1, le=20)] = 3


@router.post("/compute", summary="CPU-bound example computation in the pool")
async def compute(
    body: ComputeIn,
    pool: PoolDep,
    cache: CacheDep,
    settings: SettingsDep,
    request: Request,
) -> ComputeOut:
    if body.use_cache:
        y, cached = await cached_compute(
            pool,
            cache,
            version=model_bridge.MODEL_VERSION,
            request={"x": body.x},
            fn=model_bridge.example_compute,
            args=(body.x,),
            timeout_s=settings.request_timeout_s,
        )
    else:
        y = await pool.submit(
            model_bridge.example_compute, body.x, timeout_s=settings.request_timeout_s
        )
        cached = False
    request.state.log_summary = {"y": y, "cached": cached}
    return ComputeOut(x=body.x, y=y, cached=cached)


@router.post("/crash", summary="Kill the worker that runs this job")
async def crash(pool: PoolDep, settings: SettingsDep) -> dict[str, str]:
    await pool.submit(model_bridge.crash_worker, timeout_s=settings.request_timeout_s)
    return {"status": "unreachable"}


@router.post("/hang", summary="A job that never ends (stopped at the time limit)")
async def hang(pool: PoolDep, settings: SettingsDep, body: HangIn | None = None) -> dict[str, str]:
    limit = min((body or HangIn()).timeout_s, settings.request_timeout_s)
    await pool.submit(
        model_bridge.sleep_forever,
        timeout_s=limit,
        timeout_setting="timeout_s (request field)",
    )
    return {"status": "unreachable"}


@router.get("/sympy", summary="Whether sympy is loaded in the web process / a worker")
async def sympy(pool: PoolDep, settings: SettingsDep) -> dict[str, bool]:
    worker = await pool.submit(model_bridge.sympy_loaded, timeout_s=settings.request_timeout_s)
    return {"web": model_bridge.sympy_loaded(), "worker": worker}


@router.get("/boom", summary="An unexpected exception (500 JSON body)")
async def boom() -> dict[str, str]:
    raise RuntimeError("deliberate test failure")


@router.post("/job", status_code=202, summary="A background job of `steps` computations")
async def start_job(
    body: JobIn, pool: PoolDep, jobs: JobsDep, settings: SettingsDep
) -> JSONResponse:
    job = jobs.create("test", total=body.steps)

    async def work(progress: Progress) -> dict[str, Any]:
        values = []
        for step in range(body.steps):
            values.append(
                await pool.submit(
                    model_bridge.example_compute,
                    body.x,
                    timeout_s=settings.request_timeout_s,
                    wait_for_capacity=True,
                )
            )
            progress(step + 1)
        return {"values": values}

    jobs.start(job, work, on_error=job_error_body)
    view = JobView.of(job).model_dump(mode="json")
    return JSONResponse(status_code=202, content=view, headers={"Location": job_location(job)})
