"""Errors the physics raises for inputs it cannot answer (stdlib only: safe to import anywhere).

The physics package may import :class:`DomainInputError` from here (this module imports nothing
from FastAPI), or raise its own errors that ``app/services/model_bridge.py`` translates.
Instances cross the worker-process boundary by pickling, so all constructor arguments are kept
in ``args``.
"""

from __future__ import annotations

from typing import Any


class DomainInputError(ValueError):
    """An input that is valid by the schema but outside what the model can answer.

    Example: a radius the boom cannot reach at the requested boom length. Mapped to HTTP 422
    with the same body shape as schema validation errors.
    """

    def __init__(self, field: str, value: Any, allowed: str | None, message: str) -> None:
        super().__init__(field, value, allowed, message)
        self.field = field
        self.value = value
        self.allowed = allowed
        self.message = message

    def __str__(self) -> str:
        suffix = f" (allowed: {self.allowed})" if self.allowed else ""
        return f"{self.field}: {self.message}{suffix}"
