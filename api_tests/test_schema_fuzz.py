"""Schemathesis against the live server: generated invalid requests never give a 500, and every
answer (422 bodies included) matches the documented OpenAPI response schemas.

Uses schemathesis' strategies with a plain hypothesis ``@given`` (its pytest plugin loader
``from_fixture`` does not work with pytest 9 at the pinned versions).
"""

from __future__ import annotations

from typing import Any

import pytest
import schemathesis
from hypothesis import HealthCheck, given, settings
from schemathesis import GenerationMode

from api_tests.conftest import HTTP_TIMEOUT, Server

MAX_EXAMPLES = 25
OPERATIONS = [
    ("POST", "/v1/_test/compute"),
    ("POST", "/v1/_test/job"),
    ("GET", "/v1/jobs/{job_id}"),
    ("GET", "/v1/jobs/{job_id}/result.csv"),
    ("POST", "/v1/max-load"),
    ("POST", "/v1/simulate"),
    ("POST", "/v1/simulate/plot"),
    ("POST", "/v1/load-chart"),
    ("GET", "/v1/cranes"),
    ("GET", "/v1/cranes/{crane_id}"),
    ("GET", "/v1/ground-classes"),
    ("GET", "/v1/models"),
]


@pytest.mark.slow
@pytest.mark.parametrize(("method", "path"), OPERATIONS)
def test_invalid_inputs_get_documented_4xx(server: Server, method: str, path: str) -> None:
    schema = schemathesis.openapi.from_url(f"{server.base_url}/openapi.json", timeout=10)
    schema.config.update(base_url=server.base_url, request_timeout=HTTP_TIMEOUT.read)
    operation = schema[path][method]
    # POST: invalid inputs only (valid ones would run simulations: seconds each, and the
    # endpoints' own tests cover them). GET: valid inputs (cheap; unknown ids give 404).
    mode = GenerationMode.NEGATIVE if method == "POST" else GenerationMode.POSITIVE

    @settings(
        max_examples=MAX_EXAMPLES,
        deadline=None,
        database=None,
        derandomize=True,
        suppress_health_check=list(HealthCheck),
    )
    @given(case=operation.as_strategy(generation_mode=mode))
    def check(case: schemathesis.Case[Any]) -> None:
        response = case.call(timeout=HTTP_TIMEOUT.read)
        assert response.status_code < 500, response.text
        case.validate_response(response)

    check()
