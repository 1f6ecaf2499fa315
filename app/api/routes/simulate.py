"""``POST /v1/simulate`` (JSON or CSV time histories) and ``POST /v1/simulate/plot``."""

from __future__ import annotations

import hashlib
from typing import Annotated, Any, Literal

from fastapi import APIRouter, Body, Query, Request
from fastapi.responses import Response

from app.api.deps import AdviceDep, KeyIdDep, PoolDep, SettingsDep
from app.api.schemas.examples import SIMULATE_EXAMPLES
from app.api.schemas.requests import SimulateIn
from app.api.schemas.results import SimulationOut
from app.services import tasks
from app.services.catalogue import COORDINATE_NAMES, SUPPORT_IDS, versions
from app.services.plotting import MEDIA_TYPES
from app.services.tasks import SimulationRun

router = APIRouter(tags=["simulation"])

_SERIES = "(" + "|".join(COORDINATE_NAMES + SUPPORT_IDS) + ")"
SERIES_PATTERN = rf"^{_SERIES}(,{_SERIES})*$"
COORDS = f"`{COORDINATE_NAMES[0]}`..`{COORDINATE_NAMES[-1]}`"  # xi_0..xi_17
SUPPORTS = f"`{SUPPORT_IDS[0]}`..`{SUPPORT_IDS[-1]}`"
BODY = Body(openapi_examples=SIMULATE_EXAMPLES)
NOTE = (
    " The simulation starts from the static equilibrium and stops at the first lift-off of a "
    "support (after it the support model is no longer valid); `outcome` says whether and when."
)


ADVICE_HEADER = "X-Advice-ID"
KEPT = " Every answer is kept: `advice_id` (CSV and images: the X-Advice-ID header) names its " \
    "record (`GET /v1/advice/{advice_id}`)."  # fmt: skip


def _run(body: SimulateIn) -> SimulationRun:
    return SimulationRun(body.to_scenario(), body.duration_s, body.sample_interval_s)


def _kept(body: SimulateIn, **answer: Any) -> dict[str, Any]:
    return {**answer, "versions": versions(body.crane, body.model), "inputs": body.echo()}


@router.post(
    "/simulate",
    summary="Time histories of one operation with a given load",
    description=f"The {len(COORDINATE_NAMES)} generalized coordinates {COORDS} (with units and "
    "meaning), support forces, energy terms and rope force, sampled every `sample_interval_s`; "
    "`?format=csv` returns one CSV row per sample instead." + NOTE + KEPT,
    response_model=SimulationOut,
    responses={
        200: {
            "description": "JSON (default) or CSV (`?format=csv`, one row per sample).",
            "content": {"text/csv": {"schema": {"type": "string"}}},
        }
    },
)
async def simulate(
    body: Annotated[SimulateIn, BODY],
    pool: PoolDep,
    settings: SettingsDep,
    request: Request,
    advice: AdviceDep,
    key_id: KeyIdDep,
    format: Annotated[Literal["json", "csv"], Query(description="json (default) or csv.")] = "json",
) -> Any:
    run, limit = _run(body), settings.request_timeout_s
    if format == "csv":
        text = await pool.submit(tasks.SIMULATION_CSV, run, timeout_s=limit)
        advice_id = await advice.keep("simulate", _kept(body, format="csv", csv=text),
                                      api_key_id=key_id)  # fmt: skip
        request.state.log_summary = {"format": "csv", "bytes": len(text), "advice_id": advice_id}
        return Response(content=text, media_type="text/csv; charset=utf-8",
                        headers={ADVICE_HEADER: advice_id})  # fmt: skip
    result = await pool.submit(tasks.SIMULATION_JSON, run, timeout_s=limit)
    out = _kept(body, **result)
    out["advice_id"] = await advice.keep("simulate", out, api_key_id=key_id)
    request.state.log_summary = {
        "n_samples": result["n_samples"],
        "lifted_off": result["outcome"]["lifted_off"],
        "advice_id": out["advice_id"],
    }
    return out


@router.post(
    "/simulate/plot",
    summary="A plot (PNG or SVG) of chosen time histories",
    description=f"Plots the given coordinates ({COORDS}) and/or support forces ({SUPPORTS}, in "
    "kN), one panel per unit; default: the four support forces." + NOTE + KEPT,
    response_class=Response,
    responses={
        200: {
            "description": "The image.",
            "content": {
                "image/png": {"schema": {"type": "string", "format": "binary"}},
                "image/svg+xml": {"schema": {"type": "string"}},
            },
        }
    },
)
async def simulate_plot(
    body: Annotated[SimulateIn, BODY],
    pool: PoolDep,
    settings: SettingsDep,
    advice: AdviceDep,
    key_id: KeyIdDep,
    format: Annotated[Literal["png", "svg"], Query(description="png (default) or svg.")] = "png",
    coordinates: Annotated[
        str,
        Query(
            max_length=200,
            pattern=SERIES_PATTERN,
            description=f"Comma-separated series: {COORDS} (generalized coordinates) and "
            f"{SUPPORTS} (support forces).",
        ),
    ] = ",".join(SUPPORT_IDS),
) -> Response:
    series = list(dict.fromkeys(coordinates.split(",")))
    image = await pool.submit(
        tasks.SIMULATION_PLOT, _run(body), format, series, timeout_s=settings.request_timeout_s
    )
    digest = {"format": format, "series": series, "bytes": len(image),
              "sha256": hashlib.sha256(image).hexdigest()}  # fmt: skip
    advice_id = await advice.keep("simulate-plot", _kept(body, **digest), api_key_id=key_id)
    return Response(content=image, media_type=MEDIA_TYPES[format],
                    headers={ADVICE_HEADER: advice_id})  # fmt: skip
