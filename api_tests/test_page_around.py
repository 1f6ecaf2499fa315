"""Capacity around the crane, the evidence plot and the printed lift plan (chromium through
Playwright): the polar band drawn from the answer (distance from the centre = permitted load),
the governing pad highlighted, the envelope beside the answer, the time history of the
governing simulation sized to its content, and the lift plan as a one-page PDF with every
limit and the advice record id."""

from __future__ import annotations

import io
import json
import math
import unicodedata
from datetime import UTC, datetime

import pytest
from playwright.sync_api import Browser
from pypdf import PdfReader

from api_tests import test_page_harness
from api_tests.conftest import Server
from api_tests.test_page_harness import (
    ARTEFACTS,
    TARGETS_JS,
    VIEWPORTS,
    _answer_with_band,
    _radius,
    _serious,
    make_tab,
    ring_colours,
    text,
)
from model.motion_band import CHECKED

browser = test_page_harness.browser  # its fixtures: one chromium per module, a phone tab
tab = test_page_harness.tab
pytestmark = test_page_harness.pytestmark  # skipped without Debian's chromium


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
        assert "over the rear" in words and "front" in words
        assert "Static lift-off (dashed; no motion, a limit, not a permitted load): lowest" in words
        # every corner of the band was simulated, and the note says how
        assert {p["source"] for p in band} <= {"sample", CHECKED}
        searches = len(around["motion"])
        checked = len(band) - searches
        assert sum(p["source"] == CHECKED for p in band) == checked > 0
        note = f"band ({len(band)} points: {searches} searched, {checked} checked at every "
        assert note in text(page, "#view")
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
        page.click("#plot-zoom")  # the core's lettering at about its own size, scrolled sideways
        assert page.get_attribute("#plot-zoom", "aria-pressed") == "true"
        big = page.evaluate("""() => { const s = document.querySelector('#plot svg'),
            r = s.getBoundingClientRect(), b = document.querySelector('#plot-box');
            return [r.width, r.height, b.scrollWidth > b.clientWidth]; }""")
        assert big[0] >= 700 and big[1] / big[0] == pytest.approx(box[3] / box[2], rel=0.02)
        assert big[2] == (VIEWPORTS[name][0] < 1000)  # wider than its box: it scrolls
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
            "Capacity around the crane", "Static lift-off (dashed; no motion",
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
