"""Errors crossing the worker-process boundary and their 422 bodies (in-process unit tests)."""

from __future__ import annotations

import copyreg
import pickle

import pytest

from app.core.errors import error_body, refused_input
from app.core.failures import ComputeTimeout, PoolBusy, WorkerDied
from app.core.pool_worker import Task, portable
from model.errors import InputRangeError, IntegrationError


class ModelStyleError(Exception):
    """Pickles, but fails to unpickle (its constructor takes other arguments)."""

    def __init__(self, field: str, value: object, allowed: str, message: str) -> None:
        super().__init__(f"{field}={value!r}: {message}")
        self.field, self.value, self.allowed, self.message = field, value, allowed, message


def test_model_input_error_round_trips() -> None:
    error = InputRangeError("radius_m", 40.0, "2.5 to 30 m", "radius not reachable")
    copy = pickle.loads(pickle.dumps(error))
    assert (copy.field, copy.value, copy.allowed, copy.message) == (
        "radius_m",
        40.0,
        "2.5 to 30 m",
        "radius not reachable",
    )


def test_unpicklable_exception_made_portable(monkeypatch: pytest.MonkeyPatch) -> None:
    # distributed (through tblib) registers a reducer for every exception class that exists when
    # it is imported, which makes this one round-trip in a test process that imported it first;
    # a compute worker never imports distributed
    monkeypatch.delitem(copyreg.dispatch_table, ModelStyleError, raising=False)
    error = ModelStyleError("load_kg", 1e9, "0 to 16000 kg", "too heavy")
    replaced = portable(error)
    assert isinstance(replaced, RuntimeError)
    assert "ModelStyleError" in str(replaced) and "too heavy" in str(replaced)
    plain = ValueError("fine")
    assert portable(plain) is plain


def test_model_field_path_is_the_request_path() -> None:
    error = InputRangeError("operation[1].angle_deg", 400.0, "-360 to 360 deg", "too far")
    assert refused_input(pickle.loads(pickle.dumps(error))) == {
        "field": "body.operation[1].angle_deg",
        "value": 400.0,
        "message": "too far",
        "allowed": "-360 to 360 deg",
    }
    failed = refused_input(IntegrationError(-1, "step size too small", 3.0))
    assert failed["field"] == "body" and "3.00 s" in failed["message"]


def test_service_failures_and_other_errors_as_job_errors() -> None:
    assert error_body(PoolBusy(3, 2, 2))["error"] == "busy"
    assert error_body(WorkerDied(1))["error"] == "worker_died"
    assert error_body(ComputeTimeout(5.0, "CRANE_REQUEST_TIMEOUT_S", "running"))["limit_s"] == 5
    assert error_body(KeyError("x"))["error"] == "internal_error"
    assert pickle.loads(pickle.dumps(WorkerDied(9))).exitcode == 9


def test_task_resolves_its_function_by_name() -> None:
    task: Task[str] = Task("os.path", "basename")
    assert task("/a/b.txt") == "b.txt"
    assert pickle.loads(pickle.dumps(task)) == task
