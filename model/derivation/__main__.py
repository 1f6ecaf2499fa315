"""Build step: derive the equations of motion and write the generated C code (deterministic)."""

import time

from model.derivation.codegen import C_FILE, LAYOUT_FILE, write

if __name__ == "__main__":
    start = time.perf_counter()
    write()
    print(f"wrote {C_FILE} and {LAYOUT_FILE} in {time.perf_counter() - start:.1f} s")
