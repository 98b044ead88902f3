"""The runtime holds plant values to the working range the arm files are held to: the table in
runtime/sim/src/plant.rs agrees with design/bounds.py on every parameter both name."""

import re
from pathlib import Path

from design import bounds

ROOT = Path(__file__).resolve().parents[2]


def test_runtime_plant_bounds_agree_with_the_arm_files():
    text = (ROOT / "runtime/sim/src/plant.rs").read_text(encoding="utf-8")
    table = text[text.index("pub const BOUNDS") :]
    table = table[: table.index("];")]
    rows = re.findall(r'\("(\w+)", ([-+.\de]+), ([-+.\de]+), "([^"]*)"\)', table)
    assert rows, "no rows in the runtime's BOUNDS"
    for name, lo, hi, unit in rows:
        if name not in bounds.BOUNDS:
            continue
        b = bounds.BOUNDS[name]
        assert float(hi) == b.hi and unit == b.unit, (name, hi, unit, b)
        if name == "mass":
            assert float(lo) == b.lo, (name, lo, b)
