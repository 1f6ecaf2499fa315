"""The only module of ``app/`` that imports the physics package (``model/``).

Everything here runs either in the web process (``model_info``) or inside a compute worker
process (the functions handed to ``ComputePool.submit``). Functions passed to the pool must be
module-level (picklable by reference) and take/return picklable values (plain dicts, floats,
numpy arrays, dataclasses, pydantic models).

The physics must not import sympy at run time; ``api_tests`` check that neither the web process
nor a worker has it loaded.
"""

from __future__ import annotations

import os
import time
from typing import Any

from app.core.domain import translate_domain_errors

# ---------------------------------------------------------------------------------------------
# TODO-physics: replace this section when the model's public API is settled.
#
#   from model import ...              # the ONLY import of the physics package in app/
#
#   def model_info() -> dict[str, Any]:
#       return {"name": ..., "version": ..., "parameter_set": ..., "parameter_set_sha256": ...}
#
#   def compute_max_load(request: dict[str, Any]) -> dict[str, Any]:   # runs in a worker
#       with translate_domain_errors("body."):     # model.errors.InputRangeError -> 422
#           ...
#
# Functions run in a worker must return plain picklable data, and must not let an exception
# escape whose __init__ signature differs from its args (model.errors.InputRangeError and
# IntegrationError do): translate them here, or the pool turns them into a RuntimeError (500).
# Until then model_info() reports a placeholder so that /readyz works.
# ---------------------------------------------------------------------------------------------

MODEL_VERSION = "placeholder-0"


def model_info() -> dict[str, Any]:
    """Identity of the model behind the service (shown by /readyz and in every answer)."""
    return {"name": "placeholder", "version": MODEL_VERSION, "physics_loaded": False}


# ---------------------------------------------------------------------------------------------
# Test helpers: used only by the /v1/_test/* routes (CRANE_ENABLE_TEST_ROUTES=1) and api_tests.
# ---------------------------------------------------------------------------------------------

_ITERATIONS_PER_UNIT = 10_000_000


class _ExampleRangeError(Exception):
    """Shaped like model.errors.InputRangeError (including its unpicklable constructor)."""

    def __init__(self, field: str, value: object, allowed: str, message: str) -> None:
        super().__init__(f"{field}={value!r}: {message}")
        self.field, self.value, self.allowed, self.message = field, value, allowed, message


def example_compute(x: float) -> float:
    """CPU-bound stand-in for a simulation: about 0.3 s per unit of ``|x|``.

    Returns ``x**2`` (summed the slow way). For ``x < 0`` it raises a model-style range error,
    translated to :class:`DomainInputError`, so the tests check that path end to end (422).
    """
    with translate_domain_errors("body."):
        if x < 0:
            raise _ExampleRangeError("x", x, "0 <= value", "the test model is defined for x >= 0")
    n = int(_ITERATIONS_PER_UNIT * x) + 1
    step = x / n
    acc = 0.0
    for _ in range(n):
        acc += step
    return acc * acc


def crash_worker() -> None:
    """Kill the worker process abruptly (as a segfault or the OOM killer would)."""
    os._exit(1)


def sleep_forever() -> None:
    """Never return (until the pool kills the worker). Exits if the parent process is gone."""
    parent = os.getppid()
    while os.getppid() == parent:
        time.sleep(0.2)


def sympy_loaded() -> bool:
    """True when sympy has been imported into the current process."""
    import sys

    return "sympy" in sys.modules


def worker_pid() -> int:
    return os.getpid()
