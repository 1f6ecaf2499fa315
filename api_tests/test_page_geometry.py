"""The tablet page's top view drawn from the crane's parameter set (GET /v1/cranes/{id}), and two
motions at once from the "advanced" disclosure sent in the API's list-of-operations form
(chromium through Playwright)."""

from __future__ import annotations

from typing import Any

import httpx
import pytest
from playwright.sync_api import Browser, Page, Route

from api_tests import test_page_harness
from api_tests.conftest import Server
from api_tests.test_page_harness import (
    ARTEFACTS,
    VIEWPORTS,
    _serious,
    make_tab,
    text,
)

browser = test_page_harness.browser  # its fixture: one chromium for this module
pytestmark = test_page_harness.pytestmark  # skipped without Debian's chromium

CHANGED = {  # a crane with other outrigger positions than the shipped one, m
    "outrigger_front_distance_m": 4.1,
    "outrigger_rear_distance_m": 2.7,
    "outrigger_front_track_m": 5.6,
    "outrigger_rear_track_m": 5.2,
    "outrigger_pad_diameter_m": 0.5,
    "boom_foot_behind_axis_m": 1.3,
}


def _pads(page: Page) -> list[float]:
    """x, y of S0, then S1, ... as drawn, m."""
    return list(
        page.eval_on_selector_all(
            "#view circle.sup",
            "cs => cs.flatMap(c => [+c.getAttribute('cx'), +c.getAttribute('cy')])",
        )
    )


def _expected(p: dict[str, float], kind: str) -> list[float]:
    fd, rd = p[f"{kind}_front_distance_m"], p[f"{kind}_rear_distance_m"]
    ft, rt = p[f"{kind}_front_track_m"], p[f"{kind}_rear_track_m"]
    return [-ft / 2, -fd, -rt / 2, rd, rt / 2, rd, ft / 2, -fd]  # S0-S3, front at the top


def _values(crane: dict[str, Any]) -> dict[str, float]:
    return {k: v["value"] for k, v in crane["parameters"].items()}


def test_pads_and_boom_foot_follow_the_api(
    browser: Browser, server: Server, client: httpx.Client
) -> None:
    shipped = _values(client.get("/v1/cranes/ad16-class").json())
    t = make_tab(browser, server, VIEWPORTS["tablet"])
    try:
        page = t.open()
        assert _pads(page) == pytest.approx(_expected(shipped, "outrigger"), abs=1e-3)
        page.click("details:not(#adv) summary")  # "More"
        page.select_option("#support", "tyres")
        assert _pads(page) == pytest.approx(_expected(shipped, "tyre"), abs=1e-3)
    finally:
        t.context.close()

    def changed(route: Route) -> None:
        crane = route.fetch().json()
        for key, value in CHANGED.items():
            crane["parameters"][key]["value"] = value
        route.fulfill(json=crane)

    t = make_tab(browser, server, VIEWPORTS["tablet"])
    try:
        t.page.route("**/v1/cranes/ad16-class", changed)
        page = t.open()
        drawn = _pads(page)
        assert drawn == pytest.approx(_expected({**shipped, **CHANGED}, "outrigger"), abs=1e-3)
        assert drawn != pytest.approx(_expected(shipped, "outrigger"), abs=1e-3)
        foot = page.eval_on_selector(
            "#boom-line", "l => [+l.getAttribute('x1'), +l.getAttribute('y1')]"
        )
        assert foot == pytest.approx([0, -1.3], abs=1e-3)  # behind the axis, boom over the rear
        weight = page.eval_on_selector(
            "#counterweight", "c => [+c.getAttribute('cx'), +c.getAttribute('cy')]"
        )
        behind = CHANGED["boom_foot_behind_axis_m"] + shipped["counterweight_behind_foot_m"]
        assert weight == pytest.approx([0, -behind], abs=1e-3)
        assert "bare 0.5 m pads" in page.eval_on_selector("#mats-none", "o => o.textContent")
        assert t.errors == []
    finally:
        t.context.close()


def test_no_geometry_no_invented_drawing(browser: Browser, server: Server) -> None:
    t = make_tab(browser, server, VIEWPORTS["phone"])
    try:
        t.page.route("**/v1/cranes/ad16-class", lambda r: r.fulfill(status=503, json={}))
        page = t.open()
        assert page.query_selector("#view svg") is None
        assert "geometry could not be loaded" in text(page, "#view")
    finally:
        t.context.close()


def test_two_motions_at_once_are_sent_as_a_list(browser: Browser, server: Server) -> None:
    t = make_tab(browser, server, VIEWPORTS["phone"])
    try:
        page = t.open()
        assert page.is_hidden("#op2") and page.is_hidden("#op2-on")  # out of the way
        body = t.calculate()
        assert body["operation"] == {"type": "slewing", "angle_deg": 120}  # one: an object
        page.click("#adv summary")
        page.check("#op2-on")
        assert page.is_visible("#op2") and page.is_visible("#stale")
        options = page.eval_on_selector_all("#op2 option", "os => os.map(o => o.value)")
        assert "slewing" not in options and "luffing" in options  # one per drive
        page.select_option("#op2", "luffing")
        page.fill("#amount2", "7,5")
        page.select_option("#dir2", "-1")
        with page.expect_response("**/v1/max-load") as response:
            body = t.calculate("Enter", "#amount2")
        assert body["operation"] == [
            {"type": "slewing", "angle_deg": 120},
            {"type": "luffing", "angle_deg": -7.5},
        ]
        answer = response.value.json()
        assert [o["type"] for o in answer["inputs"]["operations"]] == ["slewing", "luffing"]
        page.wait_for_selector("#big")
        assert "slewing 120° anticlockwise + luffing 7.5° lower" in text(page, "#for")
        assert text(page, "#big").endswith(" t")
        ARTEFACTS.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(ARTEFACTS / "two-motions-phone-full.png"), full_page=True)
        assert _serious(page) == []
        page.uncheck("#op2-on")
        assert t.calculate()["operation"] == {"type": "slewing", "angle_deg": 120}  # one again
        assert t.off_host() == [] and t.errors == []
    finally:
        t.context.close()


SCALE_JS = """() => {  // the drawing measured on screen: px per m from the scale bar, points in px
  const box = (e) => e.getBoundingClientRect();
  const c = (e) => { const r = box(e); return [r.x + r.width / 2, r.y + r.height / 2]; };
  const bar = document.querySelector('#scale-bar line').getBoundingClientRect();
  return { m: +document.querySelector('#scale-bar').dataset.m, px: bar.width,
           centre: c(document.querySelector('#centre')),
           rings: [...document.querySelectorAll('#view circle.sup')].map(c),
           pads: [...document.querySelectorAll('#view circle.pad')].map((e) => box(e).width),
           tyres: [...document.querySelectorAll('#view rect.tyre')].map((e) => {
             const r = e.getBoundingClientRect(); return r.width * r.height; }) };
}"""


def _measured(page: Page) -> tuple[list[float], float, dict[str, Any]]:
    """Support positions as drawn, in metres (x right, y to the rear), from the screen."""
    d = page.evaluate(SCALE_JS)
    per_m = d["px"] / d["m"]
    cx, cy = d["centre"]
    return [v for x, y in d["rings"] for v in ((x - cx) / per_m, (y - cy) / per_m)], per_m, d


def test_drawing_is_to_the_scale_of_the_api_numbers(
    browser: Browser, server: Server, client: httpx.Client
) -> None:
    shipped = _values(client.get("/v1/cranes/ad16-class").json())
    for size in ("tablet", "phone"):
        t = make_tab(browser, server, VIEWPORTS[size])
        try:
            t.page.route("**/v1/cranes/ad16-class", _changed)
            page = t.open()
            p = {**shipped, **CHANGED}
            at, per_m, d = _measured(page)
            assert per_m > 10  # px per m: a drawing, not a dot
            assert at == pytest.approx(_expected(p, "outrigger"), abs=0.05)  # on screen, m
            # pads to scale (their diameter), tyre patches of their contact area
            assert d["pads"] == pytest.approx([p["outrigger_pad_diameter_m"] * per_m] * 4, abs=1)
            front, rear = p["tyre_front_contact_area_m2"], p["tyre_rear_contact_area_m2"]
            areas = [a / per_m**2 for a in d["tyres"]]
            assert areas == pytest.approx([front, rear, rear, front], rel=0.1)
            # nothing the data does not give: no carrier body outline
            assert page.query_selector("#carrier") is None
            assert "not in the data" in text(page, "#view-note")
            page.click("details:not(#adv) summary")  # "More"
            page.select_option("#support", "tyres")
            at, per_m, _ = _measured(page)
            assert at == pytest.approx(_expected(p, "tyre"), abs=0.05)
            assert t.errors == []
        finally:
            t.context.close()


def _changed(route: Route) -> None:
    crane = route.fetch().json()
    for key, value in CHANGED.items():
        crane["parameters"][key]["value"] = value
    route.fulfill(json=crane)


LABEL_JS = """() => {
  const svg = document.getElementById('top-view'), label = document.getElementById('boom-label');
  const box = (e) => { const b = e.getBBox(); return [b.x, b.y, b.x + b.width, b.y + b.height]; };
  const vb = svg.viewBox.baseVal;
  const marks = 'circle.sup, .sup-label, #counterweight, #cw-label, #hook, #scale-bar, .edge-word';
  return {label: box(label), text: label.textContent,
    view: [vb.x, vb.y, vb.x + vb.width, vb.y + vb.height],
    marks: [...svg.querySelectorAll(marks)]
      .map((e) => [e.id || e.getAttribute('class'), ...box(e)])};
}"""


def _overlap(a: list[float], b: list[float]) -> float:
    """The area two boxes [x0, y0, x1, y1] share, m^2 of the drawing."""
    return max(0.0, min(a[2], b[2]) - max(a[0], b[0])) * max(0.0, min(a[3], b[3]) - max(a[1], b[1]))


@pytest.mark.parametrize("size", ["tablet", "phone"])
def test_the_boom_label_covers_no_pad_or_label(browser: Browser, server: Server, size: str) -> None:
    """The boom's label ("boom / hook at r m") as rendered covers no support ring or support
    label, the counterweight, the hook, the scale bar or FRONT / REAR, and stays inside the
    drawing, at short and long radii and around the slew (at 2.7 m over the rear it covered
    S2's ring and label)."""
    t = make_tab(browser, server, VIEWPORTS[size])
    try:
        page = t.open()
        for radius in ("2.7", "3.4", "4.5", "7", "12"):
            for slew0 in ("0", "30", "90", "150", "180", "225", "315"):
                page.fill("#radius", radius)
                page.fill("#slew0", slew0)
                page.dispatch_event("#slew0", "input")
                d = page.evaluate(LABEL_JS)
                assert radius in d["text"]
                where = f"radius {radius} m, slew {slew0} deg"
                covered = [m[0] for m in d["marks"] if _overlap(d["label"], m[1:]) > 1e-4]
                assert covered == [], f"{where}: the boom label covers {covered}"
                x0, y0, x1, y1 = d["label"]
                vx0, vy0, vx1, vy1 = d["view"]
                assert vx0 <= x0 and x1 <= vx1 and vy0 <= y0 and y1 <= vy1, where
        assert t.errors == []
    finally:
        t.context.close()
