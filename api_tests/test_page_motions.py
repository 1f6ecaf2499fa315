"""Drive timing and the second of two motions performed together (chromium through Playwright):
the second motion's speed, ramp and start time, and the first motion's ramp and start, are sent
in the API's operation items; values the API refuses come back as plain words next to their own
field (English and German)."""

from __future__ import annotations

from playwright.sync_api import Browser, Page

from api_tests import test_page_harness
from api_tests.conftest import Server
from api_tests.test_page_harness import (
    VIEWPORTS,
    Tab,
    _serious,
    field_error,
    make_tab,
    text,
)

browser = test_page_harness.browser  # its fixture: one chromium for this module
pytestmark = test_page_harness.pytestmark  # skipped without Debian's chromium


def _second_luffing(page: Page) -> None:
    page.click("#adv summary")
    page.check("#op2-on")
    page.select_option("#op2", "luffing")
    page.fill("#amount2", "7,5")
    page.select_option("#dir2", "1")


def test_second_motion_speed_ramp_and_start_are_sent(browser: Browser, server: Server) -> None:
    t: Tab = make_tab(browser, server, VIEWPORTS["phone"])
    try:
        page = t.open()
        # a measured ground (the form's 50 MN/m3): 10 cases, not the class range's 340
        page.click("#cmode button[data-mode='one']")
        assert page.is_hidden("#speed2") and page.is_hidden("#ramp2")  # out of the way
        _second_luffing(page)
        assert text(page, "label[for=speed2]") == "Speed (rad/s)"
        page.fill("#ramp", "1,5")
        page.fill("#start", "0")
        page.fill("#speed2", "0,04")
        page.fill("#ramp2", "2,5")
        page.fill("#start2", "3")
        with page.expect_response("**/v1/max-load") as response:
            body = t.calculate("Enter", "#start2")
        assert body["operation"] == [
            {"type": "slewing", "angle_deg": 120, "ramp_s": 1.5, "start_s": 0},
            {"type": "luffing", "angle_deg": 7.5, "speed_rad_per_s": 0.04, "ramp_s": 2.5,
             "start_s": 3},
        ]  # fmt: skip
        assert response.value.ok, response.value.text()
        second = response.value.json()["inputs"]["operations"][1]
        assert (second["speed_rad_per_s"], second["ramp_s"], second["start_s"]) == (0.04, 2.5, 3)
        page.wait_for_selector("#big")
        echoed = text(page, "#for")
        assert "luffing 7.5° raise at 0.04 rad/s, ramp 2.5 s, starting after 3 s" in echoed, echoed
        assert "slewing 120° anticlockwise, ramp 1.5 s +" in echoed, echoed
        # left empty: nothing sent, the crane's defaults
        for field in ("#ramp", "#start", "#speed2", "#ramp2", "#start2"):
            page.fill(field, "")
        body = t.calculate()
        assert body["operation"] == [
            {"type": "slewing", "angle_deg": 120},
            {"type": "luffing", "angle_deg": 7.5},
        ]
        assert _serious(page) == []
        assert t.off_host() == [] and t.errors == []
    finally:
        t.context.close()


def test_bad_timing_is_refused_next_to_its_field(browser: Browser, server: Server) -> None:
    t = make_tab(browser, server, VIEWPORTS["phone"])
    try:
        page = t.open()
        _second_luffing(page)
        page.fill("#ramp2", "0")
        page.fill("#start2", "200")
        page.fill("#ramp", "40")
        t.calculate("Enter", "#ramp2")  # the API's schema refuses all three at once
        assert (
            field_error(page, "#ramp2")
            == "Ramp time of the second motion must be between 0.1 and 30 s."
        )
        assert (
            field_error(page, "#start2")
            == "Start time of the second motion must be between 0 and 120 s."
        )
        assert field_error(page, "#ramp") == "Ramp time must be between 0.1 and 30 s."
        assert page.is_hidden("#big") or page.query_selector("#big") is None
        page.fill("#ramp2", "2")
        page.fill("#start2", "1")
        page.fill("#ramp", "")
        page.fill("#speed2", "0,5")  # over the luffing drive's 0.06 rad/s (GET /v1/cranes/{id})
        t.calculate("Enter", "#speed2")
        said = field_error(page, "#speed2")
        assert said == "Speed of the second motion must be more than 0 and at most 0.06 rad/s.", (
            said
        )
        assert page.evaluate("document.activeElement.id") == "speed2"  # focus on the first error
        page.fill("#speed2", "schnell")  # not a number: refused here, nothing sent
        page.press("#speed2", "Enter")
        assert field_error(page, "#speed2").startswith("Enter a number")
        assert _serious(page) == []
        assert t.off_host() == [] and t.errors == []
    finally:
        t.context.close()


def test_bad_timing_in_german(browser: Browser, server: Server) -> None:
    t = make_tab(browser, server, VIEWPORTS["tablet"], "de-DE")
    try:
        page = t.open()
        _second_luffing(page)
        page.fill("#start2", "200")
        t.calculate("Enter", "#start2")
        said = field_error(page, "#start2")
        assert said == "Beginn der zweiten Bewegung muss zwischen 0 und 120 s liegen.", said
        assert t.errors == []
    finally:
        t.context.close()
