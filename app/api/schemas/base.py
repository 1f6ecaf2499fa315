"""Base classes and field types for request models.

Request models should derive from :class:`StrictInput` (unknown fields and NaN/Infinity are
refused) and use :data:`Number` / :data:`PositiveNumber` for physical quantities so that strings
and booleans are refused instead of being coerced (``"9"`` or ``true`` for a radius is a client
bug, not a value). Bounds go in ``Field(ge=..., le=...)``: the 422 handler quotes them back.
"""

from __future__ import annotations

from typing import Annotated

from pydantic import BaseModel, ConfigDict, Field, Strict

Number = Annotated[float, Strict(), Field(allow_inf_nan=False)]
"""A finite JSON number (int or float); strings, booleans, NaN and Infinity are refused."""

PositiveNumber = Annotated[float, Strict(), Field(gt=0, allow_inf_nan=False)]


class StrictInput(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True)
