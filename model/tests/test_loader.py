"""Which compiled build loads: the x86-64-v3 one only where the processor has every feature."""

from __future__ import annotations

from pathlib import Path

from model.native.loader import V3_CPU_FLAGS, cpu_has_x86_64_v3


def test_x86_64_v3_needs_every_feature(tmp_path: Path) -> None:
    info = tmp_path / "cpuinfo"
    everything = " ".join(sorted(V3_CPU_FLAGS | {"sse2", "avx512f"}))
    info.write_text(f"processor\t: 0\nflags\t\t: fpu {everything}\n")
    assert cpu_has_x86_64_v3(info)
    info.write_text(f"flags\t\t: {everything.replace('avx2', '')}\n")  # an AVX-only processor
    assert not cpu_has_x86_64_v3(info)
    info.write_text("processor\t: 0\n")  # no flags line (not x86)
    assert not cpu_has_x86_64_v3(info)
    assert not cpu_has_x86_64_v3(tmp_path / "missing")
