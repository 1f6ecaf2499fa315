"""The tablet page in German (chromium through Playwright): every string from the German table
when the browser's language is German or the language switch says so; numbers in that locale
(decimal comma) both ways: "12,5" read as 12.5, the answer written with a decimal comma.
Screenshots of the German page at the three viewports; axe on it."""

from __future__ import annotations

import math
import re

from playwright.sync_api import Browser, Page

from api_tests import test_page_harness
from api_tests.conftest import Server
from api_tests.test_page_harness import (
    ARTEFACTS,
    TARGETS_JS,
    VIEWPORTS,
    _serious,
    field_error,
    make_tab,
    text,
)

browser = test_page_harness.browser  # its fixture: one chromium for this module
pytestmark = test_page_harness.pytestmark  # skipped without Debian's chromium

GERMAN_LABELS = {
    "label[for=radius]": "Ausladung (m)",
    "label[for=boom]": "Auslegerlänge (m)",
    "label[for=gclass]": "Bodenklasse",
    "label[for=support]": "Aufstellung",
    "label[for=mats]": "Lastverteilungsplatten unter den Abstütztellern",
    "#go": "Berechnen",
    "#out-h": "Zulässige Last",
    "#chart-h2": "Traglasttabelle",
    "#chart-form legend": "Ausladung (m)",
    "label[for=r-from]": "von",
    "h1": "Autokran: zulässige Last ohne Abheben der Abstützung",
}


def _german(page: Page) -> None:
    assert page.get_attribute("html", "lang") == "de"
    for selector, words in GERMAN_LABELS.items():  # text_content: some are in closed disclosures
        assert (page.text_content(selector) or "").strip() == words, selector
    assert page.eval_on_selector("#support option[value=outriggers]", "o => o.textContent") == (
        "Abstützung"
    )
    assert "kPa" in page.eval_on_selector("#gclass option[value='stiff clay']", "o => o.text")
    assert "steifer Ton" in page.eval_on_selector(
        "#gclass option[value='stiff clay']", "o => o.text"
    )


def _tonnes_de(kg: float) -> str:
    return f"{math.floor(kg / 10) / 100:.2f}".replace(".", ",") + " t"


def test_german_browser_gets_german_strings_and_decimal_commas(
    browser: Browser, server: Server
) -> None:
    t = make_tab(browser, server, VIEWPORTS["tablet"], "de-DE")
    try:
        page = t.open()
        _german(page)
        assert page.input_value("#matside") == "1,0"  # the default typed the German way
        page.fill("#radius", "12,5")
        page.fill("#boom", "16")
        with page.expect_response("**/v1/max-load") as response:
            body = t.calculate()
        assert body["radius_m"] == 12.5
        answer = response.value.json()
        page.wait_for_selector("#big")
        big = text(page, "#big")
        assert re.fullmatch(r"\d+,\d\d t", big), big
        assert big == _tonnes_de(answer["max_load_kg"])
        assert text(page, "#gov").startswith("Begrenzt durch Abheben der Abstützung – Stütze ")
        echoed = text(page, "#for")
        assert echoed.startswith("Für: Ausladung 12,5 m · Ausleger 16 m · auf Abstützung"), echoed
        assert "Drehen 120° gegen den Uhrzeigersinn" in echoed
        page.click("#evidence summary")
        evidence = text(page, "#evidence")
        assert "Tragfähigkeit des Krans\t16,00 t" in evidence, evidence
        assert "Nachweis" in evidence and "Statisches Kippen" in evidence
        page.click("#unit")
        assert re.fullmatch(r"\d{1,2}\.\d{3} kg|\d{1,3} kg", text(page, "#big"))  # 1.234 kg
        assert _serious(page) == [] and page.evaluate(TARGETS_JS) == []
        assert t.off_host() == [] and t.errors == []
    finally:
        t.context.close()


def test_german_errors_are_german_next_to_their_field(browser: Browser, server: Server) -> None:
    t = make_tab(browser, server, VIEWPORTS["phone"], "de-DE")
    try:
        page = t.open()
        page.fill("#radius", "40")
        t.calculate()
        assert field_error(page, "#radius") == "Ausladung muss zwischen 2,5 und 30 m liegen."
        page.fill("#radius", "1.234,5")
        page.press("#radius", "Enter")
        assert "Nur ein Dezimalzeichen" in field_error(page, "#radius")
        page.fill("#radius", "")
        page.press("#radius", "Enter")
        assert field_error(page, "#radius") == "Bitte Ausladung eingeben."
        assert _serious(page) == []
    finally:
        t.context.close()


def test_language_switch_changes_every_string_and_is_kept(browser: Browser, server: Server) -> None:
    t = make_tab(browser, server, VIEWPORTS["phone"], "en-GB")
    try:
        page = t.open()
        assert text(page, "label[for=radius]") == "Radius (m)"
        t.calculate()
        page.wait_for_selector("#big")
        english = text(page, "#big")
        page.select_option("#lang", "de")
        _german(page)
        assert text(page, "#big") == english.replace(".", ",")  # the answer on screen, re-worded
        assert text(page, "#gov").startswith("Begrenzt durch")
        assert page.is_hidden("#stale")  # the language is not an input
        page.reload()
        page.wait_for_selector("#gclass option[value='stiff clay']", state="attached")
        _german(page)  # kept on this tablet
        page.select_option("#lang", "en")
        assert text(page, "label[for=radius]") == "Radius (m)" and text(page, "#go") == "Calculate"
        assert page.get_attribute("html", "lang") == "en"
        assert t.errors == []
    finally:
        t.context.close()


def test_german_screenshots(browser: Browser, server: Server) -> None:
    for name, size in VIEWPORTS.items():
        t = make_tab(browser, server, size, "de-DE")
        try:
            page = t.open()
            t.calculate()
            page.wait_for_selector("#big")
            ARTEFACTS.mkdir(parents=True, exist_ok=True)
            page.screenshot(path=str(ARTEFACTS / f"german-{name}.png"))
            page.screenshot(path=str(ARTEFACTS / f"german-{name}-full.png"), full_page=True)
            assert _serious(page) == [] and page.evaluate(TARGETS_JS) == []
            assert t.off_host() == [] and t.errors == []
        finally:
            t.context.close()
