"""The compiled model (cffi extension built by ``python -m model.native.build``).

The image carries two builds: the portable one (baseline x86-64) and, where the processor has
AVX2 and FMA, the faster x86-64-v3 one (docs/model.md 7). A local build is only ever the first.
``BUILD`` names the one loaded: "_crane_v3", or "_crane" (the local or the portable build).
"""

from __future__ import annotations

from contextlib import suppress
from importlib import import_module
from pathlib import Path
from typing import Any

from model.errors import NativeBuildMissing

# What x86-64-v3 needs beyond the baseline, as /proc/cpuinfo names it (lzcnt is "abm").
V3_CPU_FLAGS = frozenset({"avx", "avx2", "bmi1", "bmi2", "f16c", "fma", "abm", "movbe", "xsave"})


def cpu_has_x86_64_v3(cpuinfo: Path = Path("/proc/cpuinfo")) -> bool:
    try:
        text = cpuinfo.read_text()
    except OSError:
        return False
    for line in text.splitlines():
        if line.startswith("flags"):
            return set(line.partition(":")[2].split()) >= V3_CPU_FLAGS
    return False


def _load() -> tuple[Any, Any, str]:
    """(ffi, lib, module name): the x86-64-v3 build where it is there and the processor has it."""
    if cpu_has_x86_64_v3():
        with suppress(ImportError):
            v3 = import_module("model.native._crane_v3")
            return v3.ffi, v3.lib, "_crane_v3"
    try:
        portable = import_module("model.native._crane")
    except ImportError as exc:  # pragma: no cover - exercised only on an unbuilt checkout
        raise NativeBuildMissing(
            "the compiled crane model is missing: run `python -m model.native.build` "
            "(the README's set-up command does it)"
        ) from exc
    return portable.ffi, portable.lib, "_crane"


FFI, LIB, BUILD = _load()
