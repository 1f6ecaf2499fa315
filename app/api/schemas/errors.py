"""The stable JSON error bodies, as documented in the OpenAPI schema."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict, Field


class FieldError(BaseModel):
    field: str = Field(description="Dotted path of the offending input, e.g. 'body.radius_m'.")
    value: Any = Field(default=None, description="The value received (truncated if large).")
    message: str = Field(description="What is wrong, in plain words.")
    allowed: str | None = Field(default=None, description="What would have been accepted.")


class ErrorBody(BaseModel):
    """Every error answer: a machine-readable ``error`` code plus a human ``detail``."""

    model_config = ConfigDict(extra="allow")

    error: str = Field(description="Stable code: invalid_input, unauthorized, busy, ...")
    detail: str | list[FieldError] = Field(description="What went wrong (per field for 422).")
    request_id: str | None = Field(
        default=None, description="Request id (also the X-Request-ID header): quote it."
    )


class InvalidInputBody(ErrorBody):
    detail: list[FieldError] = Field(description="One item per refused input.")


def _doc(model: type[BaseModel], description: str) -> dict[str, Any]:
    return {"model": model, "description": description}


COMMON_ERROR_RESPONSES: dict[int | str, dict[str, Any]] = {
    401: _doc(ErrorBody, "Missing or wrong X-API-Key (when API keys are configured)."),
    422: _doc(InvalidInputBody, "Input refused: out of range, wrong type, not finite, ..."),
    500: _doc(ErrorBody, "Unexpected error (please report the request_id)."),
    503: _doc(ErrorBody, "Busy or a worker died: retry after the Retry-After seconds."),
    504: _doc(ErrorBody, "The computation exceeded its time limit."),
}
"""Pass as ``responses=`` to routers/routes that compute, so the docs show the real bodies."""
