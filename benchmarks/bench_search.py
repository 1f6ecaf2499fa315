"""Speed of a max-load query (paper's slewing case, full model) and of a 6 x 5 load chart.

Side by side in one run: the nominal search (no envelope), the README example with the
parameter envelope (point ground) and with ground ranges too, and the naive cost estimate (one
naive simulation times the number of simulations our search needed). Prints medians (the
envelope queries and capacity around the crane on one model thread and on two,
model/parallel.py) and the chart time on both cores, with the envelope.
Run: python -m benchmarks.bench_search [--queries N] [--skip-naive]
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from dataclasses import replace

import numpy as np

from model.capacity_around import capacity_around
from model.chart import load_chart
from model.configuration import Configuration
from model.operations import Slewing
from model.search import max_load
from model.types import GroundRange, LiftQuery

MATS = (1.0, 1.0, 1.0, 1.0)  # 1 m x 1 m mats: the outriggers' lift-off governs, not the ground
QUERY = LiftQuery(
    config=Configuration(compressibility_mn_per_m3=(50.0,) * 4, mat_area_m2=MATS),
    radius_m=9.0,
    boom_length_m=14.0,
    operations=(Slewing(angle_deg=120.0, speed_rad_per_s=0.0675),),
    envelope=False,
)
README = LiftQuery(
    config=Configuration(compressibility_mn_per_m3=(30.0, 80.0, 80.0, 80.0), mat_area_m2=MATS),
    radius_m=9.0,
    boom_length_m=14.0,
    operations=(Slewing(angle_deg=120.0, speed_rad_per_s=0.0675),),
)
# The README ground known to a factor of 1.5 either way at every support
README_RANGES = replace(
    README,
    ground_ranges=tuple(
        GroundRange(cp / 1.5, min(250.0, cp * 1.5)) for cp in (30.0, 80.0, 80.0, 80.0)
    ),  # type: ignore[arg-type]
)


def _moved(q: LiftQuery, run: int) -> LiftQuery:
    """The query with its ground moved by 1e-6 x run (the first run: itself), so that nothing
    kept from an earlier run (parameter vectors, each ground point's parameter sets) serves it."""
    f = 1.0 + 1e-6 * run
    cfg = q.config.with_(
        compressibility_mn_per_m3=tuple(c * f for c in q.config.compressibility_mn_per_m3)
    )
    ranges = q.ground_ranges
    if ranges is not None:
        ranges = tuple(GroundRange(r.min_mn_per_m3 * f, r.max_mn_per_m3 * f) for r in ranges)  # type: ignore[assignment]
    return replace(q, config=cfg, ground_ranges=ranges)


def _medians_s(q: LiftQuery, n: int) -> tuple[dict[str, float], int, float]:
    """p50 (s) on one model thread and on two (CRANE_MODEL_THREADS), interleaved, each run a
    query of its own (_moved)."""
    times: dict[str, list[float]] = {"1": [], "2": []}
    sims, answer = 0, 0.0
    run = 0
    for _ in range(n):
        for threads, out in times.items():
            os.environ["CRANE_MODEL_THREADS"] = threads
            moved = _moved(q, run)
            run += 1
            start = time.perf_counter()
            a = max_load(moved)
            out.append(time.perf_counter() - start)
            sims, answer = a.simulations, a.max_load_kg
    os.environ.pop("CRANE_MODEL_THREADS")
    return {k: statistics.median(v) for k, v in times.items()}, sims, answer


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--queries", type=int, default=20)
    parser.add_argument("--skip-naive", action="store_true")
    args = parser.parse_args()
    times, sims = [], 0
    for i in range(args.queries):
        # vary the ground slightly so that nothing could be reused between queries
        cp = 50.0 + 0.01 * i
        q = LiftQuery(
            **{**QUERY.__dict__, "config": QUERY.config.with_(compressibility_mn_per_m3=(cp,) * 4)}
        )
        start = time.perf_counter()
        answer = max_load(q)
        times.append(time.perf_counter() - start)
        sims = answer.simulations
    p50, p95 = statistics.median(times), float(np.percentile(times, 95))
    print(f"max-load query, paper slewing case (full model), {args.queries} queries")
    print(
        f"ours: p50 {p50 * 1e3:.0f} ms, p95 {p95 * 1e3:.0f} ms, {sims} simulations, "
        f"answer {answer.max_load_kg:.0f} kg, bracket {answer.bracket_kg}"
    )
    for label, q, n in (
        ("README example, parameter envelope", README, max(3, args.queries // 4)),
        ("README example, envelope + ground ranges x/1.5", README_RANGES, 3),
    ):
        med, n_sims, kg = _medians_s(q, n)
        print(
            f"{label}: p50 {med['1'] * 1e3:.0f} ms on one core ({med['1'] / p50:.1f}x the "
            f"nominal search), {med['2'] * 1e3:.0f} ms on two ({med['1'] / med['2']:.2f}x), "
            f"{n_sims} simulations, answer {kg:.0f} kg"
        )
    around = {}
    for run, threads in enumerate(("1", "2")):
        os.environ["CRANE_MODEL_THREADS"] = threads
        start = time.perf_counter()
        curve = capacity_around(_moved(README, 100 + run))
        around[threads] = time.perf_counter() - start
    os.environ.pop("CRANE_MODEL_THREADS")
    print(
        f"capacity around the crane, README example with the envelope: {around['1']:.1f} s on "
        f"one core, {around['2']:.1f} s on two ({around['1'] / around['2']:.2f}x), "
        f"{curve.simulations} simulations, {len(curve.motion)} motion samples every "
        f"{curve.motion_step_deg:g} deg"
    )
    if not args.skip_naive:
        from benchmarks.bench_simulation import CASE
        from benchmarks.naive_baseline import lambdified, simulate_naive

        fns = lambdified()
        start = time.perf_counter()
        simulate_naive(CASE, 43.0, fns)
        naive = time.perf_counter() - start
        print(
            f"naive estimate: {sims} x {naive:.1f} s = {sims * naive:.0f} s "
            f"({sims * naive / p50:.0f}x our p50)"
        )
    radii = [4.0, 6.0, 8.0, 10.0, 12.0, 14.0]
    booms = [8.5, 11.0, 14.0, 17.0, 20.0]
    workers = os.cpu_count() or 1
    start = time.perf_counter()
    cells = load_chart(replace(QUERY, envelope=True), radii, booms, workers=workers)
    chart_s = time.perf_counter() - start
    ok = sum(c.max_load_kg is not None for c in cells)
    print(
        f"load chart 6 x 5 = {len(cells)} cells, envelope on, {workers} workers: {chart_s:.1f} s "
        f"({ok} computed, {len(cells) - ok} unreachable)"
    )
    for b in booms:
        row = [c for c in cells if c.boom_length_m == b]
        text = " ".join(
            f"{c.max_load_kg:7.0f}" if c.max_load_kg is not None else "      -" for c in row
        )
        print(f"  boom {b:5.1f} m: {text}")


if __name__ == "__main__":
    main()
