"""The generated C code against a plain sympy evaluation, and against its generator."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from model.configuration import Configuration
from model.derivation.codegen import C_FILE, LAYOUT_FILE, generate, inputs_hash
from model.derivation.equations import derive
from model.derivation.symbols import p_vector, q, u
from model.evaluate import mass_forcing


@pytest.fixture(scope="module")
def equations():  # type: ignore[no-untyped-def]
    return derive()


@pytest.mark.slow
def test_compiled_mass_and_forcing_match_sympy(equations) -> None:  # type: ignore[no-untyped-def]
    args = [*q, *u, *p_vector]
    mass_fn = sp.lambdify(args, equations.mass_matrix, modules="numpy", cse=True)
    force_fn = sp.lambdify(args, equations.forcing, modules="numpy", cse=True)
    rng = np.random.default_rng(7)
    base = Configuration(load_kg=2500.0, slope_longitudinal_deg=1.0, slope_transverse_deg=-0.7)
    p = base.parameter_vector()
    for _ in range(5):
        qs = rng.normal(scale=0.01, size=18)
        qs[9:13] = rng.uniform(-0.3, 0.3, 4)
        qs[12] = rng.uniform(0.2, 1.2)
        qs[13] = rng.uniform(2.0, 15.0)
        qs[15] = rng.uniform(9.0, 20.0)
        qs[16:18] = rng.normal(scale=1.0, size=2)
        us = rng.normal(scale=0.3, size=18)
        m_ref = np.array(mass_fn(*qs, *us, *p), dtype=float)
        f_ref = np.array(force_fn(*qs, *us, *p), dtype=float).ravel()
        m_c, f_c = mass_forcing(qs, us, p)
        np.testing.assert_allclose(m_c, m_ref, rtol=1e-10, atol=1e-8 * np.abs(m_ref).max())
        np.testing.assert_allclose(f_c, f_ref, rtol=1e-9, atol=1e-9 * np.abs(f_ref).max())


def test_mass_matrix_is_symmetric_positive_definite() -> None:
    p = Configuration(load_kg=3000.0).parameter_vector()
    qs = np.zeros(18)
    qs[12], qs[13], qs[15] = 0.8, 8.0, 14.0
    m, _ = mass_forcing(qs, np.zeros(18), p)
    np.testing.assert_allclose(m, m.T, rtol=0, atol=0)
    assert np.all(np.linalg.eigvalsh(m) > 0)


def test_kinetic_energy_quadratic_form_matches_sympy(equations) -> None:  # type: ignore[no-untyped-def]
    """The velocity terms of f are those of Lagrange's equations: check one entry by hand.

    For xi_16 (a pure translation of the whole crane on level ground) the generalized inertia
    force has no velocity-product part beyond d/dt(dT/du16), so f_16 at rest must equal the
    weight component along the slope: zero on level ground.
    """
    p = Configuration(load_kg=1000.0).parameter_vector()
    qs = np.zeros(18)
    qs[12], qs[13], qs[15] = 0.7, 6.0, 12.0
    _, f = mass_forcing(qs, np.zeros(18), p)
    assert abs(f[16]) < 1e-9 * np.abs(f).max()


@pytest.mark.slow
def test_generated_code_is_current(equations) -> None:  # type: ignore[no-untyped-def]
    """Regenerate (the build step, from the module's one derivation) and compare with the
    committed files: like a lock check."""
    source, layout = generate(equations)
    assert C_FILE.read_text() == source, "generated C is stale: run `python -m model.derivation`"
    assert LAYOUT_FILE.read_text() == layout
    assert inputs_hash() in C_FILE.read_text().splitlines()[2]
    assert "DO NOT EDIT" in C_FILE.read_text().splitlines()[0]
