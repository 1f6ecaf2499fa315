"""Cheap catalogue endpoints (answered in the web process, no compute pool)."""

from __future__ import annotations

from fastapi import APIRouter, HTTPException

from app.api.schemas.errors import ErrorBody
from app.api.schemas.results import CraneDetail, CraneSummary, GroundClassOut, VariantOut
from app.services import model_bridge

router = APIRouter(tags=["catalogue"])


@router.get("/cranes", summary="The crane catalogue")
async def list_cranes() -> list[CraneSummary]:
    return [CraneSummary.model_validate(c) for c in model_bridge.crane_summaries()]


@router.get(
    "/cranes/{crane_id}",
    summary="One crane's parameter set: every value with unit and source",
    responses={404: {"model": ErrorBody, "description": "No crane with this id."}},
)
async def get_crane(crane_id: str) -> CraneDetail:
    detail = model_bridge.crane_detail(crane_id)
    if detail is None:
        known = ", ".join(model_bridge.CRANE_IDS)
        raise HTTPException(status_code=404, detail=f"no crane {crane_id!r}; known: {known}")
    return CraneDetail.model_validate(detail)


@router.get(
    "/ground-classes", summary="Named ground classes: compressibility and allowable pressure"
)
async def list_ground_classes() -> list[GroundClassOut]:
    return [GroundClassOut.model_validate(g) for g in model_bridge.ground_classes()]


@router.get("/models", summary="Model variants: the full model and the paper's reduced models")
async def list_models() -> list[VariantOut]:
    return [VariantOut.model_validate(v) for v in model_bridge.variant_summaries()]
