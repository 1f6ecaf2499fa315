"""What the page's browser tests share: Debian's chromium driven by Playwright for Python, one
page at one viewport (``Tab``) with every request it made, and helpers that read the page as a
user sees it (text, the error tied to a field, touch targets, contrast, axe).

Against the real server (the session ``server`` fixture of conftest.py). The page's default
ground is stiff clay on 1 m x 1 m mats (lift-off governs); on bare pads that ground cannot bear
the crane's own weight (0 kg, ground bearing). Screenshots are written to $CRANE_ARTEFACTS_DIR
(default: the temp dir) /crane-page/. The browser is the system's (``apt-get install
chromium``); Playwright never downloads one here. No tests here: the test_page_*.py modules use
these.
"""

from __future__ import annotations

import json
import os
import re
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any
from urllib.parse import urlsplit

import pytest
from axe_playwright_python.sync_playwright import Axe
from playwright.sync_api import Browser, Page, Route, sync_playwright

from api_tests.conftest import Server
from api_tests.real_components import CHROMIUM, CHROMIUM_ARGS

pytestmark = pytest.mark.skipif(
    CHROMIUM is None, reason="Debian's chromium is not installed (apt-get install chromium)"
)

VIEWPORTS = {"desktop": (1280, 800), "tablet": (800, 1280), "phone": (390, 844)}
TIMEOUT_MS = 60_000  # a class alone is 340 cases a query (see conftest.server)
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


def on_measured_rock(page: Page) -> None:
    """Hard rock with a measured 200 MN/m3 at every pad: lift-off governs, not the ground
    bearing (1962 kPa). The class alone is refused: its range / 2 to x 2 reaches 471 MN/m3,
    beyond the validated range (model/ground.py)."""
    page.select_option("#gclass", "hard rock")
    page.click("#cmode button[data-mode='one']")
    page.fill("#c", "200")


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


def _bounded_around(route: Route) -> None:
    """The page's capacity-around request, made cheap for the test server's time limit:
    nominal parameters and 90 deg motion steps (the drawing is what is tested here)."""
    body = json.loads(route.request.post_data or "{}")
    route.continue_(post_data=json.dumps({**body, "envelope": False, "motion_step_deg": 90}))


def _answer_with_band(t: Tab) -> tuple[dict[str, Any], dict[str, Any]]:
    page = t.page
    on_measured_rock(page)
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
