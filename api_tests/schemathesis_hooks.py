"""Schemathesis hooks for ``test_schema_fuzz`` (``SCHEMATHESIS_HOOKS``): one extra check that
narrows what ``schemathesis.toml`` lets pass.

The config lets ``positive_data_acceptance`` accept a 422 and a 406, and ``not_a_server_error``
a 503 and a 504, because some of those answers are right for schema-valid input. This check
then fails every one of them that is not on the lists below, each a rule that no JSON Schema
can carry (it joins fields, or depends on the crane's geometry, or on the time limit):
"""

from __future__ import annotations

from typing import Any

import schemathesis

CROSS_FIELD_REFUSALS = (
    "not reachable",  # radius x boom length: the crane's geometry
    "would bring the load within",  # hoisting distance x rope length x boom length
    "speed too low",  # the motion's distance / speed over the 300 s simulated
    "speed outside the drive's range",  # the drive limits of the chosen crane and motion
    "min must not exceed max",  # a ground range's two ends
    "needs the crane on tyres",  # the motion x the support
    "pulls on a tight rope only",  # the hoist's drive law x slack or a load on the ground
    "engine drive law is modelled for",  # the drive law x the kind of motion
    "lowering would put the load on the ground",  # distance x rope x boom geometry
    "would take the boom outside its",  # luffing angle / telescoping distance x the start
    "the same drive appears twice",  # two items of the operation list (not whole-item unique)
    "too long to simulate",  # the motions' speeds x distances
    "simulated time out of range",  # the duration x the motions' own length
    "load outside the capacity",  # the load x radius and boom length
    "over the time limit",  # the searches a request needs x CRANE_REQUEST_TIMEOUT_S
)
SERVICE_LIMITS = {503: {"busy", "jobs_busy"}, 504: {"compute_timeout"}}


def _body(response: Any) -> dict[str, Any]:
    try:
        body = response.json()
    except ValueError:
        return {}
    return body if isinstance(body, dict) else {}


@schemathesis.check
def only_documented_exceptions(ctx: Any, response: Any, case: Any) -> bool | None:
    status, body = response.status_code, _body(response)
    if status == 503 and case.operation.path == "/readyz":
        # the readiness probe's documented answer while a worker has not answered in time (a
        # fresh worker starting on a loaded machine): right, not a fault
        assert body.get("status") == "not_ready", body
        return None
    if status in SERVICE_LIMITS:
        assert body.get("error") in SERVICE_LIMITS[status], f"{status}: {body}"
        return None
    positive = case.meta is not None and case.meta.generation.mode.is_positive
    if not positive:
        return None
    if status == 406:
        assert case.operation.path == "/v1/advice/{advice_id}", body  # no CSV for that kind
    if status == 422:
        for item in body.get("detail") or [{}]:
            message = f"{item.get('message', item)} ({item.get('allowed')})"
            assert any(rule in message for rule in CROSS_FIELD_REFUSALS), (
                f"schema-valid input refused by a rule the OpenAPI could carry: {item}"
            )
    return None
