"""The German page shows no English of its own, and shows the API's free text as the API wrote it,
marked lang="en" (chromium through Playwright).

"English of its own": a word of the English string table that is in no German string. After an
answer with the evidence, the capacity band and the plot open, a refusal of a field, a busy
service, a chart with cells out of reach and a failed capacity-around request, every text node
and text attribute of the page outside a lang="en" element is searched for such words. The API's
free texts (warnings, refusal details, the case label, chart cell reasons) must each sit inside
a lang="en" element.
"""

from __future__ import annotations

import json
import re
from typing import Any

from playwright.sync_api import Browser, Page, Route

from api_tests import test_page_harness
from api_tests.conftest import Server
from api_tests.test_page_harness import (
    ARTEFACTS,
    VIEWPORTS,
    Tab,
    _bounded_around,
    _serious,
    field_error,
    make_tab,
    on_measured_rock,
    text,
)

browser = test_page_harness.browser  # its fixture: one chromium for this module
pytestmark = test_page_harness.pytestmark  # skipped without Debian's chromium

WORD = re.compile(r"[A-Za-zÄÖÜäöüß]{3,}")
WARNING = (
    "support S1 (rear-left) lifts off during the hold after the motion"  # as the core words it
)
REFUSAL = "Value error, the drive cannot follow this profile"
BUSY = "All compute workers are busy and 3 requests are waiting. Retry after 2 s."

NOT_EN_TEXT = """() => {  // [text, where] of every text node and text attribute outside lang=en
  const out = [], outside = (e) => (e.closest('[lang]') || document.documentElement).lang !== 'en';
  const walk = document.createTreeWalker(document.documentElement, NodeFilter.SHOW_TEXT);
  for (let n = walk.nextNode(); n; n = walk.nextNode()) {
    const e = n.parentElement;
    if (!e || ['SCRIPT', 'STYLE'].includes(e.tagName) || !outside(e)) continue;
    if (n.textContent.trim()) out.push([n.textContent, e.id || e.tagName]);
  }
  document.querySelectorAll('[title], [aria-label], [placeholder], [alt]').forEach((e) => {
    if (!outside(e)) return;
    for (const a of ['title', 'aria-label', 'placeholder', 'alt'])
      if (e.getAttribute(a)) out.push([e.getAttribute(a), (e.id || e.tagName) + '@' + a]);
  });
  return out;
}"""

IN_EN = """(said) => {  // for each text: is every element that shows it inside lang=en?
  const all = [...document.querySelectorAll('body *')].filter((e) =>
    [...e.childNodes].some((n) => n.nodeType === 3 && n.textContent.includes(said)));
  return all.length ? all.map((e) => (e.closest('[lang]') || {}).lang) : ['not shown'];
}"""


def _english_only(page: Page) -> set[str]:
    """Words of the English table that no German string has (lower case)."""
    tables = page.evaluate("() => window.CRANE_STRINGS")

    def words(table: dict[str, str]) -> set[str]:
        return {
            w.lower()
            for v in table.values()
            for w in WORD.findall(re.sub(r"\{\w+\}", " ", str(v)))
        }  # fmt: skip

    english = words(tables["en"]) - words(tables["de"])
    assert {"permitted", "clockwise", "wording", "refused"} <= english  # the check can fail
    return english


def _english_words(page: Page, english: set[str], ids: list[str]) -> list[tuple[str, str]]:
    found = []
    for said, where in page.evaluate(NOT_EN_TEXT):
        for api_id in ids:  # identifiers the API gives (crane id, versions): names, not words
            said = said.replace(api_id, " ")
        hits = [w for w in WORD.findall(said) if w.lower() in english]
        if hits:
            found.append((where, said.strip()[:120]))
    return found


def _in_lang_en(page: Page, said: str) -> None:
    where = page.evaluate(IN_EN, said)
    assert where and all(lang == "en" for lang in where), (said, where)


def _with_warning(route: Route) -> None:
    """The real answer, with one more warning of the core's (a sentence no table holds)."""
    answer: dict[str, Any] = route.fetch().json()
    answer["warnings"] = [*answer["warnings"], WARNING]
    route.fulfill(json=answer)


def test_german_page_has_no_english_of_its_own(browser: Browser, server: Server) -> None:
    t: Tab = make_tab(browser, server, VIEWPORTS["tablet"], "de-DE")
    try:
        page = t.open()
        english = _english_only(page)
        crane = page.evaluate("() => crane.id")
        on_measured_rock(page)
        page.route("**/v1/max-load", _with_warning)
        page.route("**/v1/capacity-around", _bounded_around)
        with page.expect_response("**/v1/max-load") as response:
            t.calculate()
        answer = response.value.json()
        page.wait_for_selector("#big")
        page.click("#around-btn")
        page.wait_for_selector("#band-motion")
        page.click("#evidence summary")
        page.click("#plot-btn")
        page.wait_for_selector("#plot svg")
        v = answer["versions"]
        ids = [crane, v["crane_id"], v["parameter_set_version"], v["code_version"]]
        ids += [answer.get("advice_id") or crane]
        assert _english_words(page, english, ids) == []
        _in_lang_en(page, WARNING)
        _in_lang_en(page, answer["governing_case"]["label"])
        assert page.get_attribute("#plot svg", "lang") == "en"
        assert "Wortlaut des Rechenkerns" in text(page, "#answer")  # the German label above it
        assert "Torsionssteifigkeit des Rahmens" in text(page, "#evidence")  # the case, composed
        ARTEFACTS.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(ARTEFACTS / "german-api-text-tablet-full.png"), full_page=True)
        assert _serious(page) == []

        # a refusal the page cannot word: the field named in German, the core's words in English
        page.unroute("**/v1/max-load")
        item = {"field": "body.operation[0].angle_deg", "value": 120, "message": REFUSAL,
                "allowed": "a profile the drive can follow"}  # fmt: skip
        page.route("**/v1/max-load", lambda r: r.fulfill(
            status=422, json={"error": "invalid_input", "detail": [item]}))  # fmt: skip
        t.calculate()
        said = field_error(page, "#amount")
        assert said.startswith("Drehwinkel: vom Dienst nicht angenommen."), said
        _in_lang_en(page, REFUSAL.removeprefix("Value error, "))
        assert _english_words(page, english, ids) == []
        # a busy service: said in German, its own detail in English
        page.unroute("**/v1/max-load")
        page.route("**/v1/max-load", lambda r: r.fulfill(
            status=503, json={"error": "busy", "detail": BUSY, "retry_after_s": 2}))  # fmt: skip
        t.calculate()
        assert "Der Dienst ist ausgelastet" in text(page, "#formerr")
        _in_lang_en(page, BUSY)
        assert _english_words(page, english, ids) == []
        page.unroute("**/v1/max-load")

        # a chart with cells out of reach: why, as the core says it, under the table
        page.fill("#r-from", "4")
        page.fill("#r-to", "30")
        page.fill("#r-step", "26")
        page.fill("#b-from", "10")
        page.fill("#b-to", "20")
        page.fill("#b-step", "10")
        with page.expect_response("**/v1/load-chart") as charted:
            page.click("#chart-go")
        chart = charted.value.json()
        cells = chart["cells"]
        ids.append(chart.get("advice_id") or crane)  # a random hex name: "fd", "bad"... no words
        page.wait_for_selector("#chart-table table")
        reasons = {c["error"] for c in cells if c["max_load_kg"] is None}
        assert reasons, cells  # 30 m is out of reach of the 10 m boom
        for reason in reasons:
            _in_lang_en(page, reason)
        assert _english_words(page, english, ids) == []
        assert _serious(page) == []
        assert t.off_host() == [] and t.errors == []
    finally:
        t.context.close()


def test_german_refusal_of_capacity_around_names_its_cause_in_german(
    browser: Browser, server: Server
) -> None:
    t = make_tab(browser, server, VIEWPORTS["phone"], "de-DE")
    try:
        page = t.open()
        english = _english_only(page)
        t.calculate()
        page.wait_for_selector("#big")
        page.route("**/v1/capacity-around", lambda r: r.fulfill(
            status=504, json={"error": "compute_timeout", "detail": BUSY}))  # fmt: skip
        page.click("#around-btn")
        page.wait_for_selector("#around:has-text('nicht verfügbar')")
        assert "zu lange" in text(page, "#around")
        _in_lang_en(page, BUSY)
        ids = [page.evaluate("() => crane.id")]
        assert _english_words(page, english, ids) == []
        assert json.loads(json.dumps(t.errors)) == []
    finally:
        t.context.close()
