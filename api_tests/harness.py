"""The service as the tests run it: ``create_app()`` plus test-only routes under ``/v1/_test``.

They let ``api_tests`` exercise the infrastructure (pool, overload, timeout, worker death,
cache, jobs, errors, API key) without the physics. Nothing here is part of the installed
package or the image; the workers import this module (``PRELOAD``) to run the test tasks.
Served by ``uvicorn api_tests.harness:build_app --factory`` (see ``conftest.launch``).
"""

from __future__ import annotations

import os
import sys
import time
from typing import Annotated, Any

from fastapi import APIRouter, FastAPI, Request
from fastapi.responses import JSONResponse
from pydantic import BaseModel, Field

from app.api.deps import CacheDep, JobsDep, PoolDep, SettingsDep
from app.api.schemas.fields import Bounded, StrictInput
from app.api.schemas.jobs import JobView, job_location
from app.core.config import get_settings
from app.core.errors import error_body
from app.core.jobs import Progress
from app.core.logging import setup_logging
from app.core.pool_worker import Task
from app.main import create_app
from model.errors import InputRangeError

router = APIRouter(prefix="/_test", tags=["test-only"])
TestX = Annotated[float, Bounded(-10.0, 10.0)]
# CPU seconds per unit of x: measured on the process's own clock, so the stand-in takes as
# long on a slow machine as on a fast one (an iteration count made it 7 x longer on a slow one
# and turned the pool tests' margins against the 2 s request limit into timeouts)
_CPU_S_PER_UNIT = 0.3
HERE = __name__


class ComputeIn(StrictInput):
    x: TestX = Field(description="Input; duration about 0.3 s per unit; x < 0 is a domain error.")
    use_cache: bool = False


class ComputeOut(BaseModel):
    x: float
    y: float
    cached: bool


class HangIn(StrictInput):
    timeout_s: Annotated[float, Bounded(0.0, 30.0, above=True)] = 1.0


class JobIn(StrictInput):
    x: TestX = 0.1
    steps: Annotated[int, Bounded(1, 20, integer=True)] = 3


# -- worker functions ------------------------------------------------------------------------


def example_compute(x: float) -> float:
    """CPU-bound stand-in for a simulation: 0.3 s of the process's CPU time per unit of ``|x|``
    (busy, like a simulation, not asleep); returns ``x**2``. ``x < 0`` raises the model's range
    error (a 422 end to end)."""
    if x < 0:
        raise InputRangeError("x", x, "0 <= value", "the test model is defined for x >= 0")
    until = time.process_time() + _CPU_S_PER_UNIT * x
    spins = 0
    while time.process_time() < until:
        spins += 1
    return x * x


def crash_worker() -> None:
    """Kill the worker process abruptly (as a segfault or the OOM killer would)."""
    os._exit(1)


def sleep_forever() -> None:
    """Never return (until the pool kills the worker). Exits if the parent process is gone."""
    parent = os.getppid()
    while os.getppid() == parent:
        time.sleep(0.2)


def sympy_loaded() -> bool:
    return "sympy" in sys.modules


EXAMPLE: Task[float] = Task(HERE, "example_compute")
CRASH: Task[None] = Task(HERE, "crash_worker")
HANG: Task[None] = Task(HERE, "sleep_forever")
SYMPY: Task[bool] = Task(HERE, "sympy_loaded")


# -- routes ----------------------------------------------------------------------------------


@router.post("/compute", summary="CPU-bound example computation in the pool")
async def compute(
    body: ComputeIn, pool: PoolDep, cache: CacheDep, settings: SettingsDep, request: Request
) -> ComputeOut:
    limit = settings.request_timeout_s
    if body.use_cache:
        key = {"x": body.x}
        y, cached = await cache.computed(pool, EXAMPLE, body.x, key=key, timeout_s=limit)
    else:
        y, cached = await pool.submit(EXAMPLE, body.x, timeout_s=limit), False
    request.state.log_summary = {"y": y, "cached": cached}
    return ComputeOut(x=body.x, y=y, cached=cached)


@router.post("/crash", summary="Kill the worker that runs this job")
async def crash(pool: PoolDep, settings: SettingsDep) -> dict[str, str]:
    await pool.submit(CRASH, timeout_s=settings.request_timeout_s)
    return {"status": "unreachable"}


@router.post("/hang", summary="A job that never ends (stopped at the time limit)")
async def hang(pool: PoolDep, settings: SettingsDep, body: HangIn | None = None) -> dict[str, str]:
    limit = min((body or HangIn()).timeout_s, settings.request_timeout_s)
    await pool.submit(HANG, timeout_s=limit, timeout_setting="timeout_s (request field)")
    return {"status": "unreachable"}


@router.get("/sympy", summary="Whether sympy is loaded in the web process / a worker")
async def sympy(pool: PoolDep, settings: SettingsDep) -> dict[str, bool]:
    worker = await pool.submit(SYMPY, timeout_s=settings.request_timeout_s)
    return {"web": sympy_loaded(), "worker": worker}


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
            limit = settings.request_timeout_s
            values.append(await pool.submit(EXAMPLE, body.x, timeout_s=limit,
                                            wait_for_capacity=True))  # fmt: skip
            progress(step + 1)
        return {"values": values}

    jobs.start(job, work, on_error=error_body)
    view = JobView.of(job).model_dump(mode="json")
    return JSONResponse(status_code=202, content=view, headers={"Location": job_location(job)})


def build_app() -> FastAPI:
    """The uvicorn factory of the tests' server."""
    setup_logging(get_settings().log_level)
    return create_app(extra_routers=(router,), preload=(HERE,))
