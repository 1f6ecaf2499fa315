"""The error for inputs the model cannot answer (stdlib only: importable in any process).

The physics package must not import ``app`` (import contract in pyproject.toml): it raises its
own errors (``model.errors.InputRangeError`` has the same four fields) and
``app/services/model_bridge.py`` translates them with :func:`translate_domain_errors`, inside
the worker, before they cross the process boundary. Instances are pickled back to the web
process, so every constructor argument is kept in ``args``.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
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


_FIELDS = ("field", "value", "allowed", "message")


@contextmanager
def translate_domain_errors(field_prefix: str = "body.") -> Iterator[None]:
    """Re-raise any exception carrying ``field, value, allowed, message`` as DomainInputError.

    ``field_prefix`` turns the model's field name into the request path of the 422 body
    (``"load_kg"`` -> ``"body.load_kg"``); pass the prefix matching the request model's layout.
    """
    try:
        yield
    except DomainInputError:
        raise
    except Exception as exc:
        if not all(hasattr(exc, name) for name in _FIELDS):
            raise
        fields = {name: getattr(exc, name) for name in _FIELDS}
        raise DomainInputError(
            field_prefix + str(fields["field"]),
            fields["value"],
            None if fields["allowed"] is None else str(fields["allowed"]),
            str(fields["message"]),
        ) from exc
