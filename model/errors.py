"""The model's own exceptions. Messages say what to change."""

from __future__ import annotations


class CraneModelError(Exception):
    """Base class of every error raised by the model package."""


class ParameterError(CraneModelError):
    """A parameter set is missing a value, or has a negative, out-of-range or inconsistent one."""


class InputRangeError(CraneModelError):
    """A query lies outside the range the model was built and checked for."""

    def __init__(self, field: str, value: object, allowed: str, message: str) -> None:
        super().__init__(f"{field}={value!r}: {message} (allowed: {allowed})")
        self.field = field
        self.value = value
        self.allowed = allowed
        self.message = message

    def __reduce__(self) -> tuple[type, tuple[str, object, str, str]]:  # crosses processes
        return (type(self), (self.field, self.value, self.allowed, self.message))


class NativeBuildMissing(CraneModelError):
    """The compiled model is not built."""


class IntegrationError(CraneModelError):
    """A simulation failed or left the validated range: never a result, never 'safe'."""

    def __init__(self, status: int, reason: str, t_s: float) -> None:
        super().__init__(f"simulation failed at t = {t_s:.3f} s: {reason}")
        self.status = status
        self.reason = reason
        self.t_s = t_s

    def __reduce__(self) -> tuple[type, tuple[int, str, float]]:
        return (type(self), (self.status, self.reason, self.t_s))


class StaticEquilibriumError(CraneModelError):
    """No static equilibrium was found (e.g. the crane tips over statically)."""
