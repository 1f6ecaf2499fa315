"""Errors crossing the worker-process boundary (in-process unit tests)."""

from __future__ import annotations

import pickle

import pytest

from app.core.domain import DomainInputError, translate_domain_errors
from app.core.pool_worker import portable


class ModelStyleError(Exception):
    """Like model.errors.InputRangeError: pickles, but fails to unpickle."""

    def __init__(self, field: str, value: object, allowed: str, message: str) -> None:
        super().__init__(f"{field}={value!r}: {message}")
        self.field, self.value, self.allowed, self.message = field, value, allowed, message


def test_domain_error_round_trips() -> None:
    error = DomainInputError("body.radius_m", 40.0, "2.5 to 30 m", "radius not reachable")
    copy = pickle.loads(pickle.dumps(error))
    assert (copy.field, copy.value, copy.allowed, copy.message) == (
        "body.radius_m",
        40.0,
        "2.5 to 30 m",
        "radius not reachable",
    )


def test_unpicklable_exception_made_portable() -> None:
    error = ModelStyleError("load_kg", 1e9, "0 to 16000 kg", "too heavy")
    replaced = portable(error)
    assert isinstance(replaced, RuntimeError)
    assert "ModelStyleError" in str(replaced) and "too heavy" in str(replaced)
    plain = ValueError("fine")
    assert portable(plain) is plain


def test_model_style_error_translated_with_prefix() -> None:
    with pytest.raises(DomainInputError) as info, translate_domain_errors("body.ground."):
        raise ModelStyleError("compressibility[2]", 5.0, "10 to 250 MN/m3", "too soft")
    assert info.value.field == "body.ground.compressibility[2]"
    assert info.value.allowed == "10 to 250 MN/m3"
    assert pickle.loads(pickle.dumps(info.value)).message == "too soft"


def test_other_errors_pass_through_untranslated() -> None:
    with pytest.raises(KeyError), translate_domain_errors():
        raise KeyError("x")
