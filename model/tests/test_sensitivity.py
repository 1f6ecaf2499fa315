"""docs/sensitivity.md is current: regenerated here and compared number by number."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from model.crane import get_crane
from model.sensitivity import rows

DOC = Path(__file__).resolve().parents[2] / "docs" / "sensitivity.md"
ROW = re.compile(r"(?m)^\| `(\w+)` \| [^|]+ \| (\d+) kg \| (\d+) kg \|")


@pytest.mark.slow
def test_sensitivity_table_is_current() -> None:
    committed = {m[1]: (float(m[2]), float(m[3])) for m in re.finditer(ROW, DOC.read_text())}
    _, _, fresh = rows(get_crane())
    assert set(committed) == {r.name for r in fresh} == set(get_crane().bands), (
        "run: python -m model.sensitivity > docs/sensitivity.md"
    )
    for r in fresh:
        low, high = committed[r.name]
        # the answer's own bracket is max(10 kg, 0.5 %): the table may not drift more than it
        assert r.answer_low_kg == pytest.approx(low, abs=max(10.0, 0.005 * low)), r.name
        assert r.answer_high_kg == pytest.approx(high, abs=max(10.0, 0.005 * high)), r.name
