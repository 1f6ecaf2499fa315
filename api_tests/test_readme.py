"""The README's example is the real output of this build: its request answered now gives the
answer the README shows (within the search's own bracket tolerance)."""

from __future__ import annotations

import json
import re
from pathlib import Path

import httpx

README = Path(__file__).resolve().parents[1] / "README.md"


def _example() -> tuple[dict[str, object], dict[str, object]]:
    text = README.read_text()
    section = text[text.index("## Example") :]
    request = re.search(r"-d '(\{.*?\})'", section, re.S)
    answer = re.search(r"```json\n(\{.*?\n\})\n```", section, re.S)
    assert request and answer, "the README's example lost its request or its answer"
    return json.loads(request[1]), json.loads(answer[1])


def test_readme_example_is_current(client: httpx.Client) -> None:
    body, shown = _example()
    response = client.post("/v1/max-load", json=body)
    assert response.status_code == 200, response.text
    live = response.json()
    assert live["limit"] == shown["limit"]
    kg = float(shown["max_load_kg"])  # type: ignore[arg-type]
    assert abs(live["max_load_kg"] - kg) <= max(10.0, 0.005 * kg), "refresh the README example"
    assert live["nominal_max_load_kg"] >= live["max_load_kg"]
    assert live["versions"]["parameter_set_version"] == shown["versions"]["parameter_set_version"]  # type: ignore[index]
