"""The tablet page's load chart view in a real browser (chromium through Playwright): radius x
boom length for the form's ground and operation from POST /v1/load-chart as a job, its progress
bar following GET /v1/jobs/{id}, cancel (DELETE), the finished table against the API's cells,
printing, axe and touch targets, screenshots at the three viewports.

Each test asks for radii no other test does: the shared server caches cells, and a cached chart
finishes before its progress can be seen.
"""

from __future__ import annotations

import io
import math
import time
import unicodedata
from typing import Any

import httpx
import pytest
from playwright.sync_api import Browser, Page
from pypdf import PdfReader

from api_tests import test_page_harness
from api_tests.conftest import Server
from api_tests.test_page_harness import (
    ARTEFACTS,
    TARGETS_JS,
    VIEWPORTS,
    _serious,
    make_tab,
    text,
)

browser = test_page_harness.browser  # its fixture: one chromium for this module
pytestmark = test_page_harness.pytestmark  # skipped without Debian's chromium

LIMIT_WORDS = {"lift-off": "lift-off", "ground-bearing": "ground", "structure": "strength",
               "capacity": "capacity", "unstable": "unstable"}  # fmt: skip
WITH_SUPPORT = ("lift-off", "ground-bearing", "unstable")


def _set_chart(page: Page, radii: tuple[str, str, str], booms: tuple[str, str, str]) -> None:
    for field, value in zip(("#r-from", "#r-to", "#r-step"), radii, strict=True):
        page.fill(field, value)
    for field, value in zip(("#b-from", "#b-to", "#b-step"), booms, strict=True):
        page.fill(field, value)


def _measured_stiff_clay(page: Page) -> None:
    """Stiff clay with a measured 50 MN/m3 at every pad: a box of 10 cases per cell instead of
    the class's range alone (340 cases, 5-25 s a cell on this machine), which the page's
    progress, table, print and screenshots do not depend on (the class alone is what
    test_cancel_deletes_the_job sends)."""
    page.click("#cmode button[data-mode='one']")
    page.fill("#c", "50")


def _tonnes(kg: float) -> str:
    return f"{math.floor(kg / 10) / 100:.2f} t"


def _table(page: Page) -> list[list[dict[str, Any]]]:
    return list(
        page.eval_on_selector_all(
            "#chart-table tbody tr",
            """rows => rows.map(r => [...r.querySelectorAll('td')].map(td => ({
                 kg: td.dataset.kg === undefined ? null : +td.dataset.kg,
                 value: td.querySelector('b').textContent,
                 limit: td.querySelector('span').textContent })))""",
        )
    )


def _check_against_api(page: Page, chart: dict[str, Any]) -> None:
    cells = _table(page)
    width = len(chart["radii_m"])
    assert len(cells) == len(chart["boom_lengths_m"]) and all(len(r) == width for r in cells)
    heads = page.eval_on_selector_all("#chart-table thead th", "ts => ts.map(t => t.textContent)")
    assert heads[1:] == [f"{r:g} m" for r in chart["radii_m"]], heads
    rows = page.eval_on_selector_all("#chart-table tbody th", "ts => ts.map(t => t.textContent)")
    assert rows == [f"{b:g} m" for b in chart["boom_lengths_m"]], rows
    for i, api_cell in enumerate(chart["cells"]):
        shown = cells[i // width][i % width]
        if api_cell["max_load_kg"] is None:
            assert shown["kg"] is None and shown["value"] == "–", (api_cell, shown)
            continue
        assert shown["kg"] == pytest.approx(api_cell["max_load_kg"], abs=1e-9), (api_cell, shown)
        assert shown["value"] == _tonnes(api_cell["max_load_kg"]), (api_cell, shown)
        words = LIMIT_WORDS[api_cell["limit"]]
        if api_cell["limit"] in WITH_SUPPORT and api_cell["governing_support"]:
            words += " " + api_cell["governing_support"]
        assert shown["limit"] == words, (api_cell, shown)


def test_progress_bar_advances_and_the_table_equals_the_api_cells(
    browser: Browser, server: Server, client: httpx.Client
) -> None:
    t = make_tab(browser, server, VIEWPORTS["tablet"])
    try:
        page = t.open()
        _measured_stiff_clay(page)
        _set_chart(page, ("5,25", "9,25", "2"), ("11,5", "15,5", "4"))  # 3 x 2 = 6 cells: a job
        with page.expect_response("**/v1/load-chart") as started:
            page.click("#chart-go")
        job = started.value.json()
        assert started.value.status == 202 and job["progress"]["total"] == 6
        body: dict[str, Any] = started.value.request.post_data_json or {}
        assert body["radii_m"] == [5.25, 7.25, 9.25] and body["boom_lengths_m"] == [11.5, 15.5]
        assert body["ground"] == {
            "ground_class": "stiff clay",
            "compressibility_mn_per_m3": 50,
            "mat_area_m2": 1.0,
        }
        assert body["operation"] == {"type": "slewing", "angle_deg": 120}
        assert "radius_m" not in body and "planned_load_kg" not in body
        seen: list[tuple[float, float]] = []
        deadline = time.monotonic() + 120
        while page.query_selector("#chart-table table") is None:
            assert time.monotonic() < deadline, f"no chart after 120 s; progress {seen}"
            state = page.evaluate(
                "(() => { const p = document.querySelector('#chart-progress');"
                " return [p.value, p.max, p.getBoundingClientRect().height]; })()"
            )
            if state[2] > 0:  # visible
                seen.append((state[0], state[1]))
            page.wait_for_timeout(100)
        assert seen and all(m == 6 for _, m in seen), seen
        values = [v for v, _ in seen]
        assert values == sorted(values), f"progress went back: {values}"
        assert any(0 < v < 6 for v in values), f"the bar never showed a step between: {values}"
        assert values[0] < values[-1], f"the bar did not advance: {values}"
        assert page.is_hidden("#chart-progress-box") and page.is_hidden("#chart-cancel")
        view = client.get(f"/v1/jobs/{job['id']}").json()
        assert view["status"] == "done"
        _check_against_api(page, view["result"])
        assert "on outriggers · ground: stiff clay (allowable 196 kPa)" in text(page, "#chart-for")
        assert "slewing 120° anticlockwise" in text(page, "#chart-for")
        page.fill("#radius", "10")  # the answer's radius: the chart has its own
        assert page.is_hidden("#chart-stale")
        page.select_option("#op", "luffing")  # the operation: the chart no longer answers it
        assert page.is_visible("#chart-stale")
        assert t.off_host() == [] and t.errors == []
    finally:
        t.context.close()


def test_cancel_deletes_the_job(browser: Browser, server: Server, client: httpx.Client) -> None:
    t = make_tab(browser, server, VIEWPORTS["phone"])
    try:
        page = t.open()
        _set_chart(page, ("4,75", "15,75", "1"), ("9,5", "9,5", "1"))  # 12 cells
        with page.expect_response("**/v1/load-chart") as started:
            page.click("#chart-go")
        job_id = started.value.json()["id"]
        body: dict[str, Any] = started.value.request.post_data_json or {}
        # the page's default ground: the class alone, its range (a box of 340 cases a cell)
        assert body["ground"] == {"ground_class": "stiff clay", "mat_area_m2": 1.0}
        assert page.is_visible("#chart-progress") and page.is_visible("#chart-cancel")
        with page.expect_request(lambda r: r.method == "DELETE" and job_id in r.url):
            page.click("#chart-cancel")
        assert "Chart cancelled." in text(page, "#chart-err")
        assert page.is_enabled("#chart-go") and page.is_hidden("#chart-progress-box")
        deadline = time.monotonic() + 10
        while (status := client.get(f"/v1/jobs/{job_id}").json()["status"]) != "cancelled":
            assert time.monotonic() < deadline, status
            time.sleep(0.2)
        assert page.query_selector("#chart-table table") is None
        assert _serious(page) == []
        assert t.off_host() == [] and t.errors == []
    finally:
        t.context.close()


def test_chart_inputs_are_refused_next_to_their_field(browser: Browser, server: Server) -> None:
    t = make_tab(browser, server, VIEWPORTS["phone"])
    try:
        page = t.open()
        _set_chart(page, ("4", "12", "0,5"), ("10", "20", "5"))  # 17 radii: at most 12
        page.click("#chart-go")
        page.wait_for_selector("#r-step-err")
        assert "That makes 17 values; at most 12" in text(page, "#r-step-err")
        assert page.get_attribute("#r-step", "aria-invalid") == "true"
        _set_chart(page, ("4", "12", "2"), ("10", "8", "5"))
        page.press("#b-to", "Enter")  # Enter in a chart field makes the chart
        page.wait_for_selector("#b-to-err")
        assert "The end must not be below the start." in text(page, "#b-to-err")
        assert not any("/v1/load-chart" in u for u in t.requests)
        assert _serious(page) == [] and page.evaluate(TARGETS_JS) == []
        _set_chart(page, ("4", "12", "2"), ("20", "25", "5"))  # 25 m: the API refuses it
        with page.expect_response("**/v1/load-chart") as refused:
            page.click("#chart-go")
        assert refused.value.status == 422
        page.wait_for_selector("#b-from-err")
        assert text(page, "#b-from-err") == "Boom length must be between 8.5 and 21 m."
        assert page.evaluate("document.activeElement.id") == "b-from"
    finally:
        t.context.close()


@pytest.mark.parametrize("name", list(VIEWPORTS))
def test_chart_screenshots_axe_targets_and_print(
    browser: Browser, server: Server, name: str
) -> None:
    t = make_tab(browser, server, VIEWPORTS[name])
    try:
        page = t.open()
        page.fill("#job", "Job 4711 roof units")
        _measured_stiff_clay(page)
        _set_chart(page, ("4,5", "12,5", "2"), ("10,5", "20,5", "5"))  # 5 x 3, shared by viewports
        with page.expect_response("**/v1/load-chart") as started:
            page.click("#chart-go")
        found = {"running": _serious(page)} if started.value.status == 202 else {}
        page.wait_for_selector("#chart-table table", timeout=120_000)  # 15 cells
        found["done"] = _serious(page)
        assert page.evaluate(TARGETS_JS) == []
        ARTEFACTS.mkdir(parents=True, exist_ok=True)
        page.locator("#chart").scroll_into_view_if_needed()
        page.screenshot(path=str(ARTEFACTS / f"chart-{name}.png"))
        page.screenshot(path=str(ARTEFACTS / f"chart-{name}-full.png"), full_page=True)
        if name == "tablet":
            _print_chart(page)
        page.select_option("#gclass", "soft clay")
        found["stale"] = _serious(page)
        assert page.is_visible("#chart-stale")
        assert {k: v for k, v in found.items() if v} == {}
        assert t.off_host() == [] and t.errors == []
    finally:
        t.context.close()


def _print_chart(page: Page) -> None:
    """The "Print the load chart" button: the chart alone on one A4 page, job, crane, record."""
    page.evaluate("window.print = () => {}")  # the browser's print dialog: not in headless
    page.click("#chart-print")
    page.emulate_media(media="print")
    page.screenshot(path=str(ARTEFACTS / "chart-print.png"), full_page=True)
    pdf = page.pdf(format="A4", print_background=True)
    (ARTEFACTS / "chart.pdf").write_bytes(pdf)
    reader = PdfReader(io.BytesIO(pdf))
    assert len(reader.pages) == 1
    raw = unicodedata.normalize("NFKC", reader.pages[0].extract_text() or "")
    printed = " ".join(raw.split())
    values = [c["value"] for row in _table(page) for c in row]
    expected = ["Load chart", "Job 4711 roof units", "ad16-class", "Advice record", *values]
    assert [e for e in expected if e not in printed] == [], printed
    for absent in ("Calculate", "Ground class", "Lift plan", "Print the", "Top view"):
        assert absent not in printed, absent  # the chart alone, no form, no answer
    page.emulate_media(media="screen")
