"""C code generation: common-subexpression elimination and printing of M, f and the outputs.

Refuses any free symbol that is not a coordinate, a speed or a runtime parameter, so that no
constant can be silently defaulted. The generated file carries a do-not-edit header with the
sha256 of its inputs (the derivation's sources and the sympy version).
"""

from __future__ import annotations

import hashlib
import json
import re
from pathlib import Path

import sympy as sp
from sympy.printing.c import C99CodePrinter

from model.derivation.equations import Equations, derive
from model.derivation.symbols import N_COORDINATES, PARAMETER_NAMES, PARAMETERS, P, q, u

GENERATOR_VERSION = "2"
DERIVATION_DIR = Path(__file__).resolve().parent
OUTPUT_DIR = DERIVATION_DIR.parent / "native" / "generated"
C_FILE = OUTPUT_DIR / "crane_model.c"
LAYOUT_FILE = OUTPUT_DIR / "layout.json"
N = N_COORDINATES


def inputs_hash() -> str:
    digest = hashlib.sha256()
    for path in sorted(DERIVATION_DIR.glob("*.py")):
        digest.update(path.name.encode())
        digest.update(path.read_bytes())
    digest.update(sp.__version__.encode())
    digest.update(GENERATOR_VERSION.encode())
    return digest.hexdigest()


class _Printer(C99CodePrinter):  # type: ignore[misc]
    def _print_Pow(self, expr: sp.Pow) -> str:
        base, exp = expr.as_base_exp()
        if exp.is_Integer and 1 < int(exp) <= 4:
            b = self.parenthesize(base, 100)
            return "(" + "*".join([b] * int(exp)) + ")"
        if exp == -1:
            return f"(1.0/{self.parenthesize(base, 100)})"
        return str(super()._print_Pow(expr))


class _LanePrinter(_Printer):
    """Prints for `crane_vd` vectors (one simulation per lane, model/native/src/lanes.h): no
    pow (a reciprocal of a small power instead), sin and cos lane by lane."""

    def _print_Pow(self, expr: sp.Pow) -> str:
        base, exp = expr.as_base_exp()
        if exp.is_Integer and -4 <= int(exp) <= -2:
            b = self.parenthesize(base, 100)
            return "(1.0/(" + "*".join([b] * -int(exp)) + "))"
        return str(super()._print_Pow(expr))

    def _print_sin(self, expr: sp.sin) -> str:
        return f"crane_vsin({self.doprint(expr.args[0])})"

    def _print_cos(self, expr: sp.cos) -> str:
        return f"crane_vcos({self.doprint(expr.args[0])})"

    def doprint(self, expr: sp.Expr, assign_to: str | None = None) -> str:
        text = str(super().doprint(expr, assign_to))
        called = set(re.findall(r"([A-Za-z_]\w*)\(", text)) - {"crane_vsin", "crane_vcos"}
        if called:
            raise ValueError(f"no lane-wise {sorted(called)} in lanes.h")
        return text


_PRINTER = _Printer()
_LANE_PRINTER = _LanePrinter()


def _unpack(used: set[sp.Symbol], ctype: str) -> list[str]:
    """Local names for the inputs a function uses (no unused variables in the C)."""
    lines = [f"    const {ctype} xi{i} = q[{i}];" for i in range(N) if q[i] in used]
    lines += [f"    const {ctype} u{i} = u[{i}];" for i in range(N) if u[i] in used]
    lines += [
        f"    const {ctype} {name} = p[{i}];"
        for i, name in enumerate(PARAMETER_NAMES)
        if P[name] in used
    ]
    return lines


_ALLOWED = set(q) | set(u) | set(P.values())


def _function(name: str, doc: str, outputs: list[tuple[str, sp.Expr]], lanes: bool = False) -> str:
    """One C function of q, u, p; with lanes, of `crane_vd` vectors (CRANE_LANES simulations
    at once, each lane computed exactly as the scalar function would with the same printer)."""
    ctype = "crane_vd" if lanes else "double"
    printer = _LANE_PRINTER if lanes else _PRINTER

    def value(expr: sp.Expr) -> str:
        text = printer.doprint(expr)
        if lanes and not sp.sympify(expr).free_symbols:  # a constant: to every lane
            return f"CRANE_SPLAT({text})"
        return str(text)

    exprs = [e for _, e in outputs]
    free = set().union(*(sp.sympify(e).free_symbols for e in exprs))
    unknown = free - _ALLOWED
    if unknown:
        raise ValueError(f"{name}: unbound symbols {sorted(map(str, unknown))}")
    replacements, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("t"), order="none")
    body = [f"/* {doc} */", f"void {name}(const {ctype} *q, const {ctype} *u, const {ctype} *p,"]
    body.append(f"        {ctype} *out)")
    body.append("{")
    body += ["    (void)q; (void)u; (void)p;"]
    body += _unpack(free, ctype)
    for sym, expr in replacements:
        body.append(f"    const {ctype} {sym} = {value(expr)};")
    for (target, _), expr in zip(outputs, reduced, strict=True):
        body.append(f"    {target} = {value(expr)};")
    body.append("}")
    return "\n".join(body)


def generate(eqs: Equations | None = None) -> tuple[str, str]:
    """Return (C source, layout JSON) for the current derivation."""
    eqs = eqs or derive()
    mass, forcing = eqs.mass_matrix, eqs.forcing
    mf: list[tuple[str, sp.Expr]] = []
    for i in range(N):  # lower triangle, row-major: the layout the Cholesky factor overwrites
        for j in range(i + 1):
            mf.append((f"out[{i * N + j}]", mass[i, j]))
    for i in range(N):
        mf.append((f"out[{N * N + i}]", forcing[i]))
    # the dissipation power too: it shares subexpressions and saves the simulator a call
    mf.append((f"out[{N * N + N}]", eqs.dissipation_power))
    energy = [("out[0]", eqs.potential_gravity), ("out[1]", eqs.potential_elastic)]
    dissipation = [("out[0]", eqs.dissipation_power)]
    kin = eqs.kin
    points: list[tuple[str, sp.Expr]] = []
    offset = 0
    for vec in (kin.load.r, kin.tip.r, kin.o3.r):
        for c in range(3):
            points.append((f"out[{offset}]", vec[c]))
            offset += 1
    for r in range(3):
        for c in range(N):
            points.append((f"out[{offset}]", kin.load.jac[r, c]))
            offset += 1
    mf_doc = (
        "out[0:324]: M row-major, lower triangle only (j <= i); out[324:342]: f; "
        "out[342]: dissipation power 2 Phi (W)"
    )
    source = "\n\n".join(
        [
            _function("crane_mass_forcing", mf_doc, mf),
            _function(
                "crane_mass_forcing_lanes",
                f"{mf_doc}; one simulation per lane (what the integrator evaluates)",
                mf,
                lanes=True,
            ),
            _function(
                "crane_energy",
                "out[0]: V_gravity J, out[1]: V_elastic J",
                energy,
            ),
            _function(
                "crane_dissipation",
                "out[0]: dissipation power 2 Phi of the dampers of (29), W",
                dissipation,
            ),
            _function(
                "crane_points",
                "out[0:3] load, out[3:6] boom tip, out[6:9] O3 (frame 2, m); "
                "out[9:63] load velocity Jacobian d r_load / d xi (3 x 18, row-major)",
                points,
            ),
        ]
    )
    digest = inputs_hash()
    header = (
        "/* GENERATED by `python -m model.derivation` -- DO NOT EDIT.\n"
        f" * generator version {GENERATOR_VERSION}; sympy {sp.__version__}\n"
        f" * inputs sha256: {digest}\n"
        " * Inputs: q[18] generalized coordinates xi_0..xi_17, u[18] their rates,\n"
        " * p[] runtime parameters in the order of layout.json. SI units. */\n"
        "#include <math.h>\n"
        '#include "crane_model.h"\n'
    )
    layout = {
        "inputs_sha256": digest,
        "generator_version": GENERATOR_VERSION,
        "n_coordinates": N,
        "parameters": [{"name": n, "unit": unit, "meaning": m} for n, unit, m in PARAMETERS],
        "outputs": {
            "mass_forcing": N * N + N + 1,
            "energy": 2,
            "dissipation": 1,
            "points": 9 + 3 * N,
        },
    }
    return header + "\n" + source + "\n", json.dumps(layout, indent=1) + "\n"


def write() -> None:
    source, layout = generate()
    OUTPUT_DIR.mkdir(parents=True, exist_ok=True)
    C_FILE.write_text(source)
    LAYOUT_FILE.write_text(layout)
