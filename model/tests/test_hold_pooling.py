"""The hold bound is continuous in the parameters: neighbouring modes are pooled in full within
a frequency ratio of 1.10, in part up to 1.15 (model/hold.py, docs/model.md 8.1).

With a sharp edge at 1.10, two modes at 0.677 and 0.745 Hz (ratio 1.0996 with the slewing
drive at 3.1e7 N m/rad, 1.1004 at 3.25e7) moved support S1's bound by 600 N, and the envelope's
trials of the slewing drive's band (its ends and middle, all on the unpooled side) missed the
pooled side inside it: a random search (seed 132, query 228) found the answer 2135.8 kg lifting
S1 by 15 N with the drive at 2.6e7 inside its band. Both tests fail with the sharp edge."""

from __future__ import annotations

import itertools
import math
from dataclasses import replace

import numpy as np
import pytest

from model.configuration import Configuration
from model.envelope import case_query
from model.hold import CLUSTER_RATIO, CLUSTER_RATIO_FREE, MAX_PARTIAL_PAIRS, _reach, pooling_weights
from model.operations import Slewing
from model.probe import probe
from model.search import max_load
from model.types import LiftQuery

# two coordinates, two modes: each coordinate moves in both
PHI = np.array([[0.8, 0.6], [0.6, -0.8]])
AMPLITUDE2 = np.array([1.0, 0.25])


def _reach_at(ratio: float) -> np.ndarray:
    return _reach(PHI, AMPLITUDE2, np.array([1.0, ratio]))


def test_the_reach_falls_continuously_from_pooled_to_apart() -> None:
    pooled = np.sqrt(np.sum(PHI**2, axis=1)) * np.sqrt(np.sum(AMPLITUDE2))  # Cauchy-Schwarz
    apart = np.abs(PHI) @ np.sqrt(AMPLITUDE2)
    np.testing.assert_allclose(_reach_at(1.05), pooled)
    np.testing.assert_allclose(_reach_at(CLUSTER_RATIO), pooled)
    np.testing.assert_allclose(_reach_at(CLUSTER_RATIO_FREE), apart)
    np.testing.assert_allclose(_reach_at(1.3), apart)
    # no jump at either edge: the reach moves by what its slope allows
    for edge in (CLUSTER_RATIO, CLUSTER_RATIO_FREE):
        below, above = _reach_at(edge - 1e-6), _reach_at(edge + 1e-6)
        assert np.max(np.abs(below - above)) < 1e-3 * np.max(pooled - apart)
    ratios = np.linspace(1.0, 1.2, 41)
    reaches = np.array([_reach_at(r) for r in ratios])
    assert np.all(np.diff(reaches, axis=0) <= 1e-12)  # never more pooled as the modes part
    np.testing.assert_allclose(_reach_at(1.125), 0.5 * (pooled + apart))


def _reach_by_every_choice(phi: np.ndarray, a2: np.ndarray, omega: np.ndarray) -> np.ndarray:
    """The mean reach over every choice of the partly pooled pairs, listed one by one (2^pairs),
    each choice's clusters summed: the definition _reach computes run by run."""
    weights = pooling_weights(omega)
    partial = [k for k, w in enumerate(weights) if 0.0 < w < 1.0]
    if len(partial) > MAX_PARTIAL_PAIRS:
        weights = [1.0 if w > 0.0 else 0.0 for w in weights]
        partial = []
    reach = np.zeros(phi.shape[0])
    for pooled in itertools.product((False, True), repeat=len(partial)):
        chance, joined = 1.0, [w >= 1.0 for w in weights]
        for k, on in zip(partial, pooled, strict=True):
            chance *= weights[k] if on else 1.0 - weights[k]
            joined[k] = on
        groups: list[list[int]] = [[0]]
        for k, on in enumerate(joined):
            if on:
                groups[-1].append(k + 1)
            else:
                groups.append([k + 1])
        for cluster in groups:
            a = math.sqrt(float(np.sum(a2[cluster])))
            reach += chance * np.sqrt(np.sum(phi[:, cluster] ** 2, axis=1)) * a
    return reach


def test_the_runs_give_the_mean_over_every_choice_of_pooling() -> None:
    """Random mode shapes and frequencies with 0 to 13 partly pooled pairs (beyond
    MAX_PARTIAL_PAIRS every one of them is pooled in full): the run-by-run sum equals the
    listed mean."""
    rng = np.random.default_rng(7)
    seen = set()
    for draw in range(60):
        n = int(rng.integers(2, 15))
        steps = rng.choice(
            [1.02, 1.12, 1.13, 1.14, 1.3],
            size=n - 1,
            p=[0.45, 0.0, 0.1, 0.0, 0.45] if draw % 2 else [0.1, 0.3, 0.2, 0.3, 0.1],
        )
        omega = np.cumprod(np.concatenate([[1.0], steps]))
        phi = rng.normal(size=(n + 3, n))
        a2 = rng.exponential(size=n)
        seen.add(sum(1 for w in pooling_weights(omega) if 0.0 < w < 1.0))
        np.testing.assert_allclose(
            _reach(phi, a2, omega), _reach_by_every_choice(phi, a2, omega), rtol=1e-12
        )
    assert max(seen) > MAX_PARTIAL_PAIRS and 0 in seen


FAST_SHORT_SLEW = LiftQuery(
    config=Configuration(
        compressibility_mn_per_m3=(173.0, 197.4, 96.8, 147.3), mat_area_m2=(1.58, 1.16, 1.08, 1.44)
    ),
    radius_m=7.02,
    boom_length_m=19.94,
    operations=(
        Slewing(
            angle_deg=-33.03337387963806,
            speed_rad_per_s=0.1699677083755521,
            ramp_s=1.7073069044288989,
        ),
    ),
    slew_start_deg=146.5,
)


@pytest.mark.slow
def test_the_answer_holds_with_the_slewing_drive_where_the_modes_pool() -> None:
    """The trial that lifted S1: the governing case with the slewing drive at 2.6e7 N m/rad and
    the ground's damping at 0.076, at the answer."""
    a = max_load(FAST_SHORT_SLEW, with_nominal=False)
    case = a.governing_case
    assert a.limit == "lift-off" and case is not None
    inside = replace(
        case,
        parameters={
            **case.parameters,
            "ground_damping_ratio": 0.0759,
            "slewing_drive_stiffness_n_m_per_rad": 26167752.9286,
        },
    )
    check = probe(case_query(FAST_SHORT_SLEW, inside), a.max_load_kg)
    assert check.permitted, check.reason
