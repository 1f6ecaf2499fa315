"""Speed of one 40 s simulation of the paper's slewing case, full model, side by side.

Rows: the naive baseline (sympy lambdify + solve_ivp, rtol 1e-6), the compiled right-hand side
called from solve_ivp, ours (everything compiled, one call), and ours with 8 simulations (loads
2-3.4 t) in one batch (CRANE_LANES side by side) against the same 8 one by one, interleaved.
Prints medians and ratios.
Run: python -m benchmarks.bench_simulation [--repeat N] [--skip-naive]
"""

from __future__ import annotations

import argparse
import statistics
import time
from dataclasses import replace

import numpy as np
from scipy.integrate import solve_ivp

from benchmarks.naive_baseline import lambdified, simulate_naive
from model.configuration import Configuration
from model.drives import build_drives
from model.layout import NY
from model.linearize import linearise
from model.native.loader import FFI, LIB
from model.operations import Slewing
from model.simulation import PreparedRun, initial_static, prepare, simulate, simulate_many
from model.types import Scenario

T_END_S = 40.0
CASE = Scenario(
    config=Configuration(load_kg=3000.0, compressibility_mn_per_m3=(50.0,) * 4),
    boom_length_m=14.0,
    elevation_deg=45.0,
    operations=(Slewing(angle_deg=120.0, speed_rad_per_s=0.0675),),
)


def compiled_rhs_under_solve_ivp() -> tuple[float, int]:
    st = initial_static(CASE)
    p = np.ascontiguousarray(CASE.config.parameter_vector())
    drives, contact = build_drives(CASE, st, p)
    dy = np.zeros(NY)
    p_ptr = FFI.cast("double *", FFI.from_buffer(p))
    dy_ptr = FFI.cast("double *", FFI.from_buffer(dy))
    count = [0]

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        count[0] += 1
        yc = np.ascontiguousarray(y)
        LIB.crane_rhs(
            t, FFI.cast("double *", FFI.from_buffer(yc)), p_ptr, drives, contact, dy_ptr, FFI.NULL
        )
        return dy.copy()

    y0 = np.zeros(NY)
    y0[:18] = st.q
    start = time.perf_counter()
    solve_ivp(rhs, (0.0, T_END_S), y0, rtol=1e-6, atol=1e-9, max_step=0.02)
    return time.perf_counter() - start, count[0]


BATCH_LOADS_KG = [2000.0 + 200.0 * k for k in range(8)]


def batch_against_one_by_one(repeat: int) -> tuple[float, float]:
    """Median seconds per simulation: 8 in one batch, and the same 8 one by one."""
    cases = [replace(CASE, config=CASE.config.with_(load_kg=m)) for m in BATCH_LOADS_KG]
    statics = [initial_static(c) for c in cases]
    batched, alone = [], []

    def runs() -> list[PreparedRun]:
        return [
            prepare(c, duration_s=T_END_S, sample_dt_s=0.0, stop_on_liftoff=False, static=st)
            for c, st in zip(cases, statics, strict=True)
        ]

    for _ in range(repeat):
        todo = runs()
        start = time.perf_counter()
        simulate_many(todo)
        batched.append((time.perf_counter() - start) / len(cases))
        todo = runs()
        start = time.perf_counter()
        for run in todo:
            simulate_many([run])
        alone.append((time.perf_counter() - start) / len(cases))
    return statistics.median(batched), statistics.median(alone)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeat", type=int, default=11)
    parser.add_argument("--skip-naive", action="store_true")
    args = parser.parse_args()

    ours, n_rhs = [], 0
    for _ in range(args.repeat):
        start = time.perf_counter()
        res = simulate(CASE, duration_s=T_END_S, sample_dt_s=0.0, stop_on_liftoff=False)
        ours.append(time.perf_counter() - start)
        n_rhs = res.n_rhs
    ours_s = statistics.median(ours)
    mid_s, mid_rhs = compiled_rhs_under_solve_ivp()
    f_max = float(linearise(CASE).natural_frequencies_hz().max())
    print(f"paper slewing case, full model, {T_END_S:.0f} s simulated, rtol 1e-6")
    print(f"highest natural frequency of the linearised model: {f_max:.1f} Hz")
    print(f"{'method':48s} {'time/sim':>10s} {'RHS evals':>10s} {'us/RHS':>8s}")
    print(
        f"{'ours: compiled RHS + compiled RK4 (median)':48s} {ours_s * 1e3:8.1f}ms "
        f"{n_rhs:10d} {ours_s / n_rhs * 1e6:8.2f}"
    )
    print(
        f"{'compiled RHS under solve_ivp RK45':48s} {mid_s * 1e3:8.1f}ms {mid_rhs:10d} "
        f"{mid_s / mid_rhs * 1e6:8.2f}"
    )
    if not args.skip_naive:
        t0 = time.perf_counter()
        fns = lambdified()
        t_lambdify = time.perf_counter() - t0
        t0 = time.perf_counter()
        _, naive_rhs = simulate_naive(CASE, T_END_S, fns)
        naive_s = time.perf_counter() - t0
        print(
            f"{'naive: sympy lambdify + solve_ivp RK45':48s} {naive_s * 1e3:8.0f}ms "
            f"{naive_rhs:10d} {naive_s / naive_rhs * 1e6:8.1f}   (lambdify {t_lambdify:.0f} s)"
        )
        print(
            f"speed-up ours vs naive: {naive_s / ours_s:.0f}x; "
            f"vs compiled RHS under solve_ivp: {mid_s / ours_s:.1f}x"
        )
    batch_s, alone_s = batch_against_one_by_one(max(3, args.repeat // 3))
    print(
        f"8 simulations in one batch: {batch_s * 1e3:.1f} ms each; one by one "
        f"{alone_s * 1e3:.1f} ms each; batch {alone_s / batch_s:.2f}x"
    )
    spread = (min(ours) * 1e3, max(ours) * 1e3)
    print(f"ours over {args.repeat} runs: min {spread[0]:.1f} ms, max {spread[1]:.1f} ms")


if __name__ == "__main__":
    main()
