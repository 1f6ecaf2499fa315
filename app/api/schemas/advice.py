"""Public views of kept advice records."""

from __future__ import annotations

from datetime import datetime
from typing import Any, Self

from pydantic import BaseModel, Field

from app.services.advice import AdviceRecord


class AdviceSummary(BaseModel):
    advice_id: str = Field(description="The record's id (the answer's `advice_id`).")
    kind: str = Field(description="max-load, load-chart, simulate or simulate-plot.")
    created_at: datetime = Field(description="When the answer was given (UTC).")
    crane_id: str = Field(description="The crane the answer is for.")
    api_key_id: str | None = Field(
        description="Id of the API key that asked (a hash, never the key); null: no keys."
    )
    job_id: str | None = Field(description="The background job that computed it, if any.")
    versions: dict[str, Any] = Field(
        description="Crane, parameter set, model variant, model inputs hash, code version."
    )
    inputs: dict[str, Any] = Field(description="The normalised request answered.")

    @classmethod
    def of(cls, record: AdviceRecord) -> Self:
        return cls.model_validate(record, from_attributes=True)


class AdviceOut(AdviceSummary):
    """A kept answer: exactly what was given, with its inputs and versions."""

    answer: dict[str, Any] = Field(description="The answer as it was given (JSON).")


class AdvicePage(BaseModel):
    items: list[AdviceSummary] = Field(description="Records, newest first.")
    next_cursor: str | None = Field(
        description="Pass as `cursor` for the next (older) page; null: this is the last."
    )
