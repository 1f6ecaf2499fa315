"""The answer at a glance (chromium through Playwright): Enter submits and the answer gets focus
on a phone, the governing limit in plain words with one number (lift-off, capacity, structure),
a stale answer labelled the moment an input changes and while calculating, per-pad ground
values with the class's bearing check, DO NOT LIFT when unstable, the planned load's
utilisation."""

from __future__ import annotations

import math
import re
from contextlib import suppress

from playwright.sync_api import Route

from api_tests import test_page_harness
from api_tests.test_page_harness import (
    STALE,
    Tab,
    _contrast,
    in_viewport,
    on_measured_rock,
    ring_colours,
    text,
)

browser = test_page_harness.browser  # its fixtures: one chromium per module, a phone tab
tab = test_page_harness.tab
pytestmark = test_page_harness.pytestmark  # skipped without Debian's chromium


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
    # the class stands for its range, shown with its ends as they are (11.75, not 11.8)
    assert "stiff clay (allowable 196 kPa), 11.75–47 MN/m³" in text(page, "#out")
    assert "stiff clay — 196 kPa, 11.75–47 MN/m³" in text(page, "#gclass")
    n = int(answer["governing_support"][1])
    position = answer["governing_support_position"]
    assert text(page, "#gov") == f"Limited by outrigger lift-off at the {position} pad (S{n})"
    big = text(page, "#big")
    assert re.fullmatch(r"\d+\.\d\d t", big), big
    assert float(big[:-2]) <= answer["max_load_kg"] / 1000 < float(big[:-2]) + 0.01  # rounded down
    page.click("#evidence summary")
    evidence = text(page, "#evidence")
    assert f"{big} kept every pad on the ground" in evidence
    # over a box most simulations are its cases at the answer, not other loads: said so
    n_cases = len(answer["cases"])
    said = (
        f"simulated {answer['simulations']} times: different loads, and the permitted load at "
        f"each of the {n_cases} uncertainty cases"
    )
    assert n_cases > 1 and said in evidence, evidence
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
    on_measured_rock(page)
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
    on_measured_rock(page)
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
    page.click("#cmode button[data-mode='one']")  # a measured 50 MN/m3: 10 cases, not 340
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
    page.click("#cmode button[data-mode='one']")  # a measured 50 MN/m3: 10 cases, not 340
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


def test_a_braked_governing_case_says_when_it_brakes(tab: Tab) -> None:
    """The case's emergency-stop moment is a field of the answer: the page words it."""

    def braked(route: Route) -> None:
        answer = route.fetch().json()
        answer["governing_case"] = {**answer["governing_case"], "emergency_stop_s": 3.5}
        route.fulfill(json=answer)

    page = tab.open()
    page.route("**/v1/max-load", braked)
    tab.calculate()
    page.wait_for_selector("#big")
    page.click("#evidence summary")
    assert "emergency stop 3.5 s after the start" in text(page, "#evidence")
