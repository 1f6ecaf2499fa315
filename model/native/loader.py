"""The compiled model (cffi extension built by ``python -m model.native.build``)."""

from __future__ import annotations

from typing import Any

from model.errors import NativeBuildMissing

try:
    from model.native._crane import ffi, lib
except ImportError as exc:  # pragma: no cover - exercised only on an unbuilt checkout
    raise NativeBuildMissing(
        "the compiled crane model is missing: run `python -m model.native.build` "
        "(the README's set-up command does it)"
    ) from exc

FFI: Any = ffi
LIB: Any = lib
