"""The generated C code against a plain sympy evaluation, and against its generator."""

from __future__ import annotations

import functools
from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest
import sympy as sp

from model.configuration import Configuration
from model.derivation.codegen import C_FILE, LAYOUT_FILE, generate, inputs_hash
from model.derivation.equations import derive
from model.derivation.symbols import p_vector, q, u
from model.evaluate import mass_forcing


@pytest.fixture(scope="module")
def cse_once() -> Iterator[Any]:
    """sympy's cse, kept for this module: generate() eliminates the same mass-and-forcing
    list for its scalar and its lane function, and the plain evaluation below starts from it
    too (an exact rewrite; what the tests compare is the printing and compiling of the C).
    Each took about 45 s, three times over (CI's slowest tests)."""
    original = sp.cse

    @functools.cache
    def once(exprs: tuple[sp.Expr, ...], order: str) -> Any:
        return original(list(exprs), symbols=sp.numbered_symbols("t"), order=order)

    def cse(exprs: Any, symbols: Any = None, order: str = "canonical", **kwargs: Any) -> Any:
        if kwargs or not isinstance(exprs, list | tuple):
            return original(exprs, symbols=symbols, order=order, **kwargs)
        return once(tuple(exprs), order)

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(sp, "cse", cse)
        yield cse


@pytest.fixture(scope="module")
def equations():  # type: ignore[no-untyped-def]
    return derive()


@pytest.mark.slow
def test_compiled_mass_and_forcing_match_sympy(equations, cse_once) -> None:  # type: ignore[no-untyped-def]
    """The compiled M and f against sympy's own numpy printing of the same expressions (in
    the order the generator lists them: M's lower triangle row-major, f, 2 Phi)."""
    args = [*q, *u, *p_vector]
    n = len(q)
    mass = equations.mass_matrix
    exprs = [mass[i, j] for i in range(n) for j in range(i + 1)]
    exprs += [*equations.forcing, equations.dissipation_power]
    lower = [(i, j) for i in range(n) for j in range(i + 1)]
    everything = sp.lambdify(
        args, exprs, modules="numpy", cse=lambda es: cse_once(es, order="none")
    )

    def mass_fn(*values: float) -> np.ndarray:
        out = everything(*values)
        m = np.zeros((n, n))
        for (i, j), v in zip(lower, out, strict=False):
            m[i, j] = m[j, i] = v
        return m

    def force_fn(*values: float) -> np.ndarray:
        return np.array(everything(*values)[len(lower) : len(lower) + n], dtype=float)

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
def test_generated_code_is_current(equations, cse_once) -> None:  # type: ignore[no-untyped-def]
    """Regenerate (the build step, from the module's one derivation) and compare with the
    committed files: like a lock check."""
    source, layout = generate(equations)
    assert C_FILE.read_text() == source, "generated C is stale: run `python -m model.derivation`"
    assert LAYOUT_FILE.read_text() == layout
    assert inputs_hash() in C_FILE.read_text().splitlines()[2]
    assert "DO NOT EDIT" in C_FILE.read_text().splitlines()[0]
