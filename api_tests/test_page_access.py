"""Accessibility and serving (chromium through Playwright): axe with no serious or critical
violation, touch targets of at least 44 px and screenshots at 1280x800, 800x1280 and 390x844, a
visible keyboard focus ring, no request off the host."""

from __future__ import annotations

from urllib.parse import urlsplit

import pytest
from playwright.sync_api import Browser, Request

from api_tests import test_page_harness
from api_tests.conftest import Server
from api_tests.test_page_harness import (
    ARTEFACTS,
    TARGETS_JS,
    VIEWPORTS,
    Tab,
    _contrast,
    _serious,
    make_tab,
)

browser = test_page_harness.browser  # its fixtures: one chromium per module, a phone tab
tab = test_page_harness.tab
pytestmark = test_page_harness.pytestmark  # skipped without Debian's chromium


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
