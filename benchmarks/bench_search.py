"""Speed of a max-load query (paper's slewing case, full model) and of a 6 x 5 load chart.

Side by side in one run: our search, and the naive cost estimate (one naive simulation times the
number of simulations our search needed). Prints p50/p95 and the chart time on both cores.
Run: python -m benchmarks.bench_search [--queries N] [--skip-naive]
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import numpy as np

from model.chart import load_chart
from model.configuration import Configuration
from model.operations import Slewing
from model.search import max_load
from model.types import LiftQuery

QUERY = LiftQuery(
    config=Configuration(compressibility_mn_per_m3=(50.0,) * 4),
    radius_m=9.0,
    boom_length_m=14.0,
    operations=(Slewing(angle_deg=120.0, speed_rad_per_s=0.0675),),
)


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
    cells = load_chart(QUERY, radii, booms, workers=workers)
    chart_s = time.perf_counter() - start
    ok = sum(c.max_load_kg is not None for c in cells)
    print(
        f"load chart 6 x 5 = {len(cells)} cells on {workers} workers: {chart_s:.1f} s "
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
