"""The ground bearing, mats and the other limits, and the top view's orientation (chromium through
Playwright): mats sent as the area of the square typed, bare pads on soft ground (DO NOT LIFT,
mat advice), hoisting factor and validated range in plain words, pads labelled and the boom at
the start angle."""

from __future__ import annotations

import math

import pytest
from playwright.sync_api import Browser, Route

from api_tests import test_page_harness
from api_tests.conftest import Server
from api_tests.test_page_harness import (
    ARTEFACTS,
    TARGETS_JS,
    VIEWPORTS,
    Tab,
    _serious,
    make_tab,
    text,
)

browser = test_page_harness.browser  # its fixtures: one chromium per module, a phone tab
tab = test_page_harness.tab
pytestmark = test_page_harness.pytestmark  # skipped without Debian's chromium


# --- the ground bearing, mats and the other limits ---------------------------------------


def test_mats_are_sent_as_the_area_of_the_square_typed(tab: Tab) -> None:
    page = tab.open()
    page.click("#cmode button[data-mode='one']")  # a measured 50 MN/m3: 10 cases, not 340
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
        page.fill("#planned", "3,0")
        with page.expect_response("**/v1/max-load") as response:
            body = t.calculate()
        assert body["planned_load_kg"] == 3000 and "mat_area_m2" not in body["ground"]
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
        # stiff clay alone stands for 11.75-47 MN/m3: at the governing ground corner the
        # outriggers alone hold less than the planned 3 t, and the mats are sized for that
        bears = answer["mat_area_load_kg"]
        assert bears == answer["lift_off_only_max_load_kg"] < 3000
        advice = text(page, "#mats-advice")
        assert advice.startswith(
            f"Use mats of at least {area:.2f} m² ({side:.1f} m × {side:.1f} m) under every pad "
            f"to bear {math.floor(bears / 10) / 100:.2f} t, what the outriggers alone would hold "
            "(less than the planned 3.00 t)"
        ), advice
        assert page.is_visible("#mats-advice")
        assert text(page, "#util") == "Planned 3.00 t: no load is permitted here"
        assert "NaN" not in text(page, "#out") and page.query_selector("#around-btn") is None
        assert "ground bearing governs" not in text(page, "#out")  # the API's words, replaced
        page.click("#evidence summary")
        evidence = text(page, "#evidence")
        assert evidence.count("/ 196 kPa") == 4 and evidence.count("mat ≥") == 4, evidence
        # the statics decided it (the empty hook overloads a pad): said so, with the numbers
        assert "At the governing case no load was simulated: the statics alone" in evidence
        said = text(page, "#out")  # the core's words, as it wrote them
        assert "⚠ with an empty hook at slew angle" in said and "more than its ground bears" in said
        ARTEFACTS.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(ARTEFACTS / f"ground-bearing-{name}-full.png"), full_page=True)
        assert _serious(page) == [] and page.evaluate(TARGETS_JS) == []
        page.fill("#planned", "3")  # the advice was for the planned load
        assert page.is_visible("#stale")
        # follow the advice: the load the mats were sized for is then permitted
        page.select_option("#mats", "square")
        page.fill("#matside", f"{side:.1f}".replace(".", ","))
        with page.expect_response("**/v1/max-load") as again:
            assert t.calculate()["ground"]["mat_area_m2"] == pytest.approx(side * side)
        permitted = again.value.json()["max_load_kg"]
        assert permitted >= bears
        page.wait_for_selector("#big")
        # "do not lift" stands exactly when the planned 3 t is above what is now permitted
        assert (page.query_selector(".nolift") is None) == (permitted >= 3000)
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
            "reach",
            "The boom's reach limits the load: with more, the boom bends so far that even fully "
            "raised it does not reach this radius",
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
