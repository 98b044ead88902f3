"""The writer of the C and C++ reference tests (tools/ffi_tests.py): it reorders CasADi's
column-major values into the C ABI's row-major layout, gives every function of every arm a
caller, and a changed reference value reaches the written test."""

import json
from pathlib import Path

from tools import ffi_tests

ROOT = Path(__file__).resolve().parents[2]


def test_row_major_reorders_column_major_values():
    # [[1, 2, 3], [4, 5, 6]] stored column-major is 1 4 2 5 3 6
    assert ffi_tests.row_major([1, 4, 2, 5, 3, 6], [2, 3]) == [1, 2, 3, 4, 5, 6]
    assert ffi_tests.row_major([7, 8], [2, 1]) == [7, 8]


def test_every_function_has_a_caller_in_c_and_cpp():
    arm = ffi_tests.Arm(ROOT / "design/ir/paper_2link.json")
    for cpp in (False, True):
        text = ffi_tests.render([arm], cpp)
        for f in (f for f in arm.functions if len(f["outputs"]) == 1):
            assert f"static int call_paper_2link_{f['name']}(" in text
            assert f'{{"paper_2link", "{f["name"]}", ' in text
        assert ("hinfgen::Paper2link::mass_matrix(" in text) == cpp
        assert ("hinfgen_paper_2link_mass_matrix(" in text) != cpp


def test_a_changed_reference_value_reaches_the_test(tmp_path):
    for name in ("paper_2link.json", "paper_2link.reference.json"):
        (tmp_path / name).write_bytes((ROOT / "design/ir" / name).read_bytes())
    ref = json.loads((tmp_path / "paper_2link.reference.json").read_text(encoding="utf-8"))
    m = ref["functions"]["mass_matrix"]["outputs"]["m"][0]
    before = ffi_tests.render([ffi_tests.Arm(tmp_path / "paper_2link.json")], False)
    m[2] = 123456.5  # column-major (0, 1): row-major index 1
    (tmp_path / "paper_2link.reference.json").write_text(json.dumps(ref), encoding="utf-8")
    after = ffi_tests.render([ffi_tests.Arm(tmp_path / "paper_2link.json")], False)
    assert "123456.5" not in before
    line = next(x for x in after.splitlines() if x.startswith("static const double paper_2link_mass_matrix_out["))
    assert line.split("{", 1)[1].split(", ")[1] == "123456.5"
