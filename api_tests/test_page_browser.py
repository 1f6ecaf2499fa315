"""The tablet page at / in a real browser: Debian's chromium driven by Playwright for Python.

Against the real server (the session ``server`` fixture of conftest.py), as an operator uses it:
decimal commas, a stale answer, Enter, focus and scroll on a phone, errors next to their field,
the governing limit in plain words (lift-off, ground bearing with the mat advice, structure,
capacity, hoisting factor, validated range), mats under the pads, the top view, no request off
the host, axe (no serious or critical violations) and touch targets at 1280x800, 800x1280 and
390x844. The page's default ground is stiff clay on 1 m x 1 m mats (lift-off governs); on bare
pads that ground cannot bear the crane's own weight (0 kg, ground bearing). Screenshots of the
answer at the three viewports are written to $CRANE_ARTEFACTS_DIR (default: the temp dir)
/crane-page/.

The browser is the system's (``apt-get install chromium``); Playwright never downloads one here.
"""

from __future__ import annotations

import io
import json
import math
import os
import re
import shutil
import tempfile
import unicodedata
from collections.abc import Iterator
from contextlib import suppress
from datetime import UTC, datetime
from pathlib import Path
from typing import Any
from urllib.parse import urlsplit

import pytest
from axe_playwright_python.sync_playwright import Axe
from playwright.sync_api import Browser, Page, Request, Route, sync_playwright
from pypdf import PdfReader

from api_tests.conftest import Server

CHROMIUM = shutil.which("chromium")
pytestmark = pytest.mark.skipif(
    CHROMIUM is None, reason="Debian's chromium is not installed (apt-get install chromium)"
)

CHROMIUM_ARGS = [
    "--headless=new",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--no-first-run",
]
VIEWPORTS = {"desktop": (1280, 800), "tablet": (800, 1280), "phone": (390, 844)}
TIMEOUT_MS = 15_000
ARTEFACTS = Path(os.environ.get("CRANE_ARTEFACTS_DIR", tempfile.gettempdir())) / "crane-page"
STALE = "Out of date — recalculate"


@pytest.fixture(scope="module")
def browser() -> Iterator[Browser]:
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS, timeout=TIMEOUT_MS)
        try:
            yield b
        finally:
            b.close()


class Tab:
    """One page at one viewport, with every request it made."""

    def __init__(self, browser: Browser, server: Server, size: tuple[int, int], locale: str):
        self.base = server.base_url
        self.context = browser.new_context(
            viewport={"width": size[0], "height": size[1]}, locale=locale, has_touch=size[0] < 500
        )
        self.context.set_default_timeout(TIMEOUT_MS)
        self.requests: list[str] = []
        self.errors: list[str] = []
        self.page: Page = self.context.new_page()
        self.page.on("request", lambda r: self.requests.append(r.url))
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))

    def open(self) -> Page:
        self.page.goto(self.base + "/")
        self.page.wait_for_selector("#gclass option[value='stiff clay']", state="attached")
        return self.page

    def calculate(self, key: str = "Enter", field: str = "#radius") -> dict[str, Any]:
        """Submit (Enter in ``field`` or a click on Calculate); the request body sent."""
        with self.page.expect_request("**/v1/max-load") as sent:
            if key == "click":
                self.page.click("#go")
            else:
                self.page.press(field, key)
        body: dict[str, Any] = json.loads(sent.value.post_data or "{}")
        self.page.wait_for_function("!document.querySelector('#out').hasAttribute('aria-busy')")
        return body

    def off_host(self) -> list[str]:
        host = urlsplit(self.base).netloc
        return [u for u in self.requests if not u.startswith(("data:", "about:"))
                and urlsplit(u).netloc != host]  # fmt: skip


@pytest.fixture
def tab(browser: Browser, server: Server) -> Iterator[Tab]:
    t = Tab(browser, server, VIEWPORTS["phone"], "en-GB")
    try:
        yield t
        assert t.off_host() == [], "requests left the host"
        assert t.errors == [], "JavaScript errors on the page"
    finally:
        t.context.close()


def make_tab(browser: Browser, server: Server, size: tuple[int, int], locale: str = "en-GB") -> Tab:
    return Tab(browser, server, size, locale)


def text(page: Page, selector: str) -> str:
    return page.inner_text(selector).strip()


def ring_colours(page: Page) -> list[str]:
    """The stroke of the marker ring of S0, S1, ... in the top view (#b00020: it governs)."""
    return list(
        page.eval_on_selector_all("#view circle.sup", "cs => cs.map(c => c.getAttribute('stroke'))")
    )


def field_error(page: Page, field: str) -> str:
    """The error message tied to ``field`` by aria-describedby, which must sit right after it."""
    info = page.evaluate(
        """(sel) => {
          const el = document.querySelector(sel);
          const ids = (el.getAttribute('aria-describedby') || '').split(/\\s+/).filter(Boolean);
          const errs = ids.map((id) => document.getElementById(id))
            .filter((e) => e && e.className === 'err');
          return { invalid: el.getAttribute('aria-invalid'), n: errs.length,
                   text: errs.length ? errs[0].textContent : '',
                   next: errs.length ? el.nextElementSibling === errs[0] : false,
                   visible: errs.length ? errs[0].getBoundingClientRect().height > 0 : false };
        }""",
        field,
    )
    assert info["invalid"] == "true", f"{field} not marked aria-invalid: {info}"
    assert info["n"] == 1 and info["next"] and info["visible"], f"no error next to {field}: {info}"
    return str(info["text"])


def in_viewport(page: Page, selector: str) -> bool:
    return bool(
        page.evaluate(
            """(sel) => { const r = document.querySelector(sel).getBoundingClientRect();
                          return r.top >= 0 && r.top < window.innerHeight && r.height > 0; }""",
            selector,
        )
    )


# --- input as people type it ---------------------------------------------------------------


@pytest.mark.parametrize("locale", ["en-GB", "de-DE", "en-US"])
def test_decimal_comma_is_sent_as_the_number_typed(
    browser: Browser, server: Server, locale: str
) -> None:
    t = make_tab(browser, server, VIEWPORTS["tablet"], locale)
    try:
        page = t.open()
        page.fill("#radius", "8,5")
        page.fill("#amount", "12,5")
        page.fill("#matside", "1,2")
        body = t.calculate()
        assert body["radius_m"] == 8.5
        assert body["operation"] == {"type": "slewing", "angle_deg": 12.5}
        assert body["ground"]["mat_area_m2"] == 1.44  # 1.2 m x 1.2 m
        page.wait_for_selector("#big")
        echoed = text(page, "#for")
        if locale == "de-DE":  # the browser's language: the page answers in German
            assert "Ausladung 8,5 m" in echoed and "Drehen 12,5°" in echoed, echoed
            assert "Platten 1,2 m × 1,2 m (1,44\u00a0m²)" in echoed, echoed  # no break: m²
        else:
            assert "radius 8.5 m" in echoed and "slewing 12.5°" in echoed, echoed
            assert "mats 1.2 m × 1.2 m (1.44 m²)" in echoed, echoed
        assert t.off_host() == [] and t.errors == []
    finally:
        t.context.close()


@pytest.mark.parametrize(
    ("field", "typed", "words"),
    [
        ("#radius", "1,234.5", "one decimal mark"),
        ("#radius", "1.234,5", "one decimal mark"),
        ("#boom", "14 m", "Enter a number"),
        ("#radius", "", "Enter the radius"),
        ("#matside", "1.000,5", "one decimal mark"),
        ("#matside", "0,2", "Mat side must be between 0.23 and 3 m"),
        ("#matside", "", "Enter the mat side length"),
    ],
)
def test_malformed_or_ambiguous_number_is_refused_next_to_its_field(
    tab: Tab, field: str, typed: str, words: str
) -> None:
    page = tab.open()
    page.fill(field, typed)
    page.press(field, "Enter")
    assert words in field_error(page, field)
    assert not any("/v1/max-load" in u for u in tab.requests), "sent although refused"
    assert page.evaluate("document.activeElement.id") == field[1:]


def test_ambiguous_thousands_in_kg_is_refused(tab: Tab) -> None:
    page = tab.open()
    page.click("#unit")  # loads in kg: "1.500" kg could be 1.5 or 1500
    assert "(kg)" in text(page, "#planned-l")
    page.fill("#planned", "1.500")
    page.press("#planned", "Enter")
    assert "could mean 1.5 or 1500" in field_error(page, "#planned")


def test_out_of_range_radius_gets_a_plain_message_next_to_the_field(tab: Tab) -> None:
    page = tab.open()
    page.fill("#radius", "40")
    tab.calculate()
    assert field_error(page, "#radius") == "Radius must be between 2.5 and 30 m."
    assert page.evaluate("document.activeElement.id") == "radius"
    assert in_viewport(page, "#radius-err")
    page.fill("#radius", "9")  # corrected: the message goes with the next answer
    tab.calculate()
    assert page.get_attribute("#radius", "aria-invalid") is None
    assert page.query_selector("#radius-err") is None


def test_speed_error_names_the_range_in_the_units_of_the_field(tab: Tab) -> None:
    page = tab.open()
    page.fill("#speed", "5")
    tab.calculate()
    message = field_error(page, "#speed")
    assert message == "Speed must be more than 0 and at most 1 rad/s.", message


# --- the answer at a glance ----------------------------------------------------------------


def test_enter_submits_and_the_answer_gets_focus_on_a_phone(tab: Tab) -> None:
    page = tab.open()
    assert page.query_selector("form #go[type=submit]") is not None
    assert len(page.query_selector_all("h1")) == 1
    assert not in_viewport(page, "#out-h")  # below the fold before the answer
    tab.calculate("Enter", "#amount")
    page.wait_for_selector("#big")
    assert page.evaluate("document.activeElement.id") == "out-h"
    assert in_viewport(page, "#out-h") and in_viewport(page, "#big")


def test_lift_off_answer_in_plain_words_with_one_number(tab: Tab) -> None:
    page = tab.open()
    with page.expect_response("**/v1/max-load") as response:
        body = tab.calculate()
    assert body["ground"] == {"ground_class": "stiff clay", "mat_area_m2": 1.0}  # the default
    answer = response.value.json()
    assert answer["limit"] == "lift-off"
    n = int(answer["governing_support"][1])
    position = answer["governing_support_position"]
    assert text(page, "#gov") == f"Limited by outrigger lift-off at the {position} pad (S{n})"
    big = text(page, "#big")
    assert re.fullmatch(r"\d+\.\d\d t", big), big
    assert float(big[:-2]) <= answer["max_load_kg"] / 1000 < float(big[:-2]) + 0.01  # rounded down
    page.click("#evidence summary")
    evidence = text(page, "#evidence")
    assert f"{big} kept every pad on the ground" in evidence
    # the load that lifted is rounded up: never shown as the same number as the load that held
    upper_t = math.ceil(answer["bracket_kg"][1] / 10) / 100
    assert f"{upper_t:.2f} t lifted the {position} pad (S{n}) off" in evidence
    assert "Simulations" not in evidence and "iterations" not in evidence
    assert "kN" in (page.get_attribute("#pads td", "data-l") or "")  # above each figure on a phone
    # the top view highlights the governing pad
    rings = ring_colours(page)
    assert rings[n] == "#b00020" and rings.count("#b00020") == 1, rings
    page.click("#unit")
    assert text(page, "#big") == f"{int(answer['max_load_kg']):,} kg"
    assert f"{int(answer['max_load_kg']):,} kg kept every pad" in text(page, "#evidence")


def test_capacity_answer_names_no_support(tab: Tab) -> None:
    page = tab.open()
    page.select_option("#gclass", "hard rock")
    page.select_option("#op", "static")
    page.fill("#radius", "2,8")  # the strength table allows more than 16 t only this close in
    page.fill("#boom", "8,5")
    with page.expect_response("**/v1/max-load") as response:
        tab.calculate()
    assert response.value.json()["limit"] == "capacity"
    page.wait_for_selector("#big")
    assert text(page, "#gov") == "Limited by the crane capacity (16.00 t)"
    whole = text(page, "#out")
    assert "Governing" not in whole and not re.search(r"Governing:\s*S\d", whole)
    assert "- -" not in whole and "– –" not in whole
    page.click("#evidence summary")
    assert "no heavier load was tried" in page.inner_text("#evidence")
    assert "#b00020" not in ring_colours(page)


def test_structure_answer_says_the_strength_limits_it(tab: Tab) -> None:
    page = tab.open()
    page.select_option("#gclass", "hard rock")
    page.select_option("#op", "static")
    page.fill("#radius", "3")
    page.fill("#boom", "9")
    with page.expect_response("**/v1/max-load") as response:
        tab.calculate()
    answer = response.value.json()
    assert answer["limit"] == "structure"
    page.wait_for_selector("#big")
    assert (
        text(page, "#gov") == "The crane's strength limits the load at this radius and boom length"
    )
    big = text(page, "#big")
    assert (
        float(big[:-2]) <= answer["static_limits"]["structural_kg"] / 1000 < float(big[:-2]) + 0.01
    )
    assert page.query_selector(".nolift") is None and page.query_selector("#mats-advice") is None
    assert "#b00020" not in ring_colours(page)  # no pad governs
    page.click("#evidence summary")
    evidence = text(page, "#evidence")
    assert f"Crane strength at this radius and boom\t{big}" in evidence, evidence
    assert "no heavier load was tried, as that is the crane's strength" in evidence


def test_stale_answer_is_labelled_on_change_and_while_calculating(tab: Tab) -> None:
    page = tab.open()
    tab.calculate()
    page.wait_for_selector("#big")
    assert page.is_hidden("#stale")
    page.fill("#boom", "15")  # any input
    assert page.is_visible("#stale") and text(page, "#stale") == STALE
    assert "stale" in (page.get_attribute("#out", "class") or "")
    tab.calculate()
    assert page.is_hidden("#stale") and "boom 15 m" in text(page, "#for")
    page.select_option("#op", "luffing")  # a select
    assert page.is_visible("#stale")
    tab.calculate()
    page.click("#cmode button[data-mode='four']")  # a toggle button
    assert page.is_visible("#stale")

    held: list[Route] = []
    page.route("**/v1/max-load", lambda route: held.append(route))  # hold the next answer
    page.fill("#boom", "14")
    page.press("#boom", "Enter")
    page.wait_for_function("document.querySelector('#out').hasAttribute('aria-busy')")
    assert text(page, "#stale").startswith(STALE)
    assert page.is_visible("#cancel") and page.is_disabled("#go")
    busy = page.evaluate(
        "(() => { const s = getComputedStyle(document.querySelector('#go'));"
        " return [s.color, s.backgroundColor, document.querySelector('#go').textContent]; })()"
    )
    assert busy[2] == "Calculating…" and _contrast(busy[0], busy[1]) >= 4.5, busy
    page.click("#cancel")  # AbortController: the fetch is abandoned, the page usable again
    page.wait_for_function("!document.querySelector('#out').hasAttribute('aria-busy')")
    assert "cancelled" in text(page, "#formerr").lower()
    assert text(page, "#stale") == STALE and page.is_enabled("#go")
    for route in held:
        with suppress(Exception):
            route.abort()
    page.unroute("**/v1/max-load")


def test_per_pad_values_keep_the_ground_class_for_the_bearing_check(tab: Tab) -> None:
    page = tab.open()
    page.select_option("#gclass", "soft clay")
    page.click("#cmode button[data-mode='four']")
    for i, value in enumerate(["30", "80", "80", "80"]):
        page.fill(f"#c{i}", value)
    with page.expect_response("**/v1/max-load") as response:
        body = tab.calculate("Enter", "#c2")
    assert body["ground"] == {
        "ground_class": "soft clay",
        "compressibility_mn_per_m3": [30, 80, 80, 80],
        "mat_area_m2": 1.0,
    }
    answer = response.value.json()
    assert answer["limit"] == "ground-bearing" and answer["max_load_kg"] > 0  # the class's 98 kPa
    n, position = int(answer["governing_support"][1]), answer["governing_support_position"]
    page.wait_for_selector("#big")
    assert text(page, "#gov") == (
        f"The ground under the {position} pad (S{n}) limits the load: at more, its pressure "
        "would exceed the allowable 98 kPa"
    )
    assert "Use mats of at least" in text(page, "#mats-advice")
    assert page.query_selector(".nolift") is None  # a load is permitted: no banner
    assert ring_colours(page)[n] == "#b00020"
    assert "soft clay (allowable 98 kPa), 30 / 80 / 80 / 80 MN/m³, mats 1 m × 1 m" in text(
        page, "#for"
    )
    page.click("#evidence summary")
    row = text(page, f"#evidence tr:has(th:text-is('S{n} {position}'))")
    assert f"{answer['pad_pressure_kpa'][n]:.0f} / 98 kPa" in row, row
    assert "pressed the ground under the" in text(page, "#evidence")


def test_unstable_answer_is_a_do_not_lift_banner(tab: Tab) -> None:
    def unstable(route: Route) -> None:
        answer = route.fetch().json()
        answer.update(max_load_kg=0.0, limit="unstable", bracket_kg=[0.0, 0.0])
        route.fulfill(json=answer)

    page = tab.open()
    page.route("**/v1/max-load", unstable)
    tab.calculate()
    page.wait_for_selector(".nolift")
    banner = page.query_selector(".nolift")
    assert banner is not None and banner.inner_text().strip() == "DO NOT LIFT"
    colours = page.evaluate(
        "(() => { const s = getComputedStyle(document.querySelector('.nolift'));"
        " return [s.backgroundColor, s.fontSize]; })()"
    )
    assert colours[0] == "rgb(176, 0, 32)" and float(colours[1][:-2]) >= 28, colours
    assert "Unstable" in text(page, "#gov")


def test_planned_load_utilisation(tab: Tab) -> None:
    page = tab.open()
    with page.expect_response("**/v1/max-load") as response:
        tab.calculate()
    permitted_t = response.value.json()["max_load_kg"] / 1000
    page.fill("#planned", f"{permitted_t / 2:.3f}".replace(".", ","))
    assert re.search(r"(49|50) % of the permitted load", text(page, "#util"))
    assert page.is_hidden("#stale")  # it aims only the mat advice: a lift-off answer stands
    page.fill("#planned", f"{permitted_t * 1.2:.2f}")
    assert "DO NOT LIFT this load" in text(page, "#util")
    page.fill("#planned", "1,5")
    assert tab.calculate()["planned_load_kg"] == 1500  # sent in kg
    page.click("#unit")
    page.fill("#planned", "1200")
    assert tab.calculate()["planned_load_kg"] == 1200


# --- the ground bearing, mats and the other limits ---------------------------------------


def test_mats_are_sent_as_the_area_of_the_square_typed(tab: Tab) -> None:
    page = tab.open()
    assert "square mat" in text(page, "label[for=matside]")  # the label says what to type
    page.fill("#matside", "1,5")
    assert tab.calculate()["ground"]["mat_area_m2"] == 2.25
    page.wait_for_selector("#big")
    assert "mats 1.5 m × 1.5 m (2.25 m²)" in text(page, "#for")
    page.select_option("#mats", "none")
    assert page.is_hidden("#matside") and page.is_visible("#stale")
    assert "mat_area_m2" not in tab.calculate()["ground"]
    page.select_option("#mats", "square")
    page.click("details summary")  # "More"
    page.select_option("#support", "tyres")  # mats are for outrigger pads only
    assert page.is_hidden("#mats")
    assert "mat_area_m2" not in tab.calculate()["ground"]


@pytest.mark.parametrize("name", ["tablet", "phone"])
def test_bare_pads_on_soft_ground_say_do_not_lift_and_advise_mats(
    browser: Browser, server: Server, name: str
) -> None:
    t = make_tab(browser, server, VIEWPORTS[name])
    try:
        page = t.open()
        page.select_option("#mats", "none")  # stiff clay (196 kPa) on bare 0.4 m pads
        page.fill("#planned", "2,0")
        with page.expect_response("**/v1/max-load") as response:
            body = t.calculate()
        assert body["planned_load_kg"] == 2000 and "mat_area_m2" not in body["ground"]
        answer = response.value.json()
        assert answer["limit"] == "ground-bearing" and answer["max_load_kg"] == 0
        page.wait_for_selector(".nolift")
        assert text(page, ".nolift") == "DO NOT LIFT" and text(page, "#big") == "0 — do not lift"
        need = answer["mat_area_needed_m2"]
        worst = need.index(max(need))
        side = math.ceil(math.sqrt(max(need)) * 10) / 10
        area = math.ceil(max(need) * 100) / 100
        assert text(page, "#gov") == (
            "The ground cannot bear the crane's own weight on bare pads: under the "
            f"{['front-left', 'rear-left', 'rear-right', 'front-right'][worst]} pad (S{worst}) "
            "the pressure exceeds the allowable 196 kPa even without a load"
        )
        advice = text(page, "#mats-advice")
        assert advice.startswith(
            f"Use mats of at least {area:.2f} m² ({side:.1f} m × {side:.1f} m) under every pad "
            "to bear the planned 2.00 t"
        ), advice
        assert page.is_visible("#mats-advice")
        assert text(page, "#util") == "Planned 2.00 t: no load is permitted here"
        assert "NaN" not in text(page, "#out") and page.query_selector("#around-btn") is None
        assert "ground bearing governs" not in text(page, "#out")  # the API's words, replaced
        page.click("#evidence summary")
        evidence = text(page, "#evidence")
        assert evidence.count("/ 196 kPa") == 4 and evidence.count("mat ≥") == 4, evidence
        assert "Even without a load a pad pressed the ground" in evidence
        ARTEFACTS.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(ARTEFACTS / f"ground-bearing-{name}-full.png"), full_page=True)
        assert _serious(page) == [] and page.evaluate(TARGETS_JS) == []
        page.fill("#planned", "2")  # the advice was for the planned load
        assert page.is_visible("#stale")
        # follow the advice: the planned load is then permitted
        page.select_option("#mats", "square")
        page.fill("#matside", f"{side:.1f}".replace(".", ","))
        with page.expect_response("**/v1/max-load") as again:
            assert t.calculate()["ground"]["mat_area_m2"] == pytest.approx(side * side)
        assert again.value.json()["max_load_kg"] >= 2000
        page.wait_for_selector("#big")
        assert page.query_selector(".nolift") is None
        assert t.off_host() == [] and t.errors == []
    finally:
        t.context.close()


@pytest.mark.parametrize(
    ("limit", "words"),
    [
        (
            "hoisting-factor",
            "Lifting the load off the ground limits it: the static lift-off load divided by the "
            "EN 13001 hoisting factor 1.15 for the jolt as the load leaves the ground",
        ),
        (
            "validated-range",
            "The model's validated range limits the load: at more, the simulation would leave "
            "the range the model was checked for",
        ),
    ],
)
def test_other_limits_in_plain_words(tab: Tab, limit: str, words: str) -> None:
    def answered(route: Route) -> None:  # the page's wording of a limit the default case lacks
        answer = route.fetch().json()
        answer.update(limit=limit, hoisting_factor_en13001_hc2=1.151)
        answer["bracket_kg"][1] = None
        route.fulfill(json=answer)

    page = tab.open()
    page.route("**/v1/max-load", answered)
    tab.calculate()
    page.wait_for_selector("#big")
    assert text(page, "#gov") == words
    assert page.query_selector(".nolift") is None and page.query_selector("#mats-advice") is None
    page.click("#evidence summary")
    assert "no heavier load was tried, as that is " in text(page, "#evidence")


# --- orientation ---------------------------------------------------------------------------


def test_top_view_labels_the_pads_and_draws_the_boom_at_the_start_angle(tab: Tab) -> None:
    page = tab.open()
    labels = page.eval_on_selector_all("#view text tspan", "ts => ts.map(t => t.textContent)")
    for n, position in enumerate(["front-left", "rear-left", "rear-right", "front-right"]):
        assert f"S{n} {position}" in labels
    pads = page.eval_on_selector_all(
        "#view circle.sup",
        "cs => cs.map(c => [+c.getAttribute('cx'), +c.getAttribute('cy')])",
    )
    assert pads[0][0] < 0 and pads[0][1] < 0  # S0 front-left: left, towards the front (top)
    assert pads[2][0] > 0 and pads[2][1] > 0  # S2 rear-right

    def boom_end() -> tuple[float, float]:
        end = page.eval_on_selector(
            "#boom-line", "l => [+l.getAttribute('x2'), +l.getAttribute('y2')]"
        )
        return float(end[0]), float(end[1])

    x, y = boom_end()
    assert abs(x) < 0.01 and y > 5  # 0 deg: over the rear (bottom)
    page.fill("#slew0", "90")
    x, y = boom_end()
    assert x > 5 and abs(y) < 0.01  # 90 deg: over the right side
    assert "slewing 120° anticlockwise" in (page.text_content("#view title") or "")
    page.select_option("#dir", "-1")
    assert "slewing 120° clockwise" in (page.text_content("#view title") or "")
    assert page.query_selector("#view polygon") is not None  # the arrow head


# --- accessibility, touch targets, nothing off the host --------------------------------------

TARGETS_JS = """() => [...document.querySelectorAll(
    'button, input, select, summary, a, [tabindex]:not([tabindex="-1"])')]
  .filter((e) => e.getClientRects().length && getComputedStyle(e).visibility !== 'hidden')
  .map((e) => { const r = e.getBoundingClientRect();
                const name = e.id || e.tagName + ':' + e.textContent.trim().slice(0, 20);
                return [name, r.width, r.height]; })
  .filter(([, w, h]) => w < 44 || h < 44)"""


def _luminance(rgb: tuple[float, ...]) -> float:
    c = [v / 255 for v in rgb[:3]]
    lin = [v / 12.92 if v <= 0.03928 else ((v + 0.055) / 1.055) ** 2.4 for v in c]
    return 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2]


def _contrast(a: str, b: str) -> float:
    la, lb = (_luminance(tuple(float(v) for v in re.findall(r"[\d.]+", c))) for c in (a, b))
    return (max(la, lb) + 0.05) / (min(la, lb) + 0.05)


def _serious(page: Page) -> list[str]:
    results = Axe().run(page)
    return [
        f"{v['id']} ({v['impact']}): {[n['target'] for n in v['nodes']]}"
        for v in results.response["violations"]
        if v["impact"] in ("serious", "critical")
    ]


@pytest.mark.parametrize("name", list(VIEWPORTS))
def test_axe_touch_targets_and_screenshots(browser: Browser, server: Server, name: str) -> None:
    t = make_tab(browser, server, VIEWPORTS[name])
    try:
        page = t.open()
        found = {"empty": _serious(page)}
        page.fill("#radius", "40")
        page.click("#go")
        page.wait_for_selector("#radius-err")
        found["error"] = _serious(page)
        page.fill("#radius", "9")
        t.calculate("click")
        page.wait_for_selector("#big")
        page.click("#evidence summary")
        page.click("details summary")  # "More" open as well
        found["answer"] = _serious(page)
        assert page.evaluate(TARGETS_JS) == []
        page.fill("#boom", "15")
        found["stale"] = _serious(page)
        assert {k: v for k, v in found.items() if v} == {}
        ARTEFACTS.mkdir(parents=True, exist_ok=True)
        page.fill("#boom", "14")
        t.calculate()
        page.wait_for_selector("#big")
        page.screenshot(path=str(ARTEFACTS / f"answer-{name}.png"))
        page.screenshot(path=str(ARTEFACTS / f"answer-{name}-full.png"), full_page=True)
        assert t.off_host() == [] and t.errors == []
        assert any(u.endswith("/v1/ground-classes") for u in t.requests)
    finally:
        t.context.close()


def test_keyboard_focus_ring_is_visible(tab: Tab) -> None:
    page = tab.open()
    for _ in range(3):
        page.keyboard.press("Tab")
        ring = page.evaluate(
            """() => { const s = getComputedStyle(document.activeElement);
                       return [document.activeElement.id, s.outlineStyle, s.outlineWidth,
                               s.outlineColor]; }"""
        )
        assert ring[1] != "none" and float(ring[2][:-2]) >= 3, ring
        assert _contrast(ring[3], "rgb(255, 255, 255)") >= 3, ring


def test_no_request_leaves_the_host(tab: Tab) -> None:
    seen: list[Request] = []
    tab.page.on("request", seen.append)
    page = tab.open()
    tab.calculate()
    page.click("#evidence summary")
    page.click("#unit")
    urls = [r.url for r in seen]
    assert urls and all(urlsplit(u).hostname == "127.0.0.1" for u in urls), urls


# --- capacity around the crane, the evidence plot, the printed lift plan ----------------------


def _bounded_around(route: Route) -> None:
    """The page's capacity-around request, made cheap for the test server's 10 s limit:
    nominal parameters and 90 deg motion steps (the drawing is what is tested here)."""
    body = json.loads(route.request.post_data or "{}")
    route.continue_(post_data=json.dumps({**body, "envelope": False, "motion_step_deg": 90}))


def _answer_with_band(t: Tab) -> tuple[dict[str, Any], dict[str, Any]]:
    page = t.page
    page.select_option("#gclass", "hard rock")  # lift-off governs, not the ground bearing
    page.route("**/v1/capacity-around", _bounded_around)
    with page.expect_response("**/v1/max-load") as first:
        t.calculate()
    page.wait_for_selector("#big")
    assert page.query_selector("#band-motion") is None  # on request only: it costs seconds
    with page.expect_response("**/v1/capacity-around", timeout=30_000) as second:
        page.click("#around-btn")
    page.wait_for_selector("#band-motion")
    return first.value.json(), second.value.json()


def _radius(point: str) -> float:
    x, y = (float(v) for v in point.split(","))
    return float((x * x + y * y) ** 0.5)


@pytest.mark.parametrize("name", ["tablet", "phone"])
def test_capacity_band_envelope_and_evidence_plot(
    browser: Browser, server: Server, name: str
) -> None:
    t = make_tab(browser, server, VIEWPORTS[name])
    try:
        page = t.open()
        answer, around = _answer_with_band(t)
        band = around["motion_band"]
        points = (page.get_attribute("#band-motion", "points") or "").split()
        assert len(points) == len(band) and len(band) >= 36
        radii = [_radius(p) for p in points]
        loads = [p["max_load_kg"] for p in band]
        top = max(min(p["max_load_kg"], around["capacity_kg"]) for p in around["static_hold"])
        r0, r1 = (float(page.get_attribute("#band-motion", f"data-r{i}") or "nan") for i in (0, 1))
        assert 0 < r0 < r1
        for r, kg in zip(radii, loads, strict=True):  # distance from the centre = permitted load
            assert (r - r0) / (r1 - r0) * top == pytest.approx(min(kg, top), abs=0.002 * top)
        static = (page.get_attribute("#band-static", "points") or "").split()
        assert len(static) == len(around["static_hold"])
        lowest = min(band, key=lambda p: p["max_load_kg"])
        words = text(page, "#around")
        low_t = math.floor(lowest["max_load_kg"] / 10) / 100
        assert f"Planned motion: lowest {low_t:.2f} t" in words
        assert "over the rear" in words and "front" in words and "Static hold: lowest" in words
        gov = int(answer["governing_support"][1])
        assert ring_colours(page)[gov] == "#b00020"
        # the envelope beside the answer, and in the evidence
        nominal = answer["nominal_max_load_kg"]
        assert nominal is not None and "Nominal parameters: " in text(page, "#env")
        cost = (1 - answer["max_load_kg"] / nominal) * 100
        assert (f"costs {cost:.1f} %" if cost > 0.05 else "costs nothing") in text(page, "#env")
        page.click("#evidence summary")
        evidence = text(page, "#evidence")
        assert answer["governing_case"]["label"] in evidence
        assert "held (bound, kN)" in (page.text_content("#pads") or "")  # its column's name
        # the time history, one tap away, from this host
        with page.expect_response("**/v1/simulate/plot?format=svg*") as plot:
            page.click("#plot-btn")
        assert plot.value.ok
        sent = json.loads(plot.value.request.post_data or "{}")  # the governing simulation
        case = answer["governing_case"]
        assert sent["parameters"] == case["parameters"] and sent["load_kg"] == answer["max_load_kg"]
        assert sent["ground"]["compressibility_mn_per_m3"] == case["compressibility_mn_per_m3"]
        page.wait_for_selector("#plot svg")
        assert "in the uncertainty case that governs" in text(page, "#plot")
        box = page.evaluate("""() => { const s = document.querySelector('#plot svg'),
            r = s.getBoundingClientRect(), v = s.viewBox.baseVal;
            return [r.width, r.height, v.width, v.height, s.getAttribute('lang')]; }""")
        assert box[1] > 100 and box[4] == "en"  # its lettering is the core's English
        # as high as its content at the width it gets: no empty band above or below it
        assert box[1] / box[0] == pytest.approx(box[3] / box[2], rel=0.02), box
        ARTEFACTS.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(ARTEFACTS / f"around-{name}-full.png"), full_page=True)
        assert _serious(page) == []
        assert page.evaluate(TARGETS_JS) == []
        assert t.off_host() == [] and t.errors == []
    finally:
        t.context.close()


def test_printed_lift_plan_is_one_page_with_every_limit(browser: Browser, server: Server) -> None:
    t = make_tab(browser, server, VIEWPORTS["tablet"])
    try:
        page = t.open()
        page.fill("#job", "Job 4711 roof units")
        page.fill("#site", "Harbour Road 12")
        answer, around = _answer_with_band(t)
        assert page.is_hidden("#stale")  # job and site are printed, not calculated
        page.emulate_media(media="print")
        page.screenshot(path=str(ARTEFACTS / "lift-plan-print.png"), full_page=True)
        pdf = page.pdf(format="A4", print_background=True)
        ARTEFACTS.mkdir(parents=True, exist_ok=True)
        (ARTEFACTS / "lift-plan.pdf").write_bytes(pdf)
        reader = PdfReader(io.BytesIO(pdf))
        assert len(reader.pages) == 1
        raw = unicodedata.normalize("NFKC", reader.pages[0].extract_text() or "")  # ligatures
        plan = " ".join(raw.split())
        limits = answer["static_limits"]

        def t_(kg: float) -> str:
            return f"{math.floor(kg / 10) / 100:,.2f} t"

        expected = [
            "Lift plan", "Job 4711 roof units", "Harbour Road 12",
            f"Date: {datetime.now(UTC):%Y-%m-%d}", "ad16-class",
            t_(answer["max_load_kg"]), "Limited by outrigger lift-off",
            "radius 9 m", "boom 14 m", "slewing 120°",
            "Static lift-off", t_(limits["lift_off_kg"]),
            "Static tipping", t_(limits["tipping_kg"]),
            "ASME B30.5", t_(limits["rated_asme_kg"]), "Crane capacity", "16.00 t",
            "Nominal parameters", answer["governing_case"]["label"][:20],
            "Capacity around the crane", "Static hold: lowest",
            t_(around["static_minimum"]["max_load_kg"]),
            "kept every pad on the ground", answer["versions"]["parameter_set_version"],
        ]  # fmt: skip
        if answer.get("advice_id"):
            expected.append(answer["advice_id"])
        missing = [e for e in expected if e not in plan]
        assert missing == [], (missing, plan)
        assert "Calculate" not in plan and "Print the lift plan" not in plan
    finally:
        t.context.close()
