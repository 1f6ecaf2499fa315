"""Cheap catalogue endpoints (answered in the web process, no compute pool)."""

from __future__ import annotations

from fastapi import APIRouter, HTTPException

from app.api.schemas.errors import ErrorBody
from app.api.schemas.results import CraneDetail, CraneSummary, GroundClassOut, VariantOut
from app.services.catalogue import CRANE_IDS, CRANES, ground_classes, variant_summaries

router = APIRouter(tags=["catalogue"])


@router.get("/cranes", summary="The crane catalogue")
async def list_cranes() -> list[CraneSummary]:
    return [CraneSummary.model_validate(c.as_json()) for c in CRANES.values()]


@router.get(
    "/cranes/{crane_id}",
    summary="One crane's parameter set: every value with unit and source",
    responses={404: {"model": ErrorBody, "description": "No crane with this id."}},
)
async def get_crane(crane_id: str) -> CraneDetail:
    crane = CRANES.get(crane_id)
    if crane is None:
        known = ", ".join(CRANE_IDS)
        raise HTTPException(status_code=404, detail=f"no crane {crane_id!r}; known: {known}")
    return CraneDetail.model_validate(crane.as_json())


@router.get(
    "/ground-classes", summary="Named ground classes: compressibility and allowable pressure"
)
async def list_ground_classes() -> list[GroundClassOut]:
    return [GroundClassOut.model_validate(g) for g in ground_classes()]


@router.get("/models", summary="Model variants: the full model and the paper's reduced models")
async def list_models() -> list[VariantOut]:
    return [VariantOut.model_validate(v) for v in variant_summaries()]
