"""One simulation's inputs and outputs as the compiled integrator takes them, and the call that
runs many of them in one batch (model/native/src/integrate.c: CRANE_LANES side by side, each
job's numbers the same as alone)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from model.hold import SWAY_HINT
from model.layout import COORDINATES, LUFF, NY, SAMPLE_STRIDE, SWAY_ACROSS, SWAY_IN_PLANE, N
from model.native.loader import FFI, LIB
from model.parallel import current_pool

_STATUS = {
    -1: "the step size fell below its minimum (stiff or singular dynamics)",
    -2: "too many integration steps",
    -3: "the state became non-finite (diverged)",
    -4: "a coordinate left the model's validated range",
    -5: "the mass matrix is not positive definite (singular configuration)",
    -6: "invalid integrator settings",
    -7: "an engine drive had not reached its target by its time limit",
}


LANES: int = LIB.crane_lane_count()  # simulations the compiled integrator runs side by side
# The coordinate whose servo damping the integrator takes exactly (exponential RK4, native/src/
# rk4.c): the luffing drive's overdamped mode set the explicit step (docs/model.md, section 7).
# None: classical RK4 (the tests' reference).
DAMPER_COORDINATE: int | None = LUFF
# Only where that mode relaxes faster than this, 1/s: measured with the step cap below (docs/
# model.md section 7, session 21; 450 before it, where the chassis modes' rejections ate the
# steps saved); slower modes are underdamped pairs or leave the step to the chassis modes
FAST_MODE_MIN_RATE_PER_S = 250.0
# Accepted steps that two rejections of about the same size cap the step for, just under that
# size (native/src/integrate.c; 0: never): the step at a stability bound, measured in docs/
# model.md section 7
STABILITY_CAP_STEPS = 256


def tolerances(rtol: float) -> np.ndarray:
    """Absolute tolerances per state: m or rad, their rates, J."""
    atol = np.empty(NY)
    atol[:N] = 1e-3 * rtol  # m or rad: deflections are ~1e-3..1e-2
    atol[N : 2 * N] = 1e-2 * rtol
    atol[2 * N :] = 1.0 * rtol * 1e3  # J
    return atol


@dataclass
class NativeJob:
    """The C structures of one simulation (kept alive here while the batch runs)."""

    p: np.ndarray
    y0: np.ndarray
    drives: Any  # Drive[18]
    contact: Any  # LoadContact * or NULL
    cfg: Any  # SimConfig *
    res: Any  # SimResult *
    samples: np.ndarray
    bounds: tuple[np.ndarray, np.ndarray]  # validated range of the coordinates

    def failure(self) -> str | None:
        """Why the integration failed, in words; None if it did not."""
        res = self.res
        if res.status >= 0:
            return None
        reason = _STATUS.get(res.status, f"status {res.status}")
        if res.status == -4:
            j, (lo, hi) = res.detail, self.bounds
            reason += (
                f": xi_{j} ({COORDINATES[j][2]}) = {res.y_final[j]:.6g} {COORDINATES[j][1]}"
                f" outside [{lo[j]:.6g}, {hi[j]:.6g}]"
            )
            if j in (SWAY_IN_PLANE, SWAY_ACROSS):
                reason += f"; {SWAY_HINT}"
        return reason

    def sample_rows(self) -> np.ndarray:
        n = int(self.res.n_samples)
        return self.samples[: n * SAMPLE_STRIDE].reshape(n, SAMPLE_STRIDE)


def native_job(
    p: np.ndarray,
    y0: np.ndarray,
    drives: Any,
    contact: Any,
    t_end_s: float,
    rtol: float,
    h_max_s: float,
    sample_dt_s: float,
    stop_on_liftoff: bool,
    force_threshold_n: Sequence[float],
    bounds: tuple[np.ndarray, np.ndarray],
) -> NativeJob:
    cfg = FFI.new("SimConfig *")
    cfg.damper_coordinate = -1 if DAMPER_COORDINATE is None else DAMPER_COORDINATE
    cfg.fast_mode_min_rate = FAST_MODE_MIN_RATE_PER_S
    cfg.stability_cap_steps = STABILITY_CAP_STEPS
    cfg.t_end = t_end_s
    cfg.rtol = rtol
    for i, a in enumerate(tolerances(rtol)):
        cfg.atol[i] = a
    cfg.h_init = 1e-3
    cfg.h_max = h_max_s
    cfg.h_min = 1e-10
    cfg.max_steps = 2_000_000
    n_max = int(t_end_s / sample_dt_s) + 2 if sample_dt_s > 0 else 0
    cfg.sample_dt = sample_dt_s
    cfg.max_samples = n_max
    cfg.stop_on_liftoff = int(stop_on_liftoff)
    for i in range(4):
        cfg.force_threshold[i] = force_threshold_n[i]
    lo, hi = bounds
    for j in range(N):
        cfg.q_min[j], cfg.q_max[j] = lo[j], hi[j]
    return NativeJob(
        p=np.ascontiguousarray(p, dtype=float),
        y0=np.ascontiguousarray(y0, dtype=float),
        drives=drives,
        contact=contact,
        cfg=cfg,
        res=FFI.new("SimResult *"),
        samples=np.zeros(max(n_max, 1) * SAMPLE_STRIDE),
        bounds=bounds,
    )


def run_jobs(jobs: Sequence[NativeJob]) -> None:
    """Run every job: in one compiled call, or, from a search that is a client of a batch pool
    (model/parallel.py), in a batch with the other searches' jobs. The numbers are the same."""
    pool = current_pool()
    if pool is not None:
        pool.submit(list(jobs))
    else:
        run_jobs_now(jobs)


def run_jobs_now(jobs: Sequence[NativeJob]) -> None:
    """Run every job in one compiled call (the GIL is released for all of it)."""
    if not jobs:
        return
    if len(jobs[0].p) != LIB.crane_parameter_count():
        raise ValueError("the parameter vector does not match the compiled model")
    batch = FFI.new("SimJob[]", len(jobs))
    for slot, job in zip(batch, jobs, strict=True):
        slot.p = FFI.cast("double *", FFI.from_buffer(job.p))
        slot.y0 = FFI.cast("double *", FFI.from_buffer(job.y0))
        slot.drives = job.drives
        slot.contact = job.contact
        slot.cfg = job.cfg
        slot.res = job.res
        slot.samples = FFI.cast("double *", FFI.from_buffer(job.samples))
    LIB.crane_simulate_batch(batch, len(jobs))
