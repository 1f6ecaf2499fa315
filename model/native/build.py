"""Build step: compile the generated model and the simulator into a CPython extension (cffi).

Run as ``python -m model.native.build``. Needs a C compiler; the result
(``model/native/_crane*.so``) is all the runtime needs (no compiler, no sympy).
"""

from __future__ import annotations

import os
import platform
import shutil
import sys
from pathlib import Path

from cffi import FFI

from model.layout import NY, N

HERE = Path(__file__).resolve().parent
SRC = HERE / "src"
GENERATED = HERE / "generated"

CDEF = (SRC / "simulator.h").read_text()
# hand-written C beside the generated model: drive laws, the lane-wise right-hand side,
# monitoring, the batched integration loop, the Runge-Kutta step, the static Newton
C_SOURCES = ("drives", "simulator", "monitor", "integrate", "rk4", "fastmode", "statics")


def _cdef() -> str:
    """The simulator header without preprocessor lines, with array sizes spelled out."""
    lines = []
    for line in CDEF.splitlines():
        if line.startswith(("#ifndef", "#endif", "#define CRANE_")):
            continue
        lines.append(line)
    text = "\n".join(lines)
    signatures = "".join(
        f"void crane_{name}(const double *q, const double *u, const double *p, double *out);\n"
        for name in ("mass_forcing", "energy", "dissipation", "points")
    )
    return text.replace("CRANE_NY", str(NY)).replace("CRANE_NQ", str(N)) + "\n" + signatures


DEFAULT_EXTRA_FLAGS = "-march=native -funroll-loops -ffp-contract=fast"


def extra_flags() -> list[str]:
    """Extra compiler flags: CRANE_NATIVE_CFLAGS if set, else tuned for the building machine.

    A local build (`make serve`, `make test`) runs where it was compiled, so it uses the
    machine's instruction set (15 % faster, measured), with fused multiply-adds where it has
    them (-std=c99 turns contraction off by default; on: another 10 %, medians of 4 x 9
    simulations interleaved, 73.6 -> 66.2 ms; one rounding instead of two, the support forces
    move by 5e-7 relative). Images and wheels that travel set CRANE_NATIVE_CFLAGS=-funroll-loops
    (portable x86-64), as the Dockerfile does.
    """
    return os.environ.get("CRANE_NATIVE_CFLAGS", DEFAULT_EXTRA_FLAGS).split()


# The image's second build, loaded instead of the portable one where the processor has AVX2 and
# FMA (x86-64-v3; model/native/loader.py): the local build's speed on any recent x86-64 host.
V3_MODULE = "_crane_v3"
V3_FLAGS = ["-march=x86-64-v3", "-funroll-loops", "-ffp-contract=fast"]


# glibc's vector math library on x86-64: sin and cos of all lanes in one call (src/lanes.h, which
# keeps the scalar functions elsewhere)
X86_GLIBC = platform.libc_ver()[0] == "glibc" and platform.machine() in ("x86_64", "AMD64")
VECTOR_MATH = ["mvec"] if X86_GLIBC else []


def builder(module: str = "_crane", flags: list[str] | None = None) -> FFI:
    ffi = FFI()
    ffi.cdef(_cdef())
    ffi.set_source(
        f"model.native.{module}",
        '#include "simulator.h"\n#include "crane_model.h"\n',
        sources=[
            str(GENERATED / "crane_model.c"),
            *(str(SRC / f"{name}.c") for name in C_SOURCES),
        ],
        include_dirs=[str(SRC), str(GENERATED)],
        extra_compile_args=["-O3", "-std=c99", "-fno-math-errno", *(flags or extra_flags())],
        libraries=["m", *VECTOR_MATH],
    )
    return ffi


def _compile(ffi: FFI) -> Path:
    built = Path(ffi.compile(tmpdir=str(HERE.parent.parent / "build" / "cffi"), verbose=False))
    target = HERE / built.name
    staging = target.with_suffix(".tmp")
    shutil.copy2(built, staging)
    os.replace(staging, target)  # a new inode: a process that has the old one mapped keeps it
    return target


def main(argv: list[str]) -> int:
    """The extension for CRANE_NATIVE_CFLAGS (default: this machine); with --with-v3 also the
    x86-64-v3 one (the image). Without it an older x86-64-v3 build is removed, so the loader
    never picks a stale one over what was just built."""
    print(f"built {_compile(builder())}")
    if "--with-v3" in argv:
        print(f"built {_compile(builder(V3_MODULE, V3_FLAGS))}")
    else:
        for stale in HERE.glob(f"{V3_MODULE}*.so"):
            stale.unlink()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
