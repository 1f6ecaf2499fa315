"""The paper's section-3 figures against our model (printed; quoted in docs/model.md).

Run: python -m benchmarks.paper_checks
"""

from __future__ import annotations

import numpy as np

from model.configuration import Configuration
from model.operations import Hoisting, Slewing
from model.simulation import SimulationResult, simulate
from model.static_limits import slew_angles_deg, sweep
from model.types import Scenario


def amplitude(x: np.ndarray) -> float:
    return float(np.ptp(x))


def slewing_case(
    cp: float, variant: str = "full", sway_deg: float = 0.0, ramp_s: float | None = None
) -> Scenario:
    return Scenario(
        config=Configuration(load_kg=3000.0, compressibility_mn_per_m3=(cp,) * 4),
        boom_length_m=14.0,
        elevation_deg=45.0,
        operations=(Slewing(angle_deg=120.0, speed_rad_per_s=0.0675, ramp_s=ramp_s),),
        variant=variant,
        initial_sway_deg=(0.0, sway_deg),
    )


def run(sc: Scenario) -> SimulationResult:
    return simulate(sc, duration_s=40.0, sample_dt_s=0.01, stop_on_liftoff=False)


def main() -> None:
    amp = {}
    for cp in (30.0, 50.0, 100.0):
        res = simulate(slewing_case(cp), duration_s=40.0, sample_dt_s=0.01, stop_on_liftoff=False)
        amp[cp] = amplitude(res.q[:, 0])
        if cp == 50.0:
            sc = slewing_case(cp)
            angles = slew_angles_deg(sc.operations, 0.0)
            sw = sweep(sc.config.with_(load_kg=0.0), res.static.radius_m, 14.0, angles)
            envelope = sw.forces_n(3000.0)
            df = float(np.max(res.max_support_force_n) / np.max(envelope))
            print(f"dynamic factor (peak support / static envelope), c_p 50: {df:.3f}")
            dfb = res.max_abs_tip_deflection_vertical_m / abs(res.static.q[8] * res.static.q[15])
            print(f"boom dynamic factor (peak / static vertical tip deflection): {dfb:.3f}")
    print(f"xi_0 amplitude 30/50: {amp[30.0] / amp[50.0]:.2f} (paper 1.6)")
    print(f"xi_0 amplitude 30/100: {amp[30.0] / amp[100.0]:.2f} (paper 3.5)")
    for ramp in (None, 0.2):
        with_sway, without = (
            run(slewing_case(50.0, ramp_s=ramp)),
            run(slewing_case(50.0, "no-sway", ramp_s=ramp)),
        )
        # oscillation about the quasi-static response: deviation from the sway-free history
        ratio = amplitude(with_sway.q[:, 0]) / amplitude(without.q[:, 0])
        print(f"ramp {ramp or 2.0} s: xi_0 amplitude with sway / without {ratio:.3f} (paper 1.34)")
    for sway in (0.0, 20.0):
        full = run(slewing_case(50.0, sway_deg=sway))
        rigid_h = run(slewing_case(50.0, "no-horizontal-boom", sway_deg=sway))
        total = np.hypot(full.q[:, 7], full.q[:, 8]) * full.q[:, 15]
        vertical_only = np.abs(rigid_h.q[:, 8]) * rigid_h.q[:, 15]
        err = 1 - vertical_only.max() / total.max()
        print(
            f"ignoring horizontal boom bending, initial sway across {sway:.0f} deg: tip "
            f"deflection error {100 * err:.1f} % (paper 8 % / 19 %)"
        )
    for ramp in (None, 0.2):
        hoist = {}
        for ground in (False, True):
            sc = Scenario(
                config=Configuration(load_kg=3000.0 - 200.0),  # 3 t with the hook block
                boom_length_m=14.0,
                elevation_deg=45.0,
                operations=(Hoisting(distance_m=1.0, load_on_ground=ground, ramp_s=ramp),),
            )
            hoist[ground] = simulate(sc, sample_dt_s=0.005, stop_on_liftoff=False)
        for j, name, paper in ((14, "bearing tilt", 1.96), (8, "vertical tip slope", 2.62)):
            peak = {k: float(np.max(np.abs(v.q[:, j]))) for k, v in hoist.items()}
            print(
                f"ramp {ramp or 1.0} s: slack / tight rope, max {name} ratio: "
                f"{peak[True] / peak[False]:.2f} (paper amplitude ratio {paper})"
            )
        defl = {k: np.max(np.abs(v.q[:, 8] * v.q[:, 15])) for k, v in hoist.items()}
        print(
            f"ramp {ramp or 1.0} s: slack / tight, max vertical boom deflection ratio: "
            f"{defl[True] / defl[False]:.2f} (paper 1.46)"
        )
        rope = {k: float(np.max(v.rope_force_n)) / (3000.0 * 9.80665) for k, v in hoist.items()}
        print(
            f"ramp {ramp or 1.0} s: hoisting factor (peak rope / weight): tight "
            f"{rope[False]:.3f}, slack {rope[True]:.3f}"
        )


if __name__ == "__main__":
    main()
