"""The tablet page at / in a real browser (chromium through Playwright): input as people type it.
Decimal commas and points both read as typed, malformed or ambiguous numbers refused next to
their field, out-of-range values and speeds in plain words with the field's units."""

from __future__ import annotations

import pytest
from playwright.sync_api import Browser

from api_tests import test_page_harness
from api_tests.conftest import Server
from api_tests.test_page_harness import (
    VIEWPORTS,
    Tab,
    field_error,
    in_viewport,
    make_tab,
    text,
)

browser = test_page_harness.browser  # its fixtures: one chromium per module, a phone tab
tab = test_page_harness.tab
pytestmark = test_page_harness.pytestmark  # skipped without Debian's chromium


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


def test_a_class_alone_beyond_the_checked_range_asks_for_a_measured_value(tab: Tab) -> None:
    """Hard rock alone stands for 117.7-470.8 MN/m3 (its estimate / 2 to x 2), beyond the
    model's validated range: refused at the class, in the page's words, with what to do."""
    page = tab.open()
    page.select_option("#gclass", "hard rock")
    with page.expect_response("**/v1/max-load") as response:
        tab.calculate()
    assert response.value.status == 422
    words = field_error(page, "#gclass")
    assert "stands for 117.7–470.8 MN/m³, beyond what the model was checked for (10–250 MN/m³)" in (
        words
    ), words
    assert "One value" in words and "compressibility_mn_per_m3" not in words
    assert page.query_selector("#big") is None
