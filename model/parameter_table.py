"""Markdown table of a parameter set (docs/parameters.md is this module's output).

Run: python -m model.parameter_table > docs/parameters.md
"""

from __future__ import annotations

from model.crane import CraneParameters, get_crane


def _number(value: float) -> str:
    return f"{value:.6g}"


def table(crane: CraneParameters) -> str:
    lines = [
        f"# Parameter set `{crane.crane_id}` (version {crane.version})",
        "",
        "Generated from `model/data/" + crane.crane_id + ".json` by "
        "`python -m model.parameter_table`; do not edit (a test checks it is current).",
        "",
        crane.description,
        "",
        "Band: the documented uncertainty of an estimated value; the answer is the minimum over "
        "the bands (docs/model.md, section 8.2; their effect: docs/sensitivity.md).",
        "",
        "| parameter | value | band | unit | source or reasoning |",
        "| --- | --- | --- | --- | --- |",
    ]
    for name, value in crane.values.items():
        source = crane.sources[name].replace("|", "/")
        band = ""
        if name in crane.bands:
            lo, hi, why = crane.bands[name]
            band = f"{_number(lo)} to {_number(hi)}"
            source += " Band: " + why.replace("|", "/")
        lines.append(f"| `{name}` | {_number(value)} | {band} | {crane.units[name]} | {source} |")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    print(table(get_crane()), end="")
