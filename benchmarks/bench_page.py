"""Tap to answer on the site page, beside the same request sent straight to the API.

Starts the service on loopback (its own data directory), then, side by side in one run: the
time from tapping Calculate in headless Debian chromium to the answer on screen, and the time of
the same max-load request posted directly (the page's own cost is the difference), for the
README example (ground [30, 80, 80, 80] per pad, 1 m mats, radius 9 m, boom 14 m, slewing 120
deg). Medians of N taps; each tap changes the radius slightly so no answer comes from the
cache. Also the time from opening the page (its HTML, styles, scripts and string tables, in a
fresh browser context: no HTTP cache) to the form ready with the ground classes and the top
view drawn from the crane's parameter set.
Run: python -m benchmarks.bench_page [--taps N]
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import time
from pathlib import Path

import httpx
from playwright.sync_api import Browser, Page, sync_playwright

from api_tests.real_components import CHROMIUM, CHROMIUM_ARGS
from benchmarks.live_service import free_port, serve


def page_ready_s(browser: Browser, base: str, loads: int) -> list[float]:
    """Seconds from navigation to the form usable (ground classes in, crane drawn)."""
    out = []
    for _ in range(loads):
        context = browser.new_context(viewport={"width": 800, "height": 1280})
        page = context.new_page()
        start = time.perf_counter()
        page.goto(base + "/")
        page.wait_for_selector("#gclass option[value='stiff clay']", state="attached")
        page.wait_for_selector("#view svg", state="attached")
        out.append(time.perf_counter() - start)
        context.close()
    return out


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--taps", type=int, default=5)
    args = parser.parse_args()
    if CHROMIUM is None:
        raise SystemExit("Debian's chromium is needed (apt-get install chromium)")
    port = free_port()
    base = f"http://127.0.0.1:{port}"
    with tempfile.TemporaryDirectory() as data:
        proc = serve(port, Path(data), CRANE_WORKERS="2")
        try:
            page_s, api_s = [], []
            with sync_playwright() as p:
                browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
                ready_s = page_ready_s(browser, base, args.taps)
                page = browser.new_page(viewport={"width": 800, "height": 1280})
                page.goto(base + "/")
                readme_ground(page)
                sent: list[dict[str, object]] = []
                page.on(
                    "request",
                    lambda r: (
                        sent.append(json.loads(r.post_data or "{}"))
                        if r.url.endswith("/v1/max-load")
                        else None
                    ),
                )
                for k in range(args.taps):
                    radius = f"{9.0 + 0.01 * (k + 1):.2f}"
                    page.fill("#radius", radius)
                    start = time.perf_counter()
                    page.click("#go")
                    page.wait_for_selector("#big", timeout=60_000)
                    page.wait_for_function(
                        "!document.querySelector('#out').hasAttribute('aria-busy')",
                        timeout=60_000,
                    )
                    page_s.append(time.perf_counter() - start)
                    body = {**sent[-1], "radius_m": float(radius) + 0.005}  # not cached either
                    start = time.perf_counter()
                    r = httpx.post(base + "/v1/max-load", json=body, timeout=60)
                    api_s.append(time.perf_counter() - start)
                    assert r.status_code == 200, r.text
                around_s = capacity_plot_s(page, base, sent[-1])
                browser.close()
        finally:
            proc.terminate()
            proc.wait(timeout=30)
    page_med, api_med = statistics.median(page_s), statistics.median(api_s)
    print(f"page open to form ready, no cache: p50 {statistics.median(ready_s) * 1e3:.0f} ms")
    print(f"tap to answer on the page (800 x 1280), {args.taps} taps: p50 {page_med * 1e3:.0f} ms")
    print(f"the same request straight to the API: p50 {api_med * 1e3:.0f} ms")
    print(f"the page's own cost: {(page_med - api_med) * 1e3:.0f} ms ({page_med / api_med:.2f}x)")
    page_around, api_around = around_s
    print(
        f"capacity around the crane (envelope on), tap to polar band drawn: {page_around:.1f} s; "
        f"the same request straight to the API: {api_around:.1f} s (target 3 s)"
    )


README_GROUND = {"c0": "80", "c1": "30", "c2": "80", "c3": "80"}  # MN/m3, S1 rear-left on fill


def readme_ground(page: Page) -> None:
    """The README example's ground: one value per pad (mats 1 m x 1 m: the page's default)."""
    page.click("#cmode button[data-mode='four']")
    for field, value in README_GROUND.items():
        page.fill(f"#{field}", value)


def capacity_plot_s(
    page: Page, base: str, body: dict[str, object], repeat: int = 3
) -> tuple[float, float]:
    """Medians of: tap 'capacity around the crane' under the last answer until the band is
    drawn, and the same request (another radius each time: not cached) straight to the API, s,
    interleaved."""
    on_page, direct = [], []
    radius_m = float(body["radius_m"])  # type: ignore[arg-type]
    for k in range(repeat):
        asked = {**body, "radius_m": radius_m + 0.002 * k}
        page.fill("#radius", f"{asked['radius_m']:g}")
        page.click("#go")
        page.wait_for_function(
            "!document.querySelector('#out').hasAttribute('aria-busy')", timeout=60_000
        )
        page.wait_for_selector("#around-btn", state="visible", timeout=60_000)
        page.evaluate("document.querySelector('#band-motion')?.remove()")  # no stale band
        start = time.perf_counter()
        with page.expect_response("**/v1/capacity-around", timeout=180_000) as response:
            page.click("#around-btn")
        assert response.value.status == 200, response.value.text()
        page.wait_for_selector("#band-motion", state="attached", timeout=30_000)
        on_page.append(time.perf_counter() - start)
        again = {**asked, "radius_m": radius_m + 0.002 * k + 0.001, "motion_step_deg": 30}
        start = time.perf_counter()
        r = httpx.post(base + "/v1/capacity-around", json=again, timeout=180)
        assert r.status_code == 200, r.text
        direct.append(time.perf_counter() - start)
    return statistics.median(on_page), statistics.median(direct)


if __name__ == "__main__":
    main()
